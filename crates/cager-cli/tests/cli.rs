//! The `cager` binary end to end: the commands on real data, and a clear error (non-zero exit,
//! no panic) for every bad input.

mod common;

use common::{cager, data, faerie, fails_with, json, s};

use std::path::{Path, PathBuf};

#[test]
fn demo_runs_the_embedded_example() {
    let out = cager(&["demo"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(text.contains("faerie.md2 (198 frames)"), "{text}");
    assert!(text.contains("RMS error"));
    let r = json(&cager(&["demo", "--json"]));
    assert_eq!(r["frames"], 198);
    assert_eq!(r["mesh_vertices"], 366);
    assert!(r["error"]["rms"].as_f64().unwrap().is_finite());
    // The embedded character moves pieces apart that no cage can follow exactly; the fit is
    // still far better than no motion at all (KG 100).
    assert!(r["error"]["kg"].as_f64().unwrap() < 25.0, "{}", r["error"]);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn fit_reconstruct_export_info_and_coords_on_crane() {
    let Some(d) = data() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("crane.cager");
    let frames = d.join("sequences/crane");
    let cage = d.join("cages/crane_f0_nestedcage_500.obj");
    let r = json(&cager(&[
        "fit",
        "--frames",
        s(&frames),
        "--cage",
        s(&cage),
        "-o",
        s(&file),
        "--json",
    ]));
    assert_eq!(r["frames"], 175);
    assert_eq!(r["mesh_vertices"], 10002);
    assert_eq!(r["cage_vertices"], 252);
    let rms = r["error"]["rms"].as_f64().unwrap();
    assert!(rms <= 0.28, "crane RMS {rms}");
    assert!(r["error"]["kg"].as_f64().unwrap() <= 1.15);
    assert!(r["jitter_ratio"].as_f64().unwrap() <= 1.05);
    let stored = (3 * 252 * 175 + 3 * 10002 + 3 * 252) as f64;
    let expected = 1.0 - stored / (3.0 * 10002.0 * 175.0);
    assert!((r["compression"]["ratio"].as_f64().unwrap() - expected).abs() < 1e-12);

    let info = json(&cager(&["info", s(&file), "--json"]));
    assert_eq!(info["frames"], 175);
    assert_eq!(info["summary"]["error"]["rms"].as_f64().unwrap(), rms);
    let text = cager(&["info", s(&file)]);
    assert!(String::from_utf8_lossy(&text.stdout).contains("mesh_0174"));

    let recon = tmp.path().join("recon");
    assert!(cager(&["reconstruct", s(&file), "-o", s(&recon)])
        .status
        .success());
    let mut names: Vec<String> = std::fs::read_dir(&recon)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    assert_eq!(names.len(), 175);
    assert_eq!(names[0], "mesh_0000.obj");
    // The reconstruction of a frame is within the fit's error of the input frame.
    let got = cager::io::read_mesh(&recon.join("mesh_0100.obj")).unwrap();
    let want = cager::io::read_mesh(&frames.join("mesh_0100.obj.gz")).unwrap();
    assert_eq!(got.faces, want.faces);
    let diag = cager::mesh::bounding_box_diagonal(&want.vertices);
    let e = cager::metrics::frame_error(&want.vertices, &got.vertices, diag);
    assert!(e.rms < 0.5, "frame 100 RMS {}", e.rms);

    let cages = tmp.path().join("cages");
    assert!(cager(&["export-cages", s(&file), "-o", s(&cages)])
        .status
        .success());
    let c = cager::io::read_mesh(&cages.join("mesh_0000.obj")).unwrap();
    assert_eq!(c.vertices.len(), 252);

    let npy = tmp.path().join("phi.npy");
    let pts = frames.join("mesh_0000.obj.gz");
    assert!(cager(&[
        "coords",
        "--cage",
        s(&cage),
        "--points",
        s(&pts),
        "-o",
        s(&npy)
    ])
    .status
    .success());
    let (rows, cols, phi) = cager::io::read_npy(&npy).unwrap();
    assert_eq!((rows, cols), (10002, 252));
    let row_sum: f64 = phi[..cols].iter().sum();
    assert!((row_sum - 1.0).abs() < 1e-12);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn bad_inputs_fail_cleanly() {
    let Some(d) = data() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    let out = t.join("out.cager");
    let frames = d.join("sequences/crane");
    let cage = d.join("cages/crane_f0_nestedcage_500.obj");
    let write = |name: &str, text: &str| {
        let p = t.join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    let tet = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
    let open_cage = write("open.obj", &format!("{tet}f 1 3 2\nf 1 2 4\nf 1 4 3\n"));
    let nonmanifold = write(
        "nonmanifold.obj",
        &format!("{tet}v 1 1 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 2 3 5\n"),
    );
    let degenerate = write(
        "degenerate.obj",
        &format!("{tet}f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 2 2 3\n"),
    );
    let nan = write(
        "nan.obj",
        "v 0 0 nan\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n",
    );
    let tiny = write("tiny.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 2\n");
    let garbage = write("garbage.obj", "v 0 0 zero\n");
    let empty_dir = t.join("empty");
    std::fs::create_dir(&empty_dir).unwrap();
    let mixed = t.join("mixed");
    std::fs::create_dir(&mixed).unwrap();
    std::fs::copy(frames.join("mesh_0000.obj.gz"), mixed.join("a_1.obj.gz")).unwrap();
    std::fs::write(mixed.join("a_2.obj"), tet).unwrap();

    let fit = |frames: &Path, cage: &Path| {
        cager(&[
            "fit",
            "--frames",
            s(frames),
            "--cage",
            s(cage),
            "-o",
            s(&out),
        ])
    };
    fails_with(&fit(&t.join("missing"), &cage), &["missing"]);
    fails_with(&fit(&empty_dir, &cage), &["empty", "no mesh files"]);
    fails_with(&fit(&frames, &t.join("nope.obj")), &["nope.obj"]);
    fails_with(&fit(&frames, &open_cage), &["open.obj", "boundary"]);
    fails_with(&fit(&frames, &nonmanifold), &["nonmanifold.obj"]);
    fails_with(&fit(&frames, &degenerate), &["degenerate.obj", "face 4"]);
    fails_with(&fit(&frames, &nan), &["nan.obj", ":1"]);
    fails_with(&fit(&frames, &tiny), &["tiny.obj", "4"]);
    fails_with(&fit(&frames, &garbage), &["garbage.obj", ":1"]);
    fails_with(&fit(&mixed, &cage), &["a_2", "4 vertices", "10002"]);
    fails_with(
        &cager(&[
            "fit",
            "--frames",
            s(&frames),
            "--cage",
            s(&cage),
            "-o",
            s(&out),
            "--tau",
            "2",
        ]),
        &["tau"],
    );
    fails_with(
        &cager(&["info", s(&t.join("nothing.cager"))]),
        &["nothing.cager"],
    );
    fails_with(&cager(&["info", s(&garbage)]), &["garbage.obj"]);
    assert!(!out.exists(), "a failed fit leaves no output");
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn outside_vertices_warn_and_strict_refuses_and_fits_are_deterministic() {
    let Some(d) = data() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let frames = d.join("sequences/crane");
    let mut cage = cager::io::read_mesh(&d.join("cages/crane_f0_nestedcage_500.obj")).unwrap();
    let n = cage.vertices.len() as f64;
    let c: Vec<f64> = (0..3)
        .map(|k| cage.vertices.iter().map(|p| p[k]).sum::<f64>() / n)
        .collect();
    for p in &mut cage.vertices {
        for k in 0..3 {
            p[k] = c[k] + 0.97 * (p[k] - c[k]);
        }
    }
    // Shrunk by 3 %: about a quarter of the mesh is outside, a warning (at 10 %, most is
    // outside, which is refused: see cli_terminal.rs).
    let shrunk = tmp.path().join("shrunk.obj");
    cager::io::write_mesh(&shrunk, &cage).unwrap();
    // A short explicit list of frames keeps this quick.
    let list: Vec<String> = (0..12)
        .map(|k| s(&frames.join(format!("mesh_{k:04}.obj.gz"))).to_string())
        .collect();
    let run = |cage: &Path, out: &Path, extra: &[&str]| {
        let mut args = vec!["fit", "--cage", s(cage), "-o", s(out), "--frames"];
        args.extend(list.iter().map(String::as_str));
        args.extend_from_slice(extra);
        cager(&args)
    };
    let a = tmp.path().join("a.cager");
    let out = run(&shrunk, &a, &[]);
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("warning:") && err.contains("outside the cage"),
        "{err}"
    );
    let strict = tmp.path().join("strict.cager");
    fails_with(
        &run(&shrunk, &strict, &["--strict"]),
        &["outside the cage", "shrunk.obj"],
    );
    assert!(!strict.exists());

    // Same input, same thread count: the same cages, bit for bit.
    let good = d.join("cages/crane_f0_looser_108.obj");
    let (x, y) = (tmp.path().join("x.cager"), tmp.path().join("y.cager"));
    assert!(run(&good, &x, &[]).status.success());
    assert!(run(&good, &y, &[]).status.success());
    let (fx, fy) = (
        cager::container::CagerFile::read(&x).unwrap(),
        cager::container::CagerFile::read(&y).unwrap(),
    );
    assert_eq!(fx.frame_count(), 12);
    assert_eq!(fx.cages, fy.cages);
    assert_eq!(fx.header.handles, fy.header.handles);
}

#[test]
fn the_application_commands_run_end_to_end_on_the_demo() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    let file = t.join("demo.cager");
    assert!(cager(&["demo", "-o", s(&file)]).status.success());
    let recon = t.join("recon");
    assert!(cager(&["reconstruct", s(&file), "-o", s(&recon)])
        .status
        .success());
    let rest = recon.join("stand01.obj");
    assert!(rest.exists(), "the first faerie frame is named stand01");

    // A generated cage around the rest frame passes the library's own checks.
    let cage = t.join("cage.obj");
    assert!(cager(&[
        "cage",
        s(&rest),
        "-o",
        s(&cage),
        "--vertices",
        "60",
        "--offset",
        "0.05"
    ])
    .status
    .success());
    let (_, report) =
        cager::cage::prepare_cage(cager::io::read_mesh(&cage).unwrap(), "cage.obj").unwrap();
    assert!(!report.flipped);

    // Compression round trip to a point cache: 198 frames of 366 points.
    let cgz = t.join("demo.cgz");
    assert!(cager(&["compress", s(&file), "-o", s(&cgz)])
        .status
        .success());
    let pc2 = t.join("demo.pc2");
    assert!(
        cager(&["decompress", s(&cgz), "-o", s(&pc2), "--format", "pc2"])
            .status
            .success()
    );
    let bytes = std::fs::read(&pc2).unwrap();
    assert_eq!(&bytes[..12], b"POINTCACHE2\0");
    assert_eq!(bytes.len(), 32 + 198 * 366 * 12);

    // Interpolation: one pose from two keys; transfer: the rest mesh driven by the cages.
    let pose = t.join("pose.obj");
    assert!(cager(&[
        "interp",
        s(&file),
        "--keys",
        "0,10",
        "--weights",
        "0.5,0.5",
        "-o",
        s(&pose)
    ])
    .status
    .success());
    assert_eq!(cager::io::read_mesh(&pose).unwrap().vertices.len(), 366);
    // The nonlinear blend, extrapolating: another pose than the rotation-aware one, finite.
    let (rigid, shells) = (t.join("rigid.obj"), t.join("shells.obj"));
    for (method, out) in [("rigid", &rigid), ("shells", &shells)] {
        let args = [
            "interp",
            s(&file),
            "--keys",
            "0,10",
            "--weights",
            "-0.2,1.2",
        ];
        let o = cager(&[&args[..], &["--method", method, "-o", s(out)]].concat());
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let (a, b) = (
        cager::io::read_mesh(&rigid).unwrap(),
        cager::io::read_mesh(&shells).unwrap(),
    );
    assert!(b.vertices.iter().flatten().all(|x| x.is_finite()));
    let moved_by = a
        .vertices
        .iter()
        .zip(&b.vertices)
        .map(|(p, q)| (0..3).map(|c| (p[c] - q[c]).abs()).fold(0.0, f64::max))
        .fold(0.0, f64::max);
    assert!(moved_by > 1e-6, "{moved_by}");
    let moved = t.join("moved");
    assert!(
        cager(&["transfer", s(&file), "--target", s(&rest), "-o", s(&moved)])
            .status
            .success()
    );
    assert_eq!(std::fs::read_dir(&moved).unwrap().count(), 198);
    fails_with(
        &cager(&[
            "interp",
            s(&file),
            "--keys",
            "0,10",
            "--weights",
            "0.5,0.6",
            "-o",
            s(&pose),
        ]),
        &["sum"],
    );
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn the_command_line_defaults_are_the_library_defaults() {
    // On a loose cage, where the prior matters: the cages `cager fit` stores equal (to f32) those
    // of CageFit with FitOptions::default().
    let Some(d) = data() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let frames: Vec<PathBuf> = (0..20)
        .map(|k| d.join(format!("sequences/crane/mesh_{k:04}.obj.gz")))
        .collect();
    let cage_path = d.join("cages/crane_f0_looser_108.obj");
    let out = tmp.path().join("x.cager");
    let mut args = vec!["fit", "--cage", s(&cage_path), "-o", s(&out), "--frames"];
    args.extend(frames.iter().map(|p| s(p)));
    assert!(cager(&args).status.success());
    let file = cager::container::CagerFile::read(&out).unwrap();

    let meshes: Vec<Vec<cager::Point>> = frames
        .iter()
        .map(|p| cager::io::read_mesh(p).unwrap().vertices)
        .collect();
    let (cage, _) =
        cager::cage::prepare_cage(cager::io::read_mesh(&cage_path).unwrap(), "cage").unwrap();
    let phi =
        cager::coords::mean_value_coordinates(&cage.vertices, &cage.faces, &meshes[0]).unwrap();
    let fit =
        cager::fit::CageFit::new(phi.as_ref(), &cage, &cager::fit::FitOptions::default()).unwrap();
    assert!(fit.regularised() > 0);
    let refs: Vec<&[cager::Point]> = meshes.iter().map(Vec::as_slice).collect();
    let mut prev: Option<Vec<cager::Point>> = None;
    for (k, chunk) in refs.chunks(16).enumerate() {
        let cages = fit.solve_block(chunk, prev.as_deref());
        for (i, c) in cages.iter().enumerate() {
            let stored = file.cage_f64(16 * k + i);
            let worst = c
                .iter()
                .zip(&stored)
                .flat_map(|(a, b)| (0..3).map(move |j| (a[j] - b[j]).abs()))
                .fold(0.0, f64::max);
            assert!(worst < 1e-5, "frame {}: {worst:e}", 16 * k + i);
        }
        prev = cages.last().cloned();
    }
}

#[test]
fn compress_measures_against_the_frames_the_cager_file_names() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    // A copy of the embedded animation, so that it can be taken away afterwards.
    let md2 = t.join("faerie.md2");
    std::fs::copy(faerie(), &md2).unwrap();
    let rest = t.join("rest.obj");
    let recon = t.join("recon");
    let demo = t.join("demo.cager");
    assert!(cager(&["demo", "-o", s(&demo)]).status.success());
    assert!(cager(&["reconstruct", s(&demo), "-o", s(&recon)])
        .status
        .success());
    std::fs::copy(recon.join("stand01.obj"), &rest).unwrap();
    let cage = t.join("cage.obj");
    let made = cager(&[
        "cage",
        s(&rest),
        "-o",
        s(&cage),
        "--vertices",
        "60",
        "--offset",
        "0.05",
    ]);
    assert!(made.status.success());
    let file = t.join("f.cager");
    let fit = cager(&[
        "fit",
        "--frames",
        s(&md2),
        "--cage",
        s(&cage),
        "-o",
        s(&file),
    ]);
    assert!(
        fit.status.success(),
        "{}",
        String::from_utf8_lossy(&fit.stderr)
    );

    // The fit's own error is a few % of the diagonal: a 0.5 % bound against the captured frames
    // needs a residual layer, found through the path stored in the file.
    let cgz = t.join("f.cgz");
    let args = [
        "compress",
        s(&file),
        "-o",
        s(&cgz),
        "--max-error",
        "0.5%",
        "--json",
    ];
    let out = cager(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("reference frames"));
    assert!(json(&out)["residual_rank"].as_u64().unwrap() > 0);

    // Without the frames, the reconstruction is the reference: no residual, and a note says so.
    std::fs::remove_file(&md2).unwrap();
    let out = cager(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("cannot be read") && err.contains("no captured frames"),
        "{err}"
    );
    assert_eq!(json(&out)["residual_rank"].as_u64(), Some(0));
}

#[test]
fn full_offset_keeps_the_offset_everywhere_and_separates_nothing() {
    // The faerie's legs are nearer than twice a 4 % offset: by default its 160-vertex cage
    // separates them, closer than the offset between them; --full-offset keeps one branch.
    let tmp = tempfile::tempdir().unwrap();
    let md2 = faerie();
    let run = |extra: &[&str]| {
        let out = tmp.path().join("cage.obj");
        let mut args = vec!["cage", s(&md2), "-o", s(&out), "--ignore-motion"];
        args.extend(["--vertices", "160", "--offset", "0.04", "--json"]);
        args.extend(extra);
        json(&cager(&args))
    };
    let separated = run(&[]);
    assert!(
        separated["method"]
            .as_str()
            .unwrap()
            .contains("parts separated"),
        "{separated}"
    );
    let clearance = separated["clearance"].as_f64().unwrap();
    assert!(
        (0.3 * 0.04 * 0.999..0.04).contains(&clearance),
        "{separated}"
    );
    let full = run(&["--full-offset"]);
    assert!(
        !full["method"].as_str().unwrap().contains("separated"),
        "{full}"
    );
    assert!(
        full["clearance"].as_f64().unwrap() >= 0.04 * 0.999,
        "{full}"
    );
    assert!(full["failures"].as_array().unwrap().is_empty(), "{full}");

    // `fit --cage auto` separates them too (on the rest frame alone, a one-frame sequence),
    // and `--cage-full-offset` keeps the full offset.
    let rest = cager::io::FrameSource::open(&md2)
        .unwrap()
        .read_frame(0)
        .unwrap();
    let rest_file = tmp.path().join("rest.obj");
    cager::io::write_mesh(&rest_file, &rest).unwrap();
    let auto_clearance = |extra: &[&str]| {
        let file = tmp.path().join("auto.cager");
        let mut args = vec!["fit", "--frames", s(&rest_file), "--cage", "auto"];
        args.extend(["--cage-vertices", "160", "--cage-offset", "0.04"]);
        args.extend(["-o", s(&file), "--json"]);
        args.extend(extra);
        json(&cager(&args));
        let stored = cager::container::CagerFile::read(&file)
            .unwrap()
            .header
            .rest_cage;
        cager::cage::cage_quality(&rest, &stored).unwrap().clearance
    };
    let auto_separated = auto_clearance(&[]);
    assert!(auto_separated < 0.04 * 0.999, "{auto_separated}");
    let auto_full = auto_clearance(&["--cage-full-offset"]);
    assert!(auto_full >= 0.04 * 0.999, "{auto_full}");
}

#[test]
fn a_cage_for_a_sequence_is_built_for_its_motion_and_fit_auto_uses_it() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    let md2 = faerie();
    let opts = ["--vertices", "60", "--offset", "0.05", "--json"];
    let anim = t.join("anim.obj");
    let mut args = vec!["cage", s(&md2), "-o", s(&anim)];
    args.extend(opts);
    let v = json(&cager(&args));
    let rms = v["trial_fit_rms"]
        .as_f64()
        .expect("a trial fit over the animation");
    assert!(rms > 0.0 && rms < 20.0, "{v}");
    assert!(v["failures"].as_array().unwrap().is_empty(), "{v}");

    let still = t.join("still.obj");
    let mut args = vec!["cage", s(&md2), "-o", s(&still), "--ignore-motion"];
    args.extend(opts);
    let w = json(&cager(&args));
    assert!(w["trial_fit_rms"].is_null(), "{w}");
    assert!(!w["method"].as_str().unwrap().contains("trial fit"), "{w}");

    // `fit --cage auto` builds the same cage from the same animation.
    let file = t.join("auto.cager");
    json(&cager(&[
        "fit",
        "--frames",
        s(&md2),
        "--cage",
        "auto",
        "--cage-vertices",
        "60",
        "--cage-offset",
        "0.05",
        "-o",
        s(&file),
        "--json",
    ]));
    let stored = cager::container::CagerFile::read(&file)
        .unwrap()
        .header
        .rest_cage;
    let written = cager::io::read_mesh(&anim).unwrap();
    assert_eq!(stored.faces, written.faces);
    let worst = stored
        .vertices
        .iter()
        .zip(&written.vertices)
        .flat_map(|(a, b)| (0..3).map(move |k| (a[k] - b[k]).abs()))
        .fold(0.0, f64::max);
    assert!(worst < 1e-9, "{worst:e}");
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn harmonic_coordinates_are_chosen_stored_and_reused() {
    let Some(d) = data() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    let cage = d.join("cages/crane_f0_nestedcage_500.obj");
    let frames: Vec<PathBuf> = (0..12)
        .map(|k| d.join(format!("sequences/crane/mesh_{k:04}.obj.gz")))
        .collect();
    let harm: &[&str] = &["--coords", "harmonic", "--coords-resolution", "32"];

    // `cager coords` for both: rows sum to 1; harmonic ones are non-negative and differ.
    let mut phis = Vec::new();
    for extra in [&[][..], harm] {
        let npy = t.join(format!("phi{}.npy", phis.len()));
        let mut args = vec!["coords", "--cage", s(&cage), "--points", s(&frames[0])];
        args.extend(["-o", s(&npy)]);
        args.extend(extra);
        common::ok(&cager(&args));
        let (rows, cols, phi) = cager::io::read_npy(&npy).unwrap();
        assert_eq!((rows, cols), (10002, 252));
        for r in [0, 5000, 10001] {
            let sum: f64 = phi[r * cols..(r + 1) * cols].iter().sum();
            assert!((sum - 1.0).abs() < 1e-10, "row {r} sums to {sum}");
        }
        phis.push(phi);
    }
    assert!(
        phis[1].iter().all(|&w| w >= 0.0),
        "harmonic Φ has a negative entry"
    );
    assert!(
        phis[0].iter().any(|&w| w < 0.0),
        "MVC Φ was expected to have negative entries"
    );
    let diff = phis[0]
        .iter()
        .zip(&phis[1])
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(diff > 1e-3, "MVC and harmonic Φ agree to {diff:e}");
    fails_with(
        &cager(&[
            "coords",
            "--cage",
            s(&cage),
            "--points",
            s(&frames[0]),
            "-o",
            s(&t.join("x.npy")),
            "--coords-resolution",
            "1000",
        ]),
        &["1000"],
    );

    // fit stores the choice; reconstruct rebuilds the same Φ.
    let file = t.join("h.cager");
    let mut args = vec!["fit", "--cage", s(&cage), "-o", s(&file), "--json"];
    args.extend(harm);
    args.push("--frames");
    args.extend(frames.iter().map(|p| s(p)));
    let r = json(&cager(&args));
    assert!(r["error"]["rms"].as_f64().unwrap() < 1.0, "{}", r["error"]);
    let f = cager::container::CagerFile::read(&file).unwrap();
    assert_eq!(
        f.header.coords().unwrap(),
        cager::coords::Coordinates::Harmonic { resolution: 32 }
    );
    assert_eq!(
        u32::from_le_bytes(std::fs::read(&file).unwrap()[8..12].try_into().unwrap()),
        2
    );
    let recon = t.join("recon");
    common::ok(&cager(&["reconstruct", s(&file), "-o", s(&recon)]));
    let phi = f.header.rest_coordinates().unwrap();
    let want = cager::pipeline::reconstruct_block(&phi, &[f.cage_f64(7)]).remove(0);
    let got = cager::io::read_mesh(&recon.join("mesh_0007.obj")).unwrap();
    let worst = got
        .vertices
        .iter()
        .zip(&want)
        .flat_map(|(a, b)| (0..3).map(move |k| (a[k] - b[k]).abs()))
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-5,
        "reconstruction differs from Φ_harmonic · cage by {worst:e}"
    );

    // --top-k keeps the largest entries of the file's own (harmonic) rows: its mesh is close to
    // Φ_harmonic · cage and much farther from the mean value product of the same cage.
    let top = t.join("top");
    common::ok(&cager(&[
        "reconstruct",
        s(&file),
        "-o",
        s(&top),
        "--top-k",
        "32",
    ]));
    let got = cager::io::read_mesh(&top.join("mesh_0007.obj")).unwrap();
    use cager::coords::CageCoordinates;
    let mvc = cager::coords::Coordinates::MeanValue
        .compute(
            &f.header.rest_cage.vertices,
            &f.header.rest_cage.faces,
            &f.header.rest_mesh.vertices,
        )
        .unwrap();
    let mvc_mesh = cager::pipeline::reconstruct_block(&mvc, &[f.cage_f64(7)]).remove(0);
    let diag = cager::mesh::bounding_box_diagonal(&f.header.rest_mesh.vertices);
    // Largest distance of the top-K mesh to `to`, in % of the diagonal.
    let max_gap = |to: &[cager::Point]| cager::metrics::frame_error(to, &got.vertices, diag).max;
    let (to_harmonic, to_mvc) = (max_gap(&want), max_gap(&mvc_mesh));
    assert!(
        to_harmonic > 0.0 && to_harmonic < 1.0,
        "top-32 harmonic mesh is {to_harmonic} % of the diagonal from the dense one"
    );
    assert!(
        to_mvc > 3.0 * to_harmonic,
        "top-32 harmonic mesh: {to_harmonic} % from harmonic, {to_mvc} % from mean value"
    );

    // compress keeps the file's coordinates (the decoder rebuilds them) and refuses others.
    let cgz = t.join("h.cgz");
    common::ok(&cager(&["compress", s(&file), "-o", s(&cgz)]));
    let dec = cager::codec::Decoder::open(&cgz).unwrap();
    assert_eq!(
        dec.meta().coords().unwrap(),
        cager::coords::Coordinates::Harmonic { resolution: 32 }
    );
    fails_with(
        &cager(&[
            "compress",
            s(&file),
            "-o",
            s(&t.join("m.cgz")),
            "--coords",
            "mvc",
        ]),
        &["--coords cannot change them"],
    );
}
