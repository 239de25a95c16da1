//! The whole CageR fit of a sequence, streamed: frames are read, solved, measured and handed
//! on a block at a time, so memory does not grow with the number of frames.

use crate::cage::{prepare_cage, vertices_outside, CageReport, OutsideReport};
use crate::container::{CagerFile, CagerHeader, CagerWriter};
use crate::coords::{Coordinates, MeanValueCage};
use crate::fit::{condition_number, singular_values, CageFit, FitOptions};
use crate::io::FrameSource;
pub use crate::linalg::{reconstruct_block, CageProduct, ColMajor, FactoredPhi, HeldPhi};
use crate::mesh::bounding_box_diagonal;
use crate::metrics::{
    compression, jitter_ratio, Compression, ErrorAccumulator, FrameError, MotionAccumulator,
    SequenceError,
};
use crate::smooth::FixedLag;
use crate::{Error, Point, Result, TriMesh};
use faer::Mat;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

/// Options of a sequence fit.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SequenceOptions {
    /// The solver's parameters.
    pub fit: FitOptions,
    /// Index of the rest frame.
    pub rest: usize,
    /// Rest-mesh vertices outside the cage are an error instead of a warning.
    pub strict: bool,
    /// Frames read and solved together (bounded memory; larger blocks make faster products).
    pub block: usize,
    /// Fit even when most rest-mesh vertices lie outside the cage (by default that is refused:
    /// such a cage is almost always the cage of another mesh, and Φ is then ill-conditioned).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub allow_outside: bool,
    /// The cage coordinates that define Φ. Stored in the `.cager` header's own fields, not in
    /// `params`, so it is skipped here.
    #[serde(skip)]
    pub coords: Coordinates,
    /// Where mean value Φ is computed: `None` here (f64), or another engine such as a GPU.
    #[serde(skip)]
    pub mvc_engine: Option<std::sync::Arc<dyn crate::coords::MeanValueEngine>>,
}

impl Default for SequenceOptions {
    fn default() -> Self {
        SequenceOptions {
            fit: FitOptions::default(),
            rest: 0,
            strict: false,
            block: 16,
            allow_outside: false,
            coords: Coordinates::MeanValue,
            mvc_engine: None,
        }
    }
}

/// Seconds spent in each stage.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct StageTimes {
    pub read_rest: f64,
    /// Cage checks and the inside/outside test of the rest mesh.
    #[serde(default)]
    pub checks: f64,
    pub coordinates: f64,
    pub precompute: f64,
    /// Of `precompute`: selecting the handle rows (maxvol).
    #[serde(default)]
    pub handles: f64,
    pub frames: f64,
    /// Of `frames`: reconstructing Φ C and measuring the error and jitter.
    #[serde(default)]
    pub measure: f64,
    /// Of `frames`: writing the cages (`fit_to_file`).
    #[serde(default)]
    pub write: f64,
    /// Building the cage, when the caller generated one for this fit (`fit --cage auto`).
    #[serde(default)]
    pub cage: f64,
    pub total: f64,
}

/// A stage of a fit, announced as it starts, so that a caller can show progress.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// Reading the rest frame.
    ReadRest,
    /// Checking the cage and testing which rest-mesh vertices it encloses.
    Checks,
    /// Computing the coordinates Φ of the rest mesh.
    Coordinates,
    /// Maxvol, the SVD of the fitted rows and the solver's matrices.
    Precompute,
    /// Solving the frames (the frame callback then counts them).
    Frames,
}

impl std::fmt::Display for Stage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Stage::ReadRest => "reading the rest frame",
            Stage::Checks => "checking the cage",
            Stage::Coordinates => "coordinates Φ",
            Stage::Precompute => "precomputing the solver",
            Stage::Frames => "fitting the frames",
        })
    }
}

