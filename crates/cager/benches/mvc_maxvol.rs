//! MVC and maxvol at large cages, each beside its baseline in the same run.
//!
//! cargo bench -p cager --bench mvc_maxvol
//!
//! * MVC: ns per (point, face) on one thread, cager against a plain f64 face loop (the pseudocode
//!   of Ju, Schaefer, Warren 2005: arcsin angles, no edge sharing, no error control), crane frame
//!   0 against cages of about 250, 500, 1000 and 2000 vertices (the Nested Cages of the shared
//!   data, and `generate_cage` at 1000 and 2000 vertices, cached in the temp folder).
//! * maxvol: `select_handles` (square, δ = 0.01) against maxvolpy's `maxvol(Φ, tol = 1.01)` on
//!   the same Φ, crane (10k × ~500) and the elephant subdivided twice (44k × ~1000, cage from
//!   `generate_cage` on the elephant). The Python with maxvolpy is
//!   $CAGER_BENCH_MAXVOLPY (a venv's python with numpy < 2 and maxvolpy); without it the
//!   maxvolpy column says so.

mod common;

use cager::cage::{generate_cage, prepare_cage, CageOptions};
use cager::coords::mean_value_coordinates;
use cager::io::{read_mesh, write_npy, write_obj, FrameSource};
use cager::maxvol::{select_handles, MaxvolOptions};
use cager::{Point, TriMesh};
use common::best_of;
use faer::Mat;
use std::path::{Path, PathBuf};
use std::process::Command;

fn sub(a: Point, b: Point) -> Point {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn norm(a: Point) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// Mean value coordinates by the pseudocode of Ju, Schaefer, Warren 2005 (Figure 4), in plain
/// f64: the baseline a straightforward implementation gives. Row-major #P by #CV.
fn plain_mvc(cv: &[Point], cf: &[[usize; 3]], points: &[Point]) -> Vec<f64> {
    let m = cv.len();
    let eps = 1e-12;
    let mut phi = vec![0.0; points.len() * m];
    let mut u = vec![[0.0; 3]; m];
    let mut d = vec![0.0; m];
    for (x, row) in points.iter().zip(phi.chunks_mut(m)) {
        let mut on_vertex = None;
        for j in 0..m {
            let a = sub(cv[j], *x);
            d[j] = norm(a);
            if d[j] < eps {
                on_vertex = Some(j);
                break;
            }
            u[j] = [a[0] / d[j], a[1] / d[j], a[2] / d[j]];
        }
        if let Some(j) = on_vertex {
            row[j] = 1.0;
            continue;
        }
        let mut on_face = false;
        for t in cf {
            let l = [
                norm(sub(u[t[1]], u[t[2]])),
                norm(sub(u[t[2]], u[t[0]])),
                norm(sub(u[t[0]], u[t[1]])),
            ];
            let th = l.map(|li| 2.0 * (li / 2.0).min(1.0).asin());
            let h = (th[0] + th[1] + th[2]) / 2.0;
            if std::f64::consts::PI - h < eps {
                // On the face: barycentric weights sin(θ_i) d_{i-1} d_{i+1}.
                row.fill(0.0);
                for i in 0..3 {
                    row[t[i]] = th[i].sin() * d[t[(i + 2) % 3]] * d[t[(i + 1) % 3]];
                }
                on_face = true;
                break;
            }
            let c: [f64; 3] = std::array::from_fn(|i| {
                2.0 * h.sin() * (h - th[i]).sin() / (th[(i + 1) % 3].sin() * th[(i + 2) % 3].sin())
                    - 1.0
            });
            let (a, b, e) = (u[t[0]], u[t[1]], u[t[2]]);
            let det = a[0] * (b[1] * e[2] - b[2] * e[1]) - a[1] * (b[0] * e[2] - b[2] * e[0])
                + a[2] * (b[0] * e[1] - b[1] * e[0]);
            let s = c.map(|ci| det.signum() * (1.0 - ci * ci).max(0.0).sqrt());
            if s.iter().any(|si| si.abs() <= eps) {
                continue;
            }
            for i in 0..3 {
                let (i1, i2) = ((i + 1) % 3, (i + 2) % 3);
                row[t[i]] +=
                    (th[i] - c[i1] * th[i2] - c[i2] * th[i1]) / (d[t[i]] * th[i1].sin() * s[i2]);
            }
        }
        let total: f64 = row.iter().sum();
        if on_face || total != 0.0 {
            for v in row.iter_mut() {
                *v /= total;
            }
        }
    }
    phi
}

/// Midpoint subdivision (each triangle into four), for a denser point set on the same surface.
fn subdivide(mesh: &TriMesh) -> TriMesh {
    let mut vertices = mesh.vertices.clone();
    let mut mid = std::collections::HashMap::new();
    let mut split = |a: usize, b: usize, v: &mut Vec<Point>| {
        *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
            v.push(std::array::from_fn(|k| 0.5 * (v[a][k] + v[b][k])));
            v.len() - 1
        })
    };
    let mut faces = Vec::with_capacity(4 * mesh.faces.len());
    for &[a, b, c] in &mesh.faces {
        let ab = split(a, b, &mut vertices);
        let bc = split(b, c, &mut vertices);
        let ca = split(c, a, &mut vertices);
        faces.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
    }
    TriMesh { vertices, faces }
}

