//! Φ kept to its K largest coordinates per row, for decoding and viewing large captures: n·K
//! numbers instead of n·m, built row by row without ever holding the dense Φ.
//!
//! Dropping coordinates alone would break Φ's affine precision (rows summing to 1 and
//! reproducing their rest point), so a rigid motion of the whole cage would already move the
//! mesh off. Each kept row is therefore corrected, by the least change in the 2-norm, to carry
//! the dense row's zeroth and first moments over the rest cage:
//!
//! ```text
//! for each mesh vertex i (rest position p, dense row φ):
//!     K      ← the K columns of largest |φ_j| (ties: lower j)
//!     X_j    ← (C⁰_j − p) / s                        s: the rest cage's diagonal
//!     r₀, r₁ ← Σ_{j∉K} φ_j,  Σ_{j∉K} φ_j X_j          moments the dropped columns carried
//!     g      ← mean of X_j over K;  Y_j ← X_j − g;  S ← Σ_K Y_j Y_jᵀ
//!     t      ← r₁ − r₀ g
//!     w_j    ← φ_j + r₀/K + Y_j · S⁺ t               (j ∈ K; S⁺ drops eigenvalues < CUT·λ_max)
//!     ℓ_i    ← Σ_{j∉K} |φ_j| + Σ_K |w_j − φ_j|        the row's change, in the 1-norm
//!     q_i    ← s |t − S S⁺ t|                        first moment left unmatched (0 unless S
//!                                                    is near singular: K vertices coplanar)
//! ```
//!
//! The sum is then matched exactly and the first moment up to `q_i`, so for any cage C written
//! as C_j = A C⁰_j + τ + ρ_j (A, τ: the least-squares affine map of the rest cage onto C):
//!
//! ```text
//! |(Φ_K C)_i − (Φ C)_i| ≤ ‖A‖₂ q_i + ℓ_i max_j |ρ_j|
//! ```
//!
//! exact under any affine motion of the cage, and bounded by how far the cage bends.
//! [`TopK::bound`] evaluates it per cage without the dense Φ.
//!
//! [`Weights::Fitted`] instead refits the kept weights by least squares to a set of cages (the
//! decoded file's own), keeping the row's sum: 3-9x smaller RMS gaps on those cages (BENCHMARKS.md
//! "Top-K and f32 Φ"), and the same bound, its `q_i` then measured rather than zero.

use super::{CageCoordinates, Coordinates, MeanValueCage};
use crate::geom::{self, symmetric_eigen3, Mat3};
use crate::linalg::CageProduct;
use crate::{Error, Point, Result};
use faer::MatRef;

/// Eigenvalues of the kept vertices' scatter S below `CUT` × its largest are not inverted: there
/// the first moment is left unmatched (and counted in `q_i`) rather than matched by large weights.
const CUT: f64 = 1e-6;

/// Rows per parallel work item of the product.
const CHUNK: usize = 1024;

/// Φ with K coordinates per row, the kept weights chosen by [`Weights`] (keeping the dense row's
/// moments, or refitted to a set of cages), with what bounds its error.
#[derive(Clone, Debug)]
pub struct TopK {
    n: usize,
    m: usize,
    k: usize,
    /// n × K column indices, row-major, increasing within a row.
    cols: Vec<u32>,
    /// n × K weights, row-major.
    weights: Vec<f64>,
    /// Per row, ℓ_i: the 1-norm of the change from the dense row.
    change: Vec<f64>,
    /// Per row, q_i: the first moment left unmatched (a length).
    moment: Vec<f64>,
    /// The rest cage, m by 3: the bound measures each cage against it.
    rest_cage: Vec<Point>,
}

/// How the K kept weights of a row are chosen.
#[derive(Clone, Copy, Debug)]
pub enum Weights<'a> {
    /// The least change that keeps the dense row's sum and first moment (module documentation):
    /// exact under affine motions of the cage, whatever the cage.
    Moments,
    /// Least squares against the dense product over these cages (each m by 3) and the rest
    /// cage, with the dense row's sum kept: the smallest gap on the cages one decodes.
    Fitted(&'a [Vec<Point>]),
}

