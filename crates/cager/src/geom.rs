//! Small geometry on plain arrays, in one place: points and vectors as [`Point`] (`[f64; 3]`),
//! 3 × 3 matrices ([`Mat3`], row-major), unit quaternions ([`Quat`]), axis-aligned boxes
//! ([`Aabb`]) and the two rotations of a matrix ([`closest_rotation`], [`polar`]).
//!
//! Each function keeps one fixed order of floating-point operations, so that every caller gets
//! the same bits.

// 3 × 3 index loops read as the formulas they compute.
#![allow(clippy::needless_range_loop)]

use crate::mesh::Point;
use faer::Mat;

/// a + b.
#[inline]
pub fn add(a: Point, b: Point) -> Point {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// a − b.
#[inline]
pub fn sub(a: Point, b: Point) -> Point {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// a · s.
#[inline]
pub fn scale(a: Point, s: f64) -> Point {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// a · b, summed x, y, z in that order.
#[inline]
pub fn dot(a: Point, b: Point) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// a × b.
#[inline]
pub fn cross(a: Point, b: Point) -> Point {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// |a|.
#[inline]
pub fn norm(a: Point) -> f64 {
    dot(a, a).sqrt()
}

/// a / |a| (each coordinate divided by the length), `None` for a zero or non-finite length.
pub fn normalize(a: Point) -> Option<Point> {
    let n = norm(a);
    (n > 0.0 && n.is_finite()).then(|| [a[0] / n, a[1] / n, a[2] / n])
}

/// A 3 × 3 matrix, row-major.
pub type Mat3 = [[f64; 3]; 3];

/// The 3 × 3 identity.
pub const IDENTITY: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// A x.
pub fn mat_vec(a: &Mat3, x: Point) -> Point {
    [dot(a[0], x), dot(a[1], x), dot(a[2], x)]
}

/// A B.
pub fn mat_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut c = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

/// Aᵀ.
pub fn transpose(a: &Mat3) -> Mat3 {
    let mut t = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            t[i][j] = a[j][i];
        }
    }
    t
}

/// det A (cofactors along the first row).
pub fn det(a: &Mat3) -> f64 {
    a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
        - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
}

/// Frobenius norm ‖A‖_F.
pub fn frob(a: &Mat3) -> f64 {
    a.iter().flatten().map(|x| x * x).sum::<f64>().sqrt()
}

/// A⁻¹ by cofactors, `None` when |det A| ≤ 1e-14 ‖A‖_F³ (numerically singular) or NaN.
pub fn inverse(a: &Mat3) -> Option<Mat3> {
    let d = det(a);
    let scale = frob(a);
    if d.is_nan() || d.abs() <= 1e-14 * scale * scale * scale {
        return None;
    }
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let (i1, i2) = ((j + 1) % 3, (j + 2) % 3);
            let (j1, j2) = ((i + 1) % 3, (i + 2) % 3);
            r[i][j] = (a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1]) / d;
        }
    }
    Some(r)
}

/// Eigen-decomposition of a symmetric 3 × 3 matrix by cyclic Jacobi rotations.
///
/// Returns (eigenvalues, eigenvectors as columns of V), eigenvalues in decreasing order.
pub fn symmetric_eigen3(a: Mat3) -> ([f64; 3], Mat3) {
    let mut a = a;
    let mut v: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _sweep in 0..32 {
        let off = a[0][1].abs() + a[0][2].abs() + a[1][2].abs();
        let scale = a[0][0].abs() + a[1][1].abs() + a[2][2].abs();
        if off <= 1e-300 || off <= 1e-17 * scale {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            // A ← Jᵀ A J, V ← V J with J the rotation in the (p, q) plane.
            for row in a.iter_mut() {
                let (akp, akq) = (row[p], row[q]);
                row[p] = c * akp - s * akq;
                row[q] = s * akp + c * akq;
            }
            let (rp, rq) = (a[p], a[q]);
            for k in 0..3 {
                a[p][k] = c * rp[k] - s * rq[k];
                a[q][k] = s * rp[k] + c * rq[k];
            }
            for row in v.iter_mut() {
                let (vkp, vkq) = (row[p], row[q]);
                row[p] = c * vkp - s * vkq;
                row[q] = s * vkp + c * vkq;
            }
        }
    }
    let mut idx = [0usize, 1, 2];
    idx.sort_by(|&i, &j| a[j][j].total_cmp(&a[i][i]));
    let vals = [a[idx[0]][idx[0]], a[idx[1]][idx[1]], a[idx[2]][idx[2]]];
    let mut vs: Mat3 = [[0.0; 3]; 3];
    for (c, &i) in idx.iter().enumerate() {
        for r in 0..3 {
            vs[r][c] = v[r][i];
        }
    }
    (vals, vs)
}

