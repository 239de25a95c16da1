//! 3D mean value coordinates (Ju, Schaefer, Warren, "Mean value coordinates for closed triangular
//! meshes", SIGGRAPH 2005), in the mean-vector form, robust up to the cage surface.
//!
//! For a point x, write `a_j = CV_j − x`. Each cage face (i, j, k) projects onto the unit sphere
//! around x as a spherical triangle; its mean vector `m = ∫ σ dσ` equals `½ Σ_e θ_e n_e` over its
//! three directed edges, θ_e the angle the edge subtends at x and `n_e` the unit normal of
//! `c_e = a_start × a_end`. Writing `m = μ_i a_i + μ_j a_j + μ_k a_k` gives the face's weights
//! `μ_i = (c_jk · m) / det(a_i, a_j, a_k)`, and Φ is the sum of the weights over faces, normalised.
//! (The factor ½ is dropped: normalisation removes it.)
//!
//! Why this form, and not the arcsin/sin formula of the paper's pseudocode:
//! * angles come from `atan2(|c_e|, a_start · a_end)`, accurate to an ulp for every angle
//!   (arcsin loses half the digits near π, which is where the points near an edge live);
//! * `c_e` is computed once per cage edge and point, as `a_s × (CV_end − CV_start)` with `a_s` the
//!   nearer end (the cage edge vector is exact input, so this is accurate near both ends), and
//!   reused with opposite signs by the two faces of the edge. Hence Σ_faces m_f = 0 holds exactly
//!   up to rounding, which is what partition of unity and linear precision rest on, whatever the
//!   rounding of each angle;
//! * `det(a_i, a_j, a_k) = a_s · N_f` with `N_f` the face normal (cage data) and `a_s` the nearest
//!   vertex of the face; near the face its relative error is shared by the face's three weights;
//! * the f64 formula has two unstable regimes, both handled by recomputing the faces concerned
//!   in double-double arithmetic from exact differences (`dd.rs`): a face that x sees nearly
//!   edge-on (|det| < 1e-4 |a_s| |N_f|; its weights are a cancellation of O(1) terms down to
//!   O(distance²)), and faces seen under a small angle θ (error ~ε/θ²) where it matters: each
//!   f64 face weight carries an a-posteriori bound on its rounding, summed per cage vertex, and
//!   while some Φ_j = w_j / Σ w could be off by more than 1e-13 (|ΔΦ_j| ≤ (|Δw_j| + |Φ_j| |ΔΣ w|)
//!   / |Σ w|), the faces with the largest bounds are redone in double-double. That is where
//!   the error lands on one coordinate: near a face, or outside the cage where Σ w cancels
//!   between front and back faces; a bound on the sum over all coordinates would grow with the
//!   number of faces and send most points of a 2000-face cage down the slow path for nothing.
//!   Beyond 4 cage diagonals every face and the sums are done in double-double.
//!
//! Limit cases are exact: a point within `16 ε S` (S the cage's size and coordinate magnitude)
//! of a cage vertex gets the unit vector, of an edge the linear interpolation of its two vertices,
//! of a face the barycentric coordinates of that face; a face whose plane contains the point (to
//! that tolerance) and that does not contain it contributes nothing.

use super::dd::{cross3, diff3, dot3, Dd, Dd3};
use super::{check_finite, check_points, CageCoordinates};
use crate::geom::{cross, dot, sub};
use crate::linalg::ColMajor;
use crate::mesh::{bounding_box_diagonal, Point};
use crate::{Error, Result};
use faer::{Mat, MatMut};
use rayon::prelude::*;

/// A face is "seen edge-on" when |det| < THIN · |a_s| · |N_f| (det / (|a_s| |N_f|) is the sine of
/// the angle between the face's plane and the direction to its nearest vertex). Below it the f64
/// weights lose about ε / THIN relative to the weight scale, so those faces take the
/// double-double path.
const THIN: f64 = 1e-4;

/// Distance tolerance of the exact limit cases, in units of ε S.
const TOL_ULPS: f64 = 16.0;

/// Far field: beyond FAR cage diagonals from every cage vertex, all faces are seen under small
/// angles θ, each face's f64 mean vector loses ~ε/θ, and Σ_j w_j cancels (front minus back
/// faces) by a factor ~ distance / size. Such points are computed entirely in double-double.
const FAR: f64 = 4.0;

/// A-posteriori error control: each f64 face weight has absolute error below about
/// ε (θ_0 + θ_1 + θ_2) max_e |c_e| / |det| (the rounding of the mean vector, m, seen through
/// c · m / det; it grows as ε/θ² for faces seen under a small angle θ). These bounds are summed
/// per cage vertex (err_j ≥ |Δw_j|) and over faces (3 Σ ≥ |Δ Σ w|); while some coordinate's
/// bound (err_j + |Φ_j| |Δ Σ w|) / |Σ w| exceeds REFINE, the faces with the largest bounds (within
/// 4x of the largest left) are recomputed in double-double.
const REFINE: f64 = 1e-13;

/// Prefix of this module's error messages.
const WHAT: &str = "mean value coordinates";

/// Points per parallel work item (rows are independent; chunking only amortises the workspace).
const CHUNK: usize = 32;

