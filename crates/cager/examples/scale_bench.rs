//! Where the fit's precompute goes at one size, dense factor against compact, in one run: Φ,
//! one thin SVD of Φ, square maxvol on Φ (the fit's handles) and, for comparison, on the SVD's
//! U (a start of hundreds of swaps), the whole dense precompute, the whole compact
//! precompute, and the cages both give on a few frames (RMS and max difference, % of the rest
//! cage's diagonal). Peak memory: run under `/usr/bin/time -v` with one factor only.
//!
//! cargo run --release -p cager --example scale_bench -- REST_MESH CAGE [FRAMES.pc2 | FRAMES_DIR] [dense|compact|both]

use cager::cage::prepare_cage;
use cager::fit::{CageFit, FitFactor, FitOptions};
use cager::io::{read_mesh, FrameSource, PointCache};
use cager::maxvol::{square_maxvol, MaxvolOptions};
use cager::mesh::bounding_box_diagonal;
use cager::Point;
use std::path::Path;
use std::time::Instant;

fn secs(t: Instant) -> f64 {
    t.elapsed().as_secs_f64()
}

fn main() -> cager::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 2 {
        eprintln!(
            "usage: scale_bench REST_MESH CAGE [FRAMES.pc2 | FRAMES_DIR] [dense|compact|both]"
        );
        std::process::exit(2);
    }
    cager::fix_linear_algebra_parallelism();
    let mesh = read_mesh(Path::new(&args[0]))?;
    let (cage, _) = prepare_cage(read_mesh(Path::new(&args[1]))?, &args[1])?;
    // FRAMES: a point cache on REST_MESH's faces, or a folder of meshes; the first 20 frames.
    let source =
        match args.get(2).map(Path::new) {
            Some(p) if p.is_dir() => Some(FrameSource::open(p)?),
            Some(p) if p.to_string_lossy().ends_with(".pc2") => Some(
                FrameSource::from_point_cache(PointCache::open(p)?, &mesh, Path::new(&args[0]))?,
            ),
            _ => None,
        };
    let frames: Vec<Vec<Point>> = match source {
        Some(src) => (0..src.len().min(20))
            .map(|k| src.read_frame(k).map(|m| m.vertices))
            .collect::<cager::Result<_>>()?,
        None => vec![mesh.vertices.clone()],
    };
    let which = args
        .last()
        .map(String::as_str)
        .filter(|a| ["dense", "compact", "both"].contains(a))
        .unwrap_or("both");
    let (n, m) = (mesh.vertices.len(), cage.vertices.len());
    let t = Instant::now();
    let phi = cager::coords::mean_value_coordinates(&cage.vertices, &cage.faces, &mesh.vertices)?;
    let t_phi = secs(t);
    let mut row = serde_json::json!({"n": n, "m": m, "phi_s": t_phi});
    if which == "both" {
        let t = Instant::now();
        let svd = phi
            .thin_svd()
            .map_err(|e| cager::Error::Numerical(format!("{e:?}")))?;
        row["thin_svd_s"] = t_json(t);
        let t = Instant::now();
        let sel = square_maxvol(
            svd.U(),
            &MaxvolOptions {
                delta: 0.01,
                ..MaxvolOptions::default()
            },
        )?;
        row["maxvol_on_u_s"] = t_json(t);
        row["maxvol_on_u_swaps"] = serde_json::json!(sel.iterations);
        let t = Instant::now();
        let sel = square_maxvol(
            phi.as_ref(),
            &MaxvolOptions {
                delta: 0.01,
                ..MaxvolOptions::default()
            },
        )?;
        row["maxvol_on_phi_s"] = t_json(t);
        row["maxvol_on_phi_swaps"] = serde_json::json!(sel.iterations);
    }
    let diag = bounding_box_diagonal(&cage.vertices);
    let mut cages = Vec::new();
    for (name, factor) in [("dense", FitFactor::Dense), ("compact", FitFactor::Compact)] {
        if which != "both" && which != name {
            continue;
        }
        let options = FitOptions {
            factor,
            ..FitOptions::default()
        };
        let t = Instant::now();
        let fit = CageFit::new(phi.as_ref(), &cage, &options)?;
        row[format!("precompute_{name}_s")] = t_json(t);
        let t = Instant::now();
        let refs: Vec<&[Point]> = frames.iter().map(Vec::as_slice).collect();
        cages.push(fit.solve_block(&refs, None));
        row[format!("solve_{name}_s_per_frame")] = serde_json::json!(secs(t) / frames.len() as f64);
    }
    if let [a, b] = cages.as_slice() {
        let (mut sum, mut max, mut count) = (0.0f64, 0.0f64, 0usize);
        for (ca, cb) in a.iter().zip(b) {
            for (p, q) in ca.iter().zip(cb) {
                let d2: f64 = (0..3).map(|c| (p[c] - q[c]).powi(2)).sum();
                sum += d2;
                max = max.max(d2.sqrt());
                count += 1;
            }
        }
        row["cage_diff_rms_pct"] = serde_json::json!(100.0 * (sum / count as f64).sqrt() / diag);
        row["cage_diff_max_pct"] = serde_json::json!(100.0 * max / diag);
    }
    println!("{row}");
    Ok(())
}

fn t_json(t: Instant) -> serde_json::Value {
    serde_json::json!(secs(t))
}
