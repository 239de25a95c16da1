//! The measurement behind the solver defaults: every shared cage of crane (and samba), each
//! method, each τ, over the whole sequence. Prints Markdown tables for BENCHMARKS.md.
//!
//! cargo run --release -p cager --example fit_study [-- DATA_DIR]

use cager::cage::prepare_cage;
use cager::coords::mean_value_coordinates;
use cager::fit::{condition_number, singular_values, CageFit, FitOptions, FitRows};
use cager::io::{list_frame_files, read_mesh};
use cager::laplacian::LaplacianKind;
use cager::mesh::bounding_box_diagonal;
use cager::pipeline::evaluate;
use cager::Point;
use rayon::prelude::*;
use std::path::{Path, PathBuf};

fn read_frames(dir: &Path) -> Vec<Vec<Point>> {
    let files = list_frame_files(dir).expect("frames");
    files
        .par_iter()
        .map(|f| read_mesh(f).expect("frame").vertices)
        .collect()
}

fn main() {
    let data = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data"))
        });
    let only: Option<String> = std::env::var("STUDY_ONLY").ok();
    let sets: Vec<(&str, Vec<&str>)> = vec![
        (
            "crane",
            vec![
                "crane_f0_nestedcage_500",
                "crane_f0_nestedcage_1000",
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
            ],
        ),
        ("samba", vec!["samba_f0_nestedcage_1000"]),
    ];
    println!("| sequence | cage | m | cond(Φ) | cond(Φ□) | method | τ | regularised | RMS % | max % | KG | jitter | extent |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (seq, cages) in sets {
        let frames = read_frames(&data.join("sequences").join(seq));
        let rest = &frames[0];
        let diag = bounding_box_diagonal(rest);
        for name in cages {
            if only
                .as_deref()
                .is_some_and(|o| !o.split(',').any(|p| name.contains(p)))
            {
                continue;
            }
            let path = data.join("cages").join(format!("{name}.obj"));
            let (cage, _) =
                prepare_cage(read_mesh(&path).expect("cage"), name).expect("valid cage");
            let m = cage.vertices.len();
            let phi = mean_value_coordinates(&cage.vertices, &cage.faces, rest).expect("Φ");
            let cond_phi = condition_number(&singular_values(phi.as_ref()).unwrap());
            let mut methods: Vec<(String, FitOptions)> = vec![
                (
                    "least squares".into(),
                    FitOptions {
                        tau: 0.0,
                        rows: FitRows::AllVertices,
                        ..FitOptions::default()
                    },
                ),
                (
                    "square maxvol".into(),
                    FitOptions {
                        tau: 0.0,
                        rows: FitRows::Handles,
                        ..FitOptions::default()
                    },
                ),
            ];
            let hard = FitOptions {
                prior_weight: None,
                temporal: 0.0,
                ..FitOptions::default()
            };
            for tau in [0.05, 0.1, 0.2] {
                methods.push((
                    "hard split, all rows".into(),
                    FitOptions {
                        tau,
                        ..hard.clone()
                    },
                ));
            }
            methods.push((
                "hard split, handles".into(),
                FitOptions {
                    rows: FitRows::Handles,
                    ..hard.clone()
                },
            ));
            methods.push((
                "hard split, rotated prior".into(),
                FitOptions {
                    rotation_iterations: 2,
                    ..hard.clone()
                },
            ));
            methods.push((
                "hard split, cotangent".into(),
                FitOptions {
                    laplacian: LaplacianKind::Cotangent,
                    ..hard.clone()
                },
            ));
            for tau in [0.1, 0.15, 0.2] {
                let soft = FitOptions {
                    tau,
                    prior_weight: Some(0.5),
                    temporal: 0.0,
                    ..FitOptions::default()
                };
                methods.push(("soft split w=0.5".into(), soft.clone()));
                methods.push((
                    "soft split w=0.5, temporal 1".into(),
                    FitOptions {
                        temporal: 1.0,
                        ..soft
                    },
                ));
            }
            // The plain global Laplacian penalty: every direction regularised, softly.
            for w in [0.01, 0.03] {
                methods.push((
                    format!("global Laplacian penalty w={w}"),
                    FitOptions {
                        tau: 1.0,
                        prior_weight: Some(w),
                        temporal: 0.0,
                        ..FitOptions::default()
                    },
                ));
            }
            methods.push(("**default**".into(), FitOptions::default()));
            for (label, opts) in methods {
                let fit = match CageFit::new(phi.as_ref(), &cage, &opts) {
                    Ok(f) => f,
                    Err(e) => {
                        println!(
                            "| {seq} | {name} | {m} | | | {label} | {} | error: {e} |",
                            opts.tau
                        );
                        continue;
                    }
                };
                let ev = evaluate(&fit, &phi, &frames, &cage.vertices, diag);
                println!(
                    "| {seq} | {name} | {m} | {:.3e} | {:.3e} | {label} | {} | {} | {:.3} | {:.3} | {:.3} | {:.2}x | {:.2}x |",
                    cond_phi,
                    condition_number(&fit.spectrum().sigma_handles),
                    opts.tau,
                    fit.regularised(),
                    ev.error.rms,
                    ev.error.max,
                    ev.error.kg,
                    ev.jitter_ratio,
                    ev.extent
                );
            }
        }
    }
}
