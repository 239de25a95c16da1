//! Shape-space interpolation: new poses as weighted blends of key poses.
//!
//! Two blends are offered. [`blend_linear`] averages positions, which is exact for translations
//! but shrinks rotating parts. [`RigidInterpolator`] is rotation-aware: per triangle it takes the
//! deformation gradient of every key w.r.t. the rest pose (with a 4th virtual vertex along the
//! scaled normal, as in deformation transfer), splits it by polar decomposition into a rotation
//! and a stretch, blends rotations on SO(3) (weighted log-exp around the first key, i.e. slerp for
//! two keys) and stretches linearly, then finds positions whose edges best follow the blended
//! gradients (a Poisson least-squares solve whose normal matrix is factored once).
//!
//! Run on the cage (m vertices) and mapped to the mesh through Φ, a new pose costs a small
//! solve and one product; [`PoseSpace`] packages that over a `.cager` file. The same
//! [`RigidInterpolator`] run on the mesh's own triangles is the reference it is compared with.

// 3×3 matrix and xyz code indexes several arrays with one counter; iterators would hide that.
#![allow(clippy::needless_range_loop)]

use std::path::Path;

use faer::sparse::linalg::solvers::Llt;
use faer::sparse::{SparseColMat, Triplet};
use faer::Mat;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::container::CagerFile;
use crate::fit::apply_cage;
use crate::geom::{cross, dot, inverse, mat_mul, mat_vec, norm, polar, sub, Mat3, Quat, IDENTITY};
use crate::io::write_mesh;
use crate::mesh::bounding_box_diagonal;
use crate::shells::ShellInterpolator;
use crate::transfer::check_extension;
use crate::{Error, Point, Result, TriMesh};

/// Weights must sum to 1 within this tolerance.
pub const WEIGHT_SUM_TOLERANCE: f64 = 1e-6;

/// How key poses are blended.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum InterpMethod {
    /// Weighted average of cage positions.
    Linear,
    /// Rotation-aware blend of cage triangle gradients, then a Poisson solve.
    #[default]
    Rigid,
    /// Edge lengths and dihedral angles blended, positions found by Gauss-Newton
    /// ([`crate::shells`]).
    Shells,
}

impl std::str::FromStr for InterpMethod {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "linear" => Ok(InterpMethod::Linear),
            "rigid" => Ok(InterpMethod::Rigid),
            "shells" => Ok(InterpMethod::Shells),
            _ => Err(format!(
                "unknown method '{s}': expected linear, rigid or shells"
            )),
        }
    }
}

/// Errors unless there is one finite weight per key and the weights sum to 1
/// (within [`WEIGHT_SUM_TOLERANCE`]). Negative weights (extrapolation) are allowed.
pub fn check_weights(weights: &[f64], keys: usize) -> Result<()> {
    if keys == 0 {
        return Err(Error::Invalid("no key frames given".into()));
    }
    if weights.len() != keys {
        return Err(Error::Invalid(format!(
            "{} weights for {keys} key frames: give one weight per key",
            weights.len()
        )));
    }
    if let Some((i, w)) = weights.iter().enumerate().find(|(_, w)| !w.is_finite()) {
        return Err(Error::Invalid(format!("weight {i} is not finite ({w})")));
    }
    let sum: f64 = weights.iter().sum();
    if (sum - 1.0).abs() > WEIGHT_SUM_TOLERANCE {
        return Err(Error::Invalid(format!(
            "the weights sum to {}, not 1: normalise them (each pose is an affine blend)",
            (sum * 1e9).round() / 1e9
        )));
    }
    Ok(())
}

/// Errors unless every key is a frame index below `frames` and there is at least one.
pub fn check_keys(keys: &[usize], frames: usize) -> Result<()> {
    if keys.is_empty() {
        return Err(Error::Invalid("no key frames given".into()));
    }
    if let Some(&k) = keys.iter().find(|&&k| k >= frames) {
        return Err(Error::Invalid(format!(
            "unknown key frame {k}: the sequence has {frames} frames (0 to {})",
            frames.saturating_sub(1)
        )));
    }
    Ok(())
}

