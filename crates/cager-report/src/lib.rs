//! cager-report: the visual report of a `.cager` fit, made without a GPU.
//!
//! [`write_report`] writes into one folder:
//!
//! * `rest.png`: the rest mesh, its cage as a wireframe, the handle vertices (maxvol rows) as dots,
//!   from the front and from the side
//! * `frame_NNNN.png` per shown frame: the input beside the reconstruction, coloured by
//!   per-vertex error in % of the rest bounding-box diagonal, with a colour bar and the fitted
//!   cage drawn over it (reconstruction only, neutral grey, when the input frames are not
//!   available)
//! * `error.svg` (RMS and max error per frame), `jitter.svg` (cage and mesh jitter per frame),
//!   `spectrum.svg` (singular values of Φ and Φ□ with the regularisation cut-off τ·σ₁)
//! * `index.html`: an offline page with the summary table and every image
//!
//! The software rasteriser is [`render`], the colour map [`colour`], the plots [`plots`].

pub mod colour;
mod html;
pub mod plots;
pub mod render;

use cager::codec::ErrorKind;
use cager::container::CagerFile;
use cager::fit::{apply_cage, gather_rows, singular_values};
use cager::io::{atomic_write_bytes, FrameSource};
use cager::mesh::bounding_box_diagonal;
use cager::metrics::{frame_error, ErrorAccumulator, FrameError, MotionAccumulator, SequenceError};
use cager::pipeline::{reconstruct_block, FitReport};
use cager::{Error, Point, Result};
use render::{
    draw_mesh, draw_wireframe, draw_wireframe_styled, Camera, Canvas, FrontRule, Image, LineStyle,
    Rgb, View,
};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// How the report is drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct ReportOptions {
    /// Size of one mesh panel in pixels (a frame image holds two panels and a colour bar).
    pub panel_width: usize,
    pub panel_height: usize,
    /// Samples per pixel along each axis (anti-aliasing); 1 disables it.
    pub supersample: usize,
    /// The world axis drawn upward (0 = x, 1 = y, 2 = z); `None`: the rest mesh's longest side.
    pub up_axis: Option<usize>,
    /// Camera angle around the up axis, degrees; `None`: a three-quarter view of the front
    /// that [`View::facing`] reads from the data.
    pub azimuth_deg: Option<f64>,
    /// Camera angle above the horizontal, degrees.
    pub elevation_deg: f64,
    /// Frames to render; `None`: the worst-RMS frame and two others (see [`ReportSummary`]).
    pub show_frames: Option<Vec<usize>>,
    /// Draw each frame's fitted cage (thin edges, faint where hidden, and its vertices as dots)
    /// over the reconstruction, so that the reader sees which cage made it.
    pub cage_overlay: bool,
    /// An error bound to mark on the error plot (and count the frames above it).
    pub error_bound: Option<ErrorBound>,
}

/// A per-frame error bound, % of the rest bounding-box diagonal, on the RMS or the max vertex
/// distance (as `cager compress --max-error` takes it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorBound {
    pub percent: f64,
    pub kind: ErrorKind,
}

impl Default for ReportOptions {
    fn default() -> Self {
        ReportOptions {
            panel_width: 480,
            panel_height: 560,
            supersample: 3,
            up_axis: None,
            azimuth_deg: None,
            elevation_deg: 15.0,
            show_frames: None,
            cage_overlay: true,
            error_bound: None,
        }
    }
}

/// What [`write_report`] wrote and found.
#[derive(Clone, Debug, Serialize)]
pub struct ReportSummary {
    /// The report folder.
    pub out_dir: PathBuf,
    /// The files written, relative to `out_dir`, `index.html` last.
    pub files: Vec<String>,
    /// The frames rendered, in frame order.
    pub shown_frames: Vec<usize>,
    /// Why each shown frame was chosen (by default: the largest RMS error, the largest single
    /// vertex error, the median RMS error; never the rest frame, whose error is 0).
    pub shown_because: Vec<String>,
    /// Whether the input frames were used (per-vertex errors, mesh jitter).
    pub with_input: bool,
    /// Top of the error colour bar, % of the diagonal: the [`COLOUR_BAR_PERCENTILE`]th
    /// percentile of the shown frames' vertex errors, so that the bulk of the error spans the
    /// colours (0 without input). Larger errors get the top colour.
    pub colour_bar_max: f64,
    /// The largest vertex error of the shown frames, % of the diagonal (in the legend too).
    pub shown_error_max: f64,
    /// Sequence RMS and max error measured against the input (None without input).
    pub rms: Option<f64>,
    pub max: Option<f64>,
    /// The camera of the images and how its direction was chosen.
    pub view: ViewChoice,
    /// With [`ReportOptions::error_bound`] and per-frame errors: the frames above the bound.
    pub frames_over_bound: Option<Vec<usize>>,
    /// Things the reader should know (e.g. that the input frames were missing).
    pub notes: Vec<String>,
    /// Seconds taken in all.
    pub seconds: f64,
    /// Seconds per stage.
    pub times: ReportTimes,
}

