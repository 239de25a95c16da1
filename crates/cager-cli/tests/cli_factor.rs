//! `cager fit --factor`: compact and dense give the same cages to rounding; what compact
//! cannot do is refused with a message.

mod common;

use cager::container::CagerFile;
use common::{cager, data, fails_with, json, s};

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn compact_and_dense_fits_agree_and_bad_factors_are_refused() {
    let Some(d) = data() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let frames: Vec<String> = [0, 30, 60]
        .iter()
        .map(|k| s(&d.join(format!("sequences/crane/mesh_{k:04}.obj.gz"))).to_string())
        .collect();
    let cage = d.join("cages/crane_f0_loose_98.obj");
    let fit = |factor: &str, extra: &[&str]| {
        let out = tmp.path().join(format!("{factor}.cager"));
        let mut args = vec!["fit", "--cage", s(&cage), "-o", s(&out), "--json"];
        args.extend_from_slice(&["--factor", factor]);
        args.extend_from_slice(extra);
        args.push("--frames");
        args.extend(frames.iter().map(String::as_str));
        (cager(&args), out)
    };
    let (dense, dense_file) = fit("dense", &[]);
    let (compact, compact_file) = fit("compact", &[]);
    let (a, b) = (json(&dense), json(&compact));
    let (ra, rb) = (
        a["error"]["rms"].as_f64().unwrap(),
        b["error"]["rms"].as_f64().unwrap(),
    );
    assert!((ra - rb).abs() <= 1e-9 * ra, "rms {ra} vs {rb}");
    let (fa, fb) = (
        CagerFile::read(&dense_file).unwrap(),
        CagerFile::read(&compact_file).unwrap(),
    );
    assert_eq!(fa.cages.len(), 3);
    for k in 0..3 {
        for (p, q) in fa.cage_f64(k).iter().zip(fb.cage_f64(k)) {
            for c in 0..3 {
                // Stored as f32: equal to its rounding.
                assert!(
                    (p[c] - q[c]).abs() <= 1e-6 * p[c].abs().max(1.0),
                    "frame {k}"
                );
            }
        }
    }
    // Only a non-default factor is stored with the parameters.
    assert_eq!(fb.header.params["fit"]["factor"], "compact");
    let (handles, _) = fit("compact", &["--rows", "handles"]);
    fails_with(&handles, &["compact factor", "every row"]);
    let (bogus, _) = fit("sparse", &[]);
    fails_with(&bogus, &["sparse"]);
}
