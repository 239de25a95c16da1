//! Each GPU kernel against cager's CPU result, on whatever adapter exists (lavapipe in CI):
//! MVC Φ, the products Φ · C, maxvol's swap loop. Tolerances are f32's: Φ within 1e-5 of the
//! f64 MVC on 99 % of the crane's rows and 5e-4 on all (1e-5 everywhere on an octahedron),
//! products within f32 rounding of their sums, maxvol the same rows or the same volume to f32
//! rounding with a dominant submatrix checked in f64.

#[path = "../../cager/tests/common/mod.rs"]
mod common;

use cager::coords::mean_value_coordinates;
use cager::maxvol::{square_maxvol_from, volume_log, MaxvolOptions};
use cager::mesh::bounding_box_diagonal;
use cager::{Point, TriMesh};
use cager_gpu::Gpu;
use common::{data, octahedron, read, Rng};
use faer::linalg::solvers::DenseSolveCore;
use faer::{Mat, MatRef};

/// The GPU, or `None` with `skipping: no GPU adapter` on stderr; with CI set a missing adapter
/// fails (CI installs Mesa's lavapipe).
fn gpu() -> Option<Gpu> {
    match Gpu::new() {
        Ok(g) => {
            eprintln!("adapter: {}", g.name());
            Some(g)
        }
        Err(e) if std::env::var_os("CI").is_some() => panic!("CI is set but {e}"),
        Err(e) => {
            eprintln!("skipping: no GPU adapter ({e})");
            None
        }
    }
}

/// Crane frame 0 and its 500-face cage.
fn crane() -> Option<(TriMesh, TriMesh)> {
    let mesh = read(&data("sequences/crane/mesh_0000.obj.gz")?);
    let cage = read(&data("cages/crane_f0_nestedcage_500.obj")?);
    Some((mesh, cage))
}

fn max_abs_diff(a: MatRef<f64>, b: MatRef<f64>) -> f64 {
    assert_eq!(a.shape(), b.shape());
    let mut d: f64 = 0.0;
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            d = d.max((a[(i, j)] - b[(i, j)]).abs());
        }
    }
    d
}

/// Seeded uniform values in [-1, 1).
fn uniform(rng: &mut Rng) -> f64 {
    2.0 * rng.next() - 1.0
}

#[test]
fn mvc_matches_the_cpu_on_the_crane() {
    let Some(gpu) = gpu() else { return };
    let Some((mesh, cage)) = crane() else { return };
    let cpu = mean_value_coordinates(&cage.vertices, &cage.faces, &mesh.vertices).unwrap();
    let g = gpu
        .mean_value_coordinates(&cage.vertices, &cage.faces, &mesh.vertices)
        .unwrap();
    let d = max_abs_diff(cpu.as_ref(), g.as_ref());
    // Rows whose largest difference exceeds 1e-5: points near the tight cage, where faces seen
    // nearly edge-on lose ~ε32/sine in f32 (the CPU recomputes those in double-double).
    let loose = (0..g.nrows())
        .filter(|&i| (0..g.ncols()).any(|j| (g[(i, j)] - cpu[(i, j)]).abs() > 1e-5))
        .count();
    eprintln!(
        "crane × 500 faces: max |Φ_gpu − Φ_cpu| = {d:.3e}; {loose} of {} rows beyond 1e-5",
        g.nrows()
    );
    assert!(d <= 5e-4, "max abs difference {d:.3e} > 5e-4");
    assert!(
        loose * 100 <= g.nrows(),
        "{loose} rows beyond 1e-5 (more than 1 %)"
    );
    // Partition of unity and linear precision, to f32 rounding of the cage's size.
    let diag = bounding_box_diagonal(&cage.vertices);
    let x = &g * Mat::<f64>::from_fn(cage.vertices.len(), 3, |j, k| cage.vertices[j][k]);
    for (i, p) in mesh.vertices.iter().enumerate() {
        let s: f64 = (0..g.ncols()).map(|j| g[(i, j)]).sum();
        assert!((s - 1.0).abs() < 1e-5, "row {i} sums to {s}");
        for k in 0..3 {
            let e = (x[(i, k)] - p[k]).abs() / diag;
            assert!(
                e < 1e-5,
                "row {i} reproduces its point to {e:.2e} of the diagonal"
            );
        }
    }
}