/// Mean value coordinates (Ju et al. 2005): smooth inside and outside the cage, interpolating on
/// its faces, partition of unity and linear precision everywhere (also outside the cage).
#[derive(Clone, Copy, Debug, Default)]
pub struct MeanValue;

impl CageCoordinates for MeanValue {
    fn name(&self) -> &'static str {
        "mvc"
    }

    fn compute(
        &self,
        cage_vertices: &[Point],
        cage_faces: &[[usize; 3]],
        points: &[Point],
    ) -> Result<Mat<f64>> {
        mean_value_coordinates(cage_vertices, cage_faces, points)
    }
}

/// Mean value coordinates of many points.
///
/// Inputs:
/// * `cage_vertices`  #CV by 3 cage vertex positions
/// * `cage_faces`     #CF by 3 zero-based vertex indices, consistently oriented (either way)
/// * `points`         #P by 3 query positions, inside or outside the cage
///
/// Output: Φ, #P by #CV, row i the coordinates of point i (Σ_j Φ_ij = 1, Φ · CV = points).
///
/// Rows are computed independently in parallel (rayon), so the result is the same bit for bit
/// whatever the number of threads. Errors if the cage is empty, a face index is out of range or a
/// coordinate is not finite.
pub fn mean_value_coordinates(
    cage_vertices: &[Point],
    cage_faces: &[[usize; 3]],
    points: &[Point],
) -> Result<Mat<f64>> {
    MeanValueCage::new(cage_vertices, cage_faces)?.coordinates(points)
}

/// Mean value coordinates of one point.
///
/// Inputs:
/// * `cage_vertices`  #CV by 3 cage vertex positions
/// * `cage_faces`     #CF by 3 zero-based vertex indices, consistently oriented
/// * `x`              the query position
///
/// Output: `row`, #CV coordinates of `x` (overwritten).
///
/// This prepares the cage (edge table, face normals) on every call; for many points use
/// [`mean_value_coordinates`] or keep a [`MeanValueCage`].
pub fn mean_value_coordinates_row(
    cage_vertices: &[Point],
    cage_faces: &[[usize; 3]],
    x: Point,
    row: &mut [f64],
) -> Result<()> {
    MeanValueCage::new(cage_vertices, cage_faces)?.row(x, row)
}

#[derive(Clone, Copy, Debug)]
struct EdgeData {
    /// End vertices, `v[0] < v[1]`.
    v: [usize; 2],
    /// `CV[v1] − CV[v0]` and its squared length.
    e: Point,
    ee: f64,
}

#[derive(Clone, Copy, Debug)]
struct FaceData {
    v: [usize; 3],
    /// Edges (v0→v1), (v1→v2), (v2→v0) and ±1: +1 where the directed edge runs low→high index.
    edge: [usize; 3],
    sign: [f64; 3],
    /// Unnormalised normal (CV1 − CV0) × (CV2 − CV0) and its squared length (0: skipped face).
    n: Point,
    nn: f64,
}

/// A cage prepared for mean value coordinates: edge table, face normals, tolerances.
///
/// Build it once with [`MeanValueCage::new`], then evaluate any number of points with
/// [`MeanValueCage::coordinates`] (parallel) or [`MeanValueCage::row`].
#[derive(Clone, Debug)]
pub struct MeanValueCage {
    vertices: Vec<Point>,
    edges: Vec<EdgeData>,
    faces: Vec<FaceData>,
    /// Squared distance tolerance of the exact limit cases.
    tol2: f64,
    /// Squared distance beyond which a point is in the far field.
    far2: f64,
}

/// Per-thread scratch for one point: `a_j`, `|a_j|²` per cage vertex; `(c_e, |c_e|)` and
/// `(θ_e c_e / |c_e|, θ_e)` per cage edge.
struct Workspace {
    a: Vec<Point>,
    d2: Vec<f64>,
    c: Vec<[f64; 4]>,
    g: Vec<[f64; 4]>,
    /// Double-double accumulators of the far-field path.
    acc: Vec<Dd>,
    /// Per face: the error bound of its f64 weights (units of ε; 0 where not taken in f64).
    fb: Vec<f64>,
    /// Per cage vertex: the sum of the bounds of the f64 face weights added into it.
    err: Vec<f64>,
}

impl Workspace {
    fn new(cage: &MeanValueCage) -> Self {
        let (m, ne) = (cage.vertices.len(), cage.edges.len());
        Workspace {
            a: vec![[0.0; 3]; m],
            d2: vec![0.0; m],
            c: vec![[0.0; 4]; ne],
            g: vec![[0.0; 4]; ne],
            acc: vec![Dd::ZERO; m],
            fb: vec![0.0; cage.faces.len()],
            err: vec![0.0; m],
        }
    }
}

