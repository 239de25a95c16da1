//! `reconstruct` and `decompress --top-k K`: meshes from Φ kept to K coordinates per vertex, the
//! gap they report against the dense product, and the refusals.

mod common;

use cager::io::PointCache;
use common::{cager, fails_with, json, ok, s};
use std::path::Path;

/// Max and RMS distance between two point caches' frames, and the number of frames.
fn gap(a: &Path, b: &Path) -> (f64, f64, usize) {
    let (a, b) = (PointCache::open(a).unwrap(), PointCache::open(b).unwrap());
    assert_eq!(a.frames, b.frames);
    let (mut max, mut sq, mut count) = (0.0f64, 0.0, 0usize);
    for k in 0..a.frames {
        for (p, q) in a
            .read_frame(k)
            .unwrap()
            .iter()
            .zip(b.read_frame(k).unwrap())
        {
            let d2 = (0..3).map(|c| (p[c] - q[c]).powi(2)).sum::<f64>();
            max = max.max(d2.sqrt());
            sq += d2;
            count += 1;
        }
    }
    (max, (sq / count as f64).sqrt(), a.frames)
}

#[test]
fn top_k_meshes_stay_within_the_reported_gap_and_more_coordinates_close_it() {
    let dir = tempfile::tempdir().unwrap();
    let demo = dir.path().join("demo.cager");
    ok(&cager(&["demo", "-o", s(&demo)]));
    let dense = dir.path().join("dense.pc2");
    ok(&cager(&["reconstruct", s(&demo), "-o", s(&dense)]));
    let rest = cager::io::read_mesh(&dir.path().join("dense.rest.obj")).unwrap();
    let diag = cager::mesh::bounding_box_diagonal(&rest.vertices);
    let mut rms_of = Vec::new();
    for k in [4, 12] {
        let out = dir.path().join(format!("top{k}.pc2"));
        let run = cager(&[
            "reconstruct",
            s(&demo),
            "-o",
            s(&out),
            "--top-k",
            &k.to_string(),
        ]);
        ok(&run);
        let note = String::from_utf8_lossy(&run.stderr).into_owned();
        assert!(note.contains(&format!("top-{k} Φ")), "{note}");
        let (max, rms, frames) = gap(&dense, &out);
        assert!(frames > 1);
        rms_of.push(100.0 * rms / diag);
        // The reported figures: sampled max ≤ the whole max, and the bound above it.
        let pct = |label: &str| -> f64 {
            let at = note
                .find(label)
                .unwrap_or_else(|| panic!("{label} in {note}"))
                + label.len();
            note[at..]
                .trim_start()
                .split(' ')
                .next()
                .unwrap()
                .parse()
                .unwrap()
        };
        let whole_max = 100.0 * max / diag;
        assert!(
            pct("sampled vertices max") <= whole_max * 1.0001 + 1e-6,
            "{note}"
        );
        assert!(
            whole_max <= pct("bound on every vertex"),
            "{whole_max} %: {note}"
        );
        assert!(
            whole_max > 0.0,
            "top-{k} of a larger cage changes the meshes"
        );
    }
    assert!(
        rms_of[1] < 0.5 * rms_of[0],
        "12 coordinates against 4: {rms_of:?}"
    );

    let cgz = dir.path().join("demo.cgz");
    ok(&cager(&["compress", s(&demo), "-o", s(&cgz)]));
    let dec = dir.path().join("dec.pc2");
    let j = json(&cager(&[
        "decompress",
        s(&cgz),
        "-o",
        s(&dec),
        "--format",
        "pc2",
        "--top-k",
        "12",
        "--json",
    ]));
    let t = &j["top_k"];
    assert_eq!(t["k"], 12);
    assert!(t["bytes"].as_u64().unwrap() < t["dense_bytes"].as_u64().unwrap());
    let g = t["gap_max_percent"].as_f64().unwrap();
    assert!(g > 0.0 && g <= t["bound_percent"].as_f64().unwrap(), "{t}");

    fails_with(
        &cager(&[
            "reconstruct",
            s(&demo),
            "-o",
            s(&dir.path().join("z.pc2")),
            "--top-k",
            "0",
        ]),
        &["--top-k 0", "K = 0", "at least 1"],
    );
    fails_with(
        &cager(&[
            "reconstruct",
            s(&demo),
            "-o",
            s(&dir.path().join("g.pc2")),
            "--top-k",
            "8",
            "--device",
            "gpu",
        ]),
        &["--top-k runs on the CPU"],
    );
}
