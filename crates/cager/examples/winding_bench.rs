//! Generalized winding numbers of a mesh's vertices in a cage: the brute-force sum over the
//! cage faces (`winding_number` per point, in parallel) against the hierarchical tree
//! (`winding_numbers`, tree build included), median of several runs.
//!
//! cargo run --release -p cager --example winding_bench -- MESH CAGE [RUNS] [both|tree|brute]
//!
//! Prints the sizes, the thread count, each run's time, the medians, and (both) the largest
//! difference between the two and the number of points each puts outside (w < ½).

use cager::cage::{winding_number, winding_numbers};
use cager::io::read_mesh;
use rayon::prelude::*;
use std::path::Path;
use std::time::Instant;

fn median(mut t: Vec<f64>) -> f64 {
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 2 {
        eprintln!("usage: winding_bench MESH CAGE [RUNS] [both|tree|brute]");
        std::process::exit(2);
    }
    let mesh = read_mesh(Path::new(&args[0])).expect("readable mesh");
    let cage = read_mesh(Path::new(&args[1])).expect("readable cage");
    let runs: usize = args
        .get(2)
        .map_or(3, |s| s.parse().expect("RUNS: a number"));
    let mode = args.get(3).map_or("both", String::as_str);
    let pts = &mesh.vertices;
    println!(
        "{} points, cage {} faces, {} threads, {runs} runs",
        pts.len(),
        cage.faces.len(),
        rayon::current_num_threads()
    );
    let mut results = Vec::new();
    for (name, on) in [("tree", mode != "brute"), ("brute", mode != "tree")] {
        if !on {
            continue;
        }
        let mut times = Vec::new();
        let mut w = Vec::new();
        for _ in 0..runs {
            let t = Instant::now();
            w = if name == "tree" {
                winding_numbers(&cage.vertices, &cage.faces, pts)
            } else {
                pts.par_iter()
                    .with_min_len(16)
                    .map(|&x| winding_number(&cage.vertices, &cage.faces, x))
                    .collect()
            };
            times.push(t.elapsed().as_secs_f64());
        }
        let outside = w.iter().filter(|&&w| w < 0.5).count();
        println!(
            "{name:5}: median {:.4} s  (runs {:?})  outside {outside}",
            median(times.clone()),
            times.iter().map(|t| format!("{t:.4}")).collect::<Vec<_>>()
        );
        results.push(w);
    }
    if let [a, b] = &results[..] {
        let worst = a
            .iter()
            .zip(b)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        println!("largest |tree - brute| {worst:e}");
    }
}
