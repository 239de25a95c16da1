//! Helpers shared by the integration tests: the shared data folder, reading meshes from it,
//! small vector helpers, distances between point sets and a seeded generator.
//!
//! Each test crate uses only some of them.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use cager::cage::prepare_cage;
use cager::io::read_mesh;
use cager::{Point, TriMesh};

/// The shared test data folder (meshes, cages, sequences, MD2 files), beside the project.
pub const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data");

/// The shared data folder, or `None` (noted on stderr) when it is missing: tests on real data
/// then return early.
pub fn data_dir() -> Option<PathBuf> {
    data("")
}

/// `rel` below the shared data folder, or `None` (noted on stderr) when it is missing.
pub fn data(rel: &str) -> Option<PathBuf> {
    let p = Path::new(DATA).join(rel);
    if p.exists() {
        Some(p)
    } else {
        eprintln!("skipping: {} not found", p.display());
        None
    }
}

/// `rel` below the shared data folder, for tests that must not be skipped: panics when missing.
pub fn required_data(rel: &str) -> PathBuf {
    let p = Path::new(DATA).join(rel);
    assert!(p.exists(), "test data not found at {}", p.display());
    p
}

/// Reads a mesh file with `cager::io::read_mesh`, panicking with the error.
pub fn read(path: &Path) -> TriMesh {
    read_mesh(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The mesh at `rel` below the shared data folder (which must be there).
pub fn mesh(rel: &str) -> TriMesh {
    read(&required_data(rel))
}

/// The mesh at `rel` below the shared data folder as (vertices, faces) (which must be there).
pub fn mesh_arrays(rel: &str) -> (Vec<Point>, Vec<[usize; 3]>) {
    let m = mesh(rel);
    (m.vertices, m.faces)
}

/// A mesh and a checked cage (`prepare_cage`) below the shared data folder, or `None` when either
/// is missing.
pub fn load(mesh: &str, cage: &str) -> Option<(TriMesh, TriMesh)> {
    let m = read(&data(mesh)?);
    let (c, _) = prepare_cage(read(&data(cage)?), cage).unwrap();
    Some((m, c))
}

/// Axis-aligned L-shaped prism with exact coordinates (several exactly coplanar faces; the plane
/// y = 1 of the inner wall runs through the inside of the L).
pub fn l_prism() -> (Vec<Point>, Vec<[usize; 3]>) {
    let poly = [
        [0.0, 0.0],
        [2.0, 0.0],
        [2.0, 1.0],
        [1.0, 1.0],
        [1.0, 2.0],
        [0.0, 2.0],
    ];
    let n = poly.len();
    let mut v: Vec<Point> = Vec::new();
    for z in [0.0, 1.0] {
        for p in poly {
            v.push([p[0], p[1], z]);
        }
    }
    let mut f = Vec::new();
    // Fan from vertex 0 (it sees the whole L): top CCW from +z, bottom reversed.
    for i in 1..n - 1 {
        f.push([n, n + i, n + i + 1]);
        f.push([0, i + 1, i]);
    }
    for i in 0..n {
        let j = (i + 1) % n;
        f.push([i, j, n + j]);
        f.push([i, n + j, n + i]);
    }
    (v, f)
}

/// The octahedron with vertices ±x, ±y, ±z (in that order), faces outward.
pub fn octahedron() -> TriMesh {
    TriMesh::new(
        vec![
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
        ],
        vec![
            [0, 2, 4],
            [2, 1, 4],
            [1, 3, 4],
            [3, 0, 4],
            [2, 0, 5],
            [1, 2, 5],
            [3, 1, 5],
            [0, 3, 5],
        ],
    )
}

// ---------------------------------------------------------------- vectors and point sets

pub fn vsub(a: Point, b: Point) -> Point {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub fn vadd(a: Point, b: Point) -> Point {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
pub fn vscale(a: Point, s: f64) -> Point {
    [a[0] * s, a[1] * s, a[2] * s]
}
pub fn vdot(a: Point, b: Point) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub fn vcross(a: Point, b: Point) -> Point {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
pub fn vnorm(a: Point) -> f64 {
    vdot(a, a).sqrt()
}
pub fn unit(a: Point) -> Point {
    vscale(a, 1.0 / vnorm(a))
}

/// (lowest, highest) corner of the bounding box of a non-empty point set.
pub fn bbox(v: &[Point]) -> (Point, Point) {
    let mut lo = v[0];
    let mut hi = v[0];
    for p in v {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

/// Length of the bounding-box diagonal of a non-empty point set.
pub fn diagonal(v: &[Point]) -> f64 {
    let (lo, hi) = bbox(v);
    vnorm(vsub(hi, lo))
}

/// max_i |a_i − b_i| over corresponding points.
pub fn max_dist(a: &[Point], b: &[Point]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| {
            ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
        })
        .fold(0.0, f64::max)
}

/// Xorshift64: a small deterministic generator (no rand crate); the seed must not be 0.
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [0, 1).
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}