/// The camera of a report: the main (three-quarter) view and the side view of `rest.png`.
#[derive(Clone, Debug, Serialize)]
pub struct ViewChoice {
    pub up_axis: usize,
    pub azimuth_deg: f64,
    pub elevation_deg: f64,
    /// Azimuth of the side view in `rest.png`: 90° around from the main view.
    pub side_azimuth_deg: f64,
    /// The rule that chose the azimuth (see [`View::facing`]), or that it was asked.
    pub rule: String,
}

/// Seconds spent in each stage of a report.
#[derive(Clone, Debug, Default, Serialize)]
pub struct ReportTimes {
    /// Recomputing Φ from the rest mesh and cage.
    pub coordinates: f64,
    /// Reading every input frame and measuring its error.
    pub measure: f64,
    /// Rendering and encoding the PNGs.
    pub render: f64,
    /// Singular values of Φ and Φ□.
    pub spectrum: f64,
}

/// The percentile of the shown vertex errors at the top of the colour bar.
pub const COLOUR_BAR_PERCENTILE: f64 = 99.0;

/// Stage names passed to the progress callback.
pub const STAGE_MEASURE: &str = "measuring";
pub const STAGE_RENDER: &str = "rendering";

/// Writes the visual report of `file` into `out_dir` (created if missing); see the crate docs.
///
/// * `file`     the fit
/// * `frames`   the input frames (F frames of n vertices), for per-vertex errors and the mesh's
///   jitter; `None` renders the reconstruction only and says so in the page
/// * `options`  sizes, camera, frames to show
/// * `out_dir`  the report folder; every file is written atomically
///
/// Errors if the frames do not match the file (frame count, vertex count), a shown frame is out
/// of range, or a file cannot be written.
pub fn write_report(
    file: &CagerFile,
    frames: Option<&FrameSource>,
    options: &ReportOptions,
    out_dir: &Path,
) -> Result<ReportSummary> {
    write_report_with_progress(file, frames, options, out_dir, &|_, _, _| {})
}

/// The report of a fit just made, from memory (`cager fit --report`): `file` and `fit` as
/// [`cager::pipeline::fit_to_file_kept`] returns them. The per-frame errors and the mesh's
/// jitter are the fit's own, so only the shown frames of `frames` are read; the images and the
/// page are those [`write_report`] makes of the same file and frames.
///
/// Errors as [`write_report`], and if `fit` does not describe `file` (frame counts differ).
pub fn write_fit_report(
    file: &CagerFile,
    fit: &FitReport,
    frames: &FrameSource,
    options: &ReportOptions,
    out_dir: &Path,
    progress: &(dyn Fn(&str, usize, usize) + Sync),
) -> Result<ReportSummary> {
    let f = file.frame_count();
    if fit.per_frame.len() != f || fit.mesh_jitter_per_frame.len() != f.saturating_sub(2) {
        return Err(Error::Invalid(format!(
            "the fit measured {} frames ({} jitter values) but the file has {f} frames",
            fit.per_frame.len(),
            fit.mesh_jitter_per_frame.len()
        )));
    }
    let known = Measured {
        per_frame: fit.per_frame.clone(),
        total: fit.error,
        mesh_jitter: fit.mesh_jitter_per_frame.clone(),
    };
    report(file, Some(frames), Some(known), options, out_dir, progress)
}

/// [`write_report`], calling `progress(stage, done, total)` as frames are measured
/// ([`STAGE_MEASURE`]) and rendered ([`STAGE_RENDER`]).
pub fn write_report_with_progress(
    file: &CagerFile,
    frames: Option<&FrameSource>,
    options: &ReportOptions,
    out_dir: &Path,
    progress: &(dyn Fn(&str, usize, usize) + Sync),
) -> Result<ReportSummary> {
    report(file, frames, None, options, out_dir, progress)
}

