//! USD text layers: the fixtures written with Pixar's USD (`tests/fixtures/make_usd.py`) read to
//! the world positions pxr computes, cager's own `.usda` read back exactly (f32) by cager and by
//! pxr, and clear errors (file, line, column) for bad or hostile input.

use std::path::{Path, PathBuf};
use std::process::Command;

use cager::io::{
    is_animation_file, parse_usda, read_usd, write_animation, write_usda, FrameOptions, FrameSource,
};
use cager::{Point, TriMesh};

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures")
}

fn expected() -> serde_json::Value {
    let text = std::fs::read_to_string(fixtures().join("usd/expected.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn nums(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// Fan triangulation of (counts, indices), the reference for the reader's faces.
fn fan(counts: &[f64], indices: &[f64], left: bool) -> Vec<[usize; 3]> {
    let mut out = Vec::new();
    let mut at = 0;
    for &c in counts {
        let c = c as usize;
        let f = &indices[at..at + c];
        for k in 1..c - 1 {
            let (a, b) = (f[k] as usize, f[k + 1] as usize);
            out.push(if left {
                [f[0] as usize, b, a]
            } else {
                [f[0] as usize, a, b]
            });
        }
        at += c;
    }
    out
}

/// Compares what cager reads from `file` for `mesh` with pxr's JSON description of it.
fn check_against_pxr(file: &Path, mesh: &str, e: &serde_json::Value, tol: f64) {
    let got = read_usd(file, Some(mesh)).unwrap_or_else(|err| panic!("{err}"));
    assert_eq!(got.mesh_path, mesh);
    let codes = nums(&e["time_codes"]);
    assert_eq!(got.time_codes, codes, "{mesh}: time codes");
    let tcps = e["time_codes_per_second"].as_f64().unwrap();
    assert_eq!(got.time_codes_per_second, tcps);
    let times: Vec<f64> = codes.iter().map(|c| c / tcps).collect();
    assert_eq!(got.animation.times, times);
    let faces = fan(
        &nums(&e["face_vertex_counts"]),
        &nums(&e["face_vertex_indices"]),
        e["left_handed"].as_bool().unwrap(),
    );
    assert_eq!(got.animation.faces, faces, "{mesh}: faces");
    assert_eq!(got.up_axis.as_deref(), e["up_axis"].as_str());
    let frames = e["frames"].as_array().unwrap();
    assert_eq!(got.animation.frames.len(), frames.len());
    for (k, (g, w)) in got.animation.frames.iter().zip(frames).enumerate() {
        let w: Vec<Vec<f64>> = w.as_array().unwrap().iter().map(nums).collect();
        assert_eq!(g.len(), w.len());
        for (i, (p, q)) in g.iter().zip(&w).enumerate() {
            for c in 0..3 {
                assert!(
                    (p[c] - q[c]).abs() <= tol,
                    "{mesh} frame {k} (time code {}) point {i}: cager {p:?}, pxr {q:?}",
                    codes[k]
                );
            }
        }
    }
}

#[test]
fn fixtures_give_the_world_positions_pxr_computes() {
    let e = expected();
    let mut n = 0;
    for (file, meshes) in e.as_object().unwrap() {
        for (mesh, want) in meshes.as_object().unwrap() {
            // pxr slerps single-precision quaternions (the orient op) in single precision.
            let tol = if mesh == "/World/Arm/Reset" {
                1e-6
            } else {
                1e-12
            };
            check_against_pxr(&fixtures().join("usd").join(file), mesh, want, tol);
            n += 1;
        }
    }
    assert_eq!(n, 5, "every fixture mesh is checked");
}

#[test]
fn the_first_animated_mesh_is_read_by_default() {
    let dir = fixtures().join("usd");
    // "/Static" comes first but nothing moves it; the class's mesh is not defined.
    let x = read_usd(&dir.join("xforms.usda"), None).unwrap();
    assert_eq!(x.mesh_path, "/World/Arm/Body");
    assert_eq!(x.meters_per_unit, Some(0.01));
    // "/Scene/Group/Still" has static points but moves with "/Scene".
    let busy = read_usd(&dir.join("busy.usda"), None).unwrap();
    assert_eq!(busy.mesh_path, "/Scene/Group/Still");
    let src = FrameSource::open(&dir.join("xforms.usda")).unwrap();
    assert_eq!(src.len(), 6);
    assert_eq!(src.frame_name(5), "xforms_0005");
    assert_eq!(src.times().unwrap()[2], 2.5 / 30.0);
    let opts = FrameOptions {
        prim: Some("/World/Arm/Reset".into()),
        ..Default::default()
    };
    assert_eq!(
        FrameSource::open_with(&dir.join("xforms.usda"), &opts)
            .unwrap()
            .len(),
        3
    );
    let opts = FrameOptions {
        prim: Some("/World/Nope".into()),
        ..Default::default()
    };
    let err = FrameSource::open_with(&dir.join("xforms.usda"), &opts)
        .unwrap_err()
        .to_string();
    for part in [
        "xforms.usda",
        "'/World/Nope'",
        "/Static, /World/Arm/Body, /World/Arm/Reset",
    ] {
        assert!(err.contains(part), "{err}");
    }
}

/// A small animated shape: a quad strip bending over `f` frames, with coordinates that f32
/// cannot hold exactly.
fn bending(f: usize) -> (TriMesh, Vec<Vec<Point>>) {
    let n = 12;
    let rest: Vec<Point> = (0..n)
        .map(|i| [(i / 2) as f64 * 0.1 + 1e-9, (i % 2) as f64 / 3.0, 0.0])
        .collect();
    let faces = (0..n / 2 - 1)
        .flat_map(|q| {
            let a = 2 * q;
            [[a, a + 2, a + 1], [a + 1, a + 2, a + 3]]
        })
        .collect();
    let frames = (0..f)
        .map(|k| {
            rest.iter()
                .map(|p| {
                    let t = k as f64 * 0.37;
                    [
                        p[0] * t.cos(),
                        p[1] + 1.0 / 7.0,
                        p[0] * t.sin() - 12345.678901,
                    ]
                })
                .collect()
        })
        .collect();
    (TriMesh::new(rest, faces), frames)
}

fn names(f: usize) -> Vec<String> {
    (0..f).map(|k| format!("frame \"{k}\"")).collect()
}

#[test]
fn written_usda_reads_back_exactly_to_f32() {
    let dir = tempfile::tempdir().unwrap();
    let (rest, frames) = bending(9);
    for (file, times, tcps) in [
        (
            "even.usda",
            (0..9).map(|k| k as f64 / 30.0).collect::<Vec<_>>(),
            30.0,
        ),
        (
            "offset.usda",
            (0..9).map(|k| 2.0 + k as f64 * 0.04).collect(),
            25.0,
        ),
        (
            "uneven.usda",
            (0..9).map(|k| (k * k) as f64 * 0.01).collect(),
            24.0,
        ),
    ] {
        let path = dir.path().join(file);
        let calls = std::sync::atomic::AtomicUsize::new(0);
        write_usda(
            &path,
            &rest,
            &names(9),
            &times,
            &|k| Ok(frames[k].clone()),
            &|done, total| {
                assert!(done <= total);
                calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            },
        )
        .unwrap();
        assert!(calls.into_inner() >= 1);
        let back = read_usd(&path, None).unwrap();
        assert_eq!(back.time_codes_per_second, tcps, "{file}");
        assert_eq!(back.animation.faces, rest.faces);
        for (t, u) in back.animation.times.iter().zip(&times) {
            assert!(
                (t - u).abs() <= 1e-12 * u.abs().max(1.0),
                "{file}: {t} vs {u}"
            );
        }
        for (g, w) in back.animation.frames.iter().zip(&frames) {
            let w32: Vec<Point> = w.iter().map(|p| p.map(|c| c as f32 as f64)).collect();
            assert_eq!(g, &w32, "{file}");
        }
        assert_eq!(back.up_axis.as_deref(), Some("Y"));
    }
    // Evenly spaced frames from 0: time codes are frame numbers, times exactly k / 30.
    let even = read_usd(&dir.path().join("even.usda"), None).unwrap();
    assert_eq!(
        even.time_codes,
        (0..9).map(|k| k as f64).collect::<Vec<_>>()
    );
    assert_eq!(even.animation.times[7], 7.0 / 30.0);
    let text = std::fs::read_to_string(dir.path().join("even.usda")).unwrap();
    for part in [
        "startTimeCode = 0",
        "endTimeCode = 8",
        "upAxis = \"Y\"",
        "\"frame \\\"3\\\"\"",
    ] {
        assert!(text.contains(part), "missing {part}");
    }
}

#[test]
fn write_animation_writes_usda_and_refuses_bad_frames() {
    let dir = tempfile::tempdir().unwrap();
    let (rest, frames) = bending(4);
    let path = dir.path().join("anim.USDA");
    assert!(is_animation_file(&path));
    let side = write_animation(
        &path,
        &rest,
        &names(4),
        &cager::io::uniform_times(4, 12.0),
        &|k| Ok(frames[k].clone()),
        &|_, _| {},
    )
    .unwrap();
    assert!(side.is_none());
    let src = FrameSource::open(&path).unwrap();
    assert_eq!(
        src.times().unwrap(),
        vec![0.0, 1.0 / 12.0, 2.0 / 12.0, 3.0 / 12.0]
    );
    // A frame with the wrong vertex count or a non-finite position leaves no file.
    let bad = dir.path().join("bad.usda");
    let short = |_k: usize| Ok(frames[0][..3].to_vec());
    let err = write_animation(
        &bad,
        &rest,
        &names(4),
        &cager::io::uniform_times(4, 12.0),
        &short,
        &|_, _| {},
    )
    .unwrap_err();
    assert!(err.to_string().contains("vertices"), "{err}");
    let mut nan = frames[2].clone();
    nan[5][1] = f64::NAN;
    let err = write_animation(
        &bad,
        &rest,
        &names(4),
        &cager::io::uniform_times(4, 12.0),
        &|_| Ok(nan.clone()),
        &|_, _| {},
    )
    .unwrap_err();
    assert!(err.to_string().contains("vertex 5"), "{err}");
    assert!(!bad.exists());
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        1,
        "no temporary file left"
    );
}

/// `python3` with Pixar's `pxr` module, or `None` (skip) when missing; with `CI` set (where
/// `.ci/run` installs usd-core) a missing one fails.
fn pxr_python() -> Option<()> {
    let ok = Command::new("python3")
        .args(["-c", "import pxr.Usd"])
        .output()
        .is_ok_and(|o| o.status.success());
    if ok {
        return Some(());
    }
    assert!(
        std::env::var_os("CI").is_none(),
        "python3 with pxr is missing: pip install usd-core"
    );
    eprintln!("skipping: python3 with pxr is missing (pip install usd-core)");
    None
}

#[test]
fn pxr_reads_what_cager_writes() {
    if pxr_python().is_none() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let (rest, frames) = bending(7);
    for (file, times) in [
        (
            "even.usda",
            (0..7).map(|k| 1.0 + k as f64 / 24.0).collect::<Vec<_>>(),
        ),
        (
            "uneven.usda",
            (0..7).map(|k| (k * k) as f64 * 0.013).collect(),
        ),
    ] {
        let path = dir.path().join(file);
        write_usda(
            &path,
            &rest,
            &names(7),
            &times,
            &|k| Ok(frames[k].clone()),
            &|_, _| {},
        )
        .unwrap();
        let mesh = "/even/mesh".replace("even", file.trim_end_matches(".usda"));
        let out = Command::new("python3")
            .arg(fixtures().join("make_usd.py"))
            .args(["--dump", path.to_str().unwrap(), &mesh])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let e: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        // pxr's own positions of the file: cager's f32 points, the same time codes.
        check_against_pxr(&path, &mesh, &e, 0.0);
        let tcps = e["time_codes_per_second"].as_f64().unwrap();
        for (c, t) in nums(&e["time_codes"]).iter().zip(&times) {
            assert!(
                (c / tcps - t).abs() < 1e-12,
                "{file}: time code {c} for {t} s"
            );
        }
        for (k, w) in e["frames"].as_array().unwrap().iter().enumerate() {
            let first = nums(&w[0]);
            assert_eq!(first, frames[k][0].map(|c| c as f32 as f64).to_vec());
        }
    }
}

/// Parses `text` as `name` and returns the error message (which must exist).
fn error_of(name: &str, text: &[u8]) -> String {
    match parse_usda(text, Path::new(name), None) {
        Ok(a) => panic!(
            "{name}: read {} frames, expected an error",
            a.animation.frames.len()
        ),
        Err(e) => e.to_string(),
    }
}

const TRI: &str = "int[] faceVertexCounts = [3]\n int[] faceVertexIndices = [0, 1, 2]\n";

#[test]
fn bad_input_gives_the_file_line_column_and_what_was_expected() {
    let mesh = |body: &str| format!("#usda 1.0\ndef Mesh \"M\"\n{{\n{body}\n}}\n");
    let pts = "point3f[] points = [(0,0,0), (1,0,0), (0,1,0)]";
    let cases: Vec<(String, Vec<&str>)> = vec![
        ("#usdc\n".into(), vec!["a.usda:1:", "expected '#usda 1.0'"]),
        ("#usda 1.0\ndef Mesh \"M\" {\n string s = \"open\n}".into(), vec!["a.usda:3: column 13", "unterminated string"]),
        ("#usda 1.0\ndef Mesh M {}".into(), vec![":2: column 10", "the prim's name in quotes", "'M'"]),
        ("#usda 1.0\n(\n  timeCodesPerSecond = \"x\"\n)".into(), vec![":3: column 24", "finite number"]),
        ("#usda 1.0\ndef Xform \"A\" {\n custom int x = [1, 2\n".into(), vec![":3: column 17", "never closed", "']'"]),
        ("#usda 1.0\ndef Xform \"A\" {\n int x = (1, 2]\n}".into(), vec![":3:", "')'"]),
        ("#usda 1.0\n/* open".into(), vec![":2: column 1", "unterminated /* comment"]),
        ("#usda 1.0\ndef \"A\" {} $".into(), vec![":2: column 12", "unexpected character '$'"]),
        ("#usda 1.0\ndef Xform \"A\" {}\n".into(), vec!["no Mesh prim defined"]),
        (mesh(TRI), vec!["prim /M", "has no points"]),
        (mesh(pts), vec!["has no faceVertexCounts"]),
        (mesh(&format!("{pts}\n int[] faceVertexCounts = [4]\n int[] faceVertexIndices = [0, 1, 2]")), vec![":5:", "add up to 4", "has 3 entries"]),
        (mesh(&format!("{pts}\n int[] faceVertexCounts = [3]\n int[] faceVertexIndices = [0, 1, 3]")), vec!["faceVertexIndices[2]", "below the 3 points"]),
        (mesh(&format!("{pts}\n int[] faceVertexCounts = [2, 1]\n int[] faceVertexIndices = [0, 1, 2]")), vec!["face 0", "has 2 vertices", "at least 3"]),
        (mesh(&format!("{pts}\n{TRI} int[] faceVertexIndices.timeSamples = {{ 0: [0, 1, 2], 1: [0, 2, 1] }}")), vec!["changes between time codes 0 and 1", "same in every frame"]),
        (mesh(&format!("{TRI} point3f[] points.timeSamples = {{ 0: [(0,0,0), (1,0,0), (0,1,0)], 1: [(0,0,0), (1,0,0), (0,1,0), (1,1,1)] }}")), vec!["4 points at time code 1", "same points"]),
        (mesh(&format!("{pts}\n{TRI} float3 xformOp:shear = (1, 2, 3)\n uniform token[] xformOpOrder = [\"xformOp:shear\"]")), vec!["xformOpOrder names 'xformOp:shear'"]),
        (mesh(&format!("{pts}\n{TRI} uniform token[] xformOpOrder = [\"xformOp:translate\"]")), vec!["'xformOp:translate' but prim /M has no such attribute"]),
        (mesh(&format!("{pts}\n{TRI} double3 xformOp:translate = (1, 2)\n uniform token[] xformOpOrder = [\"xformOp:translate\"]")), vec!["has 2 numbers", "expected 3"]),
        (mesh(&format!("{pts}\n{TRI} double3 xformOp:scale = (0, 1, 1)\n uniform token[] xformOpOrder = [\"!invert!xformOp:scale\"]")), vec!["singular"]),
        (mesh(&format!("point3f[] points = [(0,0,0), (1,0,0), (0,nan,0)]\n{TRI}")), vec!["point 2 of /M is not finite"]),
    ];
    for (text, parts) in cases {
        let err = error_of("a.usda", text.as_bytes());
        assert!(err.starts_with("a.usda:"), "{err}");
        for part in parts {
            assert!(
                err.contains(part),
                "error {err:?} lacks {part:?} for\n{text}"
            );
        }
    }
}

#[test]
fn binary_layers_are_refused_with_the_conversion_command() {
    let dir = tempfile::tempdir().unwrap();
    for (name, bytes) in [
        ("a.usdc", &b"PXR-USDC\0\0\0\0"[..]),
        ("b.usd", &b"PXR-USDC\0\0\0\0"[..]),
        ("c.usdz", &b"PK\x03\x04"[..]),
        ("d.usd", &b"PK\x03\x04"[..]),
    ] {
        let path = dir.path().join(name);
        std::fs::write(&path, bytes).unwrap();
        let err = FrameSource::open(&path).unwrap_err().to_string();
        assert!(
            err.contains(name) && err.contains("usdcat --flatten"),
            "{err}"
        );
    }
}

#[test]
fn hostile_nesting_and_sizes_fail_cleanly() {
    // Prims nested 100 000 deep: refused at the limit, no stack overflow.
    let mut deep = String::from("#usda 1.0\n");
    for _ in 0..100_000 {
        deep.push_str("def \"a\" {");
    }
    assert!(error_of("deep.usda", deep.as_bytes()).contains("prims nested deeper than 256"));
    // A kept value nested 100 000 deep, and a skipped one.
    let open = "(".repeat(100_000);
    let kept = format!("#usda 1.0\ndef Mesh \"M\" {{ point3f[] points = [{open}");
    assert!(error_of("v.usda", kept.as_bytes()).contains("values nested deeper than 16"));
    let skipped = format!("#usda 1.0\ndef Mesh \"M\" {{ custom int[] x = [{open}");
    assert!(error_of("s.usda", skipped.as_bytes()).contains("never closed"));
    // 40 000 points held still while a transform has 2 000 samples: 80 M positions refused
    // before they are allocated.
    let mut big =
        String::from("#usda 1.0\ndef Xform \"X\" {\n double3 xformOp:translate.timeSamples = {");
    for k in 0..2000 {
        big.push_str(&format!("{k}: (0, 0, {k}),"));
    }
    big.push_str("}\n uniform token[] xformOpOrder = [\"xformOp:translate\"]\n def Mesh \"M\" {\n");
    big.push_str(TRI);
    big.push_str(" point3f[] points = [");
    big.push_str(&"(0, 0, 0),".repeat(40_000));
    big.push_str("]\n}\n}\n");
    let err = error_of("big.usda", big.as_bytes());
    assert!(
        err.contains("2000 frames × 40000 points exceed the limit"),
        "{err}"
    );
    // 20 000 transform operations on one parent of 20 000 still meshes: each is looked at once
    // (not once per mesh), and 4 000 samples of one of them make too many evaluations.
    let ops: Vec<String> = (0..20_000)
        .map(|k| format!("xformOp:translate:t{k}"))
        .collect();
    let mut many = String::from("#usda 1.0\ndef Xform \"X\" {\n");
    for op in &ops {
        many.push_str(&format!(" double3 {op} = (0, 0, 1)\n"));
    }
    let order: Vec<String> = ops.iter().map(|o| format!("\"{o}\"")).collect();
    many.push_str(&format!(
        " uniform token[] xformOpOrder = [{}]\n",
        order.join(", ")
    ));
    let meshes = "def Mesh \"M\" { point3f[] points = [(0,0,0), (1,0,0), (0,1,0)]\n int[] faceVertexCounts = [3]\n int[] faceVertexIndices = [0, 1, 2] }\n";
    let still = format!("{many}{}}}\n", meshes.repeat(20_000));
    let t = std::time::Instant::now();
    let a = parse_usda(still.as_bytes(), Path::new("many.usda"), None).unwrap();
    assert_eq!(a.animation.frames[0][0], [0.0, 0.0, 20_000.0]);
    assert!(t.elapsed().as_secs() < 20, "{:?}", t.elapsed());
    let samples: String = (0..4000).map(|k| format!("{k}: (0, 0, 1),")).collect();
    let moving =
        format!("{many} double3 xformOp:translate:t0.timeSamples = {{ {samples} }}\n{meshes}}}\n");
    let err = error_of("moving.usda", moving.as_bytes());
    assert!(
        err.contains("4000 frames × 20000 transform operations"),
        "{err}"
    );
}

#[test]
fn every_truncation_and_corruption_of_a_real_layer_is_an_error_or_a_mesh() {
    let text = std::fs::read(fixtures().join("usd/busy.usda")).unwrap();
    let path = Path::new("busy.usda");
    let mut errors = 0;
    for cut in 0..text.len() {
        if parse_usda(&text[..cut], path, None).is_err() {
            errors += 1;
        }
    }
    assert!(
        errors > text.len() / 2,
        "{errors} of {} truncations refused",
        text.len()
    );
    // Deterministic byte corruptions: each gives a result or an error, never a panic.
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    for _ in 0..3000 {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        let mut bad = text.clone();
        let at = (state % bad.len() as u64) as usize;
        let bytes = b"{}[]()\"'@<>=:,.#/*-9e\n \\";
        bad[at] = bytes[(state >> 32) as usize % bytes.len()];
        let _ = parse_usda(&bad, path, None);
    }
    assert!(parse_usda(&text, path, None).is_ok());
}
