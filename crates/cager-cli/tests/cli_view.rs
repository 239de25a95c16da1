//! `cager view` end to end: a real browser (headless Chromium driven by playwright-core, see
//! viewer/test/e2e.mjs) plays, drags a cage vertex, propagates the edit over a frame range and
//! saves; the saved file must differ from the input exactly there. Also the command's refusals.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use cager::container::CagerFile;

mod common;

const FAERIE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/faerie.md2");

fn cager() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cager"))
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The browser, or `None` (skip) when it or the viewer's npm packages are missing; on CI (`CI`
/// set) a missing browser or npm fails.
fn chromium() -> Option<PathBuf> {
    let driver =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../viewer/node_modules/playwright-core");
    if !driver.is_dir() {
        if std::env::var_os("CI").is_some() {
            panic!("viewer/node_modules is missing: .ci/run installs it (npm ci in viewer/)");
        }
        eprintln!("skipping the browser test: viewer/node_modules is missing (npm ci in viewer/)");
        return None;
    }
    let p = PathBuf::from(std::env::var("CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".into()));
    if p.exists() {
        return Some(p);
    }
    if std::env::var_os("CI").is_some() {
        panic!(
            "{} is missing: .ci/run installs it (apt-get install chromium)",
            p.display()
        );
    }
    eprintln!(
        "skipping the browser test: {} not found (apt-get install chromium)",
        p.display()
    );
    None
}

/// The demo's fit of the embedded MD2 (366 vertices, 80-vertex cage, 198 frames).
fn demo_fit(dir: &Path) -> PathBuf {
    let out = dir.join("faerie.cager");
    let st = cager()
        .args(["demo", "--json", "-o", s(&out)])
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    out
}

/// Where the browser tests keep their screenshots: `CAGER_TEST_ARTIFACTS`, else the target's
/// tmp folder.
fn artifacts() -> PathBuf {
    std::env::var_os("CAGER_TEST_ARTIFACTS")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_TARGET_TMPDIR")).join("test-artifacts"))
}

/// Runs `node viewer/test/SCRIPT URL ARTIFACTS [extra]` with `browser`, asserts it succeeded and
/// returns the JSON of its last line of stdout (null when it printed none).
fn browser_script(script: &str, browser: &Path, url: &str, extra: &[&str]) -> serde_json::Value {
    let artifacts = artifacts();
    let run = Command::new("node")
        .arg(format!("test/{script}"))
        .args([url, s(&artifacts)])
        .args(extra)
        .env("CHROMIUM", browser)
        .current_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../viewer"))
        .output()
        .expect("run node (the browser test needs Node.js)");
    let out = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{script} failed:\n{out}\n{}",
        String::from_utf8_lossy(&run.stderr)
    );
    out.lines().last().map_or(serde_json::Value::Null, |l| {
        serde_json::from_str(l).unwrap()
    })
}

/// Kills the server if the test ends early.
struct Server(Child);
impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Weight of the page's propagation (viewer/src/cage.js `falloff`): 1 at k, smoothstep to 0
/// just outside a..b.
fn falloff(t: usize, k: usize, a: usize, b: usize) -> f64 {
    if t < a || t > b {
        return 0.0;
    }
    if t == k {
        return 1.0;
    }
    let s = if t < k {
        (t - a + 1) as f64 / (k - a + 1) as f64
    } else {
        (b + 1 - t) as f64 / (b + 1 - k) as f64
    };
    s * s * (3.0 - 2.0 * s)
}

