//! The per-frame hot path: [`CageFit`] precomputes once, then [`CageFit::solve`] turns a frame
//! into a cage with one small matrix product.
//!
//! Model (sub-spectral regularisation, CageR §4). Let S be the fitted rows of Φ (the maxvol
//! handles, more rows from rectangular maxvol, or every vertex) and Φ_S = U Σ Vᵀ its SVD. Split
//! V = [V_s V_u] at σ_i / σ_1 >= τ. The cage is C = V_s a + V_u b:
//! * the unstable part b is fixed by the geometric prior, b = argmin ‖L (C − C₀)‖² (+ λ‖C − C_prev‖²),
//!   which makes it an affine function of a;
//! * the stable part a is fixed by the data, a = argmin ‖Φ_S C(a) − M_S‖².
//!
//! Both are linear, so C = K M_S + D + E C_prev with K (m × |S|), D (m × 3), E (m × m) computed
//! here once. When no direction is unstable this is the plain (pseudo-)inverse through Φ_S.
//!
//! Fitting every row, K = G Φᵀ exactly for an m × m G (Uᵀ = Σ⁻¹ Vᵀ Φᵀ), so the compact factor
//! ([`FitFactor`]) keeps G and Φ instead of K, and takes Σ and V from maxvol's B = Φ Φ\[H\]⁻¹
//! (ΦᵀΦ = Φ\[H\]ᵀ BᵀB Φ\[H\], no U): memory m × m instead of several n × m, per frame the same
//! 3nm flops (Φᵀ M, then G). [`CageFit::new_in_place`] goes one step further for a Φ too large
//! to keep twice: Φ becomes B in its own buffer and the fit holds Φ = B Φ\[H\].

use crate::geom::{closest_rotation, mat_vec, sub, Mat3};
use crate::laplacian::{cage_laplacian, LaplacianKind};
pub use crate::linalg::{apply_cage, gather_rows, singular_values};
use crate::linalg::{gram, right_svd_through, tall_right_svd, thin_svd, ColMajor, HeldPhi};
use crate::maxvol::{
    select_handles, square_maxvol, square_maxvol_in_place, square_maxvol_with_b, MaxvolOptions,
    RowFn,
};
use crate::smooth::{FixedLag, SmoothingRule, Strength};
use crate::{Error, Point, Result, TriMesh};
use faer::linalg::solvers::Svd;
use faer::{Mat, MatRef};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Which rows of Φ the data term fits.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind", content = "rows")]
pub enum FitRows {
    /// The m square-maxvol handle rows (the paper's relaxation): per-frame cost m × m.
    Handles,
    /// `k` >= m rows from rectangular maxvol: more data, cost m × k.
    Rectangular(usize),
    /// Every mesh vertex (least squares in the stable subspace): cost m × n.
    AllVertices,
}

impl std::fmt::Display for FitRows {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FitRows::Handles => write!(f, "handles"),
            FitRows::Rectangular(k) => write!(f, "rect:{k}"),
            FitRows::AllVertices => write!(f, "all"),
        }
    }
}

impl std::str::FromStr for FitRows {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "handles" => Ok(FitRows::Handles),
            "all" => Ok(FitRows::AllVertices),
            _ => match s.strip_prefix("rect:").map(str::parse::<usize>) {
                Some(Ok(k)) => Ok(FitRows::Rectangular(k)),
                _ => Err(format!(
                    "unknown row set '{s}': expected handles, all or rect:K (K rows)"
                )),
            },
        }
    }
}

/// How the all-rows fit keeps its data term: K (m × n) from Φ's thin SVD, or G (m × m) with
/// K = G Φᵀ from maxvol's B (see the module docs). Both are exact; they differ by rounding
/// (the seen directions' by up to (σ₁ / σ_r)² ε, σ_r the smallest seen singular value).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FitFactor {
    /// Compact when every row is fitted and Φ has at least [`COMPACT_MIN_ENTRIES`] entries
    /// (sizes below keep the dense path's results bit for bit), dense otherwise.
    #[default]
    Auto,
    /// K = V f(Σ) Uᵀ from the thin SVD of the fitted rows: ~5 n × m f64 during the precompute.
    Dense,
    /// G (m × m), K = G Φᵀ: Σ and V from a QR of Φ in row tiles; every row fitted only.
    Compact,
}

impl FitFactor {
    /// True for the default, which files fitted before the choice existed do not store.
    pub fn is_auto(&self) -> bool {
        *self == FitFactor::Auto
    }
}

impl std::fmt::Display for FitFactor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            FitFactor::Auto => "auto",
            FitFactor::Dense => "dense",
            FitFactor::Compact => "compact",
        })
    }
}

impl std::str::FromStr for FitFactor {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "auto" => Ok(FitFactor::Auto),
            "dense" => Ok(FitFactor::Dense),
            "compact" => Ok(FitFactor::Compact),
            _ => Err(format!(
                "unknown factor '{s}': expected auto, dense or compact"
            )),
        }
    }
}

/// Φ entries (n · m) from which [`FitFactor::Auto`] takes the compact factor: 2^26, a 512 MiB
/// Φ (e.g. 160k × 420). Below, today's captures (10k-50k vertices, cages up to ~1000) keep the
/// dense path's bits; above, the dense path's n × m copies are what limits the size.
pub const COMPACT_MIN_ENTRIES: usize = 1 << 26;

/// The smallest σ_r / σ₁ the compact factor accepts for its seen directions: it divides by σ²,
/// so rounding grows as (σ₁ / σ_r)² ε <= 1e-8 relative. A pure least-squares fit (τ = 0) on an
/// ill-conditioned cage falls below it; [`FitFactor::Auto`] then takes the dense path.
pub const COMPACT_MIN_RATIO: f64 = 1e-4;

/// The default weight of the soft split (see [`FitOptions::prior_weight`]).
pub const DEFAULT_PRIOR_WEIGHT: f64 = 0.5;

