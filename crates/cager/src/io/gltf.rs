//! glTF 2.0 (`.gltf` with its buffers, `.glb`, either optionally `.gz`): animated meshes read as a
//! frame sequence, and sequences written as a GLB morph-target animation that any viewer plays.
//!
//! Reading merges the triangle primitives of every mesh node of the scene into one mesh (world
//! transforms of the node hierarchy applied) and evaluates, at any time t, the node TRS animation
//! (step, linear with slerp for rotations, cubic spline), morph-target weights and skinning
//! (JOINTS_0 / WEIGHTS_0, inverse bind matrices). The `gltf` crate parses and validates the JSON;
//! buffers, accessors and the GLB container are read here with every offset and count checked
//! against the data, so malformed files give an error, never a panic or a huge allocation.

use std::path::{Path, PathBuf};

use gltf::accessor::{DataType, Dimensions};
use gltf::animation::{Interpolation, Property};
use gltf::mesh::{Mode, Semantic};

use crate::{Error, Point, Result, TriMesh};

/// 4 × 4 matrix, row-major (`m[row][col]`), acting on column vectors.
pub(crate) type Mat4 = [[f64; 4]; 4];

pub(crate) const IDENTITY: Mat4 = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

/// True if `path` names a glTF file (`.gltf`, `.glb`, optionally `.gz`, any case).
pub(crate) fn is_gltf_path(path: &Path) -> bool {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    let base = name.strip_suffix(".gz").unwrap_or(&name);
    base.ends_with(".gltf") || base.ends_with(".glb")
}

/// True if `path` names a GLB to write (`.glb`, optionally `.gz`).
pub(crate) fn is_glb_output(path: &Path) -> bool {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    name.strip_suffix(".gz").unwrap_or(&name).ends_with(".glb")
}

/// A node's rest transform and morph weights.
#[derive(Clone, Debug)]
struct NodeRest {
    translation: [f64; 3],
    rotation: [f64; 4],
    scale: [f64; 3],
    /// The node's matrix when it was given as one (nodes with a matrix are not animated).
    matrix: Option<Mat4>,
    weights: Vec<f64>,
}

/// Skinning data of one primitive.
#[derive(Clone, Debug)]
struct Skin {
    /// #V by 4 indices into `joint_nodes`.
    joints: Vec<[usize; 4]>,
    /// #V by 4 weights.
    weights: Vec<[f64; 4]>,
    /// #J node index of each joint.
    joint_nodes: Vec<usize>,
    /// #J inverse bind matrices.
    inverse_bind: Vec<Mat4>,
}

/// One primitive of one mesh node, placed in the merged mesh at `offset`.
#[derive(Clone, Debug)]
struct Primitive {
    node: usize,
    offset: usize,
    /// The POSITION and indices accessors: meshes that take turns share them.
    base: (usize, Option<usize>),
    /// #V by 3 positions.
    positions: Vec<Point>,
    /// #T by #V by 3 displacements.
    targets: Vec<Vec<Point>>,
    skin: Option<Skin>,
}

/// One animation channel with its sampler's keyframes.
#[derive(Clone, Debug)]
struct Channel {
    node: usize,
    property: Property,
    interpolation: Interpolation,
    /// K keyframe times, non-decreasing.
    times: Vec<f64>,
    /// K (× 3 for cubic spline: in-tangent, value, out-tangent) by `width` values.
    values: Vec<f64>,
    width: usize,
}

/// A glTF scene with one of its animations, ready to be evaluated at any time.
///
/// * `faces`  #F by 3 triangles of the merged mesh (all primitives, vertex order: primitives in
///   scene traversal order, each in its accessor's order)
#[derive(Clone, Debug)]
pub struct GltfAnimation {
    path: PathBuf,
    pub faces: Vec<[usize; 3]>,
    vertex_count: usize,
    nodes: Vec<NodeRest>,
    /// (node, parent) in an order where parents come first.
    order: Vec<(usize, Option<usize>)>,
    primitives: Vec<Primitive>,
    channels: Vec<Channel>,
    /// The primitives are one mesh shown in turns (see [`takes_turns`]), not parts to merge.
    in_turns: bool,
    /// What was repaired while reading (e.g. skin weights that did not sum to 1), one line each,
    /// for the caller to show.
    pub warnings: Vec<String>,
}

impl GltfAnimation {
    /// Reads a `.gltf` (buffers from data: URIs or files beside it) or `.glb` file, optionally
    /// gzip-compressed, and prepares animation `animation` (default: the first; none: the rest
    /// pose only).
    ///
    /// Errors name the file and the element (accessor, node, primitive) that is malformed:
    /// bad GLB chunks, accessors outside their buffers, indices out of range, non-finite numbers,
    /// count mismatches, unsupported features (sparse accessors, non-triangle primitives).
    pub fn read(path: &Path, animation: Option<usize>) -> Result<GltfAnimation> {
        let data = super::read_maybe_gzipped(path)?;
        Self::parse(&data, path, animation)
    }

