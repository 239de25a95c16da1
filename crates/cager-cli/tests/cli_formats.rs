//! The `cager` binary with interchange formats: fitting from a PC2 point cache and a GLB,
//! reconstructing and exporting cages as PC2 / MDD / GLB, and clear errors for bad input.

mod common;

use common::{cager, faerie, fails_with, ok, s};

use std::path::{Path, PathBuf};
use std::process::Command;

use cager::container::CagerFile;
use cager::io::{read_md2, read_mesh, write_mesh, write_point_cache, GltfAnimation, PointCache};
use cager::{Point, TriMesh};

fn max_diff(a: &[Point], b: &[Point]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .flat_map(|(p, q)| (0..3).map(move |c| (p[c] - q[c]).abs()))
        .fold(0.0, f64::max)
}

/// The faerie MD2 as a PC2 point cache plus its rest mesh (frame 0), and a fit of each.
#[test]
fn fit_from_a_pc2_matches_the_fit_from_the_md2() {
    let dir = tempfile::tempdir().unwrap();
    let md2 = read_md2(&faerie()).unwrap();
    let pc2 = dir.path().join("faerie.pc2");
    write_point_cache(&pc2, &md2.frames, 30.0).unwrap();
    let rest = dir.path().join("rest.obj");
    write_mesh(
        &rest,
        &TriMesh::new(md2.frames[0].clone(), md2.faces.clone()),
    )
    .unwrap();
    let cage = dir.path().join("cage.obj");
    ok(&cager(&[
        "cage",
        s(&rest),
        "-o",
        s(&cage),
        "--vertices",
        "80",
    ]));

    let fit = |frames: &[&str], out: &Path| -> serde_json::Value {
        let mut args = vec!["fit", "--frames"];
        args.extend_from_slice(frames);
        args.extend_from_slice(&["--cage", s(&cage), "-o", s(out), "--json"]);
        serde_json::from_str(&ok(&cager(&args))).unwrap()
    };
    let from_pc2 = fit(&[s(&pc2), "--mesh", s(&rest)], &dir.path().join("a.cager"));
    let from_md2 = fit(&[s(&faerie())], &dir.path().join("b.cager"));
    assert_eq!(from_pc2["frames"], 198);
    let (a, b) = (
        from_pc2["error"]["rms"].as_f64().unwrap(),
        from_md2["error"]["rms"].as_f64().unwrap(),
    );
    // Same frames up to f32 rounding: the same fit.
    assert!((a - b).abs() <= 1e-4 * b.max(1e-9), "pc2 {a} vs md2 {b}");
    let names = CagerFile::read(&dir.path().join("a.cager"))
        .unwrap()
        .header
        .frame_names;
    assert_eq!(names[7], "faerie_0007");

    // Without the rest mesh: a clear error naming the missing option.
    let out = cager(&[
        "fit",
        "--frames",
        s(&pc2),
        "--cage",
        s(&cage),
        "-o",
        "x.cager",
    ]);
    fails_with(&out, &["--mesh"]);
    // A rest mesh with another vertex count.
    let small = dir.path().join("small.obj");
    write_mesh(
        &small,
        &TriMesh::new(md2.frames[0][..10].to_vec(), vec![[0, 1, 2]]),
    )
    .unwrap();
    let out = cager(&[
        "fit",
        "--frames",
        s(&pc2),
        "--mesh",
        s(&small),
        "--cage",
        s(&cage),
        "-o",
        "x.cager",
    ]);
    fails_with(&out, &["10 vertices", "366 points"]);
}

/// A .cager file of the demo (the faerie, generated cage).
fn demo(dir: &Path) -> PathBuf {
    let f = dir.join("demo.cager");
    ok(&cager(&["demo", "-o", s(&f)]));
    f
}

