//! Harmonic coordinates: partition of unity, non-negativity, interpolation at the cage vertices,
//! linear reproduction to the grid's accuracy, convergence under refinement, locality across a
//! concavity (where MVC goes negative), determinism across thread counts, errors, and the crane
//! data with its tight cage.

mod common;
mod props;

use cager::coords::{
    harmonic_coordinates, mean_value_coordinates, CageCoordinates, Coordinates, Harmonic,
};
use cager::Point;
use common::{diagonal, l_prism, mesh_arrays, Rng};
use faer::Mat;
use props::phi_properties as properties;

/// The unit cube [0, 1]³, 12 triangles, outward.
fn cube() -> (Vec<Point>, Vec<[usize; 3]>) {
    let v: Vec<Point> = (0..8)
        .map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64])
        .collect();
    let quads = [
        [0, 2, 3, 1], // z = 0, normal −z
        [4, 5, 7, 6], // z = 1
        [0, 1, 5, 4], // y = 0
        [2, 6, 7, 3], // y = 1
        [0, 4, 6, 2], // x = 0
        [1, 3, 7, 5], // x = 1
    ];
    let f = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    (v, f)
}

/// Points strictly inside the L prism (the union of [0,2]×[0,1] and [0,1]×[0,2], z in [0, 1]).
fn inside_l(count: usize, seed: u64) -> Vec<Point> {
    let mut rng = Rng(seed);
    let mut pts = Vec::new();
    while pts.len() < count {
        let p = [
            0.05 + 1.9 * rng.next(),
            0.05 + 1.9 * rng.next(),
            0.05 + 0.9 * rng.next(),
        ];
        if p[0] < 0.95 || p[1] < 0.95 {
            pts.push(p);
        }
    }
    pts
}

fn max_diff(a: &Mat<f64>, b: &Mat<f64>) -> f64 {
    let mut d = 0.0f64;
    for i in 0..a.nrows() {
        for j in 0..a.ncols() {
            d = d.max((a[(i, j)] - b[(i, j)]).abs());
        }
    }
    d
}

#[test]
fn cube_partition_of_unity_non_negative_and_linear_precision() {
    let (cv, cf) = cube();
    let mut rng = Rng(7);
    let pts: Vec<Point> = (0..300)
        .map(|_| [rng.next(), rng.next(), rng.next()])
        .collect();
    for res in [8, 16, 32] {
        let phi = harmonic_coordinates(&cv, &cf, &pts, res).unwrap();
        let (pou, min, lp) = properties(&phi, &cv, &pts);
        assert!(pou < 1e-12, "res {res}: partition of unity off by {pou:e}");
        assert!(min >= -1e-14, "res {res}: a coordinate is {min:e} < 0");
        // The cube's faces lie on grid planes: every cell is inside or on the surface, and the
        // boundary values are taken exactly where the grid meets the cage.
        assert!(lp < 1e-12, "res {res}: linear reproduction error {lp:e}");
    }
    // The triangulated cube is symmetric under the reflection through its centre, which maps
    // vertex j to 7 − j: the centre sees both alike.
    let phi = harmonic_coordinates(&cv, &cf, &[[0.5, 0.5, 0.5]], 16).unwrap();
    for j in 0..8 {
        let (a, b) = (phi[(0, j)], phi[(0, 7 - j)]);
        assert!(
            (a - b).abs() < 1e-9 && a > 0.05,
            "vertices {j}, {}: {a} {b}",
            7 - j
        );
    }
}

/// The L prism turned about a skew axis and moved, so that no face lies on a grid plane.
fn turned_l() -> (Vec<Point>, Vec<[usize; 3]>, impl Fn(Point) -> Point) {
    let (cv, cf) = l_prism();
    let (c, s) = (0.83f64.cos(), 0.83f64.sin());
    let (c2, s2) = (0.37f64.cos(), 0.37f64.sin());
    let turn = move |p: Point| -> Point {
        let q = [c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]];
        [
            q[0] + 0.11,
            c2 * q[1] - s2 * q[2] - 0.07,
            s2 * q[1] + c2 * q[2] + 0.03,
        ]
    };
    (cv.into_iter().map(turn).collect(), cf, turn)
}