/// Everything a fit measured: the summary table of `cager fit`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FitReport {
    pub mesh_vertices: usize,
    pub cage_vertices: usize,
    pub frames: usize,
    pub rest_frame: usize,
    pub cond_phi: f64,
    pub cond_handles: f64,
    pub cond_fitted: f64,
    pub regularised_directions: usize,
    pub error: SequenceError,
    pub per_frame: Vec<FrameError>,
    pub cage_jitter: f64,
    pub mesh_jitter: f64,
    /// The input mesh's jitter per frame (frames 1..F−1; see [`MotionAccumulator::per_frame`]),
    /// so that a report can plot it without reading the frames again.
    #[serde(default)]
    pub mesh_jitter_per_frame: Vec<f64>,
    pub jitter_ratio: f64,
    /// Largest fitted-cage bounding-box diagonal over the rest cage's.
    pub extent: f64,
    pub compression: Compression,
    pub cage: CageReport,
    pub outside: OutsideReport,
    pub warnings: Vec<String>,
    /// The rest mesh's bounding-box diagonal in scene units: errors are % of it (0 in files
    /// written before it was stored).
    #[serde(default)]
    pub diagonal: f64,
    /// The cage as the caller named it: its file, or how it was generated.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub cage_source: String,
    /// Seconds per stage; not stored in `.cager` files (all zero when read from one).
    #[serde(default)]
    pub times: StageTimes,
}

/// The precomputed state of a fit: what a `.cager` file stores besides the cages.
pub struct Fitted {
    pub rest_mesh: TriMesh,
    pub rest_cage: TriMesh,
    /// Φ, n by m: the one copy, shared with the solver when its factor is compact (and then,
    /// for a large Φ of mean value coordinates, held as B Φ\[H\]: see [`CageFit::new_in_place`]).
    pub phi: HeldPhi,
    pub solver: CageFit,
    pub cage_report: CageReport,
    pub outside: OutsideReport,
    pub warnings: Vec<String>,
    pub cond_phi: f64,
    pub times: StageTimes,
    /// The cage as the caller named it (its file, or how it was generated).
    pub cage_name: String,
}

