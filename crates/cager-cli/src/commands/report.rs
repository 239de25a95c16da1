//! `cager report`: the visual report of a .cager file (PNG renders, SVG plots, index.html).

use super::{open_frames_with, print_json, FrameInputArgs};
use crate::progress;
use anyhow::{Context, Result};
use cager::container::CagerFile;
use cager::io::FrameSource;
use cager_report::render::View;
use cager_report::{write_report_with_progress, ReportOptions, ReportSummary, STAGE_MEASURE};
use clap::Args;
use std::path::{Path, PathBuf};

/// Drawing options shared by `cager report` and `cager fit --report`.
#[derive(Args, Clone, Debug)]
pub struct ReportArgs {
    /// Frames to render, comma separated (default: the rest frame, the worst-RMS frame and the
    /// middle frame).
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
    /// Camera angle around the up axis, degrees.
    #[arg(long, default_value_t = 30.0, allow_negative_numbers = true)]
    pub azimuth: f64,
    /// Camera angle above the horizontal, degrees.
    #[arg(long, default_value_t = 15.0, allow_negative_numbers = true)]
    pub elevation: f64,
}

impl ReportArgs {
    fn options(&self, file: &CagerFile) -> ReportOptions {
        let auto = View::auto(&file.header.rest_mesh.vertices);
        let up_axis = match self.up.as_deref() {
            Some("x") => 0,
            Some("y") => 1,
            Some("z") => 2,
            _ => auto.up_axis,
        };
        ReportOptions {
            panel_width: self.panel_width,
            panel_height: self.panel_height,
            supersample: self.supersample,
            view: Some(View {
                up_axis,
                azimuth_deg: self.azimuth,
                elevation_deg: self.elevation,
            }),
            show_frames: self.show_frames.clone(),
            use_stored_errors: false,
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
    let summary = make(&file, source.as_ref(), &a.report, &a.output, a.json, false)?;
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
/// its notes on stderr.
/// Writes the report; `fresh_fit`: the file was just fitted to `frames`, so its stored
/// per-frame errors are used instead of measuring every frame again.
pub fn make(
    file: &CagerFile,
    frames: Option<&FrameSource>,
    args: &ReportArgs,
    out_dir: &Path,
    quiet: bool,
    fresh_fit: bool,
) -> Result<ReportSummary> {
    let f = file.frame_count();
    let renders = args.show_frames.as_ref().map_or(3, Vec::len) + 1;
    let bar = progress::bar(f + renders, "report", quiet);
    let mut summary = super::write_folder(out_dir, |work| {
        Ok(write_report_with_progress(
            file,
            frames,
            &ReportOptions {
                use_stored_errors: fresh_fit,
                ..args.options(file)
            },
            work,
            &|stage, done, total| {
                // One bar: measuring every frame, then rendering the images.
                if stage == STAGE_MEASURE {
                    bar.set_position(done as u64);
                } else {
                    bar.set_length((f + total) as u64);
                    bar.set_position((f + done) as u64);
                }
                bar.set_message(stage.to_string());
            },
        )?)
    })
    .with_context(|| format!("the report in {} could not be written", out_dir.display()))?;
    summary.out_dir = out_dir.to_path_buf();
    bar.finish_and_clear();
    for n in &summary.notes {
        eprintln!("note: {n}");
    }
    Ok(summary)
}