#[test]
fn browser_drags_a_cage_vertex_and_the_saved_file_differs_exactly_there() {
    let Some(browser) = chromium() else { return };
    let dir = tempfile::tempdir().unwrap();
    let input = demo_fit(dir.path());
    let input_bytes = std::fs::read(&input).unwrap();

    let (mut server, url) = spawn_view(
        &[s(&input), "--frames", FAERIE, "--exit-after-save"],
        Stdio::inherit(),
    );
    assert!(
        url.starts_with("http://127.0.0.1:") && url.ends_with('/'),
        "{url}"
    );

    let report = browser_script("e2e.mjs", &browser, &url, &[]);
    eprintln!("e2e: {report}");

    // The server ends by itself after the save.
    let t0 = Instant::now();
    let status = loop {
        if let Some(st) = server.0.try_wait().unwrap() {
            break st;
        }
        assert!(
            t0.elapsed() < Duration::from_secs(30),
            "the server did not stop after the save"
        );
        std::thread::sleep(Duration::from_millis(50));
    };
    assert!(status.success());

    let screenshot = artifacts().join("viewer.png");
    let png = std::fs::read(&screenshot).unwrap();
    assert!(
        png.starts_with(b"\x89PNG") && png.len() > 20_000,
        "screenshot {}",
        screenshot.display()
    );
    eprintln!("screenshot: {}", screenshot.display());

    let saved_path = dir.path().join("faerie.edited.cager");
    assert_eq!(report["saved"]["path"], s(&saved_path));
    assert_eq!(
        std::fs::read(&input).unwrap(),
        input_bytes,
        "the input is untouched"
    );
    let (a, b) = (
        CagerFile::read(&input).unwrap(),
        CagerFile::read(&saved_path).unwrap(),
    );
    assert_eq!(
        a.header, b.header,
        "rest mesh, rest cage, handles, names unchanged"
    );

    let idx = |key: &str| report[key].as_u64().unwrap() as usize;
    let (k, j) = (idx("frame"), idx("vertex"));
    let (lo, hi) = (
        report["range"][0].as_u64().unwrap() as usize,
        report["range"][1].as_u64().unwrap() as usize,
    );
    assert!(report["played"].as_u64().unwrap() >= 3, "frames played");
    let after: Vec<f32> = report["after"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap() as f32)
        .collect();
    assert_eq!(
        b.cages[k][j].to_vec(),
        after,
        "the dragged position is saved"
    );
    let delta: Vec<f64> = (0..3)
        .map(|d| (b.cages[k][j][d] - a.cages[k][j][d]) as f64)
        .collect();
    assert!(delta.iter().any(|&x| x != 0.0));

    for t in 0..a.frame_count() {
        for i in 0..a.cages[t].len() {
            let same = a.cages[t][i].map(f32::to_bits) == b.cages[t][i].map(f32::to_bits);
            if i != j || t < lo || t > hi {
                assert!(
                    same,
                    "frame {t}, cage vertex {i} changed but was not edited"
                );
                continue;
            }
            assert!(
                !same,
                "frame {t} of the range {lo}..{hi}: vertex {j} did not move"
            );
            let w = falloff(t, k, lo, hi);
            for (d, &full) in delta.iter().enumerate() {
                let moved = (b.cages[t][i][d] - a.cages[t][i][d]) as f64;
                assert!(
                    (moved - w * full).abs() < 1e-5,
                    "frame {t}: moved {moved}, expected {} (weight {w})",
                    w * full
                );
            }
        }
    }
    let summary = &b.summary;
    assert_eq!(summary["edited_cage_vertices"], 1);
    assert_eq!(
        summary["edited_frames"].as_array().unwrap().len(),
        hi - lo + 1
    );
}

#[test]
fn view_refuses_bad_input_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let run = |args: &[&str]| {
        let out = cager().args(args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr).into_owned();
        assert!(!out.status.success(), "expected failure: {err}");
        assert!(!err.contains("panicked"), "{err}");
        err
    };
    let missing = dir.path().join("missing.cager");
    assert!(run(&["view", s(&missing), "--no-open"]).contains("missing.cager"));
    let input = demo_fit(dir.path());
    let err = run(&["view", s(&input), "--no-open", "--save-to", s(&input)]);
    assert!(err.contains("the output is the input"), "{err}");
    // A folder of 1 frame for a 198-frame fit.
    let frames = dir.path().join("frames");
    std::fs::create_dir(&frames).unwrap();
    let f = CagerFile::read(&input).unwrap();
    cager::io::write_mesh(&frames.join("f0.obj"), &f.header.rest_mesh).unwrap();
    let err = run(&["view", s(&input), "--no-open", "--frames", s(&frames)]);
    assert!(
        err.contains("1 frames") && err.contains("198 cages"),
        "{err}"
    );
}

/// Starts `cager view FILE --no-open` and returns the server and its URL.
fn start_view(file: &Path) -> (Server, String) {
    spawn_view(&[s(file)], Stdio::null())
}

/// Starts `cager view ARGS --no-open --port 0` and returns the server and its URL (the first
/// line of its stdout).
fn spawn_view(args: &[&str], stderr: Stdio) -> (Server, String) {
    let mut child = cager()
        .arg("view")
        .args(args)
        .args(["--no-open", "--port", "0"])
        .stdout(Stdio::piped())
        .stderr(stderr)
        .spawn()
        .unwrap();
    let mut stdout = BufReader::new(child.stdout.take().unwrap());
    let server = Server(child);
    let mut first = String::new();
    stdout.read_line(&mut first).unwrap();
    let url = first
        .trim()
        .strip_prefix("cager view: ")
        .unwrap_or_else(|| panic!("first line is not the URL: {first:?}"))
        .to_string();
    (server, url)
}

