//! Top-K Φ on the crane: refitted to the fitted cages it closes most of the gap of plain top-K,
//! some on cages it did not see, stays within its bound, and the moment-keeping rows are exact
//! under affine cage motions; on a sphere, the same properties without shared data.

mod common;

use cager::coords::{mean_value_coordinates, MeanValueCage, TopK, Weights};
use cager::mesh::bounding_box_diagonal;
use cager::pipeline::CageProduct;
use cager::Point;

/// Max and RMS over every frame of |Φ_K C − Φ C|, % of `diag`; asserts each vertex within
/// [`TopK::bound`].
fn gaps(top: &TopK, dense: &faer::Mat<f64>, cages: &[Vec<Point>], diag: f64) -> (f64, f64) {
    let (mut max, mut sq, mut count) = (0.0f64, 0.0, 0usize);
    for c in cages {
        let a = dense.reconstruct(std::slice::from_ref(c)).unwrap();
        let bound = top.bound(c).unwrap();
        for (p, q) in a[0].iter().zip(top.apply(c).unwrap()) {
            let d2 = (0..3).map(|i| (p[i] - q[i]).powi(2)).sum::<f64>();
            assert!(
                d2.sqrt() <= bound * (1.0 + 1e-9) + 1e-12,
                "beyond the bound"
            );
            max = max.max(d2.sqrt());
            sq += d2;
            count += 1;
        }
    }
    let rms = (sq / count as f64).sqrt();
    (100.0 * max / diag, 100.0 * rms / diag)
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn refitted_top_k_on_the_crane_is_within_its_measured_gap_and_bound() {
    let Some((_dir, file, _)) = common::crane_every_8th() else {
        return;
    };
    let h = &file.header;
    let (cv, pts) = (&h.rest_cage.vertices, &h.rest_mesh.vertices);
    let diag = bounding_box_diagonal(pts);
    let mvc = MeanValueCage::new(cv, &h.rest_cage.faces).unwrap();
    let dense = mvc.coordinates(pts).unwrap();
    let cages: Vec<Vec<Point>> = (0..file.cages.len()).map(|k| file.cage_f64(k)).collect();
    // Refitted on every frame, as `decompress --top-k` does, and measured on them.
    let fitted = TopK::mean_value(&mvc, cv, pts, 32, Weights::Fitted(&cages)).unwrap();
    let plain = TopK::mean_value(&mvc, cv, pts, 32, Weights::Moments).unwrap();
    assert_eq!(fitted.bytes(), pts.len() * 32 * 12);
    let (fmax, frms) = gaps(&fitted, &dense, &cages, diag);
    let (pmax, prms) = gaps(&plain, &dense, &cages, diag);
    // Measured: refitted 0.10 % max, 0.0098 % RMS; moments only 0.71 % and 0.074 %.
    assert!(
        fmax < 0.25 && frms < 0.02,
        "refitted: max {fmax} %, RMS {frms} %"
    );
    assert!(frms < prms / 4.0, "refitted RMS {frms} % against {prms} %");
    assert!(pmax > 2.0 * fmax, "refitted max {fmax} % against {pmax} %");
    // Refitted on the even frames (16 apart) and measured on the odd ones: less, but still a
    // gain on cages it did not see (measured: RMS 0.038 % against 0.076 %).
    let even: Vec<Vec<Point>> = cages.iter().step_by(2).cloned().collect();
    let odd: Vec<Vec<Point>> = cages.iter().skip(1).step_by(2).cloned().collect();
    let held = TopK::mean_value(&mvc, cv, pts, 32, Weights::Fitted(&even)).unwrap();
    let (_, hrms) = gaps(&held, &dense, &odd, diag);
    let (_, prms_odd) = gaps(&plain, &dense, &odd, diag);
    assert!(
        hrms < 0.7 * prms_odd,
        "held-out RMS {hrms} % against {prms_odd} %"
    );

    // Moment-keeping rows: exact under an affine motion of the real cage.
    let a = [[0.9, 0.2, 0.0], [-0.1, 1.1, 0.3], [0.05, 0.0, 0.8]];
    let moved: Vec<Point> = cv
        .iter()
        .map(|p| {
            let mut q = [0.5, -0.2, 0.1];
            for (i, qi) in q.iter_mut().enumerate() {
                *qi += (0..3).map(|j| a[i][j] * p[j]).sum::<f64>();
            }
            q
        })
        .collect();
    let (amax, _) = gaps(&plain, &dense, &[moved], diag);
    let q_max = plain.moment().iter().fold(0.0f64, |x, &q| x.max(q));
    assert!(
        amax < 1e-9 + 100.0 * 1.5 * q_max / diag,
        "affine gap {amax} %"
    );
}

/// A sphere cage of radius 1 (18 vertices, 32 faces) and 300 seeded points inside it.
fn sphere_and_points() -> (Vec<Point>, Vec<[usize; 3]>, Vec<Point>) {
    let cage = common::ellipsoid(1, [1.0; 3], [0.0; 3]);
    let mut rng = common::Rng(7);
    let pts = (0..300)
        .map(|_| std::array::from_fn(|_| rng.next() - 0.5))
        .collect();
    (cage.vertices, cage.faces, pts)
}

#[test]
fn rows_keep_their_sum_and_rest_point() {
    let (cv, cf, pts) = sphere_and_points();
    let phi = mean_value_coordinates(&cv, &cf, &pts).unwrap();
    let t = TopK::from_dense(phi.as_ref(), &cv, &pts, 6, Weights::Moments).unwrap();
    assert_eq!(t.k(), 6);
    for (i, p) in pts.iter().enumerate() {
        let (cols, w) = t.row(i);
        assert!(cols.windows(2).all(|c| c[0] < c[1]));
        let sum: f64 = w.iter().sum();
        assert!((sum - 1.0).abs() < 1e-12, "row {i} sums to {sum}");
        let x = cols.iter().zip(w).fold([0.0; 3], |a, (&j, &wj)| {
            common::vadd(a, common::vscale(cv[j as usize], wj))
        });
        let off = common::dist(x, *p) - t.moment()[i];
        assert!(
            off < 1e-12,
            "row {i} misses its rest point by {off} beyond q"
        );
    }
}

#[test]
fn affine_motions_are_exact_and_bends_stay_within_the_bound_on_a_sphere() {
    let (cv, cf, pts) = sphere_and_points();
    let mvc = MeanValueCage::new(&cv, &cf).unwrap();
    let phi = mvc.coordinates(&pts).unwrap();
    let t = TopK::mean_value(&mvc, &cv, &pts, 8, Weights::Moments).unwrap();
    let a = [[1.2, 0.3, -0.1], [0.0, 0.9, 0.4], [0.2, -0.3, 1.1]];
    let affine: Vec<Point> = cv
        .iter()
        .map(|p| std::array::from_fn(|i| [3.0, -1.0, 2.0][i] + common::vdot(a[i], *p)))
        .collect();
    let diag = bounding_box_diagonal(&pts);
    let (amax, _) = gaps(&t, &phi, std::slice::from_ref(&affine), diag);
    let q_max = t.moment().iter().fold(0.0f64, |x, &q| x.max(q));
    assert!(
        amax < 1e-9 + 100.0 * 4.0 * q_max / diag,
        "affine gap {amax} %"
    );
    // A bend: the upper half twisted about the vertical axis; `gaps` checks the bound.
    let bent: Vec<Point> = affine
        .iter()
        .map(|&p| {
            let th = 0.6 * p[2].max(0.0);
            let (c, s) = (th.cos(), th.sin());
            [c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]]
        })
        .collect();
    let (bmax, _) = gaps(&t, &phi, &[bent], diag);
    assert!(
        bmax > 1e-4,
        "a bend moves the sparse product off ({bmax} %)"
    );
}

