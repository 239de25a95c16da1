//! Speed of the core, side by side with the numpy reference in the same run.
//!
//! cargo bench -p cager --bench core            (prints Markdown; numpy baseline when a Python
//! with numpy is found: $CAGER_BENCH_PYTHON, ./.venv-bench/bin/python, or python3)

mod common;

use cager::cage::prepare_cage;
use cager::coords::mean_value_coordinates;
use cager::fit::{CageFit, FitOptions, FitRows};
use cager::io::{read_mesh, FrameSource};
use cager::maxvol::{select_handles, MaxvolOptions};
use cager::pipeline::{fit_to_file, FitRun, SequenceOptions};
use common::best_of;
use std::path::{Path, PathBuf};
use std::process::Command;

fn python() -> Option<PathBuf> {
    let root = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    let candidates = [
        std::env::var_os("CAGER_BENCH_PYTHON").map(PathBuf::from),
        Some(root.join(".venv-bench/bin/python")),
        Some(PathBuf::from("python3")),
    ];
    candidates.into_iter().flatten().find(|p| {
        Command::new(p)
            .args(["-c", "import numpy, scipy"])
            .output()
            .is_ok_and(|o| o.status.success())
    })
}

fn numpy_baseline(data: &Path, seq: &str, cage: &Path) -> Option<serde_json::Value> {
    let py = python()?;
    let script = data.join("../bench/numpy_baseline.py");
    let out = Command::new(py)
        .arg(&script)
        .arg(data.join("sequences").join(seq))
        .arg(cage)
        .arg("--json")
        .env("OMP_NUM_THREADS", "2")
        .output()
        .ok()?;
    if !out.status.success() {
        eprintln!(
            "numpy baseline failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        return None;
    }
    serde_json::from_slice(&out.stdout).ok()
}

fn main() {
    // `cargo bench` passes --bench; nothing else is taken.
    let data = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data"));
    if !data.exists() {
        eprintln!("{} not found: nothing to measure", data.display());
        return;
    }
    let threads = rayon::current_num_threads();
    println!("## Core benchmark (cargo bench -p cager --bench core)\n");
    println!(
        "Machine: {} cores; rayon threads {threads}. Best of several runs; numpy baseline run in the same process, after ours.\n",
        std::thread::available_parallelism().map_or(0, |n| n.get())
    );
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let mut rows: Vec<(String, String, String)> = Vec::new();
    for (seq, cage_name) in [
        ("crane", "crane_f0_nestedcage_500"),
        ("samba", "samba_f0_nestedcage_1000"),
    ] {
        let frames_dir = data.join("sequences").join(seq);
        let cage_path = data.join("cages").join(format!("{cage_name}.obj"));
        let source = FrameSource::open(&frames_dir).unwrap();
        let rest = source.read_frame(0).unwrap();
        let (cage, _) = prepare_cage(read_mesh(&cage_path).unwrap(), cage_name).unwrap();
        let (n, faces, m) = (rest.vertices.len(), cage.faces.len(), cage.vertices.len());
        let pf = (n * faces) as f64;

        let (t_mvc1, _) = best_of(2, || {
            one.install(|| {
                mean_value_coordinates(&cage.vertices, &cage.faces, &rest.vertices).unwrap()
            })
        });
        let (t_mvc, phi) = best_of(3, || {
            mean_value_coordinates(&cage.vertices, &cage.faces, &rest.vertices).unwrap()
        });
        let (t_maxvol, _) = best_of(3, || {
            select_handles(phi.as_ref(), None, &MaxvolOptions::default()).unwrap()
        });
        let frame = source.read_frame(source.len() / 2).unwrap().vertices;
        let mut per_frame = Vec::new();
        for (label, rows_kind) in [
            ("handles (m × m)", FitRows::Handles),
            ("all rows, default", FitRows::AllVertices),
        ] {
            let fit = CageFit::new(
                phi.as_ref(),
                &cage,
                &FitOptions {
                    rows: rows_kind,
                    ..FitOptions::default()
                },
            )
            .unwrap();
            let reps = 200;
            let (t, _) = best_of(5, || {
                let mut c = fit.solve(&frame, None);
                for _ in 1..reps {
                    c = fit.solve(&frame, Some(&c));
                }
                c
            });
            per_frame.push((label, 1e6 * t / reps as f64));
        }
        let tmp = std::env::temp_dir().join(format!("cager-bench-{seq}.cager"));
        let (t_e2e, report) = best_of(3, || {
            fit_to_file(
                &source,
                cage.clone(),
                cage_name,
                &SequenceOptions::default(),
                &tmp,
                &FitRun::default(),
            )
            .unwrap()
            .report
        });
        let _ = std::fs::remove_file(&tmp);

        let base = numpy_baseline(&data, seq, &cage_path);
        let bt = |k: &str| base.as_ref().and_then(|b| b["times"][k].as_f64());
        let ratio = |ours: f64, theirs: Option<f64>| {
            theirs.map_or("(no numpy)".to_string(), |t| {
                format!("{:.3} s → **{:.0}x**", t, t / ours)
            })
        };
        let tag = format!("{seq} ({n} v) / {cage_name} ({m} v, {faces} f)");
        rows.push((
            format!("MVC Φ, {tag}"),
            format!(
                "{:.3} s: {:.1} ns per point-face on 1 thread, {:.1} ns × {threads} cores on {threads}",
                t_mvc,
                1e9 * t_mvc1 / pf,
                1e9 * t_mvc * threads as f64 / pf
            ),
            ratio(t_mvc, bt("mvc_s")),
        ));
        rows.push((
            format!("square maxvol (QR + swaps), {seq}"),
            format!("{t_maxvol:.3} s"),
            ratio(t_maxvol, bt("maxvol_s")),
        ));
        for (label, us) in per_frame {
            rows.push((
                format!("per-frame solve, {label}, {seq}"),
                format!("{us:.1} µs"),
                base.as_ref()
                    .and_then(|b| b["times"]["solve_all_frames_s"].as_f64())
                    .map_or("(no numpy)".into(), |t| {
                        let per = 1e6 * t / b_frames(&base);
                        format!(
                            "{per:.1} µs (einsum over handle rows) → **{:.1}x**",
                            per / us
                        )
                    }),
            ));
        }
        let numpy_total = base.as_ref().map(|b| {
            [
                "read_s",
                "mvc_s",
                "maxvol_s",
                "solve_all_frames_s",
                "reconstruct_s",
            ]
            .iter()
            .filter_map(|k| b["times"][*k].as_f64())
            .sum::<f64>()
        });
        rows.push((
            format!(
                "{seq} end to end: {} frames read, fitted, measured, written",
                report.frames
            ),
            format!(
                "{t_e2e:.2} s (read rest {:.2}, checks {:.2}, coordinates {:.2}, precompute {:.2}, frames {:.2})",
                report.times.read_rest,
                report.times.checks,
                report.times.coordinates,
                report.times.precompute,
                report.times.frames
            ),
            ratio(t_e2e, numpy_total),
        ));
        if let Some(b) = &base {
            rows.push((
                format!("accuracy check, {seq}"),
                format!(
                    "RMS {:.3} %, KG {:.3} (default fit)",
                    report.error.rms, report.error.kg
                ),
                format!(
                    "numpy maxvol RMS {:.3} % / least squares {:.3} %",
                    b["maxvol"]["rms_pct"].as_f64().unwrap_or(f64::NAN),
                    b["least_squares"]["rms_pct"].as_f64().unwrap_or(f64::NAN)
                ),
            ));
        }
    }
    println!("| measurement | cager | numpy reference (same run) → speed-up |");
    println!("|---|---|---|");
    for (a, b, c) in rows {
        println!("| {a} | {b} | {c} |");
    }
}

fn b_frames(base: &Option<serde_json::Value>) -> f64 {
    base.as_ref()
        .and_then(|b| b["frames"].as_f64())
        .unwrap_or(1.0)
}
