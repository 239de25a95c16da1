//! Alembic (Ogawa) reading against fixtures written by PyAlembic and by Blender's exporter
//! (tests/fixtures/make_alembic*.py record what PyAlembic reads back), refusals, hostile files, and the writer: round trip
//! through cager's reader, and loading in PyAlembic when it is installed.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use cager::io::{read_alembic, write_alembic, FrameOptions, FrameSource};
use cager::{Point, TriMesh};
use common::Rng;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(name)
}

fn expected(name: &str) -> serde_json::Value {
    let text = std::fs::read_to_string(fixture(name)).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn err_of<T>(r: cager::Result<T>) -> String {
    match r {
        Ok(_) => panic!("expected an error"),
        Err(e) => e.to_string(),
    }
}

/// Fan triangles, counter-clockwise, of clockwise Alembic polygons.
fn fans(counts: &[usize], indices: &[usize]) -> Vec<[usize; 3]> {
    let mut out = Vec::new();
    let mut at = 0;
    for &c in counts {
        let p = &indices[at..at + c];
        for j in 1..c - 1 {
            out.push([p[0], p[j + 1], p[j]]);
        }
        at += c;
    }
    out
}

fn usizes(v: &serde_json::Value) -> Vec<usize> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_u64().unwrap() as usize)
        .collect()
}

/// Compares a read animation with an entry of alembic_expected.json.
fn check_against(entry: &serde_json::Value, file: &Path, object: Option<&str>) {
    let anim = read_alembic(file, object).unwrap_or_else(|e| panic!("{e}"));
    let times: Vec<f64> = entry["times"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t.as_f64().unwrap())
        .collect();
    assert_eq!(anim.times.len(), times.len(), "{}", file.display());
    for (a, b) in anim.times.iter().zip(&times) {
        assert!((a - b).abs() < 1e-12, "{}: time {a} vs {b}", file.display());
    }
    let frames = entry["frames"].as_array().unwrap();
    let mut worst = 0.0f64;
    for (k, f) in frames.iter().enumerate() {
        let want = f.as_array().unwrap();
        assert_eq!(anim.frames[k].len(), want.len());
        for (p, q) in anim.frames[k].iter().zip(want) {
            for c in 0..3 {
                worst = worst.max((p[c] - q[c].as_f64().unwrap()).abs());
            }
        }
    }
    assert!(
        worst < 1e-9,
        "{}: positions differ by {worst}",
        file.display()
    );
    let faces = fans(&usizes(&entry["counts"]), &usizes(&entry["indices"]));
    assert_eq!(anim.faces, faces, "{}", file.display());
}

#[test]
fn fixtures_read_as_pyalembic_reads_them() {
    // PyAlembic's own files, and one from Blender's exporter (animated matrix Xform, twist).
    for table in ["alembic_expected.json", "alembic_blender_expected.json"] {
        for (key, entry) in expected(table).as_object().unwrap() {
            let (file, object) = match key.split_once('#') {
                Some((f, o)) => (f, Some(o)),
                None => (key.as_str(), None),
            };
            check_against(entry, &fixture(file), object);
        }
    }
    // The quad/triangle mix: 2 quads and 3 triangles give 7 triangles.
    let wave = read_alembic(&fixture("abc_uniform.abc"), None).unwrap();
    assert_eq!(wave.faces.len(), 7);
    assert_eq!(wave.name, "wave");
}

#[test]
fn frame_source_opens_alembic_and_selects_meshes() {
    let two = fixture("abc_two_meshes.abc");
    let src = FrameSource::open(&two).unwrap();
    // /still has one sample: the first animated mesh is /first (3 frames).
    assert_eq!(src.len(), 3);
    assert_eq!(src.frame_name(2), "first_0002");
    assert_eq!(src.times().unwrap()[1], 1.0 / 30.0);
    for (object, frames) in [("second", 4), ("/second", 4), ("/still", 1)] {
        let opts = FrameOptions {
            object: Some(object.into()),
            ..Default::default()
        };
        assert_eq!(FrameSource::open_with(&two, &opts).unwrap().len(), frames);
    }
    let opts = FrameOptions {
        object: Some("/nope".into()),
        ..Default::default()
    };
    let e = err_of(FrameSource::open_with(&two, &opts));
    for needle in ["abc_two_meshes.abc", "/nope", "/still, /first, /second"] {
        assert!(e.contains(needle), "{e}");
    }
    let x = FrameSource::open(&fixture("abc_xform.abc")).unwrap();
    assert_eq!(x.len(), 10);
    assert_eq!(x.read_frame(3).unwrap().faces.len(), 7);
}