/// Reads the rest frame, checks the cage, computes Φ and precomputes the solver, announcing
/// each [`Stage`] to `stage` as it starts (`&|_| {}` for none).
///
/// * `rest_mesh`  the rest pose (n vertices)
/// * `cage`       the rest cage as read (checked, and flipped if inward)
/// * `cage_name`  how errors name the cage (its file)
pub fn prepare(
    rest_mesh: TriMesh,
    cage: TriMesh,
    cage_name: &str,
    options: &SequenceOptions,
    stage: &dyn Fn(Stage),
) -> Result<Fitted> {
    crate::parallel::fix_linear_algebra_parallelism();
    stage(Stage::Checks);
    let t0 = Instant::now();
    rest_mesh.validate_indices("rest mesh")?;
    if rest_mesh.vertices.is_empty() {
        return Err(Error::Invalid("the rest mesh has no vertices".into()));
    }
    let (cage, cage_report) = prepare_cage(cage, cage_name)?;
    let mut warnings = Vec::new();
    if cage_report.welded > 0 {
        warnings.push(format!(
            "{cage_name}: {} cage vertices coincided with others and were merged",
            cage_report.welded
        ));
    }
    if cage_report.flipped {
        warnings.push(format!(
            "{cage_name}: the cage faced inward; its faces were flipped"
        ));
    }
    let outside = vertices_outside(&cage, &rest_mesh.vertices);
    let n = rest_mesh.vertices.len();
    if 2 * outside.count > n && !options.allow_outside {
        return Err(Error::Invalid(format!(
            "{} of the {n} rest-mesh vertices ({:.1} %) lie outside the cage {cage_name}: is it \
             the cage of another mesh, or of another frame? Refused; to fit anyway, pass \
             --allow-outside (allow_outside in the options)",
            outside.count,
            100.0 * outside.count as f64 / n as f64
        )));
    }
    if outside.count > 0 {
        let diag = bounding_box_diagonal(&rest_mesh.vertices);
        let msg = format!(
            "{} rest-mesh vertices lie outside the cage {cage_name} (worst: vertex {}, {:.3e} away = {:.3} % of the diagonal)",
            outside.count,
            outside.worst_vertex.map_or("?".to_string(), |v| v.to_string()),
            outside.worst_distance,
            100.0 * outside.worst_distance / diag
        );
        if options.strict {
            return Err(Error::Invalid(msg));
        }
        warnings.push(msg);
    }
    stage(Stage::Coordinates);
    let t1 = Instant::now();
    let compute = || {
        options
            .coords
            .compute_with(
                options.mvc_engine.as_deref(),
                &cage.vertices,
                &cage.faces,
                &rest_mesh.vertices,
            )
            .map_err(|e| e.context(format!("rest mesh in the cage {cage_name}")))
    };
    let m = cage.vertices.len();
    // A large Φ of mean value coordinates becomes maxvol's B in place (one n by m buffer, not
    // two); Φ's rows are recomputed where maxvol's checks read them.
    let in_place = options.coords == Coordinates::MeanValue
        && options.mvc_engine.is_none()
        && options.fit.may_hold_compact(n, m);
    let (factored, t2) = if in_place {
        let mvc = MeanValueCage::new(&cage.vertices, &cage.faces)
            .map_err(|e| e.context(format!("the cage {cage_name}")))?;
        let points = &rest_mesh.vertices;
        let phi = mvc
            .coordinates_col_major(points)
            .map_err(|e| e.context(format!("rest mesh in the cage {cage_name}")))?;
        stage(Stage::Precompute);
        let t2 = Instant::now();
        let row = |i: usize, out: &mut [f64]| mvc.row(points[i], out);
        (CageFit::new_in_place(phi, &row, &cage, &options.fit)?, t2)
    } else {
        (None, t1)
    };
    let (phi, solver, t2) = match factored {
        Some(solver) => {
            let phi = solver
                .held_phi()
                .cloned()
                .ok_or_else(|| Error::Numerical("internal: a compact fit holds Φ".into()))?;
            (phi, solver, t2)
        }
        None => {
            // (Also when the in-place path declined: Φ is computed again, from here.)
            let phi = Arc::new(compute()?);
            stage(Stage::Precompute);
            let t2 = Instant::now();
            let solver = CageFit::new_shared(Arc::clone(&phi), &cage, &options.fit)?;
            (HeldPhi::Dense(phi), solver, t2)
        }
    };
    // Fitting every row already took Φ's singular values; otherwise they cost one more SVD.
    let cond_phi = match phi.dense() {
        Some(dense) if solver.fitted_rows().len() != dense.nrows() => {
            condition_number(&singular_values(dense.as_ref())?)
        }
        _ => condition_number(&solver.spectrum().sigma_fitted),
    };
    let t3 = Instant::now();
    let handles = solver.handle_seconds();
    Ok(Fitted {
        rest_mesh,
        rest_cage: cage,
        phi,
        solver,
        cage_report,
        outside,
        warnings,
        cond_phi,
        cage_name: cage_name.to_string(),
        times: StageTimes {
            read_rest: 0.0,
            checks: (t1 - t0).as_secs_f64(),
            coordinates: (t2 - t1).as_secs_f64(),
            precompute: (t3 - t2).as_secs_f64(),
            handles,
            frames: 0.0,
            measure: 0.0,
            write: 0.0,
            cage: 0.0,
            total: (t0.elapsed()).as_secs_f64(),
        },
    })
}

/// Fits every frame of `source` and hands each cage to `sink` in frame order.
///
/// * `source`    the frames (same vertex count each)
/// * `cage`      the rest cage as read
/// * `progress`  called with (frames done, total)
/// * `sink`      receives (frame index, m by 3 cage)
///
/// Returns the precomputed fit and the report.
pub fn fit_sequence(
    source: &FrameSource,
    cage: TriMesh,
    cage_name: &str,
    options: &SequenceOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
    sink: &mut dyn FnMut(usize, &[Point]) -> Result<()>,
) -> Result<(Fitted, FitReport)> {
    let mut fitted = prepare_source(source, cage, cage_name, options, &|_| {})?;
    let report = fit_frames(&mut fitted, source, options, progress, sink)?;
    Ok((fitted, report))
}

/// How [`fit_to_file`] runs: what it announces as it goes and what it hands back.
#[derive(Clone, Copy)]
pub struct FitRun<'a> {
    /// Called with (frames done, frames) after each block of frames.
    pub progress: &'a (dyn Fn(usize, usize) + Sync),
    /// Called with each [`Stage`] as it starts.
    pub stage: &'a dyn Fn(Stage),
    /// Also hand back the file's content in memory (the cages as the file stores them, f32), so
    /// that a caller such as the report need not read it back.
    pub keep: bool,
}

fn no_progress(_: usize, _: usize) {}

fn no_stage(_: Stage) {}