    /// Parses the bytes of a glTF / GLB file; `path` names it in errors and locates external
    /// buffers.
    pub fn parse(data: &[u8], path: &Path, animation: Option<usize>) -> Result<GltfAnimation> {
        let err = |m: String| Error::file(path, m);
        let (json, blob) = if data.starts_with(b"glTF") {
            split_glb(data).map_err(err)?
        } else {
            (data, None)
        };
        let doc = &parse_document(json).map_err(err)?;
        let raw: serde_json::Value =
            serde_json::from_slice(json).map_err(|e| err(format!("invalid glTF JSON: {e}")))?;
        let fallback = fallback_buffers(&raw);
        let (storage, sources) = load_buffers(doc, blob, path, &fallback)?;
        let buffers = buffer_slices(&storage, &sources, blob);
        let views = compressed_views(&raw, &buffers, path)?;
        let mut acc = Accessors {
            buffers: &buffers,
            views: &views,
            decoded: Default::default(),
            path,
        };
        acc.decoded = draco_accessors(&raw, doc, &acc)?;

        let nodes: Vec<NodeRest> = doc
            .nodes()
            .map(|n| {
                let (t, r, s) = n.transform().decomposed();
                let matrix = match n.transform() {
                    gltf::scene::Transform::Matrix { matrix } => Some(from_columns(&matrix)),
                    _ => None,
                };
                let weights = n
                    .weights()
                    .or_else(|| n.mesh().and_then(|m| m.weights()))
                    .map(|w| w.iter().map(|&x| f64::from(x)).collect())
                    .unwrap_or_default();
                NodeRest {
                    translation: t.map(f64::from),
                    rotation: r.map(f64::from),
                    scale: s.map(f64::from),
                    matrix,
                    weights,
                }
            })
            .collect();
        for (i, n) in nodes.iter().enumerate() {
            let all = n.translation.iter().chain(&n.rotation).chain(&n.scale);
            if !all.chain(&n.weights).all(|x| x.is_finite())
                || n.matrix
                    .is_some_and(|m| !m.iter().flatten().all(|x| x.is_finite()))
            {
                return Err(err(format!(
                    "node {i} has a non-finite transform or weight"
                )));
            }
        }

        // Scene traversal: parents before children; a node reached twice is a malformed graph.
        let roots: Vec<usize> = match doc.default_scene().or_else(|| doc.scenes().next()) {
            Some(s) => s.nodes().map(|n| n.index()).collect(),
            None => {
                let mut is_child = vec![false; nodes.len()];
                for n in doc.nodes() {
                    for c in n.children() {
                        is_child[c.index()] = true;
                    }
                }
                (0..nodes.len()).filter(|&i| !is_child[i]).collect()
            }
        };
        let mut order = Vec::new();
        let mut seen = vec![false; nodes.len()];
        let mut stack: Vec<(usize, Option<usize>)> =
            roots.iter().rev().map(|&r| (r, None)).collect();
        while let Some((n, parent)) = stack.pop() {
            if std::mem::replace(&mut seen[n], true) {
                return Err(err(format!(
                    "node {n} is reached twice in the scene graph (a cycle or a shared child)"
                )));
            }
            order.push((n, parent));
            if let Some(node) = doc.nodes().nth(n) {
                let children: Vec<usize> = node.children().map(|c| c.index()).collect();
                stack.extend(children.into_iter().rev().map(|c| (c, Some(n))));
            }
        }

        let mut primitives = Vec::new();
        let mut warnings = Vec::new();
        let mut faces = Vec::new();
        let mut offset = 0usize;
        for &(n, _) in &order {
            let Some(node) = doc.nodes().nth(n) else {
                continue;
            };
            let Some(mesh) = node.mesh() else { continue };
            let skin = node.skin();
            for prim in mesh.primitives() {
                let what = format!("mesh {} primitive {}", mesh.index(), prim.index());
                if prim.mode() != Mode::Triangles {
                    return Err(err(format!(
                        "{what}: mode {:?} is not supported, only triangles",
                        prim.mode()
                    )));
                }
                let pos = prim
                    .get(&Semantic::Positions)
                    .ok_or_else(|| err(format!("{what} has no POSITION attribute")))?;
                let positions = acc.points(&pos, &format!("{what} POSITION"))?;
                let nv = positions.len();
                let indices: Vec<usize> = match prim.indices() {
                    Some(a) => acc.indices(&a, nv, &format!("{what} indices"))?,
                    None => (0..nv).collect(),
                };
                if !indices.chunks_exact(3).remainder().is_empty() {
                    return Err(err(format!(
                        "{what}: {} indices is not a multiple of 3",
                        indices.len()
                    )));
                }
                faces.extend(
                    indices
                        .chunks_exact(3)
                        .map(|t| [t[0] + offset, t[1] + offset, t[2] + offset]),
                );
                let mut targets = Vec::new();
                for (ti, t) in prim.morph_targets().enumerate() {
                    let d = match t.positions() {
                        Some(a) => acc.points(&a, &format!("{what} morph target {ti} POSITION"))?,
                        None => vec![[0.0; 3]; nv],
                    };
                    if d.len() != nv {
                        return Err(err(format!(
                            "{what} morph target {ti} has {} positions, the primitive has {nv}",
                            d.len()
                        )));
                    }
                    targets.push(d);
                }
                let w = &nodes[n].weights;
                if !targets.is_empty() && !w.is_empty() && w.len() != targets.len() {
                    return Err(err(format!(
                        "node {n}: {} morph weights for {} morph targets of {what}",
                        w.len(),
                        targets.len()
                    )));
                }
                let skin = match (&skin, prim.get(&Semantic::Joints(0))) {
                    (Some(s), Some(ja)) => {
                        let wa = prim
                            .get(&Semantic::Weights(0))
                            .ok_or_else(|| err(format!("{what} has JOINTS_0 but no WEIGHTS_0")))?;
                        let joint_nodes: Vec<usize> = s.joints().map(|j| j.index()).collect();
                        let jw = format!("{what} JOINTS_0");
                        let joints = acc.vec4(&ja, nv, &jw)?;
                        let mut ji = Vec::with_capacity(nv);
                        for (v, j) in joints.iter().enumerate() {
                            let mut out = [0usize; 4];
                            for (o, &x) in out.iter_mut().zip(j) {
                                if x < 0.0 || x >= joint_nodes.len() as f64 || x.fract() != 0.0 {
                                    return Err(err(format!(
                                        "{jw}: vertex {v} refers to joint {x}, but skin {} has {} joints",
                                        s.index(),
                                        joint_nodes.len()
                                    )));
                                }
                                *o = x as usize;
                            }
                            ji.push(out);
                        }
                        let mut weights = acc.vec4(&wa, nv, &format!("{what} WEIGHTS_0"))?;
                        warnings.extend(
                            normalise_weights(&mut weights)
                                .map(|m| format!("{what} WEIGHTS_0: {m}")),
                        );
                        let inverse_bind = match s.inverse_bind_matrices() {
                            Some(a) => {
                                let w = format!("skin {} inverse bind matrices", s.index());
                                let m = acc.values(&a, &w)?;
                                if a.dimensions() != Dimensions::Mat4
                                    || a.count() < joint_nodes.len()
                                {
                                    return Err(err(format!(
                                        "{w}: expected {} MAT4 elements, got {} {:?}",
                                        joint_nodes.len(),
                                        a.count(),
                                        a.dimensions()
                                    )));
                                }
                                m.chunks_exact(16).map(from_column_slice).collect()
                            }
                            None => vec![IDENTITY; joint_nodes.len()],
                        };
                        Some(Skin {
                            joints: ji,
                            weights,
                            joint_nodes,
                            inverse_bind,
                        })
                    }
                    _ => None,
                };
                primitives.push(Primitive {
                    node: n,
                    offset,
                    base: (pos.index(), prim.indices().map(|a| a.index())),
                    positions,
                    targets,
                    skin,
                });
                offset += nv;
            }
        }
        if offset == 0 {
            return Err(err("no triangle mesh in the scene".into()));
        }

        let mut channels = Vec::new();
        let chosen = animation.unwrap_or(0);
        let count = doc.animations().count();
        if animation.is_some() && chosen >= count {
            return Err(err(format!(
                "animation {chosen} does not exist: the file has {count}"
            )));
        }
        if let Some(anim) = doc.animations().nth(chosen) {
            for (ci, ch) in anim.channels().enumerate() {
                let what = format!("animation {chosen} channel {ci}");
                let s = ch.sampler();
                let times = acc.values(&s.input(), &format!("{what} input"))?;
                if times.windows(2).any(|w| w[1] < w[0]) {
                    return Err(err(format!("{what}: keyframe times are not increasing")));
                }
                let values = acc.values(&s.output(), &format!("{what} output"))?;
                let per_key = if s.interpolation() == Interpolation::CubicSpline {
                    3
                } else {
                    1
                };
                let node = ch.target().node().index();
                let property = ch.target().property();
                let width = match property {
                    Property::Translation | Property::Scale => 3,
                    Property::Rotation => 4,
                    Property::MorphTargetWeights => primitives
                        .iter()
                        .find(|p| p.node == node)
                        .map_or(0, |p| p.targets.len()),
                };
                if times.is_empty() || width == 0 || values.len() != times.len() * per_key * width {
                    return Err(err(format!(
                        "{what}: {} output values for {} keyframes of width {width} ({:?}, {:?})",
                        values.len(),
                        times.len(),
                        property,
                        s.interpolation()
                    )));
                }
                channels.push(Channel {
                    node,
                    property,
                    interpolation: s.interpolation(),
                    times,
                    values,
                    width,
                });
            }
        }
        let in_turns = takes_turns(&primitives, &channels);
        let mut vertex_count = offset;
        if in_turns {
            vertex_count = primitives[0].positions.len();
            faces.truncate(faces.len() / primitives.len());
            primitives.iter_mut().for_each(|p| p.offset = 0);
        }
        Ok(GltfAnimation {
            path: path.to_path_buf(),
            faces,
            vertex_count,
            nodes,
            order,
            primitives,
            channels,
            in_turns,
            warnings,
        })
    }

