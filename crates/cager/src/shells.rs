//! Nonlinear shape-space interpolation in edge lengths and dihedral angles.
//!
//! The method of Fröhlich and Botsch ("Example-Driven Deformations Based on Discrete Shells",
//! Computer Graphics Forum 30(8), 2011), after Winkler et al. ("Multi-Scale Geometry
//! Interpolation", Eurographics 2010): a pose is described by its edge lengths l_e and its
//! dihedral angles θ_e; a blend of keys takes l*_e = Σ_k w_k l_e^k and θ*_e = Σ_k w_k θ_e^k
//! (negative weights extrapolate), and the positions are those that best realise them:
//!
//! ```text
//! E(x) = Σ_e (l_e(x) − l*_e)² / l̄_e²  +  β Σ_interior e (θ_e(x) − θ*_e)² l̄_e² / Ā_e
//! ```
//!
//! (l̄_e and Ā_e, a third of the two faces' areas, from the rest pose: each term is scale-free).
//! E is minimised by damped Gauss-Newton, by continuation from the key of largest weight (E = 0
//! there) towards the blend, and the result is placed rigidly where the rotation-aware blend of
//! [`crate::interp::RigidInterpolator`] is (E does not see rigid motions):
//!
//! ```text
//! x ← key k* (largest weight);  S ← ⌈STAGES_PER_UNIT · ‖w − e_k*‖₁⌉
//! for s = 1..S:  targets of w_s = e_k* + (s/S)(w − e_k*)
//!     μ ← 1e-6
//!     repeat (at most MAX_ITERATIONS):
//!         solve (JᵀJ + μ (D + d̄)) δ = −Jᵀ r      D = diag(JᵀJ), d̄ its mean
//!         if E(x + δ) < E(x): x ← x + δ, μ ← μ / 3   else: μ ← 4 μ (retry)
//!         stop when E fell by less than tol · E (STAGE_DECREASE, STOP_DECREASE at s = S),
//!         or |δ|∞ < STOP_STEP · diagonal
//! x ← Kabsch(x onto the rotation-aware blend)
//! ```
//!
//! The sparsity of JᵀJ is fixed by the mesh, so its symbolic Cholesky factor is computed once.

use faer::sparse::linalg::solvers::SymbolicLlt;
use faer::sparse::{Argsort, Pair, SparseColMat, SymbolicSparseColMat};
use faer::Side;
use rayon::prelude::*;
use std::collections::HashMap;

use crate::geom::{closest_rotation, cross, dot, norm, sub};
use crate::interp::{check_weights, RigidInterpolator};
use crate::mesh::bounding_box_diagonal;
use crate::{Error, Point, Result};

/// Gauss-Newton iterations at most (each success or failed try counts).
pub const MAX_ITERATIONS: usize = 60;
/// Stop when one accepted step lowers the energy by less than this fraction of it.
pub const STOP_DECREASE: f64 = 1e-7;
/// Stop when the largest coordinate change is below this fraction of the rest diagonal.
pub const STOP_STEP: f64 = 1e-9;
/// Continuation stages per unit of weight moved (‖w − e_start‖₁): each stage starts from the
/// last one's pose, so no single Gauss-Newton solve has to cross a large change of angles.
pub const STAGES_PER_UNIT: f64 = 4.0;
/// The stopping rule of the intermediate stages (the last uses [`STOP_DECREASE`]).
pub const STAGE_DECREASE: f64 = 1e-4;
/// Weight β of the dihedral-angle term against the edge-length term.
pub const BENDING_WEIGHT: f64 = 1.0;

/// One face along an edge: (the face runs the edge from its lower index, opposite vertex, face).
type Side3 = (bool, usize, usize);

/// An interior edge (i, j) with its two opposite vertices: triangle (i, j, k) and (j, i, l).
#[derive(Clone, Copy, Debug)]
struct Hinge {
    v: [usize; 4],
    /// l̄ / √Ā at rest, times √β.
    scale: f64,
}

/// A blended pose and how the solver got there.
#[derive(Clone, Debug)]
pub struct ShellPose {
    /// #V by 3 positions.
    pub positions: Vec<Point>,
    /// Gauss-Newton iterations run (accepted and rejected steps).
    pub iterations: usize,
    /// E at the start (the rigid blend) and at the end.
    pub energy: [f64; 2],
}

