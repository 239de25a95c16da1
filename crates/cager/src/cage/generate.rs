//! Automatic cage generation: [`generate_cage`] builds a cage around a mesh and
//! [`generate_cage_for_animation`] one placed for a motion, each held to the checks of
//! [`super::quality`].

use std::time::Instant;

use super::offset_box::offset_box;
use super::options::CageOptions;
use super::quality::{accept, measure_cage, CageQuality};
use super::voxel_hull::{
    first_grid_closing_cells, follows_offset_surface, hull, remove_unseen_vertices, separates,
    starts_at_finest_grid, Closing, HullOutcome, HullParams, Separation, Voxels, FINE_START_CELLS,
    PLANE_LIFT_CELLS,
};
use crate::geom::{norm, sub};
use crate::mesh::bounding_box;
use crate::{Error, Point, Result, TriMesh};
use faer::Mat;

/// A closed, outward cage around `mesh` with about `options.vertices` vertices at about
/// `options.offset` from it, checked.
///
/// Inputs:
///   mesh     #V by 3 vertices, #F by 3 triangles; may be open, have holes and several pieces
///   options  the vertex count, offset and acceptance thresholds
/// Outputs:
///   cage     #C by 3 vertices and triangles
///   quality  every measurement of [`super::cage_quality`]
/// Errors: [`Error::Invalid`] for an empty mesh, non-finite coordinates, bad indices, a vertex
///   count below 4 or above the mesh's, a non-positive or non-finite offset;
///   [`Error::CageRefused`] with the cage's measurements and every failed check if the cage built
///   does not pass them.
///
/// Strategy (voxels, because they work for any input, open or not, and nothing can stall):
/// ```text
/// for closing in CLOSINGS (0: none), until the genus is allowed:
///     solid = voxel offset of the mesh (voxels half the offset; holes, insides filled),
///             closed by `closing` and opened again but at the plugs of the handles
///     cage  = its surface, quadric collapses each checked (enclosure, clearance, angles,
///             no intersection), then moved towards the mesh down to the offset
/// at loose offsets, built beside it: the same with facing parts (legs) separated, kept if
///     it passes with twice the accepted Φ column ratio and lies nearer the mesh
/// cage vertices the mesh barely sees (small Φ column): collapsed away
/// targets of about 8 vertices: the offset box, if nearer the count
/// accept: every check of `options`, or Error::CageRefused
/// ```
pub fn generate_cage(mesh: &TriMesh, options: &CageOptions) -> Result<(TriMesh, CageQuality)> {
    validate_request(mesh, options)?;
    let t0 = Instant::now();
    let Built {
        cage, mut quality, ..
    } = build_cage(mesh, options, &[], 0.0, None, PLANE_LIFT_CELLS)?;
    quality.seconds_build = t0.elapsed().as_secs_f64() - quality.seconds_check;
    accept(cage, quality, options)
}