    /// Vertices of the merged mesh.
    pub fn vertex_count(&self) -> usize {
        self.vertex_count
    }

    /// The frame times (seconds): the union of every channel's keyframe times, or, with `fps`,
    /// every 1 / fps from the first keyframe to the last. A file without animation has one
    /// frame, its rest pose, at t = 0.
    pub fn sample_times(&self, fps: Option<f64>) -> Result<Vec<f64>> {
        let mut keys: Vec<f64> = self
            .channels
            .iter()
            .flat_map(|c| c.times.iter().copied())
            .collect();
        keys.sort_by(f64::total_cmp);
        keys.dedup();
        let (Some(&lo), Some(&hi)) = (keys.first(), keys.last()) else {
            return Ok(vec![0.0]);
        };
        let max = super::max_frames()?;
        let too_many = |what: String| {
            Error::file(
                &self.path,
                format!(
                    "{what}, more than the limit of {max} frames (raise it with the environment \
                     variable CAGER_MAX_FRAMES)"
                ),
            )
        };
        match fps {
            None if keys.len() as u64 > max => {
                Err(too_many(format!("{} distinct keyframe times", keys.len())))
            }
            None => Ok(keys),
            Some(f) if f.is_finite() && f > 0.0 => {
                // Counted before anything is allocated for the frames.
                let n = ((hi - lo) * f + 1e-9).floor();
                if n.is_nan() || n >= max as f64 {
                    return Err(too_many(format!(
                        "{:.3} s at {f} fps is {n} frames",
                        hi - lo
                    )));
                }
                Ok((0..=n as usize).map(|k| lo + k as f64 / f).collect())
            }
            Some(f) => Err(Error::Invalid(format!("frame rate {f} must be positive"))),
        }
    }

    /// The merged mesh at time `t` (seconds): #V by 3 world positions and the faces.
    pub fn evaluate(&self, t: f64) -> Result<TriMesh> {
        let mut local = self.nodes.clone();
        let mut animated = vec![false; local.len()];
        for c in &self.channels {
            let v = c.sample(t);
            let n = &mut local[c.node];
            animated[c.node] |= c.property != Property::MorphTargetWeights;
            match c.property {
                Property::Translation => n.translation = [v[0], v[1], v[2]],
                Property::Rotation => n.rotation = normalize4([v[0], v[1], v[2], v[3]]),
                Property::Scale => n.scale = [v[0], v[1], v[2]],
                Property::MorphTargetWeights => n.weights = v,
            }
        }
        let mut world = vec![IDENTITY; local.len()];
        for &(n, parent) in &self.order {
            let l = match local[n].matrix {
                Some(m) if !animated[n] => m,
                _ => trs(local[n].translation, local[n].rotation, local[n].scale),
            };
            world[n] = match parent {
                Some(p) => mul(&world[p], &l),
                None => l,
            };
        }
        let mut out = vec![[0.0; 3]; self.vertex_count];
        let mut shown = self.primitives.iter().collect::<Vec<_>>();
        if self.in_turns {
            shown.retain(|p| det3(&world[p.node]) != 0.0);
            if shown.len() != 1 {
                return Err(Error::file(
                    &self.path,
                    format!(
                        "at t = {t} s, {} of the {} meshes that take turns (one base mesh, \
                         nodes shown by a stepped scale) are shown; expected exactly one",
                        shown.len(),
                        self.primitives.len()
                    ),
                ));
            }
        }
        for p in shown {
            let w = &local[p.node].weights;
            let joint_mats: Vec<Mat4> = p.skin.as_ref().map_or_else(Vec::new, |s| {
                s.joint_nodes
                    .iter()
                    .zip(&s.inverse_bind)
                    .map(|(&j, ibm)| mul(&world[j], ibm))
                    .collect()
            });
            // Only targets with a non-zero weight: a per-frame morph animation has one or two.
            let active: Vec<(&Vec<Point>, f64)> = p
                .targets
                .iter()
                .zip(w)
                .filter(|(_, &wt)| wt != 0.0)
                .map(|(d, &wt)| (d, wt))
                .collect();
            for (v, &x0) in p.positions.iter().enumerate() {
                let mut x = x0;
                for &(d, wt) in &active {
                    for k in 0..3 {
                        x[k] += wt * d[v][k];
                    }
                }
                out[p.offset + v] = match &p.skin {
                    Some(s) => {
                        let mut acc = [0.0; 3];
                        for (&j, &wt) in s.joints[v].iter().zip(&s.weights[v]) {
                            if wt != 0.0 {
                                let y = transform(&joint_mats[j], x);
                                for k in 0..3 {
                                    acc[k] += wt * y[k];
                                }
                            }
                        }
                        acc
                    }
                    None => transform(&world[p.node], x),
                };
            }
        }
        Ok(TriMesh::new(out, self.faces.clone()))
    }
}