#[test]
fn reconstruct_to_pc2_and_glb_matches_the_obj_reconstruction() {
    let dir = tempfile::tempdir().unwrap();
    let file = demo(dir.path());
    let objs = dir.path().join("recon");
    ok(&cager(&["reconstruct", s(&file), "-o", s(&objs)]));
    let pc2 = dir.path().join("recon.pc2");
    let text = ok(&cager(&["reconstruct", s(&file), "-o", s(&pc2)]));
    assert!(text.contains("recon.rest.obj"), "{text}");
    let glb = dir.path().join("recon.glb");
    ok(&cager(&[
        "reconstruct",
        s(&file),
        "-o",
        s(&glb),
        "--fps",
        "25",
    ]));

    let c = CagerFile::read(&file).unwrap();
    let cache = PointCache::open(&pc2).unwrap();
    assert_eq!(cache.frames, c.frame_count());
    let rest = read_mesh(&dir.path().join("recon.rest.obj")).unwrap();
    assert_eq!(rest.faces, c.header.rest_mesh.faces);
    let anim = GltfAnimation::read(&glb, None).unwrap();
    let times = anim.sample_times(None).unwrap();
    assert_eq!(times.len(), c.frame_count());
    assert!(
        (times[50] - 2.0).abs() < 1e-6,
        "50 / 25 fps = 2 s: {}",
        times[50]
    );
    for k in [0, 1, 77, c.frame_count() - 1] {
        let obj = read_mesh(&objs.join(format!("{}.obj", c.header.frame_names[k]))).unwrap();
        let scale = cager::mesh::bounding_box_diagonal(&obj.vertices);
        let d = max_diff(&cache.read_frame(k).unwrap(), &obj.vertices);
        assert!(d <= 1e-6 * scale, "pc2 frame {k}: {d}");
        let g = anim.evaluate(times[k]).unwrap();
        assert_eq!(g.faces, obj.faces);
        let d = max_diff(&g.vertices, &obj.vertices);
        assert!(d <= 1e-5 * scale, "glb frame {k}: {d}");
    }
}

#[test]
fn export_cages_to_mdd_and_glb_reads_back() {
    let dir = tempfile::tempdir().unwrap();
    let file = demo(dir.path());
    let c = CagerFile::read(&file).unwrap();
    let mdd = dir.path().join("cages.mdd");
    let text = ok(&cager(&[
        "export-cages",
        s(&file),
        "-o",
        s(&mdd),
        "--fps",
        "24",
    ]));
    assert!(text.contains("cages.rest.obj"), "{text}");
    let rest = read_mesh(&dir.path().join("cages.rest.obj")).unwrap();
    assert_eq!(rest.faces, c.header.rest_cage.faces);
    let cache = PointCache::open(&mdd).unwrap();
    assert_eq!(
        (cache.frames, cache.points),
        (c.frame_count(), rest.vertices.len())
    );
    assert!((cache.times[24] - 1.0).abs() < 1e-6);
    let glb = dir.path().join("cages.glb.gz");
    ok(&cager(&["export-cages", s(&file), "-o", s(&glb)]));
    let anim = GltfAnimation::read(&glb, None).unwrap();
    let times = anim.sample_times(None).unwrap();
    for k in [0, 5, c.frame_count() - 1] {
        let want = c.cage_f64(k);
        assert!(
            max_diff(&cache.read_frame(k).unwrap(), &want) < 1e-4,
            "mdd {k}"
        );
        let got = anim.evaluate(times[k]).unwrap().vertices;
        assert!(max_diff(&got, &want) < 1e-4, "glb {k}");
    }
    // A bad --fps is an error, and the file already there is left as it was.
    let out = cager(&["export-cages", s(&file), "-o", s(&mdd), "--fps", "0"]);
    fails_with(&out, &["frame rate 0"]);
}