/// Edge-length and dihedral-angle interpolation of key poses of one triangle mesh (a cage or a
/// full mesh), precomputed once: edges, hinges, every key's lengths and angles, the rigid
/// blend that starts each solve, and the symbolic factor of JᵀJ.
pub struct ShellInterpolator {
    n: usize,
    diag: f64,
    /// E edges (i, j), i < j, and 1 / l̄_e.
    edges: Vec<([usize; 2], f64)>,
    hinges: Vec<Hinge>,
    /// K by E lengths, K by H angles (unwrapped around key 0's).
    lengths: Vec<Vec<f64>>,
    angles: Vec<Vec<f64>>,
    /// The rotation-aware blend (placement of each result) and the K key poses it holds.
    rigid: RigidInterpolator,
    /// JᵀJ's lower triangle: the structure, the order of its values, and its symbolic factor.
    symbolic: SymbolicSparseColMat<usize>,
    argsort: Argsort<usize>,
    llt: SymbolicLlt<usize>,
}

impl ShellInterpolator {
    /// Prepares interpolation of `keys` (K poses, #V by 3 each) of the mesh (`rest` #V by 3,
    /// `faces` #F by 3, consistently oriented).
    ///
    /// Errors when there are no keys, a key has another vertex count, a face index is out of
    /// range, or the rest pose has a zero-length edge.
    pub fn new(rest: &[Point], faces: &[[usize; 3]], keys: &[&[Point]]) -> Result<Self> {
        let n = rest.len();
        let rigid = RigidInterpolator::new(rest, faces, keys)?;
        let diag = bounding_box_diagonal(rest);

        // Edges and the faces on each side: (i, j) of face f seen from f, opposite vertex.
        let mut sides: HashMap<[usize; 2], Vec<Side3>> = HashMap::new();
        for (f, t) in faces.iter().enumerate() {
            for c in 0..3 {
                let (i, j, k) = (t[c], t[(c + 1) % 3], t[(c + 2) % 3]);
                sides
                    .entry([i.min(j), i.max(j)])
                    .or_default()
                    .push((i < j, k, f));
            }
        }
        let mut keyed: Vec<([usize; 2], Vec<Side3>)> = sides.into_iter().collect();
        keyed.sort_unstable_by_key(|(e, _)| *e);
        let area = |t: &[usize; 3]| {
            0.5 * norm(cross(
                sub(rest[t[1]], rest[t[0]]),
                sub(rest[t[2]], rest[t[0]]),
            ))
        };
        let mut edges = Vec::with_capacity(keyed.len());
        let mut hinges = Vec::new();
        for (e, s) in &keyed {
            let len = norm(sub(rest[e[1]], rest[e[0]]));
            if len.is_nan() || len <= 0.0 {
                return Err(Error::Invalid(format!(
                    "edge ({}, {}) has zero length in the rest pose",
                    e[0], e[1]
                )));
            }
            edges.push((*e, 1.0 / len));
            // A hinge where exactly two faces meet with opposite orientations.
            if let [a, b] = s.as_slice() {
                if a.0 != b.0 {
                    let (fwd, bwd) = if a.0 { (a, b) } else { (b, a) };
                    let ar = (area(&faces[fwd.2]) + area(&faces[bwd.2])) / 3.0;
                    if ar > 0.0 {
                        hinges.push(Hinge {
                            v: [e[0], e[1], fwd.1, bwd.1],
                            scale: BENDING_WEIGHT.sqrt() * len / ar.sqrt(),
                        });
                    }
                }
            }
        }

        let lengths: Vec<Vec<f64>> = keys
            .iter()
            .map(|p| {
                edges
                    .iter()
                    .map(|(e, _)| norm(sub(p[e[1]], p[e[0]])))
                    .collect()
            })
            .collect();
        let mut angles: Vec<Vec<f64>> = keys
            .iter()
            .map(|p| hinges.iter().map(|h| dihedral(p, h.v).0).collect())
            .collect();
        let base = angles[0].clone();
        for a in angles.iter_mut().skip(1) {
            for (x, &b) in a.iter_mut().zip(&base) {
                *x = b + wrap(*x - b);
            }
        }

        // Lower triangle of JᵀJ: every pair of dofs of a residual's vertices, then the diagonal.
        let mut pairs = Vec::new();
        let mut push_block = |vs: &[usize]| {
            for &a in vs {
                for &b in vs {
                    for da in 0..3 {
                        for db in 0..3 {
                            let (r, c) = (3 * a + da, 3 * b + db);
                            if r >= c {
                                pairs.push(Pair::new(r, c));
                            }
                        }
                    }
                }
            }
        };
        for (e, _) in &edges {
            push_block(e);
        }
        for h in &hinges {
            push_block(&h.v);
        }
        pairs.extend((0..3 * n).map(|i| Pair::new(i, i)));
        let (symbolic, argsort) = SymbolicSparseColMat::try_new_from_indices(3 * n, 3 * n, &pairs)
            .map_err(|e| Error::Numerical(format!("cannot build JᵀJ's structure: {e:?}")))?;
        let llt = SymbolicLlt::try_new(symbolic.as_ref(), Side::Lower)
            .map_err(|e| Error::Numerical(format!("cannot analyse JᵀJ: {e:?}")))?;
        Ok(ShellInterpolator {
            n,
            diag,
            edges,
            hinges,
            lengths,
            angles,
            rigid,
            symbolic,
            argsort,
            llt,
        })
    }