impl Channel {
    /// The channel's `width` values at time `t` (clamped to the keyframe range).
    fn sample(&self, t: f64) -> Vec<f64> {
        let w = self.width;
        let cubic = self.interpolation == Interpolation::CubicSpline;
        let per_key = if cubic { 3 } else { 1 };
        // Value element of keyframe k (the middle one of a cubic spline's three).
        let value = |k: usize| {
            let at = (k * per_key + usize::from(cubic)) * w;
            &self.values[at..at + w]
        };
        let last = self.times.len() - 1;
        if t <= self.times[0] {
            return value(0).to_vec();
        }
        if t >= self.times[last] {
            return value(last).to_vec();
        }
        let k = self.times.partition_point(|&x| x <= t) - 1;
        let td = self.times[k + 1] - self.times[k];
        let s = if td > 0.0 {
            (t - self.times[k]) / td
        } else {
            0.0
        };
        let (a, b) = (value(k), value(k + 1));
        match self.interpolation {
            Interpolation::Step => a.to_vec(),
            Interpolation::Linear if self.property == Property::Rotation => {
                slerp([a[0], a[1], a[2], a[3]], [b[0], b[1], b[2], b[3]], s).to_vec()
            }
            Interpolation::Linear => a.iter().zip(b).map(|(x, y)| x + s * (y - x)).collect(),
            Interpolation::CubicSpline => {
                let out_tangent = &self.values[(k * 3 + 2) * w..(k * 3 + 3) * w];
                let in_tangent = &self.values[(k + 1) * 3 * w..((k + 1) * 3 + 1) * w];
                let (s2, s3) = (s * s, s * s * s);
                let h = [
                    2.0 * s3 - 3.0 * s2 + 1.0,
                    s3 - 2.0 * s2 + s,
                    -2.0 * s3 + 3.0 * s2,
                    s3 - s2,
                ];
                let v: Vec<f64> = (0..w)
                    .map(|i| {
                        h[0] * a[i]
                            + h[1] * td * out_tangent[i]
                            + h[2] * b[i]
                            + h[3] * td * in_tangent[i]
                    })
                    .collect();
                if self.property == Property::Rotation {
                    normalize4([v[0], v[1], v[2], v[3]]).to_vec()
                } else {
                    v
                }
            }
        }
    }
}

/// Whether the primitives are one mesh shown in turns, as cager writes a GLB of more frames than
/// one mesh holds: every primitive on its own node, all with the same POSITION and indices
/// accessors, each node's visibility keyed by a stepped scale (0 hides it). Each frame then has
/// the vertices of the one node shown, not the parts side by side.
fn takes_turns(primitives: &[Primitive], channels: &[Channel]) -> bool {
    let stepped_scale = |node| {
        channels.iter().any(|c| {
            c.node == node
                && c.property == Property::Scale
                && c.interpolation == Interpolation::Step
        })
    };
    let mut nodes: Vec<usize> = primitives.iter().map(|p| p.node).collect();
    nodes.sort_unstable();
    nodes.dedup();
    primitives.len() > 1
        && nodes.len() == primitives.len()
        && primitives
            .iter()
            .all(|p| p.base == primitives[0].base && stepped_scale(p.node))
}

/// Determinant of a transform's linear part (0 for a node scaled to nothing).
fn det3(m: &Mat4) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// Extensions a file may require that cager reads: quantized attributes are read as the
/// normalised / integer accessors they are; meshopt streams are decoded (feature `meshopt`),
/// Draco-compressed primitives too (feature `draco`).
const READ_EXTENSIONS: &[&str] = &[
    "KHR_mesh_quantization",
    #[cfg(feature = "meshopt")]
    super::meshopt::EXT,
    #[cfg(feature = "draco")]
    super::draco::EXT,
];

/// Parses and validates the glTF JSON (every index in range, required fields present). The
/// `min` / `max` of POSITION accessors, required by the specification but missing from many
/// exported files and never used here, are not insisted on; nor is an accessor's buffer view
/// (optional in the specification: the accessor is then zeros, plus its sparse values).
fn parse_document(json: &[u8]) -> std::result::Result<gltf::Document, String> {
    use gltf::json::validation::{Error as V, Validate};
    let root: gltf::json::Root =
        gltf::json::deserialize::from_slice(json).map_err(|e| format!("invalid glTF JSON: {e}"))?;
    if let Some(e) = root
        .extensions_required
        .iter()
        .find_map(|e| refused_extension(e))
    {
        return Err(e);
    }
    // gltf-json 1.4 looks a primitive's POSITION accessor up before checking its index (and
    // panics on a missing one): check those indices first.
    for (i, mesh) in root.meshes.iter().enumerate() {
        for (j, prim) in mesh.primitives.iter().enumerate() {
            let pos = gltf::json::validation::Checked::Valid(gltf::json::mesh::Semantic::Positions);
            if let Some(a) = prim.attributes.get(&pos) {
                if a.value() >= root.accessors.len() {
                    return Err(format!(
                        "invalid glTF: meshes[{i}].primitives[{j}].attributes.POSITION: accessor {} does not exist (the file has {})",
                        a.value(),
                        root.accessors.len()
                    ));
                }
            }
        }
    }
    let mut errors = Vec::new();
    let mut report = |path: &dyn Fn() -> gltf::json::Path, e: V| {
        let p = path();
        let p = p.as_str();
        let bounds = p.ends_with(".min") || p.ends_with(".max");
        let read = p.starts_with("extensionsRequired[")
            && READ_EXTENSIONS
                .iter()
                .any(|x| p.ends_with(&format!("\"{x}\"")));
        // An accessor without a buffer view is zeros (plus its sparse values, if any).
        let zeros = p.starts_with("accessors[") && p.ends_with("].bufferView");
        if !((bounds || zeros) && matches!(e, V::Missing) || read && matches!(e, V::Unsupported)) {
            errors.push(format!("{p}: {e}"));
        }
    };
    root.validate(&root, gltf::json::Path::new, &mut report);
    // gltf-json 1.4 does not validate animation channel targets (their node index and path),
    // which the gltf crate then unwraps: validate them here.
    for (i, anim) in root.animations.iter().enumerate() {
        for (c, ch) in anim.channels.iter().enumerate() {
            let path = || {
                gltf::json::Path::new()
                    .field("animations")
                    .index(i)
                    .field("channels")
                    .index(c)
                    .field("target")
            };
            ch.target.validate(&root, path, &mut report);
        }
    }
    if errors.is_empty() {
        Ok(gltf::Document::from_json_without_validation(root))
    } else {
        Err(format!("invalid glTF: {}", errors.join("; ")))
    }
}

