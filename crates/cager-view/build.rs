//! Builds the viewer's front-end (`viewer/` at the workspace root) into `$OUT_DIR/viewer.js`,
//! which `src/lib.rs` embeds: the binary then serves the page with no network at run time.
//!
//! Steps: `npm ci` in `viewer/` when its dependencies are missing or older than
//! `package-lock.json` (a stamp file records the last successful install), then
//! `node viewer/build.mjs $OUT_DIR/viewer.js` (esbuild bundles `viewer/src/main.js` and three.js).
//! Without node/npm the build stops with a message that says what to install.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::SystemTime;

/// Written into `viewer/node_modules` after a successful `npm ci`.
const STAMP: &str = ".cager-npm-ci-stamp";

fn main() {
    let manifest = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let viewer = manifest.join("../../viewer");
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("set by cargo")).join("viewer.js");
    for p in [
        "src",
        "index.html",
        "build.mjs",
        "package.json",
        "package-lock.json",
    ] {
        println!("cargo:rerun-if-changed={}", viewer.join(p).display());
    }
    if let Err(msg) = build(&viewer, &out) {
        eprintln!(
            "\nerror: cannot build the cager viewer front-end ({}):\n{msg}\n",
            viewer.display()
        );
        std::process::exit(1);
    }
}

fn build(viewer: &Path, out: &Path) -> Result<(), String> {
    let lock = viewer.join("package-lock.json");
    if !lock.is_file() {
        return Err(format!("{} is missing", lock.display()));
    }
    let stamp = viewer.join("node_modules").join(STAMP);
    if modified(&stamp) < modified(&lock) {
        run(
            Command::new(npm())
                .arg("ci")
                .arg("--no-audit")
                .arg("--no-fund")
                .current_dir(viewer),
            "npm ci",
        )?;
        std::fs::write(
            &stamp,
            b"npm ci done; cager-view/build.rs reruns it when package-lock.json is newer\n",
        )
        .map_err(|e| format!("cannot write {}: {e}", stamp.display()))?;
    }
    run(
        Command::new("node")
            .arg("build.mjs")
            .arg(out)
            .current_dir(viewer),
        "node build.mjs",
    )
}

/// Modification time, or the epoch for a missing file (so a missing stamp is always older).
fn modified(p: &Path) -> SystemTime {
    std::fs::metadata(p)
        .and_then(|m| m.modified())
        .unwrap_or(SystemTime::UNIX_EPOCH)
}

fn npm() -> &'static str {
    if cfg!(windows) {
        "npm.cmd"
    } else {
        "npm"
    }
}

fn run(cmd: &mut Command, what: &str) -> Result<(), String> {
    match cmd.status() {
        Ok(s) if s.success() => Ok(()),
        Ok(s) => Err(format!("`{what}` failed ({s}); its output is above")),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Err(format!(
            "`{what}`: {e}. The viewer needs Node.js 18 or newer with npm on PATH \
             (e.g. `apt-get install nodejs npm`, or from nodejs.org); the first build downloads \
             its npm dependencies (three, esbuild, playwright-core)."
        )),
        Err(e) => Err(format!("`{what}`: {e}")),
    }
}