    /// Number of key poses K.
    pub fn key_count(&self) -> usize {
        self.lengths.len()
    }

    /// Interior edges where a dihedral angle is kept.
    pub fn hinge_count(&self) -> usize {
        self.hinges.len()
    }

    /// The pose for `weights` (one per key, summing to 1; negative extrapolates).
    pub fn pose(&self, weights: &[f64]) -> Result<ShellPose> {
        check_weights(weights, self.key_count())?;
        let blend = |w: &[f64], per_key: &[Vec<f64>]| -> Vec<f64> {
            (0..per_key[0].len())
                .map(|i| per_key.iter().zip(w).map(|(v, wk)| wk * v[i]).sum())
                .collect()
        };
        // Continuation from the key of largest weight to the blend, in stages.
        let start = (0..weights.len())
            .max_by(|&a, &b| weights[a].total_cmp(&weights[b]).then(b.cmp(&a)))
            .unwrap_or(0);
        let distance: f64 = weights
            .iter()
            .enumerate()
            .map(|(k, w)| (w - f64::from(u8::from(k == start))).abs())
            .sum();
        let stages = ((STAGES_PER_UNIT * distance).ceil() as usize).max(1);
        let mut x = self.rigid.key(start).to_vec();
        let mut iterations = 0;
        let mut energy = [0.0; 2];
        for stage in 1..=stages {
            let s = stage as f64 / stages as f64;
            let w: Vec<f64> = weights
                .iter()
                .enumerate()
                .map(|(k, wk)| s * wk + (1.0 - s) * f64::from(u8::from(k == start)))
                .collect();
            let (l_star, t_star) = (blend(&w, &self.lengths), blend(&w, &self.angles));
            let last = stage == stages;
            let tol = if last { STOP_DECREASE } else { STAGE_DECREASE };
            let (next, its, e) = self.gauss_newton(x, &l_star, &t_star, tol)?;
            x = next;
            iterations += its;
            if last {
                energy = e;
            }
        }
        // E does not see rigid motions: place the result as the rotation-aware blend is placed.
        let placed = align(&x, &self.rigid.pose(weights)?);
        Ok(ShellPose {
            positions: placed,
            iterations,
            energy,
        })
    }

    /// Damped Gauss-Newton from `x` for the targets; stops when an accepted step lowers E by
    /// less than `tol` · E (or moves nothing, or E is zero). Returns (x, iterations, [E start,
    /// E end]).
    fn gauss_newton(
        &self,
        mut x: Vec<Point>,
        l_star: &[f64],
        t_star: &[f64],
        tol: f64,
    ) -> Result<(Vec<Point>, usize, [f64; 2])> {
        let mut e = self.energy(&x, l_star, t_star);
        let e0 = e;
        let mut mu_rel = 1e-6;
        let mut iterations = 0;
        while iterations < MAX_ITERATIONS && e > 0.0 {
            iterations += 1;
            let (mut vals, grad, diag) = self.normal_equations(&x, l_star, t_star);
            // Levenberg damping on the diagonal entries (the last 3n values), scaled by each
            // dof's own curvature plus the mean (which also fixes the rigid motions).
            let mean = (diag.iter().sum::<f64>() / diag.len().max(1) as f64).max(f64::MIN_POSITIVE);
            let d0 = vals.len() - 3 * self.n;
            for (v, d) in vals[d0..].iter_mut().zip(&diag) {
                *v = mu_rel * (d + mean) + 1e-12 * mean;
            }
            let step = self.solve(&vals, &grad)?;
            let trial: Vec<Point> = x
                .iter()
                .enumerate()
                .map(|(i, p)| {
                    [
                        p[0] + step[3 * i],
                        p[1] + step[3 * i + 1],
                        p[2] + step[3 * i + 2],
                    ]
                })
                .collect();
            let et = self.energy(&trial, l_star, t_star);
            if et.is_finite() && et < e {
                let big = step.iter().fold(0.0f64, |a, s| a.max(s.abs()));
                let decrease = e - et;
                x = trial;
                e = et;
                mu_rel = (mu_rel / 3.0).max(1e-12);
                if decrease < tol * e || big < STOP_STEP * self.diag {
                    break;
                }
            } else {
                mu_rel *= 4.0;
                if mu_rel > 1e8 {
                    break;
                }
            }
        }
        Ok((x, iterations, [e0, e]))
    }