#[test]
fn changing_topology_and_hdf5_are_refused() {
    let e = err_of(read_alembic(&fixture("abc_topology.abc"), None));
    for needle in [
        "abc_topology.abc",
        "/grow",
        ".faceCounts",
        "sample 2",
        "topology changes",
    ] {
        assert!(e.contains(needle), "{e}");
    }
    let dir = tempfile::tempdir().unwrap();
    let h5 = dir.path().join("old.abc");
    let mut bytes = b"\x89HDF\r\n\x1a\n".to_vec();
    bytes.resize(512, 0);
    std::fs::write(&h5, bytes).unwrap();
    let e = err_of(read_alembic(&h5, None));
    assert!(
        e.contains(
            "HDF5 Alembic is not supported: re-export as Ogawa (the default since Alembic 1.5)"
        ),
        "{e}"
    );
    let txt = dir.path().join("text.abc");
    std::fs::write(&txt, "hello").unwrap();
    assert!(err_of(read_alembic(&txt, None)).contains("\"Ogawa\" header"));
    // An unfinished file (frozen flag unset) is refused.
    let mut raw = std::fs::read(fixture("abc_uniform.abc")).unwrap();
    raw[5] = 0;
    let open = dir.path().join("open.abc");
    std::fs::write(&open, &raw).unwrap();
    assert!(err_of(read_alembic(&open, None)).contains("not closed"));
}

#[test]
fn hostile_files_give_errors_not_panics() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.abc");
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut errors = 0;
    for name in [
        "abc_uniform.abc",
        "abc_xform.abc",
        "abc_two_meshes.abc",
        "abc_blender.abc",
    ] {
        let good = std::fs::read(fixture(name)).unwrap();
        // Every truncation is an error (the root group is at the end).
        for len in (0..good.len()).step_by(7) {
            std::fs::write(&bad, &good[..len]).unwrap();
            assert!(read_alembic(&bad, None).is_err(), "{name} cut at {len}");
        }
        // Random bytes overwritten past the header: an error or some animation, never a panic,
        // and never more frames than the file could justify.
        for _ in 0..400 {
            let mut b = good.clone();
            for _ in 0..1 + (rng.next() * 4.0) as usize {
                let i = 16 + (rng.next() * (b.len() - 16) as f64) as usize;
                b[i] = (rng.next() * 256.0) as u8;
            }
            std::fs::write(&bad, &b).unwrap();
            match read_alembic(&bad, None) {
                Ok(a) => assert!(a.frames.len() <= 64 * b.len()),
                Err(e) => {
                    assert!(e.to_string().contains("bad.abc"), "{e}");
                    errors += 1;
                }
            }
        }
    }
    assert!(errors > 100, "only {errors} corrupted files were refused");
    // A root group claiming 2^60 children.
    let mut b = std::fs::read(fixture("abc_uniform.abc")).unwrap();
    let root = u64::from_le_bytes(b[8..16].try_into().unwrap()) as usize;
    b[root..root + 8].copy_from_slice(&(1u64 << 60).to_le_bytes());
    std::fs::write(&bad, &b).unwrap();
    let e = err_of(read_alembic(&bad, None));
    assert!(e.contains("children, more than the file can hold"), "{e}");
}

/// A small animated mesh: an octahedron breathing and moving.
fn animation(frames: usize) -> (TriMesh, Vec<Vec<Point>>) {
    let rest = common::octahedron();
    let seq = (0..frames)
        .map(|k| {
            let s = 1.0 + 0.1 * (k as f64).sin();
            rest.vertices
                .iter()
                .enumerate()
                .map(|(i, p)| {
                    [
                        p[0] * s + 0.01 * k as f64,
                        p[1] * s - 0.3,
                        p[2] + 1e-3 * (i * k) as f64,
                    ]
                })
                .collect()
        })
        .collect();
    (rest, seq)
}

fn write(path: &Path, rest: &TriMesh, seq: &[Vec<Point>], times: &[f64]) {
    let names: Vec<String> = (0..seq.len()).map(|k| format!("f{k}")).collect();
    write_alembic(
        path,
        rest,
        &names,
        times,
        &|k| Ok(seq[k].clone()),
        &|_, _| {},
    )
    .unwrap();
}