#[test]
fn linear_precision_to_the_grid_near_the_cage_and_exact_inside() {
    let (cv, cf, turn) = turned_l();
    let pts: Vec<Point> = inside_l(300, 9).into_iter().map(&turn).collect();
    let cage = cager::TriMesh::new(cv.clone(), cf.clone());
    let mut lps = Vec::new();
    for res in [12, 24, 48] {
        let phi = harmonic_coordinates(&cv, &cf, &pts, res).unwrap();
        let (pou, min, lp) = properties(&phi, &cv, &pts);
        assert!(
            pou < 1e-12 && min >= -1e-14,
            "res {res}: pou {pou:e}, min {min:e}"
        );
        let longest = 2.0f64.sqrt() * 2.0; // an upper bound of the turned box's longest side
        let h = longest / res as f64;
        assert!(
            lp * diagonal(&cv) < h,
            "res {res}: linear reproduction error {lp:e} × diag exceeds h = {h}"
        );
        lps.push(lp);
        // Points more than two cells from the cage sit in cells of inside nodes only, where
        // linear functions are reproduced exactly but for the nodes within MIN_THETA = 10⁻³
        // cells of the cage, which take the hat values of the crossing (the O(h) method this
        // replaced left 10⁻² here).
        let deep: Vec<Point> = pts
            .iter()
            .copied()
            .filter(|&p| common::dist_to_mesh(&cage, p) > 2.0 * h)
            .collect();
        if !deep.is_empty() {
            let phi = harmonic_coordinates(&cv, &cf, &deep, res).unwrap();
            let (_, _, lp) = properties(&phi, &cv, &deep);
            assert!(
                lp < 1e-6,
                "res {res}: {} deep points, error {lp:e}",
                deep.len()
            );
        }
    }
    assert!(
        lps[2] < 0.6 * lps[0],
        "linear reproduction does not improve with the grid: {lps:?}"
    );
}

#[test]
fn interpolates_cage_vertices_and_faces() {
    let (cv, cf) = l_prism();
    let phi = harmonic_coordinates(&cv, &cf, &cv, 16).unwrap();
    for i in 0..cv.len() {
        for j in 0..cv.len() {
            let expect = if i == j { 1.0 } else { 0.0 };
            assert!(
                (phi[(i, j)] - expect).abs() < 1e-12,
                "Φ[{i},{j}] = {} at cage vertex {i}",
                phi[(i, j)]
            );
        }
    }
    // A point on a face gets that face's barycentric coordinates.
    let t = cf[0];
    let w = [0.2, 0.3, 0.5];
    let p: Point = std::array::from_fn(|k| (0..3).map(|a| w[a] * cv[t[a]][k]).sum());
    let phi = harmonic_coordinates(&cv, &cf, &[p], 16).unwrap();
    for a in 0..3 {
        assert!((phi[(0, t[a])] - w[a]).abs() < 1e-12, "face weight {a}");
    }
}

#[test]
fn non_negative_across_a_concavity_where_mvc_is_not() {
    let (cv, cf) = l_prism();
    let pts = inside_l(400, 3);
    let harm = harmonic_coordinates(&cv, &cf, &pts, 24).unwrap();
    let (pou, min, _) = properties(&harm, &cv, &pts);
    assert!(pou < 1e-12 && min >= -1e-14, "pou {pou:e}, min {min:e}");
    let mvc = mean_value_coordinates(&cv, &cf, &pts).unwrap();
    let (_, mvc_min, _) = properties(&mvc, &cv, &pts);
    assert!(
        mvc_min < -1e-3,
        "MVC was expected to go negative in the L: min {mvc_min:e}"
    );
    // Interior locality: the inner corner (1, 1, z) shields the far end of one arm from the
    // other. Vertex 1 is (2, 0, 0), the end of the x arm; a point deep in the y arm barely sees
    // it with harmonic coordinates.
    let far = [0.5, 1.8, 0.5];
    let h = harmonic_coordinates(&cv, &cf, &[far], 24).unwrap();
    let m = mean_value_coordinates(&cv, &cf, &[far]).unwrap();
    assert!(
        h[(0, 1)].abs() < m[(0, 1)].abs(),
        "harmonic {} vs MVC {} on the far vertex",
        h[(0, 1)],
        m[(0, 1)]
    );
}

#[test]
fn converges_under_refinement() {
    let (cv, cf) = l_prism();
    let pts = inside_l(200, 11);
    let fine = harmonic_coordinates(&cv, &cf, &pts, 64).unwrap();
    let errs: Vec<f64> = [8, 16, 32]
        .iter()
        .map(|&r| max_diff(&harmonic_coordinates(&cv, &cf, &pts, r).unwrap(), &fine))
        .collect();
    // Against a finite reference e_r ≈ C (h_r − h_64): the observed order of 8 → 16 → 32 is
    // about 1 (first order, from the closest-point boundary values).
    let order = (errs[0] / errs[1]).log2();
    eprintln!("max |Φ_r − Φ_64| for r = 8, 16, 32: {errs:?}, order 8→16 {order:.2}");
    assert!(errs[0] > errs[1] && errs[1] > errs[2], "{errs:?}");
    assert!(order > 0.7, "observed order {order:.2} ({errs:?})");
}