/// Σ over the fitted cages (and the rest cage) of C̃ C̃ᵀ, C̃ each cage less its centroid: m × m.
struct Gram {
    m: usize,
    g: Vec<f64>,
}

/// The ridge toward the dense weights in [`Weights::Fitted`], relative to the mean diagonal of
/// the kept block of the Gram matrix.
const RIDGE: f64 = 1e-6;

impl Gram {
    fn of(weights: Weights<'_>, rest_cage: &[Point]) -> Result<Option<Gram>> {
        let Weights::Fitted(cages) = weights else {
            return Ok(None);
        };
        let m = rest_cage.len();
        if let Some((k, c)) = cages.iter().enumerate().find(|(_, c)| c.len() != m) {
            return Err(Error::Invalid(format!(
                "top-K Φ: fitted cage {k} has {} vertices, the rest cage {m}",
                c.len()
            )));
        }
        let all: Vec<&[Point]> = std::iter::once(rest_cage)
            .chain(cages.iter().map(|c| c.as_slice()))
            .collect();
        let means: Vec<Point> = all.iter().map(|c| centroid(c)).collect();
        let c = faer::Mat::<f64>::from_fn(m, 3 * all.len(), |j, col| {
            all[col / 3][j][col % 3] - means[col / 3][col % 3]
        });
        let g = crate::linalg::dense(|| &c * c.transpose());
        Ok(Some(Gram {
            m,
            g: (0..m * m).map(|x| g[(x / m, x % m)]).collect(),
        }))
    }

    /// Weights on the kept columns: min Σ_f |w·C̃_f − φ·C̃_f|² + μ|w − φ_K|², Σ w = Σ φ;
    /// `None` when the system cannot be solved (non-finite cages).
    fn fit(&self, row: &[f64], kept: &[u32]) -> Option<Vec<f64>> {
        use faer::linalg::solvers::Solve;
        let k = kept.len();
        let g = |a: u32, b: u32| self.g[a as usize * self.m + b as usize];
        let trace = kept.iter().map(|&j| g(j, j)).sum::<f64>() / k as f64;
        let mu = RIDGE * trace.max(f64::MIN_POSITIVE);
        let h = faer::Mat::<f64>::from_fn(k, k, |a, b| {
            g(kept[a], kept[b]) + if a == b { mu } else { 0.0 }
        });
        let rhs = faer::Mat::<f64>::from_fn(k, 2, |a, col| {
            if col == 1 {
                return 1.0;
            }
            let ja = kept[a] as usize;
            let gr = &self.g[ja * self.m..(ja + 1) * self.m];
            gr.iter().zip(row).map(|(x, y)| x * y).sum::<f64>() + mu * row[ja]
        });
        let llt = h.llt(faer::Side::Lower).ok()?;
        let x = llt.solve(&rhs);
        let sigma: f64 = row.iter().sum();
        let (s0, s1) = (0..k).fold((0.0, 0.0), |(a, b), i| (a + x[(i, 0)], b + x[(i, 1)]));
        let w: Vec<f64> = (0..k)
            .map(|i| x[(i, 0)] + x[(i, 1)] * (sigma - s0) / s1)
            .collect();
        w.iter().all(|v| v.is_finite()).then_some(w)
    }
}

/// One kept row: K columns, their weights, ℓ and q.
struct KeptRow {
    cols: Vec<u32>,
    weights: Vec<f64>,
    change: f64,
    moment: f64,
}

impl TopK {
    /// Top-K mean value coordinates of `points`, computed row by row (memory n·K, never n·m).
    ///
    /// * `cage`       the prepared rest cage (m vertices)
    /// * `rest_cage`  m by 3, the same cage's vertices
    /// * `points`     n by 3 rest positions
    /// * `k`          coordinates kept per row (1..; clamped to m, where the rows are exact)
    pub fn mean_value(
        cage: &MeanValueCage,
        rest_cage: &[Point],
        points: &[Point],
        k: usize,
        weights: Weights<'_>,
    ) -> Result<TopK> {
        let keeper = Keeper::new(rest_cage, cage.num_vertices(), k, weights)?;
        let rows = cage.map_rows(points, |i, row| keeper.keep(row, points[i]))?;
        Ok(keeper.assemble(rows))
    }

