//! Tests of the checked cage generator (`generate_cage`) and of the measurements it reports
//! (`cage_quality`): each check against an independent computation, the bad inputs, and cages
//! that must fail a check. Tests on real data from ../shared/data are ignored when it is missing.

mod common;

use cager::cage::{
    cage_quality, cage_quality_with, generate_cage, generate_cage_for_animation,
    motion_frame_indices, prepare_cage, winding_numbers, CageOptions, CageQuality, MOTION_FRAMES,
};
use cager::coords::{mean_value_coordinates, CageCoordinates, Coordinates};
use cager::fit::{apply_cage, CageFit, FitOptions};
use cager::io::FrameSource;
use cager::mesh::bounding_box_diagonal;
use cager::{Error, Point, TriMesh};
use common::{
    bbox, data_dir, dist_to_mesh, ellipsoid, merged, read, self_intersecting_pairs, slice_loops,
};

// ---------------------------------------------------------------- helpers

/// The axis-aligned box [lo, hi], outward, two triangles per side.
fn cuboid(lo: Point, hi: Point) -> TriMesh {
    let v: Vec<Point> = (0..8)
        .map(|i| {
            [
                if i & 1 != 0 { hi[0] } else { lo[0] },
                if i & 2 != 0 { hi[1] } else { lo[1] },
                if i & 4 != 0 { hi[2] } else { lo[2] },
            ]
        })
        .collect();
    let quads = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    let faces = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    TriMesh::new(v, faces)
}

/// A square torus (a 4 × 4 grid of quads around the z axis × 4 around the tube): genus 1.
fn torus() -> TriMesh {
    let (nu, nv) = (8, 4);
    let mut v = Vec::new();
    for i in 0..nu {
        let a = i as f64 / nu as f64 * std::f64::consts::TAU;
        for j in 0..nv {
            let b = j as f64 / nv as f64 * std::f64::consts::TAU;
            let r = 2.0 + 0.7 * b.cos();
            v.push([r * a.cos(), r * a.sin(), 0.7 * b.sin()]);
        }
    }
    let id = |i: usize, j: usize| (i % nu) * nv + (j % nv);
    let mut f = Vec::new();
    for i in 0..nu {
        for j in 0..nv {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            f.push([a, b, c]);
            f.push([a, c, d]);
        }
    }
    TriMesh::new(v, f)
}

/// Generates a cage and checks every promise independently of the library's own measurements.
fn check_generated(
    mesh: &TriMesh,
    vertices: usize,
    offset: f64,
    what: &str,
) -> (TriMesh, CageQuality) {
    check_generated_for(mesh, &[], vertices, offset, what)
}

/// [`check_generated`] for a cage built for an animation (`frames` empty: for the mesh alone).
fn check_generated_for(
    mesh: &TriMesh,
    frames: &[Vec<Point>],
    vertices: usize,
    offset: f64,
    what: &str,
) -> (TriMesh, CageQuality) {
    let options = CageOptions {
        vertices,
        offset,
        ..CageOptions::default()
    };
    check_generated_with(mesh, frames, &options, what)
}