/// Parameters of the fit; see the module documentation for the model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FitOptions {
    /// Relative singular-value cut: directions with σ_i / σ_1 >= tau are fixed by the data.
    pub tau: f64,
    /// The geometric prior on the unstable directions.
    pub laplacian: LaplacianKind,
    /// Weight of the pull toward the previous frame's cage on the unstable directions,
    /// relative to the Laplacian's scale (0 disables it).
    pub temporal: f64,
    /// Rows of Φ the data term fits.
    pub rows: FitRows,
    /// Handle selection tolerance (stop when max |B| <= 1 + delta).
    pub maxvol_delta: f64,
    /// Rotation-aware prior: this many times per frame, the rest cage's Laplacian coordinates
    /// are rotated by each cage vertex's local rotation (estimated from the current fit) before
    /// the regularised directions are solved again; 0 keeps the linear prior L (C − C₀).
    #[serde(default)]
    pub rotation_iterations: usize,
    /// How strongly the prior holds the regularised directions against the data there:
    /// weight w gives the prior the data's strength at the cut (σ = τ σ₁) when w = 1; `None`
    /// lets the prior alone fix them (the hard sub-spectral split).
    #[serde(default)]
    pub prior_weight: Option<f64>,
    /// Temporal smoothing of the regularised directions over the sequence (soft split only):
    /// the cages minimise the fit's own energy plus λ Σ_t ‖C_{t+1} − 2 C_t + C_{t−1}‖² with
    /// λ = smoothing · σ₁²; 0 disables it. See [`crate::smooth`].
    #[serde(default)]
    pub smoothing: f64,
    /// Frames of look-ahead of the streaming smoother: a cage is final once this many later
    /// frames have been solved.
    #[serde(default = "default_smoothing_lag")]
    pub smoothing_lag: usize,
    /// How `smoothing` sets the strengths: λ = smoothing · σ₁² (fixed), or smoothing times
    /// each direction's noise-to-roughness ratio estimated from the sequence. Not written when
    /// fixed, so files fitted without the rule keep their bytes.
    #[serde(default, skip_serializing_if = "SmoothingRule::is_fixed")]
    pub smoothing_rule: SmoothingRule,
    /// How the all-rows fit keeps its data term (see [`FitFactor`]). Not written when auto.
    #[serde(default, skip_serializing_if = "FitFactor::is_auto")]
    pub factor: FitFactor,
}

/// The default look-ahead of the temporal smoother, in frames.
pub const DEFAULT_SMOOTHING_LAG: usize = 16;

fn default_smoothing_lag() -> usize {
    DEFAULT_SMOOTHING_LAG
}

impl FitOptions {
    /// Whether an n by m Φ may take the compact factor: every row fitted and the factor compact,
    /// or automatic at [`COMPACT_MIN_ENTRIES`] entries and more (the spectrum decides the rest).
    pub fn may_hold_compact(&self, n: usize, m: usize) -> bool {
        self.rows == FitRows::AllVertices
            && match self.factor {
                FitFactor::Dense => false,
                FitFactor::Compact => true,
                FitFactor::Auto => n.saturating_mul(m) >= COMPACT_MIN_ENTRIES,
            }
    }
}

impl Default for FitOptions {
    fn default() -> Self {
        // Chosen by measurement on the shared crane and samba cages (BENCHMARKS.md).
        FitOptions {
            tau: 0.1,
            laplacian: LaplacianKind::Uniform,
            temporal: 1.0,
            rows: FitRows::AllVertices,
            maxvol_delta: 0.01,
            rotation_iterations: 0,
            prior_weight: Some(DEFAULT_PRIOR_WEIGHT),
            smoothing: 0.0,
            smoothing_lag: DEFAULT_SMOOTHING_LAG,
            smoothing_rule: SmoothingRule::Fixed,
            factor: FitFactor::Auto,
        }
    }
}

/// Spectral facts about the fit, for reports.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FitSpectrum {
    /// Singular values of the fitted rows Φ_S, largest first.
    pub sigma_fitted: Vec<f64>,
    /// Singular values of the square handle submatrix Φ□, largest first.
    pub sigma_handles: Vec<f64>,
    /// Number of directions fixed by the data (the rest are regularised).
    pub stable: usize,
}

/// The Laplacian prior in a form that can be re-solved with rotated Laplacian coordinates:
/// offset(δ) = H Lᵀ δ + H ε C₀, linear in the target Laplacian coordinates δ (m × 3).
struct Prior {
    /// m × m: H Lᵀ
    hlt: Mat<f64>,
    /// m × 3: H ε C₀
    ridge: Mat<f64>,
    /// Rest Laplacian coordinates L C₀.
    delta0: Vec<Point>,
    /// One-ring neighbours of each cage vertex.
    ring: Vec<Vec<usize>>,
    /// m × m: H Q, the cage's response to the prior's target (D = H Q C₀).
    hq: Mat<f64>,
}

/// Precomputed cage solver for one rest mesh and rest cage.
///
/// Holds the handles, the fitted rows and the affine map C = K M_S + D + E C_prev.
pub struct CageFit {
    options: FitOptions,
    /// Mesh vertices n of the rest mesh the solver was built for.
    mesh_len: usize,
    handles: Vec<usize>,
    rows: Vec<usize>,
    /// The data term: K, or G with Φ.
    factor: Factor,
    /// m × 3: the prior's offset for the rest cage's Laplacian coordinates
    d: Mat<f64>,
    /// m × m, only with a temporal term
    e: Option<Mat<f64>>,
    /// The regularised directions' prior, when there are any.
    prior: Option<Prior>,
    rest_cage: Vec<Point>,
    spectrum: FitSpectrum,
    /// The temporal smoother's directions, when smoothing is on and some are regularised.
    smooth: Option<SmoothBasis>,
    /// Seconds the precompute spent selecting the handles.
    handle_seconds: f64,
}

/// The data term of [`CageFit`]: y = K M_S.
enum Factor {
    /// K, m × |S|.
    Dense(Mat<f64>),
    /// K = G Φᵀ: G m × m and Φ n × m (shared with the caller, whole or factored).
    Compact { g: Mat<f64>, phi: HeldPhi },
}

/// The regularised directions in the eigenbasis of the soft split's normal matrix, where the
/// whole-sequence problem separates into one 1-D smoother per direction.
struct SmoothBasis {
    /// m × m: orthonormal directions W = [V_s, V_u P].
    w: Mat<f64>,
    /// Whittaker strength λ / Λ_j of each direction, or the rule that estimates it.
    strength: Strength,
}

impl CageFit {
    /// Precomputes the solver.
    ///
    /// * `phi`        n by m cage coordinates of the rest mesh (row i = vertex i)
    /// * `rest_cage`  the rest cage (m vertices, closed triangle mesh)
    /// * `options`    see [`FitOptions`]
    ///
    /// The compact factor keeps Φ: here it is copied; [`CageFit::new_shared`] shares it instead.
    pub fn new(phi: MatRef<'_, f64>, rest_cage: &TriMesh, options: &FitOptions) -> Result<CageFit> {
        Self::build(phi, None, rest_cage, options)
    }