#[test]
fn fit_reads_a_glb_sequence() {
    let dir = tempfile::tempdir().unwrap();
    let file = demo(dir.path());
    let glb = dir.path().join("recon.glb");
    ok(&cager(&["reconstruct", s(&file), "-o", s(&glb)]));
    let cage = dir.path().join("cages.pc2");
    ok(&cager(&["export-cages", s(&file), "-o", s(&cage)]));
    let rest_cage = dir.path().join("cages.rest.obj");
    let out = cager(&[
        "fit",
        "--frames",
        s(&glb),
        "--fps",
        "10",
        "--cage",
        s(&rest_cage),
        "-o",
        s(&dir.path().join("g.cager")),
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&ok(&out)).unwrap();
    // 198 frames at 30 fps span 197/30 s: 66 frames at 10 fps.
    assert_eq!(v["frames"], 66);
    // A truncated GLB: a clear error.
    let bytes = std::fs::read(&glb).unwrap();
    let bad = dir.path().join("bad.glb");
    std::fs::write(&bad, &bytes[..bytes.len() / 2]).unwrap();
    let out = cager(&[
        "fit",
        "--frames",
        s(&bad),
        "--cage",
        s(&rest_cage),
        "-o",
        "x.cager",
    ]);
    fails_with(&out, &["bad.glb", "truncated"]);
}

/// The Khronos glTF-Validator (installed with the viewer's front-end tools by `npm ci` in
/// `viewer/`), or `None` (skip) when it is missing; on CI (`CI` set) a missing one fails.
fn gltf_validator() -> Option<PathBuf> {
    let viewer = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../viewer");
    if viewer.join("node_modules/gltf-validator").is_dir() {
        return Some(viewer);
    }
    assert!(
        std::env::var_os("CI").is_none(),
        "viewer/node_modules/gltf-validator is missing: run `npm ci` in viewer/"
    );
    eprintln!("skipped: viewer/node_modules/gltf-validator is missing (npm ci in viewer/)");
    None
}

#[test]
fn written_glb_files_pass_the_khronos_validator() {
    let Some(viewer) = gltf_validator() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let file = demo(dir.path());
    let recon = dir.path().join("recon.glb");
    let cages = dir.path().join("cages.glb");
    ok(&cager(&["reconstruct", s(&file), "-o", s(&recon)]));
    ok(&cager(&["export-cages", s(&file), "-o", s(&cages)]));
    // A truncated copy: the validator must see its error (the check can fail).
    let truncated = dir.path().join("truncated.glb");
    let bytes = std::fs::read(&cages).unwrap();
    std::fs::write(&truncated, &bytes[..bytes.len() / 2]).unwrap();
    let run = |files: &[&Path]| {
        let out = Command::new("node")
            .arg("test/validate-gltf.mjs")
            .args(files)
            .current_dir(&viewer)
            .output()
            .expect("run node");
        let reports: Vec<serde_json::Value> = String::from_utf8_lossy(&out.stdout)
            .lines()
            .map(|l| serde_json::from_str(l).unwrap())
            .collect();
        (out.status.code(), reports)
    };
    let (code, reports) = run(&[&recon, &cages]);
    assert_eq!(reports.len(), 2, "{reports:?}");
    for r in &reports {
        assert_eq!(r["errors"], 0, "{r}");
        assert_eq!(r["warnings"], 0, "{r}");
    }
    assert_eq!(code, Some(0));
    let (code, reports) = run(&[&truncated]);
    assert_eq!(code, Some(1), "{reports:?}");
    assert!(reports[0]["errors"].as_u64().unwrap() > 0);
}

#[test]
fn reconstruct_to_alembic_and_fit_from_it() {
    let dir = tempfile::tempdir().unwrap();
    let file = demo(dir.path());
    let objs = dir.path().join("recon");
    ok(&cager(&["reconstruct", s(&file), "-o", s(&objs)]));
    let abc = dir.path().join("recon.abc");
    ok(&cager(&[
        "reconstruct",
        s(&file),
        "-o",
        s(&abc),
        "--fps",
        "24",
    ]));
    let c = CagerFile::read(&file).unwrap();
    let anim = cager::io::read_alembic(&abc, None).unwrap();
    assert_eq!(anim.frames.len(), c.frame_count());
    assert_eq!(anim.faces, c.header.rest_mesh.faces);
    assert!((anim.times[48] - 2.0).abs() < 1e-12, "48 / 24 fps = 2 s");
    for k in [0, 1, 77, c.frame_count() - 1] {
        let obj = read_mesh(&objs.join(format!("{}.obj", c.header.frame_names[k]))).unwrap();
        let scale = cager::mesh::bounding_box_diagonal(&obj.vertices);
        let d = max_diff(&anim.frames[k], &obj.vertices);
        assert!(d <= 1e-6 * scale, "abc frame {k}: {d}");
    }
    let cage = dir.path().join("cages.pc2");
    ok(&cager(&["export-cages", s(&file), "-o", s(&cage)]));
    let rest_cage = dir.path().join("cages.rest.obj");
    let fit = |object: &str| {
        cager(&[
            "fit",
            "--frames",
            s(&abc),
            "--object",
            object,
            "--cage",
            s(&rest_cage),
            "-o",
            s(&dir.path().join("a.cager")),
            "--json",
        ])
    };
    let v: serde_json::Value = serde_json::from_str(&ok(&fit("reconShape"))).unwrap();
    assert_eq!(v["frames"], c.frame_count());
    fails_with(
        &fit("/nope"),
        &["recon.abc", "no mesh object /nope", "/recon/reconShape"],
    );
}
