//! Generalized winding numbers, exact point–triangle distances, and the "is the mesh inside the
//! cage" check.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::aabb::TriangleTree;
use crate::geom::{cross, dot, norm, sub};
use crate::{Point, TriMesh};

const FOUR_PI: f64 = 4.0 * std::f64::consts::PI;

/// Signed solid angle of triangle (a, b, c) seen from x (Van Oosterom–Strackee), in [-2π, 2π].
///
/// A point on the triangle itself (within rounding) gets 0, the mean of the two one-sided limits,
/// so that a point on a face of a closed surface has winding number ½.
#[inline]
pub(crate) fn solid_angle(a: Point, b: Point, c: Point, x: Point) -> f64 {
    let a = sub(a, x);
    let b = sub(b, x);
    let c = sub(c, x);
    let (la, lb, lc) = (norm(a), norm(b), norm(c));
    let det = dot(a, cross(b, c));
    let lll = la * lb * lc;
    let den = lll + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb;
    // det/lll is about the distance to the plane over the triangle's size; den <= 0 only when x
    // projects onto the closed triangle.
    if det.abs() <= 1e-12 * lll && den <= 1e-12 * lll {
        return 0.0;
    }
    2.0 * det.atan2(den)
}

/// Sum of the signed solid angles of free triangles seen from x.
pub(crate) fn solid_angle_sum(triangles: &[[Point; 3]], x: Point) -> f64 {
    triangles
        .iter()
        .map(|t| solid_angle(t[0], t[1], t[2], x))
        .sum()
}

/// Generalized winding number of `x` with respect to a triangle mesh (Jacobson et al. 2013):
/// the sum of the signed solid angles of its faces over 4π, brute force (O(#F) per point).
///
/// For many points use [`winding_numbers`] (a `WindingTree`): the same values, to rounding.
///
/// Inputs:
///   mesh_vertices  #V by 3
///   mesh_faces     #F by 3, counter-clockwise seen from outside
///   x              query point
/// Output: ≈1 inside a closed outward surface, ≈0 outside, ½ on it; fractional for open meshes;
/// NaN if a face index is out of range.
pub fn winding_number(mesh_vertices: &[Point], mesh_faces: &[[usize; 3]], x: Point) -> f64 {
    if !indices_in_range(mesh_vertices, mesh_faces) {
        return f64::NAN;
    }
    mesh_faces
        .iter()
        .map(|t| {
            solid_angle(
                mesh_vertices[t[0]],
                mesh_vertices[t[1]],
                mesh_vertices[t[2]],
                x,
            )
        })
        .sum::<f64>()
        / FOUR_PI
}

fn indices_in_range(vertices: &[Point], faces: &[[usize; 3]]) -> bool {
    faces.iter().flatten().all(|&v| v < vertices.len())
}

/// Generalized winding number of every point, through a `WindingTree` built once (exact: equal
/// to [`winding_number`] up to rounding), in parallel; each point is summed serially in a fixed
/// order, so its value depends neither on the thread count nor on the other points.
///
/// Inputs:
///   mesh_vertices  #V by 3
///   mesh_faces     #F by 3
///   points         #P by 3 query points
/// Output: #P winding numbers (all NaN if a face index is out of range)
pub fn winding_numbers(
    mesh_vertices: &[Point],
    mesh_faces: &[[usize; 3]],
    points: &[Point],
) -> Vec<f64> {
    WindingTree::new(mesh_vertices, mesh_faces).winding_numbers(points)
}

/// Faces per leaf of a [`WindingTree`]. 4, 8, 16 and 32 measured on 1M points in a 1996-face
/// cage: all within the run-to-run noise (±20 %) of each other.
const LEAF_FACES: usize = 8;

/// A node's box is inflated by this fraction of its longest side before the "is x outside" test,
/// so that a cap is only ever evaluated from at least that far: its solid angles are then well
/// conditioned (error ~ 1e-16 / BOX_MARGIN per term) and never meet the "on the triangle" rule
/// of [`solid_angle`].
const BOX_MARGIN: f64 = 1e-2;