impl MeanValueCage {
    /// Prepares a cage.
    ///
    /// Inputs:
    /// * `cage_vertices`  #CV by 3 cage vertex positions
    /// * `cage_faces`     #CF by 3 zero-based vertex indices, consistently oriented
    ///
    /// Errors (naming the element) for an empty cage, an index out of range, a non-finite
    /// coordinate. Zero-area faces are accepted and contribute nothing, as in the exact formula.
    pub fn new(cage_vertices: &[Point], cage_faces: &[[usize; 3]]) -> Result<Self> {
        super::check_cage(WHAT, cage_vertices, cage_faces)?;

        // Undirected edge table: sort (low, high, face slot) triples, one id per distinct pair.
        let mut keyed: Vec<(usize, usize, usize)> = Vec::with_capacity(3 * cage_faces.len());
        for (f, t) in cage_faces.iter().enumerate() {
            for s in 0..3 {
                let (a, b) = (t[s], t[(s + 1) % 3]);
                keyed.push((a.min(b), a.max(b), 3 * f + s));
            }
        }
        keyed.sort_unstable();
        let mut faces: Vec<FaceData> = cage_faces
            .iter()
            .map(|&t| {
                let n = cross(
                    sub(cage_vertices[t[1]], cage_vertices[t[0]]),
                    sub(cage_vertices[t[2]], cage_vertices[t[0]]),
                );
                FaceData {
                    v: t,
                    edge: [0; 3],
                    sign: [1.0; 3],
                    n,
                    nn: dot(n, n),
                }
            })
            .collect();
        let mut edges: Vec<EdgeData> = Vec::with_capacity(keyed.len() / 2 + 1);
        for (idx, &(lo, hi, slot)) in keyed.iter().enumerate() {
            if idx == 0 || (keyed[idx - 1].0, keyed[idx - 1].1) != (lo, hi) {
                let e = sub(cage_vertices[hi], cage_vertices[lo]);
                edges.push(EdgeData {
                    v: [lo, hi],
                    e,
                    ee: dot(e, e),
                });
            }
            let (f, s) = (slot / 3, slot % 3);
            faces[f].edge[s] = edges.len() - 1;
            faces[f].sign[s] = if cage_faces[f][s] == lo { 1.0 } else { -1.0 };
        }

        let diag = bounding_box_diagonal(cage_vertices);
        let scale = cage_vertices
            .iter()
            .flat_map(|v| v.iter())
            .fold(diag, |s, c| s.max(c.abs()));
        let tol = TOL_ULPS * f64::EPSILON * scale;
        Ok(MeanValueCage {
            vertices: cage_vertices.to_vec(),
            edges,
            faces,
            tol2: tol * tol,
            far2: (FAR * diag) * (FAR * diag),
        })
    }

    /// Number of cage vertices (#CV, the length of a row).
    pub fn num_vertices(&self) -> usize {
        self.vertices.len()
    }

    /// Mean value coordinates of many points, in parallel.
    ///
    /// Input: `points`  #P by 3 positions. Output: Φ, #P by #CV.
    /// Bit-for-bit the same result for any number of threads (rows are independent).
    pub fn coordinates(&self, points: &[Point]) -> Result<Mat<f64>> {
        let mut phi = Mat::<f64>::zeros(points.len(), self.vertices.len());
        self.coordinates_into(points, phi.as_mut())?;
        Ok(phi)
    }

    /// [`MeanValueCage::coordinates`] into one plain column-major buffer (column stride #P), the
    /// form that [`crate::fit::CageFit::new_in_place`] consumes. Same values, bit for bit.
    pub fn coordinates_col_major(&self, points: &[Point]) -> Result<ColMajor> {
        let m = self.vertices.len();
        let len = points.len().checked_mul(m).ok_or_else(|| {
            Error::Invalid(format!(
                "{WHAT}: {} points × {m} cage vertices",
                points.len()
            ))
        })?;
        let mut phi = ColMajor::from_vec(vec![0.0; len], points.len(), m)?;
        self.coordinates_into(points, phi.as_mut())?;
        Ok(phi)
    }

    /// Each point's row of Φ handed to `f` as it is computed, in parallel, without holding Φ:
    /// what a reduced form of Φ (e.g. [`crate::coords::TopK`]) is built from at any #P.
    ///
    /// Inputs: `points` #P by 3; `f(i, row)` with row i's #CV coordinates.
    /// Output: the #P values of `f`, in order (the same for any number of threads).
    pub fn map_rows<T, F>(&self, points: &[Point], f: F) -> Result<Vec<T>>
    where
        T: Send,
        F: Fn(usize, &[f64]) -> T + Sync,
    {
        use rayon::prelude::*;
        check_points(WHAT, points)?;
        let m = self.vertices.len();
        let chunks: Vec<Result<Vec<T>>> = points
            .par_chunks(CHUNK)
            .enumerate()
            .map_init(
                || (Workspace::new(self), vec![0.0; m]),
                |(ws, row), (ci, chunk)| {
                    let mut out = Vec::with_capacity(chunk.len());
                    for (r, &x) in chunk.iter().enumerate() {
                        let i = ci * CHUNK + r;
                        self.kernel(x, row, ws)
                            .map_err(|msg| Error::Numerical(format!("point {i}: {msg}")))?;
                        // The error `coordinates` gives (through `check_finite`).
                        if row.iter().any(|v| !v.is_finite()) {
                            return Err(Error::DegenerateCage {
                                what: WHAT.to_string(),
                                vertex: i,
                            });
                        }
                        out.push(f(i, row));
                    }
                    Ok(out)
                },
            )
            .collect();
        let mut all = Vec::with_capacity(points.len());
        for c in chunks {
            all.extend(c?);
        }
        Ok(all)
    }