    /// E(x) for the targets (terms in parallel, summed in order: the same bits on any thread
    /// count).
    fn energy(&self, x: &[Point], l_star: &[f64], t_star: &[f64]) -> f64 {
        let stretch: Vec<f64> = self
            .edges
            .par_iter()
            .zip(l_star)
            .map(|((e, s), l)| (s * (norm(sub(x[e[1]], x[e[0]])) - l)).powi(2))
            .collect();
        let bend: Vec<f64> = self
            .hinges
            .par_iter()
            .zip(t_star)
            .map(|(h, t)| (h.scale * chord(dihedral(x, h.v).0 - t)).powi(2))
            .collect();
        stretch.iter().chain(&bend).sum()
    }

    /// JᵀJ's values in the structure's order (the last 3n, the damping slots, zero), the
    /// right-hand side −Jᵀ r, and JᵀJ's diagonal (3n).
    fn normal_equations(
        &self,
        x: &[Point],
        l_star: &[f64],
        t_star: &[f64],
    ) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        // Every residual as (value, its vertices' gradients).
        let edge_rows: Vec<(f64, [usize; 2], [Point; 2])> = self
            .edges
            .par_iter()
            .zip(l_star)
            .map(|((e, s), l)| {
                let d = sub(x[e[1]], x[e[0]]);
                let len = norm(d);
                let g = if len > 0.0 {
                    d.map(|c| s * c / len)
                } else {
                    [0.0; 3]
                };
                (s * (len - l), *e, [g.map(|c| -c), g])
            })
            .collect();
        let hinge_rows: Vec<(f64, [usize; 4], [Point; 4])> = self
            .hinges
            .par_iter()
            .zip(t_star)
            .map(|(h, t)| {
                let (theta, g) = dihedral(x, h.v);
                let d = theta - t;
                let slope = h.scale * (0.5 * d).cos();
                (h.scale * chord(d), h.v, g.map(|gv| gv.map(|c| slope * c)))
            })
            .collect();
        let mut vals = Vec::new();
        let mut grad = vec![0.0; 3 * self.n];
        let mut diag = vec![0.0; 3 * self.n];
        let mut add = |r: f64, vs: &[usize], gs: &[Point]| {
            for (a, ga) in vs.iter().zip(gs) {
                for (b, gb) in vs.iter().zip(gs) {
                    for (da, x) in ga.iter().enumerate() {
                        for (db, y) in gb.iter().enumerate() {
                            if 3 * a + da >= 3 * b + db {
                                vals.push(x * y);
                            }
                        }
                    }
                }
                for da in 0..3 {
                    grad[3 * a + da] -= r * ga[da];
                    diag[3 * a + da] += ga[da] * ga[da];
                }
            }
        };
        for (r, vs, gs) in &edge_rows {
            add(*r, vs, gs);
        }
        for (r, vs, gs) in &hinge_rows {
            add(*r, vs, gs);
        }
        vals.extend(std::iter::repeat_n(0.0, 3 * self.n));
        (vals, grad, diag)
    }

    /// δ from (JᵀJ + damping) δ = −Jᵀ r.
    fn solve(&self, vals: &[f64], rhs: &[f64]) -> Result<Vec<f64>> {
        let a = SparseColMat::new_from_argsort(self.symbolic.clone(), &self.argsort, vals)
            .map_err(|e| Error::Numerical(format!("cannot assemble JᵀJ: {e:?}")))?;
        crate::linalg::sparse_solve(self.llt.clone(), a.as_ref(), rhs, "JᵀJ")
    }
}

