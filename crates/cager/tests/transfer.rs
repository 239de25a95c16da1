//! Motion transfer on the real crane sequence: the rest mesh itself, a remeshed copy, a foreign
//! static mesh, and the argument errors.
//!
//! The fixture fits every 8th crane frame (22 frames) with the tight 252-vertex Nested Cage.

mod common;

use cager::container::CagerFile;
use cager::coords::mean_value_coordinates;
use cager::fit::apply_cage;
use cager::io::read_mesh;
use cager::mesh::bounding_box_diagonal;
use cager::transfer::{edge_stretch, fit_bounding_box, transfer_to_dir, Transfer, TransferOptions};
use cager::{Point, TriMesh};
use common::dist;
use std::sync::OnceLock;

struct Fixture {
    _dir: tempfile::TempDir,
    file: CagerFile,
    /// The original frames that were fitted, in order.
    frames: Vec<TriMesh>,
}

fn fixture() -> Option<&'static Fixture> {
    static F: OnceLock<Option<Fixture>> = OnceLock::new();
    F.get_or_init(|| {
        let (dir, file, source) = common::crane_every_8th()?;
        let frames = (0..source.len())
            .map(|k| source.read_frame(k).unwrap())
            .collect();
        Some(Fixture {
            file,
            _dir: dir,
            frames,
        })
    })
    .as_ref()
}