    /// Φ of `points` into `phi` (#P by #CV).
    fn coordinates_into(&self, points: &[Point], mut phi: MatMut<'_, f64>) -> Result<()> {
        check_points(WHAT, points)?;
        let m = self.vertices.len();
        // Each work item: CHUNK rows into a row-major buffer, then copied column by column into
        // its (column-major) row block of Φ.
        phi.as_mut()
            .par_row_chunks_mut(CHUNK)
            .enumerate()
            .try_for_each_init(
                || (Workspace::new(self), vec![0.0; CHUNK * m]),
                |(ws, buf), (ci, mut block)| -> Result<()> {
                    let rows = block.nrows();
                    for (r, row) in buf.chunks_mut(m).take(rows).enumerate() {
                        let i = ci * CHUNK + r;
                        self.kernel(points[i], row, ws)
                            .map_err(|msg| Error::Numerical(format!("point {i}: {msg}")))?;
                    }
                    for j in 0..m {
                        for r in 0..rows {
                            block[(r, j)] = buf[r * m + j];
                        }
                    }
                    Ok(())
                },
            )?;
        check_finite(WHAT, phi.as_ref())?;
        Ok(())
    }

    /// Mean value coordinates of one point.
    ///
    /// Input: `x` the position. Output: `row`, #CV coordinates (overwritten; must have length #CV).
    pub fn row(&self, x: Point, row: &mut [f64]) -> Result<()> {
        check_points(WHAT, &[x])?;
        if row.len() != self.vertices.len() {
            return Err(Error::Invalid(format!(
                "mean value coordinates: row has length {}, the cage has {} vertices",
                row.len(),
                self.vertices.len()
            )));
        }
        let mut ws = Workspace::new(self);
        self.kernel(x, row, &mut ws).map_err(Error::Numerical)?;
        if row.iter().any(|v| !v.is_finite()) {
            return Err(Error::Numerical(format!(
                "{WHAT}: the cage gives non-finite coordinates at {x:?} (a degenerate cage)"
            )));
        }
        Ok(())
    }

    /// The per-point kernel: vertices, then edges, then faces; each stage may recognise an exact
    /// limit case and return early.
    fn kernel(
        &self,
        x: Point,
        row: &mut [f64],
        ws: &mut Workspace,
    ) -> std::result::Result<(), String> {
        let tol2 = self.tol2;

        // 1. Vectors to the cage vertices; on a vertex: the unit vector.
        let mut nearest = (f64::INFINITY, 0);
        for (j, p) in self.vertices.iter().enumerate() {
            let a = sub(*p, x);
            let d2 = dot(a, a);
            ws.a[j] = a;
            ws.d2[j] = d2;
            if d2 < nearest.0 {
                nearest = (d2, j);
            }
        }
        if nearest.0 <= tol2 {
            row.fill(0.0);
            row[nearest.1] = 1.0;
            return Ok(());
        }
        if nearest.0 > self.far2 {
            return self.far_field(x, row, ws);
        }

        // 2. Per edge: c = a_v0 × a_v1 (as a_s × E, s the nearer end), θ, g = θ c / |c|.
        //    On an edge: linear interpolation.
        for (e, ed) in self.edges.iter().enumerate() {
            let [v0, v1] = ed.v;
            let (a0, a1) = (ws.a[v0], ws.a[v1]);
            let s = select(ws.d2[v0] <= ws.d2[v1], a0, a1);
            let c = cross(s, ed.e);
            let cc = dot(c, c);
            let ab = dot(a0, a1);
            if cc <= tol2 * ed.ee && ab < 0.0 {
                let t = (-dot(a0, ed.e) / ed.ee).clamp(0.0, 1.0);
                row.fill(0.0);
                row[v0] = 1.0 - t;
                row[v1] = t;
                return Ok(());
            }
            let lc = cc.sqrt();
            let th = atan2_upper(lc, ab);
            let k = th / lc.max(f64::MIN_POSITIVE);
            ws.c[e] = [c[0], c[1], c[2], lc];
            ws.g[e] = [k * c[0], k * c[1], k * c[2], th];
        }

        // 3. Per face: mean vector from the three shared edge terms, weights by duality.
        row.fill(0.0);
        ws.err.fill(0.0);
        let mut bound = 0.0;
        for (f, fb) in self.faces.iter().zip(ws.fb.iter_mut()) {
            *fb = 0.0;
            if f.nn == 0.0 {
                continue;
            }
            let geo = face_geometry(f, &ws.a, &ws.d2, &ws.g);
            let det = geo.det;
            if det * det > THIN * THIN * geo.dsel * f.nn {
                let (w, b) = face_weights_f64(f, &ws.c, &ws.g, &geo);
                let [i, j, k] = f.v;
                row[i] += w[0];
                row[j] += w[1];
                row[k] += w[2];
                ws.err[i] += b;
                ws.err[j] += b;
                ws.err[k] += b;
                *fb = b;
                bound += b;
                continue;
            }
            let [i, j, k] = f.v;
            if det * det <= tol2 * f.nn {
                // In the face's plane: on the face -> its barycentric coordinates; else nothing.
                let [e0, e1, e2] = f.edge;
                let [s0, s1, s2] = f.sign;
                let b = [
                    s1 * dot3f(&ws.c[e1], f.n),
                    s2 * dot3f(&ws.c[e2], f.n),
                    s0 * dot3f(&ws.c[e0], f.n),
                ];
                let sum = b[0] + b[1] + b[2];
                if b.iter().all(|&v| v >= 0.0) && sum > 0.0 {
                    row.fill(0.0);
                    row[i] = b[0] / sum;
                    row[j] = b[1] / sum;
                    row[k] = b[2] / sum;
                    return Ok(());
                }
                continue;
            }
            if let Some(w) = self.face_weights_dd(f, x) {
                row[i] += w[0].to_f64();
                row[j] += w[1].to_f64();
                row[k] += w[2].to_f64();
            }
        }

        // 3b. Error control: while some Φ_j may be off by more than REFINE, replace the f64 faces
        //     with the largest error bounds (within 4x of the largest left) by double-double.
        let mut total: f64 = row.iter().sum();
        while total.is_finite() && !within_bound(row, &ws.err, 3.0 * bound, total) {
            let top = ws.fb.iter().fold(0.0f64, |a, &b| a.max(b));
            if top <= 0.0 {
                break;
            }
            for (fi, f) in self.faces.iter().enumerate() {
                let b = ws.fb[fi];
                if b < 0.25 * top {
                    continue;
                }
                // The same f64 weights as above (same code, same inputs), taken out again.
                let geo = face_geometry(f, &ws.a, &ws.d2, &ws.g);
                let (w, _) = face_weights_f64(f, &ws.c, &ws.g, &geo);
                let wd = self.face_weights_dd(f, x).unwrap_or([Dd::ZERO; 3]);
                for (l, &v) in f.v.iter().enumerate() {
                    row[v] = (row[v] - w[l]) + wd[l].to_f64();
                    ws.err[v] -= b;
                }
                ws.fb[fi] = 0.0;
                bound -= b;
            }
            total = row.iter().sum();
        }

        // 4. Normalise.
        let total: f64 = row.iter().sum();
        if !total.is_finite() || total == 0.0 {
            return Err(format!(
                "mean value weights sum to {total} at {x:?} (non-finite or zero)"
            ));
        }
        for v in row.iter_mut() {
            *v /= total;
        }
        Ok(())
    }