/// `GET /api/meta` of the server at `url`, as JSON.
fn meta(url: &str) -> serde_json::Value {
    use std::io::{Read, Write};
    let host = url.trim_start_matches("http://").trim_end_matches('/');
    let mut tcp = std::net::TcpStream::connect(host).unwrap();
    write!(tcp, "GET /api/meta HTTP/1.1\r\nHost: {host}\r\n\r\n").unwrap();
    let mut answer = String::new();
    tcp.read_to_string(&mut answer).unwrap();
    let body = answer.split_once("\r\n\r\n").unwrap().1;
    serde_json::from_str(body).unwrap()
}

#[test]
fn without_frames_the_stored_ones_are_used_or_the_page_says_why() {
    let dir = tempfile::tempdir().unwrap();
    let input = demo_fit(dir.path());
    let mut f = CagerFile::read(&input).unwrap();

    // The file names its frames: they are used as if given with --frames.
    f.header.source = Some(s(&std::fs::canonicalize(FAERIE).unwrap()).to_string());
    let stored = dir.path().join("stored.cager");
    f.write(&stored).unwrap();
    let (_server, url) = start_view(&stored);
    let m = meta(&url);
    assert_eq!(m["has_frames"], true, "{m}");
    assert_eq!(m["frames_note"], serde_json::Value::Null);
    let rms = m["frame_errors"]["rms"].as_array().unwrap();
    assert_eq!(rms.len(), 198);
    assert!(rms.iter().any(|x| x.as_f64().unwrap() > 0.01), "{rms:?}");

    // It does not, or they are gone: reconstruction only, and the page says why.
    for (name, source, why) in [
        ("none.cager", None, "does not say where"),
        (
            "gone.cager",
            Some(s(&dir.path().join("gone.md2")).to_string()),
            "cannot be opened",
        ),
    ] {
        f.header.source = source;
        let file = dir.path().join(name);
        f.write(&file).unwrap();
        let (_server, url) = start_view(&file);
        let m = meta(&url);
        assert_eq!(m["has_frames"], false, "{m}");
        let note = m["frames_note"].as_str().unwrap();
        assert!(note.contains(why) && note.contains("--frames"), "{note}");
        assert_eq!(m["frame_errors"], serde_json::Value::Null);
        if name != "none.cager" {
            continue;
        }
        let Some(browser) = chromium() else { continue };
        browser_script("e2e.mjs", &browser, &url, &["--no-frames"]);
    }
}

/// The numbers of a JSON array.
fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn browser_blends_key_frames_and_the_pose_is_the_library_pose() {
    let Some(browser) = chromium() else { return };
    let dir = tempfile::tempdir().unwrap();
    let input = demo_fit(dir.path());
    let (mut server, url) = spawn_view(&[s(&input), "--exit-after-save"], Stdio::null());
    let report = browser_script("blend.mjs", &browser, &url, &[]);
    eprintln!("blend: {}", report["timings"]);
    let t0 = Instant::now();
    while server.0.try_wait().unwrap().is_none() {
        assert!(t0.elapsed() < Duration::from_secs(30), "no stop after save");
        std::thread::sleep(Duration::from_millis(50));
    }

    // Every pose the page showed is the library's Blender pose of the file's key cages, for
    // the same method and weights (the server runs the same code: equal to 1e-12 of the
    // diagonal, which only a different computation would exceed).
    let file = CagerFile::read(&input).unwrap();
    let h = &file.header;
    let diag = cager::mesh::bounding_box_diagonal(&h.rest_cage.vertices);
    let poses = report["poses"].as_array().unwrap();
    let mut methods = std::collections::BTreeSet::new();
    let mut extrapolated = false;
    let mut library_poses = Vec::new();
    for p in poses {
        let method: cager::interp::InterpMethod = p["method"].as_str().unwrap().parse().unwrap();
        let keys: Vec<usize> = numbers(&p["keys"]).iter().map(|&k| k as usize).collect();
        let weights = numbers(&p["weights"]);
        let cages: Vec<Vec<cager::Point>> = keys.iter().map(|&k| file.cage_f64(k)).collect();
        let refs: Vec<&[cager::Point]> = cages.iter().map(Vec::as_slice).collect();
        let want =
            cager::interp::Blender::new(&h.rest_cage.vertices, &h.rest_cage.faces, &refs, method)
                .unwrap()
                .pose(&weights)
                .unwrap();
        let got = numbers(&p["cage"]);
        let worst = want
            .positions
            .iter()
            .flatten()
            .zip(&got)
            .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
        assert!(
            worst <= 1e-12 * diag,
            "{}: {method:?} {keys:?} {weights:?}: off by {worst}",
            p["what"]
        );
        // A pose that is no key: it moved away from every key cage.
        for c in &cages {
            let d = c
                .iter()
                .flatten()
                .zip(&got)
                .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
            assert!(d > 1e-4 * diag, "{}: the pose is a key", p["what"]);
        }
        methods.insert(format!("{method:?}"));
        extrapolated |= weights.iter().any(|&w| w < 0.0);
        library_poses.push(want.positions);
    }
    assert_eq!(
        methods.len(),
        3,
        "linear, rigid and shells shown: {methods:?}"
    );
    assert!(
        extrapolated
            && poses
                .iter()
                .any(|p| p["keys"].as_array().unwrap().len() == 3)
    );
    // The shown mesh of the first in-between is Φ·C of the library's pose (f32 in the page).
    let phi = h.rest_coordinates().unwrap();
    let at = poses
        .iter()
        .position(|p| p["what"] == "in-between")
        .unwrap();
    let want = cager::fit::apply_cage(phi.as_ref(), &library_poses[at]);
    let shown = numbers(&report["mesh"]);
    assert_eq!(shown.len(), 3 * want.len());
    let worst = want
        .iter()
        .flatten()
        .zip(&shown)
        .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
    assert!(worst <= 1e-5 * diag, "the shown mesh is off by {worst}");

    // The last pose was stored in one frame and saved; nothing else changed.
    let saved = CagerFile::read(Path::new(report["saved"]["path"].as_str().unwrap())).unwrap();
    let frame = report["frame"].as_u64().unwrap() as usize;
    let last = library_poses.last().unwrap();
    for t in 0..file.frame_count() {
        for (i, p) in saved.cages[t].iter().enumerate() {
            let want = if t == frame {
                last[i].map(|c| c as f32)
            } else {
                file.cages[t][i]
            };
            assert_eq!(*p, want, "frame {t}, cage vertex {i}");
        }
    }
}