/// [`generate_cage`] for a mesh that moves: a cage around the rest frame, with every guarantee
/// of [`generate_cage`], whose vertices sit where the animation needs them.
///
/// Strategy (the trial fits are least squares with Φ of `options.coords`: what the cage's
/// deformations can hold, whatever the regularisation of the real fit):
/// ```text
/// best = generate_cage's cage, its trial fit on `frames`; e = per-vertex RMS errors
/// at tight offsets: the same cage a quarter voxel farther out gives e (and is kept if better)
/// for attempt in SEARCH:
///     Weighted { grid, .. }: a decimation from `grid` where a collapse costs its quadric
///         error × 1 + min((e / e_rms)², cap), caps ∞ then 16 until the cage passes
///     Reweighted: the best weighted cage again, its own errors added to its weights
///     keep the cage if it passes every check and is better() (smaller trial-fit RMS)
/// ```
/// so the result is never worse on `frames` than [`generate_cage`]'s.
///
/// Inputs:
///   mesh     #V by 3 rest vertices, #F by 3 triangles
///   frames   K frames, each #V by 3 positions of the same vertices, the rest frame not needed
///            (a dozen evenly spaced ones are enough: [`motion_frame_indices`]); empty: the same
///            as [`generate_cage`]
///   options  as for [`generate_cage`]
/// Outputs: as for [`generate_cage`], with [`CageQuality::trial_fit_rms`] set.
/// Errors: as for [`generate_cage`], and [`Error::Invalid`] naming the frame whose vertex count
///   differs from the mesh's or that has a non-finite coordinate.
pub fn generate_cage_for_animation(
    mesh: &TriMesh,
    frames: &[Vec<Point>],
    options: &CageOptions,
) -> Result<(TriMesh, CageQuality)> {
    validate_request(mesh, options)?;
    for (k, f) in frames.iter().enumerate() {
        if f.len() != mesh.vertices.len() {
            return Err(Error::Invalid(format!(
                "cage generation: animation frame {k} has {} vertices, expected {} (the rest \
                 mesh's)",
                f.len(),
                mesh.vertices.len()
            )));
        }
        if let Some(v) = f.iter().position(|p| !p.iter().all(|x| x.is_finite())) {
            return Err(Error::Invalid(format!(
                "cage generation: animation frame {k}, vertex {v} has a non-finite coordinate"
            )));
        }
    }
    let t0 = Instant::now();
    // The cage of `generate_cage`, the one to beat.
    let Built {
        cage,
        mut quality,
        phi,
        mut closing,
        ..
    } = build_cage(mesh, options, &[], 0.0, None, PLANE_LIFT_CELLS)?;
    let phi = match phi {
        Some(phi) if !frames.is_empty() && quality.failures(options).is_empty() => phi,
        _ => {
            quality.seconds_build = t0.elapsed().as_secs_f64() - quality.seconds_check;
            return accept(cage, quality, options);
        }
    };
    let (mut first_rms, mut error) = trial_fit_error(mesh, &phi, frames);
    quality.trial_fit_rms = Some(first_rms);
    let mut search = Search {
        mesh,
        frames,
        options,
        best: (cage, quality),
        winner: None,
    };
    // A fit already exact to rounding (a static "animation") has nothing to weigh.
    let weigh = !(first_rms.is_nan() || first_rms <= EXACT_RMS);
    if weigh && follows_offset_surface(mesh, options.offset) {
        // The weights come from the errors of the same cage a quarter voxel farther out, where
        // the weighted cages are built (see ANIMATION_PLANE_LIFT_CELLS); it is kept itself if it
        // fits better. (At looser offsets the lift changes nothing.)
        let lifted = build_cage(mesh, options, &[], 0.0, None, ANIMATION_PLANE_LIFT_CELLS)?;
        if let Some(phi) = lifted
            .phi
            .as_ref()
            .filter(|_| lifted.quality.failures(options).is_empty())
        {
            (first_rms, error) = trial_fit_error(mesh, phi, frames);
            closing = lifted.closing;
            if better(first_rms, &search.best.1) {
                let mut quality = lifted.quality;
                quality.trial_fit_rms = Some(first_rms);
                search.best = (lifted.cage, quality);
            }
        }
    }
    let tight_closing = closing.radius() > 0.0 && starts_at_finest_grid(mesh, options.offset);
    for attempt in SEARCH.iter().take_while(|_| weigh) {
        match *attempt {
            Attempt::Weighted {
                grid,
                from_first_closing,
                only_after_tight_closing,
            } => {
                if only_after_tight_closing && !tight_closing {
                    continue;
                }
                let first_closing = if from_first_closing {
                    closing.radius()
                } else {
                    0.0
                };
                for cap in WEIGHT_CAPS {
                    let weight: Vec<f64> = error
                        .iter()
                        .map(|e| 1.0 + (e / first_rms).powi(2).min(cap))
                        .collect();
                    if search.weighted(grid, first_closing, weight, 1)? != Tried::Refused {
                        break;
                    }
                }
            }
            Attempt::Reweighted => {
                let Some(w) = search.winner.clone() else {
                    break;
                };
                let weight: Vec<f64> = (w.weight.iter().zip(&w.error))
                    .map(|(x, e)| x + (e / w.rms).powi(2))
                    .collect();
                if search.weighted(w.grid, w.first_closing, weight, w.rounds + 1)? != Tried::Better
                {
                    break;
                }
            }
        }
    }
    let (cage, mut quality) = search.best;
    quality.seconds_build = t0.elapsed().as_secs_f64() - quality.seconds_check;
    accept(cage, quality, options)
}