    /// Top-K of a dense Φ (any linear coordinates).
    ///
    /// * `phi`        n by m coordinates
    /// * `rest_cage`  m by 3 rest cage vertices
    /// * `points`     n by 3 rest positions (Φ's rows)
    /// * `k`          coordinates kept per row (1..; clamped to m)
    pub fn from_dense(
        phi: MatRef<'_, f64>,
        rest_cage: &[Point],
        points: &[Point],
        k: usize,
        weights: Weights<'_>,
    ) -> Result<TopK> {
        if points.len() != phi.nrows() {
            return Err(Error::Invalid(format!(
                "top-K Φ: {} points for {} rows of Φ",
                points.len(),
                phi.nrows()
            )));
        }
        let keeper = Keeper::new(rest_cage, phi.ncols(), k, weights)?;
        let rows = crate::par_map_in_order(0..points.len(), |i| {
            let row: Vec<f64> = phi.row(i).iter().copied().collect();
            Ok::<_, Error>(keeper.keep(&row, points[i]))
        })?;
        Ok(keeper.assemble(rows))
    }

    /// Number of rows n.
    pub fn nrows(&self) -> usize {
        self.n
    }

    /// Number of cage vertices m.
    pub fn ncols(&self) -> usize {
        self.m
    }

    /// Coordinates kept per row K.
    pub fn k(&self) -> usize {
        self.k
    }

    /// Row i's K column indices (increasing) and weights.
    pub fn row(&self, i: usize) -> (&[u32], &[f64]) {
        let r = i * self.k..(i + 1) * self.k;
        (&self.cols[r.clone()], &self.weights[r])
    }

    /// Per row, ℓ_i = ‖sparse row − dense row‖₁ (n values).
    pub fn change(&self) -> &[f64] {
        &self.change
    }

    /// Per row, q_i: the rest-cage first moment the sparse row leaves unmatched (n lengths).
    pub fn moment(&self) -> &[f64] {
        &self.moment
    }

    /// Mesh Φ_K C of one cage (m by 3) → n by 3; errors when the cage has other than m vertices.
    pub fn apply(&self, cage: &[Point]) -> Result<Vec<Point>> {
        use rayon::prelude::*;
        self.check_cage(cage)?;
        let mut out = vec![[0.0; 3]; self.n];
        out.par_chunks_mut(CHUNK)
            .enumerate()
            .for_each(|(ci, chunk)| {
                for (r, x) in chunk.iter_mut().enumerate() {
                    let (cols, w) = self.row(ci * CHUNK + r);
                    let mut acc = [0.0; 3];
                    for (&j, &wj) in cols.iter().zip(w) {
                        let c = cage[j as usize];
                        acc[0] += wj * c[0];
                        acc[1] += wj * c[1];
                        acc[2] += wj * c[2];
                    }
                    *x = acc;
                }
            });
        Ok(out)
    }

    /// Bound on max_i |(Φ_K C)_i − (Φ C)_i| for the cage C (m by 3), in C's units: ‖A‖₂ q_i +
    /// ℓ_i max_j |ρ_j| at its largest (module documentation). 0 for an affine image of the rest
    /// cage up to rounding.
    pub fn bound(&self, cage: &[Point]) -> Result<f64> {
        self.check_cage(cage)?;
        let (a_norm, bend) = affine_departure(&self.rest_cage, cage);
        Ok(self
            .change
            .iter()
            .zip(&self.moment)
            .map(|(&l, &q)| a_norm * q + l * bend)
            .fold(0.0, f64::max))
    }

    /// Bytes held by the indices and weights (the per-row bound terms and the rest cage aside).
    pub fn bytes(&self) -> usize {
        self.cols.len() * 4 + self.weights.len() * 8
    }

    fn check_cage(&self, cage: &[Point]) -> Result<()> {
        if cage.len() != self.m {
            return Err(Error::Invalid(format!(
                "top-K Φ: cage has {} vertices, Φ has {} columns",
                cage.len(),
                self.m
            )));
        }
        Ok(())
    }
}