/// The report; `known`: the fit's own measurements of `frames`, used instead of measuring.
fn report(
    file: &CagerFile,
    frames: Option<&FrameSource>,
    known: Option<Measured>,
    options: &ReportOptions,
    out_dir: &Path,
    progress: &(dyn Fn(&str, usize, usize) + Sync),
) -> Result<ReportSummary> {
    let t0 = Instant::now();
    let h = &file.header;
    let f = file.frame_count();
    let n = h.rest_mesh.vertices.len();
    if f == 0 {
        return Err(Error::Invalid(
            "the .cager file has no frames to report".into(),
        ));
    }
    // Bounded so that no option can ask for an unbounded canvas: at most 4096 samples along a
    // panel side (`rest.png` is 1.5 times larger: under 1 GB of colour and depth).
    let ss = options.supersample;
    let size_ok = |p: usize| p >= 64 && p.saturating_mul(ss) <= 4096;
    if ss == 0 || !size_ok(options.panel_width) || !size_ok(options.panel_height) {
        return Err(Error::Invalid(format!(
            "report panels of {} × {} pixels with supersampling {ss}: need at least 64 pixels, \
             supersampling >= 1 and at most 4096 samples along a side",
            options.panel_width, options.panel_height
        )));
    }
    if let Some(src) = frames {
        if src.len() != f {
            return Err(Error::Invalid(format!(
                "the input has {} frames but the .cager file has {f}",
                src.len()
            )));
        }
    }
    std::fs::create_dir_all(out_dir).map_err(|e| Error::io(out_dir, e))?;
    let diag = bounding_box_diagonal(&h.rest_mesh.vertices);
    let mut times = ReportTimes::default();
    let mut clock = Instant::now();
    let mut lap = |slot: &mut f64| {
        *slot = clock.elapsed().as_secs_f64();
        clock = Instant::now();
    };
    let phi = h.rest_coordinates()?;
    lap(&mut times.coordinates);
    let cages: Vec<Vec<Point>> = (0..f).map(|k| file.cage_f64(k)).collect();

    let mut notes = Vec::new();
    let measured = match frames {
        Some(_) if known.is_some() => known,
        Some(src) => Some(measure(src, &phi, &cages, n, diag, progress)?),
        None => {
            notes.push(
                "The input frames were not available: the images show the reconstruction \
                 only, and the error plot comes from the fit's stored summary."
                    .to_string(),
            );
            None
        }
    };
    let per_frame: Option<Vec<FrameError>> = match &measured {
        Some(m) => Some(m.per_frame.clone()),
        None => stored_per_frame(&file.summary, f),
    };
    if per_frame.is_none() {
        notes.push(
            "No per-frame errors: the file's summary has none and no input was given.".into(),
        );
    }
    lap(&mut times.measure);
    let mut cage_motion = MotionAccumulator::new();
    for c in &cages {
        cage_motion.push(c);
    }

    let (shown, shown_because): (Vec<usize>, Vec<String>) =
        shown_frames(file, per_frame.as_deref(), options)?
            .into_iter()
            .unzip();
    let views = choose_view(file, &phi, &cages, options);
    let mut files = Vec::new();
    let write = |name: &str, bytes: &[u8], files: &mut Vec<String>| -> Result<()> {
        atomic_write_bytes(&out_dir.join(name), bytes)?;
        files.push(name.to_string());
        Ok(())
    };

    // The rest pose with its cage and handles.
    progress(STAGE_RENDER, 0, shown.len() + 1);
    let rest = render_rest(file, &views, options)?;
    write("rest.png", &rest.encode_png()?, &mut files)?;

    // The shown frames: input and reconstruction, read again (a few frames) for the images.
    let shown_images =
        render_shown_frames(file, frames, &phi, &shown, &views.main, options, &|i| {
            progress(STAGE_RENDER, i + 2, shown.len() + 1)
        })?;
    let (bar_max, error_max) = (shown_images.bar_max, shown_images.error_max);
    let mut frame_files = Vec::new();
    for ((mut image, png), why) in shown_images
        .images
        .into_iter()
        .zip(&shown_images.png)
        .zip(&shown_because)
    {
        write(&image.file, png, &mut files)?;
        image.why = why.clone();
        frame_files.push(image);
    }

    lap(&mut times.render);

    // Plots.
    let mesh_jitter = measured.as_ref().map(|m| m.mesh_jitter.as_slice());
    let jitter = plots::jitter_plot(cage_motion.per_frame(), mesh_jitter, diag);
    let sigma_phi = singular_values(phi.as_ref())?;
    let sigma_handles = singular_values(gather_rows(phi.as_ref(), &h.handles).as_ref())?;
    cager::clear_upper_vector_state();
    lap(&mut times.spectrum);
    let tau = h.params.pointer("/fit/tau").and_then(|t| t.as_f64());
    if tau.is_none() {
        notes.push("The file's parameters give no τ: the spectrum has no cut-off marked.".into());
    }
    let mut plot_files = Vec::new();
    let mut error_plot = per_frame.as_deref().map(plots::error_plot);
    let over_bound = options.error_bound.and_then(|b| {
        let plot = error_plot.as_mut()?;
        plots::mark_bound(plot, &b);
        let pf = per_frame.as_deref()?;
        Some(frames_over(pf, &b))
    });
    for (name, plot) in [
        ("error.svg", error_plot),
        ("jitter.svg", Some(jitter)),
        (
            "spectrum.svg",
            Some(plots::spectrum_plot(&sigma_phi, &sigma_handles, tau)),
        ),
    ] {
        if let Some(plot) = plot {
            write(name, plots::plot_svg(&plot).as_bytes(), &mut files)?;
            plot_files.push(name.to_string());
        }
    }

    let page = html::index_html(&html::Page {
        file,
        measured: measured.as_ref().map(|m| m.total),
        frames: &frame_files,
        plots: &plot_files,
        notes: &notes,
        colour_bar_max: bar_max,
        error_max,
        spectrum: (&sigma_phi, &sigma_handles, tau),
        view: &views.choice,
        cage_overlay: options.cage_overlay,
        bound: options.error_bound.zip(over_bound.as_deref()),
    });
    write("index.html", page.as_bytes(), &mut files)?;
    let total = measured.as_ref().map(|m| m.total);
    Ok(ReportSummary {
        out_dir: out_dir.to_path_buf(),
        files,
        shown_frames: shown,
        shown_because,
        with_input: measured.is_some(),
        colour_bar_max: bar_max,
        shown_error_max: error_max,
        rms: total.map(|t| t.rms),
        max: total.map(|t| t.max),
        view: views.choice,
        frames_over_bound: over_bound,
        notes,
        seconds: t0.elapsed().as_secs_f64(),
        times,
    })
}

