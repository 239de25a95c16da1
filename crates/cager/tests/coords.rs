//! Mean value coordinates: limit cases, partition of unity and linear precision (also on the real
//! crane data), symmetry, determinism across thread counts, errors.
//!
//! Speed: `cargo test --release -p cager --test coords -- --ignored --nocapture`.

mod common;
mod props;

use cager::coords::{
    mean_value_coordinates, mean_value_coordinates_row, CageCoordinates, MeanValue, MeanValueCage,
};
use cager::{Point, TriMesh};
use common::{bbox, diagonal, l_prism, mesh_arrays, unit, vadd, vcross, vscale, vsub, Rng};
use faer::Mat;

// ---------------------------------------------------------------- helpers

/// Octahedron with vertices pushed in and out (non-convex, star-shaped), subdivided once.
fn spiky() -> (Vec<Point>, Vec<[usize; 3]>) {
    let TriMesh {
        vertices: mut v,
        faces: base,
    } = common::octahedron();
    let mut mid = std::collections::HashMap::new();
    let mut f = Vec::new();
    let mut midpoint = |a: usize, b: usize, v: &mut Vec<Point>| -> usize {
        *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
            v.push(unit(vscale(vadd(v[a], v[b]), 0.5)));
            v.len() - 1
        })
    };
    for t in base {
        let ab = midpoint(t[0], t[1], &mut v);
        let bc = midpoint(t[1], t[2], &mut v);
        let ca = midpoint(t[2], t[0], &mut v);
        f.extend([[t[0], ab, ca], [ab, t[1], bc], [ca, bc, t[2]], [ab, bc, ca]]);
    }
    for (k, p) in v.iter_mut().enumerate() {
        let r = if k < 6 {
            1.6
        } else {
            0.7 + 0.1 * (k % 3) as f64
        };
        *p = vadd(vscale(*p, r), [0.13, -0.21, 0.05]);
    }
    (v, f)
}

fn tetra() -> (Vec<Point>, Vec<[usize; 3]>) {
    (
        vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ],
        vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
    )
}

/// (max |Σ_j Φ_ij − 1|, max |Φ_i · CV − x_i| / diag) over the rows.
fn pou_lp(phi: &Mat<f64>, cv: &[Point], pts: &[Point]) -> (f64, f64) {
    let (pou, _, lp) = props::phi_properties(phi, cv, pts);
    (pou, lp)
}

fn row_of(phi: &Mat<f64>, i: usize) -> Vec<f64> {
    (0..phi.ncols()).map(|j| phi[(i, j)]).collect()
}

fn assert_finite(phi: &Mat<f64>) {
    for i in 0..phi.nrows() {
        for j in 0..phi.ncols() {
            assert!(phi[(i, j)].is_finite(), "Φ[{i},{j}] = {}", phi[(i, j)]);
        }
    }
}