    /// As [`CageFit::new`], with Φ (n by m) shared with the caller rather than copied when the
    /// compact factor keeps it.
    pub fn new_shared(
        phi: Arc<Mat<f64>>,
        rest_cage: &TriMesh,
        options: &FitOptions,
    ) -> Result<CageFit> {
        let shared = Arc::clone(&phi);
        Self::build(phi.as_ref().as_ref(), Some(shared), rest_cage, options)
    }

    /// The compact all-rows fit of a Φ too large to keep twice: Φ (n by m, consumed) becomes
    /// square maxvol's B in place, and the solver keeps Φ = B Φ\[H\] ([`CageFit::held_phi`]),
    /// so that the precompute's peak is one n by m buffer instead of two.
    ///
    /// * `phi`        n by m cage coordinates of the rest mesh, column-major
    /// * `row`        row i of the same Φ, recomputed on demand (the handles, maxvol's checks)
    /// * `rest_cage`  the rest cage (m vertices)
    /// * `options`    see [`FitOptions`]; rows must be all, the factor compact or auto
    ///
    /// `None` when this path does not apply after all and Φ is lost: its LU start fails the rank
    /// test, Φ is too ill-conditioned for the compact factor, or the automatic choice takes the
    /// dense one; the caller then recomputes Φ and calls [`CageFit::new_shared`]. Cages agree
    /// with [`CageFit::new_shared`]'s compact factor to rounding (the same handles, Σ and V).
    pub fn new_in_place(
        phi: ColMajor,
        row: &RowFn<'_>,
        rest_cage: &TriMesh,
        options: &FitOptions,
    ) -> Result<Option<CageFit>> {
        if options.rows != FitRows::AllVertices || options.factor == FitFactor::Dense {
            return Err(Error::Invalid(format!(
                "Φ factored in place needs rows all and the compact factor, not rows {} and \
                 factor {}",
                options.rows, options.factor
            )));
        }
        Self::check(phi.nrows(), phi.ncols(), rest_cage, options)?;
        crate::linalg::dense(|| {
            let (n, m) = (phi.nrows(), phi.ncols());
            let mv = MaxvolOptions {
                delta: options.maxvol_delta,
                ..MaxvolOptions::default()
            };
            let mut secs = 0.0;
            // 1. Select rows: every vertex; Σ and V through maxvol's B, with Φ = B Φ[H].
            let Some((selection, b)) = timed(&mut secs, || square_maxvol_in_place(phi, row, &mv))?
            else {
                return Ok(None);
            };
            let mut top = Mat::<f64>::zeros(m, m);
            let mut buf = vec![0.0; m];
            for (p, &i) in selection.rows.iter().enumerate() {
                row(i, &mut buf)?;
                for (c, &x) in buf.iter().enumerate() {
                    top[(p, c)] = x;
                }
            }
            let (sigma, v) = right_svd_through(gram(b.as_ref()).as_ref(), top.as_ref(), "Φ")?;
            if sigma[m - 1] <= 1e-10 * sigma[0] || !compact_fits(&sigma, n, options)? {
                return Ok(None);
            }
            let sigma_handles = singular_values(top.as_ref())?;
            let held = HeldPhi::Factored(Arc::new(crate::linalg::FactoredPhi { b, top }));
            let selected = Selected {
                rows: (0..n).collect(),
                handles: selection.rows,
                basis: Basis::Right { sigma, v },
                handle_seconds: secs,
            };
            Self::assemble(
                selected,
                sigma_handles,
                None,
                Some(held),
                n,
                rest_cage,
                options,
            )
            .map(Some)
        })
    }

    /// Φ as the compact factor holds it (whole, or factored by [`CageFit::new_in_place`]);
    /// `None` with the dense factor, which keeps K instead.
    pub fn held_phi(&self) -> Option<&HeldPhi> {
        match &self.factor {
            Factor::Compact { phi, .. } => Some(phi),
            Factor::Dense(_) => None,
        }
    }

    fn build(
        phi: MatRef<'_, f64>,
        shared: Option<Arc<Mat<f64>>>,
        rest_cage: &TriMesh,
        options: &FitOptions,
    ) -> Result<CageFit> {
        Self::check(phi.nrows(), phi.ncols(), rest_cage, options)?;
        crate::linalg::dense(|| Self::precompute(phi, shared, rest_cage, options))
    }

    /// The checks of [`CageFit::new`] on Φ's shape (n by m) and the options.
    fn check(n: usize, m: usize, rest_cage: &TriMesh, options: &FitOptions) -> Result<()> {
        if rest_cage.vertices.len() != m {
            return Err(Error::Invalid(format!(
                "Φ has {m} columns but the cage has {} vertices",
                rest_cage.vertices.len()
            )));
        }
        if n < m {
            return Err(Error::Invalid(format!(
                "the rest mesh has {n} vertices, fewer than the cage's {m}: the cage cannot be \
                 recovered from the mesh"
            )));
        }
        if !(0.0..=1.0).contains(&options.tau) {
            return Err(Error::Invalid(format!(
                "tau must be in [0, 1], got {}",
                options.tau
            )));
        }
        if !(options.smoothing >= 0.0 && options.smoothing.is_finite()) {
            return Err(Error::Invalid(format!(
                "the smoothing strength must be finite and >= 0, got {}",
                options.smoothing
            )));
        }
        if !(options.temporal >= 0.0 && options.temporal.is_finite()) {
            return Err(Error::Invalid(format!(
                "the temporal weight must be finite and >= 0, got {}",
                options.temporal
            )));
        }
        if options.factor == FitFactor::Compact && options.rows != FitRows::AllVertices {
            return Err(Error::Invalid(format!(
                "the compact factor fits every row (rows all), not rows {}",
                options.rows
            )));
        }
        Ok(())
    }

    /// The precompute of [`CageFit::new`] on checked inputs, in named steps (one block of linear
    /// algebra: the vector state is restored once, at the end).
    fn precompute(
        phi: MatRef<'_, f64>,
        shared: Option<Arc<Mat<f64>>>,
        rest_cage: &TriMesh,
        options: &FitOptions,
    ) -> Result<CageFit> {
        let n = phi.nrows();
        // 1. Select rows: the handles, the fitted rows S and the SVD Φ_S = U Σ Vᵀ (or Σ, V).
        let selected = select_rows(phi, options)?;
        let sigma_handles = if options.rows == FitRows::Handles {
            selected.basis.sigma()
        } else {
            singular_values(gather_rows(phi, &selected.handles).as_ref())?
        };
        let gathered = (selected.rows.len() != n).then(|| gather_rows(phi, &selected.rows));
        let phi_s = gathered.as_ref().map_or(phi, Mat::as_ref);
        let held = matches!(selected.basis, Basis::Right { .. })
            .then(|| HeldPhi::Dense(shared.unwrap_or_else(|| Arc::new(phi.to_owned()))));
        Self::assemble(
            selected,
            sigma_handles,
            Some(phi_s),
            held,
            n,
            rest_cage,
            options,
        )
    }