/// The encoded images of the shown frames and the colour-bar scale they share.
struct ShownFrames {
    images: Vec<html::FrameImage>,
    png: Vec<Vec<u8>>,
    /// Top of the colour bar: a high percentile of the shown vertex errors, % of the diagonal
    /// (0 without input).
    bar_max: f64,
    /// Largest vertex error over the shown frames, % of the diagonal (0 without input).
    error_max: f64,
}

/// Renders `frame_NNNN.png` for each of `shown`: the reconstruction Φ C_k and, when `frames`
/// is given, the input beside it with per-vertex errors on one colour scale.
///
/// * `phi`   n by m coordinates of the rest mesh
/// * `done`  called with the index into `shown` of each finished image
fn render_shown_frames(
    file: &CagerFile,
    frames: Option<&FrameSource>,
    phi: &faer::Mat<f64>,
    shown: &[usize],
    view: &View,
    options: &ReportOptions,
    done: &dyn Fn(usize),
) -> Result<ShownFrames> {
    let h = &file.header;
    let n = h.rest_mesh.vertices.len();
    let diag = bounding_box_diagonal(&h.rest_mesh.vertices);
    let mut panels = Vec::new();
    for &k in shown {
        let recon = apply_cage(phi.as_ref(), &file.cage_f64(k));
        let input = match frames {
            Some(src) => {
                let x = read_checked(src, k, n)?;
                let e = vertex_errors(&x, &recon, diag);
                let fe = frame_error(&x, &recon, diag);
                Some((x, e, fe))
            }
            None => None,
        };
        panels.push((k, recon, input));
    }
    let mut errors: Vec<f64> = panels
        .iter()
        .filter_map(|p| p.2.as_ref())
        .flat_map(|i| i.1.iter().copied())
        .filter(|e| e.is_finite())
        .collect();
    errors.sort_unstable_by(f64::total_cmp);
    let error_max = errors.last().copied().unwrap_or(0.0);
    let bar_max = match percentile(&errors, COLOUR_BAR_PERCENTILE) {
        p if p > 0.0 => p,
        _ => error_max,
    };
    let mut out = ShownFrames {
        images: Vec::new(),
        png: Vec::new(),
        bar_max,
        error_max,
    };
    for (i, (k, recon, input)) in panels.iter().enumerate() {
        let with_input = input
            .as_ref()
            .map(|(x, e, fe)| (x.as_slice(), e.as_slice(), fe));
        let scale = (bar_max, error_max);
        let img = render_frame(file, *k, with_input, recon, scale, view, options)?;
        out.png.push(img.encode_png()?);
        out.images.push(html::FrameImage {
            frame: *k,
            name: h.frame_names.get(*k).cloned().unwrap_or_default(),
            file: format!("frame_{k:04}.png"),
            error: input.as_ref().map(|i| i.2),
            why: String::new(),
        });
        done(i);
    }
    Ok(out)
}