/// Splits a GLB into its JSON chunk and optional BIN chunk, checking every length.
fn split_glb(data: &[u8]) -> std::result::Result<(&[u8], Option<&[u8]>), String> {
    let u32_at = |i: usize| -> Option<u32> {
        data.get(i..i + 4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    };
    let (Some(version), Some(length)) = (u32_at(4), u32_at(8)) else {
        return Err(format!(
            "truncated GLB: {} bytes, the header has 12",
            data.len()
        ));
    };
    if version != 2 {
        return Err(format!("unsupported GLB version {version}, expected 2"));
    }
    if length as usize > data.len() || length < 20 {
        return Err(format!(
            "the GLB header gives a length of {length} bytes, the file has {} (truncated?)",
            data.len()
        ));
    }
    let data = &data[..length as usize];
    let mut chunks = Vec::new();
    let mut at = 12usize;
    while at < data.len() {
        let (Some(len), Some(kind)) = (u32_at(at), data.get(at + 4..at + 8)) else {
            return Err(format!("truncated GLB chunk header at byte {at}"));
        };
        let start = at + 8;
        let end = start
            .checked_add(len as usize)
            .filter(|&e| e <= data.len())
            .ok_or_else(|| {
                format!(
                    "GLB chunk {:?} at byte {at} declares {len} bytes, only {} remain",
                    String::from_utf8_lossy(kind),
                    data.len() - start
                )
            })?;
        chunks.push((kind, &data[start..end]));
        at = (end + 3) & !3;
    }
    match chunks.as_slice() {
        [(k, json), rest @ ..] if *k == b"JSON" => {
            let bin = rest.iter().find(|(k, _)| *k == b"BIN\0").map(|(_, b)| *b);
            Ok((json, bin))
        }
        _ => Err("the first GLB chunk is not JSON".into()),
    }
}

/// The message refusing a required extension that cager cannot read, with how to convert.
fn refused_extension(name: &str) -> Option<String> {
    match name {
        #[cfg(not(feature = "draco"))]
        "KHR_draco_mesh_compression" => Some(
            "the meshes are Draco-compressed (KHR_draco_mesh_compression) and this build of cager has \
             no Draco decoder (feature `draco`): rebuild with it, or decompress first, e.g. `gltf-transform cp in.glb out.glb` (it decodes Draco and writes plain \
             accessors), `gltfpack -i in.glb -o out.glb -c` (meshopt, which cager reads) or a Blender \
             import and export without compression"
                .into(),
        ),
        #[cfg(not(feature = "meshopt"))]
        "EXT_meshopt_compression" => Some(
            "EXT_meshopt_compression: this build of cager has no meshopt decoder (feature `meshopt`): \
             rebuild with it, or decompress with `gltfpack -i in.glb -o out.glb` (without -c)"
                .into(),
        ),
        _ => None,
    }
}

/// Buffers standing in for `EXT_meshopt_compression` data (none without the `meshopt` feature).
fn fallback_buffers(_json: &serde_json::Value) -> Vec<usize> {
    #[cfg(feature = "meshopt")]
    return super::meshopt::fallback_buffers(_json);
    #[cfg(not(feature = "meshopt"))]
    Vec::new()
}

/// Decoded `EXT_meshopt_compression` buffer views by index (none without the `meshopt` feature).
fn compressed_views(
    _json: &serde_json::Value,
    _buffers: &[&[u8]],
    _path: &Path,
) -> Result<std::collections::HashMap<usize, Vec<u8>>> {
    #[cfg(feature = "meshopt")]
    return super::meshopt::decode_views(_json, _buffers, _path);
    #[cfg(not(feature = "meshopt"))]
    Ok(std::collections::HashMap::new())
}

/// Accessors decoded from `KHR_draco_mesh_compression` streams, as packed bytes by accessor
/// index (none without the `draco` feature).
fn draco_accessors(
    _json: &serde_json::Value,
    _doc: &gltf::Document,
    _acc: &Accessors,
) -> Result<std::collections::HashMap<usize, Vec<u8>>> {
    #[cfg(feature = "draco")]
    return super::draco::decode_accessors(_json, _doc, _acc);
    #[cfg(not(feature = "draco"))]
    Ok(std::collections::HashMap::new())
}

/// Where one buffer's bytes are: the GLB's BIN chunk, an entry of the owned storage, or none
/// (an `EXT_meshopt_compression` fallback buffer, which only stands in for compressed data).
enum BufferSource {
    Bin,
    Owned(usize),
    Empty,
}

/// The bytes of every buffer: the GLB's BIN chunk, a base64 data: URI, or a file beside `path`
/// (see [`external_buffer`]). Each distinct source is held once, however many buffers share it;
/// the `fallback` buffers are left empty.
///
/// Returns the owned storage (data: URIs and files) and, per buffer, where its bytes are; see
/// [`buffer_slices`].
fn load_buffers(
    doc: &gltf::Document,
    blob: Option<&[u8]>,
    path: &Path,
    fallback: &[usize],
) -> Result<(Vec<Vec<u8>>, Vec<BufferSource>)> {
    use base64::Engine;
    let err = |m: String| Error::file(path, m);
    let mut storage: Vec<Vec<u8>> = Vec::new();
    let mut files: std::collections::HashMap<PathBuf, usize> = Default::default();
    let mut sources = Vec::new();
    for b in doc.buffers() {
        if fallback.contains(&b.index()) && matches!(b.source(), gltf::buffer::Source::Bin) {
            sources.push(BufferSource::Empty);
            continue;
        }
        let source = match b.source() {
            gltf::buffer::Source::Bin => {
                if blob.is_none() {
                    return Err(err(format!(
                        "buffer {} refers to a GLB binary chunk that is missing",
                        b.index()
                    )));
                }
                BufferSource::Bin
            }
            gltf::buffer::Source::Uri(uri) if uri.starts_with("data:") => {
                let payload = uri.split_once(";base64,").map(|(_, p)| p).ok_or_else(|| {
                    err(format!(
                        "buffer {}: only base64 data: URIs are supported",
                        b.index()
                    ))
                })?;
                storage.push(
                    base64::engine::general_purpose::STANDARD
                        .decode(payload)
                        .map_err(|e| err(format!("buffer {}: bad base64 data: {e}", b.index())))?,
                );
                BufferSource::Owned(storage.len() - 1)
            }
            gltf::buffer::Source::Uri(uri) => {
                let file = external_buffer(path, b.index(), uri, b.length())?;
                match files.get(&file) {
                    Some(&i) => BufferSource::Owned(i),
                    None => {
                        storage.push(read_buffer_file(&file, b.length())?);
                        files.insert(file, storage.len() - 1);
                        BufferSource::Owned(storage.len() - 1)
                    }
                }
            }
        };
        let len = match source {
            BufferSource::Bin => blob.map_or(0, <[u8]>::len),
            BufferSource::Owned(i) => storage[i].len(),
            BufferSource::Empty => 0,
        };
        if len < b.length() {
            return Err(err(format!(
                "buffer {} declares {} bytes but has {len} (truncated?)",
                b.index(),
                b.length(),
            )));
        }
        sources.push(source);
    }
    Ok((storage, sources))
}

/// The bytes of each buffer, borrowed from the BIN chunk or the storage of [`load_buffers`].
fn buffer_slices<'a>(
    storage: &'a [Vec<u8>],
    sources: &[BufferSource],
    blob: Option<&'a [u8]>,
) -> Vec<&'a [u8]> {
    sources
        .iter()
        .map(|s| match s {
            BufferSource::Bin => blob.unwrap_or_default(),
            BufferSource::Owned(i) => storage[*i].as_slice(),
            BufferSource::Empty => &[],
        })
        .collect()
}