/// The rotation R minimising ‖R − S‖_F (the rotation part of S = R P; a reflection in S is
/// resolved on its weakest direction, as in Kabsch's method).
///
/// Typical S = Σ_j e_j e0_jᵀ (deformed edges times rest edges): R maps rest to deformed.
/// Returns the identity for a (numerically) zero S.
pub fn closest_rotation(s: Mat3) -> Mat3 {
    let mut sts: Mat3 = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            sts[i][j] = (0..3).map(|k| s[k][i] * s[k][j]).sum();
        }
    }
    let (_, v) = symmetric_eigen3(sts);
    let col = |c: usize| [v[0][c], v[1][c], v[2][c]];
    let (v1, v2) = (col(0), col(1));
    let v3 = cross(v1, v2);
    let Some(u1) = normalize(mat_vec(&s, v1)) else {
        return IDENTITY;
    };
    let s2 = mat_vec(&s, v2);
    let d = dot(s2, u1);
    let u2 = normalize([s2[0] - d * u1[0], s2[1] - d * u1[1], s2[2] - d * u1[2]])
        .or_else(|| {
            // S has rank one: any unit vector orthogonal to u1 will do.
            let t = if u1[0].abs() < 0.9 {
                [1.0, 0.0, 0.0]
            } else {
                [0.0, 1.0, 0.0]
            };
            normalize(cross(u1, t))
        })
        .unwrap_or([0.0, 1.0, 0.0]);
    let u3 = cross(u1, u2);
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = u1[i] * v1[j] + u2[i] * v2[j] + u3[i] * v3[j];
        }
    }
    r
}

/// Polar decomposition A = R S (R a rotation, S symmetric), by scaled Newton iteration
/// (Higham), which converges quadratically for det A > 0. A singular or inverted A falls back
/// to the SVD, with the sign fixed so that det R = +1. Unlike [`closest_rotation`] it also gives
/// the stretch S; the two rotations agree to rounding for det A > 0.
pub fn polar(a: Mat3) -> (Mat3, Mat3) {
    let mut x = a;
    let mut ok = det(&a) > 0.0;
    if ok {
        ok = false;
        for _ in 0..40 {
            let Some(xi) = inverse(&x) else { break };
            let xit = transpose(&xi);
            let g = (frob(&xi) / frob(&x)).sqrt();
            let mut next = [[0.0; 3]; 3];
            let mut diff = 0.0;
            for i in 0..3 {
                for j in 0..3 {
                    next[i][j] = 0.5 * (g * x[i][j] + xit[i][j] / g);
                    diff += (next[i][j] - x[i][j]).powi(2);
                }
            }
            x = next;
            if diff.sqrt() <= 1e-14 * 3f64.sqrt() {
                ok = true;
                break;
            }
        }
    }
    if !ok {
        x = rotation_by_svd(&a);
    }
    let s = mat_mul(&transpose(&x), &a);
    let mut sym = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            sym[i][j] = 0.5 * (s[i][j] + s[j][i]);
        }
    }
    (x, sym)
}

