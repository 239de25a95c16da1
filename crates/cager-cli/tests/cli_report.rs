//! `cager fit --report` and `cager report` end to end on the embedded MD2 character.

mod common;

use common::{cager, faerie, json, s};

const SMALL: [&str; 6] = [
    "--panel-width",
    "160",
    "--panel-height",
    "180",
    "--supersample",
    "2",
];

/// The file names listed under `files` in a report summary.
fn files(v: &serde_json::Value) -> Vec<String> {
    v["files"]
        .as_array()
        .expect("files")
        .iter()
        .map(|f| f.as_str().unwrap().to_string())
        .collect()
}

#[test]
fn fit_with_report_then_report_again_from_the_stored_source() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("faerie.cager");
    let first = dir.path().join("first");
    let md2 = faerie();
    let mut args = vec![
        "fit",
        "--frames",
        s(&md2),
        "--cage",
        "auto",
        "--cage-vertices",
        "80",
        "-o",
        s(&file),
        "--report",
        s(&first),
        "--json",
    ];
    args.extend(SMALL);
    let fit = json(&cager(&args));
    // The fit's own summary is unchanged, with the report's beside it.
    assert_eq!(fit["frames"], 198);
    let report = &fit["report"];
    assert_eq!(report["with_input"], true);
    let names = files(report);
    assert_eq!(names.last().map(String::as_str), Some("index.html"));
    for n in &names {
        assert!(first.join(n).is_file(), "{n}");
    }
    let worst = fit["error"]["worst_frame"].as_u64().unwrap();
    assert!(
        names.contains(&format!("frame_{worst:04}.png")),
        "{names:?}"
    );

    // `cager report FILE` draws the same images and page as `fit --report` did from memory.
    let again = dir.path().join("again");
    let mut args = vec!["report", s(&file), "-o", s(&again)];
    args.extend(SMALL);
    let out = cager(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for n in names
        .iter()
        .filter(|n| n.ends_with(".png") || n.as_str() == "index.html")
    {
        assert!(
            std::fs::read(first.join(n)).unwrap() == std::fs::read(again.join(n)).unwrap(),
            "{n} differs between fit --report and report"
        );
    }

    // No --frames: the report finds them through the path stored in the file.
    let second = dir.path().join("second");
    let mut args = vec![
        "report",
        s(&file),
        "-o",
        s(&second),
        "--show-frames",
        "3,150",
        "--no-cage-overlay",
        "--max-error",
        "0.5%",
        "--max-error-kind",
        "max",
        "--json",
    ];
    args.extend(SMALL);
    let r = json(&cager(&args));
    assert_eq!(r["with_input"], true);
    assert!(
        r["frames_over_bound"].is_array(),
        "{}",
        r["frames_over_bound"]
    );
    let svg = std::fs::read_to_string(second.join("error.svg")).unwrap();
    assert!(
        svg.contains(r#"data-value="5e-1" data-axis="right""#),
        "bound line on the max axis"
    );
    assert_eq!(r["shown_frames"], serde_json::json!([3, 150]));
    let names = files(&r);
    for n in [
        "rest.png",
        "frame_0003.png",
        "frame_0150.png",
        "spectrum.svg",
        "index.html",
    ] {
        assert!(names.iter().any(|x| x == n), "{n} in {names:?}");
        assert!(second.join(n).is_file(), "{n}");
    }
    // The re-measured RMS is the fit's.
    let (a, b) = (
        r["rms"].as_f64().unwrap(),
        fit["error"]["rms"].as_f64().unwrap(),
    );
    assert!((a - b).abs() < 1e-3 * b, "{a} vs {b}");

    // A frame beyond the file is a clear error.
    let out = cager(&["report", s(&file), "-o", s(&second), "--show-frames", "198"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && !err.contains("panicked"), "{err}");
    assert!(
        err.contains("frame 198") && err.contains("198 frames"),
        "{err}"
    );
}

#[test]
fn report_without_reachable_frames_renders_the_reconstruction_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    // Fit from a copy of the frames, then remove the copy: the stored source no longer exists.
    let frames = dir.path().join("copy.md2");
    std::fs::copy(faerie(), &frames).unwrap();
    let file = dir.path().join("f.cager");
    let fit = cager(&[
        "fit",
        "--frames",
        s(&frames),
        "--cage",
        "auto",
        "--cage-vertices",
        "80",
        "-o",
        s(&file),
    ]);
    assert!(
        fit.status.success(),
        "{}",
        String::from_utf8_lossy(&fit.stderr)
    );
    std::fs::remove_file(&frames).unwrap();
    let out_dir = dir.path().join("r");
    let mut args = vec!["report", s(&file), "-o", s(&out_dir), "--json"];
    args.extend(SMALL);
    let out = cager(&args);
    let r = json(&out);
    assert_eq!(r["with_input"], false);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("reconstruction only"), "{err}");
    assert!(out_dir.join("index.html").is_file());

    // Frames given explicitly that do not match: a clear error naming the counts.
    let other = dir.path().join("other");
    std::fs::create_dir(&other).unwrap();
    std::fs::write(other.join("a.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let out = cager(&["report", s(&file), "-o", s(&out_dir), "--frames", s(&other)]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && !err.contains("panicked"), "{err}");
    assert!(err.contains("1 frames") && err.contains("198"), "{err}");
}