/// The file that buffer `index`'s `uri` names, checked before anything is read: a relative
/// path (percent-encoded or not) to a regular file in the glTF's folder or below it (after
/// resolving symbolic links), at least `length` bytes long. Absolute paths, `..`, URI schemes,
/// devices and pipes are refused: a downloaded glTF must not make the reader open other files.
fn external_buffer(gltf: &Path, index: usize, uri: &str, length: usize) -> Result<PathBuf> {
    let err = |m: String| Error::file(gltf, format!("buffer {index}: URI {uri:?} {m}"));
    let rel = percent_decode(uri).ok_or_else(|| err("has a bad percent escape".into()))?;
    if rel.contains(':') {
        return Err(err(
            "has a scheme or drive: only data: URIs and relative file paths are supported".into(),
        ));
    }
    if rel.starts_with(['/', '\\']) || rel.contains('\0') {
        return Err(err(
            "is absolute: buffer files must lie beside the glTF".into()
        ));
    }
    if rel.split(['/', '\\']).any(|c| c == "..") {
        return Err(err("leaves the glTF's folder ('..')".into()));
    }
    let dir = match gltf.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let file = dir.join(&rel);
    let canon = std::fs::canonicalize(&file).map_err(|e| Error::io(&file, e))?;
    let canon_dir = std::fs::canonicalize(dir).map_err(|e| Error::io(dir, e))?;
    if !canon.starts_with(&canon_dir) {
        return Err(err(format!(
            "resolves to {}, outside the glTF's folder",
            canon.display()
        )));
    }
    let meta = std::fs::metadata(&canon).map_err(|e| Error::io(&canon, e))?;
    if !meta.is_file() {
        return Err(err("is not a regular file".into()));
    }
    if meta.len() < length as u64 {
        return Err(err(format!(
            "is a {}-byte file, the buffer declares {length} bytes (truncated?)",
            meta.len()
        )));
    }
    Ok(canon)
}

/// `%XX` escapes of a URI decoded (RFC 3986); `None` for a bad escape or non-UTF-8 result.
fn percent_decode(uri: &str) -> Option<String> {
    let b = uri.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = std::str::from_utf8(b.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// An external buffer: at most the `len` bytes it declares, and only from a regular file (a URI
/// naming a device such as `/dev/zero` or a FIFO would otherwise be read without end).
fn read_buffer_file(file: &Path, len: usize) -> Result<Vec<u8>> {
    use std::io::Read;
    let f = std::fs::File::open(file).map_err(|e| Error::io(file, e))?;
    let size = f.metadata().map_err(|e| Error::io(file, e))?;
    if !size.is_file() {
        return Err(Error::file(file, "glTF buffer: not a regular file"));
    }
    let mut data = Vec::with_capacity(len.min(usize::try_from(size.len()).unwrap_or(len)));
    f.take(len as u64)
        .read_to_end(&mut data)
        .map_err(|e| Error::io(file, e))?;
    Ok(data)
}

/// Reads accessors out of the loaded buffers, checking bounds and values.
pub(super) struct Accessors<'a> {
    buffers: &'a [&'a [u8]],
    /// Decoded bytes of compressed buffer views, by view index (they replace the view's bytes).
    views: &'a std::collections::HashMap<usize, Vec<u8>>,
    /// Accessors decoded from a Draco stream, packed in their own type, by accessor index (they
    /// replace the accessor's buffer view, which the extension leaves out).
    decoded: std::collections::HashMap<usize, Vec<u8>>,
    path: &'a Path,
}

