//! Helpers shared by the integration tests: the shared data folder, reading meshes from it, the
//! crane fixture, small test shapes, small vector helpers, distances between point sets and
//! meshes, a brute-force self-intersection count and a seeded generator.
//!
//! Each test crate uses only some of them.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use cager::cage::{point_triangle_distance, prepare_cage};
use cager::container::CagerFile;
use cager::io::{read_mesh, FrameSource};
use cager::pipeline::{fit_to_file, FitRun, SequenceOptions};
use cager::{Point, TriMesh};

/// The shared test data folder (meshes, cages, sequences, MD2 files): `../shared/data` beside
/// the project, or `CAGER_SHARED_DATA` (found by `build.rs`, which sets `cfg(shared_data)` when it
/// exists: tests on real data are `#[cfg_attr(not(shared_data), ignore = ...)]`).
pub const DATA: &str = env!("CAGER_SHARED_DATA_DIR");

/// The shared data folder, or `None` (noted on stderr) when it is missing: a test on real data
/// that runs anyway (`--include-ignored`) then returns early.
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

/// Every 8th crane frame (0, 8, .., 168: 22 frames) fitted with the tight 252-vertex Nested Cage
/// (`SequenceOptions::default()`) into a `.cager` file in a new temporary folder: (the folder,
/// the file read back, the fitted frames), or `None` when the data is missing.
pub fn crane_every_8th() -> Option<(tempfile::TempDir, CagerFile, FrameSource)> {
    let seq = data("sequences/crane")?;
    let cage = read(&data("cages/crane_f0_nestedcage_500.obj")?);
    let all = FrameSource::open(&seq).unwrap();
    let files: Vec<PathBuf> = all.files().unwrap().iter().step_by(8).cloned().collect();
    let source = FrameSource::from_files(files).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("crane.cager");
    fit_to_file(
        &source,
        cage,
        "nestedcage_500",
        &SequenceOptions::default(),
        &path,
        &FitRun::default(),
    )
    .unwrap();
    let file = CagerFile::read(&path).unwrap();
    Some((dir, file, source))
}

// ---------------------------------------------------------------- synthetic files

/// A `.cager` in memory: the octahedron as cage, 3 mesh points inside, `f` frames whose cage
/// is the rest cage translated by k / f along x.
pub fn translated_cager(f: usize) -> CagerFile {
    let cage = octahedron();
    let mesh = TriMesh::new(
        vec![[0.1, 0.0, 0.0], [0.0, 0.2, 0.0], [0.0, 0.0, -0.1]],
        vec![[0, 1, 2]],
    );
    let cages = (0..f)
        .map(|k| {
            let dx = k as f32 / f as f32;
            cage.vertices
                .iter()
                .map(|p| [p[0] as f32 + dx, p[1] as f32, p[2] as f32])
                .collect()
        })
        .collect();
    CagerFile {
        header: cager::container::CagerHeader {
            rest_mesh: mesh,
            rest_cage: cage,
            handles: vec![0, 1, 2],
            coordinates: "mvc".into(),
            coordinate_params: serde_json::Value::Null,
            params: serde_json::json!({}),
            frame_names: (0..f).map(|k| format!("f{k:06}")).collect(),
            source: None,
            frame_times: None,
        },
        cages,
        summary: serde_json::json!({}),
    }
}

// ---------------------------------------------------------------- shapes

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

/// A closed, outward tetrahedron with coordinates of 2.3e77 (the rest cage of the fixture
/// `fuzz_cgz_nan.cgz`): every check on a cage passes, yet mean value coordinates overflow inside.
pub fn overflowing_tetrahedron() -> TriMesh {
    let l = 2.315841784746324e77;
    TriMesh::new(
        vec![[l, l, l], [l, -2.0, -2.0], [-2.0, l, -2.0], [-2.0, -2.0, l]],
        vec![[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]],
    )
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

/// One 1-to-4 midpoint subdivision: each edge's midpoint is appended (in the order the faces
/// meet the edges), each triangle `[a, b, c]` becomes `[a, ab, ca]`, `[ab, b, bc]`,
/// `[ca, bc, c]`, `[ab, bc, ca]`. Also returns, for every new vertex, the two vertices it is the
/// midpoint of.
pub fn subdivide(m: &TriMesh) -> (TriMesh, Vec<[usize; 2]>) {
    let mut v = m.vertices.clone();
    let mut parents = Vec::new();
    let mut mid = std::collections::HashMap::new();
    let mut faces = Vec::with_capacity(4 * m.faces.len());
    let mut midpoint = |a: usize, b: usize, v: &mut Vec<Point>| -> usize {
        *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
            let (p, q) = (v[a], v[b]);
            v.push(std::array::from_fn(|i| 0.5 * (p[i] + q[i])));
            parents.push([a, b]);
            v.len() - 1
        })
    };
    for t in &m.faces {
        let ab = midpoint(t[0], t[1], &mut v);
        let bc = midpoint(t[1], t[2], &mut v);
        let ca = midpoint(t[2], t[0], &mut v);
        faces.extend([[t[0], ab, ca], [ab, t[1], bc], [ca, bc, t[2]], [ab, bc, ca]]);
    }
    (TriMesh::new(v, faces), parents)
}