impl Default for FitRun<'_> {
    /// No callbacks, nothing kept.
    fn default() -> Self {
        FitRun {
            progress: &no_progress,
            stage: &no_stage,
            keep: false,
        }
    }
}

/// What [`fit_to_file`] hands back.
pub struct FitOutput {
    /// The summary (also stored in the file, without the times).
    pub report: FitReport,
    /// The file's content in memory, when [`FitRun::keep`] asked for it.
    pub file: Option<CagerFile>,
}

/// Fits `source` with `cage` and writes the result to the `.cager` file `output` (atomically).
///
/// * `source`     the frames (same vertex count each)
/// * `cage`       the rest cage as read; `cage_name` names it in errors and in the file
/// * `run`        callbacks and whether to keep the file's content ([`FitRun::default`]: none)
pub fn fit_to_file(
    source: &FrameSource,
    cage: TriMesh,
    cage_name: &str,
    options: &SequenceOptions,
    output: &Path,
    run: &FitRun,
) -> Result<FitOutput> {
    let t0 = Instant::now();
    let mut fitted = prepare_source(source, cage, cage_name, options, run.stage)?;
    let header = cager_header(&fitted, source, options)?;
    let mut writer = CagerWriter::create(output, &header)?;
    let mut kept: Vec<Vec<[f32; 3]>> = Vec::new();
    (run.stage)(Stage::Frames);
    let mut write = 0.0;
    let mut report = fit_frames(&mut fitted, source, options, run.progress, &mut |_, c| {
        let t = Instant::now();
        if run.keep {
            // The f32 values the writer stores.
            kept.push(c.iter().map(|p| p.map(|x| x as f32)).collect());
        }
        let pushed = writer.push_cage(c);
        write += t.elapsed().as_secs_f64();
        pushed
    })?;
    let t = Instant::now();
    report.times.total = t0.elapsed().as_secs_f64();
    let mut summary = serde_json::to_value(&report)
        .map_err(|e| Error::Invalid(format!("cannot encode the report: {e}")))?;
    // Wall-clock times stay out of the file (they are in the returned report): identical input
    // gives identical bytes.
    if let Some(map) = summary.as_object_mut() {
        map.remove("times");
    }
    writer.finish(&summary)?;
    report.times.write = write + t.elapsed().as_secs_f64();
    report.times.total = t0.elapsed().as_secs_f64();
    let file = run.keep.then_some(CagerFile {
        header,
        cages: kept,
        summary,
    });
    Ok(FitOutput { report, file })
}

/// What the `.cager` file of a fit stores besides the cages and the summary.
pub fn cager_header(
    fitted: &Fitted,
    source: &FrameSource,
    options: &SequenceOptions,
) -> Result<CagerHeader> {
    let mut header = CagerHeader {
        rest_mesh: fitted.rest_mesh.clone(),
        rest_cage: fitted.rest_cage.clone(),
        handles: fitted.solver.handles().to_vec(),
        coordinates: String::new(),
        coordinate_params: serde_json::Value::Null,
        params: serde_json::to_value(options)
            .map_err(|e| Error::Invalid(format!("cannot encode the options: {e}")))?,
        frame_names: (0..source.len()).map(|k| source.frame_name(k)).collect(),
        source: source.origin().map(|p| p.display().to_string()),
        frame_times: source.times(),
    };
    header.set_coords(options.coords);
    Ok(header)
}

/// [`prepare`] on the rest frame of `source`, timing its reading too.
fn prepare_source(
    source: &FrameSource,
    cage: TriMesh,
    cage_name: &str,
    options: &SequenceOptions,
    stage: &dyn Fn(Stage),
) -> Result<Fitted> {
    stage(Stage::ReadRest);
    let t0 = Instant::now();
    let rest_mesh = read_rest_frame(source, options.rest)?;
    let read_rest = t0.elapsed().as_secs_f64();
    let mut fitted = prepare(rest_mesh, cage, cage_name, options, stage)?;
    fitted.times.read_rest = read_rest;
    Ok(fitted)
}

fn read_rest_frame(source: &FrameSource, rest: usize) -> Result<TriMesh> {
    let frames = source.len();
    if frames == 0 {
        return Err(Error::Invalid("the sequence has no frames".into()));
    }
    if rest >= frames {
        return Err(Error::Invalid(format!(
            "rest frame {rest} is beyond the {frames} frames"
        )));
    }
    source.read_frame(rest)
}