impl Accessors<'_> {
    pub(super) fn err(&self, m: String) -> Error {
        Error::file(self.path, m)
    }

    /// All components of accessor `a`, count × components, as f64 (normalised integers mapped
    /// to [0, 1] / [-1, 1]), sparse substitutions applied; `what` names it in errors.
    fn values(&self, a: &gltf::Accessor, what: &str) -> Result<Vec<f64>> {
        let mut out = self.dense_values(a, what)?;
        if let Some(sparse) = a.sparse() {
            self.apply_sparse(
                a,
                &sparse,
                &mut out,
                &format!("{what} (accessor {}) sparse", a.index()),
            )?;
        }
        Ok(out)
    }

    /// The bytes of buffer view `view`: decoded when it was compressed.
    pub(super) fn view_bytes(&self, view: &gltf::buffer::View, what: &str) -> Result<&[u8]> {
        if let Some(d) = self.views.get(&view.index()) {
            return Ok(d);
        }
        let buffer = self
            .buffers
            .get(view.buffer().index())
            .ok_or_else(|| self.err(format!("{what}: buffer {} missing", view.buffer().index())))?;
        view.offset()
            .checked_add(view.length())
            .and_then(|end| buffer.get(view.offset()..end))
            .ok_or_else(|| {
                self.err(format!(
                    "{what}: buffer view {} (bytes {}..+{}) lies outside buffer {} ({} bytes)",
                    view.index(),
                    view.offset(),
                    view.length(),
                    view.buffer().index(),
                    buffer.len()
                ))
            })
    }

    /// Writes the `sparse.count()` substituted elements of `a` into `out` (count × components).
    fn apply_sparse(
        &self,
        a: &gltf::Accessor,
        sparse: &gltf::accessor::sparse::Sparse,
        out: &mut [f64],
        what: &str,
    ) -> Result<()> {
        use gltf::accessor::sparse::IndexType;
        let n = sparse.count();
        let comps = a.dimensions().multiplicity();
        let size = a.data_type().size();
        if n > a.count() {
            return Err(self.err(format!(
                "{what}: {n} substitutions for {} elements",
                a.count()
            )));
        }
        let idx = sparse.indices();
        let isize = match idx.index_type() {
            IndexType::U8 => 1,
            IndexType::U16 => 2,
            IndexType::U32 => 4,
        };
        let slice = |bytes: &'_ [u8], offset: usize, len: usize, part: &str| -> Result<Vec<u8>> {
            offset
                .checked_add(len)
                .and_then(|end| bytes.get(offset..end))
                .map(<[u8]>::to_vec)
                .ok_or_else(|| {
                    self.err(format!(
                        "{what}: {part} ({len} bytes at offset {offset}) run past their buffer view ({} bytes)",
                        bytes.len()
                    ))
                })
        };
        let ib = slice(
            self.view_bytes(&idx.view(), what)?,
            idx.offset(),
            n * isize,
            "indices",
        )?;
        let vals = sparse.values();
        let elem = comps * size;
        let vb = slice(
            self.view_bytes(&vals.view(), what)?,
            vals.offset(),
            n * elem,
            "values",
        )?;
        let norm = a.normalized();
        for (k, (i, v)) in ib
            .chunks_exact(isize)
            .zip(vb.chunks_exact(elem))
            .enumerate()
        {
            let i = match *i {
                [b] => usize::from(b),
                [b0, b1] => usize::from(u16::from_le_bytes([b0, b1])),
                [b0, b1, b2, b3] => u32::from_le_bytes([b0, b1, b2, b3]) as usize,
                _ => unreachable!("index sizes are 1, 2 or 4"),
            };
            if i >= a.count() {
                return Err(self.err(format!(
                    "{what}: substitution {k} targets element {i}, the accessor has {}",
                    a.count()
                )));
            }
            for (c, bytes) in v.chunks_exact(size).enumerate() {
                let x = component(a.data_type(), norm, bytes);
                if !x.is_finite() {
                    return Err(self.err(format!("{what}: substitution {k} is not finite ({x})")));
                }
                out[i * comps + c] = x;
            }
        }
        Ok(())
    }

    /// The accessor's own elements (zeros without a buffer view), before sparse substitution.
    fn dense_values(&self, a: &gltf::Accessor, what: &str) -> Result<Vec<f64>> {
        let what = format!("{what} (accessor {})", a.index());
        let comps = a.dimensions().multiplicity();
        let size = a.data_type().size();
        if matches!(a.dimensions(), Dimensions::Mat2 | Dimensions::Mat3) && size < 4 {
            return Err(self.err(format!(
                "{what}: padded 8/16-bit matrices are not supported"
            )));
        }
        let count = a.count();
        let elem = comps * size;
        let (view_data, stride, offset, source) = if let Some(d) = self.decoded.get(&a.index()) {
            (d.as_slice(), elem, 0, "its Draco-decoded data".to_string())
        } else {
            let Some(view) = a.view() else {
                // No buffer view: all zeros (count is bounded by the JSON's own number).
                if count > 1 << 26 {
                    return Err(self.err(format!("{what}: {count} elements without data")));
                }
                return Ok(vec![0.0; count * comps]);
            };
            let stride = view.stride().unwrap_or(elem);
            let source = format!("buffer view {}", view.index());
            (self.view_bytes(&view, &what)?, stride, a.offset(), source)
        };
        if stride < elem {
            return Err(self.err(format!(
                "{what}: byte stride {stride} is smaller than an element ({elem} bytes)"
            )));
        }
        if count == 0 {
            return Ok(Vec::new());
        }
        let end = (count - 1)
            .checked_mul(stride)
            .and_then(|x| x.checked_add(offset))
            .and_then(|x| x.checked_add(elem));
        if end.is_none_or(|e| e > view_data.len()) {
            return Err(self.err(format!(
                "{what}: {count} elements of {elem} bytes (stride {stride}, offset {offset}) run past the end of {source} ({} bytes)",
                view_data.len()
            )));
        }
        let norm = a.normalized();
        let mut out = Vec::with_capacity(count * comps);
        for i in 0..count {
            let e = &view_data[offset + i * stride..][..elem];
            for c in e.chunks_exact(size) {
                let x = component(a.data_type(), norm, c);
                if !x.is_finite() {
                    return Err(self.err(format!("{what}: element {i} is not finite ({x})")));
                }
                out.push(x);
            }
        }
        Ok(out)
    }

    /// A VEC3 accessor as points.
    fn points(&self, a: &gltf::Accessor, what: &str) -> Result<Vec<Point>> {
        if a.dimensions() != Dimensions::Vec3 {
            return Err(self.err(format!(
                "{what} (accessor {}) is {:?}, expected VEC3",
                a.index(),
                a.dimensions()
            )));
        }
        Ok(self
            .values(a, what)?
            .chunks_exact(3)
            .map(|c| [c[0], c[1], c[2]])
            .collect())
    }

    /// A VEC4 accessor with exactly `n` elements.
    fn vec4(&self, a: &gltf::Accessor, n: usize, what: &str) -> Result<Vec<[f64; 4]>> {
        if a.dimensions() != Dimensions::Vec4 || a.count() != n {
            return Err(self.err(format!(
                "{what} (accessor {}): {} {:?} elements, expected {n} VEC4 (one per vertex)",
                a.index(),
                a.count(),
                a.dimensions()
            )));
        }
        Ok(self
            .values(a, what)?
            .chunks_exact(4)
            .map(|c| [c[0], c[1], c[2], c[3]])
            .collect())
    }

    /// A scalar unsigned-integer index accessor, every index below `n`.
    fn indices(&self, a: &gltf::Accessor, n: usize, what: &str) -> Result<Vec<usize>> {
        if a.dimensions() != Dimensions::Scalar
            || !matches!(a.data_type(), DataType::U8 | DataType::U16 | DataType::U32)
        {
            return Err(self.err(format!(
                "{what} (accessor {}): {:?} {:?}, expected unsigned integer scalars",
                a.index(),
                a.data_type(),
                a.dimensions()
            )));
        }
        let v = self.values(a, what)?;
        if let Some((i, &x)) = v.iter().enumerate().find(|(_, &x)| x >= n as f64) {
            return Err(self.err(format!(
                "{what} (accessor {}): index {i} is {x}, but the primitive has {n} vertices",
                a.index()
            )));
        }
        Ok(v.into_iter().map(|x| x as usize).collect())
    }
}