#[test]
fn same_bits_for_one_and_several_threads() {
    let (cv, cf) = l_prism();
    let pts = inside_l(100, 5);
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| {
                cager::fix_linear_algebra_parallelism();
                harmonic_coordinates(&cv, &cf, &pts, 20).unwrap()
            })
    };
    let a = run(1);
    let b = run(3);
    for i in 0..a.nrows() {
        for j in 0..a.ncols() {
            assert_eq!(a[(i, j)].to_bits(), b[(i, j)].to_bits(), "Φ[{i},{j}]");
        }
    }
}

#[test]
fn trait_and_option_dispatch() {
    let (cv, cf) = cube();
    let pts = [[0.3, 0.4, 0.6]];
    let h = Harmonic { resolution: 12 };
    let c = Coordinates::from_option("harmonic", Some(12)).unwrap();
    assert_eq!(c, Coordinates::Harmonic { resolution: 12 });
    assert_eq!(c.name(), "harmonic");
    assert_eq!(h.name(), "harmonic");
    let a = h.compute(&cv, &cf, &pts).unwrap();
    let b = c.compute(&cv, &cf, &pts).unwrap();
    assert_eq!(max_diff(&a, &b), 0.0);
    let back = Coordinates::from_stored("harmonic", &c.params()).unwrap();
    assert_eq!(back, c);
    assert_eq!(
        Coordinates::from_stored("mvc", &serde_json::Value::Null).unwrap(),
        Coordinates::MeanValue
    );
    let e = |r: cager::Result<Coordinates>| r.unwrap_err().to_string();
    assert!(e(Coordinates::from_option("green", None)).contains("unknown cage coordinates 'green'"));
    assert!(e(Coordinates::from_option("mvc", Some(64))).contains("harmonic coordinates only"));
    assert!(e(Coordinates::from_option("harmonic", Some(2))).contains("outside"));
    assert!(e(Coordinates::from_stored("green", &serde_json::Value::Null)).contains("'green'"));
    let bad = serde_json::json!({"resolution": 1.5});
    assert!(e(Coordinates::from_stored("harmonic", &bad)).contains("stored resolution 1.5"));
}

#[test]
fn errors_name_the_problem() {
    let (cv, cf) = cube();
    let msg = |r: cager::Result<Mat<f64>>| r.unwrap_err().to_string();
    assert!(msg(harmonic_coordinates(&cv, &cf, &[[0.5; 3]], 1000)).contains("resolution 1000"));
    assert!(msg(harmonic_coordinates(&cv, &cf, &[[f64::NAN, 0.0, 0.0]], 8)).contains("point 0"));
    assert!(msg(harmonic_coordinates(&cv, &[[0, 1, 9]], &[[0.5; 3]], 8)).contains("cage face 0"));
    // A flat cage: no grid node inside.
    let flat: Vec<Point> = cv.iter().map(|p| [p[0], p[1], 0.0]).collect();
    let m = msg(harmonic_coordinates(&flat, &cf, &[[0.5; 3]], 8));
    assert!(m.contains("no grid node") || m.contains("inside"), "{m}");
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn crane_tight_cage_properties() {
    if common::data("cages/crane_f0_nestedcage_500.obj").is_none() {
        return;
    }
    let (mesh, _) = mesh_arrays("sequences/crane/mesh_0000.obj.gz");
    let (cv, cf) = mesh_arrays("cages/crane_f0_nestedcage_500.obj");
    let t = std::time::Instant::now();
    let phi = harmonic_coordinates(&cv, &cf, &mesh, 32).unwrap();
    eprintln!(
        "crane, 252-vertex cage, resolution 32: {:.2} s",
        t.elapsed().as_secs_f64()
    );
    let (pou, min, lp) = properties(&phi, &cv, &mesh);
    assert!(pou < 1e-10, "partition of unity {pou:e}");
    assert!(min >= -1e-14, "min {min:e}");
    // First order in h = 1/32 of the longest side: well under a cell.
    assert!(lp < 0.03, "linear reproduction {lp:e} of the diagonal");
    // Every cage vertex influences some mesh vertex.
    for j in 0..cv.len() {
        let col = (0..mesh.len()).map(|i| phi[(i, j)]).fold(0.0, f64::max);
        assert!(col > 0.0, "cage vertex {j} influences no mesh vertex");
    }
}