impl CageProduct for TopK {
    fn name(&self) -> String {
        format!("CPU, top-{} Φ", self.k)
    }

    fn vertex_count(&self) -> usize {
        self.n
    }

    fn reconstruct(&self, cages: &[Vec<Point>]) -> Result<Vec<Vec<Point>>> {
        cages.iter().map(|c| self.apply(c)).collect()
    }
}

/// What every row of one [`TopK`] is kept with: the rest cage and its diagonal s, m, K and the
/// refit's Gram matrix.
struct Keeper<'a> {
    rest_cage: &'a [Point],
    m: usize,
    k: usize,
    s: f64,
    gram: Option<Gram>,
}

impl<'a> Keeper<'a> {
    /// Checks the arguments (m columns of Φ, K ≥ 1, clamped to m) and prepares the refit.
    fn new(rest_cage: &'a [Point], m: usize, k: usize, weights: Weights<'_>) -> Result<Self> {
        crate::parallel::fix_linear_algebra_parallelism();
        if rest_cage.len() != m {
            return Err(Error::Invalid(format!(
                "top-K Φ: the rest cage has {} vertices, Φ has {m} columns",
                rest_cage.len()
            )));
        }
        if k == 0 || m == 0 {
            return Err(Error::Invalid(format!(
                "top-K Φ: K = {k} with {m} cage vertices: K must be at least 1"
            )));
        }
        let s = crate::mesh::bounding_box_diagonal(rest_cage);
        Ok(Keeper {
            rest_cage,
            m,
            k: k.min(m),
            s: if s > 0.0 { s } else { 1.0 },
            gram: Gram::of(weights, rest_cage)?,
        })
    }

    /// One row (dense φ, rest position p) kept to K columns (the module's pseudocode), with its
    /// ℓ and q measured from the weights, whichever rule chose them.
    fn keep(&self, row: &[f64], p: Point) -> KeptRow {
        let (m, k, s) = (self.m, self.k, self.s);
        let mut order: Vec<u32> = (0..m as u32).collect();
        let by_size = |a: &u32, b: &u32| {
            row[*b as usize]
                .abs()
                .total_cmp(&row[*a as usize].abs())
                .then(a.cmp(b))
        };
        if k < m {
            order.select_nth_unstable_by(k - 1, by_size);
        }
        let (kept, dropped) = order.split_at_mut(k);
        kept.sort_unstable();
        let x = |j: u32| geom::scale(geom::sub(self.rest_cage[j as usize], p), 1.0 / s);
        // Refitted weights; where they cannot be solved, the moment-keeping ones.
        let weights = self
            .gram
            .as_ref()
            .and_then(|g| g.fit(row, kept))
            .unwrap_or_else(|| moment_weights(row, kept, dropped, &x));
        // The change δ = w − φ on K, −φ off K: its 1-norm and its first moment.
        let (mut change, mut first) = (0.0, [0.0; 3]);
        for &j in dropped.iter() {
            let f = row[j as usize];
            change += f.abs();
            first = geom::sub(first, geom::scale(x(j), f));
        }
        for (&j, &w) in kept.iter().zip(&weights) {
            let d = w - row[j as usize];
            change += d.abs();
            first = geom::add(first, geom::scale(x(j), d));
        }
        KeptRow {
            cols: kept.to_vec(),
            weights,
            change,
            moment: s * geom::norm(first),
        }
    }

    fn assemble(self, rows: Vec<KeptRow>) -> TopK {
        let (n, k) = (rows.len(), self.k);
        let mut t = TopK {
            n,
            m: self.m,
            k,
            cols: Vec::with_capacity(n * k),
            weights: Vec::with_capacity(n * k),
            change: Vec::with_capacity(n),
            moment: Vec::with_capacity(n),
            rest_cage: self.rest_cage.to_vec(),
        };
        for r in rows {
            t.cols.extend(r.cols);
            t.weights.extend(r.weights);
            t.change.push(r.change);
            t.moment.push(r.moment);
        }
        t
    }
}