/// One step of the search of [`generate_cage_for_animation`] after the unweighted cages.
#[derive(Clone, Copy, Debug)]
enum Attempt {
    /// A decimation from `grid` weighted by the unweighted cage's trial-fit errors e:
    /// 1 + min((e / e_rms)², cap) for each cap of [`WEIGHT_CAPS`] in turn, until a cage passes.
    Weighted {
        grid: StartGrid,
        /// Start at the closing the unweighted cage needed (on its own grid the weights move
        /// vertices, not handles), instead of trying every closing again.
        from_first_closing: bool,
        /// Tried only when the unweighted cage needed a closing on the finest default grid.
        only_after_tight_closing: bool,
    },
    /// The best weighted cage so far rebuilt on its grid with its own trial-fit errors added
    /// to its weights (x + (e / e_rms)²); the search ends at the first that is not better.
    Reweighted,
}

/// The search of [`generate_cage_for_animation`], in order; [`better`] keeps the best.
const SEARCH: [Attempt; 6] = [
    Attempt::Weighted {
        grid: StartGrid::Default,
        from_first_closing: true,
        only_after_tight_closing: false,
    },
    Attempt::Weighted {
        grid: StartGrid::Coarser(COARSE_START_CELLS[0]),
        from_first_closing: false,
        only_after_tight_closing: false,
    },
    Attempt::Weighted {
        grid: StartGrid::Coarser(COARSE_START_CELLS[1]),
        from_first_closing: false,
        only_after_tight_closing: false,
    },
    Attempt::Weighted {
        grid: StartGrid::Finer,
        from_first_closing: false,
        only_after_tight_closing: true,
    },
    Attempt::Reweighted,
    Attempt::Reweighted,
];

/// The voxel grid a weighted decimation starts from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum StartGrid {
    /// [`super::voxel_hull`]'s finest starting grid.
    Default,
    /// This many cells along the longest side.
    Coarser(usize),
    /// [`FINER_START_CELLS`].
    Finer,
}

impl StartGrid {
    /// The cells along the longest side (`None`: the default).
    fn cells(self) -> Option<usize> {
        match self {
            StartGrid::Default => None,
            StartGrid::Coarser(c) => Some(c),
            StartGrid::Finer => Some(FINER_START_CELLS),
        }
    }

    /// How the cage's method names the grid.
    fn label(self) -> String {
        match self {
            StartGrid::Default => String::new(),
            StartGrid::Coarser(c) => format!(" on a coarser grid ({c} cells)"),
            StartGrid::Finer => " on the finer grid".into(),
        }
    }
}

/// The order the search keeps the best under: a cage whose trial fit has RMS `rms` replaces
/// the best so far only if it is strictly smaller (on a tie the earlier attempt stays).
fn better(rms: f64, best: &CageQuality) -> bool {
    rms < best.trial_fit_rms.unwrap_or(f64::INFINITY)
}

/// The state of the search of [`generate_cage_for_animation`]: the best cage so far (with its
/// measurements and trial-fit RMS) and the weighted cage that holds it, if any.
struct Search<'a> {
    mesh: &'a TriMesh,
    frames: &'a [Vec<Point>],
    options: &'a CageOptions,
    best: (TriMesh, CageQuality),
    winner: Option<Weighted>,
}

impl Search<'_> {
    /// Builds the cage decimated with `weight` from `grid` (closings below `first_closing` not
    /// tried), fits it to the frames and keeps it if it passes every check and is [`better`].
    /// `rounds`: the trial fits its weights come from.
    fn weighted(
        &mut self,
        grid: StartGrid,
        first_closing: f64,
        weight: Vec<f64>,
        rounds: usize,
    ) -> Result<Tried> {
        let Built {
            cage,
            mut quality,
            phi,
            ..
        } = build_cage(
            self.mesh,
            self.options,
            &weight,
            first_closing,
            grid.cells(),
            ANIMATION_PLANE_LIFT_CELLS,
        )?;
        let Some(phi) = phi.filter(|_| quality.failures(self.options).is_empty()) else {
            return Ok(Tried::Refused);
        };
        let (rms, error) = trial_fit_error(self.mesh, &phi, self.frames);
        quality.trial_fit_rms = Some(rms);
        if !better(rms, &self.best.1) {
            return Ok(Tried::NotBetter);
        }
        quality.method = format!(
            "{}, weighted by {}{}",
            quality.method,
            if rounds == 1 {
                "a trial fit".to_string()
            } else {
                format!("{rounds} trial fits")
            },
            grid.label()
        );
        self.best = (cage, quality);
        self.winner = Some(Weighted {
            grid,
            first_closing,
            weight,
            error,
            rms,
            rounds,
        });
        Ok(Tried::Better)
    }
}