/// The terms of [`solid_angle`] for triangle (a, b, c) seen from x, given a − x, b − x, c − x,
/// their lengths and the dot products a·b, b·c, c·a: (det, den, lll), the same bits.
#[inline]
fn vos_terms(a: Point, b: Point, c: Point, l: [f64; 3], ab: f64, bc: f64, ca: f64) -> [f64; 3] {
    let det = dot(a, cross(b, c));
    let lll = l[0] * l[1] * l[2];
    let den = lll + ab * l[2] + bc * l[0] + ca * l[1];
    [det, den, lll]
}

/// A running sum of half solid angles atan2(det, den), kept as the complex product of the
/// den + i·det (in the right half-plane) and a count of half turns: one atan2 per point instead
/// of one per triangle, and the sum is not reduced modulo 2π.
#[derive(Clone, Copy, Debug)]
struct AngleSum {
    re: f64,
    im: f64,
    half_turns: i64,
}

impl AngleSum {
    fn new() -> AngleSum {
        AngleSum {
            re: 1.0,
            im: 0.0,
            half_turns: 0,
        }
    }

    /// Adds atan2(det, den), or nothing where [`solid_angle`] says "x on the triangle".
    #[inline]
    fn add(&mut self, [det, den, lll]: [f64; 3]) {
        if det.abs() <= 1e-12 * lll && den <= 1e-12 * lll {
            return;
        }
        // Into the right half-plane: den < 0 here means |det| > 1e-12 lll, a definite sign.
        let (mut zr, mut zi) = (den, det);
        if zr < 0.0 {
            zr = -zr;
            zi = -zi;
            self.half_turns += if det > 0.0 { 1 } else { -1 };
        }
        let (ar, ai) = (self.re, self.im);
        let mut r = ar * zr - ai * zi;
        let mut i = ar * zi + ai * zr;
        // Both factors have arguments in [−π/2, π/2]: the product's is their sum, in [−π, π].
        if r < 0.0 {
            // Near the negative real axis both factors lie in the same half: its sign decides.
            let up = if (ai >= 0.0) == (zi >= 0.0) {
                ai >= 0.0
            } else {
                i >= 0.0
            };
            self.half_turns += if up { 1 } else { -1 };
            r = -r;
            i = -i;
        }
        // Rescale by a power of two (exact) to keep the magnitude near 1.
        let e = (r.max(i.abs()).to_bits() >> 52) & 0x7ff;
        if e != 0 && e < 2046 {
            let s = f64::from_bits((2046 - e) << 52);
            r *= s;
            i *= s;
        }
        self.re = r;
        self.im = i;
    }

    /// The sum over 2π: the winding number of the triangles added (NaN if a term was NaN).
    fn winding_number(&self) -> f64 {
        0.5 * self.half_turns as f64 + self.im.atan2(self.re) / (2.0 * std::f64::consts::PI)
    }
}

#[derive(Clone, Debug)]
struct WindingNode {
    /// The bounding box of the node's triangles, inflated by [`BOX_MARGIN`].
    lo: Point,
    hi: Point,
    /// Leaf: triangles `first..first + count` of [`WindingTree::tris`]. Inner: `count == 0`, the
    /// children are nodes `first` and `first + 1`.
    first: usize,
    count: usize,
    /// Whether x outside the box sums the cap (else: the leaf's faces or the children, which
    /// are fewer triangles in all than the cap).
    use_cap: bool,
    /// The cap (stored only when `use_cap`): the paths `strips[strip_first..strip_end]`, each a
    /// range of [`WindingTree::cap_points`], whose consecutive points (a, b) give the cap
    /// triangles (apex, a, b).
    apex: Point,
    strip_first: usize,
    strip_end: usize,
}

