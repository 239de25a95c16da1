//! Edge-collapse decimation of a closed cage that keeps a set of points inside it.
//!
//! Quadric error (Garland–Heckbert) orders the collapses; each one is applied only if it keeps
//! the surface a 2-manifold (link condition), flips no face, makes no face thinner than the
//! [`Rules`]' smallest angle, folds no edge, makes no face intersect another, moves no guard
//! point to the other side (the change of its winding number, computed from the old and new
//! faces around the edge only, is 0: points inside stay inside, points outside stay outside)
//! and brings no guard point closer than its clearance to a new face. Per-vertex weights scale the cost, so
//! that regions marked important (where a fit needs the cage's freedom) keep more vertices.
//!
//! As in libigl's `decimate`, one loop runs a set of [`Rules`] ([`DECIMATION`] for the
//! decimation, [`REMOVAL`] for the removal of barely seen vertices):
//!
//! ```text
//! cost_and_placement(a, b): candidate positions {quadric minimiser, midpoint, a, b}, cheapest
//!     first; cost = weight × (least quadric error + length_weight × |ab|⁴)
//! pre_collapse(a, b, p):    link condition, on this copy's side, no normal turn above
//!     max_normal_turn_deg, no angle below min_angle_deg, no fold above max_fold_deg, guards keep
//!     their side and clearance, no face intersection
//! post_collapse:            merge quadrics and weights, refile face boxes, bump stamps
//! stopping_condition:       `budget` collapses done, or the queue is empty
//!
//! Q = the queued edges (decimation: every edge, the higher index goes; removal: the edges of
//!     the vertex to remove, which goes), each with its cost
//! while collapses < budget and Q is not empty:
//!     (a, b) = pop the cheapest of Q; skip it if a or b changed since it was queued
//!     for p in the positions of (a, b), cheapest first:
//!         if pre_collapse(a, b, p): collapse at p; post_collapse; queue the edges of the kept
//!             vertex; break
//! ```

use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap};

use super::check::min_angle;
use super::winding::{closest_point_on_triangle, solid_angle_sum};
use crate::geom::{cross, dot, norm, sub, Aabb};
use crate::mesh::bounding_box;
use crate::{Point, TriMesh};

/// What a decimation admits and how it prices a collapse: the constants of its
/// cost_and_placement and pre_collapse rules (see the module doc).
#[derive(Clone, Copy)]
struct Rules {
    /// Cost: weight of the squared edge length (squared), shortest edges first on flat parts.
    length_weight: f64,
    /// Pre-collapse: smallest interior angle a collapse may create.
    min_angle_deg: f64,
    /// Pre-collapse: largest rotation of a face's normal in one collapse.
    max_normal_turn_deg: f64,
    /// Pre-collapse: largest angle between the normals of two faces sharing an edge (180° =
    /// folded flat).
    max_fold_deg: f64,
}

/// The rules of [`decimate_and_tighten`] (and of its tightening moves).
const DECIMATION: Rules = Rules {
    length_weight: 0.05,
    min_angle_deg: 12.0,
    max_normal_turn_deg: 60.0,
    max_fold_deg: 150.0,
};

/// The rules of the removal of a barely seen vertex ([`collapse_vertices`]): such a vertex sits
/// in a crease, where 12° can leave no collapse, so angles go down to 8° (still well above the
/// 5° that the cage checks accept), and removing it folds its crease further than 150°, so
/// folds go up to 175° (the two faces keep 5° between them).
const REMOVAL: Rules = Rules {
    min_angle_deg: 8.0,
    max_fold_deg: 175.0,
    ..DECIMATION
};

/// Points in a uniform grid of cells, for box queries; within a cell, the points of each
/// sub-cell form a [`Chunk`] whose bounds let a query settle all of them at once.
pub(crate) struct PointGrid {
    lo: Point,
    cell: f64,
    n: [usize; 3],
    /// The chunks of cell c are `chunks[start[c]..start[c + 1]]`.
    start: Vec<usize>,
    chunks: Vec<Chunk>,
    pts: Vec<Point>,
    /// Each point's own clearance (smallest allowed distance to the cage).
    clear: Vec<f64>,
}

/// The points of one sub-cell (`pts[range]`): their bounding box, a ball around them and their
/// largest clearance. On dense meshes (10⁵–10⁶ vertices) a chunk holds hundreds of points
/// that a box or distance test on the chunk decides at once.
pub(crate) struct Chunk {
    /// Bounding box of the chunk's points (exact: their own coordinates' min and max).
    pub lo: Point,
    pub hi: Point,
    /// Every point lies within `radius` of `centre` (rounding included).
    pub centre: Point,
    pub radius: f64,
    /// The largest clearance of the chunk's points.
    pub max_clear: f64,
    range: std::ops::Range<usize>,
}

/// Sub-cells per cell side: chunks are 1/SUB of a cell wide.
const SUB: usize = 8;

impl PointGrid {
    /// Sorts `pts` into cells of size about `cell` (larger if there would be too many cells);
    /// `clear[i]` is the clearance point i must keep from the cage.
    pub(crate) fn new(pts: Vec<Point>, clear: Vec<f64>, cell: f64) -> Self {
        assert_eq!(pts.len(), clear.len());
        let (lo, hi) = bounding_box(&pts).unwrap_or(([0.0; 3], [0.0; 3]));
        let mut cell = cell.max(f64::MIN_POSITIVE);
        let dims = |cell: f64| -> [usize; 3] {
            std::array::from_fn(|k| ((hi[k] - lo[k]) / cell).floor() as usize + 1)
        };
        while dims(cell).iter().product::<usize>() > 1 << 21 {
            cell *= 2.0;
        }
        let n = dims(cell);
        // Each point's cell and, within it, its sub-cell: sorted by (cell, sub-cell), in input
        // order within a sub-cell.
        let fine = cell / SUB as f64;
        let keys: Vec<(usize, usize)> = pts
            .iter()
            .map(|p| {
                let c: [usize; 3] =
                    std::array::from_fn(|k| (((p[k] - lo[k]) / cell) as usize).min(n[k] - 1));
                let s: [usize; 3] = std::array::from_fn(|k| {
                    let base = lo[k] + c[k] as f64 * cell;
                    (((p[k] - base) / fine).max(0.0) as usize).min(SUB - 1)
                });
                (
                    c[0] + n[0] * (c[1] + n[1] * c[2]),
                    s[0] + SUB * (s[1] + SUB * s[2]),
                )
            })
            .collect();
        let mut order: Vec<usize> = (0..pts.len()).collect();
        order.sort_by_key(|&i| keys[i]);
        let sorted: Vec<Point> = order.iter().map(|&i| pts[i]).collect();
        let sorted_clear: Vec<f64> = order.iter().map(|&i| clear[i]).collect();
        let mut start = vec![0usize; n[0] * n[1] * n[2] + 1];
        let mut chunks = Vec::new();
        let mut i = 0;
        while i < order.len() {
            let key = keys[order[i]];
            let mut j = i;
            while j < order.len() && keys[order[j]] == key {
                j += 1;
            }
            start[key.0 + 1] += 1;
            chunks.push(Chunk::of(&sorted[i..j], &sorted_clear[i..j], i..j));
            i = j;
        }
        for c in 1..start.len() {
            start[c] += start[c - 1];
        }
        PointGrid {
            lo,
            cell,
            n,
            start,
            chunks,
            pts: sorted,
            clear: sorted_clear,
        }
    }