    /// Far field: every face in double-double, accumulated and normalised in double-double.
    fn far_field(
        &self,
        x: Point,
        row: &mut [f64],
        ws: &mut Workspace,
    ) -> std::result::Result<(), String> {
        ws.acc.fill(Dd::ZERO);
        for f in &self.faces {
            if f.nn == 0.0 {
                continue;
            }
            if let Some(w) = self.face_weights_dd(f, x) {
                for (&v, wv) in f.v.iter().zip(w) {
                    ws.acc[v] = ws.acc[v] + wv;
                }
            }
        }
        let total = ws.acc.iter().fold(Dd::ZERO, |s, &v| s + v);
        if !total.hi.is_finite() || total.hi == 0.0 {
            return Err(format!(
                "mean value weights sum to {} at {x:?} (non-finite or zero)",
                total.hi
            ));
        }
        for (r, &a) in row.iter_mut().zip(&ws.acc) {
            *r = (a / total).to_f64();
        }
        Ok(())
    }

    /// The weights of one face in double-double from exact differences: the same formula as the
    /// f64 path, with 106-bit intermediate results. `None` when the point lies in the face's plane
    /// to double-double resolution (the face then contributes nothing).
    fn face_weights_dd(&self, f: &FaceData, x: Point) -> Option<[Dd; 3]> {
        let [i, j, k] = f.v;
        let a: [Dd3; 3] = [
            diff3(self.vertices[i], x),
            diff3(self.vertices[j], x),
            diff3(self.vertices[k], x),
        ];
        // c[0] = a_j × a_k (opposite i), c[1] = a_k × a_i, c[2] = a_i × a_j.
        let c: [Dd3; 3] = [
            cross3(&a[1], &a[2]),
            cross3(&a[2], &a[0]),
            cross3(&a[0], &a[1]),
        ];
        let det = dot3(&a[0], &c[0]);
        let a0 =
            (a[0][0].hi * a[0][0].hi + a[0][1].hi * a[0][1].hi + a[0][2].hi * a[0][2].hi).sqrt();
        if det.hi.abs() <= 1e-28 * a0 * f.nn.sqrt() {
            return None;
        }
        let mut mv = [Dd::ZERO; 3];
        for (l, cl) in c.iter().enumerate() {
            let (p, q) = (&a[(l + 1) % 3], &a[(l + 2) % 3]);
            let lc = dot3(cl, cl).sqrt();
            if lc.hi <= 0.0 {
                continue;
            }
            let th = Dd::atan2_upper(lc, dot3(p, q));
            let kk = th / lc;
            for d in 0..3 {
                mv[d] = mv[d] + cl[d] * kk;
            }
        }
        let w = |cl: &Dd3| dot3(cl, &mv) / det;
        Some([w(&c[0]), w(&c[1]), w(&c[2])])
    }
}