/// Scales each vertex's skin weights to sum to 1, as viewers do (three.js, Babylon.js); a vertex
/// whose weights are all zero gets weight 1 on its first joint (three.js's choice). Returns the
/// warning to show when some sum was off by more than 0.01 (u8 weights round to 1/255 each).
fn normalise_weights(weights: &mut [[f64; 4]]) -> Option<String> {
    let (mut off, mut zero) = (0usize, 0usize);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for w in weights.iter_mut() {
        let sum: f64 = w.iter().sum();
        if sum <= 0.0 {
            zero += 1;
            *w = [1.0, 0.0, 0.0, 0.0];
            continue;
        }
        if (sum - 1.0).abs() > 0.01 {
            off += 1;
            lo = lo.min(sum);
            hi = hi.max(sum);
        }
        for x in w.iter_mut() {
            *x /= sum;
        }
    }
    let n = weights.len();
    match (off, zero) {
        (0, 0) => None,
        (0, z) => Some(format!(
            "{z} of {n} vertices have no skin weight: bound to their first joint"
        )),
        (o, z) => Some(format!(
            "the skin weights of {o} of {n} vertices do not sum to 1 ({lo:.3} to {hi:.3}){}: normalised, as viewers do",
            if z > 0 {
                format!(", {z} have none (bound to their first joint)")
            } else {
                String::new()
            }
        )),
    }
}

/// One component of `data_type` from its little-endian bytes `c`; normalised integers map to
/// [0, 1] / [-1, 1].
fn component(data_type: DataType, norm: bool, c: &[u8]) -> f64 {
    match data_type {
        DataType::F32 => f64::from(f32::from_le_bytes([c[0], c[1], c[2], c[3]])),
        DataType::U32 => f64::from(u32::from_le_bytes([c[0], c[1], c[2], c[3]])),
        DataType::U16 => {
            let v = f64::from(u16::from_le_bytes([c[0], c[1]]));
            if norm {
                v / 65535.0
            } else {
                v
            }
        }
        DataType::I16 => {
            let v = f64::from(i16::from_le_bytes([c[0], c[1]]));
            if norm {
                (v / 32767.0).max(-1.0)
            } else {
                v
            }
        }
        DataType::U8 => {
            let v = f64::from(c[0]);
            if norm {
                v / 255.0
            } else {
                v
            }
        }
        DataType::I8 => {
            let v = f64::from(c[0] as i8);
            if norm {
                (v / 127.0).max(-1.0)
            } else {
                v
            }
        }
    }
}

fn from_columns(m: &[[f32; 4]; 4]) -> Mat4 {
    let mut out = IDENTITY;
    for (c, col) in m.iter().enumerate() {
        for (r, &x) in col.iter().enumerate() {
            out[r][c] = f64::from(x);
        }
    }
    out
}

/// A matrix from 16 column-major values (glTF's layout).
fn from_column_slice(v: &[f64]) -> Mat4 {
    let mut out = IDENTITY;
    for c in 0..4 {
        for r in 0..4 {
            out[r][c] = v[c * 4 + r];
        }
    }
    out
}

pub(crate) fn mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut out = [[0.0; 4]; 4];
    for (r, row) in out.iter_mut().enumerate() {
        for (c, x) in row.iter_mut().enumerate() {
            *x = (0..4).map(|k| a[r][k] * b[k][c]).sum();
        }
    }
    out
}

pub(super) fn transform(m: &Mat4, p: Point) -> Point {
    let row = |r: usize| m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3];
    [row(0), row(1), row(2)]
}

/// T · R · S for a translation, a unit quaternion (x, y, z, w) and a scale.
fn trs(t: [f64; 3], q: [f64; 4], s: [f64; 3]) -> Mat4 {
    // glTF stores (x, y, z, w).
    let r = crate::geom::Quat([q[3], q[0], q[1], q[2]]).to_matrix();
    let mut m = IDENTITY;
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = r[i][j] * s[j];
        }
        m[i][3] = t[i];
    }
    m
}

fn normalize4(q: [f64; 4]) -> [f64; 4] {
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    if n > 0.0 {
        q.map(|x| x / n)
    } else {
        [0.0, 0.0, 0.0, 1.0]
    }
}

/// Spherical linear interpolation of unit quaternions along the shorter arc.
pub(super) fn slerp(a: [f64; 4], b: [f64; 4], s: f64) -> [f64; 4] {
    let mut d: f64 = (0..4).map(|i| a[i] * b[i]).sum();
    let b = if d < 0.0 {
        d = -d;
        b.map(|x| -x)
    } else {
        b
    };
    if d > 0.9995 {
        return normalize4(std::array::from_fn(|i| a[i] + s * (b[i] - a[i])));
    }
    let theta = d.clamp(-1.0, 1.0).acos();
    let (wa, wb) = (
        ((1.0 - s) * theta).sin() / theta.sin(),
        (s * theta).sin() / theta.sin(),
    );
    std::array::from_fn(|i| wa * a[i] + wb * b[i])
}
