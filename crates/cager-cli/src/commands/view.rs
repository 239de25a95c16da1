//! `cager view`: serve the web viewer and cage editor of a .cager file on 127.0.0.1.

use super::{open_frames_with, FrameInputArgs};
use anyhow::{Context, Result};
use cager::container::CagerFile;
use cager_view::{serve, ViewOptions};
use clap::Args;
use std::path::PathBuf;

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
    let frames = if a.frames.is_empty() {
        None
    } else {
        Some(open_frames_with(&a.frames, &a.frame_input.options())?)
    };
    let options = ViewOptions {
        input: a.file.clone(),
        save_to: a.save_to.clone(),
        port: a.port,
        exit_after_save: a.exit_after_save,
    };
    eprintln!(
        "cager view: computing the cage coordinates of {} vertices…",
        file.header.rest_mesh.vertices.len()
    );
    let no_open = a.no_open;
    let saved = serve(file, frames, &options, |url| {
        // The URL is the first line of stdout, flushed: scripts wait for it. Without a
        // reader (a closed stdout) the page still serves.
        let _ = outln!("cager view: {url}").and_then(|()| crate::stdout::flush());
        eprintln!("serving until Ctrl-C");
        if !no_open {
            open_browser(url);
        }
    })
    .with_context(|| format!("cannot serve {}", a.file.display()))?;
    if let Some(p) = saved {
        outln!("cager view: saved {}", p.display())?;
    }
    Ok(())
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