/// Weighted average of key poses.
///
/// * `keys`     K poses, #V by 3 each (same #V)
/// * `weights`  K weights summing to 1
///
/// Returns #V by 3 positions Σ_k w_k keys_k.
pub fn blend_linear(keys: &[&[Point]], weights: &[f64]) -> Result<Vec<Point>> {
    check_weights(weights, keys.len())?;
    let n = keys[0].len();
    if let Some((k, p)) = keys.iter().enumerate().find(|(_, p)| p.len() != n) {
        return Err(Error::Invalid(format!(
            "key pose {k} has {} vertices, key pose 0 has {n}",
            p.len()
        )));
    }
    let mut out = vec![[0.0; 3]; n];
    for (pose, &w) in keys.iter().zip(weights) {
        for (o, p) in out.iter_mut().zip(pose.iter()) {
            for c in 0..3 {
                o[c] += w * p[c];
            }
        }
    }
    Ok(out)
}

/// One triangle of the energy: its vertices and rest edges e1 = v1 − v0, e2 = v2 − v0.
#[derive(Clone, Debug)]
struct Tri {
    v: [usize; 3],
    e: [Point; 2],
}

/// Per key, per triangle: the rotation relative to key 0 as a log (axis × half angle), and the
/// stretched rest edges S_k e1, S_k e2.
#[derive(Clone, Debug)]
struct KeyGradients {
    log_rel: Vec<Point>,
    stretched: Vec<[Point; 2]>,
    /// Centroid of each connected component in this key.
    centroids: Vec<Point>,
}

/// Rotation-aware interpolation of key poses of one triangle mesh (a cage or a full mesh).
///
/// Built once from the rest pose and K key poses (gradients, polar decompositions, and the
/// Cholesky factor of the Poisson normal matrix); [`RigidInterpolator::pose`] then costs one
/// pass over the triangles and one sparse triangular solve with 3 right-hand sides.
///
/// Energy for weights w: Σ_t Σ_{edges (i,j) of t} ‖(x_i − x_j) − R_t(w) S_t(w) (v_i − v_j)‖²,
/// with R_t(w) = R_t,0 exp(Σ_k w_k log(R_t,0ᵀ R_t,k)) and S_t(w) = Σ_k w_k S_t,k. It is
/// translation-invariant; each connected component is placed so that its centroid is the
/// weighted blend of its key centroids. With weights e_k the solve returns key k exactly.
pub struct RigidInterpolator {
    n: usize,
    tris: Vec<Tri>,
    keys: Vec<KeyGradients>,
    key_positions: Vec<Vec<Point>>,
    /// Component of each vertex (`usize::MAX`: in no usable triangle; blended linearly).
    component: Vec<usize>,
    component_size: Vec<usize>,
    /// Index of each vertex among the unknowns (`usize::MAX`: pinned or isolated).
    free_index: Vec<usize>,
    free: usize,
    llt: Option<Llt<usize, f64>>,
    q0: Vec<Quat>,
    degenerate: usize,
}

impl RigidInterpolator {
    /// Prepares the interpolation of `keys` over the mesh (`rest`, `faces`).
    ///
    /// * `rest`   #V by 3 rest positions: gradients are measured from here
    /// * `faces`  #F by 3 triangles
    /// * `keys`   K ≥ 1 poses, #V by 3 each
    ///
    /// Triangles of (near) zero rest area carry no gradient and are left out (counted in
    /// [`RigidInterpolator::degenerate_triangles`]). Errors on mismatched counts, bad indices,
    /// non-finite positions, or a failed factorisation.
    pub fn new(rest: &[Point], faces: &[[usize; 3]], keys: &[&[Point]]) -> Result<Self> {
        let n = rest.len();
        if keys.is_empty() {
            return Err(Error::Invalid("no key poses given".into()));
        }
        TriMesh::new(rest.to_vec(), faces.to_vec()).validate_indices("rest pose")?;
        for (k, p) in keys.iter().enumerate() {
            if p.len() != n {
                return Err(Error::Invalid(format!(
                    "key pose {k} has {} vertices, the rest pose has {n}",
                    p.len()
                )));
            }
            if let Some(i) = p.iter().position(|q| !q.iter().all(|c| c.is_finite())) {
                return Err(Error::Invalid(format!(
                    "key pose {k}: vertex {i} has a non-finite coordinate"
                )));
            }
        }
        let diag = bounding_box_diagonal(rest).max(f64::MIN_POSITIVE);
        let min_area2 = (1e-10 * diag * diag).powi(2);
        let mut tris = Vec::with_capacity(faces.len());
        let mut degenerate = 0;
        for t in faces {
            let e1 = sub(rest[t[1]], rest[t[0]]);
            let e2 = sub(rest[t[2]], rest[t[0]]);
            let nrm = cross(e1, e2);
            if dot(nrm, nrm) <= min_area2 || t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
                degenerate += 1;
            } else {
                tris.push(Tri { v: *t, e: [e1, e2] });
            }
        }