    /// Steps 2 to 6 of the precompute, after the rows are selected.
    ///
    /// * `phi_s`  the fitted rows of Φ (#S by m; read only by the dense factor's hard split)
    /// * `held`   Φ for the compact factor (`Some` exactly when the basis is Σ and V alone)
    /// * `n`      the mesh vertices
    fn assemble(
        selected: Selected,
        sigma_handles: Vec<f64>,
        phi_s: Option<MatRef<'_, f64>>,
        held: Option<HeldPhi>,
        n: usize,
        rest_cage: &TriMesh,
        options: &FitOptions,
    ) -> Result<CageFit> {
        let Selected {
            rows,
            handles,
            basis,
            handle_seconds,
        } = selected;
        let sigma = basis.sigma();
        let m = sigma.len();
        // 2. Split into seen (σ_i >= τ σ₁) and weakly seen directions.
        let stable = split_directions(&sigma, options.tau)?;
        // 3-6. The affine map C = K M_S + D + E C_prev: the pseudo-inverse when every direction is
        //    seen, otherwise the prior's solve (soft or hard), its offset and the temporal term.
        let (k, d, e, prior, smooth) = if stable == m {
            let k = match &basis {
                Basis::Full(svd) => svd.pseudoinverse(),
                Basis::Right { v, .. } => {
                    // V Σ⁻² Vᵀ: K = V Σ⁻¹ Uᵀ with Uᵀ = Σ⁻¹ Vᵀ Φᵀ.
                    let vs2 = Mat::<f64>::from_fn(m, m, |i, j| v[(i, j)] / (sigma[j] * sigma[j]));
                    &vs2 * v.transpose()
                }
            };
            (k, Mat::<f64>::zeros(m, 3), None, None, None)
        } else {
            let reg = regularise(phi_s, &basis, &sigma, stable, rest_cage, options)?;
            (reg.k, reg.d, reg.e, Some(reg.prior), reg.smooth)
        };
        let factor = match (basis, held) {
            (Basis::Full(_), None) => Factor::Dense(k),
            (Basis::Right { .. }, Some(phi)) => Factor::Compact { g: k, phi },
            _ => {
                return Err(Error::Numerical(
                    "internal: the compact factor needs Φ, the dense one does not".into(),
                ))
            }
        };
        Ok(CageFit {
            options: options.clone(),
            mesh_len: n,
            handles,
            rows,
            factor,
            d,
            e,
            prior,
            rest_cage: rest_cage.vertices.clone(),
            spectrum: FitSpectrum {
                sigma_fitted: sigma,
                sigma_handles,
                stable,
            },
            smooth,
            handle_seconds,
        })
    }

    /// Seconds the precompute spent selecting the handle rows (maxvol), for stage reports.
    pub fn handle_seconds(&self) -> f64 {
        self.handle_seconds
    }

    /// A fresh streaming smoother for one sequence, when temporal smoothing is on and some
    /// direction is regularised (`None`: the per-frame cages are final).
    pub fn smoother(&self) -> Option<FixedLag> {
        self.smooth
            .as_ref()
            .map(|s| FixedLag::new(s.strength.clone(), self.options.smoothing_lag))
    }

    /// The smoother's coordinates of a cage (m by 3): Wᵀ C.
    pub fn smoothed_coordinates(&self, cage: &[Point]) -> Vec<Point> {
        let Some(s) = &self.smooth else {
            return Vec::new();
        };
        (0..s.w.ncols())
            .map(|j| {
                let col = s.w.col(j);
                let mut o = [0.0; 3];
                for (i, c) in cage.iter().enumerate() {
                    o[0] += col[i] * c[0];
                    o[1] += col[i] * c[1];
                    o[2] += col[i] * c[2];
                }
                o
            })
            .collect()
    }

    /// Replaces a per-frame cage's smoothed coordinates `raw` (from
    /// [`CageFit::smoothed_coordinates`]) by `smoothed`: C += W (smoothed − raw).
    pub fn apply_smoothed(&self, cage: &mut [Point], raw: &[Point], smoothed: &[Point]) {
        let Some(s) = &self.smooth else {
            return;
        };
        for (j, (r, z)) in raw.iter().zip(smoothed).enumerate() {
            let col = s.w.col(j);
            let d = [z[0] - r[0], z[1] - r[1], z[2] - r[2]];
            for (i, c) in cage.iter_mut().enumerate() {
                c[0] += col[i] * d[0];
                c[1] += col[i] * d[1];
                c[2] += col[i] * d[2];
            }
        }
    }

    /// Cages of a whole sequence with the exact whole-sequence smoother (no lag limit): the
    /// per-frame cages of `frames`, then one banded solve over time per regularised direction.
    pub fn solve_sequence(&self, frames: &[&[Point]]) -> Vec<Vec<Point>> {
        let mut cages = self.solve_block(frames, None);
        if let Some(s) = &self.smooth {
            let raw: Vec<Vec<Point>> = cages.iter().map(|c| self.smoothed_coordinates(c)).collect();
            let mut z = raw.clone();
            crate::smooth::smooth_sequence(&mut z, &s.strength.resolve(&raw));
            for ((c, r), z) in cages.iter_mut().zip(&raw).zip(&z) {
                self.apply_smoothed(c, r, z);
            }
        }
        cages
    }

    /// The cage of one frame.
    ///
    /// * `frame`  n by 3 mesh vertex positions of this frame
    /// * `prev`   the previous frame's cage (m by 3), used by the temporal term; `None` uses the
    ///   rest cage
    ///
    /// Returns the m by 3 cage positions.
    ///
    /// # Panics
    /// If `frame` does not have the rest mesh's n vertices or `prev` the cage's m (a caller's
    /// bug: the pipeline checks every frame it reads and says which file is wrong).
    pub fn solve(&self, frame: &[Point], prev: Option<&[Point]>) -> Vec<Point> {
        self.check_lengths(frame.len(), prev);
        let k = match &self.factor {
            Factor::Dense(k) => k,
            Factor::Compact { .. } => {
                let mut cages = self.solve_block(&[frame], prev);
                return cages.pop().expect("one frame gives one cage");
            }
        };
        let m = self.cage_len();
        let mut y = vec![[0.0; 3]; m];
        // Column-major K: stream each column once, adding K[:, s] · M[row_s].
        for (s, &r) in self.rows.iter().enumerate() {
            let x = frame[r];
            let col = k.col(s);
            for (i, o) in y.iter_mut().enumerate() {
                let kk = col[i];
                o[0] += kk * x[0];
                o[1] += kk * x[1];
                o[2] += kk * x[2];
            }
        }
        self.finish(y, prev.unwrap_or(&self.rest_cage))
    }