/// Closing radii tried, in offsets, until the genus is accepted (0: the plain voxel offset).
/// Those above [`WIDE_CLOSINGS_FROM`] only where voxels are several offsets wide.
const CLOSINGS: [f64; 7] = [0.0, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0];

/// Closing radii (in offsets) above this are tried only while they are at most
/// [`WIDE_CLOSING_MAX_CELLS`] voxels on the first grid: a closing dilates by whole voxels, and at
/// tight offsets a voxel is many offsets wide, so the small radii all round to one voxel; wider
/// closings would fill whole limbs (BENCHMARKS.md, "Cages").
const WIDE_CLOSINGS_FROM: f64 = 8.0;

/// See [`WIDE_CLOSINGS_FROM`].
const WIDE_CLOSING_MAX_CELLS: usize = 4;

/// A cage with separated parts is kept only if Φ's smallest column ratio is at least this
/// multiple of the accepted minimum: vertices crowded into the gaps between parts are the way
/// such cages go wrong, and a plain cage is the safer choice near that edge.
const SEPARATED_COLUMN_MARGIN: f64 = 2.0;

/// Trial-fit RMS (% of the diagonal) below which a cage counts as reproducing the frames.
const EXACT_RMS: f64 = 1e-6;

/// The coarser starting grids (cells along the longest side) that [`generate_cage_for_animation`]
/// also tries besides the default 120: which grid fits best varies with the shape and the count.
const COARSE_START_CELLS: [usize; 2] = [80, 100];

/// The finer starting grid (1.5 × the default) that [`generate_cage_for_animation`] also tries
/// when the rest-frame cage needed a closing on the finest default grid: it keeps apart parts
/// within a voxel or two of each other.
const FINER_START_CELLS: usize = 180;

/// How far beyond the offset, in voxels, the cages of [`generate_cage_for_animation`] follow the
/// offset surface ([`PLANE_LIFT_CELLS`] is 0.75 for one mesh): a quarter voxel farther out, they
/// fit the captures better (BENCHMARKS.md, "Cages").
const ANIMATION_PLANE_LIFT_CELLS: f64 = 1.0;

/// Caps on the extra weight of a weighted decimation, tried in turn until its cage passes every
/// check (uncapped weights can crowd cage vertices where the mesh barely sees them).
const WEIGHT_CAPS: [f64; 2] = [f64::INFINITY, 16.0];

/// A weighted cage of [`generate_cage_for_animation`]: where it was built and how it fits.
#[derive(Clone)]
struct Weighted {
    grid: StartGrid,
    first_closing: f64,
    /// #V weights of the mesh's vertices it was decimated with.
    weight: Vec<f64>,
    /// #V per-vertex trial-fit RMS errors, and their RMS.
    error: Vec<f64>,
    rms: f64,
    /// Trial fits its weights come from.
    rounds: usize,
}

/// What one weighted build of [`generate_cage_for_animation`] gave.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Tried {
    /// A cage failing a check.
    Refused,
    /// A cage, no better in the trial fit than the best so far.
    NotBetter,
    /// The new best.
    Better,
}

/// RMS error of the least-squares fit of `cage` to `frames` (% of the rest mesh's diagonal), and
/// each mesh vertex's RMS error over the frames (same unit): how well the cage's space of
/// deformations Φ·C can hold the frames at all, whatever the regularisation of a real fit.
///
/// `phi` is the cage's #V by #C coordinates of the mesh's vertices.
fn trial_fit_error(mesh: &TriMesh, phi: &Mat<f64>, frames: &[Vec<Point>]) -> (f64, Vec<f64>) {
    let n = mesh.vertices.len();
    // The residual of the projection onto the columns of Φ = Q R: M − Q Qᵀ M, all frames at once.
    let m = Mat::<f64>::from_fn(n, 3 * frames.len(), |i, c| frames[c / 3][i][c % 3]);
    let projected = crate::linalg::dense(|| {
        let q = phi.qr().compute_thin_Q();
        &q * (q.transpose() * &m)
    });
    let (lo, hi) = bounding_box(&mesh.vertices).expect("validated");
    let scale = 100.0 / norm(sub(hi, lo));
    let k = frames.len() as f64;
    let per_vertex: Vec<f64> = (0..n)
        .map(|i| {
            let s: f64 = (0..m.ncols())
                .map(|c| ((projected[(i, c)] - m[(i, c)]) * scale).powi(2))
                .sum();
            (s / k).sqrt()
        })
        .collect();
    let rms = (per_vertex.iter().map(|e| e * e).sum::<f64>() / n as f64).sqrt();
    (rms, per_vertex)
}