        // Components of the usable triangles (union-find).
        let mut parent: Vec<usize> = (0..n).collect();
        fn find(p: &mut [usize], mut i: usize) -> usize {
            while p[i] != i {
                p[i] = p[p[i]];
                i = p[i];
            }
            i
        }
        let mut used = vec![false; n];
        for t in &tris {
            for &i in &t.v {
                used[i] = true;
            }
            for j in 1..3 {
                let (a, b) = (find(&mut parent, t.v[0]), find(&mut parent, t.v[j]));
                if a != b {
                    parent[a.max(b)] = a.min(b);
                }
            }
        }
        let mut component = vec![usize::MAX; n];
        let mut root_comp = vec![usize::MAX; n];
        let mut component_size = Vec::new();
        let mut free_index = vec![usize::MAX; n];
        let mut free = 0;
        for i in 0..n {
            if !used[i] {
                continue;
            }
            let r = find(&mut parent, i);
            if root_comp[r] == usize::MAX {
                // The first vertex of each component is pinned: it removes the translation.
                root_comp[r] = component_size.len();
                component_size.push(0);
            } else {
                free_index[i] = free;
                free += 1;
            }
            component[i] = root_comp[r];
            component_size[root_comp[r]] += 1;
        }

        // Normal matrix: a graph Laplacian, every triangle edge counted once per triangle.
        let mut entries: Vec<(usize, usize, f64)> = Vec::with_capacity(9 * tris.len());
        for t in &tris {
            for (a, b) in [(0, 1), (1, 2), (2, 0)] {
                let (i, j) = (free_index[t.v[a]], free_index[t.v[b]]);
                if i != usize::MAX {
                    entries.push((i, i, 1.0));
                }
                if j != usize::MAX {
                    entries.push((j, j, 1.0));
                }
                if i != usize::MAX && j != usize::MAX {
                    entries.push((i, j, -1.0));
                    entries.push((j, i, -1.0));
                }
            }
        }
        entries.sort_unstable_by_key(|e| (e.1, e.0));
        let mut triplets: Vec<Triplet<usize, usize, f64>> = Vec::with_capacity(entries.len());
        for (i, j, v) in entries {
            match triplets.last_mut() {
                Some(t) if t.row == i && t.col == j => t.val += v,
                _ => triplets.push(Triplet::new(i, j, v)),
            }
        }
        let llt = if free > 0 {
            let a = SparseColMat::<usize, f64>::try_new_from_triplets(free, free, &triplets)
                .map_err(|e| Error::Numerical(format!("cannot build the Poisson matrix: {e:?}")))?;
            Some(crate::linalg::sparse_cholesky(
                a.as_ref(),
                "the Poisson matrix",
            )?)
        } else {
            None
        };

