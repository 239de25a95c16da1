//! The regulariser on the evaluation corpus (built by scripts/fit_corpus.sh): per cage, least
//! squares, the per-frame soft split and each variant asked for, with RMS, jitter, extent and
//! KG over the whole sequence; then the worst case of each column and how many cages meet the
//! goal (jitter ≤ 2x, RMS ≤ 1.03 × least squares', extent ≤ 1.3x, KG ≤ least squares' + 3 %).
//! Prints Markdown for BENCHMARKS.md.
//!
//! CARGO_PROFILE_DEV_OPT_LEVEL=3 cargo run -p cager --example fit_eval [-- CORPUS_DIR]
//!
//! FIT_VARIANTS="tau,w,temporal,smoothing[,fixed|estimated];..." lists the variants (default:
//! the default options); EVAL_ONLY=a,b keeps the cages whose name contains a or b.

use cager::cage::prepare_cage;
use cager::coords::mean_value_coordinates;
use cager::fit::{CageFit, FitOptions};
use cager::io::{read_mesh, FrameSource};
use cager::mesh::bounding_box_diagonal;
use cager::pipeline::{evaluate, Evaluation};
use cager::smooth::SmoothingRule;
use cager::Point;
use rayon::prelude::*;
use std::path::PathBuf;

/// The goal on loose cages.
const JITTER_MAX: f64 = 2.0;
const RMS_MAX_OVER_LS: f64 = 1.03;
const EXTENT_MAX: f64 = 1.3;
const KG_MAX_OVER_LS: f64 = 1.03;

fn variant(spec: &str) -> (String, FitOptions) {
    let mut fields: Vec<&str> = spec.split(',').map(str::trim).collect();
    // A trailing "estimated" or "fixed" names the smoothing rule (default: fixed).
    let rule: SmoothingRule = match fields.last().and_then(|f| f.parse().ok()) {
        Some(r) => {
            fields.pop();
            r
        }
        None => SmoothingRule::Fixed,
    };
    let v: Vec<f64> = fields
        .iter()
        .map(|x| x.parse().expect("FIT_VARIANTS: numbers"))
        .collect();
    assert_eq!(v.len(), 4, "FIT_VARIANTS: tau,w,temporal,smoothing[,rule]");
    (
        format!("τ {} w {} pull {} smooth {} {rule}", v[0], v[1], v[2], v[3]),
        FitOptions {
            tau: v[0],
            prior_weight: Some(v[1]),
            temporal: v[2],
            smoothing: v[3],
            smoothing_rule: rule,
            ..FitOptions::default()
        },
    )
}

struct Row {
    name: String,
    m: usize,
    regularised: usize,
    ls: Evaluation,
    old: Evaluation,
    new: Vec<Evaluation>,
}

fn meets(e: &Evaluation, ls: &Evaluation) -> bool {
    e.jitter_ratio <= JITTER_MAX
        && e.error.rms <= RMS_MAX_OVER_LS * ls.error.rms
        && e.extent <= EXTENT_MAX
        && e.error.kg <= KG_MAX_OVER_LS * ls.error.kg
}

fn cell(e: &Evaluation) -> String {
    format!(
        "{:.3} / {:.2}x / {:.2}x / {:.3}",
        e.error.rms, e.jitter_ratio, e.extent, e.error.kg
    )
}

/// One cage's row: least squares, the per-frame soft split and each variant on `frames`.
fn evaluate_cage(
    name: &str,
    cage_path: &std::path::Path,
    frames: &[Vec<Point>],
    ls: &FitOptions,
    old: &FitOptions,
    variants: &[(String, FitOptions)],
) -> cager::Result<Row> {
    let rest = &frames[0];
    let diag = bounding_box_diagonal(rest);
    let (cage, _) = prepare_cage(read_mesh(cage_path)?, name)?;
    let phi = mean_value_coordinates(&cage.vertices, &cage.faces, rest)?;
    let run = |o: &FitOptions| -> cager::Result<(Evaluation, usize)> {
        let fit = CageFit::new(phi.as_ref(), &cage, o)?;
        Ok((
            evaluate(&fit, &phi, frames, &cage.vertices, diag),
            fit.regularised(),
        ))
    };
    let (ls_e, _) = run(ls)?;
    let (old_e, regularised) = run(old)?;
    let new = variants
        .iter()
        .map(|(_, o)| run(o).map(|r| r.0))
        .collect::<cager::Result<Vec<_>>>()?;
    Ok(Row {
        name: name.into(),
        m: cage.vertices.len(),
        regularised,
        ls: ls_e,
        old: old_e,
        new,
    })
}

