//! `cager view`: serve the web viewer and cage editor of a .cager file on 127.0.0.1.

use super::{open_frames_with, FrameInputArgs};
use anyhow::{Context, Result};
use cager::container::CagerFile;
use cager::io::FrameSource;
use cager_view::{ViewOptions, ViewServer, Viewer};
use clap::Args;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct ViewArgs {
    /// The .cager file to show and edit (never overwritten).
    pub file: PathBuf,
    /// The input frames (a folder of meshes, mesh files, or an MD2 file): shown beside the
    /// reconstruction and used for error colouring. Without them only the reconstruction shows.
    #[arg(long, num_args = 1..)]
    pub frames: Vec<PathBuf>,
    #[command(flatten)]
    pub frame_input: FrameInputArgs,
    /// Port on 127.0.0.1 (0: a free port chosen by the system).
    #[arg(long, default_value_t = 0)]
    pub port: u16,
    /// Where Save writes the edited file (default: NAME.edited.cager beside the input).
    #[arg(long)]
    pub save_to: Option<PathBuf>,
    /// Do not open the page in a browser.
    #[arg(long)]
    pub no_open: bool,
    /// Stop after the first successful save (for scripts and tests).
    #[arg(long)]
    pub exit_after_save: bool,
    /// Send the page Φ kept to its K largest coordinates per vertex, refitted to the file's
    /// cages (n·K numbers instead of n·m: for meshes whose dense Φ is too large for the page).
    /// Says the gap it costs; edits away from the fitted motion see a larger one.
    #[arg(long, value_name = "K")]
    pub top_k: Option<usize>,
}

pub fn run(a: ViewArgs) -> Result<()> {
    let file = CagerFile::read(&a.file)?;
    let mut inputs = super::cager_inputs(&a.file, &file);
    inputs.extend(a.frames.iter().cloned());
    let save_to = a
        .save_to
        .clone()
        .unwrap_or_else(|| cager_view::default_save_path(&a.file));
    super::check_output(&save_to, cager::io::OutputKind::File, &inputs)?;
    let (frames, frames_note) = if a.frames.is_empty() {
        stored_frames(&file)
    } else {
        (
            Some(open_frames_with(&a.frames, &a.frame_input.options())?),
            None,
        )
    };
    let options = ViewOptions {
        input: a.file.clone(),
        save_to: a.save_to.clone(),
        port: a.port,
        exit_after_save: a.exit_after_save,
        frames_note,
        top_k: a.top_k,
    };
    eprintln!(
        "cager view: computing the cage coordinates of {} vertices{}…",
        file.header.rest_mesh.vertices.len(),
        if frames.is_some() {
            format!(", measuring {} frames", file.frame_count())
        } else {
            String::new()
        }
    );
    let cannot = || format!("cannot serve {}", a.file.display());
    let viewer = Viewer::new(file, frames, &options).with_context(cannot)?;
    if let Some(r) = viewer.top_k_report() {
        eprintln!("cager view: {r}");
    }
    let server = ViewServer::bind(viewer, &options).with_context(cannot)?;
    let url = server.url();
    // The URL is the first line of stdout, flushed: scripts wait for it. Without a reader (a
    // closed stdout) the page still serves.
    let _ = outln!("cager view: {url}").and_then(|()| crate::stdout::flush());
    eprintln!("serving until Ctrl-C");
    if !a.no_open {
        open_browser(&url);
    }
    let saved = server.run().with_context(cannot)?;
    if let Some(p) = saved {
        outln!("cager view: saved {}", p.display())?;
    }
    Ok(())
}

/// Without `--frames`: the frames the file names (as `cager report` does) when they open and
/// match the file, else `None` and why (printed, and shown in the page beside the controls
/// that need them).
fn stored_frames(file: &CagerFile) -> (Option<FrameSource>, Option<String>) {
    let (n, f) = (file.header.rest_mesh.vertices.len(), file.frame_count());
    let why = match &file.header.source {
        None => "the file does not say where its input frames are: start with --frames".to_string(),
        Some(src) => match FrameSource::open(Path::new(src)) {
            Err(e) => format!("the stored frames {src} cannot be opened ({e}): give --frames"),
            Ok(s) if s.len() != f => format!(
                "the stored frames {src} hold {} frames, the file {f}: give --frames",
                s.len()
            ),
            Ok(s) => match s.read_frame(0) {
                Ok(m) if m.vertices.len() == n => {
                    eprintln!("cager view: input frames from {src} (stored in the file)");
                    return (Some(s), None);
                }
                Ok(m) => format!(
                    "frame 0 of the stored frames {src} has {} vertices, the rest mesh {n}: \
                     give --frames",
                    m.vertices.len()
                ),
                Err(e) => format!("the stored frames {src} cannot be read ({e}): give --frames"),
            },
        },
    };
    eprintln!("note: {why}; showing the reconstruction only");
    (None, Some(why))
}

/// Asks the desktop to open `url`; a failure only prints a hint (the URL is on stdout).
fn open_browser(url: &str) {
    let opener = if cfg!(target_os = "macos") {
        "open"
    } else if cfg!(windows) {
        "explorer"
    } else {
        "xdg-open"
    };
    let spawned = std::process::Command::new(opener)
        .arg(url)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn();
    if spawned.is_err() {
        eprintln!("cannot start {opener}: open {url} in a browser");
    }
}