    /// Calls `f` on every point in the box [bmin, bmax] until it returns false; false if it did.
    /// `f` gets each point and its clearance. A chunk for which `whole` is true is known to
    /// pass `f` at every point and is skipped: `whole` must only say so when that holds.
    fn all_in_box(
        &self,
        bmin: Point,
        bmax: Point,
        whole: impl Fn(&Chunk) -> bool,
        mut f: impl FnMut(Point, f64) -> bool,
    ) -> bool {
        let mut r = [(0usize, 0usize); 3];
        for k in 0..3 {
            let a = ((bmin[k] - self.lo[k]) / self.cell).floor();
            let b = ((bmax[k] - self.lo[k]) / self.cell).floor();
            if b < 0.0 || a > (self.n[k] - 1) as f64 {
                return true;
            }
            r[k] = (a.max(0.0) as usize, (b as usize).min(self.n[k] - 1));
        }
        for z in r[2].0..=r[2].1 {
            for y in r[1].0..=r[1].1 {
                let row = self.n[0] * (y + self.n[1] * z);
                let (s, e) = (self.start[row + r[0].0], self.start[row + r[0].1 + 1]);
                for ch in &self.chunks[s..e] {
                    if (0..3).any(|k| ch.hi[k] < bmin[k] || ch.lo[k] > bmax[k]) || whole(ch) {
                        continue;
                    }
                    let range = ch.range.clone();
                    for (&p, &c) in self.pts[range.clone()].iter().zip(&self.clear[range]) {
                        if (0..3).all(|k| p[k] >= bmin[k] && p[k] <= bmax[k]) && !f(p, c) {
                            return false;
                        }
                    }
                }
            }
        }
        true
    }
}

impl Chunk {
    /// The chunk of `pts` (with clearances `clear`), which are `pts[range]` of the grid.
    fn of(pts: &[Point], clear: &[f64], range: std::ops::Range<usize>) -> Chunk {
        let (lo, hi) = bbox_of(pts.iter().copied());
        let centre: Point = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
        let far = pts
            .iter()
            .map(|&p| norm(sub(p, centre)))
            .fold(0.0, f64::max);
        Chunk {
            lo,
            hi,
            centre,
            // A relative pad covers the rounding of the distances above.
            radius: far * (1.0 + 1e-12) + 1e-300,
            max_clear: clear.iter().copied().fold(0.0, f64::max),
            range,
        }
    }

    /// True if no point of the chunk, moved by −`o`, lies in the box [bmin, bmax] (coordinates
    /// round monotonically, so the moved box bounds the moved points).
    fn misses_box(&self, o: Point, bmin: Point, bmax: Point) -> bool {
        let (lo, hi) = (sub(self.lo, o), sub(self.hi, o));
        (0..3).any(|k| hi[k] < bmin[k] || lo[k] > bmax[k])
    }

    /// True if every point of the chunk, moved by −`o`, is farther from triangle `t` than its
    /// clearance, with a margin far above the rounding of the per-point test.
    fn clears_triangle(&self, o: Point, t: &[Point; 3]) -> bool {
        let c = sub(self.centre, o);
        let d = norm(sub(c, closest_point_on_triangle(c, t[0], t[1], t[2])));
        let scale = c.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        d - self.radius >= self.max_clear * (1.0 + 1e-9) + 1e-12 * scale
    }
}

/// Symmetric 4×4 quadric (upper triangle, row-major): a point's summed squared plane distances.
#[derive(Clone, Copy, Default)]
struct Quadric([f64; 10]);

impl Quadric {
    fn plane(n: Point, d: f64, w: f64) -> Self {
        let [a, b, c] = n;
        Quadric(
            [
                a * a,
                a * b,
                a * c,
                a * d,
                b * b,
                b * c,
                b * d,
                c * c,
                c * d,
                d * d,
            ]
            .map(|x| x * w),
        )
    }
    fn add(&self, o: &Quadric) -> Quadric {
        Quadric(std::array::from_fn(|i| self.0[i] + o.0[i]))
    }
    fn eval(&self, p: Point) -> f64 {
        let q = &self.0;
        let [x, y, z] = p;
        q[0] * x * x
            + q[4] * y * y
            + q[7] * z * z
            + 2.0 * (q[1] * x * y + q[2] * x * z + q[5] * y * z + q[3] * x + q[6] * y + q[8] * z)
            + q[9]
    }
    /// Minimiser of the quadric plus a small pull towards m (which makes it unique on flat parts).
    fn minimiser_near(&self, m: Point) -> Option<Point> {
        let q = &self.0;
        let eps = 1e-3 * (q[0] + q[4] + q[7]) / 3.0 + 1e-300;
        let a = [
            [q[0] + eps, q[1], q[2]],
            [q[1], q[4] + eps, q[5]],
            [q[2], q[5], q[7] + eps],
        ];
        let rhs = [eps * m[0] - q[3], eps * m[1] - q[6], eps * m[2] - q[8]];
        let det3 = |m: [[f64; 3]; 3]| dot(m[0], cross(m[1], m[2]));
        let det = det3(a);
        if det == 0.0 || det.is_nan() {
            return None;
        }
        let x: Point = std::array::from_fn(|k| {
            let mut ak = a;
            for (row, r) in ak.iter_mut().zip(rhs) {
                row[k] = r;
            }
            det3(ak) / det
        });
        x.iter().all(|v| v.is_finite()).then_some(x)
    }
}