    /// Adds the prior's part to the data part y = K M_S.
    fn finish(&self, mut y: Vec<Point>, prev: &[Point]) -> Vec<Point> {
        if let Some(e) = &self.e {
            add_product(&mut y, e, prev);
        }
        let mut c = y.clone();
        add_mat(&mut c, &self.d);
        let Some(prior) = self.prior.as_ref() else {
            return c;
        };
        for _ in 0..self.options.rotation_iterations {
            let rotated: Vec<Point> = (0..c.len())
                .map(|i| {
                    let r = local_rotation(&self.rest_cage, &c, &prior.ring[i], i);
                    mat_vec(&r, prior.delta0[i])
                })
                .collect();
            c.clone_from(&y);
            add_mat(&mut c, &prior.ridge);
            add_product(&mut c, &prior.hlt, &rotated);
        }
        c
    }

    /// H Q (m by m): how the cage moves when the prior's target moves from the rest cage C₀
    /// to T (C gains H Q (T − C₀)); `None` when no direction is regularised.
    pub fn prior_response(&self) -> Option<&Mat<f64>> {
        self.prior.as_ref().map(|p| &p.hq)
    }

    /// Cages of consecutive frames in one matrix product (faster than [`CageFit::solve`] per
    /// frame for many frames). `prev` is the cage before the first frame (`None`: rest cage).
    ///
    /// # Panics
    /// As [`CageFit::solve`], for any frame of the block.
    pub fn solve_block(&self, frames: &[&[Point]], prev: Option<&[Point]>) -> Vec<Vec<Point>> {
        for f in frames {
            self.check_lengths(f.len(), prev);
        }
        let b = frames.len();
        let ms = Mat::<f64>::from_fn(self.rows.len(), 3 * b, |s, c| {
            frames[c / 3][self.rows[s]][c % 3]
        });
        let y = match &self.factor {
            Factor::Dense(k) => crate::linalg::product(k, &ms), // m × 3b
            // G (Φᵀ M): the rows are every vertex, in order.
            Factor::Compact { g, phi } => crate::linalg::gram_apply(g, phi, &ms),
        };
        let m = self.cage_len();
        let mut cages: Vec<Vec<Point>> = Vec::with_capacity(b);
        for f in 0..b {
            let yf: Vec<Point> = (0..m)
                .map(|i| [y[(i, 3 * f)], y[(i, 3 * f + 1)], y[(i, 3 * f + 2)]])
                .collect();
            let last = match cages.last() {
                Some(c) => c.as_slice(),
                None => prev.unwrap_or(&self.rest_cage),
            };
            let c = self.finish(yf, last);
            cages.push(c);
        }
        cages
    }

    fn check_lengths(&self, frame_len: usize, prev: Option<&[Point]>) {
        assert_eq!(
            frame_len, self.mesh_len,
            "CageFit::solve: the frame has {frame_len} vertices, the rest mesh {}",
            self.mesh_len
        );
        if let Some(p) = prev {
            assert_eq!(
                p.len(),
                self.cage_len(),
                "CageFit::solve: the previous cage has {} vertices, the cage {}",
                p.len(),
                self.cage_len()
            );
        }
    }

    /// Number of mesh vertices n the solver expects per frame.
    pub fn mesh_len(&self) -> usize {
        self.mesh_len
    }

    /// Number of cage vertices m.
    pub fn cage_len(&self) -> usize {
        self.rest_cage.len()
    }

    /// True when the data term is kept as G (m × m) with Φ ([`FitFactor::Compact`], or
    /// [`FitFactor::Auto`] on a large Φ).
    pub fn is_compact(&self) -> bool {
        matches!(self.factor, Factor::Compact { .. })
    }
    /// The m square-maxvol handle rows (mesh vertex indices).
    pub fn handles(&self) -> &[usize] {
        &self.handles
    }
    /// The rows the data term fits.
    pub fn fitted_rows(&self) -> &[usize] {
        &self.rows
    }
    /// The options this solver was built with.
    pub fn options(&self) -> &FitOptions {
        &self.options
    }
    /// Singular values and the number of data-fixed directions.
    pub fn spectrum(&self) -> &FitSpectrum {
        &self.spectrum
    }
    /// Number of regularised (unstable) directions.
    pub fn regularised(&self) -> usize {
        self.cage_len() - self.spectrum.stable
    }
}

/// The rows the data term fits and the SVD of Φ at those rows.
struct Selected {
    /// S: the fitted mesh vertices, #S entries (every vertex, the handles, or k rows).
    rows: Vec<usize>,
    /// The m square-maxvol handle rows.
    handles: Vec<usize>,
    /// Thin SVD of Φ_S (#S by m), or its Σ and V alone.
    basis: Basis,
    /// Seconds spent in maxvol.
    handle_seconds: f64,
}

/// The SVD Φ_S = U Σ Vᵀ of the fitted rows as the factor needs it.
enum Basis {
    /// U #S by m, Σ m, V m by m (the dense factor).
    Full(Svd<f64>),
    /// Σ (m, largest first) and V (m by m) from maxvol's B, or a tiled QR of Φ when maxvol's LU
    /// start fails (the compact factor).
    Right { sigma: Vec<f64>, v: Mat<f64> },
}

impl Basis {
    fn sigma(&self) -> Vec<f64> {
        match self {
            Basis::Full(svd) => (0..svd.S().dim()).map(|i| svd.S()[i]).collect(),
            Basis::Right { sigma, .. } => sigma.clone(),
        }
    }

    fn v(&self) -> MatRef<'_, f64> {
        match self {
            Basis::Full(svd) => svd.V(),
            Basis::Right { v, .. } => v.as_ref(),
        }
    }
}