#[test]
fn mvc_limit_cases_and_interior_points_match_the_cpu() {
    let Some(gpu) = gpu() else { return };
    let TriMesh {
        vertices: v,
        faces: f,
    } = octahedron();
    // On a vertex, on an edge, on a face, then seeded interior points.
    let mut pts: Vec<Point> = vec![
        [0.0, 1.0, 0.0],
        [0.5, 0.5, 0.0],
        [0.2, 0.3, 0.5],
        [0.0, 0.0, 0.0],
    ];
    let mut rng = Rng(7);
    while pts.len() < 300 {
        let p = [uniform(&mut rng), uniform(&mut rng), uniform(&mut rng)];
        if p.iter().map(|c| c.abs()).sum::<f64>() < 0.95 {
            pts.push(p);
        }
    }
    let cpu = mean_value_coordinates(&v, &f, &pts).unwrap();
    let g = gpu.mean_value_coordinates(&v, &f, &pts).unwrap();
    assert_eq!(g[(0, 2)], 1.0, "on vertex 2: the unit vector");
    assert!((g[(1, 0)] - 0.5).abs() < 1e-6 && (g[(1, 2)] - 0.5).abs() < 1e-6);
    for (j, w) in [(0, 0.2), (2, 0.3), (4, 0.5)] {
        assert!(
            (g[(2, j)] - w).abs() < 1e-6,
            "on face 0: barycentric {w}, got {}",
            g[(2, j)]
        );
    }
    let d = max_abs_diff(cpu.as_ref(), g.as_ref());
    assert!(d <= 1e-5, "octahedron: max abs difference {d:.3e} > 1e-5");
}

#[test]
fn mvc_rejects_bad_input_with_the_element() {
    let Some(gpu) = gpu() else { return };
    let TriMesh {
        vertices: v,
        faces: mut f,
    } = octahedron();
    let e = gpu
        .mean_value_coordinates(&v, &f, &[[0.0, f64::NAN, 0.0]])
        .unwrap_err()
        .to_string();
    assert!(e.contains("point 0"), "{e}");
    f[3][1] = 17;
    let e = gpu.mvc_cage(&v, &f).unwrap_err().to_string();
    assert!(e.contains("17"), "{e}");
}

#[test]
fn products_match_f64_on_odd_shapes() {
    let Some(gpu) = gpu() else { return };
    let mut rng = Rng(11);
    // Shapes off the 64 × 64 blocks and 16-deep tiles.
    for (n, m, k) in [(1, 1, 1), (70, 17, 3), (300, 129, 65), (1000, 252, 12)] {
        let a = Mat::<f64>::from_fn(n, m, |_, _| uniform(&mut rng));
        let b = Mat::<f64>::from_fn(m, k, |_, _| uniform(&mut rng));
        let cpu = &a * &b;
        let g = gpu
            .upload(a.as_ref())
            .unwrap()
            .times(&gpu, b.as_ref())
            .unwrap();
        // f32 inputs and sums: about sqrt(m) ε32 relative to the entries' scale.
        let tol = 4e-7 * (m as f64).sqrt() * 4.0;
        let d = max_abs_diff(cpu.as_ref(), g.as_ref());
        assert!(d <= tol, "{n} × {m} × {k}: {d:.3e} > {tol:.3e}");
    }
}

#[test]
fn reconstruction_matches_the_cpu_on_crane_frames() {
    let Some(gpu) = gpu() else { return };
    let Some((mesh, cage)) = crane() else { return };
    let cpu_phi = mean_value_coordinates(&cage.vertices, &cage.faces, &mesh.vertices).unwrap();
    let gcage = gpu.mvc_cage(&cage.vertices, &cage.faces).unwrap();
    let phi = gpu.mvc_matrix(&gcage, &mesh.vertices).unwrap();
    // Cages of 5 "frames": the rest cage moved by seeded offsets of 5 % of its diagonal.
    let diag = bounding_box_diagonal(&cage.vertices);
    let mut rng = Rng(3);
    let cages: Vec<Vec<Point>> = (0..5)
        .map(|_| {
            cage.vertices
                .iter()
                .map(|v| std::array::from_fn(|k| v[k] + 0.05 * diag * uniform(&mut rng)))
                .collect()
        })
        .collect();
    let frames = gpu.reconstruct(&phi, &cages).unwrap();
    assert_eq!(frames.len(), 5);
    // The product alone (the GPU's Φ times C in f64) and end to end (the CPU's Φ).
    let phi_host = phi.to_host(&gpu).unwrap();
    let (mut product, mut end_to_end): (f64, f64) = (0.0, 0.0);
    for (c, x) in cages.iter().zip(&frames) {
        let cm = Mat::<f64>::from_fn(c.len(), 3, |j, k| c[j][k]);
        let (same_phi, cpu) = (&phi_host * &cm, &cpu_phi * &cm);
        for (i, p) in x.iter().enumerate() {
            for k in 0..3 {
                product = product.max((p[k] - same_phi[(i, k)]).abs() / diag);
                end_to_end = end_to_end.max((p[k] - cpu[(i, k)]).abs() / diag);
            }
        }
    }
    eprintln!(
        "crane, 5 frames: Φ·C on the GPU within {product:.3e} of the diagonal of f64 Φ·C (same \
         Φ); within {end_to_end:.3e} of the CPU's Φ·C"
    );
    assert!(
        product <= 1e-5,
        "product: {product:.3e} of the diagonal > 1e-5"
    );
    assert!(
        end_to_end <= 1e-4,
        "end to end: {end_to_end:.3e} of the diagonal > 1e-4"
    );
    let e = gpu
        .reconstruct(&phi, &[vec![[0.0; 3]; 3]])
        .unwrap_err()
        .to_string();
    assert!(e.contains("cage 0 has 3 vertices"), "{e}");
}

