//! What a user reads in the terminal: stage progress and times of `fit --cage auto`, the cage
//! it writes, errors said once, `info` tables, `demo`'s explanations and `fit --help` groups.
//! Runs on the embedded faerie (no shared data needed).

mod common;

use common::{cager, faerie, fails_with, json, ok, s};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// `cager` with extra environment variables.
fn cager_env(args: &[&str], env: &[(&str, &str)]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cager"))
        .args(args)
        .envs(env.iter().copied())
        .output()
        .expect("run cager")
}

/// A 40-vertex cage around the faerie's first frame, written into `dir`.
fn faerie_cage(dir: &Path) -> PathBuf {
    let cage = dir.join("cage40.obj");
    let f = faerie();
    ok(&cager(&[
        "cage",
        s(&f),
        "-o",
        s(&cage),
        "--vertices",
        "40",
        "--offset",
        "0.05",
        "--ignore-motion",
    ]));
    cage
}

#[test]
fn fit_auto_shows_every_stage_writes_the_cage_and_times_it() {
    let tmp = tempfile::tempdir().unwrap();
    let f = faerie();
    let out = tmp.path().join("fit.cager");
    let saved = tmp.path().join("my_cage.obj");
    let args = [
        "fit",
        "--frames",
        s(&f),
        "--cage",
        "auto",
        "--cage-vertices",
        "40",
        "--cage-offset",
        "0.05",
        "-o",
        s(&out),
        "--save-cage",
        s(&saved),
    ];
    let run = cager_env(&args, &[("CAGER_PROGRESS", "plain")]);
    let text = ok(&run);
    let err = String::from_utf8_lossy(&run.stderr);
    // One line per stage, in order, each with its time.
    let stages = [
        "opening the frames: ",
        "reading the frames that show the motion: ",
        "building the cage (40 vertices asked, trial fits on 12 frames): ",
        "reading the rest frame: ",
        "checking the cage: ",
        "coordinates Φ: ",
        "precomputing the solver: ",
        "fitting the frames: ",
    ];
    let mut at = 0;
    for st in stages {
        let i = err[at..]
            .find(st)
            .unwrap_or_else(|| panic!("no stage {st:?} after byte {at}: {err}"));
        at += i + st.len();
        let line = err[at..].lines().next().unwrap();
        let secs = line.strip_suffix(" s").and_then(|t| t.parse::<f64>().ok());
        assert!(secs.is_some_and(|t| t >= 0.0), "{st:?} then {line:?}");
    }
    // The cage is written where asked and named in the summary, with what it is.
    let cage = cager::io::read_mesh(&saved).expect("the generated cage is written");
    assert!(
        text.contains(&format!(
            "wrote {} (the generated cage: {} vertices, offset 0.05",
            saved.display(),
            cage.vertices.len()
        )),
        "{text}"
    );
    // The total includes the cage build, which dominates.
    let time = text
        .lines()
        .find(|l| l.contains("time "))
        .expect("a time row");
    let secs = |key: &str| -> f64 {
        let t = &time[time.find(key).unwrap_or_else(|| panic!("{key} in {time}")) + key.len()..];
        t.trim_start().split(' ').next().unwrap().parse().unwrap()
    };
    let (build, total) = (secs("cage build"), secs("total"));
    assert!(build > 0.0 && total >= build, "{time}");
    // Errors also in scene units: the diagonal and RMS × diagonal / 100.
    let file = cager::container::CagerFile::read(&out).unwrap();
    let diag = cager::mesh::bounding_box_diagonal(&file.header.rest_mesh.vertices);
    assert!(
        text.contains(&format!("bounding-box diagonal        {diag:.2} units")),
        "{text}"
    );
    let rms = file.summary["error"]["rms"].as_f64().unwrap();
    assert!(
        text.contains(&format!(
            "{rms:.4} % of diagonal = {:.3} units",
            rms / 100.0 * diag
        )),
        "{text}"
    );
    // The file names its cage for the report.
    let source = file.summary["cage_source"].as_str().unwrap();
    assert!(
        source.contains("my_cage.obj") && source.contains("generated: "),
        "{source}"
    );

    // Without --save-cage the cage goes beside the output; without a terminal, no progress.
    let out2 = tmp.path().join("beside.cager");
    let mut args2 = args[..args.len() - 2].to_vec();
    args2[10] = s(&out2);
    let run = cager(&args2);
    let text = ok(&run);
    assert!(tmp.path().join("beside.cage.obj").is_file(), "{text}");
    assert!(
        run.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );

    // --json: the cage file and the times, and no progress even when asked for plain lines.
    let out3 = tmp.path().join("j.cager");
    let mut args3 = args2.clone();
    args3[10] = s(&out3);
    args3.push("--json");
    let run = cager_env(&args3, &[("CAGER_PROGRESS", "plain")]);
    let r = json(&run);
    assert!(
        run.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(r["cage_file"].as_str().unwrap().ends_with("j.cage.obj"));
    let t = &r["times"];
    let parts: f64 = [
        "cage",
        "read_rest",
        "checks",
        "coordinates",
        "precompute",
        "frames",
    ]
    .iter()
    .map(|k| t[k].as_f64().unwrap())
    .sum();
    assert!(t["cage"].as_f64().unwrap() > 0.0, "{t}");
    assert!(t["total"].as_f64().unwrap() >= parts, "{t}");
    assert!((r["diagonal"].as_f64().unwrap() - diag).abs() < 1e-9 * diag);

    // --save-cage with a cage file is refused before any work.
    let given = faerie_cage(tmp.path());
    let out4 = tmp.path().join("refused.cager");
    fails_with(
        &cager(&[
            "fit",
            "--frames",
            s(&f),
            "--cage",
            s(&given),
            "-o",
            s(&out4),
            "--save-cage",
            s(&saved),
        ]),
        &["--save-cage", "--cage auto"],
    );
    assert!(!out4.exists());
}

#[test]
fn a_cage_that_leaves_most_of_the_mesh_outside_is_refused_unless_allowed() {
    let tmp = tempfile::tempdir().unwrap();
    let f = faerie();
    let mut cage = cager::io::read_mesh(&faerie_cage(tmp.path())).unwrap();
    // The right cage moved by 60 % of its size along its longest side: most of the mesh is out.
    let (lo, hi) = cager::mesh::bounding_box(&cage.vertices).unwrap();
    let axis = (0..3)
        .max_by(|&a, &b| (hi[a] - lo[a]).total_cmp(&(hi[b] - lo[b])))
        .unwrap();
    for p in &mut cage.vertices {
        p[axis] += 0.6 * (hi[axis] - lo[axis]);
    }
    let moved = tmp.path().join("moved.obj");
    cager::io::write_mesh(&moved, &cage).unwrap();
    let out = tmp.path().join("fit.cager");
    let fit = |extra: &[&str]| {
        let mut args = vec!["fit", "--frames", s(&f), "--cage", s(&moved), "-o", s(&out)];
        args.extend_from_slice(extra);
        cager(&args)
    };
    fails_with(
        &fit(&[]),
        &[
            "rest-mesh vertices",
            "lie outside the cage",
            "moved.obj",
            "--allow-outside",
        ],
    );
    assert!(!out.exists(), "a refused fit writes nothing");
    // Overridden: it fits, and still warns.
    let run = fit(&["--allow-outside"]);
    ok(&run);
    assert!(String::from_utf8_lossy(&run.stderr).contains("outside the cage"));
    assert!(out.is_file());
}

#[test]
fn errors_name_each_missing_file_once() {
    let tmp = tempfile::tempdir().unwrap();
    let missing = tmp.path().join("nope.obj");
    let dir = tmp.path().join("nope_dir");
    let cagerf = tmp.path().join("nope.cager");
    let o = tmp.path().join("o.cager");
    let m = s(&missing);
    let f = faerie();
    let cases: Vec<Vec<&str>> = vec![
        vec!["fit", "--frames", s(&dir), "--cage", m, "-o", s(&o)],
        vec!["fit", "--frames", s(&f), "--cage", m, "-o", s(&o)],
        vec!["info", s(&cagerf)],
        vec!["cage", m, "-o", s(&o)],
        vec!["coords", "--cage", m, "--points", m, "-o", s(&o)],
        vec!["reconstruct", s(&cagerf), "-o", s(&dir)],
        vec!["report", s(&cagerf), "-o", s(&dir)],
    ];
    for args in cases {
        let run = cager(&args);
        let err = String::from_utf8_lossy(&run.stderr).into_owned();
        assert!(
            !run.status.success() && !err.contains("panicked"),
            "{args:?}: {err}"
        );
        for needle in [
            "os error 2",
            "No such file or directory",
            "no such file or folder",
        ] {
            assert!(
                err.matches(needle).count() <= 1,
                "{args:?} repeats {needle:?}: {err}"
            );
        }
        // The missing path is named, once.
        let named = [s(&missing), s(&dir), s(&cagerf)]
            .iter()
            .map(|p| err.matches(&format!("{p}:")).count())
            .sum::<usize>();
        assert_eq!(named, 1, "{args:?}: {err}");
    }
}

#[test]
fn info_prints_tables_and_says_an_edited_file_is_edited() {
    let tmp = tempfile::tempdir().unwrap();
    let f = faerie();
    let cage = faerie_cage(tmp.path());
    let fit = tmp.path().join("fit.cager");
    ok(&cager(&[
        "fit",
        "--frames",
        s(&f),
        "--cage",
        s(&cage),
        "-o",
        s(&fit),
    ]));
    let original = cager::container::CagerFile::read(&fit).unwrap();
    let mut cages = original.cages.clone();
    for k in [5, 6, 7, 20] {
        cages[k][3][0] += 1.0;
    }
    cages[20][9][1] -= 1.0;
    let (edited, _) = cager::edit::edited_file(&original, cages, &fit);
    let path = tmp.path().join("fit.edited.cager");
    edited.write(&path).unwrap();

    let text = ok(&cager(&["info", s(&path)]));
    // Tables, not a JSON line: every line short.
    let longest = text.lines().map(|l| l.chars().count()).max().unwrap();
    assert!(longest < 200, "a {longest}-character line: {text}");
    assert!(!text.contains("{\""), "{text}");
    assert!(
        text.contains("EDITED from")
            && text.contains("4 of 198 frames changed (5-7, 20), 2 of 40 cage vertices moved"),
        "{text}"
    );
    assert!(text.contains("before the edit"), "{text}");
    // The original fit's table is shown, with its RMS.
    let rms = original.summary["error"]["rms"].as_f64().unwrap();
    assert!(
        text.contains(&format!("RMS error                    {rms:.4} %")),
        "{text}"
    );
    assert!(text.contains("fit.tau"), "the parameters as rows: {text}");
    // --json still has everything.
    let j = json(&cager(&["info", s(&path), "--json"]));
    assert_eq!(
        j["summary"]["edited_frames"],
        serde_json::json!([5, 6, 7, 20])
    );
}

#[test]
fn demo_explains_its_large_error_and_says_what_it_wrote() {
    let text = ok(&cager(&["demo"]));
    let r = json(&cager(&["demo", "--json"]));
    let worst = r["per_frame"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["max"].as_f64().unwrap())
        .fold(0.0, f64::max);
    assert!(worst > 10.0, "the demo's max error {worst} %");
    assert!(
        text.contains(&format!("Why the max error is large: it is {worst:.1} %")),
        "{text}"
    );
    assert!(
        text.contains("legs") && text.contains("--cage-vertices"),
        "{text}"
    );
    assert!(text.contains("Nothing was written"), "{text}");
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("demo.cager");
    let text = ok(&cager(&["demo", "-o", s(&out)]));
    assert!(text.contains(&format!("wrote {}", out.display())) && out.is_file());
    assert!(!text.contains("Nothing was written"));
}

#[test]
fn fit_help_groups_its_flags() {
    let help = ok(&cager(&["fit", "--help"]));
    let pos = |needle: &str| {
        help.find(needle)
            .unwrap_or_else(|| panic!("no {needle:?} in fit --help: {help}"))
    };
    let headings = ["Input:", "Cage:", "Solver:", "Output:", "Report:"];
    for w in headings.windows(2) {
        assert!(pos(w[0]) < pos(w[1]), "{} before {}: {help}", w[0], w[1]);
    }
    // Each flag sits under its heading.
    let under = |flag: &str, heading: &str| {
        let i = headings.iter().position(|h| *h == heading).unwrap();
        // Past the usage line, which names the required flags too.
        let body = pos("Options:");
        let p = body
            + help[body..]
                .find(flag)
                .unwrap_or_else(|| panic!("no {flag}: {help}"));
        assert!(p > pos(heading), "{flag} after {heading}");
        if let Some(next) = headings.get(i + 1) {
            assert!(p < pos(next), "{flag} before {next}");
        }
    };
    under("--frames <FRAMES>", "Input:");
    under("--mesh <MESH>", "Input:");
    under("--cage-offset", "Cage:");
    under("--save-cage", "Cage:");
    under("--tau", "Solver:");
    under("--json", "Output:");
    under("--show-frames", "Report:");
}