/// Whether the all-rows fit of an n by m Φ with singular values `sigma` takes the compact
/// factor; errors when it was asked for and the cage is too ill-conditioned for it.
fn compact_fits(sigma: &[f64], n: usize, options: &FitOptions) -> Result<bool> {
    let wanted = match options.factor {
        FitFactor::Dense => return Ok(false),
        FitFactor::Compact => true,
        FitFactor::Auto => n.saturating_mul(sigma.len()) >= COMPACT_MIN_ENTRIES,
    };
    let stable = split_directions(sigma, options.tau)?;
    let ratio = sigma[stable - 1] / sigma[0];
    if ratio >= COMPACT_MIN_RATIO {
        return Ok(wanted);
    }
    if options.factor == FitFactor::Compact {
        return Err(Error::Numerical(format!(
            "the compact factor divides by σ², but the smallest seen singular value of Φ is \
             {ratio:.2e} of the largest (below {COMPACT_MIN_RATIO:.0e}): raise tau or use the \
             dense factor"
        )));
    }
    Ok(false)
}

/// Step 1, select rows: the handles and fitted rows of `phi` (n by m) for `options.rows`, and
/// the SVD of Φ at the fitted rows.
fn select_rows(phi: MatRef<'_, f64>, options: &FitOptions) -> Result<Selected> {
    let (n, m) = (phi.nrows(), phi.ncols());
    let mv = MaxvolOptions {
        delta: options.maxvol_delta,
        ..MaxvolOptions::default()
    };
    let mut secs = 0.0;
    let (rows, handles, basis) = match options.rows {
        FitRows::AllVertices => {
            // Maxvol's B = Φ Φ[I]⁻¹ does not depend on the basis of Φ's columns, so it runs on
            // Φ itself: Φ's LU pivots start it a few swaps from the end (15 at 10k × 1000),
            // where those of the SVD's U take hundreds (300). A (nearly) rank-deficient Φ goes
            // through select_handles, whose error names the cage vertex at fault.
            let small = n.saturating_mul(m) < COMPACT_MIN_ENTRIES;
            let mut maxvol = None;
            let compact = if options.factor == FitFactor::Dense
                || (options.factor == FitFactor::Auto && small)
            {
                None
            } else {
                // Σ and V from maxvol's own B (Φ = B Φ[H]): one n m² product for BᵀB where a
                // QR of Φ costs 2.5 n m². A Φ whose LU start fails takes the tiled QR.
                let mut gram_secs = 0.0;
                let run = timed(&mut secs, || {
                    square_maxvol_with_b(phi, &mv, |b| timed(&mut gram_secs, || gram(b)))
                });
                secs -= gram_secs;
                let (sigma, v) = match run {
                    Ok((selection, g)) => {
                        let top = gather_rows(phi, &selection.rows);
                        let svd = right_svd_through(g.as_ref(), top.as_ref(), "Φ")?;
                        maxvol = Some(selection.rows);
                        svd
                    }
                    Err(_) => tall_right_svd(phi, "the fitted rows")?,
                };
                compact_fits(&sigma, n, options)?.then_some(Basis::Right { sigma, v })
            };
            let basis = match compact {
                Some(basis) => basis,
                None => Basis::Full(thin_svd(phi, "the fitted rows")?),
            };
            let sigma = basis.sigma();
            let handles = if sigma[m - 1] <= 1e-10 * sigma[0] {
                timed(&mut secs, || select_handles(phi, None, &mv))?.rows
            } else if let Some(rows) = maxvol {
                rows
            } else {
                timed(&mut secs, || square_maxvol(phi, &mv))?.rows
            };
            ((0..n).collect(), handles, basis)
        }
        FitRows::Handles => {
            let handles = timed(&mut secs, || select_handles(phi, None, &mv))?.rows;
            let svd = thin_svd(gather_rows(phi, &handles).as_ref(), "the fitted rows")?;
            (handles.clone(), handles, Basis::Full(svd))
        }
        FitRows::Rectangular(k) => {
            if k < m || k > n {
                return Err(Error::Invalid(format!(
                    "rectangular maxvol needs between m = {m} and n = {n} rows, got {k}"
                )));
            }
            let handles = timed(&mut secs, || select_handles(phi, None, &mv))?.rows;
            let rows = timed(&mut secs, || select_handles(phi, Some(k), &mv))?.rows;
            let svd = thin_svd(gather_rows(phi, &rows).as_ref(), "the fitted rows")?;
            (rows, handles, Basis::Full(svd))
        }
    };
    Ok(Selected {
        rows,
        handles,
        basis,
        handle_seconds: secs,
    })
}

/// Runs `f`, adding the seconds it took to `acc`.
fn timed<T>(acc: &mut f64, f: impl FnOnce() -> T) -> T {
    let t = std::time::Instant::now();
    let r = f();
    *acc += t.elapsed().as_secs_f64();
    r
}

/// Step 2, split: how many of the singular values σ (m, largest first) of the fitted rows are
/// seen by the data, σ_i >= τ σ₁.
fn split_directions(sigma: &[f64], tau: f64) -> Result<usize> {
    let s1 = sigma[0];
    if s1.is_nan() || s1 <= 0.0 {
        return Err(Error::Numerical("Φ is zero".into()));
    }
    Ok(sigma.iter().filter(|&&s| s >= tau * s1).count())
}

/// The regularised part of the affine map, when some directions are weakly seen.
struct Regularised {
    /// m by #S
    k: Mat<f64>,
    /// m by 3: the prior's offset for the rest cage's Laplacian coordinates.
    d: Mat<f64>,
    /// m by m: the temporal pull, when its weight is > 0.
    e: Option<Mat<f64>>,
    prior: Prior,
    smooth: Option<SmoothBasis>,
}

/// The normal matrix of the Laplacian prior ‖L (C − C₀)‖² + ε ‖C − C₀‖².
struct PriorNormal {
    /// L, m by m.
    l: Mat<f64>,
    /// Q = Lᵀ L + ε I, m by m.
    q: Mat<f64>,
    /// The mean diagonal of Lᵀ L: the prior's scale.
    scale: f64,
    /// ε = 1e-8 scale.
    eps: f64,
}

/// Step 3, prior: the cage Laplacian of `rest_cage` (m vertices) and its normal matrix.
fn prior_normal(rest_cage: &TriMesh, kind: LaplacianKind) -> Result<PriorNormal> {
    let m = rest_cage.vertices.len();
    let l = cage_laplacian(&rest_cage.vertices, &rest_cage.faces, kind)?;
    let mut q = l.transpose() * &l;
    let scale = (0..m).map(|i| q[(i, i)]).sum::<f64>() / m as f64;
    // A whisper of ‖C − C₀‖² keeps the prior definite when an unstable direction lies in
    // the Laplacian's null space (a translation).
    let eps = 1e-8 * scale;
    for i in 0..m {
        q[(i, i)] += eps;
    }
    Ok(PriorNormal { l, q, scale, eps })
}