#[test]
fn k_of_m_is_the_dense_product_and_mvc_rows_match_dense_rows() {
    let (cv, cf, pts) = sphere_and_points();
    let mvc = MeanValueCage::new(&cv, &cf).unwrap();
    let phi = mvc.coordinates(&pts).unwrap();
    let all = TopK::mean_value(&mvc, &cv, &pts, 100, Weights::Moments).unwrap();
    assert_eq!(all.k(), cv.len());
    assert!(all.change().iter().all(|&l| l < 1e-12));
    let from_dense = TopK::from_dense(phi.as_ref(), &cv, &pts, 5, Weights::Moments).unwrap();
    let from_rows = TopK::mean_value(&mvc, &cv, &pts, 5, Weights::Moments).unwrap();
    for i in 0..pts.len() {
        assert_eq!(from_dense.row(i), from_rows.row(i), "row {i}");
    }
    let err = TopK::from_dense(phi.as_ref(), &cv, &pts, 0, Weights::Moments).unwrap_err();
    assert!(err.to_string().contains("K must be at least 1"), "{err}");
    let err = all.apply(&cv[1..]).unwrap_err();
    assert!(err.to_string().contains("17 vertices"), "{err}");
}

#[test]
fn refitted_rows_do_not_depend_on_the_thread_count() {
    let (cv, cf, pts) = sphere_and_points();
    let mvc = MeanValueCage::new(&cv, &cf).unwrap();
    let cages: Vec<Vec<Point>> = (0..5)
        .map(|f| {
            cv.iter()
                .map(|p| {
                    [
                        p[0] * (1.0 + 0.05 * f as f64),
                        p[1] + 0.1 * p[2] * f as f64,
                        p[2],
                    ]
                })
                .collect()
        })
        .collect();
    let build = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| TopK::mean_value(&mvc, &cv, &pts, 6, Weights::Fitted(&cages)).unwrap())
    };
    let (one, three) = (build(1), build(3));
    for i in 0..pts.len() {
        assert_eq!(one.row(i), three.row(i), "row {i}");
    }
    assert_eq!(one.change(), three.change());
}
