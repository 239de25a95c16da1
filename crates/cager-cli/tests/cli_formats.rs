//! The `cager` binary with interchange formats: fitting from a PC2 point cache, a GLB and a USD
//! layer, reconstructing and exporting cages as PC2 / MDD / GLB / USDA, and clear errors for bad
//! input.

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
    let out = fit_truncated(&glb, &dir.path().join("bad.glb"), &rest_cage);
    fails_with(&out, &["bad.glb", "truncated"]);
}

/// `cager fit` on the first half of `file`, copied to `bad`, with `cage`.
fn fit_truncated(file: &Path, bad: &Path, cage: &Path) -> std::process::Output {
    let bytes = std::fs::read(file).unwrap();
    std::fs::write(bad, &bytes[..bytes.len() / 2]).unwrap();
    cager(&[
        "fit",
        "--frames",
        s(bad),
        "--cage",
        s(cage),
        "-o",
        "x.cager",
    ])
}

/// The Khronos glTF-Validator (one of the viewer's npm packages, see [`common::viewer_npm`]).
fn gltf_validator() -> Option<PathBuf> {
    common::viewer_npm()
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

/// The faerie's first 40 frames as an MDD at 12 fps with its rest mesh, a generated cage, and
/// a fit of the MDD.
fn mdd_fit(dir: &Path) -> (PathBuf, PathBuf, PathBuf, PathBuf) {
    let md2 = read_md2(&faerie()).unwrap();
    let mdd = dir.join("walk.mdd");
    cager::io::write_point_cache(&mdd, &md2.frames[..40], 12.0).unwrap();
    let rest = dir.join("rest.obj");
    write_mesh(
        &rest,
        &TriMesh::new(md2.frames[0].clone(), md2.faces.clone()),
    )
    .unwrap();
    let cage = dir.join("cage.obj");
    ok(&cager(&[
        "cage",
        s(&rest),
        "-o",
        s(&cage),
        "--vertices",
        "80",
    ]));
    let fit = dir.join("walk.cager");
    ok(&cager(&[
        "fit",
        "--frames",
        s(&mdd),
        "--mesh",
        s(&rest),
        "--cage",
        s(&cage),
        "-o",
        s(&fit),
    ]));
    (mdd, rest, cage, fit)
}

fn assert_times(got: &[f64], fps: f64, what: &str) {
    assert_eq!(got.len(), 40, "{what}");
    for (k, t) in got.iter().enumerate() {
        assert!(
            (t - k as f64 / fps).abs() < 1e-5,
            "{what}: frame {k} at {t}, not {k}/{fps}"
        );
    }
}

#[test]
fn outputs_keep_the_input_frame_times() {
    let dir = tempfile::tempdir().unwrap();
    let (_, _, _, fit) = mdd_fit(dir.path());
    let f = CagerFile::read(&fit).unwrap();
    assert_times(f.header.frame_times.as_deref().unwrap(), 12.0, ".cager");
    let glb = dir.path().join("r.glb");
    ok(&cager(&["reconstruct", s(&fit), "-o", s(&glb)]));
    let anim = GltfAnimation::read(&glb, None).unwrap();
    assert_times(&anim.sample_times(None).unwrap(), 12.0, "GLB");
    let mdd = dir.path().join("c.mdd");
    ok(&cager(&["export-cages", s(&fit), "-o", s(&mdd)]));
    assert_times(&PointCache::open(&mdd).unwrap().times, 12.0, "MDD");
    // An explicit rate wins.
    ok(&cager(&[
        "reconstruct",
        s(&fit),
        "-o",
        s(&glb),
        "--fps",
        "24",
    ]));
    let anim = GltfAnimation::read(&glb, None).unwrap();
    assert_times(&anim.sample_times(None).unwrap(), 24.0, "GLB at --fps 24");
}

#[test]
fn convert_keeps_vertices_and_times_across_formats() {
    let dir = tempfile::tempdir().unwrap();
    let md2 = read_md2(&faerie()).unwrap();
    let (mdd, rest, _, _) = mdd_fit(dir.path());
    let glb = dir.path().join("walk.glb");
    ok(&cager(&[
        "convert",
        s(&mdd),
        "--mesh",
        s(&rest),
        "-o",
        s(&glb),
    ]));
    let anim = GltfAnimation::read(&glb, None).unwrap();
    let times = anim.sample_times(None).unwrap();
    assert_times(&times, 12.0, "converted GLB");
    assert_eq!(anim.faces, md2.faces);
    for k in [0, 17, 39] {
        let d = max_diff(&anim.evaluate(times[k]).unwrap().vertices, &md2.frames[k]);
        assert!(d < 1e-4, "GLB frame {k}: {d}");
    }
    // GLB to a folder of OBJ files: one per frame, named by the frames, same positions.
    let folder = dir.path().join("objs");
    ok(&cager(&["convert", s(&glb), "-o", s(&folder)]));
    let files = cager::io::list_frame_files(&folder).unwrap();
    assert_eq!(files.len(), 40);
    let m = read_mesh(&files[39]).unwrap();
    assert_eq!(m.faces, md2.faces);
    assert!(max_diff(&m.vertices, &md2.frames[39]) < 1e-4);
    // A point cache needs its rest mesh: the error says which option.
    fails_with(&cager(&["convert", s(&mdd), "-o", s(&folder)]), &["--mesh"]);
}

#[test]
fn cages_edited_elsewhere_come_back_and_move_the_mesh_only_there() {
    let dir = tempfile::tempdir().unwrap();
    let (_, _, _, fit) = mdd_fit(dir.path());
    let original = CagerFile::read(&fit).unwrap();
    let phi = original.header.rest_coordinates().unwrap();
    for ext in ["pc2", "glb", "mdd"] {
        // Exported and imported untouched: nothing changed, whatever the format's arithmetic.
        let out = dir.path().join(format!("cages.{ext}"));
        ok(&cager(&["export-cages", s(&fit), "-o", s(&out)]));
        let same = dir.path().join(format!("same_{ext}.cager"));
        let j = common::json(&cager(&[
            "import-cages",
            s(&fit),
            "--cages",
            s(&out),
            "-o",
            s(&same),
            "--json",
        ]));
        assert_eq!(j["changed_frames"], 0, "{ext}: {j}");
        assert_eq!(
            CagerFile::read(&same).unwrap().cages,
            original.cages,
            "{ext}"
        );
    }
    // Cage vertex 5 moved by 2 % of the diagonal in frames 10..=14, as an artist would.
    let cages_pc2 = dir.path().join("cages.pc2");
    let cache = PointCache::open(&cages_pc2).unwrap();
    let d = cager::mesh::bounding_box_diagonal(&original.header.rest_cage.vertices);
    let mut frames: Vec<Vec<Point>> = (0..cache.frames)
        .map(|k| cache.read_frame(k).unwrap())
        .collect();
    for f in &mut frames[10..=14] {
        f[5][1] += 0.02 * d;
    }
    let edited_pc2 = dir.path().join("edited.pc2");
    write_point_cache(&edited_pc2, &frames, 30.0).unwrap();
    let edited = dir.path().join("edited.cager");
    let j = common::json(&cager(&[
        "import-cages",
        s(&fit),
        "--cages",
        s(&edited_pc2),
        "-o",
        s(&edited),
        "--json",
    ]));
    assert_eq!(j["changed_frames"], 5, "{j}");
    assert_eq!(j["changed_cage_vertices"], 1, "{j}");
    assert_eq!(j["edited_frames"], serde_json::json!([10, 11, 12, 13, 14]));
    // The reconstruction is Φ·C′ on those frames and unchanged elsewhere.
    let e = CagerFile::read(&edited).unwrap();
    let recon = dir.path().join("recon");
    ok(&cager(&["reconstruct", s(&edited), "-o", s(&recon)]));
    let files = cager::io::list_frame_files(&recon).unwrap();
    for k in [0, 9, 10, 12, 14, 15, 39] {
        let got = read_mesh(&files[k]).unwrap().vertices;
        let want = cager::fit::apply_cage(phi.as_ref(), &e.cage_f64(k));
        assert!(max_diff(&got, &want) < 1e-12, "frame {k}");
        let before = cager::fit::apply_cage(phi.as_ref(), &original.cage_f64(k));
        let moved = max_diff(&got, &before);
        if (10..=14).contains(&k) {
            assert!(moved > 1e-3 * d, "frame {k} did not move: {moved}");
        } else {
            assert_eq!(moved, 0.0, "frame {k} moved");
        }
    }
    // Another frame count or cage: refused, with the reason.
    let short = dir.path().join("short.pc2");
    write_point_cache(&short, &frames[..39], 30.0).unwrap();
    fails_with(
        &cager(&[
            "import-cages",
            s(&fit),
            "--cages",
            s(&short),
            "-o",
            s(&edited),
        ]),
        &["39 frames, but the fit has 40"],
    );
}

#[test]
fn an_unknown_input_lists_every_format_that_is_read() {
    let dir = tempfile::tempdir().unwrap();
    let x = dir.path().join("anim.xyz");
    std::fs::write(&x, b"not an animation").unwrap();
    let out = cager(&["fit", "--frames", s(&x), "--cage", s(&x), "-o", "x.cager"]);
    fails_with(
        &out,
        &["anim.xyz", ".md2", ".pc2", ".glb", ".fbx", ".abc", ".usda"],
    );
}

#[test]
fn reconstruct_to_usda_matches_the_obj_reconstruction_and_fits_back() {
    let dir = tempfile::tempdir().unwrap();
    let file = demo(dir.path());
    let objs = dir.path().join("recon");
    ok(&cager(&["reconstruct", s(&file), "-o", s(&objs)]));
    let usda = dir.path().join("recon.usda");
    ok(&cager(&[
        "reconstruct",
        s(&file),
        "-o",
        s(&usda),
        "--fps",
        "25",
    ]));
    let c = CagerFile::read(&file).unwrap();
    let anim = cager::io::read_usd(&usda, None).unwrap();
    assert_eq!(anim.time_codes_per_second, 25.0);
    assert_eq!(anim.animation.frames.len(), c.frame_count());
    assert_eq!(anim.animation.times[50], 2.0, "frame 50 at 25 fps");
    assert_eq!(anim.animation.faces, c.header.rest_mesh.faces);
    for k in [0, 1, 77, c.frame_count() - 1] {
        let obj = read_mesh(&objs.join(format!("{}.obj", c.header.frame_names[k]))).unwrap();
        let scale = cager::mesh::bounding_box_diagonal(&obj.vertices);
        let d = max_diff(&anim.animation.frames[k], &obj.vertices);
        assert!(d <= 1e-6 * scale, "usda frame {k}: {d}");
    }
    // The cages as USD, and a fit from the USD frames with the rest cage.
    let cages = dir.path().join("cages.usda");
    ok(&cager(&["export-cages", s(&file), "-o", s(&cages)]));
    let cage_anim = cager::io::read_usd(&cages, None).unwrap();
    assert_eq!(cage_anim.animation.frames.len(), c.frame_count());
    ok(&cager(&[
        "export-cages",
        s(&file),
        "-o",
        s(&dir.path().join("cages.pc2")),
    ]));
    let rest_cage = dir.path().join("cages.rest.obj");
    let out = cager(&[
        "fit",
        "--frames",
        s(&usda),
        "--cage",
        s(&rest_cage),
        "-o",
        s(&dir.path().join("u.cager")),
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&ok(&out)).unwrap();
    assert_eq!(v["frames"], c.frame_count());
    // A missing prim and a truncated layer: clear errors.
    let out = cager(&[
        "fit",
        "--frames",
        s(&usda),
        "--prim",
        "/nope",
        "--cage",
        s(&rest_cage),
        "-o",
        "x.cager",
    ]);
    fails_with(&out, &["recon.usda", "no Mesh prim '/nope'", "/recon/mesh"]);
    let out = fit_truncated(&usda, &dir.path().join("bad.usda"), &rest_cage);
    fails_with(&out, &["bad.usda:", "column"]);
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