/// Whether every Φ_j = w_j / W is within REFINE of its exact value, given the error bounds (units
/// of ε) `err[j]` of w_j and `errw` of W = Σ w = `total`: |ΔΦ_j| ≤ (|Δw_j| + |Φ_j| |ΔW|) / |W|.
#[inline]
fn within_bound(row: &[f64], err: &[f64], errw: f64, total: f64) -> bool {
    let scale = total.abs();
    if scale == 0.0 {
        return false;
    }
    let bar = REFINE * scale / f64::EPSILON;
    let s = errw.max(0.0) / scale;
    row.iter().zip(err).all(|(r, e)| e + r.abs() * s <= bar)
}

/// The f64 quantities of one face: mean vector, det(a_i, a_j, a_k) = a_s · N (s the nearest
/// vertex), |a_s|².
struct FaceGeometry {
    mv: Point,
    det: f64,
    dsel: f64,
}

#[inline(always)]
fn face_geometry(f: &FaceData, a: &[Point], d2: &[f64], g: &[[f64; 4]]) -> FaceGeometry {
    let [i, j, k] = f.v;
    let [e0, e1, e2] = f.edge;
    let [s0, s1, s2] = f.sign;
    let (g0, g1, g2) = (&g[e0], &g[e1], &g[e2]);
    let mv = [
        s0 * g0[0] + s1 * g1[0] + s2 * g2[0],
        s0 * g0[1] + s1 * g1[1] + s2 * g2[1],
        s0 * g0[2] + s1 * g1[2] + s2 * g2[2],
    ];
    let (di, dj, dk) = (d2[i], d2[j], d2[k]);
    let jk = dj <= dk;
    let (ajk, djk) = (select(jk, a[j], a[k]), dj.min(dk));
    let ii = di <= djk;
    let (asel, dsel) = (select(ii, a[i], ajk), di.min(djk));
    FaceGeometry {
        mv,
        det: dot(asel, f.n),
        dsel,
    }
}

/// The face's f64 weights (for its vertices i, j, k) and their error bound
/// (θ_0 + θ_1 + θ_2) max |c_e| / |det|, in units of ε.
#[inline(always)]
fn face_weights_f64(
    f: &FaceData,
    c: &[[f64; 4]],
    g: &[[f64; 4]],
    geo: &FaceGeometry,
) -> ([f64; 3], f64) {
    let [e0, e1, e2] = f.edge;
    let [s0, s1, s2] = f.sign;
    let (c0, c1, c2) = (&c[e0], &c[e1], &c[e2]);
    let inv = 1.0 / geo.det;
    // c_jk = s1 c1 is opposite i, c_ki = s2 c2 opposite j, c_ij = s0 c0 opposite k.
    let w = [
        s1 * dot3f(c1, geo.mv) * inv,
        s2 * dot3f(c2, geo.mv) * inv,
        s0 * dot3f(c0, geo.mv) * inv,
    ];
    let th = g[e0][3] + g[e1][3] + g[e2][3];
    let cmax = c0[3].max(c1[3]).max(c2[3]);
    (w, th * cmax * inv.abs())
}

#[inline(always)]
fn dot3f(a: &[f64; 4], b: Point) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `if c { a } else { b }` without a branch (the outcome is data-dependent and unpredictable).
#[inline(always)]
fn select(c: bool, a: Point, b: Point) -> Point {
    let m = (c as u64).wrapping_neg();
    std::array::from_fn(|k| f64::from_bits((a[k].to_bits() & m) | (b[k].to_bits() & !m)))
}

#[inline(always)]
fn select1(c: bool, a: f64, b: f64) -> f64 {
    let m = (c as u64).wrapping_neg();
    f64::from_bits((a.to_bits() & m) | (b.to_bits() & !m))
}