/// Exact hierarchical generalized winding numbers of one triangle mesh (Jacobson, Kavan,
/// Sorkine-Hornung 2013, §3.3), built once and queried for many points.
///
/// A patch P of faces seen from a point x outside a box containing it has the same winding
/// number as any cap C with the same boundary inside that box (P − C is a closed surface in the
/// box, whose winding number at x is 0): the fan over the boundary from one of its vertices. This
/// is exact (not an approximation), for open meshes and any face list too (boundary edges count
/// with orientation: a → b cancels one b → a; repeated, degenerate, non-manifold faces are fine).
///
/// ```text
/// build:   split the faces (median of the centroids along their longest axis) down to leaves
///          of ≤ LEAF_FACES faces; for each node n keep its box B(n) (inflated by BOX_MARGIN),
///          the boundary ∂P(n) = Σ_faces (a→b + b→c + c→a), reduced, walked into closed
///          trails, and the cap C(n) = { (o, a, b) : a→b ∈ ∂P(n), o ∉ {a, b} } for o the first
///          vertex of ∂P(n)
/// w(x)   = Ω(root, x) / 4π,
/// Ω(n,x) = Σ_{t ∈ C(n)} Ω_t(x)        if x ∉ B(n)     (closed patch: C = ∅, 0)
///          Σ_{t ∈ P(n)} Ω_t(x)        if n is a leaf  (Van Oosterom–Strackee, ½ on a face)
///          Ω(left, x) + Ω(right, x)   otherwise
/// ```
///
/// A node visited from outside uses its leaf faces or its children instead of its cap where they
/// are fewer triangles (same value). The half angles Ω_t / 2 = atan2(det, den) are summed as one
/// complex product (one atan2 per point). The traversal order is fixed: a point's value depends
/// only on the mesh and the point. Points on a face lie in that face's leaf box, so the surface
/// gets ½ exactly as in [`winding_number`].
#[derive(Clone, Debug)]
pub struct WindingTree {
    nodes: Vec<WindingNode>,
    /// Triangle corners, in leaf order.
    tris: Vec<[Point; 3]>,
    /// The cap paths of all nodes that use their cap: ranges of `cap_points`.
    strips: Vec<(usize, usize)>,
    cap_points: Vec<Point>,
    /// A face index was out of range: every winding number is NaN.
    invalid: bool,
}

/// A node's boundary: (u, v, k) with u < v, meaning k times the directed edge u → v (k < 0: |k|
/// times v → u), sorted by (u, v), no zero k.
type Chain = Vec<(usize, usize, i64)>;

/// Sorts a chain and adds up the coefficients of equal edges, dropping those that cancel.
fn reduce(mut chain: Chain) -> Chain {
    chain.sort_unstable_by_key(|&(u, v, _)| (u, v));
    let mut out: Chain = Vec::with_capacity(chain.len());
    for (u, v, k) in chain {
        match out.last_mut() {
            Some(last) if (last.0, last.1) == (u, v) => last.2 += k,
            _ => {
                if out.last().is_some_and(|l| l.2 == 0) {
                    out.pop();
                }
                out.push((u, v, k));
            }
        }
    }
    if out.last().is_some_and(|l| l.2 == 0) {
        out.pop();
    }
    out
}

/// The cap of a boundary chain as paths of vertex indices, and its apex o: the directed edges
/// (with multiplicity) walked into closed trails, the first from o, the first source vertex;
/// that trail is cut at o (the edges at o give degenerate fan triangles). Deterministic.
fn cap_paths(chain: &Chain) -> (Option<usize>, Vec<Vec<usize>>) {
    let mut edges: Vec<(usize, usize)> = chain
        .iter()
        .flat_map(|&(u, v, k)| {
            let e = if k > 0 { (u, v) } else { (v, u) };
            std::iter::repeat_n(e, k.unsigned_abs() as usize)
        })
        .collect();
    edges.sort_unstable();
    let Some(&(apex, _)) = edges.first() else {
        return (None, Vec::new());
    };
    // Out-edges of vertex `edges[i].0` are a run of `edges`; `next[run]` is its first unused.
    let sources: Vec<usize> = {
        let mut s: Vec<usize> = edges.iter().map(|e| e.0).collect();
        s.dedup();
        s
    };
    let run_start: Vec<usize> = sources
        .iter()
        .map(|&s| edges.partition_point(|e| e.0 < s))
        .collect();
    let mut next = run_start.clone();
    let run_end = |r: usize| run_start.get(r + 1).copied().unwrap_or(edges.len());
    let mut paths = Vec::new();
    for r0 in 0..sources.len() {
        while next[r0] < run_end(r0) {
            // A balanced (∂∂ = 0) edge set: a walk from s can only get stuck back at s.
            let mut trail = vec![sources[r0]];
            let mut r = r0;
            while next[r] < run_end(r) {
                let v = edges[next[r]].1;
                next[r] += 1;
                trail.push(v);
                match sources.binary_search(&v) {
                    Ok(rv) => r = rv,
                    Err(_) => break, // not balanced (cannot happen): stop the walk
                }
            }
            if trail[0] == apex {
                paths.extend(
                    trail
                        .split(|&v| v == apex)
                        .filter(|p| p.len() >= 2)
                        .map(<[usize]>::to_vec),
                );
            } else if trail.len() >= 2 {
                paths.push(trail);
            }
        }
    }
    (Some(apex), paths)
}