        // Per key: rotations and stretches of every triangle.
        let polar_of = |p: &[Point]| -> Vec<(Mat3, Mat3)> {
            tris.par_iter()
                .map(|t| {
                    let f = [p[t.v[0]], p[t.v[1]], p[t.v[2]]];
                    polar(deformation_gradient(t, f))
                })
                .collect()
        };
        let key0 = polar_of(keys[0]);
        let q0: Vec<Quat> = key0.iter().map(|(r, _)| Quat::from_matrix(r)).collect();
        let ncomp = component_size.len();
        let mut key_grads = Vec::with_capacity(keys.len());
        for (k, p) in keys.iter().enumerate() {
            let pk = if k == 0 { key0.clone() } else { polar_of(p) };
            let log_rel = pk
                .iter()
                .zip(&q0)
                .map(|((r, _), q)| (q.conj() * Quat::from_matrix(r)).log())
                .collect();
            let stretched = pk
                .iter()
                .zip(&tris)
                .map(|((_, s), t)| [mat_vec(s, t.e[0]), mat_vec(s, t.e[1])])
                .collect();
            let mut centroids = vec![[0.0; 3]; ncomp];
            for i in 0..n {
                if component[i] != usize::MAX {
                    for c in 0..3 {
                        centroids[component[i]][c] += p[i][c];
                    }
                }
            }
            for (c, &size) in centroids.iter_mut().zip(&component_size) {
                for x in c.iter_mut() {
                    *x /= size as f64;
                }
            }
            key_grads.push(KeyGradients {
                log_rel,
                stretched,
                centroids,
            });
        }
        Ok(RigidInterpolator {
            n,
            tris,
            keys: key_grads,
            key_positions: keys.iter().map(|p| p.to_vec()).collect(),
            component,
            component_size,
            free_index,
            free,
            llt,
            q0,
            degenerate,
        })
    }

    /// Key pose `k` as given (#V by 3).
    pub(crate) fn key(&self, k: usize) -> &[Point] {
        &self.key_positions[k]
    }

    /// Number of key poses K.
    pub fn key_count(&self) -> usize {
        self.keys.len()
    }

    /// Number of vertices #V.
    pub fn vertex_count(&self) -> usize {
        self.n
    }

    /// Triangles left out for a (near) zero rest area.
    pub fn degenerate_triangles(&self) -> usize {
        self.degenerate
    }

    /// The blended pose for `weights` (K weights summing to 1): #V by 3 positions.
    pub fn pose(&self, weights: &[f64]) -> Result<Vec<Point>> {
        check_weights(weights, self.keys.len())?;
        // Blended target edges of every triangle: T_t e1, T_t e2.
        let targets: Vec<[Point; 2]> = if self.tris.len() >= 4096 {
            (0..self.tris.len())
                .into_par_iter()
                .map(|t| self.target_edges(t, weights))
                .collect()
        } else {
            (0..self.tris.len())
                .map(|t| self.target_edges(t, weights))
                .collect()
        };
        let mut rhs = Mat::<f64>::zeros(self.free, 3);
        for (t, d) in self.tris.iter().zip(&targets) {
            // Edges (1,0) → e1, (2,0) → e2, (2,1) → e2 − e1, each as (head, tail, target).
            let d21 = sub(d[1], d[0]);
            for (a, b, e) in [(1, 0, d[0]), (2, 0, d[1]), (2, 1, d21)] {
                let (i, j) = (self.free_index[t.v[a]], self.free_index[t.v[b]]);
                for c in 0..3 {
                    if i != usize::MAX {
                        rhs[(i, c)] += e[c];
                    }
                    if j != usize::MAX {
                        rhs[(j, c)] -= e[c];
                    }
                }
            }
        }
        if let Some(llt) = &self.llt {
            crate::linalg::cholesky_solve_in_place(llt, rhs.as_mut());
        }
        let mut x = vec![[0.0; 3]; self.n];
        let ncomp = self.component_size.len();
        let mut sums = vec![[0.0; 3]; ncomp];
        for i in 0..self.n {
            let c = self.component[i];
            if c == usize::MAX {
                for (k, &w) in weights.iter().enumerate() {
                    for d in 0..3 {
                        x[i][d] += w * self.key_positions[k][i][d];
                    }
                }
                continue;
            }
            if self.free_index[i] != usize::MAX {
                for d in 0..3 {
                    x[i][d] = rhs[(self.free_index[i], d)];
                }
            }
            for d in 0..3 {
                sums[c][d] += x[i][d];
            }
        }
        // Translate each component onto the blend of its key centroids.
        let mut shift = vec![[0.0; 3]; ncomp];
        for c in 0..ncomp {
            let size = self.component_size[c] as f64;
            for d in 0..3 {
                let target: f64 = weights
                    .iter()
                    .zip(&self.keys)
                    .map(|(&w, k)| w * k.centroids[c][d])
                    .sum();
                shift[c][d] = target - sums[c][d] / size;
            }
        }
        for i in 0..self.n {
            let c = self.component[i];
            if c != usize::MAX {
                for d in 0..3 {
                    x[i][d] += shift[c][d];
                }
            }
        }
        Ok(x)
    }

    fn target_edges(&self, t: usize, weights: &[f64]) -> [Point; 2] {
        let mut l = [0.0; 3];
        let mut s = [[0.0; 3]; 2];
        for (k, &w) in self.keys.iter().zip(weights) {
            let lk = k.log_rel[t];
            let sk = k.stretched[t];
            for c in 0..3 {
                l[c] += w * lk[c];
                s[0][c] += w * sk[0][c];
                s[1][c] += w * sk[1][c];
            }
        }
        let r = (self.q0[t] * Quat::exp(l)).to_matrix();
        [mat_vec(&r, s[0]), mat_vec(&r, s[1])]
    }
}