/// The kept weights that keep the dense row's sum and first moment by the least change (the
/// module's pseudocode); `x(j)` is cage vertex j's scaled offset X_j.
fn moment_weights(
    row: &[f64],
    kept: &[u32],
    dropped: &[u32],
    x: &impl Fn(u32) -> Point,
) -> Vec<f64> {
    // Moments the dropped columns carried.
    let (mut r0, mut r1) = (0.0, [0.0; 3]);
    for &j in dropped {
        let f = row[j as usize];
        r0 += f;
        r1 = geom::add(r1, geom::scale(x(j), f));
    }
    // Centred kept positions, their scatter, and the first moment still to be carried.
    let kf = kept.len() as f64;
    let g = kept.iter().fold([0.0; 3], |acc, &j| {
        geom::add(acc, geom::scale(x(j), 1.0 / kf))
    });
    let y: Vec<Point> = kept.iter().map(|&j| geom::sub(x(j), g)).collect();
    let mut scatter: Mat3 = [[0.0; 3]; 3];
    for v in &y {
        for a in 0..3 {
            for b in 0..3 {
                scatter[a][b] += v[a] * v[b];
            }
        }
    }
    let t = geom::sub(r1, geom::scale(g, r0));
    let (lam, vecs) = symmetric_eigen3(scatter);
    let mut z = [0.0; 3];
    for l in 0..3 {
        if lam[l] > CUT * lam[0] && lam[l] > 0.0 {
            let v = [vecs[0][l], vecs[1][l], vecs[2][l]];
            z = geom::add(z, geom::scale(v, geom::dot(v, t) / lam[l]));
        }
    }
    kept.iter()
        .zip(&y)
        .map(|(&j, yj)| row[j as usize] + r0 / kf + geom::dot(*yj, z))
        .collect()
}

/// The mean of `points` (#P ≥ 1 by 3).
fn centroid(points: &[Point]) -> Point {
    let w = 1.0 / points.len() as f64;
    points
        .iter()
        .fold([0.0; 3], |a, &p| geom::add(a, geom::scale(p, w)))
}

/// How far `cage` is from an affine image of `rest` (both m by 3): (‖A‖₂, max_j |ρ_j|) for the
/// least-squares affine map C_j ≈ A C⁰_j + τ, ρ_j its residuals.
pub fn affine_departure(rest: &[Point], cage: &[Point]) -> (f64, f64) {
    let m = rest.len().min(cage.len());
    if m == 0 {
        return (0.0, 0.0);
    }
    let (c0, c1) = (centroid(&rest[..m]), centroid(&cage[..m]));
    let (mut g, mut h): (Mat3, Mat3) = ([[0.0; 3]; 3], [[0.0; 3]; 3]);
    for (p0, p1) in rest.iter().zip(cage) {
        let (u, v) = (geom::sub(*p0, c0), geom::sub(*p1, c1));
        for a in 0..3 {
            for b in 0..3 {
                g[a][b] += u[a] * u[b];
                h[a][b] += v[a] * u[b];
            }
        }
    }
    // A = H G⁻¹; a flat or degenerate rest cage (G singular) falls back to the translation alone.
    let a = geom::inverse(&g)
        .map(|gi| geom::mat_mul(&h, &gi))
        .unwrap_or([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    let ata = geom::mat_mul(&geom::transpose(&a), &a);
    let a_norm = symmetric_eigen3(ata).0[0].max(0.0).sqrt();
    let bend = rest
        .iter()
        .zip(cage)
        .map(|(p0, p1)| {
            let img = geom::add(geom::mat_vec(&a, geom::sub(*p0, c0)), c1);
            geom::norm(geom::sub(*p1, img))
        })
        .fold(0.0, f64::max);
    (a_norm, bend)
}

/// Mesh vertices whose dense rows [`TopK::for_cages`] measures the gap on (every ⌈n / SAMPLE⌉-th).
const SAMPLE: usize = 1024;

/// What a [`TopK`] costs on a set of cages; gaps are % of the rest mesh's diagonal, over every
/// cage.
#[derive(serde::Serialize, Debug, Clone, PartialEq)]
pub struct TopKReport {
    pub k: usize,
    /// Bytes of the kept indices and weights, and of the dense f64 Φ they stand for.
    pub bytes: usize,
    pub dense_bytes: usize,
    /// Vertices whose dense rows were computed to measure the gap.
    pub sampled_vertices: usize,
    pub gap_max_percent: f64,
    pub gap_rms_percent: f64,
    /// The a-priori bound ([`TopK::bound`]) over every vertex and cage.
    pub bound_percent: f64,
}

impl std::fmt::Display for TopKReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "top-{} Φ ({:.1} MB instead of {:.1} MB): gap to the dense Φ·C on {} sampled vertices \
             max {:.3} %, RMS {:.4} % of the diagonal; bound on every vertex {:.2} %",
            self.k,
            self.bytes as f64 / 1e6,
            self.dense_bytes as f64 / 1e6,
            self.sampled_vertices,
            self.gap_max_percent,
            self.gap_rms_percent,
            self.bound_percent
        )
    }
}