/// [`check_generated_for`] with the checks of `options`.
fn check_generated_with(
    mesh: &TriMesh,
    frames: &[Vec<Point>],
    options: &CageOptions,
    what: &str,
) -> (TriMesh, CageQuality) {
    let (vertices, offset) = (options.vertices, options.offset);
    let (cage, q) = if frames.is_empty() {
        generate_cage(mesh, options)
    } else {
        generate_cage_for_animation(mesh, frames, options)
    }
    .unwrap_or_else(|e| panic!("{what}: {e}"));
    eprintln!(
        "{what}: {} vertices (asked {vertices}), mean distance {:.4}, clearance {:.4}, min angle \
         {:.1}°, Φ column ratio {:.3}, {:.2} s + {:.2} s",
        q.vertices,
        q.mean_distance,
        q.clearance,
        q.min_angle_deg,
        q.min_column_ratio,
        q.seconds_build,
        q.seconds_check
    );
    assert!(
        q.failures(options).is_empty(),
        "{what}: {:?}",
        q.failures(options)
    );
    // Closed, manifold, outward: prepare_cage leaves it as it is.
    let (checked, r) = prepare_cage(cage.clone(), what).unwrap_or_else(|e| panic!("{what}: {e}"));
    assert!(!r.flipped, "{what}: inward");
    assert_eq!(checked, cage, "{what}");
    assert_eq!(q.vertices, cage.vertices.len());
    // Genus 0 by Euler's formula.
    assert_eq!(
        cage.vertices.len() as i64 - (cage.faces.len() as i64 * 3 / 2) + cage.faces.len() as i64,
        2,
        "{what}: genus"
    );
    assert_eq!(
        self_intersecting_pairs(&cage),
        0,
        "{what}: self-intersections"
    );
    let rel = (cage.vertices.len() as f64 / vertices as f64 - 1.0).abs();
    assert!(
        rel <= 0.2,
        "{what}: {} vertices for {vertices}",
        cage.vertices.len()
    );
    // Every mesh vertex inside, with the reported clearance.
    let w = winding_numbers(&cage.vertices, &cage.faces, &mesh.vertices);
    assert!(w.iter().all(|&w| w > 0.99), "{what}: a vertex outside");
    let diag = bounding_box_diagonal(&mesh.vertices);
    let clearance = mesh
        .vertices
        .iter()
        .map(|&p| dist_to_mesh(&cage, p))
        .fold(f64::INFINITY, f64::min)
        / diag;
    assert!(
        (clearance - q.clearance).abs() <= 1e-9,
        "{what}: {clearance} vs {}",
        q.clearance
    );
    assert!(clearance >= 0.25 * offset, "{what}: clearance {clearance}");
    // Φ reproduces the mesh (linear precision), and no column is near zero.
    let phi = mean_value_coordinates(&cage.vertices, &cage.faces, &mesh.vertices).unwrap();
    let back = apply_cage(phi.as_ref(), &cage.vertices);
    let err = back
        .iter()
        .zip(&mesh.vertices)
        .map(|(a, b)| (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max))
        .fold(0.0, f64::max);
    assert!(err <= 1e-9 * diag, "{what}: Φ·C misses the mesh by {err}");
    let norms: Vec<f64> = (0..phi.ncols())
        .map(|j| {
            (0..phi.nrows())
                .map(|i| phi[(i, j)].powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .collect();
    let mut sorted = norms.clone();
    sorted.sort_by(f64::total_cmp);
    let ratio = sorted[0] / sorted[sorted.len() / 2];
    assert!(
        (ratio - q.min_column_ratio).abs() <= 1e-9,
        "{what}: column ratio"
    );
    (cage, q)
}

// ---------------------------------------------------------------- generated cages

#[test]
fn a_refused_cage_carries_its_measurements_and_failed_checks() {
    // No cage of a sphere has all angles near 90°: the check must refuse it, with the table.
    let m = ellipsoid(2, [1.0, 0.6, 0.4], [0.0; 3]);
    let options = CageOptions {
        vertices: 40,
        offset: 0.05,
        min_angle_deg: 89.0,
        ..CageOptions::default()
    };
    match generate_cage(&m, &options) {
        Err(e @ Error::CageRefused { .. }) => {
            let msg = e.to_string();
            let Error::CageRefused {
                quality,
                offset,
                failures,
            } = e
            else {
                unreachable!()
            };
            assert_eq!(offset, 0.05);
            assert_eq!(failures, quality.failures(&options));
            assert!(
                quality.vertices > 0 && quality.min_angle_deg < 89.0,
                "{quality:?}"
            );
            assert!(
                failures.iter().any(|f| f.starts_with("smallest angle")),
                "{failures:?}"
            );
            assert!(
                msg.contains(&format!(
                    "({} vertices, offset 0.05) fails",
                    quality.vertices
                )),
                "{msg}"
            );
        }
        other => panic!("expected a refused cage, got {other:?}"),
    }
}

#[test]
fn ellipsoid_cage_passes_every_check() {
    let m = ellipsoid(3, [1.0, 0.8, 0.6], [0.0; 3]);
    let (cage, q) = check_generated(&m, 60, 0.05, "ellipsoid");
    // Deterministic.
    let again = generate_cage(
        &m,
        &CageOptions {
            vertices: 60,
            offset: 0.05,
            ..CageOptions::default()
        },
    )
    .unwrap();
    assert_eq!(again.0, cage, "not deterministic");
    // At the offset: the mean distance is within two offsets, and the volume not far above the
    // exact offset's ((1.14 · 0.94 · 0.74) / (1 · 0.8 · 0.6) ≈ 1.63 for this ellipsoid).
    assert!(
        q.mean_distance >= 0.05 && q.mean_distance <= 0.1,
        "{}",
        q.mean_distance
    );
    assert!(q.volume_ratio.unwrap() < 2.0, "{:?}", q.volume_ratio);
    // A looser request gives a looser cage.
    let (_, loose) = check_generated(&m, 60, 0.10, "ellipsoid loose");
    assert!(loose.mean_distance > q.mean_distance);
}

#[test]
fn a_tight_cage_is_the_same_for_one_and_two_threads() {
    // At offset 0.005 the voxel surface has 44k vertices, and its two halves are decimated at
    // once, each by its own thread when there are two.
    let m = ellipsoid(3, [1.0, 0.8, 0.6], [0.0; 3]);
    let options = CageOptions {
        vertices: 100,
        offset: 0.005,
        ..CageOptions::default()
    };
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| generate_cage(&m, &options))
            .unwrap()
    };
    let (one, q) = run(1);
    let (two, _) = run(2);
    assert_eq!(one, two);
    assert!(q.failures(&options).is_empty(), "{q:?}");
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn open_meshes_with_holes_and_pieces() {
    let Some(d) = data_dir() else { return };
    for name in ["faerie", "sydney"] {
        let m = FrameSource::open(&d.join(format!("md2/{name}.md2")))
            .unwrap()
            .read_frame(0)
            .unwrap();
        check_generated(&m, 80, 0.04, name);
    }
    let horse = FrameSource::open(&d.join("sequences/horse-gallop"))
        .unwrap()
        .read_frame(0)
        .unwrap();
    check_generated(&horse, 150, 0.03, "horse-gallop");
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn crane_250_cage_is_within_the_bar_of_nested_cages() {
    let Some(d) = data_dir() else { return };
    let m = read(&d.join("sequences/crane/mesh_0000.obj.gz"));
    let nested = read(&d.join("cages/crane_f0_nestedcage_500.obj"));
    let reference = cage_quality(&m, &nested).unwrap();
    // Offset 0.004: at 0.003 the voxel offset keeps the arm-body handle (genus 1, refused).
    let (_, q) = check_generated(&m, 250, 0.004, "crane 250");
    eprintln!(
        "crane 250: mean distance {:.4} vs Nested Cages {:.4}",
        q.mean_distance, reference.mean_distance
    );
    // The bar: within 1.5× of the Nested Cages cage of the same size (measured 1.14×).
    assert!(q.mean_distance <= 1.5 * reference.mean_distance);
}

/// RMS error (% of the diagonal) of the least-squares fit of `cage` to each frame, through the
/// fit's SVD with every direction fixed by the data (the generator projects with a QR).
fn trial_rms(mesh: &TriMesh, cage: &TriMesh, frames: &[Vec<Point>]) -> f64 {
    trial_rms_with(mesh, cage, frames, Coordinates::MeanValue)
}

/// [`trial_rms`] with Φ of the cage coordinates `coords`.
fn trial_rms_with(
    mesh: &TriMesh,
    cage: &TriMesh,
    frames: &[Vec<Point>],
    coords: Coordinates,
) -> f64 {
    let phi = coords
        .compute(&cage.vertices, &cage.faces, &mesh.vertices)
        .unwrap();
    let options = FitOptions {
        tau: 0.0,
        temporal: 0.0,
        ..FitOptions::default()
    };
    let fit = CageFit::new(phi.as_ref(), cage, &options).unwrap();
    let diag = bounding_box_diagonal(&mesh.vertices);
    let mut sum = 0.0;
    for f in frames {
        let x = apply_cage(phi.as_ref(), &fit.solve(f, None));
        sum += x
            .iter()
            .zip(f)
            .map(|(a, b)| (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>())
            .sum::<f64>();
    }
    100.0 * (sum / (frames.len() * mesh.vertices.len()) as f64).sqrt() / diag
}

/// The data folder, crane frame 0 and the generator's other 11 frames of the crane.
fn crane_motion() -> Option<(std::path::PathBuf, TriMesh, Vec<Vec<Point>>)> {
    capture_motion("crane")
}

/// A capture's rest frame and the generator's other motion frames.
fn capture_motion(name: &str) -> Option<(std::path::PathBuf, TriMesh, Vec<Vec<Point>>)> {
    let d = data_dir()?;
    let source = FrameSource::open(&d.join("sequences").join(name)).unwrap();
    let m = source.read_frame(0).unwrap();
    let frames = motion_frame_indices(source.len())
        .into_iter()
        .filter(|&k| k != 0)
        .map(|k| source.read_frame(k).unwrap().vertices)
        .collect();
    Some((d, m, frames))
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn a_cage_for_the_crane_animation_fits_it_better_than_one_for_its_rest_frame() {
    // Crane at 250 vertices and offset 0.0005, against the shared Nested Cages cage of that
    // size (252 vertices). Measured over all 175 frames (`cager fit` RMS): 0.202 for the
    // animation cage, 0.242 for the frame-0 cage, 0.207 for Nested Cages; mean distances
    // 0.0051 against their 0.0073.
    let Some((d, m, frames)) = crane_motion() else {
        return;
    };
    assert_eq!(frames.len(), MOTION_FRAMES - 1);
    let options = CageOptions {
        vertices: 250,
        offset: 0.0005,
        ..CageOptions::default()
    };
    let (rest_only, _) = generate_cage(&m, &options).unwrap();
    let (cage, q) = check_generated_for(&m, &frames, 250, 0.0005, "crane 250, animation");
    let (before, after) = (
        trial_rms(&m, &rest_only, &frames),
        trial_rms(&m, &cage, &frames),
    );
    eprintln!("crane 250: trial fit RMS {after:.4} for the animation, {before:.4} for frame 0");
    let reported = q.trial_fit_rms.expect("set for an animation");
    assert!(
        (reported - after).abs() <= 1e-6 * after,
        "{reported} vs {after}"
    );
    assert!(q.method.contains("weighted by"), "{}", q.method);
    assert!(q.method.contains("trial fit"), "{}", q.method);
    assert!(after < 0.9 * before, "{after} vs {before}");
    let nested = read(&d.join("cages/crane_f0_nestedcage_500.obj"));
    assert_both_bars("crane 250", &m, &frames, (&cage, &q), &nested);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn a_tight_samba_cage_with_handles_is_also_tried_on_a_finer_grid() {
    // Samba at 500 vertices and offset 0.0015 needs a closing for the handles between its legs
    // and its dress; on the default grid its legs stay bridged. The finer grid keeps them apart
    // above the feet, and its trial fit wins: 0.158 (0.175 against 0.212 on the default grid
    // before the decimation followed the offset surface; the full-sequence fit is 0.155, and
    // 0.148 with Nested Cages).
    let Some((_, m, frames)) = capture_motion("samba") else {
        return;
    };
    let (cage, q) = check_generated_for(&m, &frames, 500, 0.0015, "samba 500, animation");
    assert!(q.method.contains("closed"), "{}", q.method);
    assert!(q.method.contains("on the finer grid"), "{}", q.method);
    let rms = trial_rms(&m, &cage, &frames);
    assert!((q.trial_fit_rms.unwrap() - rms).abs() <= 1e-6 * rms);
    assert!(rms < 0.19, "{rms}");
    // Heights as fractions of the mesh's (the default grid's cage has one loop at both).
    for y in [0.05, 0.10] {
        let (lo, hi) = bbox(&m.vertices);
        assert_eq!(
            slice_loops(&cage, lo[1] + y * (hi[1] - lo[1])),
            2,
            "legs at t = {y}"
        );
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn a_500_vertex_crane_cage_holds_the_motion_as_well_as_nested_cages() {
    // The two bars on one cage, on the generator's 12 frames: our 500-vertex cage of
    // frame 0 at offset 0.0005 against the shared Nested Cages cage of the same size. Measured:
    // mean distance 0.0034 against 0.0030 (1.12x; bar 1.5x), and over all 175 frames `cager
    // fit` RMS 0.119 against 0.153.
    let Some((d, m, frames)) = crane_motion() else {
        return;
    };
    let nested = read(&d.join("cages/crane_f0_nestedcage_1000.obj"));
    let (ours, q) = check_generated(&m, 500, 0.0005, "crane 500");
    assert_both_bars("crane 500", &m, &frames, (&ours, &q), &nested);
}

/// The bars for `ours` (with its quality `q`) against the shared Nested Cages cage
/// `nested` of the same size: about as many vertices, a mean distance within 1.5x of theirs,
/// and a least-squares fit of `frames` no worse.
fn assert_both_bars(
    what: &str,
    m: &TriMesh,
    frames: &[Vec<Point>],
    (ours, q): (&TriMesh, &CageQuality),
    nested: &TriMesh,
) {
    let reference = cage_quality(m, nested).unwrap();
    assert!(
        q.vertices.abs_diff(nested.vertices.len()) <= 10,
        "{what}: {} vertices, {} in theirs",
        q.vertices,
        nested.vertices.len()
    );
    assert!(
        q.mean_distance <= 1.5 * reference.mean_distance,
        "{what}: mean distance {} vs {}",
        q.mean_distance,
        reference.mean_distance
    );
    let (a, b) = (trial_rms(m, ours, frames), trial_rms(m, nested, frames));
    eprintln!("{what}: least-squares RMS {a:.4} ours, {b:.4} Nested Cages");
    assert!(a <= b, "{what}: {a} vs {b}");
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn a_500_vertex_samba_cage_for_its_animation_meets_both_bars() {
    // Samba at 500 vertices and offset 0.0007: the voxel offset keeps handles between the legs
    // and the dress up to a closing of 16 offsets (two voxels), and the cage built for the
    // animation is weighted by its trial fits. Measured: mean distance 0.0033 against the
    // shared Nested Cages cage's 0.0024 (1.37x; bar 1.5x), and over all 175 frames `cager fit`
    // RMS 0.142 against 0.148.
    let Some((d, m, frames)) = capture_motion("samba") else {
        return;
    };
    let nested = read(&d.join("cages/samba_f0_nestedcage_1000.obj"));
    let (ours, q) = check_generated_for(&m, &frames, 500, 0.0007, "samba 500, animation");
    assert!(q.method.contains("closed at 16"), "{}", q.method);
    assert_both_bars("samba 500", &m, &frames, (&ours, &q), &nested);
}

#[test]
fn a_cage_for_no_animation_is_the_cage_for_the_mesh() {
    let m = ellipsoid(3, [1.0, 0.8, 0.6], [0.0; 3]);
    // At offset 0.005 the voxels are wider than the offset allows and the decimation follows
    // the offset surface, where the cages built for an animation sit a quarter voxel farther
    // out: without motion that must not change the cage either.
    for (vertices, offset) in [(40, 0.05), (60, 0.005)] {
        let options = CageOptions {
            vertices,
            offset,
            ..CageOptions::default()
        };
        let (a, qa) = generate_cage(&m, &options).unwrap();
        let (b, qb) = generate_cage_for_animation(&m, &[], &options).unwrap();
        assert_eq!(a, b, "offset {offset}");
        assert_eq!((qa.trial_fit_rms, qb.trial_fit_rms), (None, None));
        // A static "animation" has nothing to fit badly: the trial fit is exact, the cage kept.
        let still = vec![m.vertices.clone(); 2];
        let (c, qc) = generate_cage_for_animation(&m, &still, &options).unwrap();
        assert_eq!(c, a, "offset {offset}");
        assert!(qc.trial_fit_rms.unwrap() < 1e-9, "{:?}", qc.trial_fit_rms);
    }
}

#[test]
fn the_chosen_coordinates_judge_the_candidate_cages() {
    // An ellipsoid bending over three frames (x moves with y², which no cage reproduces
    // exactly), with harmonic coordinates chosen: the reported Φ column check is that of
    // harmonic Φ, and so is the trial fit.
    let m = ellipsoid(3, [1.0, 0.8, 0.6], [0.0; 3]);
    let frames: Vec<Vec<Point>> = (1..=3)
        .map(|k| {
            let bend = 0.1 * k as f64;
            m.vertices
                .iter()
                .map(|p| [p[0] + bend * p[1] * p[1], p[1], p[2]])
                .collect()
        })
        .collect();
    let harmonic = Coordinates::Harmonic { resolution: 32 };
    let options = CageOptions {
        vertices: 40,
        offset: 0.05,
        coords: harmonic,
        ..CageOptions::default()
    };
    let (cage, q) = generate_cage_for_animation(&m, &frames, &options).unwrap();
    let with_harmonic = cage_quality_with(&m, &cage, harmonic).unwrap();
    let with_mvc = cage_quality_with(&m, &cage, Coordinates::MeanValue).unwrap();
    assert_eq!(
        (q.min_column_ratio, q.min_column_vertex),
        (
            with_harmonic.min_column_ratio,
            with_harmonic.min_column_vertex
        )
    );
    assert_ne!(q.min_column_ratio, with_mvc.min_column_ratio);
    let fit_harmonic = trial_rms_with(&m, &cage, &frames, harmonic);
    let fit_mvc = trial_rms_with(&m, &cage, &frames, Coordinates::MeanValue);
    let reported = q.trial_fit_rms.expect("set for an animation");
    assert!(
        (reported - fit_harmonic).abs() <= 1e-6 * fit_harmonic,
        "{reported} vs harmonic {fit_harmonic} (MVC {fit_mvc})"
    );
    assert!(
        (fit_harmonic - fit_mvc).abs() > 1e-3 * fit_mvc,
        "{fit_harmonic} vs {fit_mvc}"
    );
    assert!(q.failures(&options).is_empty(), "{q:?}");
}

#[test]
fn bad_animation_frames_are_clear_errors() {
    let m = ellipsoid(2, [1.0, 0.8, 0.6], [0.0; 3]);
    let options = CageOptions {
        vertices: 20,
        offset: 0.05,
        ..CageOptions::default()
    };
    let msg = |frames: &[Vec<Point>]| match generate_cage_for_animation(&m, frames, &options) {
        Err(Error::Invalid(s)) => s,
        other => panic!("expected Error::Invalid, got {:?}", other.map(|r| r.1)),
    };
    let short = vec![m.vertices.clone(), m.vertices[1..].to_vec()];
    let s = msg(&short);
    assert!(
        s.contains("frame 1") && s.contains(&format!("expected {}", m.vertices.len())),
        "{s}"
    );
    let mut nan = m.vertices.clone();
    nan[7][2] = f64::NAN;
    let s = msg(&[nan]);
    assert!(
        s.contains("frame 0, vertex 7") && s.contains("non-finite"),
        "{s}"
    );
}

#[test]
fn motion_frames_are_evenly_spaced_and_include_both_ends() {
    assert_eq!(motion_frame_indices(0), Vec::<usize>::new());
    assert_eq!(motion_frame_indices(5), vec![0, 1, 2, 3, 4]);
    let k = motion_frame_indices(175);
    assert_eq!(k.len(), MOTION_FRAMES);
    assert_eq!((k[0], k[MOTION_FRAMES - 1]), (0, 174));
    let gaps: Vec<usize> = k.windows(2).map(|w| w[1] - w[0]).collect();
    assert!(gaps.iter().all(|&g| g == 15 || g == 16), "{gaps:?}");
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn a_closing_removes_the_handles_between_arms_and_body() {
    // Samba frame 0 at offset 0.004: the plain voxel offset keeps the gaps between the arms and
    // the dress as handles (genus 1, refused); the morphological closing fills them.
    let Some(d) = data_dir() else { return };
    let m = read(&d.join("sequences/samba/mesh_0000.obj.gz"));
    let (_, q) = check_generated(&m, 250, 0.004, "samba 250");
    assert!(q.method.contains("closed"), "{}", q.method);
    assert_eq!(q.genus, 0);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn a_reopened_closing_that_stops_above_the_target_gives_way_to_the_whole_one() {
    // Camel at 200 vertices and offset 0.005 needs a closing of 4 offsets. Opened again, the
    // gaps it gives back need more vertices than asked for (its decimation stopped at 214, mean
    // distance 0.0131); the whole closing reaches 200 (0.0121), and is kept.
    let Some(d) = data_dir() else { return };
    let m = read(&d.join("meshes/camel.off"));
    let (_, q) = check_generated(&m, 200, 0.005, "camel 200");
    assert!(q.method.contains("closed at 4"), "{}", q.method);
    assert!(q.method.contains("not opened again"), "{}", q.method);
    assert_eq!(q.vertices, 200);
}

/// A body with a hand on its hip (the arm and the body close a window: a handle) and, on the
/// other side, an arm hanging 0.2 from it (a gap, no handle).
fn hand_on_hip() -> TriMesh {
    let parts = [
        ellipsoid(4, [0.5, 1.5, 0.5], [0.0, 0.0, 0.0]), // body
        ellipsoid(3, [0.45, 0.12, 0.12], [0.75, 0.8, 0.0]), // upper arm
        ellipsoid(3, [0.12, 0.55, 0.12], [1.05, 0.35, 0.0]), // forearm
        ellipsoid(3, [0.4, 0.12, 0.12], [0.75, -0.15, 0.0]), // hand on the hip
        ellipsoid(3, [0.3, 0.12, 0.12], [-0.6, 1.0, 0.0]), // other shoulder
        ellipsoid(3, [0.12, 0.8, 0.12], [-0.82, 0.2, 0.0]), // hanging arm
    ];
    parts[1..]
        .iter()
        .fold(parts[0].clone(), |m, p| merged(&m, p))
}

#[test]
fn a_closing_plugs_the_handle_and_leaves_the_other_gaps_open() {
    // At offset 0.008 the window between the bent arm and the body survives the voxel offset
    // (genus 1, refused) and takes a closing of 8 offsets, which would also fill the 0.2 gap
    // beside the hanging arm. Only the window stays plugged, so the cage has its own branch for
    // the hanging arm (a closed solid left as it is has one loop at these heights).
    let m = hand_on_hip();
    let (cage, q) = check_generated(&m, 300, 0.008, "hand on hip");
    assert!(q.method.contains("closed"), "{}", q.method);
    assert_eq!(q.genus, 0);
    for y in [-0.3, 0.0, 0.4] {
        assert_eq!(
            slice_loops(&cage, y),
            2,
            "y = {y}: the body with the bent arm, the hanging arm"
        );
    }
}

/// Two legs (ellipsoids 0.5 wide, `gap` apart at their widest) joined by a hip.
fn two_legs(gap: f64) -> TriMesh {
    let x = 0.5 + gap / 2.0;
    let legs = merged(
        &ellipsoid(4, [0.5, 2.0, 0.5], [-x, 0.0, 0.0]),
        &ellipsoid(4, [0.5, 2.0, 0.5], [x, 0.0, 0.0]),
    );
    merged(&legs, &ellipsoid(4, [x + 0.6, 0.5, 0.55], [0.0, 1.8, 0.0]))
}

#[test]
fn legs_nearer_than_twice_the_offset_keep_their_own_branches() {
    // At offset 0.05 (0.26 in the mesh's units, its diagonal being 5.2) the plain offset
    // surfaces of legs 0.5 apart overlap: each reaches 0.26 out, plus the voxels' half
    // diagonal. The generator separates them,
    // keeping at least 0.3 × offset from the mesh between them, so the cage has two loops
    // around the legs where the plain one has a single loop around both.
    let m = two_legs(0.5);
    let (cage, q) = check_generated(&m, 120, 0.05, "two legs");
    assert!(q.method.contains("parts separated"), "{}", q.method);
    for y in [-1.0, -0.4, 0.2, 0.8] {
        assert_eq!(slice_loops(&cage, y), 2, "two legs, y = {y}");
    }
    let diag = bounding_box_diagonal(&m.vertices);
    // The clearance gives way only between the legs: the outer sides keep the offset.
    assert!(
        q.clearance >= 0.3 * 0.05 * 0.999 && q.clearance < 0.05,
        "{}",
        q.clearance
    );
    let outer = m
        .vertices
        .iter()
        .filter(|p| p[0].abs() > 0.5 + 0.25 + 0.4)
        .map(|&p| dist_to_mesh(&cage, p))
        .fold(f64::INFINITY, f64::min);
    assert!(outer >= 0.05 * diag * 0.999, "outer side {outer} < offset");

    // Asking for the full offset everywhere (min_clearance 1) keeps one branch.
    let options = CageOptions {
        vertices: 120,
        offset: 0.05,
        min_clearance: 1.0,
        ..CageOptions::default()
    };
    let (plain, pq) = generate_cage(&m, &options).unwrap();
    assert!(!pq.method.contains("separated"), "{}", pq.method);
    assert!(pq.clearance >= 0.05 * 0.999);
    assert_eq!(slice_loops(&plain, -0.4), 1);
    // Separated, the cage follows the legs: it lies closer to the mesh.
    assert!(q.mean_distance < pq.mean_distance);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn crane_legs_get_their_own_branches_at_four_percent() {
    // The crane's legs are 7.5-9.7 % of the diagonal apart below 0.15 of its height: a plain
    // 4 % offset merges them. Its 250-vertex cage keeps them apart there.
    let Some(d) = data_dir() else { return };
    let m = read(&d.join("sequences/crane/mesh_0000.obj.gz"));
    let (cage, q) = check_generated(&m, 250, 0.04, "crane 250 at 4 %");
    assert!(q.method.contains("parts separated"), "{}", q.method);
    let (lo, hi) = m
        .vertices
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p[1]), hi.max(p[1]))
        });
    for t in [0.05, 0.1, 0.15] {
        let y = lo + t * (hi - lo);
        assert_eq!(slice_loops(&m, y), 2, "the crane's legs at height {t}");
        assert_eq!(slice_loops(&cage, y), 2, "the cage's legs at height {t}");
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn a_vertex_the_mesh_barely_sees_is_collapsed_away() {
    // Sydney frame 0, 300 vertices at offset 0.15: the decimated cage has a vertex whose column
    // of Φ is 0.042 of the median (under the 0.05 check; the cage was refused before). The
    // generator collapses such vertices away from that cage, under every check.
    let Some(d) = data_dir() else { return };
    let m = FrameSource::open(&d.join("md2/sydney.md2"))
        .unwrap()
        .read_frame(0)
        .unwrap();
    let (cage, q) = check_generated(&m, 300, 0.15, "sydney 300 at 0.15");
    assert!(
        q.method.contains("barely seen vertices collapsed away"),
        "{}",
        q.method
    );
    assert!(
        q.min_column_ratio >= 0.05 && cage.vertices.len() < 300,
        "{q:?}"
    );
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn barely_seen_vertices_are_collapsed_away_instead_of_refusing_the_cage() {
    // Armadillo (meshes/) at 300 vertices and offset 0.005, asked for a smallest column of Φ of
    // 0.12 of the median: its decimated cage has a vertex in a crease at 0.099 (measured), so it
    // would be refused, and the vertices under twice the asked ratio are collapsed away from it
    // instead (at most 8). Their collapses may make thinner angles (8°) and sharper folds than
    // the decimation allows; every check still holds.
    let Some(d) = data_dir() else { return };
    let m = read(&d.join("meshes/armadillo.off"));
    let options = CageOptions {
        vertices: 300,
        offset: 0.005,
        min_column_ratio: 0.12,
        ..CageOptions::default()
    };
    let (cage, q) = check_generated_with(&m, &[], &options, "armadillo 300 at 0.005");
    let dropped: usize = q
        .method
        .split(", ")
        .find_map(|part| part.strip_suffix(" barely seen vertices collapsed away"))
        .unwrap_or_else(|| panic!("no vertex collapsed away: {}", q.method))
        .parse()
        .unwrap();
    assert!((1..=8).contains(&dropped), "{dropped}: {}", q.method);
    assert!(
        (298..=300).contains(&(cage.vertices.len() + dropped)),
        "{} vertices after {dropped} collapsed away",
        cage.vertices.len()
    );
    assert!(q.min_column_ratio >= options.min_column_ratio, "{q:?}");
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn eight_vertex_requests_on_spiky_shapes_get_a_box() {
    // The hand-made cages of these pairs have 8 vertices; decimation alone stops at 11-19.
    let Some(d) = data_dir() else { return };
    for name in ["seahorse", "spikybox", "wiresphere", "worm"] {
        let m = read(&d.join(format!("pairs/{name}/{name}.obj")));
        let (cage, q) = check_generated(&m, 8, 0.05, name);
        assert_eq!((cage.vertices.len(), q.method.as_str()), (8, "offset box"));
    }
}

// ---------------------------------------------------------------- bad input

#[test]
fn bad_inputs_are_clear_errors() {
    let m = ellipsoid(2, [1.0, 0.8, 0.6], [0.0; 3]);
    let opts = |vertices: usize, offset: f64| CageOptions {
        vertices,
        offset,
        ..CageOptions::default()
    };
    let msg = |mesh: &TriMesh, o: CageOptions| match generate_cage(mesh, &o) {
        Err(Error::Invalid(s)) => s,
        Err(e) => panic!("expected Error::Invalid, got {e:?}"),
        Ok(_) => panic!("expected an error"),
    };
    assert!(msg(&TriMesh::default(), opts(60, 0.05)).contains("no vertices"));
    let no_faces = TriMesh::new(m.vertices.clone(), vec![]);
    assert!(msg(&no_faces, opts(60, 0.05)).contains("no faces"));
    let mut nan = m.clone();
    nan.vertices[7][1] = f64::NAN;
    let s = msg(&nan, opts(60, 0.05));
    assert!(s.contains("vertex 7") && s.contains("non-finite"), "{s}");
    let mut out_of_range = m.clone();
    out_of_range.faces[3][2] = 5000;
    assert!(msg(&out_of_range, opts(60, 0.05)).contains("face 3"));
    for n in [0, 3] {
        let s = msg(&m, opts(n, 0.05));
        assert!(
            s.contains(&format!("{n} cage vertices")) && s.contains("at least 4"),
            "{s}"
        );
    }
    let s = msg(&m, opts(m.vertices.len() + 1, 0.05));
    assert!(s.contains(&format!("{} vertices", m.vertices.len())), "{s}");
    for off in [0.0, -0.02, f64::NAN, f64::INFINITY] {
        let s = msg(&m, opts(60, off));
        assert!(s.contains("offset") && s.contains("positive"), "{off}: {s}");
    }
    let point = TriMesh::new(vec![[1.0, 2.0, 3.0]; 10], vec![[0, 1, 2]]);
    assert!(msg(&point, opts(4, 0.05)).contains("coincide"));
}

// ---------------------------------------------------------------- the measurements catch bad cages

#[test]
fn quality_flags_bad_cages() {
    let m = ellipsoid(2, [1.0, 0.8, 0.6], [0.0; 3]);
    let opts = CageOptions::default();
    let has = |q: &CageQuality, what: &str| q.failures(&opts).iter().any(|f| f.contains(what));

    let good = cuboid([-1.2, -1.0, -0.8], [1.2, 1.0, 0.8]);
    let q = cage_quality(&m, &good).unwrap();
    assert!(q.closed_manifold && q.outward && q.genus == 0 && q.self_intersections == 0);
    assert_eq!(q.vertices_outside, 0);
    let box_angle = (1.6f64 / 2.4).atan().to_degrees(); // the 2.4 × 1.6 sides' diagonals
    assert!(
        (q.min_angle_deg - box_angle).abs() < 1e-9,
        "{}",
        q.min_angle_deg
    );
    // The box is 0.2 away from the ellipsoid's tips along every axis.
    let diag = bounding_box_diagonal(&m.vertices);
    assert!((q.clearance - 0.2 / diag).abs() < 1e-9, "{}", q.clearance);
    assert!(q.volume_ratio.unwrap() > 1.0);

    let mut inward = good.clone();
    inward.faces.iter_mut().for_each(|t| t.swap(1, 2));
    let q = cage_quality(&m, &inward).unwrap();
    assert!(!q.outward && q.min_winding_number < -0.99);
    assert!(has(&q, "inward") && has(&q, "outside"));

    let small = cuboid([-0.5, -0.5, -0.5], [0.5, 0.5, 0.5]);
    let q = cage_quality(&m, &small).unwrap();
    assert!(q.vertices_outside > 0 && has(&q, "outside"));

    let two = merged(&good, &cuboid([0.0, 0.0, 0.0], [2.0, 2.0, 2.0]));
    let q = cage_quality(&m, &two).unwrap();
    assert!(!q.closed_manifold && q.self_intersections > 0);
    assert!(has(&q, "2-manifold") && has(&q, "intersecting"));

    let q = cage_quality(&m, &torus()).unwrap();
    assert_eq!(q.genus, 1);
    assert!(has(&q, "genus 1"));
    let allow = CageOptions {
        max_genus: 1,
        ..CageOptions::default()
    };
    assert!(!q.failures(&allow).iter().any(|f| f.contains("genus")));

    // Angles below the threshold are named (the box's smallest is 33.69°).
    let strict = CageOptions {
        min_angle_deg: 50.0,
        ..CageOptions::default()
    };
    let q = cage_quality(&m, &good).unwrap();
    assert!(q
        .failures(&strict)
        .iter()
        .any(|f| f.contains("smallest angle 33.69°")));
    // So is a vertex count far from the one asked for.
    let mut asked = q.clone();
    asked.requested_vertices = 100;
    assert!(has(&asked, "8 vertices for 100 asked"));
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn quality_flags_a_vertex_the_mesh_barely_sees() {
    let Some(d) = data_dir() else { return };
    let m = read(&d.join("sequences/crane/mesh_0000.obj.gz"));
    let opts = CageOptions::default();
    let raw = read(&d.join("cages/crane_f0_loose_raw_99.obj"));
    let q = cage_quality(&m, &raw).unwrap();
    assert!(q.min_column_ratio < 0.01, "{}", q.min_column_ratio);
    assert!(q.failures(&opts).iter().any(|f| f.contains("barely seen")));
    let clean = read(&d.join("cages/crane_f0_loose_98.obj"));
    let q = cage_quality(&m, &clean).unwrap();
    assert!(q.min_column_ratio > 0.05, "{}", q.min_column_ratio);
    assert!(q.failures(&opts).is_empty(), "{:?}", q.failures(&opts));
}