/// The bounding box of some points; (−∞, +∞) if a coordinate is NaN, so that such a node is
/// always entered and its faces give NaN as in the brute-force sum.
fn bounds(points: impl IntoIterator<Item = Point>) -> (Point, Point) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in points {
        for d in 0..3 {
            if p[d].is_nan() {
                return ([f64::NEG_INFINITY; 3], [f64::INFINITY; 3]);
            }
            lo[d] = lo[d].min(p[d]);
            hi[d] = hi[d].max(p[d]);
        }
    }
    (lo, hi)
}

struct Builder<'a> {
    vertices: &'a [Point],
    faces: &'a [[usize; 3]],
    centroids: Vec<Point>,
    order: Vec<usize>,
}

impl WindingTree {
    /// Builds the tree over the faces (O(#F log #F)).
    ///
    /// Inputs:
    ///   vertices  #V by 3
    ///   faces     #F by 3 indices into `vertices` (an empty list gives winding number 0; an
    ///             index out of range gives NaN for every point)
    pub fn new(vertices: &[Point], faces: &[[usize; 3]]) -> WindingTree {
        let mut tree = WindingTree {
            nodes: Vec::new(),
            tris: Vec::new(),
            strips: Vec::new(),
            cap_points: Vec::new(),
            invalid: !indices_in_range(vertices, faces),
        };
        if tree.invalid || faces.is_empty() {
            return tree;
        }
        let centroids = faces
            .iter()
            .map(|t| std::array::from_fn(|d| t.iter().map(|&v| vertices[v][d]).sum::<f64>() / 3.0))
            .collect();
        let mut b = Builder {
            vertices,
            faces,
            centroids,
            order: (0..faces.len()).collect(),
        };
        tree.nodes.push(WindingNode {
            lo: [0.0; 3],
            hi: [0.0; 3],
            first: 0,
            count: 0,
            use_cap: false,
            apex: [0.0; 3],
            strip_first: 0,
            strip_end: 0,
        });
        tree.build(&mut b, 0, 0, faces.len());
        tree.tris = b
            .order
            .iter()
            .map(|&f| faces[f].map(|v| vertices[v]))
            .collect();
        tree
    }