impl TopK {
    /// Top-K Φ of `points` (n by 3) in `rest_cage` under `coords`, its weights refitted to
    /// `cages` (F, m by 3 each; [`Weights::Fitted`]), and what it costs on them: the gap
    /// measured on the dense rows of about [`SAMPLE`] evenly spaced vertices, and the bound.
    /// Mean value rows are computed one at a time (memory n·K); other coordinates densely once.
    pub fn for_cages(
        coords: Coordinates,
        rest_cage: &crate::TriMesh,
        points: &[Point],
        cages: &[Vec<Point>],
        k: usize,
    ) -> Result<(TopK, TopKReport)> {
        if k == 0 {
            return Err(Error::Invalid(format!(
                "top-K Φ: K = {k}: keep at least 1 coordinate per vertex"
            )));
        }
        let (cv, cf) = (&rest_cage.vertices, &rest_cage.faces);
        let n = points.len();
        let sample: Vec<usize> = (0..n).step_by(n.div_ceil(SAMPLE).max(1)).collect();
        let (top, rows) = match coords {
            Coordinates::MeanValue => {
                let mvc = MeanValueCage::new(cv, cf)?;
                let top = TopK::mean_value(&mvc, cv, points, k, Weights::Fitted(cages))?;
                let at: Vec<Point> = sample.iter().map(|&i| points[i]).collect();
                (top, mvc.map_rows(&at, |_, row| row.to_vec())?)
            }
            other => {
                let phi = other.compute(cv, cf, points)?;
                let top = TopK::from_dense(phi.as_ref(), cv, points, k, Weights::Fitted(cages))?;
                let rows = sample
                    .iter()
                    .map(|&i| (0..phi.ncols()).map(|j| phi[(i, j)]).collect())
                    .collect();
                (top, rows)
            }
        };
        let (mut max, mut sq, mut bound) = (0.0f64, 0.0, 0.0f64);
        for c in cages {
            bound = bound.max(top.bound(c)?);
            for (&i, row) in sample.iter().zip(&rows) {
                let (cols, w) = top.row(i);
                let mut d = [0.0; 3];
                for (phi, cj) in row.iter().zip(c) {
                    d = geom::sub(d, geom::scale(*cj, *phi));
                }
                for (&j, &wj) in cols.iter().zip(w) {
                    d = geom::add(d, geom::scale(c[j as usize], wj));
                }
                let d2 = geom::dot(d, d);
                max = max.max(d2.sqrt());
                sq += d2;
            }
        }
        let pct = 100.0 / crate::mesh::bounding_box_diagonal(points);
        let count = (sample.len() * cages.len()).max(1) as f64;
        let report = TopKReport {
            k: top.k(),
            bytes: top.bytes(),
            dense_bytes: n * cv.len() * 8,
            sampled_vertices: sample.len(),
            gap_max_percent: max * pct,
            gap_rms_percent: (sq / count).sqrt() * pct,
            bound_percent: bound * pct,
        };
        Ok((top, report))
    }
}