/// A collapse candidate in the heap (smallest cost first, then smallest (a, b), a < b).
struct Candidate {
    cost: f64,
    a: usize,
    b: usize,
    /// The end that goes (a or b); the other one stays, at the new position.
    gone: usize,
    stamp: (u32, u32),
}
impl PartialEq for Candidate {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for Candidate {}
impl PartialOrd for Candidate {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Candidate {
    fn cmp(&self, o: &Self) -> Ordering {
        o.cost
            .total_cmp(&self.cost)
            .then(o.a.cmp(&self.a))
            .then(o.b.cmp(&self.b))
    }
}

struct Decimator<'g> {
    /// Positions relative to `origin` (better conditioned quadrics).
    pos: Vec<Point>,
    faces: Vec<[usize; 3]>,
    face_alive: Vec<bool>,
    /// Bounding box of each face (empty for removed faces): the intersection test's filter.
    face_box: Vec<(Point, Point)>,
    /// Faces by the cells their boxes overlap, so the intersection test looks at nearby faces
    /// only (a scan of all faces per collapse made decimation quadratic).
    face_hash: FaceHash,
    live_faces: usize,
    /// Alive faces around each vertex.
    vf: Vec<Vec<usize>>,
    stamp: Vec<u32>,
    quadric: Vec<Quadric>,
    origin: Point,
    guards: &'g PointGrid,
    /// Largest clearance of any guard point (the margin of the clearance search).
    clearance: f64,
    rules: Rules,
    /// Sine of `rules.min_angle_deg`.
    min_sin: f64,
    /// Importance of each vertex (empty: all 1); a merged vertex keeps the larger weight.
    weight: Vec<f64>,
    /// The open half-space every collapse must stay in (see [`Decimator::on_both_sides`]).
    side: Option<Side>,
}

/// Whether p lies on the plane that bounds `side`.
fn on_cut(side: Side, p: Point) -> bool {
    p[side.axis] == side.cut
}

/// An open half-space {x : x[axis] < cut} (`below`) or {x : x[axis] > cut}.
#[derive(Clone, Copy)]
struct Side {
    axis: usize,
    cut: f64,
    below: bool,
}

impl Side {
    fn contains(&self, p: Point) -> bool {
        if self.below {
            p[self.axis] < self.cut
        } else {
            p[self.axis] > self.cut
        }
    }
}

/// [`decimate_and_tighten`] first decimates the two halves of a cage at once (one core each)
/// when it has at least this many times the target's vertices and [`HALVES_MIN_VERTICES`]...
const HALVES_FROM: usize = 8;
/// ...at least this many vertices: the voxel surfaces of tight offsets, where the decimation
/// takes most of the time. Smaller ones decimate quickly, and there the faces that wait across
/// the plane can stop a cage a few vertices above its target.
const HALVES_MIN_VERTICES: usize = 12_000;
/// ...down to about this many times the target (over both halves); the sequential decimation
/// of the whole cage takes it from there, the early collapses being most of the time.
const HALVES_STOP: usize = 4;

/// A uniform hash grid of face boxes. Entries go stale when a face moves or dies (they are
/// filtered by the current box); the grid is rebuilt, with cells sized to the faces, whenever
/// the number of faces halves, so each face stays in a few cells as the cage coarsens.
struct FaceHash {
    cell: f64,
    cells: HashMap<[i64; 3], Vec<usize>>,
    /// Alive faces when last rebuilt.
    built_with: usize,
}

impl FaceHash {
    fn new(boxes: &[(Point, Point)], alive: &[bool]) -> FaceHash {
        let live: Vec<usize> = (0..boxes.len()).filter(|&f| alive[f]).collect();
        let mean_extent = live
            .iter()
            .map(|&f| {
                (0..3)
                    .map(|k| boxes[f].1[k] - boxes[f].0[k])
                    .fold(0.0, f64::max)
            })
            .sum::<f64>()
            / live.len().max(1) as f64;
        let mut h = FaceHash {
            cell: mean_extent.max(f64::MIN_POSITIVE),
            cells: HashMap::new(),
            built_with: live.len(),
        };
        for f in live {
            h.insert(f, &boxes[f]);
        }
        h
    }

    fn range(&self, b: &(Point, Point)) -> ([i64; 3], [i64; 3]) {
        let c = |x: f64| (x / self.cell).floor() as i64;
        (
            std::array::from_fn(|k| c(b.0[k])),
            std::array::from_fn(|k| c(b.1[k])),
        )
    }

    fn insert(&mut self, f: usize, b: &(Point, Point)) {
        let (lo, hi) = self.range(b);
        for z in lo[2]..=hi[2] {
            for y in lo[1]..=hi[1] {
                for x in lo[0]..=hi[0] {
                    self.cells.entry([x, y, z]).or_default().push(f);
                }
            }
        }
    }