/// Errors and mesh motion of the whole sequence against the input.
struct Measured {
    per_frame: Vec<FrameError>,
    total: SequenceError,
    /// The input mesh's jitter per frame.
    mesh_jitter: Vec<f64>,
}

/// Reads every frame (in parallel blocks, memory bounded by the block), reconstructs it from
/// its cage and accumulates errors and the mesh's motion.
fn measure(
    src: &FrameSource,
    phi: &faer::Mat<f64>,
    cages: &[Vec<Point>],
    n: usize,
    diag: f64,
    progress: &(dyn Fn(&str, usize, usize) + Sync),
) -> Result<Measured> {
    let f = cages.len();
    let mut errors = ErrorAccumulator::new(diag);
    let mut mesh_motion = MotionAccumulator::new();
    const BLOCK: usize = 16;
    let mut start = 0;
    while start < f {
        let end = (start + BLOCK).min(f);
        let meshes: Vec<Vec<Point>> =
            cager::par_map_in_order(start..end, |k| read_checked(src, k, n))?;
        let recon = reconstruct_block(phi, &cages[start..end]);
        for (x, r) in meshes.iter().zip(&recon) {
            errors.push(x, r);
            mesh_motion.push(x);
        }
        start = end;
        progress(STAGE_MEASURE, end, f);
    }
    Ok(Measured {
        per_frame: errors.frames().to_vec(),
        total: errors.total(),
        mesh_jitter: mesh_motion.per_frame().to_vec(),
    })
}

/// Frame `k` of `src`, which must have `n` vertices like the rest mesh.
fn read_checked(src: &FrameSource, k: usize, n: usize) -> Result<Vec<Point>> {
    let mesh = src.read_frame(k)?;
    if mesh.vertices.len() != n {
        return Err(Error::Invalid(format!(
            "input frame {k} ({}) has {} vertices, the .cager rest mesh has {n}: these are not \
             the frames this file was fitted to",
            src.frame_name(k),
            mesh.vertices.len()
        )));
    }
    Ok(mesh.vertices)
}

/// Per-vertex distance between `input` and `recon` (n by 3 each), % of `diag`.
pub fn vertex_errors(input: &[Point], recon: &[Point], diag: f64) -> Vec<f64> {
    input
        .iter()
        .zip(recon)
        .map(|(a, b)| {
            let d = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
            100.0 * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() / diag
        })
        .collect()
}

/// The per-frame errors the fit stored in the summary, if there are F of them.
fn stored_per_frame(summary: &serde_json::Value, f: usize) -> Option<Vec<FrameError>> {
    let v: Vec<FrameError> = serde_json::from_value(summary.get("per_frame")?.clone()).ok()?;
    (v.len() == f).then_some(v)
}

/// The `p`th percentile (0-100, nearest rank) of `sorted` values (ascending); 0 when empty.
pub fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return 0.0;
    }
    let rank = (p / 100.0 * sorted.len() as f64).ceil() as usize;
    sorted[rank.clamp(1, sorted.len()) - 1]
}

/// The main and side views of a report and how they were chosen.
struct Views {
    main: View,
    side: View,
    choice: ViewChoice,
}

/// Poses [`View::facing`] reads the front from: the reconstructions of this many frames,
/// evenly spaced.
const FACING_POSES: usize = 16;