/// `x` moved rigidly onto `target` (same #V): Kabsch's rotation and the centroids' translation.
fn align(x: &[Point], target: &[Point]) -> Vec<Point> {
    let centroid = |p: &[Point]| -> Point {
        let mut c = [0.0; 3];
        for q in p {
            (0..3).for_each(|i| c[i] += q[i]);
        }
        c.map(|v| v / p.len().max(1) as f64)
    };
    let (cx, cy) = (centroid(x), centroid(target));
    let mut m = [[0.0; 3]; 3];
    for (p, q) in x.iter().zip(target) {
        let (a, b) = (sub(*p, cx), sub(*q, cy));
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] += b[i] * a[j];
            }
        }
    }
    let r = closest_rotation(m);
    x.iter()
        .map(|p| {
            let a = sub(*p, cx);
            std::array::from_fn(|i| cy[i] + r[i][0] * a[0] + r[i][1] * a[1] + r[i][2] * a[2])
        })
        .collect()
}

/// 2 sin(d / 2): the angle difference d for small d, smooth and 2π-periodic, so a hinge that
/// folds over (d near ±π) neither jumps nor dominates the energy.
fn chord(d: f64) -> f64 {
    2.0 * (0.5 * d).sin()
}

/// An angle in (−π, π].
fn wrap(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let r = a - t * (a / t).round();
    if r <= -std::f64::consts::PI {
        r + t
    } else {
        r
    }
}

/// Signed dihedral angle of hinge [i, j, k, l] (triangles (i, j, k) and (j, i, l)), 0 when flat,
/// and its gradient with respect to x_i, x_j, x_k, x_l (zero where a triangle is degenerate).
fn dihedral(x: &[Point], v: [usize; 4]) -> (f64, [Point; 4]) {
    let [xi, xj, xk, xl] = v.map(|i| x[i]);
    let e = sub(xj, xi);
    let n1 = cross(e, sub(xk, xi));
    let n2 = cross(sub(xi, xj), sub(xl, xj));
    let le = norm(e);
    let (a1, a2) = (dot(n1, n1), dot(n2, n2));
    if le == 0.0 || a1 == 0.0 || a2 == 0.0 {
        return (0.0, [[0.0; 3]; 4]);
    }
    let theta = dot(cross(n1, n2), e).atan2(le * dot(n1, n2));
    let gk = n1.map(|c| -le * c / a1);
    let gl = n2.map(|c| -le * c / a2);
    let tk = dot(sub(xk, xi), e) / (le * le);
    let tl = dot(sub(xl, xi), e) / (le * le);
    let gi: Point = std::array::from_fn(|c| -(1.0 - tk) * gk[c] - (1.0 - tl) * gl[c]);
    let gj: Point = std::array::from_fn(|c| -tk * gk[c] - tl * gl[c]);
    (theta, [gi, gj, gk, gl])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dihedral_gradient_matches_finite_differences() {
        let x: Vec<Point> = vec![
            [0.1, -0.2, 0.05],
            [1.2, 0.1, -0.1],
            [0.4, 1.0, 0.3],
            [0.7, -0.9, 0.6],
        ];
        let v = [0, 1, 2, 3];
        let (theta, g) = dihedral(&x, v);
        assert!(theta.abs() > 0.1, "{theta}");
        let h = 1e-6;
        for (a, ga) in g.iter().enumerate() {
            for c in 0..3 {
                let mut xp = x.clone();
                let mut xm = x.clone();
                xp[a][c] += h;
                xm[a][c] -= h;
                let fd = (dihedral(&xp, v).0 - dihedral(&xm, v).0) / (2.0 * h);
                assert!(
                    (fd - ga[c]).abs() < 1e-6,
                    "vertex {a} axis {c}: {fd} vs {}",
                    ga[c]
                );
            }
        }
        // Flat: zero angle; folding both wings to the same side gives the same sign.
        let flat: Vec<Point> = vec![[0.0; 3], [1.0, 0.0, 0.0], [0.5, 1.0, 0.0], [0.5, -1.0, 0.0]];
        assert_eq!(dihedral(&flat, v).0, 0.0);
    }

    #[test]
    fn wrap_stays_in_the_half_open_interval() {
        use std::f64::consts::PI;
        for a in [-7.0, -PI, -1.0, 0.0, 1.0, PI, 4.0, 10.0] {
            let w = wrap(a);
            assert!(w > -PI && w <= PI, "{a} -> {w}");
            let turns = (a - w) / std::f64::consts::TAU;
            assert!((turns - turns.round()).abs() < 1e-12);
        }
    }
}