    /// Faces whose boxes may overlap `b` (sorted, distinct; stale entries included).
    fn near(&self, b: &(Point, Point)) -> Vec<usize> {
        let (lo, hi) = self.range(b);
        let mut out = Vec::new();
        for z in lo[2]..=hi[2] {
            for y in lo[1]..=hi[1] {
                for x in lo[0]..=hi[0] {
                    if let Some(v) = self.cells.get(&[x, y, z]) {
                        out.extend_from_slice(v);
                    }
                }
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }
}

/// A face after the collapse: its vertices (b renamed a), positions, and the face it came from.
struct NewFace {
    v: [usize; 3],
    p: [Point; 3],
    old: usize,
}

/// Six times the signed volume of the tetrahedron (a, b, c, d).
#[inline]
fn orient(a: Point, b: Point, c: Point, d: Point) -> f64 {
    dot(sub(b, a), cross(sub(c, a), sub(d, a)))
}

fn tri_normal(p: &[Point; 3]) -> Point {
    cross(sub(p[1], p[0]), sub(p[2], p[0]))
}

/// Bounding box (lo, hi) of the points (lo = +∞, hi = −∞ for none).
pub(crate) fn bbox_of(points: impl IntoIterator<Item = Point>) -> (Point, Point) {
    Aabb::of(points).map_or(([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]), |b| {
        (b.min, b.max)
    })
}

fn boxes_overlap(a: &(Point, Point), b: &(Point, Point)) -> bool {
    (0..3).all(|k| a.0[k] <= b.1[k] && b.0[k] <= a.1[k])
}

/// True if the closed segment [p0, p1] meets the closed triangle t (not counting coplanar
/// contact), with a small tolerance that errs towards "meets".
fn segment_meets_triangle(p0: Point, p1: Point, t: &[Point; 3]) -> bool {
    const TOL: f64 = 1e-9;
    let dir = sub(p1, p0);
    let e1 = sub(t[1], t[0]);
    let e2 = sub(t[2], t[0]);
    let pv = cross(dir, e2);
    let det = dot(e1, pv);
    if det.abs() <= 1e-12 * norm(dir) * norm(e1) * norm(e2) {
        return false;
    }
    let inv = 1.0 / det;
    let tv = sub(p0, t[0]);
    let u = dot(tv, pv) * inv;
    if !(-TOL..=1.0 + TOL).contains(&u) {
        return false;
    }
    let qv = cross(tv, e1);
    let v = dot(dir, qv) * inv;
    if v < -TOL || u + v > 1.0 + TOL {
        return false;
    }
    let s = dot(e2, qv) * inv;
    (-TOL..=1.0 + TOL).contains(&s)
}

/// True if two triangles intersect other than at the vertices they share (by index); pairs
/// sharing an edge are left to the fold check.
pub(crate) fn triangles_clash(
    tv: &[usize; 3],
    tp: &[Point; 3],
    sv: &[usize; 3],
    sp: &[Point; 3],
) -> bool {
    let shared: Vec<(usize, usize)> = (0..3)
        .flat_map(|i| (0..3).map(move |j| (i, j)))
        .filter(|&(i, j)| tv[i] == sv[j])
        .collect();
    match shared.len() {
        0 => (0..3).any(|i| {
            segment_meets_triangle(tp[i], tp[(i + 1) % 3], sp)
                || segment_meets_triangle(sp[i], sp[(i + 1) % 3], tp)
        }),
        1 => {
            let (i, j) = shared[0];
            segment_meets_triangle(tp[(i + 1) % 3], tp[(i + 2) % 3], sp)
                || segment_meets_triangle(sp[(j + 1) % 3], sp[(j + 2) % 3], tp)
        }
        _ => false,
    }
}

impl Decimator<'_> {
    fn tri(&self, f: usize) -> [Point; 3] {
        self.faces[f].map(|v| self.pos[v])
    }

    fn neighbours(&self, v: usize) -> Vec<usize> {
        let mut n: Vec<usize> = self.vf[v]
            .iter()
            .flat_map(|&f| self.faces[f])
            .filter(|&w| w != v)
            .collect();
        n.sort_unstable();
        n.dedup();
        n
    }

    /// Candidate positions for collapsing (a, b), cheapest first, with their quadric cost.
    fn positions(&self, a: usize, b: usize) -> Vec<(f64, Point)> {
        let q = self.quadric[a].add(&self.quadric[b]);
        let (pa, pb) = (self.pos[a], self.pos[b]);
        let mid: Point = std::array::from_fn(|k| 0.5 * (pa[k] + pb[k]));
        let mut c: Vec<(f64, Point)> = q
            .minimiser_near(mid)
            .into_iter()
            .chain([mid, pa, pb])
            .map(|p| (q.eval(p).max(0.0), p))
            .collect();
        c.sort_by(|x, y| x.0.total_cmp(&y.0));
        c
    }

    /// The cost of collapsing edge (a, b), the higher index going.
    fn candidate(&self, a: usize, b: usize) -> Candidate {
        let (a, b) = (a.min(b), a.max(b));
        let l2 = dot(sub(self.pos[a], self.pos[b]), sub(self.pos[a], self.pos[b]));
        let w = if self.weight.is_empty() {
            1.0
        } else {
            self.weight[a].max(self.weight[b])
        };
        Candidate {
            cost: w * (self.positions(a, b)[0].0 + self.rules.length_weight * l2 * l2),
            a,
            b,
            gone: b,
            stamp: (self.stamp[a], self.stamp[b]),
        }
    }

    /// The link condition: a and b have exactly the two common neighbours opposite their edge.
    fn link_ok(&self, a: usize, b: usize) -> bool {
        let mut opp: Vec<usize> = self.vf[a]
            .iter()
            .filter(|&&f| self.faces[f].contains(&b))
            .flat_map(|&f| self.faces[f])
            .filter(|&w| w != a && w != b)
            .collect();
        if opp.len() != 2 || opp[0] == opp[1] {
            return false;
        }
        opp.sort_unstable();
        let na = self.neighbours(a);
        let nb = self.neighbours(b);
        let common: Vec<usize> = na
            .into_iter()
            .filter(|w| nb.binary_search(w).is_ok())
            .collect();
        common == opp
    }

    /// The faces around a and b, and what the ones that survive become if b merges into a at p.
    fn star(&self, a: usize, b: usize, p: Point) -> (Vec<usize>, Vec<NewFace>) {
        let mut star: Vec<usize> = self.vf[a].iter().chain(&self.vf[b]).copied().collect();
        star.sort_unstable();
        star.dedup();
        let new = star
            .iter()
            .filter(|&&f| !(self.faces[f].contains(&a) && self.faces[f].contains(&b)))
            .map(|&f| {
                let v = self.faces[f].map(|w| if w == b { a } else { w });
                NewFace {
                    v,
                    p: v.map(|w| if w == a { p } else { self.pos[w] }),
                    old: f,
                }
            })
            .collect();
        (star, new)
    }

    fn geometry_ok(&self, star: &[usize], new: &[NewFace]) -> bool {
        let cos_turn = self.rules.max_normal_turn_deg.to_radians().cos();
        let cos_fold = self.rules.max_fold_deg.to_radians().cos();
        let normals: Vec<Point> = new.iter().map(|f| tri_normal(&f.p)).collect();
        for (f, n) in new.iter().zip(&normals) {
            let old = tri_normal(&self.tri(f.old));
            let (ln, lo) = (norm(*n), norm(old));
            if ln <= 0.0 || ln.is_nan() || dot(*n, old) < cos_turn * ln * lo {
                return false;
            }
            if min_angle(f.p[0], f.p[1], f.p[2]).sin() < self.min_sin {
                return false;
            }
        }
        // Folds: the face across each edge of a new face.
        for (i, f) in new.iter().enumerate() {
            for k in 0..3 {
                let (u, v) = (f.v[k], f.v[(k + 1) % 3]);
                let has = |t: &[usize; 3]| (0..3).any(|m| t[m] == v && t[(m + 1) % 3] == u);
                let across = match new.iter().position(|g| has(&g.v)) {
                    Some(j) => normals[j],
                    None => match self.vf[v]
                        .iter()
                        .find(|&&g| star.binary_search(&g).is_err() && has(&self.faces[g]))
                    {
                        Some(&g) => tri_normal(&self.tri(g)),
                        None => return false, // not a closed manifold any more
                    },
                };
                let n = normals[i];
                let turn = dot(n, across) / (norm(n) * norm(across));
                if turn < cos_fold {
                    return false;
                }
            }
        }
        true
    }

    fn intersections_ok(&self, star: &[usize], new: &[NewFace]) -> bool {
        let boxes: Vec<(Point, Point)> = new.iter().map(|f| bbox_of(f.p)).collect();
        let all = bbox_of(boxes.iter().flat_map(|b| [b.0, b.1]));
        for g in self.face_hash.near(&all) {
            let sb = &self.face_box[g];
            if !boxes_overlap(&all, sb) || star.binary_search(&g).is_ok() {
                continue;
            }
            let sp = self.tri(g);
            let t = &self.faces[g];
            for (f, fb) in new.iter().zip(&boxes) {
                if boxes_overlap(fb, sb) && triangles_clash(&f.v, &f.p, t, &sp) {
                    return false;
                }
            }
        }
        for i in 0..new.len() {
            for j in i + 1..new.len() {
                if boxes_overlap(&boxes[i], &boxes[j])
                    && triangles_clash(&new[i].v, &new[i].p, &new[j].v, &new[j].p)
                {
                    return false;
                }
            }
        }
        true
    }

    fn guards_ok(&self, star: &[usize], new: &[NewFace], p: Point) -> bool {
        // The new faces minus the old ones form a closed surface, and a guard point changes side
        // iff its winding number w.r.t. that surface is nonzero. Coning that surface from p (a
        // vertex of every new face) gives w(x) = -Σ_old sign(tet(p, f)) [x in tet(p, f)]; points
        // too near a tetrahedron's face for the signs to be sure get the exact solid angles.
        let o = self.origin;
        let old: Vec<[Point; 3]> = star.iter().map(|&f| self.tri(f)).collect();
        let newp: Vec<[Point; 3]> = new.iter().map(|f| f.p).collect();
        let tets: Vec<([Point; 4], f64, (Point, Point))> = old
            .iter()
            .filter_map(|t| {
                let v = [p, t[0], t[1], t[2]];
                let vol = orient(v[0], v[1], v[2], v[3]);
                (vol != 0.0).then(|| (v, vol, bbox_of(v)))
            })
            .collect();
        let exact = |x: Point| {
            let d = solid_angle_sum(&newp, x) - solid_angle_sum(&old, x);
            d.abs() < 2.0 * std::f64::consts::PI
        };
        let stays = |x: Point| {
            let mut w = 0.0;
            for (v, vol, b) in &tets {
                if !(0..3).all(|k| x[k] >= b.0[k] && x[k] <= b.1[k]) {
                    continue;
                }
                let s = vol.signum();
                let bary = [
                    orient(x, v[1], v[2], v[3]),
                    orient(v[0], x, v[2], v[3]),
                    orient(v[0], v[1], x, v[3]),
                    orient(v[0], v[1], v[2], x),
                ];
                let m = bary.iter().map(|b| b * s).fold(f64::INFINITY, f64::min);
                let tol = 1e-9 * vol.abs();
                if m > tol {
                    w -= s;
                } else if m >= -tol {
                    return exact(x);
                }
            }
            w == 0.0
        };
        let (lo, hi) = bbox_of(tets.iter().flat_map(|t| [t.2 .0, t.2 .1]));
        if !tets.is_empty()
            && !self.guards.all_in_box(
                std::array::from_fn(|k| lo[k] + o[k]),
                std::array::from_fn(|k| hi[k] + o[k]),
                // A point in no tetrahedron's box stays: its w is 0.
                |ch| tets.iter().all(|(_, _, b)| ch.misses_box(o, b.0, b.1)),
                |g, _| stays(sub(g, o)),
            )
        {
            return false;
        }
        // Clearance from each new face.
        let c = self.clearance;
        newp.iter().all(|t| {
            let (lo, hi) = bbox_of(*t);
            self.guards.all_in_box(
                std::array::from_fn(|k| lo[k] + o[k] - c),
                std::array::from_fn(|k| hi[k] + o[k] + c),
                |ch| ch.clears_triangle(o, t),
                |g, cg| {
                    let x = sub(g, o);
                    let q = sub(x, closest_point_on_triangle(x, t[0], t[1], t[2]));
                    dot(q, q) >= cg * cg
                },
            )
        })
    }

    /// Merges b into a at the best admissible position; false if none is.
    fn try_collapse(&mut self, a: usize, b: usize) -> bool {
        if !self.link_ok(a, b) {
            return false;
        }
        if !self.star_is_mine(&[a, b]) {
            return false;
        }
        for (_, p) in self.positions(a, b) {
            if self.side.is_some_and(|s| !s.contains(p)) {
                continue;
            }
            let (star, new) = self.star(a, b, p);
            if self.geometry_ok(&star, &new)
                && self.guards_ok(&star, &new, p)
                && self.intersections_ok(&star, &new)
            {
                self.apply(a, b, p, &star);
                return true;
            }
        }
        false
    }

    /// Moves vertex v to p if no check fails; false (nothing changed) otherwise.
    fn try_move(&mut self, v: usize, p: Point) -> bool {
        let star = self.vf[v].clone(); // sorted
        let new: Vec<NewFace> = star
            .iter()
            .map(|&f| {
                let t = self.faces[f];
                NewFace {
                    v: t,
                    p: t.map(|w| if w == v { p } else { self.pos[w] }),
                    old: f,
                }
            })
            .collect();
        // The same checks as a collapse: every new face has v (at p) as a vertex.
        if self.geometry_ok(&star, &new)
            && self.guards_ok(&star, &new, p)
            && self.intersections_ok(&star, &new)
        {
            self.pos[v] = p;
            for &f in &star {
                self.set_face_box(f);
            }
            return true;
        }
        false
    }

    /// Area-weighted outward normal at v (unit; zero if undefined).
    fn vertex_normal(&self, v: usize) -> Point {
        let mut n = [0.0; 3];
        for &f in &self.vf[v] {
            let fnrm = tri_normal(&self.tri(f));
            for k in 0..3 {
                n[k] += fnrm[k];
            }
        }
        let l = norm(n);
        if l > 0.0 {
            n.map(|x| x / l)
        } else {
            [0.0; 3]
        }
    }

    /// Recomputes face f's box after a move and files it in the hash under the new box.
    fn set_face_box(&mut self, f: usize) {
        self.face_box[f] = bbox_of(self.tri(f));
        self.face_hash.insert(f, &self.face_box[f]);
    }

    fn apply(&mut self, a: usize, b: usize, p: Point, star: &[usize]) {
        for &f in star {
            let t = self.faces[f];
            if t.contains(&a) && t.contains(&b) {
                self.face_alive[f] = false;
                self.live_faces -= 1;
                self.face_box[f] = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
                for w in t {
                    self.vf[w].retain(|&g| g != f);
                }
            }
        }
        let moved = std::mem::take(&mut self.vf[b]);
        for f in moved {
            for w in &mut self.faces[f] {
                if *w == b {
                    *w = a;
                }
            }
            self.vf[a].push(f);
        }
        self.vf[a].sort_unstable();
        self.vf[a].dedup();
        self.pos[a] = p;
        for i in 0..self.vf[a].len() {
            let f = self.vf[a][i];
            self.set_face_box(f);
        }
        if 2 * self.live_faces < self.face_hash.built_with {
            self.face_hash = FaceHash::new(&self.face_box, &self.face_alive);
        }
        self.quadric[a] = self.quadric[a].add(&self.quadric[b]);
        if !self.weight.is_empty() {
            self.weight[a] = self.weight[a].max(self.weight[b]);
        }
        self.stamp[a] += 1;
        self.stamp[b] += 1;
    }
}

/// How [`decimate_and_tighten`] pulls the cage towards the mesh after decimating.
pub(crate) struct Tighten<'a> {
    /// Distance from a point (absolute coordinates) to the mesh.
    pub distance: &'a (dyn Fn(Point) -> f64 + Sync),
    /// Distance to aim for between each cage vertex and the mesh.
    pub goal: f64,
    /// Passes over all vertices.
    pub rounds: usize,
}

/// Decimates a closed, outward cage towards `target` vertices, keeping every point of `guards`
/// inside it at distance >= its own clearance (which the input must already satisfy); then, with
/// `tighten`, passes that move each cage vertex inward along its normal towards `tighten.goal`
/// from the mesh, each move accepted only under the same checks as a collapse (enclosure,
/// clearance, flips, angles, folds, self-intersections).
///
/// A large cage (at least [`HALVES_FROM`] times the target and [`HALVES_MIN_VERTICES`]: the
/// voxel surfaces of tight offsets) is first decimated on both sides of a plane at once, one
/// core each: the cage is the same whatever the number of threads.
///
/// Inputs:
///   cage       #C by 3 vertices, #F by 3 triangles, closed 2-manifold, outward
///   target     vertex count to stop at
///   guards     points to keep inside, each with its clearance
///   clearance  largest clearance of any guard
///   tighten    the distance function to the mesh and the goal distance, or `None`
///   weight     #C importance of each vertex (>= 1), or empty for all 1: a collapse costs its
///              quadric error times the larger weight of its two vertices
///   planes     #F planes (unit normal n, d: n·x + d = 0, absolute coordinates) whose quadrics
///              stand for the faces' own, area-weighted: the surface the decimation should
///              approximate, when it is not the input's (or `None`)
/// Output: the cage, compacted (vertices in their original relative order).
pub(crate) fn decimate_and_tighten(
    cage: TriMesh,
    target: usize,
    guards: &PointGrid,
    clearance: f64,
    tighten: Option<&Tighten>,
    weight: Vec<f64>,
    planes: Option<&[(Point, f64)]>,
) -> TriMesh {
    let nv = cage.vertices.len();
    if nv <= target && tighten.is_none() {
        return cage;
    }
    let mut d = Decimator::new(cage, DECIMATION, guards, clearance, weight, planes);
    if nv >= HALVES_FROM * target && nv >= HALVES_MIN_VERTICES {
        let quota = HALVES_STOP * target;
        d = d.on_both_sides(|side, total| {
            let mine = (0..side.pos.len()).filter(|&v| side.is_mine(v)).count();
            let share = (quota as f64 * mine as f64 / total as f64).ceil() as usize;
            side.collapse_cheapest(mine, share);
        });
    }
    let alive = d.vf.iter().filter(|f| !f.is_empty()).count();
    d.collapse_cheapest(alive, target);
    if let Some(t) = tighten {
        d.tighten(t);
    }
    d.into_mesh()
}

impl<'g> Decimator<'g> {
    /// The decimation state of a closed, outward cage (see [`decimate_and_tighten`]).
    /// `planes`: as in [`decimate_and_tighten`], the faces' own planes when `None`.
    fn new(
        cage: TriMesh,
        rules: Rules,
        guards: &'g PointGrid,
        clearance: f64,
        weight: Vec<f64>,
        planes: Option<&[(Point, f64)]>,
    ) -> Self {
        let nv = cage.vertices.len();
        let (lo, hi) = bbox_of(cage.vertices.iter().copied());
        let origin: Point = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
        let pos: Vec<Point> = cage.vertices.iter().map(|&p| sub(p, origin)).collect();
        let mut vf = vec![Vec::new(); nv];
        let mut quadric = vec![Quadric::default(); nv];
        for (f, t) in cage.faces.iter().enumerate() {
            let p = t.map(|v| pos[v]);
            let n = tri_normal(&p);
            let l = norm(n);
            let (un, d) = match planes {
                // n·(x + origin) + d = 0 in the shifted coordinates.
                Some(planes) => (planes[f].0, planes[f].1 + dot(planes[f].0, origin)),
                None => {
                    let un = n.map(|x| x / l);
                    (un, -dot(un, p[0]))
                }
            };
            let q = Quadric::plane(un, d, 0.5 * l);
            for &v in t {
                vf[v].push(f);
                quadric[v] = quadric[v].add(&q);
            }
        }
        let nf = cage.faces.len();
        let face_box: Vec<(Point, Point)> = cage
            .faces
            .iter()
            .map(|t| bbox_of(t.map(|v| pos[v])))
            .collect();
        let face_alive = vec![true; nf];
        Decimator {
            faces: cage.faces,
            face_hash: FaceHash::new(&face_box, &face_alive),
            live_faces: nf,
            face_alive,
            face_box,
            pos,
            vf,
            stamp: vec![0; nv],
            quadric,
            origin,
            guards,
            clearance,
            rules,
            min_sin: rules.min_angle_deg.to_radians().sin(),
            weight,
            side: None,
        }
    }