/// Deformation gradient of triangle `t` to positions `f`: E_f E_rest⁻¹, with the frames
/// E = [e1, e2, n/√|n|] (n = e1 × e2), so that the third column scales like an edge.
fn deformation_gradient(t: &Tri, f: [Point; 3]) -> Mat3 {
    let frame = |e1: Point, e2: Point| -> Mat3 {
        let n = cross(e1, e2);
        let l = norm(n).sqrt();
        let n = if l > 0.0 {
            [n[0] / l, n[1] / l, n[2] / l]
        } else {
            [0.0; 3]
        };
        // Columns e1, e2, n.
        [
            [e1[0], e2[0], n[0]],
            [e1[1], e2[1], n[1]],
            [e1[2], e2[2], n[2]],
        ]
    };
    let rest = frame(t.e[0], t.e[1]);
    let def = frame(sub(f[1], f[0]), sub(f[2], f[0]));
    let inv = inverse(&rest).unwrap_or(IDENTITY);
    mat_mul(&def, &inv)
}

/// A pose of a [`Blender`]: positions and, for the shells method, how the solver got there.
#[derive(Clone, Debug)]
pub struct BlendedPose {
    /// #V by 3 positions.
    pub positions: Vec<Point>,
    /// Gauss-Newton iterations (0 for the linear and rigid methods).
    pub iterations: usize,
    /// E at the start and at the end of the solve (shells only).
    pub energy: Option<[f64; 2]>,
}

/// K key poses of one mesh, prepared once for blending by one method (the rigid and shells
/// methods factor their systems here, so each pose costs only its solve).
pub struct Blender {
    method: InterpMethod,
    keys: Vec<Vec<Point>>,
    rigid: Option<RigidInterpolator>,
    shells: Option<ShellInterpolator>,
}

impl Blender {
    /// Prepares blending of `keys` (K ≥ 1 poses, #V by 3 each) of the mesh (`rest` #V by 3,
    /// `faces` #F by 3) by `method`.
    ///
    /// Errors on no keys, a key of another vertex count, or what the interpolator refuses.
    pub fn new(
        rest: &[Point],
        faces: &[[usize; 3]],
        keys: &[&[Point]],
        method: InterpMethod,
    ) -> Result<Self> {
        if keys.is_empty() {
            return Err(Error::Invalid("no key poses given".into()));
        }
        if let Some((k, p)) = keys.iter().enumerate().find(|(_, p)| p.len() != rest.len()) {
            return Err(Error::Invalid(format!(
                "key pose {k} has {} vertices, the rest pose has {}",
                p.len(),
                rest.len()
            )));
        }
        let rigid = match method {
            InterpMethod::Rigid => Some(RigidInterpolator::new(rest, faces, keys)?),
            _ => None,
        };
        let shells = match method {
            InterpMethod::Shells => Some(ShellInterpolator::new(rest, faces, keys)?),
            _ => None,
        };
        Ok(Blender {
            method,
            keys: keys.iter().map(|p| p.to_vec()).collect(),
            rigid,
            shells,
        })
    }

    /// The method poses are blended with.
    pub fn method(&self) -> InterpMethod {
        self.method
    }

    /// Number of key poses K.
    pub fn key_count(&self) -> usize {
        self.keys.len()
    }

    /// The pose for `weights` (one per key, summing to 1; negative extrapolates).
    pub fn pose(&self, weights: &[f64]) -> Result<BlendedPose> {
        if let Some(s) = &self.shells {
            let p = s.pose(weights)?;
            return Ok(BlendedPose {
                positions: p.positions,
                iterations: p.iterations,
                energy: Some(p.energy),
            });
        }
        let positions = match &self.rigid {
            Some(r) => r.pose(weights)?,
            None => {
                let refs: Vec<&[Point]> = self.keys.iter().map(Vec::as_slice).collect();
                blend_linear(&refs, weights)?
            }
        };
        Ok(BlendedPose {
            positions,
            iterations: 0,
            energy: None,
        })
    }
}

