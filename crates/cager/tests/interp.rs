//! Shape-space interpolation: exact rotations and stretches on synthetic poses, key poses
//! reproduced, cage-space against mesh-space interpolation on crane, and the argument errors.

mod common;

use cager::container::CagerFile;
use cager::interp::{
    blend_linear, check_keys, check_weights, inbetween_weights, write_inbetweens, InterpMethod,
    PoseSpace, RigidInterpolator,
};
use cager::io::read_mesh;
use cager::mesh::bounding_box_diagonal;
use cager::Point;
use common::max_dist;
use std::sync::OnceLock;

/// Crane frames 0, 8, .., 168 fitted with the tight 252-vertex Nested Cage.
fn crane() -> Option<&'static CagerFile> {
    static F: OnceLock<Option<CagerFile>> = OnceLock::new();
    F.get_or_init(|| common::crane_every_8th().map(|(_, file, _)| file))
        .as_ref()
}

/// A closed octahedron centred at the origin, subdivided once (18 vertices, 32 faces).
fn octahedron() -> (Vec<Point>, Vec<[usize; 3]>) {
    let (m, _) = common::subdivide(&common::octahedron());
    (m.vertices, m.faces)
}

fn rot_z(p: &[Point], deg: f64, t: Point) -> Vec<Point> {
    let (s, c) = deg.to_radians().sin_cos();
    p.iter()
        .map(|q| {
            [
                c * q[0] - s * q[1] + t[0],
                s * q[0] + c * q[1] + t[1],
                q[2] + t[2],
            ]
        })
        .collect()
}

#[test]
fn rigid_blend_of_rotations_rotates_and_linear_shrinks() {
    let (v, f) = octahedron();
    let k1 = rot_z(&v, 120.0, [3.0, 0.0, 0.0]);
    let r = RigidInterpolator::new(&v, &f, &[&v, &k1]).unwrap();
    let half = r.pose(&[0.5, 0.5]).unwrap();
    let expected = rot_z(&v, 60.0, [1.5, 0.0, 0.0]);
    assert!(
        max_dist(&half, &expected) < 1e-12,
        "{}",
        max_dist(&half, &expected)
    );
    // Linear blending collapses the rotating shape: radius × cos 60° in the xy plane.
    let lin = blend_linear(&[&v, &k1], &[0.5, 0.5]).unwrap();
    let r0 = ((lin[0][0] - 1.5).powi(2) + lin[0][1].powi(2)).sqrt();
    assert!((r0 - 0.5).abs() < 1e-12, "{r0}");
}

