//! Generalized winding numbers, exact point–triangle distances, and the "is the mesh inside the
//! cage" check.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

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
/// the sum of the signed solid angles of its faces over 4π.
///
/// Inputs:
///   mesh_vertices  #V by 3
///   mesh_faces     #F by 3, counter-clockwise seen from outside
///   x              query point
/// Output: ≈1 inside a closed outward surface, ≈0 outside, ½ on it; fractional for open meshes.
pub fn winding_number(mesh_vertices: &[Point], mesh_faces: &[[usize; 3]], x: Point) -> f64 {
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

/// [`winding_number`] of every point, in parallel (each point summed serially: deterministic).
///
/// Inputs:
///   mesh_vertices  #V by 3
///   mesh_faces     #F by 3
///   points         #P by 3 query points
/// Output: #P winding numbers
pub fn winding_numbers(
    mesh_vertices: &[Point],
    mesh_faces: &[[usize; 3]],
    points: &[Point],
) -> Vec<f64> {
    points
        .par_iter()
        .with_min_len(16)
        .map(|&x| winding_number(mesh_vertices, mesh_faces, x))
        .collect()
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
/// Output: an [`OutsideReport`]. Brute force over faces, in parallel.
pub fn vertices_outside(cage: &TriMesh, points: &[Point]) -> OutsideReport {
    let w = winding_numbers(&cage.vertices, &cage.faces, points);
    let outside: Vec<usize> = (0..points.len()).filter(|&i| w[i] < 0.5).collect();
    let dist: Vec<f64> = outside
        .par_iter()
        .map(|&i| point_mesh_distance(&cage.vertices, &cage.faces, points[i]))
        .collect();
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
