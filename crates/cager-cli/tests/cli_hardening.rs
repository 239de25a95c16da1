//! The `cager` binary on extreme inputs: many frames, repeated frame names, missing files.

mod common;
/// The library's test helpers (synthetic `.cager` files).
#[path = "../../cager/tests/common/mod.rs"]
mod lib_common;

use common::{cager, fails_with, ok, s};

use cager::container::CagerFile;

/// 100 000 frames: `reconstruct` to a point cache and a GLB, `export-cages` to a GLB, without
/// overflowing a stack; the GLBs stay linear in the frame count.
#[test]
fn reconstruct_and_export_a_hundred_thousand_frames() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("many.cager");
    lib_common::translated_cager(100_000).write(&file).unwrap();
    let pc2 = dir.path().join("x.pc2");
    ok(&cager(&["reconstruct", s(&file), "-o", s(&pc2)]));
    assert_eq!(cager::io::PointCache::open(&pc2).unwrap().frames, 100_000);
    let glb = dir.path().join("x.glb");
    ok(&cager(&["reconstruct", s(&file), "-o", s(&glb)]));
    let cages = dir.path().join("c.glb");
    ok(&cager(&["export-cages", s(&file), "-o", s(&cages)]));
    for p in [&glb, &cages] {
        let size = std::fs::metadata(p).unwrap().len();
        // 257 weights per frame plus its target and its accessor's JSON; F² would be 40 GB.
        assert!(size < 200_000_000, "{}: {size} bytes", p.display());
    }
}

#[test]
fn repeated_file_stems_keep_every_frame() {
    let dir = tempfile::tempdir().unwrap();
    let demo = dir.path().join("demo.cager");
    ok(&cager(&["demo", "-o", s(&demo)]));
    let objs = dir.path().join("objs");
    ok(&cager(&["reconstruct", s(&demo), "-o", s(&objs)]));
    let c = CagerFile::read(&demo).unwrap();
    // The same stem in three folders, one gzip-compressed.
    let mut frames = Vec::new();
    for (k, sub) in ["a", "b", "c"].iter().enumerate() {
        let d = dir.path().join(sub);
        std::fs::create_dir_all(&d).unwrap();
        let src = objs.join(format!("{}.obj", c.header.frame_names[k * 5]));
        let m = cager::io::read_mesh(&src).unwrap();
        let name = if k == 2 { "mesh.obj.gz" } else { "mesh.obj" };
        cager::io::write_mesh(&d.join(name), &m).unwrap();
        frames.push(d.join(name));
    }
    let cage = dir.path().join("cage.obj");
    ok(&cager(&[
        "export-cages",
        s(&demo),
        "-o",
        s(&dir.path().join("cages")),
    ]));
    std::fs::copy(
        dir.path()
            .join("cages")
            .join(format!("{}.obj", c.header.frame_names[0])),
        &cage,
    )
    .unwrap();
    let fit = dir.path().join("three.cager");
    let mut args = vec!["fit", "--frames"];
    args.extend(frames.iter().map(|p| s(p)));
    args.extend(["--cage", s(&cage), "-o", s(&fit)]);
    ok(&cager(&args));
    let out = dir.path().join("out");
    ok(&cager(&["reconstruct", s(&fit), "-o", s(&out)]));
    let written = std::fs::read_dir(&out).unwrap().count();
    assert_eq!(
        written,
        3,
        "{:?}",
        CagerFile::read(&fit).unwrap().header.frame_names
    );
}

#[test]
fn a_missing_file_is_reported_once() {
    let dir = tempfile::tempdir().unwrap();
    let out = cager(&["info", s(&dir.path().join("nope.cager"))]);
    fails_with(&out, &["nope.cager"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.matches("os error 2").count(), 1, "{err}");
}