/// The report's camera: as asked, or a three-quarter view of the front [`View::facing`] reads
/// from the rest mesh and reconstructions of a few frames; the side view is 90° around from it
/// (orthogonal to the main view, so that together they show depth).
///
/// * `phi`    n by m coordinates of the rest mesh, `cages` F fitted cages
fn choose_view(
    file: &CagerFile,
    phi: &faer::Mat<f64>,
    cages: &[Vec<Point>],
    options: &ReportOptions,
) -> Views {
    let rest = &file.header.rest_mesh;
    let up_axis = options
        .up_axis
        .unwrap_or_else(|| View::auto(&rest.vertices).up_axis)
        .min(2);
    let (azimuth, rule) = match options.azimuth_deg {
        Some(a) => (a, "asked (--azimuth)".to_string()),
        None => {
            let f = cages.len();
            let picks: Vec<Vec<Point>> = (0..FACING_POSES.min(f))
                .map(|i| cages[i * f / FACING_POSES.min(f)].clone())
                .collect();
            let poses = reconstruct_block(phi, &picks);
            let (v, rule) = View::facing(&rest.vertices, &rest.faces, &poses, up_axis);
            let why = match rule {
                FrontRule::Default => rule.describe().to_string(),
                _ => format!("front: {}", rule.describe()),
            };
            (v.azimuth_deg, why)
        }
    };
    let main = View {
        up_axis,
        azimuth_deg: azimuth,
        elevation_deg: options.elevation_deg,
    };
    let side = View {
        azimuth_deg: azimuth + 90.0,
        ..main
    };
    Views {
        main,
        side,
        choice: ViewChoice {
            up_axis,
            azimuth_deg: main.azimuth_deg,
            elevation_deg: main.elevation_deg,
            side_azimuth_deg: side.azimuth_deg,
            rule,
        },
    }
}

/// The frames whose error (RMS or max, as the bound says) exceeds `bound`.
fn frames_over(per_frame: &[FrameError], bound: &ErrorBound) -> Vec<usize> {
    (0..per_frame.len())
        .filter(|&k| {
            let e = &per_frame[k];
            let v = match bound.kind {
                ErrorKind::Rms => e.rms,
                ErrorKind::Max => e.max,
            };
            v > bound.percent
        })
        .collect()
}

/// The frames to render with why each was chosen, in frame order: as asked (checked against
/// F), or the frame with the largest RMS error, the one with the largest single-vertex error
/// and the one with the median RMS error (a typical frame), filled up to three with evenly
/// spaced frames. The rest frame (error 0 by construction) is left out unless it is all there
/// is.
fn shown_frames(
    file: &CagerFile,
    per_frame: Option<&[FrameError]>,
    options: &ReportOptions,
) -> Result<Vec<(usize, String)>> {
    let f = file.frame_count();
    if let Some(asked) = &options.show_frames {
        if let Some(&bad) = asked.iter().find(|&&k| k >= f) {
            return Err(Error::Invalid(format!(
                "frame {bad} cannot be shown: the file has {f} frames (0..{})",
                f - 1
            )));
        }
        let mut seen = std::collections::HashSet::new();
        return Ok(asked
            .iter()
            .copied()
            .filter(|k| seen.insert(*k))
            .map(|k| (k, "place in --show-frames".to_string()))
            .collect());
    }
    let rest = file
        .header
        .params
        .get("rest")
        .and_then(|r| r.as_u64())
        .map_or(0, |r| r as usize)
        .min(f - 1);
    let mut chosen: Vec<(usize, String)> = Vec::new();
    let add = |k: usize, why: String, chosen: &mut Vec<(usize, String)>| {
        if (k != rest || f == 1) && chosen.len() < 3 && chosen.iter().all(|c| c.0 != k) {
            chosen.push((k, why));
        }
    };
    if let Some(pf) = per_frame {
        let mut by_rms: Vec<usize> = (0..pf.len()).filter(|&k| k != rest).collect();
        by_rms.sort_by(|&a, &b| pf[b].rms.total_cmp(&pf[a].rms).then(a.cmp(&b)));
        if let Some(&w) = by_rms.first() {
            let why = format!("largest RMS error ({:.3} %)", pf[w].rms);
            add(w, why, &mut chosen);
        }
        let worst_max = by_rms
            .iter()
            .copied()
            .max_by(|&a, &b| pf[a].max.total_cmp(&pf[b].max).then(b.cmp(&a)));
        if let Some(w) = worst_max {
            let why = format!("largest single-vertex error ({:.3} %)", pf[w].max);
            add(w, why, &mut chosen);
        }
        if !by_rms.is_empty() {
            let m = by_rms[by_rms.len() / 2];
            let why = format!("median RMS error ({:.3} %): a typical frame", pf[m].rms);
            add(m, why, &mut chosen);
        }
    }
    for q in [2, 1, 3, 0, 4] {
        let k = (q * f / 4).min(f - 1);
        let why = if per_frame.is_some() {
            "evenly spaced (the frames above coincide)"
        } else {
            "evenly spaced (no per-frame errors known)"
        };
        add(k, why.to_string(), &mut chosen);
    }
    if chosen.is_empty() {
        chosen.push((rest, "the only frame".into()));
    }
    chosen.sort_by_key(|c| c.0);
    Ok(chosen)
}

