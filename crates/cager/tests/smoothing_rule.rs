//! The estimated smoothing strength on real sequences: on loose shared crane cages its RMS error
//! and jitter stay within measured bounds of least squares', and a tight cage is fitted by plain
//! least squares (the smoother never touches it).

mod common;

use cager::coords::mean_value_coordinates;
use cager::fit::{CageFit, FitOptions};
use cager::io::FrameSource;
use cager::mesh::bounding_box_diagonal;
use cager::pipeline::{evaluate, Evaluation};
use cager::smooth::SmoothingRule;
use cager::{Point, TriMesh};
use common::{data, load};

/// The whole crane sequence and a shared cage: (cage, frames); `None` when the data is missing.
fn crane(cage: &str) -> Option<(TriMesh, Vec<Vec<Point>>)> {
    let (_, cage) = load(
        "sequences/crane/mesh_0000.obj.gz",
        &format!("cages/{cage}.obj"),
    )?;
    let src = FrameSource::open(&data("sequences/crane")?).unwrap();
    let frames = (0..src.len())
        .map(|k| src.read_frame(k).unwrap().vertices)
        .collect();
    Some((cage, frames))
}

/// Least squares' and the given options' evaluation of `cage` on `frames`.
fn against_ls(cage: &TriMesh, frames: &[Vec<Point>], o: &FitOptions) -> (Evaluation, Evaluation) {
    let phi = mean_value_coordinates(&cage.vertices, &cage.faces, &frames[0]).unwrap();
    let diag = bounding_box_diagonal(&frames[0]);
    let run = |o: &FitOptions| {
        let fit = CageFit::new(phi.as_ref(), cage, o).unwrap();
        evaluate(&fit, &phi, frames, &cage.vertices, diag)
    };
    let ls = FitOptions {
        tau: 0.0,
        temporal: 0.0,
        smoothing: 0.0,
        ..FitOptions::default()
    };
    (run(&ls), run(o))
}

/// The soft split with the estimated smoothing strength (S = 1) instead of the per-frame pull.
fn estimated() -> FitOptions {
    FitOptions {
        temporal: 0.0,
        smoothing: 1.0,
        smoothing_rule: SmoothingRule::Estimated,
        ..FitOptions::default()
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn the_estimated_rule_bounds_rms_and_jitter_on_loose_crane_cages() {
    // (cage, RMS / LS at most, jitter at most): measured 1.027 / 1.99x and 1.020 / 1.96x
    // (BENCHMARKS.md, "Regulariser on the evaluation corpus (90 cages)"), plus a margin.
    for (name, rms_max, jitter_max) in [
        ("crane_f0_loose_98", 1.04, 2.1),
        ("crane_f0_loose_raw_49", 1.03, 2.1),
    ] {
        let Some((cage, frames)) = crane(name) else {
            return;
        };
        let (ls, e) = against_ls(&cage, &frames, &estimated());
        let rms = e.error.rms / ls.error.rms;
        eprintln!(
            "{name}: RMS {rms:.4} x LS, jitter {:.3}x (LS {:.3}x), extent {:.3}x",
            e.jitter_ratio, ls.jitter_ratio, e.extent
        );
        assert!(rms <= rms_max, "{name}: RMS {rms} x least squares'");
        assert!(
            e.jitter_ratio <= jitter_max,
            "{name}: jitter {}",
            e.jitter_ratio
        );
        // Least squares itself jitters more there: the bound is the regulariser's doing.
        assert!(
            ls.jitter_ratio > jitter_max,
            "{name}: LS jitter {}",
            ls.jitter_ratio
        );
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn the_estimated_rule_leaves_a_tight_cage_at_least_squares() {
    let Some((cage, frames)) = crane("crane_f0_nestedcage_500") else {
        return;
    };
    let (ls, e) = against_ls(&cage, &frames, &estimated());
    let rel = (e.error.rms - ls.error.rms).abs() / ls.error.rms;
    assert!(rel <= 1e-9, "RMS {} against {}", e.error.rms, ls.error.rms);
    assert!(
        e.jitter_ratio <= 1.05 * ls.jitter_ratio,
        "jitter {} against {}",
        e.jitter_ratio,
        ls.jitter_ratio
    );
}