/// The data term's map K and the prior's H, from one of the two splits.
struct Split {
    /// m by #S
    k: Mat<f64>,
    /// m by m: the prior's right-hand side (Lᵀ δ + ε C₀ + λ C_prev) to the cage.
    h: Mat<f64>,
    /// What H is multiplied by to give the temporal term E (λ hard, λ / μ soft).
    temporal_scale: f64,
    smooth: Option<SmoothBasis>,
}

/// Steps 3 to 5 when some direction is weakly seen: the prior, the soft or hard split, the
/// prior's offset and the temporal term.
///
/// * `phi_s`   #S by m fitted rows of Φ (read by the dense hard split only), `basis` their SVD,
///   `sigma` its m singular values
/// * `stable`  r, the number of seen directions (< m)
fn regularise(
    phi_s: Option<MatRef<'_, f64>>,
    basis: &Basis,
    sigma: &[f64],
    stable: usize,
    rest_cage: &TriMesh,
    options: &FitOptions,
) -> Result<Regularised> {
    let m = sigma.len();
    let prior = prior_normal(rest_cage, options.laplacian)?;
    let lambda = options.temporal * prior.scale;
    let split = match options.prior_weight {
        None => hard_split(phi_s, basis, sigma, stable, &prior.q, lambda)?,
        Some(wgt) => soft_split(basis, sigma, stable, &prior, lambda, wgt, options)?,
    };
    let h = &split.h;
    // Step 5, prior offset: D = H (Lᵀ L C₀ + ε C₀), kept as H Lᵀ and H ε C₀ for the
    // rotation-aware prior.
    let c0 = Mat::<f64>::from_fn(m, 3, |i, j| rest_cage.vertices[i][j]);
    let hlt = h * prior.l.transpose();
    let ridge = h * (&c0 * faer::Scale(prior.eps));
    let delta0m = &prior.l * &c0;
    let d = &hlt * &delta0m + &ridge;
    // Step 6, temporal term: the pull enters like the prior's right-hand side, scaled by λ/μ in
    // the soft split (H carries μ there) and by λ in the hard one.
    let e = (lambda > 0.0).then(|| h * faer::Scale(split.temporal_scale));
    Ok(Regularised {
        k: split.k,
        d,
        e,
        prior: Prior {
            hlt,
            ridge,
            delta0: (0..m)
                .map(|i| [delta0m[(i, 0)], delta0m[(i, 1)], delta0m[(i, 2)]])
                .collect(),
            ring: one_rings(m, &rest_cage.faces),
            hq: h * &prior.q,
        },
        smooth: split.smooth,
    })
}

/// Step 4, hard split: b = argmin prior given a, a = argmin data given b(a).
///
/// * `phi_s`   #S by m fitted rows (needed by the dense factor); `basis` their SVD (V m by m,
///   the first `stable` seen)
/// * `q`       m by m prior normal matrix; `lambda` the temporal weight
///
/// With the compact factor, A⁺ = (Aᵀ A)⁻¹ Aᵀ for A = Φ W, where Aᵀ A = Wᵀ V Σ² Vᵀ W is at
/// least Σ_s² (W's V_s part is the identity): K = W (Aᵀ A)⁻¹ Wᵀ Φᵀ, so G = W (Aᵀ A)⁻¹ Wᵀ.
fn hard_split(
    phi_s: Option<MatRef<'_, f64>>,
    basis: &Basis,
    sigma: &[f64],
    stable: usize,
    q: &Mat<f64>,
    lambda: f64,
) -> Result<Split> {
    use faer::linalg::solvers::Solve;
    let v = basis.v();
    let m = v.ncols();
    let vs = v.subcols(0, stable);
    let vu = v.subcols(stable, m - stable);
    let mut nmat = vu.transpose() * q * vu;
    for i in 0..m - stable {
        nmat[(i, i)] += lambda;
    }
    let ninv_vut = nmat.partial_piv_lu().solve(vu.transpose()); // (m−r) × m
    let g = &ninv_vut * q; // (m−r) × m
    let w = vs - vu * (&g * vs); // m × r
                                 // H maps the prior's right-hand side (Lᵀ δ + ε C₀ + λ C_prev) to the cage, after the data
                                 // term has absorbed what it sees of it.
    let vn = vu * &ninv_vut; // m × m
    let (k, h) = match basis {
        Basis::Full(_) => {
            let phi_s = phi_s.ok_or_else(|| {
                Error::Numerical("internal: the dense hard split needs the fitted rows".into())
            })?;
            let a = phi_s * &w; // |S| × r
            let apinv = thin_svd(a.as_ref(), "the stable fit")?.pseudoinverse(); // r × |S|
            let k = &w * &apinv; // m × |S|
            let h = &vn - &k * (phi_s * &vn);
            (k, h)
        }
        Basis::Right { .. } => {
            // P = Φᵀ Φ = V Σ² Vᵀ; G = W (Wᵀ P W)⁻¹ Wᵀ; H = Vn − G P Vn.
            let vs2 = Mat::<f64>::from_fn(m, m, |i, j| v[(i, j)] * sigma[j] * sigma[j]);
            let p = &vs2 * v.transpose();
            let ata = w.transpose() * &p * &w;
            let g = &w * ata.partial_piv_lu().solve(w.transpose());
            let h = &vn - &g * (&p * &vn);
            (g, h)
        }
    };
    Ok(Split {
        k,
        h,
        temporal_scale: lambda,
        smooth: None,
    })
}