/// Solves, measures and hands on every frame of `source` with a prepared fit.
pub fn fit_frames(
    fitted: &mut Fitted,
    source: &FrameSource,
    options: &SequenceOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
    sink: &mut dyn FnMut(usize, &[Point]) -> Result<()>,
) -> Result<FitReport> {
    let t1 = Instant::now();
    let frames = source.len();
    let n = fitted.rest_mesh.vertices.len();
    let m = fitted.rest_cage.vertices.len();
    let diag = bounding_box_diagonal(&fitted.rest_mesh.vertices);
    let mut track = Tracker::new(diag, &fitted.solver);
    let phi = fitted.phi.clone();
    let recon = move |cages: &[Vec<Point>]| phi.reconstruct_block(cages);
    let block = options.block.max(1);
    let mut start = 0;
    // Frames handed to `sink` so far (the smoother makes them trail the frames solved).
    let mut emitted = 0;
    while start < frames {
        let end = (start + block).min(frames);
        let meshes: Vec<Vec<Point>> = crate::par_map_in_order(start..end, |k| {
            let mesh = source.read_frame(k)?;
            if mesh.vertices.len() != n {
                return Err(Error::Invalid(format!(
                    "frame {k} ({}) has {} vertices, the rest frame has {n}",
                    source.frame_name(k),
                    mesh.vertices.len()
                )));
            }
            Ok(mesh.vertices)
        })?;
        for cage in track.step(&fitted.solver, &recon, &meshes) {
            sink(emitted, &cage)?;
            emitted += 1;
        }
        start = end;
        progress(end, frames);
    }
    for cage in track.finish(&fitted.solver, &recon) {
        sink(emitted, &cage)?;
        emitted += 1;
    }
    debug_assert_eq!(emitted, frames);
    fitted.times.frames = t1.elapsed().as_secs_f64();
    fitted.times.measure = track.measure_seconds;
    fitted.times.total = fitted.times.read_rest
        + fitted.times.checks
        + fitted.times.coordinates
        + fitted.times.precompute
        + fitted.times.frames;
    let spectrum = fitted.solver.spectrum();
    let rest_diag = bounding_box_diagonal(&fitted.rest_cage.vertices);
    Ok(FitReport {
        mesh_vertices: n,
        cage_vertices: m,
        frames,
        rest_frame: options.rest,
        cond_phi: fitted.cond_phi,
        cond_handles: condition_number(&spectrum.sigma_handles),
        cond_fitted: condition_number(&spectrum.sigma_fitted),
        regularised_directions: fitted.solver.regularised(),
        error: track.errors.total(),
        per_frame: track.errors.frames().to_vec(),
        cage_jitter: track.cage_motion.jitter(),
        mesh_jitter: track.mesh_motion.jitter(),
        mesh_jitter_per_frame: track.mesh_motion.per_frame().to_vec(),
        jitter_ratio: jitter_ratio(track.cage_motion.jitter(), track.mesh_motion.jitter()),
        extent: track.cage_motion.max_diagonal() / rest_diag,
        compression: compression(n, m, frames),
        cage: fitted.cage_report.clone(),
        outside: fitted.outside.clone(),
        warnings: fitted.warnings.clone(),
        diagonal: diag,
        cage_source: fitted.cage_name.clone(),
        times: fitted.times.clone(),
    })
}

/// What a fit achieves on frames held in memory: the numbers of the quality bars.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Evaluation {
    pub error: SequenceError,
    pub jitter_ratio: f64,
    pub extent: f64,
}

/// Fits and measures `frames` (F frames, n by 3 each) with a prepared solver.
///
/// * `phi`        n by m coordinates the solver was built from
/// * `rest_cage`  m by 3 rest cage positions (the unit of the extent)
/// * `diag`       the unit length of errors (the rest mesh's bounding-box diagonal)
pub fn evaluate(
    solver: &CageFit,
    phi: &Mat<f64>,
    frames: &[Vec<Point>],
    rest_cage: &[Point],
    diag: f64,
) -> Evaluation {
    let mut track = Tracker::new(diag, solver);
    let recon = |cages: &[Vec<Point>]| reconstruct_block(phi, cages);
    for chunk in frames.chunks(SequenceOptions::default().block) {
        track.step(solver, &recon, chunk);
    }
    track.finish(solver, &recon);
    Evaluation {
        error: track.errors.total(),
        jitter_ratio: jitter_ratio(track.cage_motion.jitter(), track.mesh_motion.jitter()),
        extent: track.cage_motion.max_diagonal() / bounding_box_diagonal(rest_cage),
    }
}

