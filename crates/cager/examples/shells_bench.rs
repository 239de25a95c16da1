//! Nonlinear (edge-length and dihedral-angle) interpolation on the cage, mapped by Φ, against
//! the same code on the full mesh, for blends of 2 and 3 keys and an extrapolation.
//!
//! cargo run --release -p cager --example shells_bench -- FIT.cager [FIT2.cager ...]
//!
//! The mesh-space keys are the fit's reconstructions Φ·C_k, so the difference measured is the
//! method's (cage against mesh), not the fit's error. Prints a Markdown table.

use cager::container::CagerFile;
use cager::fit::apply_cage;
use cager::mesh::bounding_box_diagonal;
use cager::shells::ShellInterpolator;
use cager::Point;
use std::time::Instant;

fn rms_max(a: &[Point], b: &[Point], diag: f64) -> (f64, f64) {
    let d: Vec<f64> = a
        .iter()
        .zip(b)
        .map(|(p, q)| {
            ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
        })
        .collect();
    let rms = (d.iter().map(|x| x * x).sum::<f64>() / d.len() as f64).sqrt();
    let max = d.iter().fold(0.0f64, |a, &x| a.max(x));
    (100.0 * rms / diag, 100.0 * max / diag)
}

fn main() {
    let files: Vec<String> = std::env::args().skip(1).collect();
    if files.is_empty() {
        eprintln!("usage: shells_bench FIT.cager [...]");
        std::process::exit(2);
    }
    println!("| capture | keys | weights | setup cage / mesh | pose cage + Φ·C / mesh | ratio end to end | iterations cage / mesh | E end, cage / mesh | difference RMS / max (% diag) |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for path in files {
        let file = CagerFile::read(std::path::Path::new(&path)).expect("readable .cager");
        let h = &file.header;
        let t = Instant::now();
        let phi = h.rest_coordinates().expect("coordinates");
        let t_phi = t.elapsed().as_secs_f64();
        let diag = bounding_box_diagonal(&h.rest_mesh.vertices);
        let f = file.frame_count();
        let name = std::path::Path::new(&path)
            .file_stem()
            .unwrap()
            .to_string_lossy()
            .into_owned();
        let cases: Vec<(Vec<usize>, Vec<f64>)> = vec![
            (vec![f / 16, f * 11 / 16], vec![0.5, 0.5]),
            (vec![0, f / 4, f / 2], vec![0.2, 0.5, 0.3]),
            (vec![f / 16, f * 11 / 16], vec![-0.25, 1.25]),
        ];
        for (keys, weights) in cases {
            let cages: Vec<Vec<Point>> = keys.iter().map(|&k| file.cage_f64(k)).collect();
            let meshes: Vec<Vec<Point>> =
                cages.iter().map(|c| apply_cage(phi.as_ref(), c)).collect();
            let crefs: Vec<&[Point]> = cages.iter().map(Vec::as_slice).collect();
            let mrefs: Vec<&[Point]> = meshes.iter().map(Vec::as_slice).collect();

            let t = Instant::now();
            let sc =
                ShellInterpolator::new(&h.rest_cage.vertices, &h.rest_cage.faces, &crefs).unwrap();
            let setup_c = t.elapsed().as_secs_f64();
            let t = Instant::now();
            let pc = sc.pose(&weights).unwrap();
            let mapped = apply_cage(phi.as_ref(), &pc.positions);
            let pose_c = t.elapsed().as_secs_f64();

            let t = Instant::now();
            let sm =
                ShellInterpolator::new(&h.rest_mesh.vertices, &h.rest_mesh.faces, &mrefs).unwrap();
            let setup_m = t.elapsed().as_secs_f64();
            let t = Instant::now();
            let pm = sm.pose(&weights).unwrap();
            let pose_m = t.elapsed().as_secs_f64();

            let (rms, max) = rms_max(&mapped, &pm.positions, diag);
            println!(
                "| {name} ({} v, cage {} v) | {keys:?} | {weights:?} | {:.1} ms / {:.0} ms | {:.1} ms / {:.0} ms | **{:.0}x** ({:.0}x with setup) | {} / {} | {:.3} / {:.3} | {rms:.3} / {max:.3} |",
                h.rest_mesh.vertices.len(),
                h.rest_cage.vertices.len(),
                1e3 * setup_c,
                1e3 * setup_m,
                1e3 * pose_c,
                1e3 * pose_m,
                pose_m / pose_c,
                (setup_m + pose_m) / (setup_c + pose_c),
                pc.iterations,
                pm.iterations,
                pc.energy[1],
                pm.energy[1],
            );
        }
        eprintln!("{name}: Φ {t_phi:.2} s (once per file, not in the ratios)");
    }
}