/// Step 4, soft split: a from the data alone (a = Σ_s⁻¹ U_sᵀ M), b from data and prior together:
/// (Σ_u² + μ N + λ) b = Σ_u U_uᵀ M + μ V_uᵀ (Lᵀδ + εC₀ − Q V_s a) + λ V_uᵀ C_prev, with μ from the
/// prior weight `wgt`; also the smoother's basis when smoothing is on.
///
/// * `basis` the SVD of the #S by m fitted rows, `sigma` its m singular values, the first
///   `stable` seen
///
/// With the compact factor the data parts are m-wide (K = G Φᵀ): Σ_s⁻¹ U_sᵀ = Σ_s⁻² V_sᵀ Φᵀ
/// and Σ_u U_uᵀ = V_uᵀ Φᵀ, the latter with no division at all.
fn soft_split(
    basis: &Basis,
    sigma: &[f64],
    stable: usize,
    prior: &PriorNormal,
    lambda: f64,
    wgt: f64,
    options: &FitOptions,
) -> Result<Split> {
    use faer::linalg::solvers::Solve;
    if !(wgt.is_finite() && wgt > 0.0) {
        return Err(Error::Invalid(format!(
            "the prior weight must be finite and > 0, got {wgt}"
        )));
    }
    let m = sigma.len();
    let q = &prior.q;
    let v = basis.v();
    let vs = v.subcols(0, stable);
    let vu = v.subcols(stable, m - stable);
    let cut = options.tau * sigma[0];
    let mu = wgt * cut * cut / prior.scale;
    // ka = Σ_s⁻¹ U_sᵀ and su_ut = Σ_u U_uᵀ, (times Φᵀ on the right with the compact factor).
    let (ka, su_ut) = match basis {
        Basis::Full(svd) => {
            let u = svd.U();
            let fitted = u.nrows();
            let us = u.subcols(0, stable);
            let uu = u.subcols(stable, m - stable);
            (
                Mat::<f64>::from_fn(stable, fitted, |i, j| us[(j, i)] / sigma[i]),
                Mat::<f64>::from_fn(m - stable, fitted, |i, j| sigma[stable + i] * uu[(j, i)]),
            )
        }
        Basis::Right { .. } => (
            Mat::<f64>::from_fn(stable, m, |i, j| vs[(j, i)] / (sigma[i] * sigma[i])),
            vu.transpose().to_owned(),
        ),
    };
    let mut bmat = (vu.transpose() * q * vu) * faer::Scale(mu);
    for i in 0..m - stable {
        let su = sigma[stable + i];
        bmat[(i, i)] += su * su + lambda;
    }
    let blu = bmat.partial_piv_lu();
    let rhs = &su_ut - (vu.transpose() * q * vs * &ka) * faer::Scale(mu);
    let k = vs * &ka + vu * blu.solve(&rhs);
    let smooth = if options.smoothing > 0.0 {
        Some(smooth_basis(
            vs,
            vu,
            q,
            mu,
            sigma,
            options.smoothing,
            options.smoothing_rule,
        )?)
    } else {
        None
    };
    let h = vu * blu.solve(vu.transpose()) * faer::Scale(mu);
    Ok(Split {
        k,
        h,
        temporal_scale: lambda / mu,
        smooth,
    })
}

/// The temporal smoother's directions for the soft split: the per-frame energy in b is
/// (b − b*)ᵀ A (b − b*) with A = Σ_u² + μN; in A's eigenbasis the temporal term λ‖Δ²b‖²
/// (isotropic) separates.
///
/// * `vs` m by r seen and `vu` m by (m − r) weakly seen directions, `q` the m by m prior
///   normal matrix, `sigma` the m singular values
fn smooth_basis(
    vs: MatRef<'_, f64>,
    vu: MatRef<'_, f64>,
    q: &Mat<f64>,
    mu: f64,
    sigma: &[f64],
    smoothing: f64,
    rule: SmoothingRule,
) -> Result<SmoothBasis> {
    let (m, stable) = (sigma.len(), vs.ncols());
    let mut amat = (vu.transpose() * q * vu) * faer::Scale(mu);
    for i in 0..m - stable {
        let su = sigma[stable + i];
        amat[(i, i)] += su * su;
    }
    let eig = amat.self_adjoint_eigen(faer::Side::Lower).map_err(|e| {
        Error::Numerical(format!(
            "eigendecomposition of the regularised block failed: {e:?}"
        ))
    })?;
    // The data-fixed directions a = Σ_s⁻¹U_sᵀM carry energy σ_i²(a_i − a_i*)²: they are
    // smoothed too (weakly: λ/σ_i²), since on a loose cage part of the jitter is theirs. The
    // coupling of b* to a is left out.
    let s1 = sigma[0];
    let lam_t = smoothing * s1 * s1;
    let strength = match rule {
        SmoothingRule::Fixed => Strength::Fixed(
            (0..stable)
                .map(|i| lam_t / (sigma[i] * sigma[i]))
                .chain((0..m - stable).map(|j| lam_t / eig.S()[j].max(f64::MIN_POSITIVE)))
                .collect(),
        ),
        SmoothingRule::Estimated => Strength::Estimated {
            scale: smoothing,
            from: stable,
            directions: m,
        },
    };
    let wu = vu * eig.U();
    let w = Mat::<f64>::from_fn(m, m, |i, j| {
        if j < stable {
            vs[(i, j)]
        } else {
            wu[(i, j - stable)]
        }
    });
    Ok(SmoothBasis { w, strength })
}

/// x += A p for m × m A and m × 3 p.
fn add_product(x: &mut [Point], a: &Mat<f64>, p: &[Point]) {
    for (j, pj) in p.iter().enumerate() {
        let col = a.col(j);
        for (i, o) in x.iter_mut().enumerate() {
            let v = col[i];
            o[0] += v * pj[0];
            o[1] += v * pj[1];
            o[2] += v * pj[2];
        }
    }
}

fn add_mat(x: &mut [Point], a: &Mat<f64>) {
    for (i, o) in x.iter_mut().enumerate() {
        o[0] += a[(i, 0)];
        o[1] += a[(i, 1)];
        o[2] += a[(i, 2)];
    }
}

/// Rotation of vertex i's one-ring from the rest cage to `cage`.
fn local_rotation(rest: &[Point], cage: &[Point], ring: &[usize], i: usize) -> Mat3 {
    let mut s = [[0.0; 3]; 3];
    for &j in ring {
        let (e, e0) = (sub(cage[j], cage[i]), sub(rest[j], rest[i]));
        for a in 0..3 {
            for b in 0..3 {
                s[a][b] += e[a] * e0[b];
            }
        }
    }
    closest_rotation(s)
}

/// Neighbours of every vertex of a triangle mesh, sorted.
fn one_rings(m: usize, faces: &[[usize; 3]]) -> Vec<Vec<usize>> {
    let mut ring = vec![Vec::new(); m];
    for f in faces {
        for c in 0..3 {
            ring[f[c]].push(f[(c + 1) % 3]);
            ring[f[c]].push(f[(c + 2) % 3]);
        }
    }
    for r in &mut ring {
        r.sort_unstable();
        r.dedup();
    }
    ring
}

/// 2-norm condition number σ_max / σ_min (infinite for a singular matrix).
///
/// ```
/// assert_eq!(cager::fit::condition_number(&[4.0, 2.0, 0.5]), 8.0);
/// assert!(cager::fit::condition_number(&[1.0, 0.0]).is_infinite());
/// ```
pub fn condition_number(sigma: &[f64]) -> f64 {
    match (sigma.first(), sigma.last()) {
        (Some(&hi), Some(&lo)) if lo > 0.0 => hi / lo,
        _ => f64::INFINITY,
    }
}