const BACKGROUND: Rgb = [1.0, 1.0, 1.0];
const NEUTRAL: Rgb = [0.80, 0.81, 0.84];
const CAGE: Rgb = [0.85, 0.33, 0.05];
const HANDLE: Rgb = [0.86, 0.08, 0.24];
const INK: [u8; 3] = [30, 30, 30];
/// Height of the title strip above the panels.
const TITLE: usize = 40;
/// Width of the colour bar column.
const BAR: usize = 150;
/// Height of the legend under the colour bar (two lines).
const LEGEND: usize = 50;

/// Renders one mesh panel (supersampled, then filtered down).
fn render_panel(
    camera: &Camera,
    options: &ReportOptions,
    vertices: &[Point],
    faces: &[[usize; 3]],
    colours: &[Rgb],
    overlay: impl FnOnce(&mut Canvas, &Camera),
) -> Image {
    let ss = options.supersample;
    let cam = camera.scaled(ss);
    let mut canvas = Canvas::new(cam.width, cam.height, BACKGROUND);
    draw_mesh(&mut canvas, &cam, vertices, faces, colours);
    overlay(&mut canvas, &cam);
    canvas.downsample(ss)
}

/// `rest.png`: the rest mesh, the rest cage's wireframe and the handles, from the front (the
/// main view) and from the side.
fn render_rest(file: &CagerFile, views: &Views, options: &ReportOptions) -> Result<Image> {
    let h = &file.header;
    let (w, ht) = (options.panel_width, options.panel_height * 3 / 2);
    let scene: Vec<Point> = h
        .rest_mesh
        .vertices
        .iter()
        .chain(&h.rest_cage.vertices)
        .copied()
        .collect();
    let colours = vec![NEUTRAL; h.rest_mesh.vertices.len()];
    let ss = options.supersample as f64;
    let mut img = Image::new(2 * w, ht + TITLE + 24, [255, 255, 255]);
    for (i, view) in [views.main, views.side].iter().enumerate() {
        let camera = Camera::framing(&scene, view, w, ht, 0.04)?;
        let panel = render_panel(
            &camera,
            options,
            &h.rest_mesh.vertices,
            &h.rest_mesh.faces,
            &colours,
            |canvas, cam| {
                draw_wireframe(
                    canvas,
                    cam,
                    &h.rest_cage.vertices,
                    &h.rest_cage.faces,
                    1.6 * ss,
                    CAGE,
                );
                let bias = 0.004 * (cam.width.max(cam.height) as f64) / cam.pixels_per_unit();
                for &r in &h.handles {
                    canvas.draw_dot(cam.project(h.rest_mesh.vertices[r]), 3.2 * ss, HANDLE, bias);
                }
            },
        );
        let x = (i * w) as i64;
        img.blit(&panel, x, (TITLE + 24) as i64);
        let label = if i == 0 { "front" } else { "side" };
        img.draw_text(x + 10, (TITLE + 28) as i64, label, 2, INK);
    }
    img.fill_rect(w as i64, (TITLE + 24) as i64, 1, ht as i64, [200, 200, 200]);
    img.draw_text(10, 12, "rest mesh, cage and handles", 2, INK);
    img.draw_text(
        10,
        TITLE as i64,
        &format!(
            "{} vertices, cage {}, {} handles",
            h.rest_mesh.vertices.len(),
            h.rest_cage.vertices.len(),
            h.handles.len()
        ),
        2,
        INK,
    );
    Ok(img)
}

/// Top of the mesh panels in `frame_NNNN.png` with input, in pixels (below the title lines).
pub const FRAME_PANEL_TOP: usize = TITLE + 24;

/// The camera of a frame image's panels (one for both, so that they compare pixel for pixel):
/// it frames the input, the reconstruction and, when drawn, the cage.
///
/// * `input`  n by 3 input positions if known, `recon` n by 3 reconstruction Φ C_k
/// * `cage`   m by 3 cage C_k when it is drawn over the reconstruction
pub fn frame_camera(
    input: Option<&[Point]>,
    recon: &[Point],
    cage: Option<&[Point]>,
    view: &View,
    options: &ReportOptions,
) -> Result<Camera> {
    let scene: Vec<Point> = input
        .unwrap_or_default()
        .iter()
        .chain(recon)
        .chain(cage.unwrap_or_default())
        .copied()
        .collect();
    Camera::framing(
        &scene,
        view,
        options.panel_width,
        options.panel_height,
        0.05,
    )
}