    /// Collapses edges, cheapest first, until `alive` (the vertices counted) is down to
    /// `target` or no collapse is admissible. With a [`Side`], only edges with both ends in it
    /// are queued.
    fn collapse_cheapest(&mut self, alive: usize, target: usize) {
        let mut heap = BinaryHeap::new();
        for (t, &live) in self.faces.iter().zip(&self.face_alive) {
            if !live {
                continue;
            }
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                if a < b
                    && self
                        .side
                        .is_none_or(|s| s.contains(self.pos[a]) && s.contains(self.pos[b]))
                {
                    heap.push(self.candidate(a, b));
                }
            }
        }
        self.run(heap, alive.saturating_sub(target));
    }

    /// The loop of the module doc: collapses the candidates of `heap`, cheapest first, skipping
    /// stale ones and queueing the edges of each kept vertex, until `budget` collapses are done
    /// or the heap is empty. Returns how many were done.
    fn run(&mut self, mut heap: BinaryHeap<Candidate>, budget: usize) -> usize {
        let mut done = 0;
        while done < budget {
            let Some(c) = heap.pop() else { break };
            if c.stamp != (self.stamp[c.a], self.stamp[c.b])
                || self.vf[c.b].is_empty()
                || self.vf[c.a].is_empty()
            {
                continue;
            }
            let kept = if c.gone == c.b { c.a } else { c.b };
            if self.try_collapse(kept, c.gone) {
                done += 1;
                if done < budget {
                    for w in self.neighbours(kept) {
                        heap.push(self.candidate(kept, w));
                    }
                }
            }
        }
        done
    }

