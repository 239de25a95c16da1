//! Small 3 × 3 rotation tools: the closest rotation to a matrix (Kabsch / polar factor).

/// A 3 × 3 matrix, row-major.
pub type Mat3 = [[f64; 3]; 3];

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

fn mul_vec(m: &Mat3, x: [f64; 3]) -> [f64; 3] {
    [
        m[0][0] * x[0] + m[0][1] * x[1] + m[0][2] * x[2],
        m[1][0] * x[0] + m[1][1] * x[1] + m[1][2] * x[2],
        m[2][0] * x[0] + m[2][1] * x[1] + m[2][2] * x[2],
    ]
}

fn normalize(x: [f64; 3]) -> Option<[f64; 3]> {
    let n = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
    (n > 0.0 && n.is_finite()).then(|| [x[0] / n, x[1] / n, x[2] / n])
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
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
    let identity = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let Some(u1) = normalize(mul_vec(&s, v1)) else {
        return identity;
    };
    let s2 = mul_vec(&s, v2);
    let d = s2[0] * u1[0] + s2[1] * u1[1] + s2[2] * u1[2];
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

/// The rotation matrix of a unit quaternion `q` = (w, x, y, z).
pub fn matrix_from_quat(q: [f64; 4]) -> Mat3 {
    let [w, x, y, z] = q;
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

    fn mul(a: &Mat3, b: &Mat3) -> Mat3 {
        let mut r = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                r[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
            }
        }
        r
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
            let got = closest_rotation(mul(&r, &p));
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
            let d = mul_vec(&r, e);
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
