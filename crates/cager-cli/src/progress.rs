//! Progress: bars and spinners drawn on a terminal, silent when stderr is piped or `--json` is
//! asked for. `CAGER_PROGRESS=plain` prints one line per finished stage instead (logs, tests).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// A bar over `len` steps labelled `what`; hidden unless stderr is a terminal and `quiet` is false.
pub fn bar(len: usize, what: &str, quiet: bool) -> ProgressBar {
    let pb = ProgressBar::new(len as u64);
    if quiet || !std::io::stderr().is_terminal() {
        pb.set_draw_target(ProgressDrawTarget::hidden());
    }
    pb.set_style(bar_style());
    pb.set_message(what.to_string());
    pb
}

fn bar_style() -> ProgressStyle {
    ProgressStyle::with_template("{msg:>12} [{bar:40}] {pos}/{len} {elapsed_precise} eta {eta}")
        .expect("static template")
        .progress_chars("=> ")
}

/// How stages are shown.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    Hidden,
    Terminal,
    Plain,
}

/// The stages of a long command, one after the other: a spinner with the stage's name and its
/// elapsed time, then a bar once the stage counts steps (frames).
pub struct Stages {
    pb: ProgressBar,
    mode: Mode,
    /// The stage running and when it started (for the plain lines).
    current: Mutex<Option<(String, Instant)>>,
}

impl Stages {
    /// Shown on a terminal unless `quiet`; as plain lines when `CAGER_PROGRESS=plain`.
    pub fn new(quiet: bool) -> Self {
        let plain = std::env::var("CAGER_PROGRESS").is_ok_and(|v| v == "plain");
        let mode = if quiet {
            Mode::Hidden
        } else if plain {
            Mode::Plain
        } else if std::io::stderr().is_terminal() {
            Mode::Terminal
        } else {
            Mode::Hidden
        };
        let pb = ProgressBar::new_spinner();
        if mode != Mode::Terminal {
            pb.set_draw_target(ProgressDrawTarget::hidden());
        }
        Stages {
            pb,
            mode,
            current: Mutex::new(None),
        }
    }

    /// Starts the stage `what` (ending the one before).
    pub fn stage(&self, what: &str) {
        self.end_current();
        *self.lock() = Some((what.to_string(), Instant::now()));
        self.pb.set_style(
            ProgressStyle::with_template("{spinner} {msg} {elapsed}").expect("static template"),
        );
        self.pb.set_message(what.to_string());
        self.pb.enable_steady_tick(Duration::from_millis(120));
    }

    /// `done` of `total` steps of the current stage: the spinner becomes a bar.
    pub fn steps(&self, done: usize, total: usize) {
        if self.pb.length() != Some(total as u64) {
            self.pb.disable_steady_tick();
            self.pb.set_style(bar_style());
            self.pb.set_length(total as u64);
            self.pb.reset_elapsed();
            self.pb.set_message("frames");
        }
        self.pb.set_position(done as u64);
    }

    /// Ends the last stage and clears the line.
    pub fn finish(&self) {
        self.end_current();
        self.pb.finish_and_clear();
    }

    fn end_current(&self) {
        if let Some((what, t)) = self.lock().take() {
            if self.mode == Mode::Plain {
                eprintln!("{what}: {:.2} s", t.elapsed().as_secs_f64());
            }
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Option<(String, Instant)>> {
        self.current.lock().unwrap_or_else(|e| e.into_inner())
    }
}

impl Drop for Stages {
    fn drop(&mut self) {
        // On an error the line is cleared before the message is printed.
        self.pb.finish_and_clear();
    }
}