    /// `work` done on either side of the plane through the median vertex across the cage's
    /// longest extent, both sides at once (one core each), then the two merged. `work` gets a
    /// copy of the cage that admits only collapses whose faces, old and new, all lie strictly on
    /// its side, and the vertex count of the whole cage. So the two sides never
    /// touch the same face or come near each other's faces, and the faces crossing the plane
    /// stay as they are: the result is what the two sides would give one after the other,
    /// whatever the threads.
    fn on_both_sides(self, work: impl Fn(&mut Decimator<'g>, usize) + Sync) -> Self {
        let sides = self.halves();
        let total = self.pos.len();
        let run = |side: Side| {
            let mut d = self.side_copy(side);
            work(&mut d, total);
            d.side = None;
            d
        };
        let (below, above) = rayon::join(|| run(sides[0]), || run(sides[1]));
        self.merge_sides(&sides, [below, above])
    }

    /// The two open half-spaces on either side of the plane through the median alive vertex
    /// across the longest extent of the alive vertices.
    fn halves(&self) -> [Side; 2] {
        let alive: Vec<Point> = (0..self.pos.len())
            .filter(|&v| !self.vf[v].is_empty())
            .map(|v| self.pos[v])
            .collect();
        let (lo, hi) = bbox_of(alive.iter().copied());
        let axis = (0..3)
            .max_by(|&i, &j| (hi[i] - lo[i]).total_cmp(&(hi[j] - lo[j])))
            .expect("three axes");
        let mut along: Vec<f64> = alive.iter().map(|p| p[axis]).collect();
        along.sort_by(f64::total_cmp);
        let cut = along[along.len() / 2];
        [true, false].map(|below| Side { axis, cut, below })
    }

    /// Whether vertex v is alive and lies strictly on this copy's side (every vertex if none).
    fn is_mine(&self, v: usize) -> bool {
        !self.vf[v].is_empty() && self.side.is_none_or(|s| s.contains(self.pos[v]))
    }

    /// Whether every face around the vertices `around` lies strictly on this copy's side.
    fn star_is_mine(&self, around: &[usize]) -> bool {
        self.side.is_none_or(|side| {
            around.iter().all(|&v| {
                self.vf[v]
                    .iter()
                    .all(|&f| self.faces[f].iter().all(|&w| side.contains(self.pos[w])))
            })
        })
    }

    /// A copy of the cage for `side`, without the faces wholly on the other side.
    fn side_copy(&self, side: Side) -> Decimator<'g> {
        let face_alive: Vec<bool> = (self.faces.iter().zip(&self.face_alive))
            .map(|(t, &live)| {
                live && t
                    .iter()
                    .any(|&v| side.contains(self.pos[v]) || on_cut(side, self.pos[v]))
            })
            .collect();
        Decimator {
            pos: self.pos.clone(),
            faces: self.faces.clone(),
            face_hash: FaceHash::new(&self.face_box, &face_alive),
            live_faces: face_alive.iter().filter(|&&a| a).count(),
            face_alive,
            face_box: self.face_box.clone(),
            vf: self.vf.clone(),
            stamp: self.stamp.clone(),
            quadric: self.quadric.clone(),
            origin: self.origin,
            guards: self.guards,
            clearance: self.clearance,
            rules: self.rules,
            min_sin: self.min_sin,
            weight: self.weight.clone(),
            side: Some(side),
        }
    }

