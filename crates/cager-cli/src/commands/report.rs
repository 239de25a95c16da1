//! `cager report`: the visual report of a .cager file (PNG renders, SVG plots, index.html).

use super::{open_frames_with, print_json, FrameInputArgs};
use crate::progress;
use anyhow::{Context, Result};
use cager::codec::{parse_percent, ErrorKind};
use cager::container::CagerFile;
use cager::io::FrameSource;
use cager::pipeline::FitReport;
use cager_report::{
    write_fit_report, write_report_with_progress, ErrorBound, ReportOptions, ReportSummary,
    STAGE_MEASURE,
};
use clap::Args;
use std::path::{Path, PathBuf};

/// Drawing options shared by `cager report` and `cager fit --report`.
#[derive(Args, Clone, Debug)]
pub struct ReportArgs {
    /// Frames to render, comma separated (default: the worst-RMS frame, the worst single-vertex
    /// frame and a median one).
    #[arg(long, value_delimiter = ',')]
    pub show_frames: Option<Vec<usize>>,
    /// Width of one mesh panel in pixels.
    #[arg(long, default_value_t = ReportOptions::default().panel_width)]
    pub panel_width: usize,
    /// Height of one mesh panel in pixels.
    #[arg(long, default_value_t = ReportOptions::default().panel_height)]
    pub panel_height: usize,
    /// Samples per pixel along each axis (anti-aliasing).
    #[arg(long, default_value_t = ReportOptions::default().supersample)]
    pub supersample: usize,
    /// The world axis drawn upward: x, y or z (default: the rest mesh's longest side).
    #[arg(long, value_parser = ["x", "y", "z"])]
    pub up: Option<String>,
    /// Camera angle around the up axis, degrees (default: 30° from the front read from the
    /// data; see docs/report.md).
    #[arg(long, allow_negative_numbers = true)]
    pub azimuth: Option<f64>,
    /// Camera angle above the horizontal, degrees.
    #[arg(long, default_value_t = ReportOptions::default().elevation_deg, allow_negative_numbers = true)]
    pub elevation: f64,
    /// Draw each frame's fitted cage over the reconstruction (the default).
    #[arg(long, overrides_with = "no_cage_overlay")]
    pub cage_overlay: bool,
    /// Leave the cage out of the frame images.
    #[arg(long, overrides_with = "cage_overlay")]
    pub no_cage_overlay: bool,
    /// An error bound to mark on the error plot, % of the rest bounding-box diagonal (e.g.
    /// 0.5% or 0.5); the page counts the frames above it.
    #[arg(long, value_name = "PCT", value_parser = parse_bound)]
    pub max_error: Option<f64>,
    /// What --max-error bounds per frame: rms or max vertex distance.
    #[arg(long, default_value = "rms")]
    pub max_error_kind: ErrorKind,
}

fn parse_bound(s: &str) -> std::result::Result<f64, String> {
    parse_percent(s).map_err(|e| e.to_string())
}

impl ReportArgs {
    fn options(&self) -> ReportOptions {
        let up_axis = match self.up.as_deref() {
            Some("x") => Some(0),
            Some("y") => Some(1),
            Some("z") => Some(2),
            _ => None,
        };
        ReportOptions {
            panel_width: self.panel_width,
            panel_height: self.panel_height,
            supersample: self.supersample,
            up_axis,
            azimuth_deg: self.azimuth,
            elevation_deg: self.elevation,
            show_frames: self.show_frames.clone(),
            cage_overlay: self.cage_overlay || !self.no_cage_overlay,
            error_bound: self.max_error.map(|percent| ErrorBound {
                percent,
                kind: self.max_error_kind,
            }),
        }
    }
}

#[derive(Args, Debug)]
pub struct ReportCmdArgs {
    /// The .cager file.
    pub file: PathBuf,
    /// The report folder (created if missing).
    #[arg(short, long)]
    pub output: PathBuf,
    /// The input frames (a folder, an MD2 file or a list of files), for per-vertex errors;
    /// default: the source stored in the file when it still exists.
    #[arg(long, num_args = 1..)]
    pub frames: Vec<PathBuf>,
    #[command(flatten)]
    pub frame_input: FrameInputArgs,
    #[command(flatten)]
    pub report: ReportArgs,
    /// Print the summary of the files written as JSON (no progress bar).
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: ReportCmdArgs) -> Result<()> {
    let file = CagerFile::read(&a.file)?;
    let mut inputs = super::cager_inputs(&a.file, &file);
    inputs.extend(a.frames.iter().cloned());
    super::check_output(&a.output, cager::io::OutputKind::Folder, &inputs)?;
    let source = if a.frames.is_empty() {
        stored_source(&file)
    } else {
        Some(open_frames_with(&a.frames, &a.frame_input.options())?)
    };
    let summary = make(&file, source.as_ref(), None, &a.report, &a.output, a.json)?;
    if a.json {
        print_json(&summary)
    } else {
        outln!(
            "wrote {} ({} files) in {:.1} s",
            a.output.join("index.html").display(),
            summary.files.len(),
            summary.seconds
        )?;
        Ok(())
    }
}

/// The frames named by the file's `source`, if that path still opens; otherwise `None`, with
/// the reason on stderr.
fn stored_source(file: &CagerFile) -> Option<FrameSource> {
    let Some(src) = &file.header.source else {
        eprintln!(
            "note: the file does not say where its frames are and --frames was not given: \
             rendering the reconstruction only"
        );
        return None;
    };
    match FrameSource::open(Path::new(src)) {
        Ok(s) => Some(s),
        Err(e) => {
            eprintln!(
                "note: the stored frames {src} cannot be opened ({e}): rendering the \
                 reconstruction only (give --frames)"
            );
            None
        }
    }
}

/// Writes the report of `file` into `out_dir`, with a progress bar unless `quiet`, and prints
/// its notes on stderr; `fit`: the fit that just made `file` from `frames`, whose errors are
/// used instead of measuring every frame again.
pub fn make(
    file: &CagerFile,
    frames: Option<&FrameSource>,
    fit: Option<&FitReport>,
    args: &ReportArgs,
    out_dir: &Path,
    quiet: bool,
) -> Result<ReportSummary> {
    let f = file.frame_count();
    let renders = args.show_frames.as_ref().map_or(3, Vec::len) + 1;
    let bar = progress::bar(f + renders, "report", quiet);
    let options = args.options();
    let progress = |stage: &str, done: usize, total: usize| {
        // One bar: measuring every frame, then rendering the images.
        if stage == STAGE_MEASURE {
            bar.set_position(done as u64);
        } else {
            bar.set_length((f + total) as u64);
            bar.set_position((f + done) as u64);
        }
        bar.set_message(stage.to_string());
    };
    let mut summary = super::write_folder(out_dir, |work| {
        Ok(match (fit, frames) {
            (Some(fit), Some(src)) => write_fit_report(file, fit, src, &options, work, &progress)?,
            _ => write_report_with_progress(file, frames, &options, work, &progress)?,
        })
    })
    .with_context(|| format!("the report in {} could not be written", out_dir.display()))?;
    summary.out_dir = out_dir.to_path_buf();
    bar.finish_and_clear();
    for n in &summary.notes {
        eprintln!("note: {n}");
    }
    Ok(summary)
}