/// The cage that [`generate_cage`] builds, with `weight` (#V, or empty) passed to the
/// decimation, not yet held to the checks of `options`. Closings below `first_closing` are not
/// tried.
fn build_cage(
    mesh: &TriMesh,
    options: &CageOptions,
    weight: &[f64],
    first_closing: f64,
    start_cells: Option<usize>,
    plane_lift: f64,
) -> Result<Built> {
    CageBuild {
        mesh,
        options,
        weight,
        first_closing,
        start_cells,
        plane_lift,
    }
    .run()
}

/// One request of [`build_cage`]: its steps are [`CageBuild::run`]'s, each a method.
struct CageBuild<'a> {
    mesh: &'a TriMesh,
    options: &'a CageOptions,
    /// #V decimation weights, or empty.
    weight: &'a [f64],
    first_closing: f64,
    start_cells: Option<usize>,
    plane_lift: f64,
}

impl CageBuild<'_> {
    /// 1. the plain cage (closed as needed), and at loose offsets the one with separated parts
    ///    built beside it, the better kept; 2. barely seen vertices collapsed away; 3. a box
    ///    where one is nearer the requested count.
    fn run(&self) -> Result<Built> {
        let (mesh, options) = (self.mesh, self.options);
        let floor = separation_floor(options);
        let separating = floor.is_some_and(|_| {
            separates(
                mesh,
                options.offset,
                &self.params(Closing::None, true, floor),
            )
        });
        let mut built = if separating {
            // Both cages at once (the decimations are sequential, so each gets a core): the one
            // with separated parts if it passes every check with room to spare on Φ's columns and
            // lies closer to the mesh, else the plain one.
            let (plain, separated) = rayon::join(|| self.closings(None), || self.closings(floor));
            let plain = plain?.expect("the plain offset always gives a cage");
            match separated? {
                Some(s)
                    if s.quality.failures(options).is_empty()
                        && s.quality.min_column_ratio
                            >= SEPARATED_COLUMN_MARGIN * options.min_column_ratio
                        && s.quality.mean_distance <= plain.quality.mean_distance =>
                {
                    s
                }
                _ => plain,
            }
        } else {
            self.closings(None)?
                .expect("the plain offset always gives a cage")
        };
        if built.quality.min_column_ratio < options.min_column_ratio
            && built.quality.closed_manifold
        {
            // A cage vertex the mesh barely sees (it would be refused): such vertices collapsed
            // away from this cage.
            let cage = remove_unseen_vertices(
                mesh,
                built.cage.clone(),
                options.offset,
                SEPARATED_COLUMN_MARGIN * options.min_column_ratio,
                options.coords,
            )?;
            let dropped = built
                .cage
                .vertices
                .len()
                .saturating_sub(cage.vertices.len());
            if dropped > 0 {
                let (mut quality, phi) = measure_cage(mesh, &cage, options.coords)?;
                if quality.failures(options).len() < built.quality.failures(options).len() {
                    quality.requested_vertices = options.vertices;
                    quality.offset = options.offset;
                    quality.method = format!(
                        "{}, {dropped} barely seen vertices collapsed away",
                        built.quality.method
                    );
                    built = Built {
                        cage,
                        quality,
                        phi,
                        closing: built.closing,
                    };
                }
            }
        }
        // Where a box is nearer the requested count than the decimation got (targets of
        // about 8, on shapes whose spikes stop the decimation early), the box is the better cage.
        let off = |v: usize| (v as f64 / options.vertices as f64 - 1.0).abs();
        if off(8) <= options.vertex_tolerance && off(8) < off(built.cage.vertices.len()) {
            if let Some(b) = offset_box(mesh, options.offset) {
                let (mut q, phi) = measure_cage(mesh, &b, options.coords)?;
                q.requested_vertices = options.vertices;
                q.offset = options.offset;
                q.method = "offset box".into();
                if q.failures(options).is_empty() {
                    built = Built {
                        cage: b,
                        quality: q,
                        phi,
                        closing: built.closing,
                    };
                }
            }
        }
        Ok(built)
    }

    /// The voxel hull's settings for one try: `closing`, the genus limit if `limit`, parts
    /// separated down to `separate` × the offset if given. When separating, the cage vertices
    /// the mesh barely sees are collapsed away in `hull`.
    fn params(&self, closing: Closing, limit: bool, separate: Option<f64>) -> HullParams {
        let (options, start_cells, plane_lift) = (self.options, self.start_cells, self.plane_lift);
        HullParams {
            tighten: true,
            follow_offset_surface: Some(plane_lift),
            measured_after: true,
            voxels: match separate {
                Some(floor) => Voxels::Separating {
                    start_cells: start_cells.unwrap_or(FINE_START_CELLS),
                    separation: Separation {
                        floor,
                        min_column_ratio: SEPARATED_COLUMN_MARGIN * options.min_column_ratio,
                        coords: options.coords,
                    },
                },
                None => Voxels::Fine {
                    start_cells: start_cells.unwrap_or(FINE_START_CELLS),
                },
            },
            closing,
            max_genus: limit.then_some(options.max_genus),
        }
    }

    /// One try: the hull of [`Self::params`], decimated, then measured.
    fn build(&self, closing: Closing, limit: bool, separate: Option<f64>) -> Result<Made> {
        let (mesh, options, weight) = (self.mesh, self.options, self.weight);
        let hull_params = self.params(closing, limit, separate);
        let cage = match hull(mesh, options.vertices, options.offset, &hull_params, weight)? {
            HullOutcome::Cage(cage) => cage,
            HullOutcome::Handles => return Ok(Made::Handles),
            HullOutcome::NotSeparated => return Ok(Made::NotSeparated),
        };
        let (mut quality, phi) = measure_cage(mesh, &cage, options.coords)?;
        quality.requested_vertices = options.vertices;
        quality.offset = options.offset;
        quality.method = match closing {
            Closing::None => "voxel offset".into(),
            Closing::Whole(r) => format!("voxel offset closed at {r} × offset (not opened again)"),
            Closing::Reopened(r) => format!("voxel offset closed at {r} × offset"),
        };
        if separate.is_some() {
            quality.method += ", parts separated";
        }
        quality.method += " + checked decimation";
        Ok(Made::Cage(Box::new(Built {
            cage,
            quality,
            phi,
            closing,
        })))
    }

    /// The best cage over the closings: gaps between parts (arms and body) narrower than about
    /// the offset survive the voxel offset as handles; a morphological closing plugs them (and
    /// gives every other gap it fills back). Tried only when the genus is refused, since a plug
    /// moves the cage off the mesh. A voxel offset with too many handles is seen before its
    /// decimation, which is then skipped. When separating parts, `None` if the branches need
    /// more vertices than asked for.
    fn closings(&self, separate: Option<f64>) -> Result<Option<Built>> {
        let (mesh, options, first_closing) = (self.mesh, self.options, self.first_closing);
        let stopped_above = |b: &Built| b.cage.vertices.len() > options.vertices;
        let off = |b: &Built| b.cage.vertices.len().abs_diff(options.vertices);
        let mut best: Option<Built> = None;
        // Closings seen to keep handles on the first grid, as (voxels, whole): another radius
        // that rounds to the same voxels would build the same solid again.
        let mut kept_handles: Vec<(usize, bool)> = Vec::new();
        let mut largest = first_closing;
        for radius in CLOSINGS {
            if radius < first_closing {
                continue;
            }
            let cells = first_grid_closing_cells(
                mesh,
                options.offset,
                &self.params(Closing::of(radius, false), true, separate),
            );
            if radius > WIDE_CLOSINGS_FROM && cells > WIDE_CLOSING_MAX_CELLS {
                break;
            }
            largest = radius;
            // Opened again first. The whole closing at the same radius if that keeps a handle
            // (the manifold repair after the opening can make one), or if its decimation stopped
            // above the target (the gaps given back can need more vertices than asked for:
            // elephant at 200 vertices and offset 0.005 stopped at 216); then the cage nearer the
            // target, or nearer the mesh.
            let mut b: Option<Built> = None;
            for whole in [false, true] {
                if whole && (radius == 0.0 || b.as_ref().is_some_and(|b| !stopped_above(b))) {
                    break;
                }
                let closing = Closing::of(radius, whole);
                let key = (cells, whole);
                if kept_handles.contains(&key) {
                    continue;
                }
                match self.build(closing, true, separate)? {
                    Made::Cage(made) => {
                        let nearer = b.as_ref().is_none_or(|old| {
                            (off(&made), made.quality.mean_distance)
                                < (off(old), old.quality.mean_distance)
                        });
                        if nearer {
                            b = Some(*made);
                        }
                    }
                    Made::Handles => kept_handles.push(key),
                    // The whole closing's branches need more vertices: keep the opened one.
                    Made::NotSeparated if b.is_some() => {}
                    Made::NotSeparated => return Ok(None),
                }
            }
            if let Some(b) = b {
                let better = best.as_ref().is_none_or(|old| {
                    b.quality.genus < old.quality.genus || b.quality.failures(options).is_empty()
                });
                if better {
                    best = Some(b);
                }
            }
            if best
                .as_ref()
                .is_some_and(|b| b.quality.genus <= options.max_genus)
            {
                break;
            }
        }
        // Handles at every closing: the cage of the largest one, to report what it fails.
        match best {
            Some(b) => Ok(Some(b)),
            None => {
                let largest = Closing::of(largest, false);
                match self.build(largest, false, separate)? {
                    Made::Cage(b) => Ok(Some(*b)),
                    _ => Ok(None),
                }
            }
        }
    }
}