fn rotation_by_svd(a: &Mat3) -> Mat3 {
    let m = Mat::<f64>::from_fn(3, 3, |i, j| a[i][j]);
    let Ok(svd) = m.svd() else { return IDENTITY };
    let (u, v) = (svd.U(), svd.V());
    let mut u = Mat::<f64>::from_fn(3, 3, |i, j| u[(i, j)]);
    let r0 = &u * v.transpose();
    let d = det(&[
        [r0[(0, 0)], r0[(0, 1)], r0[(0, 2)]],
        [r0[(1, 0)], r0[(1, 1)], r0[(1, 2)]],
        [r0[(2, 0)], r0[(2, 1)], r0[(2, 2)]],
    ]);
    if d < 0.0 {
        for i in 0..3 {
            u[(i, 2)] = -u[(i, 2)];
        }
    }
    let r = &u * v.transpose();
    let mut out = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = r[(i, j)];
        }
    }
    out
}

/// A quaternion (w, x, y, z); the rotations are the unit ones.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quat(pub [f64; 4]);

impl Quat {
    /// The identity rotation.
    pub const IDENTITY: Quat = Quat([1.0, 0.0, 0.0, 0.0]);

    /// The unit quaternion of a rotation matrix (Shepperd: the largest of the four squared
    /// components is taken first, for stability).
    pub fn from_matrix(r: &Mat3) -> Quat {
        let tr = r[0][0] + r[1][1] + r[2][2];
        let q = if tr > r[0][0].max(r[1][1]).max(r[2][2]) {
            let s = (1.0 + tr).sqrt() * 2.0;
            [
                0.25 * s,
                (r[2][1] - r[1][2]) / s,
                (r[0][2] - r[2][0]) / s,
                (r[1][0] - r[0][1]) / s,
            ]
        } else if r[0][0] >= r[1][1] && r[0][0] >= r[2][2] {
            let s = (1.0 + r[0][0] - r[1][1] - r[2][2]).sqrt() * 2.0;
            [
                (r[2][1] - r[1][2]) / s,
                0.25 * s,
                (r[0][1] + r[1][0]) / s,
                (r[0][2] + r[2][0]) / s,
            ]
        } else if r[1][1] >= r[2][2] {
            let s = (1.0 + r[1][1] - r[0][0] - r[2][2]).sqrt() * 2.0;
            [
                (r[0][2] - r[2][0]) / s,
                (r[0][1] + r[1][0]) / s,
                0.25 * s,
                (r[1][2] + r[2][1]) / s,
            ]
        } else {
            let s = (1.0 + r[2][2] - r[0][0] - r[1][1]).sqrt() * 2.0;
            [
                (r[1][0] - r[0][1]) / s,
                (r[0][2] + r[2][0]) / s,
                (r[1][2] + r[2][1]) / s,
                0.25 * s,
            ]
        };
        let l = q.iter().map(|c| c * c).sum::<f64>().sqrt();
        Quat([q[0] / l, q[1] / l, q[2] / l, q[3] / l])
    }

    /// The rotation matrix of this quaternion, which must be a unit one.
    pub fn to_matrix(self) -> Mat3 {
        let [w, x, y, z] = self.0;
        [
            [
                1.0 - 2.0 * (y * y + z * z),
                2.0 * (x * y - w * z),
                2.0 * (x * z + w * y),
            ],
            [
                2.0 * (x * y + w * z),
                1.0 - 2.0 * (x * x + z * z),
                2.0 * (y * z - w * x),
            ],
            [
                2.0 * (x * z - w * y),
                2.0 * (y * z + w * x),
                1.0 - 2.0 * (x * x + y * y),
            ],
        ]
    }

    /// The conjugate (the inverse rotation of a unit quaternion).
    pub fn conj(self) -> Quat {
        let q = self.0;
        Quat([q[0], -q[1], -q[2], -q[3]])
    }

    /// Log of a unit quaternion on the short arc (w ≥ 0): axis × half angle.
    pub fn log(self) -> Point {
        let q = self.0;
        let q = if q[0] < 0.0 {
            [-q[0], -q[1], -q[2], -q[3]]
        } else {
            q
        };
        let v = [q[1], q[2], q[3]];
        let s = norm(v);
        if s < 1e-300 {
            return [0.0; 3];
        }
        let half = s.atan2(q[0]);
        [v[0] * half / s, v[1] * half / s, v[2] * half / s]
    }