fn main() {
    let corpus = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../corpus")));
    let only: Option<String> = std::env::var("EVAL_ONLY").ok();
    let variants: Vec<(String, FitOptions)> = match std::env::var("FIT_VARIANTS") {
        Ok(v) => v.split(';').map(variant).collect(),
        Err(_) => vec![("default".into(), FitOptions::default())],
    };
    let old = FitOptions {
        smoothing: 0.0,
        temporal: 1.0,
        tau: 0.1,
        prior_weight: Some(0.5),
        ..FitOptions::default()
    };
    let ls = FitOptions {
        tau: 0.0,
        ..old.clone()
    };
    let manifest = std::fs::read_to_string(corpus.join("corpus.tsv")).expect("corpus.tsv");
    let mut entries: Vec<(String, PathBuf, PathBuf)> = Vec::new();
    let mut refused: Vec<String> = Vec::new();
    for line in manifest.lines() {
        let f: Vec<&str> = line.split('\t').collect();
        if f.len() < 4 {
            continue;
        }
        if f[3].starts_with("failed") {
            refused.push(format!("{} ({})", f[0], f[3]));
            continue;
        }
        if only
            .as_deref()
            .is_some_and(|o| !o.split(',').any(|p| f[0].contains(p)))
        {
            continue;
        }
        entries.push((f[0].into(), f[1].into(), f[2].into()));
    }
    // One sequence in memory at a time.
    entries.sort_by(|a, b| a.1.cmp(&b.1));
    let mut rows: Vec<Row> = Vec::new();
    let mut loaded: Option<(PathBuf, Vec<Vec<Point>>)> = None;
    for (name, seq, cage_path) in &entries {
        if loaded.as_ref().is_none_or(|(p, _)| p != seq) {
            let frames = FrameSource::open(seq).and_then(|src| {
                (0..src.len())
                    .into_par_iter()
                    .map(|k| src.read_frame(k).map(|f| f.vertices))
                    .collect::<cager::Result<Vec<Vec<Point>>>>()
            });
            match frames {
                Ok(f) => loaded = Some((seq.clone(), f)),
                Err(e) => {
                    refused.push(format!("{name} (sequence: {e})"));
                    loaded = None;
                    continue;
                }
            }
        }
        let frames = &loaded.as_ref().expect("loaded").1;
        match evaluate_cage(name, cage_path, frames, &ls, &old, &variants) {
            Ok(row) => {
                eprintln!("{name} done");
                rows.push(row);
            }
            Err(e) => {
                eprintln!("{name}: {e}");
                refused.push(format!("{name} (fit_eval: {e})"));
            }
        }
    }
    for (vi, (label, _)) in variants.iter().enumerate() {
        println!("\n### {label}\n");
        println!("Each cell: RMS % / jitter / extent / KG.\n");
        println!(
            "| cage | m | regularised | least squares | per-frame soft split | {label} | goal |"
        );
        println!("|---|---|---|---|---|---|---|");
        for r in &rows {
            let e = &r.new[vi];
            println!(
                "| {} | {} | {} | {} | {} | **{}** | {} |",
                r.name,
                r.m,
                r.regularised,
                cell(&r.ls),
                cell(&r.old),
                cell(e),
                if meets(e, &r.ls) {
                    "met"
                } else {
                    "**not met**"
                }
            );
        }
    }
    println!("\n### Worst case per column\n");
    println!(
        "| method | RMS / LS | jitter | extent | KG / LS | cages meeting the goal \
         | each bar: jitter / RMS / extent / KG |"
    );
    println!("|---|---|---|---|---|---|---|");
    let worst = |label: &str, get: &dyn Fn(&Row) -> &Evaluation| {
        let f =
            |q: &dyn Fn(&Row) -> f64| {
                rows.iter().map(|r| (q(r), r.name.as_str())).fold(
                    (f64::NEG_INFINITY, ""),
                    |a, b| if b.0 > a.0 { b } else { a },
                )
            };
        let rms = f(&|r| get(r).error.rms / r.ls.error.rms);
        let jit = f(&|r| get(r).jitter_ratio);
        let ext = f(&|r| get(r).extent);
        let kg = f(&|r| get(r).error.kg / r.ls.error.kg);
        let ok = rows.iter().filter(|r| meets(get(r), &r.ls)).count();
        let count = |bar: &dyn Fn(&Evaluation, &Evaluation) -> bool| {
            rows.iter().filter(|r| bar(get(r), &r.ls)).count()
        };
        let bars = [
            count(&|e, _| e.jitter_ratio <= JITTER_MAX),
            count(&|e, ls| e.error.rms <= RMS_MAX_OVER_LS * ls.error.rms),
            count(&|e, _| e.extent <= EXTENT_MAX),
            count(&|e, ls| e.error.kg <= KG_MAX_OVER_LS * ls.error.kg),
        ];
        println!(
            "| {label} | {:.3} ({}) | {:.2}x ({}) | {:.2}x ({}) | {:.3} ({}) | {ok} of {} | {} |",
            rms.0,
            rms.1,
            jit.0,
            jit.1,
            ext.0,
            ext.1,
            kg.0,
            kg.1,
            rows.len(),
            bars.map(|b| b.to_string()).join(" / ")
        );
    };
    worst("least squares", &|r| &r.ls);
    worst("per-frame soft split", &|r| &r.old);
    for (vi, (label, _)) in variants.iter().enumerate() {
        worst(label, &|r| &r.new[vi]);
    }
    if !refused.is_empty() {
        println!(
            "\nNot evaluated (refused by the generator, or fit_eval failed): {}",
            refused.join("; ")
        );
    }
}