#[test]
fn browser_draws_the_top_k_mesh_the_library_computes_in_both_modes() {
    let Some(browser) = chromium() else { return };
    let dir = tempfile::tempdir().unwrap();
    let input = demo_fit(dir.path());
    let (mut server, url) = spawn_view(
        &[s(&input), "--frames", FAERIE, "--top-k", "12"],
        Stdio::null(),
    );
    let m = meta(&url);
    let report = &m["phi_top_k"];
    assert_eq!(report["k"], 12, "{m}");
    let page = browser_script("top_k.mjs", &browser, &url, &[]);
    let _ = server.0.kill();
    assert!(
        page["label"].as_str().unwrap().contains("top-12 Φ"),
        "{}",
        page["label"]
    );

    // The page's frame 0 is the library's top-K product (f32 weights), not the dense one.
    let file = CagerFile::read(&input).unwrap();
    let h = &file.header;
    let cages: Vec<Vec<[f64; 3]>> = (0..file.frame_count()).map(|k| file.cage_f64(k)).collect();
    let (top, _) = cager::coords::TopK::for_cages(
        h.coords().unwrap(),
        &h.rest_cage,
        &h.rest_mesh.vertices,
        &cages,
        12,
    )
    .unwrap();
    let want = top.apply(&cages[0]).unwrap();
    let dense = h.rest_coordinates().unwrap();
    let full = {
        use cager::pipeline::CageProduct;
        dense.reconstruct(&cages[..1]).unwrap().remove(0)
    };
    let d = cager::mesh::bounding_box_diagonal(&h.rest_mesh.vertices);
    let recon: Vec<f64> = page["recon"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(recon.len(), 3 * want.len());
    let (mut to_top, mut to_dense) = (0.0f64, 0.0f64);
    for (i, (w, f)) in want.iter().zip(&full).enumerate() {
        for c in 0..3 {
            to_top = to_top.max((recon[3 * i + c] - w[c]).abs());
            to_dense = to_dense.max((recon[3 * i + c] - f[c]).abs());
        }
    }
    assert!(
        to_top < 1e-5 * d,
        "page against the library's top-K: {to_top}"
    );
    assert!(
        to_dense > 10.0 * to_top,
        "the page drew the dense Φ·C ({to_dense})"
    );
    assert!(
        report["gap_max_percent"].as_f64().unwrap() > 0.0,
        "{report}"
    );
    assert!(
        page["incremental_vs_full_rel"].as_f64().unwrap() < 1e-5,
        "{page}"
    );
    let modes = &page["modes"];
    assert_eq!(
        page["gpu_available"], true,
        "the top-K Φ texture was not made"
    );
    assert!(
        modes["cpuPixels"].as_f64().unwrap() > 2000.0 && modes["p99"].as_f64().unwrap() < 1e-4,
        "the shader's top-K Φ·C differs from JavaScript's: {modes}"
    );
}