/// Φ C_k of a block of cages: how [`Tracker`] measures, whatever form Φ is held in.
type Recon<'a> = &'a (dyn Fn(&[Vec<Point>]) -> Vec<Vec<Point>> + Sync);

/// The running state of a sequence fit: the previous cage, the frames the temporal smoother
/// still holds, and the measures so far.
struct Tracker {
    errors: ErrorAccumulator,
    mesh_motion: MotionAccumulator,
    cage_motion: MotionAccumulator,
    /// The previous per-frame (unsmoothed) cage, for the temporal pull.
    prev: Option<Vec<Point>>,
    smoother: Option<FixedLag>,
    /// Frames solved but not yet final: (mesh, per-frame cage, its smoothed coordinates).
    pending: VecDeque<(Vec<Point>, Vec<Point>, Vec<Point>)>,
    /// Seconds spent in [`Tracker::measure`].
    measure_seconds: f64,
}

impl Tracker {
    fn new(diag: f64, solver: &CageFit) -> Self {
        Tracker {
            errors: ErrorAccumulator::new(diag),
            mesh_motion: MotionAccumulator::new(),
            cage_motion: MotionAccumulator::new(),
            prev: None,
            smoother: solver.smoother(),
            pending: VecDeque::new(),
            measure_seconds: 0.0,
        }
    }

    /// Solves the next consecutive frames in one product; measures and returns the cages that
    /// became final (all of them without smoothing; with it, those `lag` frames behind).
    fn step(&mut self, solver: &CageFit, phi: Recon<'_>, meshes: &[Vec<Point>]) -> Vec<Vec<Point>> {
        let refs: Vec<&[Point]> = meshes.iter().map(Vec::as_slice).collect();
        let cages = solver.solve_block(&refs, self.prev.as_deref());
        self.prev = cages.last().cloned();
        let Some(smoother) = self.smoother.as_mut() else {
            self.measure(phi, meshes, &cages);
            return cages;
        };
        let mut done = Vec::new();
        for (mesh, cage) in meshes.iter().zip(cages) {
            let z = solver.smoothed_coordinates(&cage);
            self.pending.push_back((mesh.clone(), cage, z.clone()));
            if let Some(zs) = smoother.push(z) {
                done.push(zs);
            }
        }
        self.release(solver, phi, done)
    }

    /// Measures and returns the frames the smoother still holds (call once, at the end).
    fn finish(&mut self, solver: &CageFit, phi: Recon<'_>) -> Vec<Vec<Point>> {
        let done = self
            .smoother
            .as_mut()
            .map(FixedLag::finish)
            .unwrap_or_default();
        self.release(solver, phi, done)
    }

    /// Applies the smoothed coordinates of the oldest pending frames and measures them.
    fn release(
        &mut self,
        solver: &CageFit,
        phi: Recon<'_>,
        done: Vec<Vec<Point>>,
    ) -> Vec<Vec<Point>> {
        let mut meshes = Vec::with_capacity(done.len());
        let mut cages = Vec::with_capacity(done.len());
        for zs in done {
            let (mesh, mut cage, z) = self
                .pending
                .pop_front()
                .expect("the smoother emits only frames it was given");
            solver.apply_smoothed(&mut cage, &z, &zs);
            meshes.push(mesh);
            cages.push(cage);
        }
        self.measure(phi, &meshes, &cages);
        cages
    }

    fn measure(&mut self, phi: Recon<'_>, meshes: &[Vec<Point>], cages: &[Vec<Point>]) {
        if cages.is_empty() {
            return;
        }
        let t = Instant::now();
        let recon = phi(cages);
        for ((mesh, rec), cage) in meshes.iter().zip(&recon).zip(cages) {
            self.errors.push(mesh, rec);
            self.mesh_motion.push(mesh);
            self.cage_motion.push(cage);
        }
        self.measure_seconds += t.elapsed().as_secs_f64();
    }
}