#[test]
fn written_files_read_back_to_f32_precision() {
    let dir = tempfile::tempdir().unwrap();
    let (rest, seq) = animation(40);
    let uniform: Vec<f64> = (0..40).map(|k| 0.5 + k as f64 / 24.0).collect();
    let mut acyclic = uniform.clone();
    acyclic[7] += 0.01;
    for (name, times) in [("u.abc", &uniform), ("a.abc", &acyclic)] {
        let path = dir.path().join(name);
        write(&path, &rest, &seq, times);
        let back = read_alembic(&path, None).unwrap();
        assert_eq!(back.faces, rest.faces);
        assert_eq!(back.name, format!("{}Shape", &name[..1]));
        assert_eq!(back.frames.len(), 40);
        for (t, u) in back.times.iter().zip(times.iter()) {
            assert!((t - u).abs() < 1e-12, "{name}: {t} vs {u}");
        }
        for (f, g) in back.frames.iter().zip(&seq) {
            for (p, q) in f.iter().zip(g) {
                for c in 0..3 {
                    assert_eq!(p[c], q[c] as f32 as f64);
                }
            }
        }
    }
    // Through write_animation: frame k at k / fps.
    let path = dir.path().join("w.ABC");
    assert!(cager::io::is_animation_file(&path));
    let names: Vec<String> = (0..40).map(|k| format!("f{k}")).collect();
    let rest_file = cager::io::write_animation(
        &path,
        &rest,
        &names,
        &cager::io::uniform_times(40, 25.0),
        &|k| Ok(seq[k].clone()),
        &|_, _| {},
    )
    .unwrap();
    assert!(rest_file.is_none());
    let src = FrameSource::open(&path).unwrap();
    assert_eq!(src.times().unwrap()[10], 0.4);
    // Bad input is refused and leaves no file.
    let bad = dir.path().join("bad.abc");
    let names: Vec<String> = (0..3).map(|k| format!("f{k}")).collect();
    let e = write_alembic(
        &bad,
        &rest,
        &names,
        &[0.0, 0.0, 1.0],
        &|k| Ok(seq[k].clone()),
        &|_, _| {},
    );
    assert!(err_of(e).contains("frame times must increase"));
    let short = |_k: usize| Ok(rest.vertices[..3].to_vec());
    let e = write_alembic(&bad, &rest, &names, &[0.0, 1.0, 2.0], &short, &|_, _| {});
    assert!(err_of(e).contains("frame 0 has 3 vertices"));
    assert!(!bad.exists());
}

/// Whether python3 imports `module`; otherwise notes the skip. `required`: under CI a missing
/// module fails instead (.ci/run installs it).
fn python_module(module: &str, required: bool) -> bool {
    let ok = Command::new("python3")
        .args(["-c", &format!("import {module}")])
        .output()
        .is_ok_and(|o| o.status.success());
    assert!(
        ok || !required || std::env::var_os("CI").is_none(),
        "python3 module {module} is missing (python3 -m pip install --user alembic3d; .ci/run installs it)"
    );
    if !ok {
        eprintln!("skipping: python3 module {module} is not installed");
    }
    ok
}

/// Writes the test animation (frame k at `times[k]`) to `dir/name` and runs the Python `script`
/// on it with the frames cager wrote; fails with its message if the script does.
fn check_in_python(script: &str, dir: &Path, name: &str, times: &[f64]) {
    let (rest, seq) = animation(times.len());
    let path = dir.join(name);
    write(&path, &rest, &seq, times);
    let stem = name.split('.').next().unwrap();
    let want = serde_json::json!({
        "object": format!("/{stem}/{stem}Shape"),
        "times": times,
        "frames": seq,
        "triangles": rest.faces,
    });
    let json = dir.join(format!("{name}.json"));
    std::fs::write(&json, want.to_string()).unwrap();
    let out = Command::new("python3")
        .arg(fixture(script))
        .arg(&path)
        .arg(&json)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{name}: {}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn written_files_load_in_pyalembic() {
    if !python_module("alembic3d", true) {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let uniform: Vec<f64> = (0..12).map(|k| k as f64 / 30.0).collect();
    let acyclic: Vec<f64> = (0..12).map(|k| (k * k) as f64 / 100.0).collect();
    check_in_python("check_alembic.py", dir.path(), "pyu.abc", &uniform);
    check_in_python("check_alembic.py", dir.path(), "pya.abc", &acyclic);
}

#[test]
fn written_files_load_in_blender() {
    // Blender as a Python module (pip install bpy) is large: used when present, never required.
    if !python_module("bpy", false) {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let times: Vec<f64> = (0..6).map(|k| k as f64 / 24.0).collect();
    check_in_python("check_alembic_blender.py", dir.path(), "blend.abc", &times);
}