/// A cage of about `n` vertices around `mesh`, generated once and cached in the temp folder.
fn generated_cage(mesh: &TriMesh, tag: &str, n: usize) -> TriMesh {
    let path = std::env::temp_dir().join(format!("cager-bench-{tag}-cage-{n}.obj"));
    if let Ok(c) = read_mesh(&path) {
        return c;
    }
    let opts = CageOptions {
        vertices: n,
        ..CageOptions::default()
    };
    let (cage, _) = generate_cage(mesh, &opts).expect("cage generation");
    let mut buf = Vec::new();
    write_obj(&mut buf, &cage.vertices, &cage.faces).unwrap();
    cager::io::atomic_write_bytes(&path, &buf).unwrap();
    cage
}

fn maxvolpy(py: &Path, phi: &Mat<f64>, tol: f64, runs: usize) -> Option<(f64, f64, Vec<usize>)> {
    let (n, m) = phi.shape();
    let path = std::env::temp_dir().join(format!("cager-bench-phi-{n}x{m}.npy"));
    let rm: Vec<f64> = (0..n)
        .flat_map(|i| (0..m).map(move |j| phi[(i, j)]))
        .collect();
    write_npy(&path, n, m, &rm).ok()?;
    let script = r#"
import json, sys, time
import numpy as np
from maxvolpy.maxvol import maxvol
a = np.load(sys.argv[1]); tol = float(sys.argv[2])
best = None
for _ in range(int(sys.argv[3])):
    t = time.perf_counter(); piv, c = maxvol(a, tol=tol, max_iters=100 * a.shape[1]); dt = time.perf_counter() - t
    if best is None or dt < best[0]: best = (dt, float(np.abs(c).max()), [int(p) for p in piv])
print(json.dumps(best))
"#;
    let out = Command::new(py)
        .arg("-c")
        .arg(script)
        .arg(&path)
        .arg(tol.to_string())
        .arg(runs.to_string())
        .env("OMP_NUM_THREADS", "2")
        .env("OPENBLAS_NUM_THREADS", "2")
        .output()
        .ok()?;
    let _ = std::fs::remove_file(&path);
    if !out.status.success() {
        eprintln!("maxvolpy failed: {}", String::from_utf8_lossy(&out.stderr));
        return None;
    }
    let v: (f64, f64, Vec<usize>) = serde_json::from_slice(&out.stdout).ok()?;
    Some(v)
}