/// Q of a thin QR (orthonormal columns), the matrix maxvol runs on in cager.
fn orthonormal(a: MatRef<f64>) -> Mat<f64> {
    a.qr().compute_thin_Q()
}

/// max |A A[rows]⁻¹| in f64.
fn coefficient(a: MatRef<f64>, rows: &[usize]) -> f64 {
    let r = a.ncols();
    let sub = Mat::<f64>::from_fn(r, r, |i, j| a[(rows[i], j)]);
    let b = a * sub.partial_piv_lu().inverse();
    let mut m: f64 = 0.0;
    for j in 0..r {
        for i in 0..a.nrows() {
            m = m.max(b[(i, j)].abs());
        }
    }
    m
}

/// The GPU's selection against the CPU's from the same start: the same rows, or (a near tie
/// decided otherwise in f32) the same volume to 1e-4 and a dominant submatrix in f64.
fn compare_maxvol(gpu: &Gpu, a: MatRef<f64>, start: &[usize], what: &str) {
    let opts = MaxvolOptions::default();
    let cpu = square_maxvol_from(a, start, &opts).unwrap();
    let g = gpu.square_maxvol_from(a, start, &opts).unwrap();
    assert!(g.converged, "{what}: GPU maxvol did not converge");
    assert!(
        cpu.iterations > 0,
        "{what}: the start is already dominant: no test of the swaps"
    );
    let (mut rc, mut rg) = (cpu.rows.clone(), g.rows.clone());
    rc.sort_unstable();
    rg.sort_unstable();
    let coef = coefficient(a, &g.rows);
    eprintln!(
        "{what}: CPU {} swaps, bound {:.5}; GPU {} swaps, bound {:.5} (f32), {coef:.5} (f64); same rows: {}",
        cpu.iterations,
        cpu.max_coefficient,
        g.iterations,
        g.max_coefficient,
        rc == rg
    );
    assert!(
        (g.max_coefficient - coef).abs() < 1e-4,
        "{what}: f32 bound {} vs f64 {coef}",
        g.max_coefficient
    );
    if rc != rg {
        let (vc, vg) = (volume_log(a, &cpu.rows), volume_log(a, &g.rows));
        assert!(
            (vc - vg).abs() < 1e-4,
            "{what}: log volumes {vc} (CPU) and {vg} (GPU)"
        );
        assert!(
            coef <= 1.0 + opts.delta + 1e-4,
            "{what}: GPU rows give max |B| = {coef}"
        );
    }
}

#[test]
fn maxvol_matches_the_cpu_on_a_seeded_matrix() {
    let Some(gpu) = gpu() else { return };
    let mut rng = Rng(5);
    let a = orthonormal(Mat::<f64>::from_fn(3000, 40, |_, _| uniform(&mut rng)).as_ref());
    let start: Vec<usize> = (0..40).collect();
    compare_maxvol(&gpu, a.as_ref(), &start, "3000 × 40 seeded");
    let e = gpu
        .square_maxvol_from(a.as_ref(), &[0; 40], &MaxvolOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("repeated"), "{e}");
}

#[test]
fn maxvol_matches_the_cpu_on_crane_coordinates() {
    let Some(gpu) = gpu() else { return };
    let Some((mesh, cage)) = crane() else { return };
    let phi = mean_value_coordinates(&cage.vertices, &cage.faces, &mesh.vertices).unwrap();
    let q = orthonormal(phi.as_ref());
    // The LU pivot rows of Q: the CPU's own start.
    let lu = q.partial_piv_lu();
    let start = lu.P().arrays().0[..q.ncols()].to_vec();
    compare_maxvol(&gpu, q.as_ref(), &start, "crane Q, 10002 × 252");
}