/// What one try of [`build_cage`] made.
enum Made {
    Cage(Box<Built>),
    /// The voxel offset has more handles than allowed (nothing decimated).
    Handles,
    /// Asked to separate parts, none were ([`HullOutcome::NotSeparated`]).
    NotSeparated,
}

/// A cage [`build_cage`] made: its measurements, its Φ of the mesh's vertices (`None` if it is
/// not a closed manifold) and the closing it needed.
struct Built {
    cage: TriMesh,
    quality: CageQuality,
    phi: Option<Mat<f64>>,
    closing: Closing,
}

/// How close to the mesh the separation of facing parts may bring the cage, as a fraction of
/// the offset: a little above the smallest clearance that the checks accept (`None` when they
/// accept nothing below the offset).
fn separation_floor(options: &CageOptions) -> Option<f64> {
    let floor = 1.2 * options.min_clearance;
    (floor < 1.0).then_some(floor)
}

fn validate_request(mesh: &TriMesh, options: &CageOptions) -> Result<()> {
    if mesh.vertices.is_empty() {
        return Err(Error::Invalid(
            "cage generation: the mesh has no vertices".into(),
        ));
    }
    mesh.validate_indices("cage generation: mesh")?;
    if mesh.faces.is_empty() {
        return Err(Error::Invalid(
            "cage generation: the mesh has no faces (a cage is built around a surface)".into(),
        ));
    }
    if !(options.offset.is_finite() && options.offset > 0.0) {
        return Err(Error::Invalid(format!(
            "cage generation: offset {} must be a positive fraction of the bounding-box diagonal \
             (e.g. 0.01 tight, 0.05 loose)",
            options.offset
        )));
    }
    if options.vertices < 4 {
        return Err(Error::Invalid(format!(
            "cage generation: {} cage vertices asked; a closed cage needs at least 4",
            options.vertices
        )));
    }
    if options.vertices > mesh.vertices.len() {
        return Err(Error::Invalid(format!(
            "cage generation: {} cage vertices asked for a mesh of {} vertices; a cage must be \
             coarser than its mesh",
            options.vertices,
            mesh.vertices.len()
        )));
    }
    let (lo, hi) = bounding_box(&mesh.vertices).expect("non-empty");
    if norm(sub(hi, lo)) <= 0.0 {
        return Err(Error::Invalid(
            "cage generation: all mesh vertices coincide (the offset is a fraction of the \
             diagonal, which is 0)"
                .into(),
        ));
    }
    Ok(())
}

/// How many frames of an animation [`motion_frame_indices`] picks: enough to show how the parts
/// move, few enough for a quick trial fit.
pub const MOTION_FRAMES: usize = 12;

/// Evenly spaced frame indices, the first and the last included, for
/// [`generate_cage_for_animation`]: all frames when there are at most [`MOTION_FRAMES`].
pub fn motion_frame_indices(frame_count: usize) -> Vec<usize> {
    if frame_count <= MOTION_FRAMES {
        return (0..frame_count).collect();
    }
    (0..MOTION_FRAMES)
        .map(|i| (i * (frame_count - 1) + (MOTION_FRAMES - 1) / 2) / (MOTION_FRAMES - 1))
        .collect()
}
