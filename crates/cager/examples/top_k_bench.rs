//! Top-K Φ and f32 Φ against the dense f64 Φ on a fitted `.cager` file: over every stored
//! frame, the gap between Φ_K C_k and Φ C_k (max and RMS, % of the rest mesh's diagonal), the
//! a-priori bound ([`TopK::bound`]), bytes, build time and time per frame.
//!
//! cargo run --release -p cager --example top_k_bench -- FILE.cager [K ...] [--no-dense]
//!
//! `--no-dense` builds the top-K Φ only (for peak memory under `/usr/bin/time -v`).

use cager::container::CagerFile;
use cager::coords::{Coordinates, MeanValueCage, TopK, Weights};
use cager::mesh::bounding_box_diagonal;
use cager::pipeline::CageProduct;
use cager::Point;
use std::path::Path;
use std::time::Instant;

fn gap(a: &[Point], b: &[Point], max: &mut f64, sq: &mut f64) {
    for (x, y) in a.iter().zip(b) {
        let d2 = (0..3).map(|c| (x[c] - y[c]).powi(2)).sum::<f64>();
        *max = max.max(d2.sqrt());
        *sq += d2;
    }
}

fn main() -> cager::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        eprintln!("usage: top_k_bench FILE.cager [K ...] [--no-dense]");
        std::process::exit(2);
    };
    let no_dense = args.iter().any(|a| a == "--no-dense");
    let ks: Vec<usize> = args[1..]
        .iter()
        .filter_map(|a| a.parse().ok())
        .collect::<Vec<_>>();
    let ks = if ks.is_empty() {
        vec![4, 8, 16, 32, 64]
    } else {
        ks
    };
    cager::fix_linear_algebra_parallelism();
    let f = CagerFile::read(Path::new(path))?;
    let h = &f.header;
    let (n, m, frames) = (
        h.rest_mesh.vertices.len(),
        h.rest_cage.vertices.len(),
        f.cages.len(),
    );
    let diag = bounding_box_diagonal(&h.rest_mesh.vertices);
    let pct = |x: f64| 100.0 * x / diag;
    let cages: Vec<Vec<Point>> = (0..frames).map(|k| f.cage_f64(k)).collect();
    println!("{path}: n = {n}, m = {m}, {frames} frames");

    let t = Instant::now();
    let dense = if no_dense {
        None
    } else {
        Some(h.rest_coordinates()?)
    };
    if let Some(phi) = &dense {
        let build = t.elapsed().as_secs_f64();
        let t = Instant::now();
        for c in &cages {
            std::hint::black_box(phi.reconstruct(std::slice::from_ref(c))?);
        }
        let per = t.elapsed().as_secs_f64() / frames as f64;
        println!(
            "dense f64: {:.1} MB, built in {build:.2} s, {:.2} ms per frame",
            (n * m * 8) as f64 / 1e6,
            1e3 * per
        );
        // Φ rounded to f32, the product in f64.
        let phi32 = faer::Mat::<f64>::from_fn(n, m, |i, j| phi[(i, j)] as f32 as f64);
        let (mut max, mut sq) = (0.0, 0.0);
        for c in &cages {
            let a = phi.reconstruct(std::slice::from_ref(c))?;
            let b = phi32.reconstruct(std::slice::from_ref(c))?;
            gap(&a[0], &b[0], &mut max, &mut sq);
        }
        println!(
            "f32 Φ: {:.1} MB, gap max {:.3e} %, RMS {:.3e} % of the diagonal",
            (n * m * 4) as f64 / 1e6,
            pct(max),
            pct((sq / (n * frames) as f64).sqrt())
        );
    }

    println!(
        "| weights | K | build s | ms per frame | MB | gap max % | gap RMS % | bound max % | bound / gap |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    let mvc = match h.coords()? {
        Coordinates::MeanValue => Some(MeanValueCage::new(
            &h.rest_cage.vertices,
            &h.rest_cage.faces,
        )?),
        _ => None,
    };
    let even: Vec<Vec<Point>> = cages.iter().step_by(2).cloned().collect();
    let odd: Vec<Vec<Point>> = cages.iter().skip(1).step_by(2).cloned().collect();
    let variants: [(&str, Weights<'_>, &[Vec<Point>]); 3] = [
        ("moments", Weights::Moments, &cages),
        ("fitted, all frames", Weights::Fitted(&cages), &cages),
        ("fitted on even, odd shown", Weights::Fitted(&even), &odd),
    ];
    for &k in &ks {
        for (label, weights, shown_cages) in variants.iter() {
            let t = Instant::now();
            let (rc, pts) = (&h.rest_cage.vertices, &h.rest_mesh.vertices);
            let top = match (&mvc, &dense) {
                (Some(c), _) => TopK::mean_value(c, rc, pts, k, *weights)?,
                (None, Some(phi)) => TopK::from_dense(phi.as_ref(), rc, pts, k, *weights)?,
                (None, None) => h
                    .rest_coordinates()
                    .and_then(|phi| TopK::from_dense(phi.as_ref(), rc, pts, k, *weights))?,
            };
            let build = t.elapsed().as_secs_f64();
            let t = Instant::now();
            for c in shown_cages.iter() {
                std::hint::black_box(top.apply(c)?);
            }
            let per = t.elapsed().as_secs_f64() / shown_cages.len() as f64;
            let bound = shown_cages
                .iter()
                .map(|c| top.bound(c))
                .try_fold(0.0f64, |a, b| b.map(|b| a.max(b)))?;
            let (mut max, mut sq) = (0.0, 0.0);
            if let Some(phi) = &dense {
                for c in shown_cages.iter() {
                    let a = phi.reconstruct(std::slice::from_ref(c))?;
                    gap(&a[0], &top.apply(c)?, &mut max, &mut sq);
                }
            }
            let shown = |x: f64| {
                if dense.is_some() {
                    format!("{:.2e}", pct(x))
                } else {
                    "-".into()
                }
            };
            println!(
                "| {label} | {} | {build:.2} | {:.2} | {:.1} | {} | {} | {:.2e} | {} |",
                top.k(),
                1e3 * per,
                top.bytes() as f64 / 1e6,
                shown(max),
                shown((sq / (n * shown_cages.len()) as f64).sqrt()),
                pct(bound),
                if dense.is_some() && max > 0.0 {
                    format!("{:.1}", bound / max)
                } else {
                    "-".into()
                }
            );
        }
    }
    Ok(())
}