/// 1-to-4 midpoint subdivision; also returns, for every new vertex, the rest-mesh vertices and
/// barycentric weights of its (exact) position on the original surface.
fn subdivide(m: &TriMesh) -> (TriMesh, Vec<Vec<(usize, f64)>>) {
    let (sub, parents) = common::subdivide(m);
    let bary = (0..m.vertices.len())
        .map(|i| vec![(i, 1.0)])
        .chain(parents.iter().map(|&[a, b]| vec![(a, 0.5), (b, 0.5)]))
        .collect();
    (sub, bary)
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn transfer_to_the_rest_mesh_reproduces_the_reconstruction_exactly() {
    let Some(fx) = fixture() else { return };
    let h = &fx.file.header;
    let phi = mean_value_coordinates(
        &h.rest_cage.vertices,
        &h.rest_cage.faces,
        &h.rest_mesh.vertices,
    )
    .unwrap();
    let out = tempfile::tempdir().unwrap();
    let report = transfer_to_dir(
        &fx.file,
        h.rest_mesh.clone(),
        &TransferOptions::default(),
        out.path(),
        "obj",
        &|_, _| {},
    )
    .unwrap();
    assert_eq!(report.frames, fx.file.frame_count());
    assert_eq!(report.outside.count, 0, "the rest mesh is inside its cage");
    for k in 0..fx.file.frame_count() {
        let expected = apply_cage(phi.as_ref(), &fx.file.cage_f64(k));
        let written = read_mesh(&out.path().join(format!("{}.obj", h.frame_names[k]))).unwrap();
        // Same coordinates, same product, round-trip text: bit for bit.
        assert_eq!(written.vertices, expected, "frame {k}");
        assert_eq!(written.faces, h.rest_mesh.faces);
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn a_subdivided_copy_follows_the_original_motion() {
    let Some(fx) = fixture() else { return };
    let h = &fx.file.header;
    let (sub, bary) = subdivide(&h.rest_mesh);
    assert!(sub.vertices.len() > 4 * h.rest_mesh.vertices.len() - 100);
    let t = Transfer::new(&h.rest_mesh, &h.rest_cage, sub, &TransferOptions::default()).unwrap();
    let diag = bounding_box_diagonal(&h.rest_mesh.vertices);
    let rest_phi = mean_value_coordinates(
        &h.rest_cage.vertices,
        &h.rest_cage.faces,
        &h.rest_mesh.vertices,
    )
    .unwrap();
    let (mut worst_rms, mut worst_rest_rms, mut worst_max) = (0.0f64, 0.0f64, 0.0f64);
    for (k, frame) in fx.frames.iter().enumerate() {
        let x = t.frame(&fx.file.cage_f64(k)).unwrap();
        // The original frame sampled at each new vertex's point of the original surface.
        let (mut ss, mut mx) = (0.0, 0.0f64);
        for (p, b) in x.iter().zip(&bary) {
            let mut q = [0.0; 3];
            for &(i, w) in b {
                for (qc, fc) in q.iter_mut().zip(frame.vertices[i]) {
                    *qc += w * fc;
                }
            }
            let d = dist(*p, q);
            ss += d * d;
            mx = mx.max(d);
        }
        let rms = 100.0 * (ss / x.len() as f64).sqrt() / diag;
        // The same frame's own reconstruction error: the floor a transfer cannot beat.
        let rest_x = apply_cage(rest_phi.as_ref(), &fx.file.cage_f64(k));
        let rest_rms = 100.0
            * (rest_x
                .iter()
                .zip(&frame.vertices)
                .map(|(p, q)| dist(*p, *q).powi(2))
                .sum::<f64>()
                / rest_x.len() as f64)
                .sqrt()
            / diag;
        worst_rms = worst_rms.max(rms);
        worst_rest_rms = worst_rest_rms.max(rest_rms);
        worst_max = worst_max.max(100.0 * mx / diag);
    }
    eprintln!(
        "subdivided copy: worst frame RMS {worst_rms:.4} % (rest mesh itself {worst_rest_rms:.4} %), \
         max {worst_max:.4} % of the diagonal"
    );
    // Measured: worst RMS 0.29 %, the rest mesh's own 0.30 %; max 3.01 %. Bounds with margin.
    assert!(worst_rms < 0.45, "worst RMS {worst_rms} %");
    assert!(worst_rms < 1.2 * worst_rest_rms + 0.02);
    assert!(worst_max < 4.0, "worst max {worst_max} %");
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn an_aligned_static_mesh_gives_a_plausible_sequence() {
    let Some(fx) = fixture() else { return };
    let Some(path) = common::data("meshes/hand.off") else {
        return;
    };
    let target = read_mesh(&path).unwrap();
    let out = tempfile::tempdir().unwrap();
    let options = TransferOptions {
        align: true,
        strict: false,
    };
    let r = transfer_to_dir(&fx.file, target, &options, out.path(), "obj", &|_, _| {}).unwrap();
    let s = r.stretch.unwrap();
    eprintln!(
        "hand.off aligned: {} of {} outside (worst {:.3} %), edge ratios {:.4}..{:.4}, \
         1st-99th percentile {:.4}..{:.4}",
        r.outside.count, r.target_vertices, r.outside_distance_percent, s.min, s.max, s.p01, s.p99
    );
    // Every written frame is finite.
    for name in &fx.file.header.frame_names {
        let m = read_mesh(&out.path().join(format!("{name}.obj"))).unwrap();
        assert!(m.vertices.iter().flatten().all(|c| c.is_finite()));
    }
    // Measured on all 175 frames: extremes 0.117..2.70, percentiles 0.352..1.93 (the rest
    // mesh's own reconstruction: 0.030..3.91, percentiles 0.485..1.68).
    assert!(s.min > 0.05 && s.max < 4.0, "{s:?}");
    assert!(s.p01 > 0.25 && s.p99 < 2.5, "{s:?}");
}

#[test]
fn alignment_puts_the_box_inside_the_rest_box() {
    let src: Vec<Point> = vec![[10.0, 0.0, 5.0], [14.0, 1.0, 6.0], [12.0, 0.5, 5.5]];
    let dst: Vec<Point> = vec![[0.0, 0.0, 0.0], [1.0, 2.0, 1.0]];
    let s = fit_bounding_box(&src, &dst).unwrap();
    // Extents 4,1,1 into 1,2,1: the x axis is tightest, scale 1/4.
    assert!((s.scale - 0.25).abs() < 1e-15);
    let a: Vec<Point> = src.iter().map(|&p| s.apply(p)).collect();
    let (lo, hi) = cager::mesh::bounding_box(&a).unwrap();
    for k in 0..3 {
        assert!(lo[k] >= -1e-12 && hi[k] <= [1.0, 2.0, 1.0][k] + 1e-12);
        assert!((0.5 * (lo[k] + hi[k]) - [0.5, 1.0, 0.5][k]).abs() < 1e-12);
    }
    assert!((hi[0] - lo[0] - 1.0).abs() < 1e-12, "touches the box on x");
}

#[test]
fn stretch_of_a_uniform_scaling_is_its_factor() {
    let rest: Vec<Point> = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 2.0, 0.0]];
    let def: Vec<Point> = rest
        .iter()
        .map(|p| [3.0 * p[0], 3.0 * p[1], 3.0 * p[2]])
        .collect();
    let s = edge_stretch(&rest, &def, &[[0, 1, 2]]).unwrap();
    for v in [s.min, s.p01, s.p99, s.max] {
        assert!((v - 3.0).abs() < 1e-12);
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn bad_targets_are_clear_errors() {
    let Some(fx) = fixture() else { return };
    let h = &fx.file.header;
    let opts = TransferOptions::default();
    let e = Transfer::new(&h.rest_mesh, &h.rest_cage, TriMesh::default(), &opts)
        .unwrap_err()
        .to_string();
    assert!(e.contains("no vertices"), "{e}");

    let bad_face = TriMesh::new(vec![[0.0; 3]], vec![[0, 0, 3]]);
    let e = Transfer::new(&h.rest_mesh, &h.rest_cage, bad_face, &opts)
        .unwrap_err()
        .to_string();
    assert!(e.contains("face 0"), "{e}");

    // A point far outside: reported, and refused with --strict.
    let c = h.rest_mesh.vertices[0];
    let far = TriMesh::new(vec![c, [c[0] + 10.0, c[1], c[2]]], vec![]);
    let t = Transfer::new(&h.rest_mesh, &h.rest_cage, far.clone(), &opts).unwrap();
    assert_eq!(t.outside.count, 1);
    assert_eq!(t.outside.worst_vertex, Some(1));
    assert!(t.outside.worst_distance > 9.0);
    let strict = TransferOptions {
        align: false,
        strict: true,
    };
    let e = Transfer::new(&h.rest_mesh, &h.rest_cage, far, &strict)
        .unwrap_err()
        .to_string();
    assert!(e.contains("1 of the 2 target vertices lie outside"), "{e}");

    // A cage of the wrong size.
    let e = t.frame(&[[0.0; 3]; 3]).unwrap_err().to_string();
    assert!(e.contains("3 vertices"), "{e}");

    let out = tempfile::tempdir().unwrap();
    let e = transfer_to_dir(
        &fx.file,
        h.rest_mesh.clone(),
        &opts,
        out.path(),
        "stl",
        &|_, _| {},
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("unknown mesh format 'stl'"), "{e}");
}