// ---------------------------------------------------------------- real data

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn crane_partition_of_unity_and_linear_precision() {
    let (mesh, _) = mesh_arrays("sequences/crane/mesh_0000.obj.gz");
    assert_eq!(mesh.len(), 10002);
    for cage in ["crane_f0_nestedcage_500.obj", "crane_f0_loose_raw_175.obj"] {
        let (cv, cf) = mesh_arrays(&format!("cages/{cage}"));
        let phi = mean_value_coordinates(&cv, &cf, &mesh).unwrap();
        assert_eq!((phi.nrows(), phi.ncols()), (mesh.len(), cv.len()));
        assert_finite(&phi);
        let (pou, lp) = pou_lp(&phi, &cv, &mesh);
        println!(
            "crane frame 0 x {cage}: max |ΣΦ−1| = {pou:.2e}, max |Φ·CV − x| / diag = {lp:.2e}"
        );
        assert!(pou <= 1e-12, "{cage}: partition of unity {pou:e}");
        assert!(lp <= 1e-12, "{cage}: linear precision {lp:e}");
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn results_are_bit_identical_for_one_and_two_threads() {
    let (mesh, _) = mesh_arrays("sequences/crane/mesh_0000.obj.gz");
    let (cv, cf) = mesh_arrays("cages/crane_f0_loose_raw_49.obj");
    let pts = &mesh[..3000];
    let run = |k: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(k)
            .build()
            .unwrap()
            .install(|| mean_value_coordinates(&cv, &cf, pts).unwrap())
    };
    let (a, b) = (run(1), run(2));
    for i in 0..a.nrows() {
        for j in 0..a.ncols() {
            assert_eq!(a[(i, j)].to_bits(), b[(i, j)].to_bits(), "Φ[{i},{j}]");
        }
    }
    // The single-point API gives the same rows, bit for bit.
    let mut row = vec![0.0; cv.len()];
    for i in [0, 1234, 2999] {
        mean_value_coordinates_row(&cv, &cf, pts[i], &mut row).unwrap();
        assert!(row
            .iter()
            .zip(row_of(&a, i))
            .all(|(x, y)| x.to_bits() == y.to_bits()));
    }
}

// ---------------------------------------------------------------- limit cases

#[test]
fn point_on_a_cage_vertex_gives_the_unit_vector_exactly() {
    for (cv, cf) in [l_prism(), spiky(), tetra()] {
        let phi = mean_value_coordinates(&cv, &cf, &cv).unwrap();
        for i in 0..cv.len() {
            for j in 0..cv.len() {
                assert_eq!(phi[(i, j)], if i == j { 1.0 } else { 0.0 });
            }
        }
    }
}

#[test]
fn point_on_an_edge_interpolates_its_two_vertices() {
    for (cv, cf) in [l_prism(), spiky()] {
        let cage = MeanValueCage::new(&cv, &cf).unwrap();
        let mut row = vec![0.0; cv.len()];
        for t in &cf {
            for s in 0..3 {
                let (a, b) = (t[s], t[(s + 1) % 3]);
                for lam in [0.5, 0.3, 1e-3, 0.999] {
                    let x = vadd(vscale(cv[a], 1.0 - lam), vscale(cv[b], lam));
                    cage.row(x, &mut row).unwrap();
                    for (j, &w) in row.iter().enumerate() {
                        let want = if j == a {
                            1.0 - lam
                        } else if j == b {
                            lam
                        } else {
                            0.0
                        };
                        assert!(
                            (w - want).abs() <= 1e-14,
                            "edge {a}-{b} at {lam}: Φ_{j} = {w}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn point_on_a_face_gives_its_barycentric_coordinates() {
    for (cv, cf) in [l_prism(), spiky(), tetra()] {
        let cage = MeanValueCage::new(&cv, &cf).unwrap();
        let mut row = vec![0.0; cv.len()];
        for t in &cf {
            for b in [[0.2, 0.3, 0.5], [1.0 / 3.0; 3], [0.01, 0.01, 0.98]] {
                let x = vadd(
                    vadd(vscale(cv[t[0]], b[0]), vscale(cv[t[1]], b[1])),
                    vscale(cv[t[2]], b[2]),
                );
                cage.row(x, &mut row).unwrap();
                for (j, &w) in row.iter().enumerate() {
                    let want = t
                        .iter()
                        .zip(b)
                        .filter(|(&v, _)| v == j)
                        .map(|(_, w)| w)
                        .sum::<f64>();
                    assert!(
                        (w - want).abs() <= 1e-14,
                        "face {t:?} at {b:?}: Φ_{j} = {w}"
                    );
                }
            }
        }
    }
}

#[test]
fn point_in_the_plane_of_a_face_outside_it_is_finite_and_continuous() {
    // Exactly coplanar with the inner wall y = 1 (faces over x in [1, 2]), inside the L, and with
    // the bottom/top planes (outside the cage, beyond the L's bounding box).
    let (cv, cf) = l_prism();
    let n = [0.0, 1.0, 0.0];
    for x in [
        [0.5, 1.0, 0.5],
        [0.25, 1.0, 0.75],
        [3.0, 1.0, 0.5],
        [0.5, 0.5, 0.0 - 0.0],
    ] {
        let on_surface = x[2] == 0.0;
        let pts: Vec<Point> = if on_surface {
            vec![x]
        } else {
            vec![x, vadd(x, vscale(n, 1e-12)), vadd(x, vscale(n, -1e-12))]
        };
        let phi = mean_value_coordinates(&cv, &cf, &pts).unwrap();
        assert_finite(&phi);
        let (pou, lp) = pou_lp(&phi, &cv, &pts);
        assert!(pou <= 1e-14 && lp <= 1e-14, "{x:?}: {pou:e} {lp:e}");
        for i in 1..pts.len() {
            let d = (0..cv.len())
                .map(|j| (phi[(i, j)] - phi[(0, j)]).abs())
                .fold(0.0, f64::max);
            assert!(d <= 1e-10, "{x:?}: jump {d:e} across the plane");
        }
    }
    // On an exterior plane extension of a bottom face.
    let x = [1.5, 1.5, 0.0];
    let phi = mean_value_coordinates(&cv, &cf, &[x]).unwrap();
    assert_finite(&phi);
    let (pou, lp) = pou_lp(&phi, &cv, &[x]);
    assert!(pou <= 1e-14 && lp <= 1e-14, "{pou:e} {lp:e}");
}

#[test]
fn points_very_near_the_surface_and_far_away() {
    for (name, (cv, cf)) in [("L", l_prism()), ("spiky", spiky())] {
        let diag = diagonal(&cv);
        let mut r = Rng(0x1234_5678_9abc_def1);
        let mut near = Vec::new();
        for t in &cf {
            let nrm = unit(vcross(vsub(cv[t[1]], cv[t[0]]), vsub(cv[t[2]], cv[t[0]])));
            for _ in 0..3 {
                let (b0, b1) = (r.next(), r.next());
                let (b0, b1) = if b0 + b1 > 1.0 {
                    (1.0 - b0, 1.0 - b1)
                } else {
                    (b0, b1)
                };
                let q = vadd(
                    vadd(vscale(cv[t[0]], 1.0 - b0 - b1), vscale(cv[t[1]], b0)),
                    vscale(cv[t[2]], b1),
                );
                let s = if r.next() < 0.5 { -1.0 } else { 1.0 };
                near.push(vadd(q, vscale(nrm, s * 1e-9 * diag)));
            }
        }
        let phi = mean_value_coordinates(&cv, &cf, &near).unwrap();
        assert_finite(&phi);
        let (pou, lp) = pou_lp(&phi, &cv, &near);
        println!(
            "{name}: 1e-9 from the faces ({} pts): |ΣΦ−1| {pou:.1e}, LP {lp:.1e}",
            near.len()
        );
        assert!(pou <= 1e-12 && lp <= 1e-12, "{name} near: {pou:e} {lp:e}");

        // 1e3 diagonals away in random directions.
        let (lo, hi) = bbox(&cv);
        let c = vscale(vadd(lo, hi), 0.5);
        let far: Vec<Point> = (0..50)
            .map(|_| {
                let d = unit([r.next() - 0.5, r.next() - 0.5, r.next() - 0.5]);
                vadd(c, vscale(d, 1e3 * diag))
            })
            .collect();
        let phi = mean_value_coordinates(&cv, &cf, &far).unwrap();
        assert_finite(&phi);
        let (pou, lp) = pou_lp(&phi, &cv, &far);
        let big = (0..far.len())
            .flat_map(|i| row_of(&phi, i))
            .fold(0.0f64, |m, w| m.max(w.abs()));
        // Entries of size ~1e3 cancel to 1: |ΣΦ − 1| is bounded by the rounding of the entries
        // themselves, ε Σ_j |Φ_ij|, so it is checked relative to that sum.
        let pou_rel = (0..far.len())
            .map(|i| {
                let r = row_of(&phi, i);
                (r.iter().sum::<f64>() - 1.0).abs() / r.iter().map(|w| w.abs()).sum::<f64>()
            })
            .fold(0.0f64, f64::max);
        println!(
            "{name}: 1e3 diagonals away: |ΣΦ−1| {pou:.1e} ({pou_rel:.1e} of Σ|Φ|), \
             |Φ·CV − x|/|x − c| {:.1e}, max |Φ| {big:.1e}",
            lp / 1e3
        );
        assert!(
            pou_rel <= 1e-15,
            "{name} far: {pou:e} ({pou_rel:e} of Σ|Φ|)"
        );
        assert!(lp / 1e3 <= 1e-12, "{name} far: {lp:e}");
    }
}

// ---------------------------------------------------------------- global properties

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn random_points_inside_and_outside_have_unit_sum_and_linear_precision() {
    for (name, (cv, cf)) in [
        ("L", l_prism()),
        ("spiky", spiky()),
        (
            "crane_f0_loose_44",
            mesh_arrays("cages/crane_f0_loose_44.obj"),
        ),
    ] {
        let (lo, hi) = bbox(&cv);
        let mut r = Rng(0xdead_beef_cafe_f00d);
        // The bounding box grown by half its size on every side: points inside and outside.
        let pts: Vec<Point> = (0..2000)
            .map(|_| std::array::from_fn(|k| lo[k] + (2.0 * r.next() - 0.5) * (hi[k] - lo[k])))
            .collect();
        let phi = mean_value_coordinates(&cv, &cf, &pts).unwrap();
        assert_finite(&phi);
        let (pou, lp) = pou_lp(&phi, &cv, &pts);
        println!("{name}: random points: |ΣΦ−1| {pou:.1e}, LP {lp:.1e}");
        assert!(pou <= 1e-12 && lp <= 1e-12, "{name}: {pou:e} {lp:e}");
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn permuting_the_cage_permutes_the_columns() {
    let (cv, cf) = mesh_arrays("cages/crane_f0_loose_44.obj");
    let m = cv.len();
    let mut r = Rng(42);
    // perm[j] = new index of old vertex j (Fisher-Yates).
    let mut perm: Vec<usize> = (0..m).collect();
    for i in (1..m).rev() {
        let k = (r.next() * (i + 1) as f64) as usize % (i + 1);
        perm.swap(i, k);
    }
    let mut cv2 = vec![[0.0; 3]; m];
    for j in 0..m {
        cv2[perm[j]] = cv[j];
    }
    // Relabel, rotate each face's vertex order, and reverse the face order.
    let cf2: Vec<[usize; 3]> = cf
        .iter()
        .rev()
        .enumerate()
        .map(|(i, t)| {
            let t = [perm[t[0]], perm[t[1]], perm[t[2]]];
            match i % 3 {
                0 => t,
                1 => [t[1], t[2], t[0]],
                _ => [t[2], t[0], t[1]],
            }
        })
        .collect();
    let (lo, hi) = bbox(&cv);
    let pts: Vec<Point> = (0..300)
        .map(|_| std::array::from_fn(|k| lo[k] + (1.4 * r.next() - 0.2) * (hi[k] - lo[k])))
        .collect();
    let a = mean_value_coordinates(&cv, &cf, &pts).unwrap();
    let b = mean_value_coordinates(&cv2, &cf2, &pts).unwrap();
    let mut worst = 0.0f64;
    for i in 0..pts.len() {
        for j in 0..m {
            worst = worst.max((a[(i, j)] - b[(i, perm[j])]).abs());
        }
    }
    assert!(worst <= 1e-12, "permutation changes Φ by {worst:e}");
    // Flipping the orientation of every face leaves Φ unchanged too.
    let flipped: Vec<[usize; 3]> = cf.iter().map(|t| [t[0], t[2], t[1]]).collect();
    let c = mean_value_coordinates(&cv, &flipped, &pts).unwrap();
    let mut worst = (0.0f64, 0, 0);
    for i in 0..pts.len() {
        for j in 0..m {
            let d = (a[(i, j)] - c[(i, j)]).abs();
            if d > worst.0 {
                worst = (d, i, j);
            }
        }
    }
    let (d, i, j) = worst;
    assert!(
        d <= 1e-12,
        "flip changes Φ[{i},{j}] = {} by {d:e} at {:?}",
        a[(i, j)],
        pts[i]
    );
}

#[test]
fn tetrahedron_coordinates_are_barycentric() {
    let (cv, cf) = tetra();
    let pts = [[0.1, 0.2, 0.3], [0.25, 0.25, 0.25], [2.0, -1.0, 0.5]];
    let phi = mean_value_coordinates(&cv, &cf, &pts).unwrap();
    for (i, x) in pts.iter().enumerate() {
        let want = [1.0 - x[0] - x[1] - x[2], x[0], x[1], x[2]];
        for j in 0..4 {
            assert!(
                (phi[(i, j)] - want[j]).abs() <= 1e-14,
                "{x:?}: {}",
                phi[(i, j)]
            );
        }
    }
}

#[test]
fn trait_object_and_errors() {
    let (cv, cf) = tetra();
    let coords: &dyn CageCoordinates = &MeanValue;
    assert_eq!(coords.name(), "mvc");
    let phi = coords.compute(&cv, &cf, &[[0.1, 0.2, 0.3]]).unwrap();
    assert_eq!((phi.nrows(), phi.ncols()), (1, 4));
    let empty = coords.compute(&cv, &cf, &[]).unwrap();
    assert_eq!((empty.nrows(), empty.ncols()), (0, 4));

    let msg = |r: cager::Result<Mat<f64>>| r.unwrap_err().to_string();
    assert!(msg(mean_value_coordinates(&[], &cf, &[[0.0; 3]])).contains("no vertices"));
    assert!(msg(mean_value_coordinates(&cv, &[], &[[0.0; 3]])).contains("no faces"));
    let e = msg(mean_value_coordinates(&cv, &[[0, 1, 4]], &[[0.0; 3]]));
    assert!(e.contains("cage face 0"), "{e}");
    let mut bad = cv.clone();
    bad[3][0] = f64::INFINITY;
    let e = msg(mean_value_coordinates(&bad, &cf, &[[0.0; 3]]));
    assert!(e.contains("cage vertex 3"), "{e}");
    let e = msg(mean_value_coordinates(
        &cv,
        &cf,
        &[[0.1; 3], [0.1; 3], [f64::NAN, 0.0, 0.0]],
    ));
    assert!(e.contains("point 2"), "{e}");
    let mut row = vec![0.0; 5];
    let e = mean_value_coordinates_row(&cv, &cf, [0.1; 3], &mut row).unwrap_err();
    assert!(e.to_string().contains("length 5"), "{e}");
}

/// A closed, oriented cage whose Φ overflows is an error naming the first mesh vertex at fault,
/// from the function, the prepared cage and the trait; one point alone names its position.
#[test]
fn a_degenerate_cage_is_an_error_never_nan() {
    let cage = common::overflowing_tetrahedron();
    let (cv, cf) = (&cage.vertices, &cage.faces);
    // Vertex 0 sits on a cage vertex (exact limit case, finite); vertex 1 is inside.
    let points = [cv[1], [0.0; 3], [0.3, 0.1, 0.2]];
    let check = |r: cager::Result<Mat<f64>>| match r {
        Err(cager::Error::DegenerateCage { vertex, what }) => {
            assert_eq!(vertex, 1);
            assert_eq!(what, "mean value coordinates");
        }
        other => panic!("expected a degenerate-cage error, got {other:?}"),
    };
    check(mean_value_coordinates(cv, cf, &points));
    check(MeanValueCage::new(cv, cf).unwrap().coordinates(&points));
    check(cager::coords::Coordinates::MeanValue.compute(cv, cf, &points));
    let e = cager::coords::Coordinates::MeanValue
        .compute(cv, cf, &points)
        .unwrap_err()
        .context("points p.obj in the cage c.obj")
        .to_string();
    assert_eq!(
        e,
        "points p.obj in the cage c.obj: mean value coordinates: the cage gives non-finite \
         coordinates at mesh vertex 1 (a degenerate cage)"
    );
    let mut row = vec![0.0; 4];
    mean_value_coordinates_row(cv, cf, points[0], &mut row).unwrap();
    assert!(row.iter().all(|v| v.is_finite()), "{row:?}");
    let e = mean_value_coordinates_row(cv, cf, points[1], &mut row).unwrap_err();
    assert!(e.to_string().contains("degenerate cage"), "{e}");
}

// ---------------------------------------------------------------- speed (release, ignored)

#[test]
#[ignore = "timing: run with --release -- --ignored --nocapture"]
fn speed_crane_frame0_nestedcage_500() {
    let (mesh, _) = mesh_arrays("sequences/crane/mesh_0000.obj.gz");
    let (cv, cf) = mesh_arrays("cages/crane_f0_nestedcage_500.obj");
    let cage = MeanValueCage::new(&cv, &cf).unwrap();
    let per = (mesh.len() * cf.len()) as f64;
    // MVC_BENCH_THREADS=k runs only k threads (e.g. under `perf stat`).
    let counts: Vec<usize> = match std::env::var("MVC_BENCH_THREADS") {
        Ok(k) => vec![k.parse().expect("MVC_BENCH_THREADS: a thread count")],
        Err(_) => vec![1, 2],
    };
    for threads in counts {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        // Whole runs (best of 5), and the sum over blocks of 1000 points of each block's best of
        // 7 runs: on a shared machine the latter filters out time slices lost to other processes.
        let mut best = f64::INFINITY;
        for _ in 0..5 {
            let t = std::time::Instant::now();
            let phi = pool.install(|| cage.coordinates(&mesh).unwrap());
            best = best.min(t.elapsed().as_secs_f64());
            assert_eq!(phi.nrows(), mesh.len());
        }
        let mut blocks = 0.0;
        for block in mesh.chunks(1000) {
            let mut b = f64::INFINITY;
            for _ in 0..7 {
                let t = std::time::Instant::now();
                let phi = pool.install(|| cage.coordinates(block).unwrap());
                b = b.min(t.elapsed().as_secs_f64());
                assert_eq!(phi.nrows(), block.len());
            }
            blocks += b;
        }
        let ns = |t: f64| t * 1e9 * threads as f64 / per;
        println!(
            "{} points x {} faces, {threads} thread(s): best whole run {:.1} ms = {:.1} ns; \
             sum of best blocks {:.1} ms = {:.1} ns per point-face x cores",
            mesh.len(),
            cf.len(),
            best * 1e3,
            ns(best),
            blocks * 1e3,
            ns(blocks)
        );
    }
}
