//! Helpers shared by the `cager` binary's test files: run it, read its output, find the data.
#![allow(dead_code)] // each test binary uses its own subset

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs the `cager` binary built for these tests.
pub fn cager(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cager"))
        .args(args)
        .output()
        .expect("run cager")
}

/// `../shared/data` (or `CAGER_SHARED_DATA`, see `build.rs`), or `None` (the data tests skip)
/// when it is not there; without it they are listed as ignored.
pub fn data() -> Option<PathBuf> {
    let p = PathBuf::from(env!("CAGER_SHARED_DATA_DIR"));
    if p.exists() {
        Some(p)
    } else {
        eprintln!("skipping: {} not found", p.display());
        None
    }
}

/// The embedded demo animation.
pub fn faerie() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/faerie.md2"))
}

pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Asserts success and returns stdout.
pub fn ok(out: &Output) -> String {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Asserts success and parses stdout as JSON.
pub fn json(out: &Output) -> serde_json::Value {
    serde_json::from_str(&ok(out)).expect("JSON on stdout")
}

/// Asserts a clean failure (non-zero exit, no panic) whose message contains every needle.
pub fn fails_with(out: &Output, needles: &[&str]) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "expected failure, stderr: {err}");
    assert!(!err.contains("panicked"), "panic: {err}");
    for n in needles {
        assert!(err.contains(n), "stderr lacks {n:?}: {err}");
    }
}

/// `viewer/` with its npm packages (three, esbuild, playwright-core, gltf-validator) installed:
/// runs `npm ci` there once per test binary when they are missing or older than the lock file.
/// `None` (the test skips, with the reason) when npm is missing or fails; on CI (`CI` set) fails.
pub fn viewer_npm() -> Option<PathBuf> {
    static INSTALLED: std::sync::OnceLock<Result<PathBuf, String>> = std::sync::OnceLock::new();
    let r = INSTALLED.get_or_init(|| {
        let viewer = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../viewer");
        let stamp = viewer.join("node_modules/.package-lock.json");
        let modified = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
        if modified(&stamp) >= modified(&viewer.join("package-lock.json")) && stamp.exists() {
            return Ok(viewer);
        }
        eprintln!("installing the viewer's npm packages (npm ci in viewer/)…");
        match Command::new("npm")
            .args(["ci", "--no-audit", "--no-fund"])
            .current_dir(&viewer)
            .output()
        {
            Ok(o) if o.status.success() => Ok(viewer),
            Ok(o) => Err(format!(
                "`npm ci` in viewer/ failed: {}",
                String::from_utf8_lossy(&o.stderr)
            )),
            Err(e) => Err(format!(
                "npm not found ({e}): install Node.js >= 18 with npm"
            )),
        }
    });
    match r {
        Ok(v) => Some(v.clone()),
        Err(why) if std::env::var_os("CI").is_some() => panic!("{why}"),
        Err(why) => {
            eprintln!("skipping: {why}");
            None
        }
    }
}