    /// Fills node `n` over faces `b.order[a..e]` and its subtree; returns its boundary and the
    /// number of triangles its evaluation from outside its box sums.
    fn build(&mut self, b: &mut Builder, n: usize, a: usize, e: usize) -> (Chain, usize) {
        let (vertices, faces) = (b.vertices, b.faces);
        let (mut lo, mut hi) = bounds(
            b.order[a..e]
                .iter()
                .flat_map(|&f| faces[f].map(|v| vertices[v])),
        );
        let margin = BOX_MARGIN * (0..3).map(|d| hi[d] - lo[d]).fold(0.0, f64::max);
        for d in 0..3 {
            lo[d] -= margin;
            hi[d] += margin;
        }
        let (chain, inner_cost) = if e - a <= LEAF_FACES {
            let mut chain = Vec::with_capacity(3 * (e - a));
            for &f in &b.order[a..e] {
                let t = faces[f];
                for (u, v) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                    match u.cmp(&v) {
                        std::cmp::Ordering::Less => chain.push((u, v, 1)),
                        std::cmp::Ordering::Greater => chain.push((v, u, -1)),
                        std::cmp::Ordering::Equal => {}
                    }
                }
            }
            self.nodes[n].first = a;
            self.nodes[n].count = e - a;
            (reduce(chain), e - a)
        } else {
            let (clo, chi) = bounds(b.order[a..e].iter().map(|&f| b.centroids[f]));
            let axis = (0..3)
                .max_by(|&i, &j| (chi[i] - clo[i]).total_cmp(&(chi[j] - clo[j])))
                .unwrap_or(0);
            let mid = (a + e) / 2;
            let cents = &b.centroids;
            b.order[a..e].select_nth_unstable_by(mid - a, |&i, &j| {
                cents[i][axis].total_cmp(&cents[j][axis]).then(i.cmp(&j))
            });
            let left = self.nodes.len();
            let blank = self.nodes[n].clone();
            self.nodes.push(blank.clone());
            self.nodes.push(blank);
            self.nodes[n].first = left;
            self.nodes[n].count = 0;
            let (mut chain, cl) = self.build(b, left, a, mid);
            let (cr, cost_r) = self.build(b, left + 1, mid, e);
            chain.extend(cr);
            (reduce(chain), cl + cost_r)
        };
        let (apex, paths) = cap_paths(&chain);
        let cap_cost: usize = paths.iter().map(|p| p.len() - 1).sum();
        let node = &mut self.nodes[n];
        node.lo = lo;
        node.hi = hi;
        node.use_cap = cap_cost <= inner_cost;
        if node.use_cap {
            node.apex = apex.map_or([0.0; 3], |o| vertices[o]);
            node.strip_first = self.strips.len();
            for p in &paths {
                let start = self.cap_points.len();
                self.cap_points.extend(p.iter().map(|&v| vertices[v]));
                self.strips.push((start, self.cap_points.len()));
            }
            node.strip_end = self.strips.len();
        }
        (chain, cap_cost.min(inner_cost))
    }

    /// Generalized winding number of `x` (≈1 inside a closed outward surface, ≈0 outside, ½ on
    /// it, fractional for an open one): [`winding_number`] up to rounding.
    pub fn winding_number(&self, x: Point) -> f64 {
        if self.invalid {
            return f64::NAN;
        }
        if self.nodes.is_empty() {
            return 0.0;
        }
        // Median splits: depth ≤ log2(#F) + 1 < 64, and the stack holds at most depth + 1.
        let mut stack = [0usize; 128];
        let mut top = 1;
        let mut sum = AngleSum::new();
        while top > 0 {
            top -= 1;
            let node = &self.nodes[stack[top]];
            // NaN coordinates compare false: "inside", down to the faces (NaN, as brute force).
            let outside = (0..3).any(|d| x[d] < node.lo[d] || x[d] > node.hi[d]);
            if outside && node.use_cap {
                self.add_cap(node, x, &mut sum);
            } else if node.count > 0 {
                for t in &self.tris[node.first..node.first + node.count] {
                    let (a, b, c) = (sub(t[0], x), sub(t[1], x), sub(t[2], x));
                    let l = [norm(a), norm(b), norm(c)];
                    sum.add(vos_terms(a, b, c, l, dot(a, b), dot(b, c), dot(c, a)));
                }
            } else {
                stack[top] = node.first + 1;
                stack[top + 1] = node.first;
                top += 2;
            }
        }
        sum.winding_number()
    }

    /// Adds the cap triangles (apex, a, b) of `node`, walking each path once: every point's
    /// vector, length and dot product with the apex's are computed once per path step.
    #[inline]
    fn add_cap(&self, node: &WindingNode, x: Point, sum: &mut AngleSum) {
        let o = sub(node.apex, x);
        let lo = norm(o);
        for &(s, e) in &self.strips[node.strip_first..node.strip_end] {
            let path = &self.cap_points[s..e];
            let Some((&p0, rest)) = path.split_first() else {
                continue;
            };
            let mut a = sub(p0, x);
            let mut la = norm(a);
            let mut oa = dot(o, a);
            for &p in rest {
                let b = sub(p, x);
                let lb = norm(b);
                let ob = dot(o, b);
                // (det, den, lll) of solid_angle(apex, a, b, x); dot(b, o) = dot(o, b) bitwise.
                sum.add(vos_terms(o, a, b, [lo, la, lb], oa, dot(a, b), ob));
                (a, la, oa) = (b, lb, ob);
            }
        }
    }

    /// [`WindingTree::winding_number`] of every point, in parallel.
    ///
    /// Input: points #P by 3. Output: #P winding numbers.
    pub fn winding_numbers(&self, points: &[Point]) -> Vec<f64> {
        points
            .par_iter()
            .with_min_len(16)
            .map(|&x| self.winding_number(x))
            .collect()
    }
}

