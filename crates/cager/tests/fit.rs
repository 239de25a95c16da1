//! The solver on real coordinates: exact recovery of synthetic cage motions, the rest frame,
//! and the algebra of the regularised inverse.

mod common;

use cager::coords::mean_value_coordinates;
use cager::fit::{apply_cage, CageFit, FitOptions, FitRows};
use cager::mesh::bounding_box_diagonal;
use cager::{Point, TriMesh};
use common::{load, max_dist};
use faer::Mat;

/// The crane's frame 0 and a checked cage from the shared data, their coordinates Φ and the
/// mesh's bounding-box diagonal: (mesh, cage, Φ, diagonal); `None` when the data is missing.
fn crane(cage: &str) -> Option<(TriMesh, TriMesh, Mat<f64>, f64)> {
    let (mesh, cage) = load(
        "sequences/crane/mesh_0000.obj.gz",
        &format!("cages/{cage}.obj"),
    )?;
    let phi = mean_value_coordinates(&cage.vertices, &cage.faces, &mesh.vertices).unwrap();
    let diag = bounding_box_diagonal(&mesh.vertices);
    Some((mesh, cage, phi, diag))
}

/// Smooth cage motion: a rotation about y plus low-frequency per-vertex waves.
fn moved_cage(c0: &[Point], t: f64, amp: f64) -> Vec<Point> {
    let (s, c) = (0.4 * t).sin_cos();
    c0.iter()
        .enumerate()
        .map(|(j, p)| {
            let ph = j as f64 * 0.7;
            let r = [c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2]];
            [
                r[0] + amp * (t + ph).sin(),
                r[1] + amp * (1.3 * t + 2.0 * ph).cos(),
                r[2] + amp * (0.7 * t - ph).sin() + 0.1 * t,
            ]
        })
        .collect()
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn synthetic_cage_motions_are_recovered_exactly() {
    let Some((_, cage, phi, diag)) = crane("crane_f0_nestedcage_500") else {
        return;
    };
    for rows in [
        FitRows::AllVertices,
        FitRows::Handles,
        FitRows::Rectangular(2 * cage.vertices.len()),
    ] {
        let opts = FitOptions {
            rows,
            ..FitOptions::default()
        };
        let fit = CageFit::new(phi.as_ref(), &cage, &opts).unwrap();
        assert_eq!(
            fit.regularised(),
            0,
            "{rows}: a tight cage needs no regularisation"
        );
        let mut prev: Option<Vec<Point>> = None;
        for k in 0..6 {
            let truth = moved_cage(&cage.vertices, k as f64 * 0.5, 0.02 * diag);
            let frame = apply_cage(phi.as_ref(), &truth);
            let got = fit.solve(&frame, prev.as_deref());
            let cage_err = max_dist(&got, &truth) / diag;
            assert!(cage_err < 1e-8, "{rows} frame {k}: cage error {cage_err:e}");
            let recon_err = max_dist(&apply_cage(phi.as_ref(), &got), &frame) / diag;
            assert!(
                recon_err < 1e-10,
                "{rows} frame {k}: reconstruction error {recon_err:e}"
            );
            prev = Some(got);
        }
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn block_solve_equals_frame_by_frame_solve_with_a_temporal_term() {
    let Some((_, cage, phi, diag)) = crane("crane_f0_looser_108") else {
        return;
    };
    let opts = FitOptions {
        tau: 0.2,
        temporal: 0.5,
        ..FitOptions::default()
    };
    let fit = CageFit::new(phi.as_ref(), &cage, &opts).unwrap();
    assert!(fit.regularised() > 0);
    let frames: Vec<Vec<Point>> = (0..5)
        .map(|k| {
            let c = moved_cage(&cage.vertices, k as f64 * 0.3, 0.01 * diag);
            apply_cage(phi.as_ref(), &c)
        })
        .collect();
    let refs: Vec<&[Point]> = frames.iter().map(Vec::as_slice).collect();
    let block = fit.solve_block(&refs, None);
    let mut prev: Option<Vec<Point>> = None;
    for (k, f) in frames.iter().enumerate() {
        let one = fit.solve(f, prev.as_deref());
        assert!(max_dist(&one, &block[k]) < 1e-12 * diag, "frame {k}");
        prev = Some(one);
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn the_rest_frame_gives_the_rest_cage_even_when_regularised() {
    let Some((mesh, cage, phi, diag)) = crane("crane_f0_loose_raw_175") else {
        return;
    };
    for rows in [FitRows::AllVertices, FitRows::Handles] {
        for temporal in [0.0, 1.0] {
            let opts = FitOptions {
                tau: 0.05,
                temporal,
                rows,
                ..FitOptions::default()
            };
            let fit = CageFit::new(phi.as_ref(), &cage, &opts).unwrap();
            assert!(
                fit.regularised() > 0,
                "the raw loose cage is ill-conditioned"
            );
            let got = fit.solve(&mesh.vertices, None);
            let err = max_dist(&got, &cage.vertices) / diag;
            assert!(
                err < 1e-9,
                "{rows}, temporal {temporal}: rest cage error {err:e}"
            );
        }
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn regularisation_bounds_the_cage_where_plain_inversion_explodes() {
    // Noise in the frame is amplified by 1/σ_min through the plain inverse; the regularised
    // fit keeps the cage near the data-fixed subspace.
    let Some((mesh, cage, phi, diag)) = crane("crane_f0_loose_raw_175") else {
        return;
    };
    let noisy: Vec<Point> = mesh
        .vertices
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let h = ((i as f64 * 12.9898).sin() * 43758.5453).fract() - 0.5;
            [p[0] + 1e-3 * diag * h, p[1] - 1e-3 * diag * h, p[2]]
        })
        .collect();
    let plain = CageFit::new(
        phi.as_ref(),
        &cage,
        &FitOptions {
            tau: 0.0,
            rows: FitRows::Handles,
            ..FitOptions::default()
        },
    )
    .unwrap();
    let reg = CageFit::new(
        phi.as_ref(),
        &cage,
        &FitOptions {
            tau: 0.05,
            rows: FitRows::Handles,
            ..FitOptions::default()
        },
    )
    .unwrap();
    let d_plain = max_dist(&plain.solve(&noisy, None), &cage.vertices) / diag;
    let d_reg = max_dist(&reg.solve(&noisy, None), &cage.vertices) / diag;
    assert!(
        d_reg < 0.2 * d_plain,
        "regularised cage moved {d_reg:e}, plain {d_plain:e} (diagonals)"
    );
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn bad_options_are_errors() {
    let Some((_, cage, phi, _)) = crane("crane_f0_semiloose_47") else {
        return;
    };
    for (opts, needle) in [
        (
            FitOptions {
                tau: 1.5,
                ..FitOptions::default()
            },
            "tau",
        ),
        (
            FitOptions {
                temporal: -1.0,
                ..FitOptions::default()
            },
            "temporal",
        ),
        (
            FitOptions {
                rows: FitRows::Rectangular(3),
                ..FitOptions::default()
            },
            "rectangular",
        ),
    ] {
        let e = CageFit::new(phi.as_ref(), &cage, &opts)
            .err()
            .expect("an error");
        assert!(e.to_string().contains(needle), "{e}");
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn the_rotated_prior_follows_a_rigid_motion_exactly() {
    // A rigidly moved rest pose: every local rotation is the same R, so the rotated Laplacian
    // coordinates are those of R C₀ + t and the cage follows exactly; the linear prior cannot.
    let Some((mesh, cage, phi, diag)) = crane("crane_f0_looser_108") else {
        return;
    };
    let (s, c) = 1.1f64.sin_cos();
    let rigid = |p: &Point| [c * p[0] - s * p[1] + 0.3, s * p[0] + c * p[1], p[2] - 0.2];
    let frame: Vec<Point> = mesh.vertices.iter().map(rigid).collect();
    let truth: Vec<Point> = cage.vertices.iter().map(rigid).collect();
    let err = |rotation_iterations: usize| {
        let opts = FitOptions {
            tau: 0.2,
            prior_weight: None,
            temporal: 0.0,
            rotation_iterations,
            ..FitOptions::default()
        };
        let fit = CageFit::new(phi.as_ref(), &cage, &opts).unwrap();
        assert!(fit.regularised() > 10);
        max_dist(&fit.solve(&frame, None), &truth) / diag
    };
    // The local/global iteration converges linearly to the exact rigid cage.
    let (linear, r3, r10, rotated) = (err(0), err(3), err(10), err(30));
    assert!(
        linear > r3 && r3 > r10 && r10 > rotated,
        "{linear:e} {r3:e} {r10:e} {rotated:e}"
    );
    assert!(rotated < 1e-6, "rotated prior: {rotated:e}");
    assert!(
        linear > 100.0 * rotated,
        "linear prior {linear:e} vs rotated {rotated:e}"
    );
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn the_soft_split_interpolates_between_data_and_prior() {
    // A weak prior approaches least squares on the regularised directions, a strong one the
    // hard split.
    let Some((_, cage, phi, diag)) = crane("crane_f0_looser_108") else {
        return;
    };
    let truth = moved_cage(&cage.vertices, 0.8, 0.03 * diag);
    let frame = apply_cage(phi.as_ref(), &truth);
    let solve = |tau: f64, prior_weight: Option<f64>| {
        let opts = FitOptions {
            tau,
            prior_weight,
            temporal: 0.0,
            ..FitOptions::default()
        };
        CageFit::new(phi.as_ref(), &cage, &opts)
            .unwrap()
            .solve(&frame, None)
    };
    let ls = solve(0.0, None);
    let hard = solve(0.2, None);
    let weak = solve(0.2, Some(1e-9));
    let strong = solve(0.2, Some(1e9));
    assert!(
        max_dist(&ls, &truth) / diag < 1e-8,
        "frames in the span are fitted exactly"
    );
    assert!(
        max_dist(&weak, &ls) / diag < 1e-5,
        "{:e}",
        max_dist(&weak, &ls) / diag
    );
    // The data misfit grows with the prior's weight, from least squares' (exact here) upward.
    let misfit = |c: &[Point]| max_dist(&apply_cage(phi.as_ref(), c), &frame) / diag;
    let mid = solve(0.2, Some(1.0));
    assert!(misfit(&weak) < 1e-7);
    assert!(misfit(&weak) < misfit(&mid) && misfit(&mid) < misfit(&strong));
    assert!(
        max_dist(&hard, &ls) / diag > 1e-3,
        "the prior changes the fit"
    );
}

/// Φ·C against a plain sum, the same bits from a strided Φ and on 1 and 3 threads (reconstructions
/// must not depend on the machine).
#[test]
fn apply_cage_is_the_product_on_any_layout_and_thread_count() {
    let (n, m) = (1500, 37);
    let phi = Mat::<f64>::from_fn(n, m, |i, j| ((i * 31 + j * 17) % 101) as f64 / 101.0 - 0.3);
    let cage: Vec<Point> = (0..m)
        .map(|j| [j as f64 * 0.1, (j as f64).sin(), 2.0 - j as f64 * 0.05])
        .collect();
    let want: Vec<Point> = (0..n)
        .map(|i| {
            let mut x = [0.0; 3];
            for (j, c) in cage.iter().enumerate() {
                for d in 0..3 {
                    x[d] += phi[(i, j)] * c[d];
                }
            }
            x
        })
        .collect();
    let got = apply_cage(phi.as_ref(), &cage);
    assert!(max_dist(&got, &want) < 1e-12);
    // Row-strided view: the transpose of Φᵀ stored column-major (row stride m).
    let phi_t = Mat::<f64>::from_fn(m, n, |j, i| phi[(i, j)]);
    let strided = phi_t.as_ref().transpose();
    assert_ne!(strided.row_stride(), 1);
    assert_eq!(apply_cage(strided, &cage), got);
    let on = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| apply_cage(phi.as_ref(), &cage))
    };
    assert_eq!(on(1), on(3));
    assert_eq!(on(1), got);
}

/// Frames of a smooth cage motion seen through Φ, with per-frame noise that the data sees
/// only weakly: F meshes of n points.
fn noisy_motion(phi: &Mat<f64>, c0: &[Point], diag: f64, frames: usize) -> Vec<Vec<Point>> {
    (0..frames)
        .map(|k| {
            let t = k as f64 * 0.05;
            let mesh = apply_cage(phi.as_ref(), &moved_cage(c0, t, 0.01 * diag));
            mesh.iter()
                .enumerate()
                .map(|(i, p)| {
                    let h = (((i * 31 + k * 7919) as f64 * 12.9898).sin() * 43758.5453).fract();
                    [p[0] + 2e-3 * diag * (h - 0.5), p[1], p[2] - 1e-3 * diag * h]
                })
                .collect()
        })
        .collect()
}

#[test]
fn smoothing_leaves_a_tight_cage_at_least_squares() {
    let Some((_, cage, phi, diag)) = crane("crane_f0_nestedcage_500") else {
        return;
    };
    let frames = noisy_motion(&phi, &cage.vertices, diag, 12);
    let refs: Vec<&[Point]> = frames.iter().map(Vec::as_slice).collect();
    let smooth = CageFit::new(
        phi.as_ref(),
        &cage,
        &FitOptions {
            smoothing: 1.0,
            ..FitOptions::default()
        },
    )
    .unwrap();
    let ls = CageFit::new(
        phi.as_ref(),
        &cage,
        &FitOptions {
            tau: 0.0,
            smoothing: 0.0,
            ..FitOptions::default()
        },
    )
    .unwrap();
    assert_eq!(smooth.regularised(), 0);
    assert!(smooth.smoother().is_none());
    let a = smooth.solve_sequence(&refs);
    let b = ls.solve_block(&refs, None);
    for (x, y) in a.iter().zip(&b) {
        assert!(max_dist(x, y) < 1e-12 * diag);
    }
}

#[test]
fn smoothing_removes_weakly_seen_noise_and_the_streamed_form_matches_the_whole() {
    let Some((_, cage, phi, diag)) = crane("crane_f0_loose_raw_175") else {
        return;
    };
    let frames = noisy_motion(&phi, &cage.vertices, diag, 40);
    let refs: Vec<&[Point]> = frames.iter().map(Vec::as_slice).collect();
    let opts = |smoothing: f64, lag: usize| FitOptions {
        smoothing,
        smoothing_lag: lag,
        temporal: 0.0,
        ..FitOptions::default()
    };
    let jitter = |cages: &[Vec<Point>]| -> f64 {
        let mut m = cager::metrics::MotionAccumulator::new();
        cages.iter().for_each(|c| m.push(c));
        m.jitter()
    };
    let raw = CageFit::new(phi.as_ref(), &cage, &opts(0.0, 16)).unwrap();
    let raw_cages = raw.solve_block(&refs, None);
    let fit = CageFit::new(phi.as_ref(), &cage, &opts(0.1, 100)).unwrap();
    assert!(fit.regularised() > 0);
    let whole = fit.solve_sequence(&refs);
    assert!(
        jitter(&whole) < 0.5 * jitter(&raw_cages),
        "smoothed jitter {:e}, per-frame {:e}",
        jitter(&whole),
        jitter(&raw_cages)
    );
    // A lag longer than the sequence makes the streamed smoother the whole-sequence one.
    let mut s = fit.smoother().unwrap();
    let mut streamed = Vec::new();
    let mut pending = Vec::new();
    for c in fit.solve_block(&refs, None) {
        let z = fit.smoothed_coordinates(&c);
        pending.push((c, z.clone()));
        streamed.extend(s.push(z));
    }
    assert!(streamed.is_empty());
    streamed.extend(s.finish());
    for ((k, zs), (mut c, z)) in streamed.into_iter().enumerate().zip(pending) {
        fit.apply_smoothed(&mut c, &z, &zs);
        assert!(max_dist(&c, &whole[k]) < 1e-9 * diag, "frame {k}");
    }
    // The rest frame's cage stays the rest cage's neighbour: smoothing moves it little.
    let moved = max_dist(&whole[0], &raw_cages[0]) / diag;
    assert!(moved < 0.05, "frame 0 moved {moved}");
}