#[test]
fn three_keys_blend_rotation_angles_and_stretch_linearly() {
    let (v, f) = octahedron();
    let k1 = rot_z(&v, 90.0, [0.0; 3]);
    let k2 = rot_z(&v, 150.0, [0.0; 3]);
    let r = RigidInterpolator::new(&v, &f, &[&v, &k1, &k2]).unwrap();
    // Angles blend on SO(3): 0.5·90 + 0.3·150 = 90 degrees.
    let p = r.pose(&[0.2, 0.5, 0.3]).unwrap();
    assert!(max_dist(&p, &k1) < 1e-12, "{}", max_dist(&p, &k1));

    // Stretch blends linearly: scales 1 and 3 → 2 halfway (a log blend would give √3).
    let s3: Vec<Point> = v
        .iter()
        .map(|q| [3.0 * q[0], 3.0 * q[1], 3.0 * q[2]])
        .collect();
    let s2: Vec<Point> = v
        .iter()
        .map(|q| [2.0 * q[0], 2.0 * q[1], 2.0 * q[2]])
        .collect();
    let r = RigidInterpolator::new(&v, &f, &[&v, &s3]).unwrap();
    let p = r.pose(&[0.5, 0.5]).unwrap();
    assert!(max_dist(&p, &s2) < 1e-12, "{}", max_dist(&p, &s2));
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn each_key_weight_returns_its_key_on_the_crane_cage() {
    let Some(file) = crane() else { return };
    let keys = [0usize, 5, 11];
    let cages: Vec<Vec<Point>> = keys.iter().map(|&k| file.cage_f64(k)).collect();
    let refs: Vec<&[Point]> = cages.iter().map(Vec::as_slice).collect();
    let rest = &file.header.rest_cage;
    let r = RigidInterpolator::new(&rest.vertices, &rest.faces, &refs).unwrap();
    assert_eq!(r.degenerate_triangles(), 0);
    let diag = bounding_box_diagonal(&rest.vertices);
    for (k, cage) in cages.iter().enumerate() {
        let mut w = [0.0; 3];
        w[k] = 1.0;
        let p = r.pose(&w).unwrap();
        let d = max_dist(&p, cage) / diag;
        assert!(d < 1e-9, "key {k}: {d}");
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn cage_space_rigid_interpolation_is_close_to_mesh_space() {
    let Some(file) = crane() else { return };
    let h = &file.header;
    let (a, b) = (1usize, 14usize); // frames 8 and 112 of the sequence
    let space = PoseSpace::new(file, &[a, b], InterpMethod::Rigid).unwrap();
    let linear =
        PoseSpace::with_coordinates(file, space.phi.clone(), &[a, b], InterpMethod::Linear)
            .unwrap();
    let keys: Vec<Vec<Point>> = [a, b]
        .iter()
        .map(|&k| cager::fit::apply_cage(space.phi.as_ref(), &file.cage_f64(k)))
        .collect();
    let refs: Vec<&[Point]> = keys.iter().map(Vec::as_slice).collect();
    let mesh_interp =
        RigidInterpolator::new(&h.rest_mesh.vertices, &h.rest_mesh.faces, &refs).unwrap();
    let diag = bounding_box_diagonal(&h.rest_mesh.vertices);
    let rms = |x: &[Point], y: &[Point]| {
        100.0
            * (x.iter()
                .zip(y)
                .map(|(p, q)| (0..3).map(|c| (p[c] - q[c]).powi(2)).sum::<f64>())
                .sum::<f64>()
                / x.len() as f64)
                .sqrt()
            / diag
    };
    let (mut worst_rigid, mut worst_linear) = (0.0f64, 0.0f64);
    for t in [0.25, 0.5, 0.75] {
        let w = [1.0 - t, t];
        let on_cage = space.mesh(&w).unwrap().vertices;
        let on_mesh = mesh_interp.pose(&w).unwrap();
        let lin = linear.mesh(&w).unwrap().vertices;
        worst_rigid = worst_rigid.max(rms(&on_cage, &on_mesh));
        worst_linear = worst_linear.max(rms(&lin, &on_mesh));
    }
    eprintln!(
        "frames 8 → 112: cage-space rigid vs mesh-space rigid RMS {worst_rigid:.4} % of the \
         diagonal; linear vs mesh-space rigid {worst_linear:.4} %"
    );
    // The cage blend must be closer to the mesh-space reference than plain linear blending.
    assert!(
        worst_rigid < worst_linear,
        "{worst_rigid} vs {worst_linear}"
    );
    // Measured: 0.19 % (linear: 4.99 %).
    assert!(worst_rigid < 0.4, "{worst_rigid}");
    // And the ends are the key reconstructions.
    let end = space.mesh(&[0.0, 1.0]).unwrap().vertices;
    assert!(max_dist(&end, &keys[1]) / diag < 1e-9);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn inbetweens_are_written_and_end_on_the_keys() {
    let Some(file) = crane() else { return };
    let space = PoseSpace::new(file, &[0, 3], InterpMethod::Linear).unwrap();
    let out = tempfile::tempdir().unwrap();
    let names = write_inbetweens(&space, 4, out.path(), "obj", &|_, _| {}).unwrap();
    assert_eq!(names.len(), 4);
    let last = read_mesh(&out.path().join(&names[3])).unwrap();
    let expected = cager::fit::apply_cage(space.phi.as_ref(), &file.cage_f64(3));
    let diag = bounding_box_diagonal(&expected);
    assert!(max_dist(&last.vertices, &expected) / diag < 1e-12);
    assert_eq!(last.faces, file.header.rest_mesh.faces);
}

#[test]
fn bad_arguments_are_clear_errors() {
    let e = check_weights(&[0.2, 0.5, 0.2], 3).unwrap_err().to_string();
    assert!(e.contains("sum to 0.9"), "{e}");
    let e = check_weights(&[0.5, 0.5], 3).unwrap_err().to_string();
    assert!(e.contains("2 weights for 3 key frames"), "{e}");
    let e = check_weights(&[f64::NAN, 1.0], 2).unwrap_err().to_string();
    assert!(e.contains("not finite"), "{e}");
    assert!(
        check_weights(&[1.5, -0.5], 2).is_ok(),
        "extrapolation is allowed"
    );
    let e = check_keys(&[0, 200], 175).unwrap_err().to_string();
    assert!(
        e.contains("unknown key frame 200") && e.contains("0 to 174"),
        "{e}"
    );
    assert!(check_keys(&[], 175).is_err());
    let e = inbetween_weights(1).unwrap_err().to_string();
    assert!(e.contains("at least 2"), "{e}");

    let (v, f) = octahedron();
    let short = &v[..5];
    let e = RigidInterpolator::new(&v, &f, &[&v, short])
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("key pose 1 has 5 vertices"), "{e}");
    let e = blend_linear(&[&v, short], &[0.5, 0.5])
        .unwrap_err()
        .to_string();
    assert!(e.contains("key pose 1 has 5 vertices"), "{e}");
    let r = RigidInterpolator::new(&v, &f, &[&v]).unwrap();
    assert!(r.pose(&[0.5, 0.5]).is_err());
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn an_unknown_key_frame_is_a_clear_error() {
    let Some(file) = crane() else { return };
    let e = PoseSpace::new(file, &[0, 99], InterpMethod::Rigid)
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("unknown key frame 99"), "{e}");
}

/// Timings for BENCHMARKS.md, Applications (printed, never asserted). Run with
/// `CAGER_BENCH_FILE=crane.cager cargo test --release -p cager --test interp -- --ignored --nocapture`
/// (without the variable: the 22-frame fixture).
#[test]
#[ignore]
fn measure_cage_against_mesh_interpolation() {
    use std::time::Instant;
    let owned;
    let file = match std::env::var_os("CAGER_BENCH_FILE") {
        Some(p) => {
            owned = CagerFile::read(std::path::Path::new(&p)).unwrap();
            &owned
        }
        None => match crane() {
            Some(f) => f,
            None => return,
        },
    };
    let h = &file.header;
    let frames = file.frame_count();
    let (a, b) = if frames > 120 {
        (10, 120)
    } else {
        (1, frames - 1)
    };
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let t = Instant::now();
    let space = PoseSpace::new(file, &[a, b], InterpMethod::Rigid).unwrap();
    let setup_total = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let cage_keys: Vec<Vec<Point>> = [a, b].iter().map(|&k| file.cage_f64(k)).collect();
    let crefs: Vec<&[Point]> = cage_keys.iter().map(Vec::as_slice).collect();
    let cage_interp =
        RigidInterpolator::new(&h.rest_cage.vertices, &h.rest_cage.faces, &crefs).unwrap();
    let setup_cage = t.elapsed().as_secs_f64();
    let keys: Vec<Vec<Point>> = [a, b]
        .iter()
        .map(|&k| cager::fit::apply_cage(space.phi.as_ref(), &file.cage_f64(k)))
        .collect();
    let refs: Vec<&[Point]> = keys.iter().map(Vec::as_slice).collect();
    let t = Instant::now();
    let mesh_interp =
        RigidInterpolator::new(&h.rest_mesh.vertices, &h.rest_mesh.faces, &refs).unwrap();
    let setup_mesh = t.elapsed().as_secs_f64();
    let ts: Vec<f64> = (1..30).map(|i| i as f64 / 30.0).collect();
    let (mut t_cage, mut t_cage_mesh, mut t_mesh) = (vec![], vec![], vec![]);
    let diag = bounding_box_diagonal(&h.rest_mesh.vertices);
    let (mut rms_worst, mut max_worst, mut lin_worst) = (0.0f64, 0.0f64, 0.0f64);
    let linear =
        PoseSpace::with_coordinates(file, space.phi.clone(), &[a, b], InterpMethod::Linear)
            .unwrap();
    for &x in &ts {
        let w = [1.0 - x, x];
        let t0 = Instant::now();
        let c = cage_interp.pose(&w).unwrap();
        t_cage.push(t0.elapsed().as_secs_f64());
        let t0 = Instant::now();
        let on_cage = space.mesh(&w).unwrap().vertices;
        t_cage_mesh.push(t0.elapsed().as_secs_f64());
        let t0 = Instant::now();
        let on_mesh = mesh_interp.pose(&w).unwrap();
        t_mesh.push(t0.elapsed().as_secs_f64());
        assert_eq!(c.len(), h.rest_cage.vertices.len());
        let d: Vec<f64> = on_cage
            .iter()
            .zip(&on_mesh)
            .map(|(p, q)| (0..3).map(|k| (p[k] - q[k]).powi(2)).sum::<f64>().sqrt())
            .collect();
        let rms = (d.iter().map(|x| x * x).sum::<f64>() / d.len() as f64).sqrt();
        rms_worst = rms_worst.max(100.0 * rms / diag);
        let lin = linear.mesh(&w).unwrap().vertices;
        let lrms = (lin
            .iter()
            .zip(&on_mesh)
            .map(|(p, q)| (0..3).map(|k| (p[k] - q[k]).powi(2)).sum::<f64>())
            .sum::<f64>()
            / lin.len() as f64)
            .sqrt();
        lin_worst = lin_worst.max(100.0 * lrms / diag);
        max_worst = max_worst.max(100.0 * d.iter().cloned().fold(0.0, f64::max) / diag);
    }
    let (pc, pcm, pm) = (median(t_cage), median(t_cage_mesh), median(t_mesh));
    println!(
        "keys {a},{b}; n = {}, m = {}",
        h.rest_mesh.vertices.len(),
        h.rest_cage.vertices.len()
    );
    println!("setup: cage interpolator {:.3} ms, mesh interpolator {:.3} ms (ratio {:.1}x); PoseSpace::new with Φ {:.3} s",
        1e3 * setup_cage, 1e3 * setup_mesh, setup_mesh / setup_cage, setup_total);
    println!("per pose (median of 29): cage solve {:.4} ms, cage solve + Φ product {:.4} ms, mesh solve {:.4} ms",
        1e3 * pc, 1e3 * pcm, 1e3 * pm);
    println!(
        "speed-up: cage solve {:.1}x, with Φ product {:.1}x; setup + 29 poses: {:.1}x",
        pm / pc,
        pm / pcm,
        (setup_mesh + 29.0 * pm) / (setup_cage + 29.0 * pcm)
    );
    println!("distance cage-space vs mesh-space (worst of 29): RMS {rms_worst:.4} %, max {max_worst:.4} % of the diagonal; linear vs mesh-space rigid RMS {lin_worst:.4} %");

    // One new pose of the mesh from new weights, three keys.
    let keys3 = if frames > 90 {
        vec![0, 40, 90]
    } else {
        vec![0, frames / 2, frames - 1]
    };
    let space3 =
        PoseSpace::with_coordinates(file, space.phi.clone(), &keys3, InterpMethod::Rigid).unwrap();
    let lin3 =
        PoseSpace::with_coordinates(file, space.phi.clone(), &keys3, InterpMethod::Linear).unwrap();
    let (mut tr, mut tl) = (vec![], vec![]);
    for i in 0..200 {
        let u = (i as f64 * 0.618034).fract();
        let v = (1.0 - u) * (i as f64 * 0.414214).fract();
        let w = [u, v, 1.0 - u - v];
        let t0 = Instant::now();
        let m = space3.mesh(&w).unwrap();
        tr.push(t0.elapsed().as_secs_f64());
        let t0 = Instant::now();
        let l = lin3.mesh(&w).unwrap();
        tl.push(t0.elapsed().as_secs_f64());
        assert_eq!(m.vertices.len(), l.vertices.len());
    }
    let worst = |v: &[f64]| {
        let mut s = v.to_vec();
        s.sort_by(f64::total_cmp);
        s[s.len() * 9 / 10]
    };
    println!("new pose from new weights, keys {keys3:?}, 200 poses: rigid median {:.3} ms (90th percentile {:.3}), linear median {:.3} ms (90th percentile {:.3})",
        1e3 * median(tr.clone()), 1e3 * worst(&tr), 1e3 * median(tl.clone()), 1e3 * worst(&tl));
}

/// A closed tube along x (rings of 8 vertices, capped), and the same tube bent by `angle`
/// radians about the z axis through (0, radius, 0): the centre line keeps its length.
fn tube(angle: f64) -> (Vec<Point>, Vec<[usize; 3]>) {
    let (rings, around, len) = (25, 8, 4.0);
    let radius = len / angle.max(1e-9);
    let place = |x: f64, y: f64, z: f64| -> Point {
        if angle == 0.0 {
            return [x, y, z];
        }
        let (phi, r) = (x / radius, radius - y);
        [r * phi.sin(), radius - r * phi.cos(), z]
    };
    let mut v = Vec::new();
    for i in 0..rings {
        let x = len * i as f64 / (rings - 1) as f64;
        for j in 0..around {
            let a = std::f64::consts::TAU * j as f64 / around as f64;
            v.push(place(x, 0.3 * a.cos(), 0.3 * a.sin()));
        }
    }
    let (c0, c1) = (v.len(), v.len() + 1);
    v.push(place(0.0, 0.0, 0.0));
    v.push(place(len, 0.0, 0.0));
    let mut f = Vec::new();
    for i in 0..rings - 1 {
        for j in 0..around {
            let (a, b) = (i * around + j, i * around + (j + 1) % around);
            let (c, d) = (a + around, b + around);
            f.push([a, b, d]);
            f.push([a, d, c]);
        }
    }
    for j in 0..around {
        let (a, b) = (j, (j + 1) % around);
        f.push([c0, b, a]);
        let (a, b) = (
            (rings - 1) * around + j,
            (rings - 1) * around + (j + 1) % around,
        );
        f.push([c1, a, b]);
    }
    (v, f)
}

fn dist(a: Point, b: Point) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

fn edge_lengths(p: &[Point], f: &[[usize; 3]]) -> Vec<f64> {
    let mut e: Vec<[usize; 2]> = f
        .iter()
        .flat_map(|t| (0..3).map(move |c| [t[c].min(t[(c + 1) % 3]), t[c].max(t[(c + 1) % 3])]))
        .collect();
    e.sort_unstable();
    e.dedup();
    e.iter().map(|&[a, b]| dist(p[a], p[b])).collect()
}

/// Straight and bent by 180°: the halfway blend keeps the tube's edge lengths (both keys have
/// nearly the same), which the linear blend shrinks, and lowers the energy of its rigid start;
/// each key weight returns its key, and the result is the same on 1 and 2 threads.
#[test]
fn shells_blend_keeps_lengths_and_reproduces_keys() {
    use cager::shells::ShellInterpolator;
    let (rest, f) = tube(0.0);
    let (bent, _) = tube(std::f64::consts::PI);
    let s = ShellInterpolator::new(&rest, &f, &[&rest, &bent]).unwrap();
    assert_eq!(s.hinge_count(), edge_lengths(&rest, &f).len());
    for (w, key) in [([1.0, 0.0], &rest), ([0.0, 1.0], &bent)] {
        let p = s.pose(&w).unwrap();
        assert!(max_dist(&p.positions, key) < 1e-9, "{w:?}");
    }
    let half = s.pose(&[0.5, 0.5]).unwrap();
    assert!(half.energy[1] < 0.5 * half.energy[0], "{:?}", half.energy);
    let target: Vec<f64> = edge_lengths(&rest, &f)
        .iter()
        .zip(edge_lengths(&bent, &f))
        .map(|(a, b)| 0.5 * (a + b))
        .collect();
    let worst = |p: &[Point]| {
        edge_lengths(p, &f)
            .iter()
            .zip(&target)
            .map(|(l, t)| (l / t - 1.0).abs())
            .fold(0.0f64, f64::max)
    };
    let linear = blend_linear(&[&rest, &bent], &[0.5, 0.5]).unwrap();
    assert!(
        worst(&half.positions) < 0.01,
        "shells: {}",
        worst(&half.positions)
    );
    assert!(worst(&linear) > 0.1, "linear: {}", worst(&linear));
    // Halfway is the 90° bend: the chord between the two cap centres is that bend's.
    let (quarter, _) = tube(std::f64::consts::FRAC_PI_2);
    let end = half.positions.len() - 1;
    let d = |p: &[Point]| dist(p[end], p[end - 1]);
    assert!((d(&half.positions) - d(&quarter)).abs() < 0.02 * d(&quarter));
    let on = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| s.pose(&[0.3, 0.7]).unwrap().positions)
    };
    assert_eq!(on(1), on(2));
}