/// Draws cage `vertices` (#C by 3, `faces` #G by 3) over a rendered mesh: thin edges, faint
/// where hidden, and the vertices in front of the surface as dots.
fn draw_cage_overlay(
    canvas: &mut Canvas,
    cam: &Camera,
    vertices: &[Point],
    faces: &[[usize; 3]],
    ss: f64,
) {
    let style = LineStyle {
        width: 1.1 * ss,
        colour: CAGE,
        hidden_alpha: 0.15,
        visible_alpha: 0.8,
    };
    draw_wireframe_styled(canvas, cam, vertices, faces, &style);
    let bias = 0.004 * (cam.width.max(cam.height) as f64) / cam.pixels_per_unit();
    for &p in vertices {
        canvas.draw_dot(cam.project(p), 1.9 * ss, CAGE, bias);
    }
}

/// `frame_NNNN.png`: input and reconstruction side by side with the error colour bar, or the
/// reconstruction alone without input.
///
/// * `input`    (n by 3 input positions, n per-vertex errors in %, the frame's error) if known
/// * `recon`    n by 3 reconstruction Φ C_k
/// * `scale`    (top of the colour bar, largest shown vertex error), % of the diagonal (shared
///   by every shown frame)
fn render_frame(
    file: &CagerFile,
    k: usize,
    input: Option<(&[Point], &[f64], &FrameError)>,
    recon: &[Point],
    scale: (f64, f64),
    view: &View,
    options: &ReportOptions,
) -> Result<Image> {
    let faces = &file.header.rest_mesh.faces;
    let (pw, ph) = (options.panel_width, options.panel_height);
    let cage = options.cage_overlay.then(|| file.cage_f64(k));
    let camera = frame_camera(input.map(|i| i.0), recon, cage.as_deref(), view, options)?;
    let cage_faces = &file.header.rest_cage.faces;
    let ss = options.supersample as f64;
    let overlay = |canvas: &mut Canvas, cam: &Camera| {
        if let Some(c) = &cage {
            draw_cage_overlay(canvas, cam, c, cage_faces, ss);
        }
    };
    let name = file.header.frame_names.get(k).map_or("", String::as_str);
    let (mut img, title) = match input {
        Some((x, e, fe)) => {
            let neutral = vec![NEUTRAL; x.len()];
            let left = render_panel(&camera, options, x, faces, &neutral, |_, _| {});
            let (bar_max, error_max) = scale;
            let colours = colour::map_values(e, bar_max);
            let right = render_panel(&camera, options, recon, faces, &colours, overlay);
            let mut img = Image::new(2 * pw + BAR, ph + TITLE + 24, [255, 255, 255]);
            img.blit(&left, 0, (TITLE + 24) as i64);
            img.blit(&right, pw as i64, (TITLE + 24) as i64);
            img.fill_rect(
                pw as i64,
                (TITLE + 24) as i64,
                1,
                ph as i64,
                [200, 200, 200],
            );
            img.draw_text(10, TITLE as i64, "input", 2, INK);
            img.draw_text(pw as i64 + 10, TITLE as i64, "reconstruction", 2, INK);
            let bar = colour::BarRect {
                x: (2 * pw + 16) as i64,
                y: (TITLE + 24 + 40) as i64,
                width: 26,
                // Room below for the two legend lines.
                height: (ph - 80 - LEGEND) as i64,
            };
            colour::draw_colour_bar(&mut img, bar, bar_max, "%", "error");
            // The legend says where the top is and how far the worst vertex goes beyond it.
            let legend = [
                format!("top: p{COLOUR_BAR_PERCENTILE:.0}"),
                format!("max {error_max:.2}%"),
            ];
            for (i, line) in legend.iter().enumerate() {
                let y = bar.y + bar.height + 12 + 20 * i as i64;
                img.draw_text((2 * pw + 6) as i64, y, line, 2, INK);
            }
            let title = format!(
                "frame {k} ({name}): RMS {:.3}%  max {:.3}% of the diagonal",
                fe.rms, fe.max
            );
            (img, title)
        }
        None => {
            let neutral = vec![NEUTRAL; recon.len()];
            let panel = render_panel(&camera, options, recon, faces, &neutral, overlay);
            let title = format!("frame {k} ({name}): reconstruction, no input");
            let w = pw.max(Image::text_width(&title, 2) as usize + 20);
            let mut img = Image::new(w, ph + TITLE, [255, 255, 255]);
            img.blit(&panel, ((w - pw) / 2) as i64, TITLE as i64);
            (img, title)
        }
    };
    // Half size when the title would not fit (small panels).
    let size = if Image::text_width(&title, 2) + 20 > img.width as i64 {
        1
    } else {
        2
    };
    img.draw_text(10, 12, &title, size, INK);
    Ok(img)
}