    /// The unit quaternion whose [`Quat::log`] is `l` (axis × half angle).
    pub fn exp(l: Point) -> Quat {
        let half = norm(l);
        if half < 1e-300 {
            return Quat::IDENTITY;
        }
        let k = half.sin() / half;
        Quat([half.cos(), l[0] * k, l[1] * k, l[2] * k])
    }
}

/// The product a · b (b's rotation first).
impl std::ops::Mul for Quat {
    type Output = Quat;
    fn mul(self, b: Quat) -> Quat {
        let (a, b) = (self.0, b.0);
        Quat([
            a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
            a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
        ])
    }
}

/// An axis-aligned bounding box, `min` ≤ `max` on each axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub min: Point,
    pub max: Point,
}

impl Aabb {
    /// The box of `points`, `None` for no points.
    pub fn of(points: impl IntoIterator<Item = Point>) -> Option<Aabb> {
        let mut points = points.into_iter();
        let first = points.next()?;
        Some(points.fold(
            Aabb {
                min: first,
                max: first,
            },
            |mut b, p| {
                for k in 0..3 {
                    b.min[k] = b.min[k].min(p[k]);
                    b.max[k] = b.max[k].max(p[k]);
                }
                b
            },
        ))
    }

    /// Length of the diagonal, |max − min|.
    pub fn diagonal(&self) -> f64 {
        norm(sub(self.max, self.min))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rot(axis: [f64; 3], angle: f64) -> Mat3 {
        let a = normalize(axis).unwrap();
        let (s, c) = angle.sin_cos();
        let t = 1.0 - c;
        [
            [
                c + a[0] * a[0] * t,
                a[0] * a[1] * t - a[2] * s,
                a[0] * a[2] * t + a[1] * s,
            ],
            [
                a[1] * a[0] * t + a[2] * s,
                c + a[1] * a[1] * t,
                a[1] * a[2] * t - a[0] * s,
            ],
            [
                a[2] * a[0] * t - a[1] * s,
                a[2] * a[1] * t + a[0] * s,
                c + a[2] * a[2] * t,
            ],
        ]
    }

    fn dist(a: &Mat3, b: &Mat3) -> f64 {
        (0..3)
            .flat_map(|i| (0..3).map(move |j| (i, j)))
            .map(|(i, j)| (a[i][j] - b[i][j]).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn recovers_the_rotation_of_a_stretched_rotation() {
        for (k, angle) in [0.0, 0.3, 1.7, 3.1].into_iter().enumerate() {
            let r = rot([1.0, 2.0 - k as f64, 0.5], angle);
            // S = R P with P symmetric positive definite.
            let p = [[2.0, 0.3, 0.1], [0.3, 1.0, -0.2], [0.1, -0.2, 0.5]];
            let got = closest_rotation(mat_mul(&r, &p));
            assert!(dist(&got, &r) < 1e-12, "angle {angle}: {got:?} vs {r:?}");
        }
    }

    #[test]
    fn a_reflection_becomes_a_proper_rotation() {
        let s = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -0.1]];
        let r = closest_rotation(s);
        let det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1])
            - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
            + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
        assert!((det - 1.0).abs() < 1e-12);
        assert!(dist(&r, &[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]) < 1e-12);
    }

    #[test]
    fn rank_deficient_input_still_gives_a_rotation() {
        // Planar edges only (rank 2): the rotation about z by 0.4 is still determined.
        let r = rot([0.0, 0.0, 1.0], 0.4);
        let e0 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-1.0, -1.0, 0.0]];
        let mut s = [[0.0; 3]; 3];
        for e in e0 {
            let d = mat_vec(&r, e);
            for i in 0..3 {
                for j in 0..3 {
                    s[i][j] += d[i] * e[j];
                }
            }
        }
        assert!(dist(&closest_rotation(s), &r) < 1e-12);
        assert_eq!(closest_rotation([[0.0; 3]; 3])[1][1], 1.0);
    }
}