fn main() {
    let data = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data"));
    if !data.exists() {
        eprintln!("{} not found: nothing to measure", data.display());
        return;
    }
    // faer's parallelism as the CLI sets it.
    cager::fix_linear_algebra_parallelism();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let crane = FrameSource::open(&data.join("sequences/crane"))
        .unwrap()
        .read_frame(0)
        .unwrap();
    let load = |name: &str| {
        prepare_cage(read_mesh(&data.join("cages").join(name)).unwrap(), name)
            .unwrap()
            .0
    };
    let cages: Vec<(String, TriMesh)> = vec![
        (
            "Nested Cages 500 f".into(),
            load("crane_f0_nestedcage_500.obj"),
        ),
        (
            "Nested Cages 1000 f".into(),
            load("crane_f0_nestedcage_1000.obj"),
        ),
        (
            "generate_cage 1000".into(),
            generated_cage(&crane, "crane", 1000),
        ),
        (
            "generate_cage 2000".into(),
            generated_cage(&crane, "crane", 2000),
        ),
    ];
    // CAGER_BENCH_ONLY=mvc or =maxvol runs one of the two tables; =small leaves out the
    // elephant (about 15 minutes with maxvolpy).
    let only = std::env::var("CAGER_BENCH_ONLY").unwrap_or_default();
    let n = crane.vertices.len();
    println!("### MVC per (point, face), one thread, crane frame 0 ({n} points)\n");
    println!("| cage | #CV | #CF | cager ns | plain Ju 2005 loop ns | cager / plain | max \\|Φ_cager − Φ_plain\\| |");
    println!("|---|---|---|---|---|---|---|");
    let mut phi_500 = None;
    for (label, cage) in cages.iter().filter(|_| only != "maxvol") {
        let pf = (n * cage.faces.len()) as f64;
        // Interleaved, best of three each: on a shared machine the load changes from run to run.
        let (mut t_ours, mut t_plain) = (f64::INFINITY, f64::INFINITY);
        let (mut phi, mut plain) = (Mat::zeros(0, 0), Vec::new());
        for _ in 0..3 {
            let (t, p) = best_of(1, || {
                one.install(|| {
                    mean_value_coordinates(&cage.vertices, &cage.faces, &crane.vertices).unwrap()
                })
            });
            (t_ours, phi) = (t_ours.min(t), p);
            let (t, p) = best_of(1, || {
                plain_mvc(&cage.vertices, &cage.faces, &crane.vertices)
            });
            (t_plain, plain) = (t_plain.min(t), p);
        }
        let m = cage.vertices.len();
        let mut diff = 0.0f64;
        for i in 0..n {
            for j in 0..m {
                diff = diff.max((phi[(i, j)] - plain[i * m + j]).abs());
            }
        }
        println!(
            "| {label} | {m} | {} | {:.1} | {:.1} | {:.2} | {diff:.1e} |",
            cage.faces.len(),
            1e9 * t_ours / pf,
            1e9 * t_plain / pf,
            t_ours / t_plain
        );
        if m > 450 && m < 550 {
            phi_500 = Some(phi);
        }
    }

    if only == "mvc" {
        return;
    }
    let phi_500 = phi_500.unwrap_or_else(|| {
        let cage = &cages[1].1;
        mean_value_coordinates(&cage.vertices, &cage.faces, &crane.vertices).unwrap()
    });
    // The elephant (2775 vertices) subdivided twice: 44k points on the same surface.
    let phi_e = if only == "small" {
        Mat::zeros(0, 0)
    } else {
        let elephant = read_mesh(&data.join("meshes/elephant.off")).unwrap();
        let ecage = generated_cage(&elephant, "elephant", 1000);
        let dense = subdivide(&subdivide(&elephant));
        mean_value_coordinates(&ecage.vertices, &ecage.faces, &dense.vertices).unwrap()
    };
    let py = std::env::var_os("CAGER_BENCH_MAXVOLPY").map(PathBuf::from);
    let threads = rayon::current_num_threads();
    println!("\n### Square maxvol, δ = 0.01 (maxvolpy: tol = 1.01), {threads} threads\n");
    println!("| Φ | cager select_handles | swaps | bound | maxvolpy maxvol | bound | same handles, cager / maxvolpy |");
    println!("|---|---|---|---|---|---|---|");
    let opts = MaxvolOptions::default();
    let mut cases = vec![("crane", phi_500)];
    if only != "small" {
        cases.push(("elephant subdivided twice", phi_e));
    }
    for (label, phi) in cases {
        // One run of each at the large size (minutes for maxvolpy), the best of three below.
        let runs = if phi.nrows() * phi.ncols() > 20_000_000 {
            1
        } else {
            3
        };
        let (t, sel) = best_of(runs, || select_handles(phi.as_ref(), None, &opts).unwrap());
        let base = py
            .as_ref()
            .and_then(|p| maxvolpy(p, &phi, 1.0 + opts.delta, runs));
        let (bt, bb, same) = match &base {
            Some((bt, bb, piv)) => {
                let mut a = sel.rows.clone();
                let mut b = piv.clone();
                a.sort_unstable();
                b.sort_unstable();
                (
                    format!("{bt:.3} s"),
                    format!("{bb:.4}"),
                    format!("{}, {:.2}x", if a == b { "yes" } else { "no" }, t / bt),
                )
            }
            None => ("(no maxvolpy)".into(), "".into(), "".into()),
        };
        println!(
            "| {label} {} × {} | {t:.3} s | {} | {:.4} | {bt} | {bb} | {same} |",
            phi.nrows(),
            phi.ncols(),
            sel.iterations,
            sel.max_coefficient,
        );
    }
}