    /// Passes over the alive vertices that move each towards `t.goal` from the mesh, inward
    /// along its normal, under the checks of a collapse; stops after a pass that moved none.
    /// (Not on both sides at once: the moves reach another fixed point, on the captures a few
    /// per cent farther from the mesh, for 0.1 s.)
    fn tighten(&mut self, t: &Tighten) {
        let origin = self.origin;
        for _ in 0..t.rounds {
            let mut moved = 0;
            for v in 0..self.pos.len() {
                if self.vf[v].is_empty() {
                    continue;
                }
                let p = self.pos[v];
                let dist = (t.distance)(std::array::from_fn(|k| p[k] + origin[k]));
                let excess = dist - t.goal;
                if excess <= 0.02 * t.goal {
                    continue;
                }
                let n = self.vertex_normal(v);
                for frac in [0.8, 0.4, 0.15] {
                    let q: Point = std::array::from_fn(|k| p[k] - frac * excess * n[k]);
                    if self.try_move(v, q) {
                        moved += 1;
                        break;
                    }
                }
            }
            if moved == 0 {
                break;
            }
        }
    }

    /// The cage with each side's vertices and faces from that side's decimation, and the faces
    /// that cross the plane (which neither touched) as they were.
    fn merge_sides(mut self, sides: &[Side; 2], mut done: [Decimator<'g>; 2]) -> Self {
        let side_of = |p: Point| sides.iter().position(|s| s.contains(p));
        let vertex_side: Vec<Option<usize>> = self.pos.iter().map(|&p| side_of(p)).collect();
        for f in 0..self.faces.len() {
            let t = self.faces[f];
            let Some(s) = vertex_side[t[0]] else { continue };
            if t.iter().all(|&v| vertex_side[v] == Some(s)) {
                let d = &done[s];
                self.faces[f] = d.faces[f];
                self.face_alive[f] = d.face_alive[f];
                self.face_box[f] = d.face_box[f];
            }
        }
        for (v, s) in vertex_side.iter().enumerate() {
            if let Some(s) = *s {
                let d = &mut done[s];
                self.pos[v] = d.pos[v];
                self.vf[v] = std::mem::take(&mut d.vf[v]);
                self.stamp[v] = d.stamp[v];
                self.quadric[v] = d.quadric[v];
                if !self.weight.is_empty() {
                    self.weight[v] = d.weight[v];
                }
            }
        }
        self.live_faces = self.face_alive.iter().filter(|&&a| a).count();
        self.face_hash = FaceHash::new(&self.face_box, &self.face_alive);
        self
    }

    /// The cage as it now is, compacted (vertices in their original relative order).
    fn into_mesh(self) -> TriMesh {
        let mut map = vec![usize::MAX; self.pos.len()];
        let mut vertices = Vec::new();
        for (v, m) in map.iter_mut().enumerate() {
            if !self.vf[v].is_empty() {
                *m = vertices.len();
                vertices.push(std::array::from_fn(|k| self.pos[v][k] + self.origin[k]));
            }
        }
        let faces = self
            .faces
            .iter()
            .zip(&self.face_alive)
            .filter(|(_, &alive)| alive)
            .map(|(t, _)| t.map(|v| map[v]))
            .collect();
        TriMesh { vertices, faces }
    }
}

/// Removes the cage vertices `remove` (indices into `cage`), each by collapsing it into one of
/// its neighbours under the checks of [`decimate_and_tighten`] (enclosure and clearance of
/// `guards`, flips, angles, folds, self-intersections) under the [`REMOVAL`] rules: angles and
/// folds relaxed for a vertex in a crease. Each is one run of the loop with the vertex's edges
/// queued and a budget of one. Returns the compacted cage and how many were removed (a vertex
/// no collapse can remove stays).
pub(crate) fn collapse_vertices(
    cage: TriMesh,
    remove: &[usize],
    guards: &PointGrid,
    clearance: f64,
) -> (TriMesh, usize) {
    let mut d = Decimator::new(cage, REMOVAL, guards, clearance, Vec::new(), None);
    let mut removed = 0;
    for &v in remove {
        // For one v, the order (cost, min(v, w), max(v, w)) is that of (cost, w).
        let heap = (d.neighbours(v).into_iter())
            .map(|w| Candidate {
                gone: v,
                ..d.candidate(v, w)
            })
            .collect();
        removed += d.run(heap, 1);
    }
    (d.into_mesh(), removed)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Deterministic points on a wavy sheet, dense like a subdivided capture, each with a
    /// clearance between 0.02 and 0.03.
    fn dense_sheet() -> (Vec<Point>, Vec<f64>) {
        let mut pts = Vec::new();
        let mut clear = Vec::new();
        for i in 0..300 {
            for j in 0..300 {
                let (x, y) = (i as f64 / 299.0, j as f64 / 299.0);
                pts.push([x, y, 0.05 * (7.0 * x).sin() * (5.0 * y).cos()]);
                clear.push(0.02 + 0.01 * ((i * 7 + j * 13) % 10) as f64 / 10.0);
            }
        }
        (pts, clear)
    }

    /// The chunk tests the decimation uses decide exactly what the per-point tests decide, and
    /// on a dense sheet they settle most points without visiting them.
    #[test]
    fn chunk_tests_agree_with_every_point() {
        let (pts, clear) = dense_sheet();
        let grid = PointGrid::new(pts.clone(), clear.clone(), 0.05);
        let o = [0.3, -0.2, 0.1];
        let mut visited_all = 0usize;
        let mut visited_chunked = 0usize;
        let (mut passes, mut fails) = (0, 0);
        for step in 0..60 {
            let s = step as f64;
            // A triangle above the sheet, at heights that bracket the clearances.
            let h = 0.005 + 0.002 * s;
            let (cx, cy) = ((0.37 * s).fract(), (0.61 * s).fract());
            let t: [Point; 3] = [
                [cx - 0.1, cy - 0.05, h],
                [cx + 0.1, cy - 0.03, h + 0.01],
                [cx, cy + 0.1, h + 0.02],
            ]
            .map(|p| sub(p, o));
            let (lo, hi) = bbox_of(t);
            let c = 0.03;
            let bmin: Point = std::array::from_fn(|k| lo[k] + o[k] - c);
            let bmax: Point = std::array::from_fn(|k| hi[k] + o[k] + c);
            let clears = |g: Point, cg: f64| {
                let x = sub(g, o);
                let q = sub(x, closest_point_on_triangle(x, t[0], t[1], t[2]));
                dot(q, q) >= cg * cg
            };
            let brute = pts
                .iter()
                .zip(&clear)
                .filter(|(p, _)| (0..3).all(|k| p[k] >= bmin[k] && p[k] <= bmax[k]))
                .all(|(&p, &cg)| {
                    visited_all += 1;
                    clears(p, cg)
                });
            let chunked = grid.all_in_box(
                bmin,
                bmax,
                |ch| ch.clears_triangle(o, &t),
                |p, cg| {
                    visited_chunked += 1;
                    clears(p, cg)
                },
            );
            assert_eq!(brute, chunked, "step {step}");
            if brute {
                passes += 1;
            } else {
                fails += 1;
            }
            // A box test: the same answer as the per-point box test.
            let (tlo, thi) = (sub(bmin, o), sub([bmin[0] + 0.04, bmin[1] + 0.04, 0.0], o));
            let inside = |x: Point| (0..3).all(|k| x[k] >= tlo[k] && x[k] <= thi[k]);
            let brute = pts.iter().all(|&p| !inside(sub(p, o)));
            let chunked = grid.all_in_box(
                [-1.0; 3],
                [2.0; 3],
                |ch| ch.misses_box(o, tlo, thi),
                |p, _| !inside(sub(p, o)),
            );
            assert_eq!(brute, chunked, "box at step {step}");
        }
        assert!(passes > 5 && fails > 5, "{passes} passes, {fails} fails");
        assert!(
            visited_chunked * 4 < visited_all,
            "chunks visited {visited_chunked} points, every point {visited_all}"
        );
    }
}