/// Closest point to p on the segment [a, b] (a point for a = b) and its parameter t in [0, 1].
#[inline]
fn closest_on_segment(p: Point, a: Point, b: Point) -> (Point, f64) {
    let ab = sub(b, a);
    let l2 = dot(ab, ab);
    let t = if l2 > 0.0 {
        (dot(sub(p, a), ab) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ([a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]], t)
}

/// Closest point to p on the closed triangle (a, b, c) (Ericson, Real-Time Collision Detection,
/// 5.1.5), falling back to the three edges for a degenerate triangle.
pub(crate) fn closest_point_on_triangle(p: Point, a: Point, b: Point, c: Point) -> Point {
    closest_on_triangle(p, a, b, c).0
}

/// [`closest_point_on_triangle`] and the barycentric coordinates of that point w.r.t.
/// (a, b, c): three non-negative weights that sum to 1.
pub(crate) fn closest_on_triangle(p: Point, a: Point, b: Point, c: Point) -> (Point, [f64; 3]) {
    let (q, w) = ericson(p, a, b, c);
    if q.iter().all(|x| x.is_finite()) && w.iter().all(|x| x.is_finite()) {
        return (q, w);
    }
    let mut best = (a, [1.0, 0.0, 0.0]);
    let mut bd = f64::INFINITY;
    for (s, (u, v)) in [(a, b), (b, c), (c, a)].into_iter().enumerate() {
        let (q, t) = closest_on_segment(p, u, v);
        let d = dot(sub(p, q), sub(p, q));
        if d < bd {
            bd = d;
            let mut w = [0.0; 3];
            w[s] = 1.0 - t;
            w[(s + 1) % 3] = t;
            best = (q, w);
        }
    }
    best
}

#[inline]
fn ericson(p: Point, a: Point, b: Point, c: Point) -> (Point, [f64; 3]) {
    let at = |o: Point, d: Point, t: f64| [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]];
    let ab = sub(b, a);
    let ac = sub(c, a);
    let ap = sub(p, a);
    let d1 = dot(ab, ap);
    let d2 = dot(ac, ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return (a, [1.0, 0.0, 0.0]); // vertex region a
    }
    let bp = sub(p, b);
    let d3 = dot(ab, bp);
    let d4 = dot(ac, bp);
    if d3 >= 0.0 && d4 <= d3 {
        return (b, [0.0, 1.0, 0.0]); // vertex region b
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let t = d1 / (d1 - d3);
        return (at(a, ab, t), [1.0 - t, t, 0.0]); // edge ab
    }
    let cp = sub(p, c);
    let d5 = dot(ab, cp);
    let d6 = dot(ac, cp);
    if d6 >= 0.0 && d5 <= d6 {
        return (c, [0.0, 0.0, 1.0]); // vertex region c
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let t = d2 / (d2 - d6);
        return (at(a, ac, t), [1.0 - t, 0.0, t]); // edge ac
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return (at(b, sub(c, b), t), [0.0, 1.0 - t, t]); // edge bc
    }
    let denom = 1.0 / (va + vb + vc);
    let v = vb * denom;
    let w = vc * denom;
    // Rounding can leave a weight a hair below 0 near an edge: clamp, then renormalise.
    let bary = [va.max(0.0), vb.max(0.0), vc.max(0.0)];
    let s = bary[0] + bary[1] + bary[2];
    (
        [
            a[0] + ab[0] * v + ac[0] * w,
            a[1] + ab[1] * v + ac[1] * w,
            a[2] + ab[2] * v + ac[2] * w,
        ],
        [bary[0] / s, bary[1] / s, bary[2] / s],
    )
}

/// Exact Euclidean distance from p to the closed triangle (a, b, c) (degenerate triangles too).
pub fn point_triangle_distance(p: Point, a: Point, b: Point, c: Point) -> f64 {
    norm(sub(p, closest_point_on_triangle(p, a, b, c)))
}

