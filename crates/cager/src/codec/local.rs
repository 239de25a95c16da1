//! Per-vertex orthonormal frames that move with the cage-driven mesh, so that a residual that
//! rides on a limb (a wrinkle, a muscle bulge) is the same vector in every frame and a low-rank
//! basis captures it with few components.
//!
//! The frame of vertex i is (t, b, n): n the area-weighted vertex normal of the base mesh Φ·C,
//! t the direction to a fixed neighbour projected onto the tangent plane, b = n × t. Encoder and
//! decoder compute it with the same code from the same base positions, so both agree exactly.

use crate::geom::{cross, dot, scale, sub, IDENTITY};
use crate::Point;

/// No neighbour: the vertex is in no triangle.
const NONE: u32 = u32::MAX;

/// For each of the `n` vertices, one fixed neighbour (the next corner of the first triangle that
/// uses it), or none.
pub(crate) fn tangent_neighbours(n: usize, faces: &[[usize; 3]]) -> Vec<u32> {
    let mut nb = vec![NONE; n];
    for f in faces {
        for c in 0..3 {
            let (v, w) = (f[c], f[(c + 1) % 3]);
            if nb[v] == NONE && v != w {
                nb[v] = w as u32;
            }
        }
    }
    nb
}

/// The frames of every vertex of the mesh `pos` (n points) with triangles `faces`; rows are
/// (t, b, n). A vertex without a usable normal or tangent gets the world axes.
pub(crate) fn frames(pos: &[Point], faces: &[[usize; 3]], nb: &[u32]) -> Vec<[Point; 3]> {
    let mut normal = vec![[0.0; 3]; pos.len()];
    for f in faces {
        let c = cross(sub(pos[f[1]], pos[f[0]]), sub(pos[f[2]], pos[f[0]]));
        for &v in f {
            for k in 0..3 {
                normal[v][k] += c[k];
            }
        }
    }
    pos.iter()
        .enumerate()
        .map(|(i, p)| {
            let len = dot(normal[i], normal[i]).sqrt();
            if nb[i] == NONE || len.is_nan() || len <= f64::MIN_POSITIVE {
                return IDENTITY;
            }
            let n = scale(normal[i], 1.0 / len);
            let e = sub(pos[nb[i] as usize], *p);
            let t = sub(e, scale(n, dot(e, n)));
            let tl = dot(t, t).sqrt();
            if tl.is_nan() || tl <= 1e-12 * dot(e, e).sqrt() || tl <= f64::MIN_POSITIVE {
                return IDENTITY;
            }
            let t = scale(t, 1.0 / tl);
            [t, cross(n, t), n]
        })
        .collect()
}

/// World vector `d` in the frame `r` (rows t, b, n).
pub(crate) fn to_local(r: &[Point; 3], d: &Point) -> Point {
    [dot(r[0], *d), dot(r[1], *d), dot(r[2], *d)]
}

/// Local vector `l` back to world coordinates.
pub(crate) fn to_world(r: &[Point; 3], l: &Point) -> Point {
    std::array::from_fn(|k| r[0][k] * l[0] + r[1][k] * l[1] + r[2][k] * l[2])
}
