//! The quality bars of the default fit on the real captures, over every frame.

mod common;

use cager::cage::prepare_cage;
use cager::coords::mean_value_coordinates;
use cager::fit::{CageFit, FitOptions, FitRows};
use cager::io::list_frame_files;
use cager::mesh::bounding_box_diagonal;
use cager::pipeline::{evaluate, Evaluation};
use cager::Point;
use rayon::prelude::*;

fn frames(seq: &str) -> Option<Vec<Vec<Point>>> {
    let files = list_frame_files(&common::data_dir()?.join("sequences").join(seq)).unwrap();
    Some(files.par_iter().map(|f| common::read(f).vertices).collect())
}

struct Fitted {
    default: Evaluation,
    least_squares: Evaluation,
    maxvol: Evaluation,
}

fn fit_all(frames: &[Vec<Point>], cage: &str) -> Fitted {
    let path = common::required_data(&format!("cages/{cage}.obj"));
    let (cage, _) = prepare_cage(common::read(&path), cage).unwrap();
    let phi = mean_value_coordinates(&cage.vertices, &cage.faces, &frames[0]).unwrap();
    let diag = bounding_box_diagonal(&frames[0]);
    let run = |opts: FitOptions| {
        let fit = CageFit::new(phi.as_ref(), &cage, &opts).unwrap();
        evaluate(&fit, &phi, frames, &cage.vertices, diag)
    };
    Fitted {
        default: run(FitOptions::default()),
        least_squares: run(FitOptions {
            tau: 0.0,
            rows: FitRows::AllVertices,
            prior_weight: None,
            temporal: 0.0,
            ..FitOptions::default()
        }),
        maxvol: run(FitOptions {
            tau: 0.0,
            rows: FitRows::Handles,
            prior_weight: None,
            temporal: 0.0,
            ..FitOptions::default()
        }),
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn tight_cages_meet_the_reference_accuracy() {
    let Some(crane) = frames("crane") else { return };
    assert_eq!(crane.len(), 175);
    let f = fit_all(&crane, "crane_f0_nestedcage_500");
    let d = &f.default;
    eprintln!("crane/nestedcage_500 default: {d:?}");
    assert!(d.error.rms <= 0.28, "crane RMS {}", d.error.rms);
    assert!(d.error.kg <= 1.15, "crane KG {}", d.error.kg);
    assert!(d.jitter_ratio <= 1.05, "crane jitter {}", d.jitter_ratio);
    // At least as accurate as square maxvol.
    assert!(d.error.rms <= f.maxvol.error.rms + 1e-9);
    drop(crane);

    let Some(samba) = frames("samba") else { return };
    let f = fit_all(&samba, "samba_f0_nestedcage_1000");
    let d = &f.default;
    eprintln!("samba/nestedcage_1000 default: {d:?}");
    assert!(d.error.rms <= 0.21, "samba RMS {}", d.error.rms);
    assert!(d.error.kg <= 0.83, "samba KG {}", d.error.kg);
    assert!(d.error.rms <= f.maxvol.error.rms + 1e-9);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn loose_cages_are_stable_at_maxvol_accuracy() {
    let Some(crane) = frames("crane") else { return };
    let cages = [
        "crane_f0_semiloose_47",
        "crane_f0_semiloose_177",
        "crane_f0_loose_44",
        "crane_f0_loose_98",
        "crane_f0_loose_177",
        "crane_f0_looser_54",
        "crane_f0_looser_108",
        "crane_f0_looser_189",
        "crane_f0_loose_raw_49",
        "crane_f0_loose_raw_99",
        "crane_f0_loose_raw_175",
    ];
    let mut failures = Vec::new();
    for cage in cages {
        let f = fit_all(&crane, cage);
        let (d, ls, mv) = (&f.default, &f.least_squares, &f.maxvol);
        let jitter_bar = f64::max(3.0, ls.jitter_ratio / 4.0);
        let rms_bar = 1.05 * mv.error.rms;
        eprintln!(
            "{cage}: default RMS {:.3} (bar {rms_bar:.3}) jitter {:.2}x (bar {jitter_bar:.2}x) extent {:.2}x (bar 1.5x); LS {:.3}/{:.2}x/{:.2}x; maxvol {:.3}/{:.2}x/{:.2}x",
            d.error.rms, d.jitter_ratio, d.extent, ls.error.rms, ls.jitter_ratio, ls.extent,
            mv.error.rms, mv.jitter_ratio, mv.extent
        );
        if d.jitter_ratio > jitter_bar || d.extent > 1.5 || d.error.rms > rms_bar {
            failures.push(cage);
        }
    }
    assert!(failures.is_empty(), "bars missed on {failures:?}");
}