/// atan2(y, x) in [0, π] for y >= 0: Cephes' atan (range reduction to |z| <= tan(π/8) ~ 0.41 and
/// a degree 4/5 rational approximation, ~1 ulp), cheaper than libm's correctly rounded atan2.
#[inline]
fn atan2_upper(y: f64, x: f64) -> f64 {
    const P: [f64; 5] = [
        -8.750_608_600_031_904e-1,
        -1.615_753_718_733_365e1,
        -7.500_855_792_314_705e1,
        -1.228_866_684_490_136_2e2,
        -6.485_021_904_942_025e1,
    ];
    const Q: [f64; 5] = [
        2.485_846_490_142_306_3e1,
        1.650_270_098_316_988_6e2,
        4.328_810_604_912_903e2,
        4.853_903_996_359_137e2,
        1.945_506_571_482_614e2,
    ];
    const MOREBITS: f64 = 6.123_233_995_736_766e-17;
    const T3P8: f64 = 2.414_213_562_373_095;
    const TP8: f64 = 0.414_213_562_373_095_03;
    const PI_LO: f64 = 1.224_646_799_147_353_2e-16;
    let ax = x.abs();
    // Branch-free reduction: z = -ax/y (θ > 3π/8), (y-ax)/(y+ax) (θ > π/8), y/ax; one division.
    let big = y > T3P8 * ax;
    let mid = y > TP8 * ax;
    let num = select1(big, -ax, select1(mid, y - ax, y));
    let den = select1(big, y, select1(mid, y + ax, ax));
    let base = select1(
        big,
        std::f64::consts::FRAC_PI_2,
        select1(mid, std::f64::consts::FRAC_PI_4, 0.0),
    );
    let more = select1(big, MOREBITS, select1(mid, 0.5 * MOREBITS, 0.0));
    let z = num / den.max(f64::MIN_POSITIVE);
    let z2 = z * z;
    let num = ((((P[0] * z2 + P[1]) * z2 + P[2]) * z2 + P[3]) * z2 + P[4]) * z2;
    let den = ((((z2 + Q[0]) * z2 + Q[1]) * z2 + Q[2]) * z2 + Q[3]) * z2 + Q[4];
    let alpha = base + ((z + z * (num / den)) + more);
    select1(x < 0.0, (std::f64::consts::PI - alpha) + PI_LO, alpha)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Uniform numbers in [0, 1) from a xorshift generator (deterministic).
    fn uniform(mut s: u64) -> impl FnMut() -> f64 {
        move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    #[test]
    fn atan2_upper_is_within_two_ulps_of_libm() {
        let mut next = uniform(0x9e37_79b9_7f4a_7c15);
        let mut worst = 0.0f64;
        for _ in 0..200_000 {
            let y = next() * 10f64.powf(next() * 8.0 - 4.0);
            let x = (next() - 0.5) * 10f64.powf(next() * 8.0 - 4.0);
            let r = y.atan2(x);
            let got = atan2_upper(y, x);
            let ulp = f64::EPSILON * r.abs().max(f64::MIN_POSITIVE);
            worst = worst.max((got - r).abs() / ulp);
        }
        assert!(worst <= 2.0, "atan2_upper off by {worst} ulp");
        assert_eq!(atan2_upper(0.0, 1.0), 0.0);
        assert_eq!(atan2_upper(0.0, -1.0), std::f64::consts::PI);
        assert_eq!(atan2_upper(1.0, 0.0), std::f64::consts::FRAC_PI_2);
    }

    fn tetra() -> (Vec<Point>, Vec<[usize; 3]>) {
        (
            vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, 0.0, 1.0],
            ],
            vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        )
    }

    #[test]
    fn dd_face_path_matches_f64_path_on_an_ordinary_face() {
        let (v, f) = tetra();
        let cage = MeanValueCage::new(&v, &f).unwrap();
        let x = [0.2, 0.25, 0.3];
        let mut ws = Workspace::new(&cage);
        let mut row = vec![0.0; 4];
        cage.kernel(x, &mut row, &mut ws).unwrap();
        // Recompute face 3's f64 weights and compare with its dd weights.
        let fd = cage.faces[3];
        let geo = face_geometry(&fd, &ws.a, &ws.d2, &ws.g);
        let (w64, _) = face_weights_f64(&fd, &ws.c, &ws.g, &geo);
        let wdd = cage.face_weights_dd(&fd, x).unwrap();
        for l in 0..3 {
            assert!((w64[l] - wdd[l].to_f64()).abs() < 1e-14 * w64[l].abs().max(1.0));
        }
    }

    /// An icosphere subdivided `level` times with its radius modulated by bumps (star-shaped, so
    /// a valid closed cage, with concavities where MVC weights go negative).
    fn bumpy_sphere(level: usize) -> (Vec<Point>, Vec<[usize; 3]>) {
        let t = (1.0 + 5f64.sqrt()) / 2.0;
        let mut v: Vec<Point> = vec![
            [-1.0, t, 0.0],
            [1.0, t, 0.0],
            [-1.0, -t, 0.0],
            [1.0, -t, 0.0],
            [0.0, -1.0, t],
            [0.0, 1.0, t],
            [0.0, -1.0, -t],
            [0.0, 1.0, -t],
            [t, 0.0, -1.0],
            [t, 0.0, 1.0],
            [-t, 0.0, -1.0],
            [-t, 0.0, 1.0],
        ];
        let mut f: Vec<[usize; 3]> = vec![
            [0, 11, 5],
            [0, 5, 1],
            [0, 1, 7],
            [0, 7, 10],
            [0, 10, 11],
            [1, 5, 9],
            [5, 11, 4],
            [11, 10, 2],
            [10, 7, 6],
            [7, 1, 8],
            [3, 9, 4],
            [3, 4, 2],
            [3, 2, 6],
            [3, 6, 8],
            [3, 8, 9],
            [4, 9, 5],
            [2, 4, 11],
            [6, 2, 10],
            [8, 6, 7],
            [9, 8, 1],
        ];
        for _ in 0..level {
            let mut mid = std::collections::HashMap::new();
            let mut split = |a: usize, b: usize, v: &mut Vec<Point>| {
                *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                    v.push(std::array::from_fn(|k| 0.5 * (v[a][k] + v[b][k])));
                    v.len() - 1
                })
            };
            let mut next = Vec::with_capacity(4 * f.len());
            for &[a, b, c] in &f {
                let (ab, bc, ca) = (
                    split(a, b, &mut v),
                    split(b, c, &mut v),
                    split(c, a, &mut v),
                );
                next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
            }
            f = next;
        }
        for p in &mut v {
            let r = dot(*p, *p).sqrt();
            let u = p.map(|c| c / r);
            let bump = 1.0 + 0.3 * (3.0 * u[0]).sin() * (2.0 * u[1]).cos() * (4.0 * u[2]).sin();
            *p = u.map(|c| c * bump);
        }
        (v, f)
    }

    #[test]
    fn large_cage_matches_the_double_double_reference_to_the_refinement_bar() {
        // 2562 cage vertices, 5120 faces: the sizes where the error control has most faces
        // to choose from. Reference: every face and the sums in double-double.
        let (v, f) = bumpy_sphere(4);
        assert!(v.len() > 2000);
        let cage = MeanValueCage::new(&v, &f).unwrap();
        let mut ws = Workspace::new(&cage);
        let m = v.len();
        let (mut row, mut reference) = (vec![0.0; m], vec![0.0; m]);
        let mut next = uniform(0x2545_f491_4f6c_dd1d);
        let mut worst = 0.0f64;
        for l in 0..240 {
            // Directions at random; radii from deep inside to 3x outside, and 1e-7 .. 1e-3 of
            // the cage surface on both sides (a cage vertex's radius along a random direction
            // approximates the surface there).
            // Directions at random, radii from deep inside to 3x outside; and points of random
            // faces moved off them along the normal by 1e-7 .. 1e-3, to either side.
            let d = [next() - 0.5, next() - 0.5, next() - 0.5];
            let u = d.map(|c| c / dot(d, d).sqrt());
            let x = match l % 3 {
                0 => u.map(|c| c * (0.1 + 0.5 * next())),
                1 => u.map(|c| c * (1.5 + 1.5 * next())),
                _ => {
                    let t = f[(next() * f.len() as f64) as usize % f.len()];
                    let (b0, b1) = (next(), next());
                    let (b0, b1) = if b0 + b1 > 1.0 {
                        (1.0 - b0, 1.0 - b1)
                    } else {
                        (b0, b1)
                    };
                    let n = cross(sub(v[t[1]], v[t[0]]), sub(v[t[2]], v[t[0]]));
                    let n = n.map(|c| c / dot(n, n).sqrt());
                    let off = 10f64.powf(-7.0 + 4.0 * next()) * if l % 2 == 0 { 1.0 } else { -1.0 };
                    std::array::from_fn(|k| {
                        (1.0 - b0 - b1) * v[t[0]][k]
                            + b0 * v[t[1]][k]
                            + b1 * v[t[2]][k]
                            + off * n[k]
                    })
                }
            };
            cage.kernel(x, &mut row, &mut ws).unwrap();
            cage.far_field(x, &mut reference, &mut ws).unwrap();
            let diff = row
                .iter()
                .zip(&reference)
                .fold(0.0f64, |a, (p, q)| a.max((p - q).abs()));
            worst = worst.max(diff);
            let sum: f64 = row.iter().sum();
            assert!((sum - 1.0).abs() < 1e-12, "point {l}: Σ Φ = {sum}");
        }
        assert!(
            worst <= 1e-13,
            "max |ΔΦ| against double-double: {worst:.2e}"
        );
    }

    #[test]
    fn errors_name_the_element() {
        let (v, mut f) = tetra();
        assert!(MeanValueCage::new(&[], &f).is_err());
        assert!(MeanValueCage::new(&v, &[]).is_err());
        let mut bad = v.clone();
        bad[2][1] = f64::NAN;
        let e = MeanValueCage::new(&bad, &f).unwrap_err().to_string();
        assert!(e.contains("cage vertex 2"), "{e}");
        f[1][2] = 9;
        let e = MeanValueCage::new(&v, &f).unwrap_err().to_string();
        assert!(e.contains("cage face 1"), "{e}");
        let (v, f) = tetra();
        let e = mean_value_coordinates(&v, &f, &[[0.1; 3], [0.0, f64::INFINITY, 0.0]])
            .unwrap_err()
            .to_string();
        assert!(e.contains("point 1"), "{e}");
        let mut short = vec![0.0; 3];
        assert!(mean_value_coordinates_row(&v, &f, [0.1; 3], &mut short).is_err());
    }

    #[test]
    #[ignore = "timing: run with --release -- --ignored --nocapture"]
    fn speed_of_the_double_double_face() {
        let (v, f) = tetra();
        let cage = MeanValueCage::new(&v, &f).unwrap();
        let n = 20_000;
        let t = std::time::Instant::now();
        let mut s = 0.0;
        for l in 0..n {
            let x = [0.2 + 1e-6 * l as f64, 0.25, 0.3];
            for fd in &cage.faces {
                s += cage.face_weights_dd(fd, x).unwrap()[0].to_f64();
            }
        }
        let ns = t.elapsed().as_secs_f64() * 1e9 / (n * 4) as f64;
        println!("double-double face: {ns:.0} ns ({s})");
    }
}