/// Poses of a `.cager` sequence blended in shape space: key cages, their blend, and Φ.
pub struct PoseSpace {
    /// Frame indices of the keys.
    pub keys: Vec<usize>,
    pub method: InterpMethod,
    /// n by m coordinates of the rest mesh.
    pub phi: Mat<f64>,
    /// Rest mesh faces (the output connectivity).
    pub faces: Vec<[usize; 3]>,
    blender: Blender,
}

impl PoseSpace {
    /// Prepares blending of the cages of frames `keys` of `file` (computes Φ of the rest mesh).
    ///
    /// Errors on an unknown key frame or a cage the interpolator cannot use.
    pub fn new(file: &CagerFile, keys: &[usize], method: InterpMethod) -> Result<Self> {
        let phi = file.header.rest_coordinates()?;
        Self::with_coordinates(file, phi, keys, method)
    }

    /// As [`PoseSpace::new`] with Φ (n by m) already computed.
    pub fn with_coordinates(
        file: &CagerFile,
        phi: Mat<f64>,
        keys: &[usize],
        method: InterpMethod,
    ) -> Result<Self> {
        let h = &file.header;
        check_keys(keys, file.frame_count())?;
        if phi.nrows() != h.rest_mesh.vertices.len() || phi.ncols() != h.rest_cage.vertices.len() {
            return Err(Error::Invalid(format!(
                "coordinates are {} by {}, the file needs {} by {}",
                phi.nrows(),
                phi.ncols(),
                h.rest_mesh.vertices.len(),
                h.rest_cage.vertices.len()
            )));
        }
        let key_cages: Vec<Vec<Point>> = keys.iter().map(|&k| file.cage_f64(k)).collect();
        let refs: Vec<&[Point]> = key_cages.iter().map(Vec::as_slice).collect();
        let (rest, faces) = (&h.rest_cage.vertices, &h.rest_cage.faces);
        Ok(PoseSpace {
            keys: keys.to_vec(),
            method,
            phi,
            faces: h.rest_mesh.faces.clone(),
            blender: Blender::new(rest, faces, &refs, method)?,
        })
    }

    /// The blended cage for `weights` (one per key, summing to 1): m by 3.
    pub fn cage(&self, weights: &[f64]) -> Result<Vec<Point>> {
        Ok(self.blender.pose(weights)?.positions)
    }

    /// The blended mesh: Φ · [`PoseSpace::cage`] (n vertices, the rest mesh's faces).
    pub fn mesh(&self, weights: &[f64]) -> Result<TriMesh> {
        let c = self.cage(weights)?;
        Ok(TriMesh::new(
            apply_cage(self.phi.as_ref(), &c),
            self.faces.clone(),
        ))
    }
}

/// Weights of `steps` ≥ 2 evenly spaced in-betweens of two keys, both ends included:
/// step i has weights (1 − t_i, t_i) with t_i = i / (steps − 1).
pub fn inbetween_weights(steps: usize) -> Result<Vec<[f64; 2]>> {
    if steps < 2 {
        return Err(Error::Invalid(format!(
            "--steps {steps}: at least 2 steps are needed (both end frames are included)"
        )));
    }
    Ok((0..steps)
        .map(|i| {
            let t = i as f64 / (steps - 1) as f64;
            [1.0 - t, t]
        })
        .collect())
}

/// Writes the in-betweens of a two-key [`PoseSpace`] as `inbetween_NNNN.<ext>` in `out_dir`
/// (created if missing), each file atomically, streamed; `progress` gets (done, steps).
///
/// Returns the file names written, in order.
pub fn write_inbetweens(
    space: &PoseSpace,
    steps: usize,
    out_dir: &Path,
    ext: &str,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Vec<String>> {
    check_extension(ext)?;
    if space.keys.len() != 2 {
        return Err(Error::Invalid(format!(
            "in-betweens need exactly 2 keys, not {}",
            space.keys.len()
        )));
    }
    let weights = inbetween_weights(steps)?;
    std::fs::create_dir_all(out_dir).map_err(|e| Error::io(out_dir, e))?;
    let mut names = Vec::with_capacity(steps);
    for (i, w) in weights.iter().enumerate() {
        let name = format!("inbetween_{i:04}.{ext}");
        write_mesh(&out_dir.join(&name), &space.mesh(w)?)?;
        names.push(name);
        progress(i + 1, steps);
    }
    Ok(names)
}