/// The octahedron subdivided `levels` times, pushed onto the ellipsoid with radii `r` centred at
/// `c` (closed, 8 · 4^levels triangles).
pub fn ellipsoid(levels: usize, r: Point, c: Point) -> TriMesh {
    let mut m = octahedron();
    for _ in 0..levels {
        m = subdivide(&m).0;
    }
    for p in &mut m.vertices {
        let l = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        *p = std::array::from_fn(|k| c[k] + r[k] * p[k] / l);
    }
    m
}

/// `a` and `b` as one mesh (`b`'s vertices after `a`'s).
pub fn merged(a: &TriMesh, b: &TriMesh) -> TriMesh {
    let n = a.vertices.len();
    let mut m = a.clone();
    m.vertices.extend(&b.vertices);
    m.faces
        .extend(b.faces.iter().map(|t| [t[0] + n, t[1] + n, t[2] + n]));
    m
}

/// Closed loops in which the plane y = `y` cuts the closed surface `m` (no vertex may lie on the
/// plane): each cut face gives a segment between two cut edges, and the loops are the
/// components of the graph of cut edges. Two legs give two loops, a cage that bridges them one.
pub fn slice_loops(m: &TriMesh, y: f64) -> usize {
    use std::collections::HashMap;
    let above = |v: usize| m.vertices[v][1] > y;
    let mut next: HashMap<(usize, usize), Vec<(usize, usize)>> = HashMap::new();
    for t in &m.faces {
        let cut: Vec<(usize, usize)> = (0..3)
            .map(|k| (t[k], t[(k + 1) % 3]))
            .filter(|&(a, b)| above(a) != above(b))
            .map(|(a, b)| (a.min(b), a.max(b)))
            .collect();
        if cut.len() == 2 {
            next.entry(cut[0]).or_default().push(cut[1]);
            next.entry(cut[1]).or_default().push(cut[0]);
        }
    }
    let mut seen = std::collections::HashSet::new();
    let mut loops = 0;
    let mut keys: Vec<_> = next.keys().copied().collect();
    keys.sort_unstable();
    for start in keys {
        if !seen.insert(start) {
            continue;
        }
        loops += 1;
        let mut stack = vec![start];
        while let Some(e) = stack.pop() {
            for &f in &next[&e] {
                if seen.insert(f) {
                    stack.push(f);
                }
            }
        }
    }
    loops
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

/// |p − q|.
pub fn dist(p: Point, q: Point) -> f64 {
    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
}

/// max_i |a_i − b_i| over corresponding points.
pub fn max_dist(a: &[Point], b: &[Point]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| dist(*p, *q))
        .fold(0.0, f64::max)
}

/// Distance from `p` to the nearest triangle of `m` (brute force).
pub fn dist_to_mesh(m: &TriMesh, p: Point) -> f64 {
    m.faces
        .iter()
        .map(|t| point_triangle_distance(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]))
        .fold(f64::INFINITY, f64::min)
}

/// Pairs of faces of `c` that intersect other than at shared vertices or edges: an edge touching
/// no shared vertex crosses the other face (brute force, coplanar crossings not counted).
pub fn self_intersecting_pairs(c: &TriMesh) -> usize {
    let seg_hits = |p0: Point, p1: Point, t: [Point; 3]| -> bool {
        let (d, e1, e2) = (vsub(p1, p0), vsub(t[1], t[0]), vsub(t[2], t[0]));
        let pv = vcross(d, e2);
        let det = vdot(e1, pv);
        if det.abs() < 1e-14 {
            return false;
        }
        let tv = vsub(p0, t[0]);
        let u = vdot(tv, pv) / det;
        let qv = vcross(tv, e1);
        let v = vdot(d, qv) / det;
        let s = vdot(e2, qv) / det;
        u > 1e-9 && v > 1e-9 && u + v < 1.0 - 1e-9 && s > 1e-9 && s < 1.0 - 1e-9
    };
    let mut bad = 0;
    for i in 0..c.faces.len() {
        for j in i + 1..c.faces.len() {
            let (a, b) = (c.faces[i], c.faces[j]);
            if a.iter().filter(|v| b.contains(v)).count() >= 2 {
                continue;
            }
            let (ta, tb) = (a.map(|v| c.vertices[v]), b.map(|v| c.vertices[v]));
            let hit = (0..3).any(|k| {
                let (p, q) = (a[k], a[(k + 1) % 3]);
                !b.contains(&p) && !b.contains(&q) && seg_hits(ta[k], ta[(k + 1) % 3], tb)
            }) || (0..3).any(|k| {
                let (p, q) = (b[k], b[(k + 1) % 3]);
                !a.contains(&p) && !a.contains(&q) && seg_hits(tb[k], tb[(k + 1) % 3], ta)
            });
            bad += hit as usize;
        }
    }
    bad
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