/// Distance from p to the nearest face of a triangle mesh (brute force; ∞ for no faces).
#[cfg(test)]
pub(crate) fn point_mesh_distance(vertices: &[Point], faces: &[[usize; 3]], p: Point) -> f64 {
    faces
        .iter()
        .map(|t| point_triangle_distance(p, vertices[t[0]], vertices[t[1]], vertices[t[2]]))
        .fold(f64::INFINITY, f64::min)
}

/// Which points a closed cage fails to enclose.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct OutsideReport {
    /// Points with winding number < ½.
    pub count: usize,
    /// Largest distance from such a point to the cage surface (0 if none).
    pub worst_distance: f64,
    /// The point at that distance (the first one on ties), if any.
    pub worst_vertex: Option<usize>,
}

/// Points outside a closed, outward cage (winding number < ½) and how far out the worst one is.
///
/// Inputs:
///   cage    closed, outward triangle cage (as returned by [`super::prepare_cage`])
///   points  #P by 3, e.g. the rest-mesh vertices
/// Output: an [`OutsideReport`]. Winding numbers through a `WindingTree`, distances through a
/// box tree (the same closest-point arithmetic as a scan of every face), in parallel.
pub fn vertices_outside(cage: &TriMesh, points: &[Point]) -> OutsideReport {
    let w = WindingTree::new(&cage.vertices, &cage.faces).winding_numbers(points);
    let outside: Vec<usize> = (0..points.len()).filter(|&i| w[i] < 0.5).collect();
    // (A face index out of range gives NaN winding numbers, so no point outside.)
    let dist: Vec<f64> = if outside.is_empty() {
        Vec::new()
    } else {
        let tree = TriangleTree::new(cage);
        outside
            .par_iter()
            .map(|&i| tree.distance(points[i]))
            .collect()
    };
    let mut report = OutsideReport {
        count: outside.len(),
        ..OutsideReport::default()
    };
    for (&i, &d) in outside.iter().zip(&dist) {
        if report.worst_vertex.is_none() || d > report.worst_distance {
            report.worst_distance = d;
            report.worst_vertex = Some(i);
        }
    }
    report
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A bumpy open height field over [0, 1]² (2k² triangles): many nodes, all with boundary.
    fn bumpy(k: usize) -> (Vec<Point>, Vec<[usize; 3]>) {
        let mut v = Vec::new();
        for i in 0..=k {
            for j in 0..=k {
                let (x, y) = (i as f64 / k as f64, j as f64 / k as f64);
                v.push([x, y, 0.2 * (7.0 * x).sin() * (5.0 * y).cos()]);
            }
        }
        let id = |i: usize, j: usize| i * (k + 1) + j;
        let mut f = Vec::new();
        for i in 0..k {
            for j in 0..k {
                f.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                f.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        (v, f)
    }

    #[test]
    fn boundary_chains_cancel_with_orientation() {
        // A face and its reverse cancel; a repeated face counts twice; a degenerate edge drops.
        let c = reduce(vec![
            (0, 1, 1),
            (1, 2, 1),
            (0, 2, -1),
            (0, 1, -1),
            (1, 2, -1),
        ]);
        assert_eq!(c, vec![(0, 2, -1)]);
        assert_eq!(
            reduce(vec![(3, 4, 1), (3, 4, 1), (1, 2, 1)]),
            vec![(1, 2, 1), (3, 4, 2)]
        );
        assert!(reduce(vec![(3, 4, 1), (3, 4, -1)]).is_empty());
        // A closed tetrahedron has no cap at its root; one triangle's cap is itself (the fan
        // from its first vertex: one triangle), so from afar the leaf face is summed.
        let v = [[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let tet = WindingTree::new(&v, &[[0, 2, 1], [0, 1, 3], [1, 2, 3], [2, 0, 3]]);
        assert!(tet.nodes[0].use_cap && cap_triangles(&tet, 0) == 0);
        assert_eq!(tet.winding_number([5.0, 5.0, 5.0]), 0.0);
        assert!((tet.winding_number([0.1; 3]) - 1.0).abs() < 1e-15);
        // Every node of an open surface has a boundary; the root's is the square's 4k edges
        // less the two at the fan's apex.
        let (v, f) = bumpy(12);
        let t = WindingTree::new(&v, &f);
        assert!(t.nodes.len() > 31);
        assert!(t.nodes[0].use_cap && cap_triangles(&t, 0) == 4 * 12 - 2);
        // Two loops through one vertex (a bow tie of two open fans): cut at the apex.
        let (apex, paths) = cap_paths(&reduce(vec![
            (0, 1, 1),
            (1, 2, 1),
            (0, 2, -1),
            (0, 3, 1),
            (3, 4, 1),
            (0, 4, -1),
            (5, 6, 1),
            (6, 7, 1),
            (5, 7, -1),
        ]));
        assert_eq!(apex, Some(0));
        assert_eq!(paths, vec![vec![1, 2], vec![3, 4], vec![5, 6, 7, 5]]);
    }

    fn cap_triangles(t: &WindingTree, n: usize) -> usize {
        let node = &t.nodes[n];
        t.strips[node.strip_first..node.strip_end]
            .iter()
            .map(|&(s, e)| e - s - 1)
            .sum()
    }

    #[test]
    fn angle_sum_is_the_sum_of_the_solid_angles() {
        let mut s = 0x2545f4914f6cdd1du64;
        let mut rnd = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        // The terms are solid_angle's, bit for bit.
        for _ in 0..1000 {
            let p: [Point; 4] = std::array::from_fn(|_| [rnd(), rnd(), rnd()]);
            let (a, b, c) = (sub(p[0], p[3]), sub(p[1], p[3]), sub(p[2], p[3]));
            let l = [norm(a), norm(b), norm(c)];
            let [det, den, _] = vos_terms(a, b, c, l, dot(a, b), dot(b, c), dot(c, a));
            assert_eq!(2.0 * det.atan2(den), solid_angle(p[0], p[1], p[2], p[3]));
        }
        // Many large angles of both signs, and runs that wind several times around.
        for n in [1, 2, 3, 10, 1000] {
            for bias in [0.0, 0.45, -0.45] {
                let mut sum = AngleSum::new();
                let mut want = 0.0;
                for _ in 0..n {
                    let t = std::f64::consts::PI * (bias + 2.0 * rnd()).clamp(-0.999, 0.999);
                    let r = 10f64.powf(6.0 * rnd());
                    let (det, den) = (r * t.sin(), r * t.cos());
                    sum.add([det, den, r]);
                    want += det.atan2(den);
                }
                let got = sum.winding_number();
                let want = want / (2.0 * std::f64::consts::PI);
                assert!(
                    (got - want).abs() < 1e-12 * n as f64,
                    "{n} {bias}: {got} {want}"
                );
            }
        }
        // "On the triangle" adds nothing; NaN stays NaN.
        let mut sum = AngleSum::new();
        sum.add([0.0, -1.0, 1.0]);
        assert_eq!(sum.winding_number(), 0.0);
        sum.add([f64::NAN, 1.0, 1.0]);
        assert!(sum.winding_number().is_nan());
    }

    #[test]
    fn tree_matches_brute_force_and_is_deterministic() {
        let (v, f) = bumpy(24);
        let mut s = 0x9e3779b97f4a7c15u64;
        let mut rnd = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let pts: Vec<Point> = (0..5000)
            .map(|_| [1.5 * rnd() - 0.25, 1.5 * rnd() - 0.25, rnd() - 0.5])
            .chain(v.iter().copied())
            .collect();
        let tree = WindingTree::new(&v, &f);
        let w = tree.winding_numbers(&pts);
        for (p, &w) in pts.iter().zip(&w) {
            let brute = winding_number(&v, &f, *p);
            assert!((w - brute).abs() < 1e-12, "{p:?}: {w} {brute}");
            assert_eq!(w.to_bits(), tree.winding_number(*p).to_bits());
        }
        // The same bits on one thread as on many, and built again.
        let one = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap()
            .install(|| winding_numbers(&v, &f, &pts));
        assert!(one.iter().zip(&w).all(|(a, b)| a.to_bits() == b.to_bits()));
    }
}
