//! USD text layers (`.usda`, or `.usd` holding text): an animated `Mesh` prim read with its
//! ancestors' transform operations applied at every time sample, and a one-mesh animation written
//! with time-sampled points. Binary crates (`.usdc`) and packages (`.usdz`) are refused with the
//! command that converts them.

mod parse;

use std::borrow::Cow;
use std::io::Write;
use std::path::Path;

use self::parse::{error_at, is_float_type, parse_layer, Attr, Layer, Prim, Specifier, Value};
use super::frames::BakedAnimation;
use super::gltf::{mul, slerp, transform, Mat4, IDENTITY};
use super::AtomicFile;
use crate::geom::Quat;
use crate::{Error, Point, Result, TriMesh};

/// Most positions (frames × vertices) a file may expand to: a small file whose transforms have
/// many time samples must not allocate without bound (2^26 positions are 1.5 GiB).
const MAX_POSITIONS: usize = 1 << 26;

/// An animated mesh read from a USD layer, with the layer's timing and units.
#[derive(Clone, Debug)]
pub struct UsdAnimation {
    /// Triangles (polygons fan-triangulated), world positions per frame, times in seconds
    /// (time code / time codes per second).
    pub animation: BakedAnimation,
    /// The path of the mesh prim read (`/World/Body`).
    pub mesh_path: String,
    /// The time code of each frame (`animation.times` × `time_codes_per_second`).
    pub time_codes: Vec<f64>,
    /// The layer's `timeCodesPerSecond`, else its `framesPerSecond`, else 24 (USD's fallback).
    pub time_codes_per_second: f64,
    /// The layer's `upAxis` (`"Y"` or `"Z"`) when authored; positions are not rotated.
    pub up_axis: Option<String>,
    /// The layer's `metersPerUnit` when authored; positions are not scaled.
    pub meters_per_unit: Option<f64>,
}

/// True for the names the USD reader takes: `.usda`, `.usd`, `.usdc`, `.usdz` (any case).
pub(crate) fn is_usd_path(path: &Path) -> bool {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    matches!(ext.as_str(), "usda" | "usd" | "usdc" | "usdz")
}

/// True for the names [`write_usda`] writes from [`super::write_animation`]: `.usda` (any case).
pub(crate) fn is_usda_output(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("usda"))
}

fn binary_refusal(path: &Path, what: &str) -> Error {
    Error::file(
        path,
        format!(
            "{what} is not read: convert it to a text layer first, with `usdcat --flatten {} -o out.usda` \
             (usdcat comes with the usd-core Python package), or export from Blender with the \
             .usda extension",
            path.display()
        ),
    )
}

/// Reads the animated mesh of a USD text layer.
///
/// * `path`  `.usda` or `.usd` (text); `.usdc`, `.usdz` and binary `.usd` are refused with the
///   `usdcat` command that converts them
/// * `prim`  the `Mesh` prim to read by path (`/World/Body`); `None`: the first mesh whose points
///   or transforms are time-sampled, else the first mesh
///
/// Frames are the union of the time samples of the mesh's points and of the transform operations
/// of the mesh and its ancestors; values between samples are interpolated linearly (quaternions
/// by slerp), as USD does. Errors name the file, line and column.
pub fn read_usd(path: &Path, prim: Option<&str>) -> Result<UsdAnimation> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    match ext.as_str() {
        "usdc" => return Err(binary_refusal(path, "a binary USD crate (.usdc)")),
        "usdz" => return Err(binary_refusal(path, "a USDZ package")),
        _ => {}
    }
    let data = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    if data.starts_with(b"PXR-USDC") {
        return Err(binary_refusal(
            path,
            "a binary USD crate (.usd holding .usdc)",
        ));
    }
    if data.starts_with(b"PK\x03\x04") {
        return Err(binary_refusal(path, "a zip package (USDZ)"));
    }
    parse_usda(&data, path, prim)
}

/// [`read_usd`] on the bytes of a text layer; `path` names it in errors and names the frames.
pub fn parse_usda(data: &[u8], path: &Path, prim: Option<&str>) -> Result<UsdAnimation> {
    let layer = parse_layer(data, path)?;
    Scene {
        layer: &layer,
        data,
        path,
    }
    .animation(prim)
}

/// One attribute's values over time, samples sorted.
struct Track<'a> {
    attr: &'a Attr,
    samples: Vec<(f64, &'a Value)>,
    float32: bool,
}

impl<'a> Track<'a> {
    fn new(attr: &'a Attr) -> Self {
        Track {
            attr,
            samples: attr.samples(),
            float32: is_float_type(&attr.type_name),
        }
    }

    /// The numbers of the value at time code `t`: the default without samples, else the samples
    /// clamped at both ends and interpolated linearly between (`slerp` for quaternions); arrays
    /// of different lengths are held, not interpolated, as USD does.
    fn at(&self, t: f64, scene: &Scene, quaternion: bool) -> Result<Cow<'a, [f64]>> {
        let numbers = |v: &'a Value| -> Result<&'a [f64]> {
            match v {
                Value::Num(x) => Ok(std::slice::from_ref(x)),
                Value::Tuple(d) | Value::Array { data: d, .. } => Ok(d),
                Value::Blocked => Err(scene.err(
                    self.attr.offset,
                    format!("'{}' is blocked (None): expected a value", self.attr.name),
                )),
                _ => Err(scene.err(
                    self.attr.offset,
                    format!(
                        "'{}' of type {}: expected numbers",
                        self.attr.name, self.attr.type_name
                    ),
                )),
            }
        };
        let s = &self.samples;
        let Some(first) = s.first() else {
            return match &self.attr.default {
                Some(v) => numbers(v).map(Cow::Borrowed),
                None => Err(scene.err(
                    self.attr.offset,
                    format!(
                        "'{}' has no value (neither a default nor time samples)",
                        self.attr.name
                    ),
                )),
            };
        };
        let i = s.partition_point(|(ts, _)| *ts <= t);
        if i == 0 {
            return numbers(first.1).map(Cow::Borrowed);
        }
        let (t0, v0) = s[i - 1];
        if i == s.len() || t0 == t {
            return numbers(v0).map(Cow::Borrowed);
        }
        let (t1, v1) = s[i];
        let (a, b) = (numbers(v0)?, numbers(v1)?);
        if a.len() != b.len() {
            return Ok(Cow::Borrowed(a));
        }
        let w = (t - t0) / (t1 - t0);
        // USD's (1 - w) a + w b; single precision rounds each product and the sum to f32.
        let out: Vec<f64> = if quaternion && a.len() == 4 {
            let q = slerp([a[0], a[1], a[2], a[3]], [b[0], b[1], b[2], b[3]], w);
            q.iter()
                .map(|&x| if self.float32 { x as f32 as f64 } else { x })
                .collect()
        } else if self.float32 {
            let f = |x: f64| x as f32;
            a.iter()
                .zip(b)
                .map(|(x, y)| (f((1.0 - w) * x) + f(w * y)) as f64)
                .collect()
        } else {
            a.iter()
                .zip(b)
                .map(|(x, y)| (1.0 - w) * x + w * y)
                .collect()
        };
        Ok(Cow::Owned(out))
    }
}

/// A 4 × 4 matrix acting on column vectors (p' = M p); USD's row-vector matrices are transposed.
type Mat = Mat4;

fn translate(t: [f64; 3]) -> Mat {
    let mut m = IDENTITY;
    (0..3).for_each(|i| m[i][3] = t[i]);
    m
}

fn scale(s: [f64; 3]) -> Mat {
    let mut m = IDENTITY;
    (0..3).for_each(|i| m[i][i] = s[i]);
    m
}

/// Rotation by `degrees` about axis 0, 1 or 2 (right-handed).
fn rotate(axis: usize, degrees: f64) -> Mat {
    let (s, c) = degrees.to_radians().sin_cos();
    let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
    let mut m = IDENTITY;
    m[i][i] = c;
    m[i][j] = -s;
    m[j][i] = s;
    m[j][j] = c;
    m
}

/// Rotation of the quaternion (w, x, y, z), normalised.
fn quat(q: &[f64]) -> Mat {
    let n = (q.iter().map(|x| x * x).sum::<f64>()).sqrt();
    let r = Quat(std::array::from_fn(|i| q[i] / n)).to_matrix();
    let mut m = IDENTITY;
    (0..3).for_each(|i| m[i][..3].copy_from_slice(&r[i]));
    m
}

/// Inverse of an affine matrix (last row 0 0 0 1), `None` if singular.
fn inverse_affine(m: &Mat) -> Option<Mat> {
    let a = |i: usize, j: usize| m[i][j];
    let cof = |i: usize, j: usize| {
        let (r0, r1) = ((i + 1) % 3, (i + 2) % 3);
        let (c0, c1) = ((j + 1) % 3, (j + 2) % 3);
        a(r0, c0) * a(r1, c1) - a(r0, c1) * a(r1, c0)
    };
    let det: f64 = (0..3).map(|j| a(0, j) * cof(0, j)).sum();
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let mut inv = IDENTITY;
    for (i, row) in inv.iter_mut().take(3).enumerate() {
        for (j, x) in row.iter_mut().take(3).enumerate() {
            *x = cof(j, i) / det;
        }
    }
    for row in inv.iter_mut().take(3) {
        row[3] = -(0..3).map(|k| row[k] * m[k][3]).sum::<f64>();
    }
    Some(inv)
}

/// The kinds of transform operation of `xformOpOrder`.
#[derive(Clone, Copy, Debug)]
enum OpKind {
    Translate,
    TranslateAxis(usize),
    Scale,
    ScaleAxis(usize),
    RotateAxis(usize),
    /// `rotateXYZ` etc.: the axes in the order they apply.
    RotateEuler([usize; 3]),
    Orient,
    Transform,
}

impl OpKind {
    fn parse(kind: &str) -> Option<OpKind> {
        let axis = |c: u8| match c {
            b'X' => Some(0),
            b'Y' => Some(1),
            b'Z' => Some(2),
            _ => None,
        };
        Some(match kind {
            "translate" => OpKind::Translate,
            "scale" => OpKind::Scale,
            "orient" => OpKind::Orient,
            "transform" => OpKind::Transform,
            _ => {
                let (base, axes) = ["translate", "scale", "rotate"]
                    .iter()
                    .find_map(|b| kind.strip_prefix(b).map(|a| (*b, a.as_bytes())))?;
                match (base, axes) {
                    ("translate", [c]) => OpKind::TranslateAxis(axis(*c)?),
                    ("scale", [c]) => OpKind::ScaleAxis(axis(*c)?),
                    ("rotate", [c]) => OpKind::RotateAxis(axis(*c)?),
                    ("rotate", [a, b, c]) => {
                        let e = [axis(*a)?, axis(*b)?, axis(*c)?];
                        if e[0] == e[1] || e[1] == e[2] || e[0] == e[2] {
                            return None;
                        }
                        OpKind::RotateEuler(e)
                    }
                    _ => return None,
                }
            }
        })
    }

    /// How many numbers the operation's value holds.
    fn arity(self) -> usize {
        match self {
            OpKind::Translate | OpKind::Scale | OpKind::RotateEuler(_) => 3,
            OpKind::TranslateAxis(_) | OpKind::ScaleAxis(_) | OpKind::RotateAxis(_) => 1,
            OpKind::Orient => 4,
            OpKind::Transform => 16,
        }
    }

    fn matrix(self, v: &[f64]) -> Mat {
        let axis_vec = |a: usize, x: f64, fill: f64| {
            let mut t = [fill; 3];
            t[a] = x;
            t
        };
        match self {
            OpKind::Translate => translate([v[0], v[1], v[2]]),
            OpKind::TranslateAxis(a) => translate(axis_vec(a, v[0], 0.0)),
            OpKind::Scale => scale([v[0], v[1], v[2]]),
            OpKind::ScaleAxis(a) => scale(axis_vec(a, v[0], 1.0)),
            OpKind::RotateAxis(a) => rotate(a, v[0]),
            // rotateXYZ (a, b, c): about X by a first, then Y by b, then Z by c.
            OpKind::RotateEuler(e) => {
                let r = |k: usize| rotate(e[k], v[e[k]]);
                mul(&r(2), &mul(&r(1), &r(0)))
            }
            OpKind::Orient => quat(v),
            OpKind::Transform => std::array::from_fn(|i| std::array::from_fn(|j| v[j * 4 + i])),
        }
    }
}

/// One operation of a prim's `xformOpOrder`.
struct Op<'a> {
    kind: OpKind,
    invert: bool,
    track: Track<'a>,
}

/// The transform operations of one prim.
struct Xformable<'a> {
    ops: Vec<Op<'a>>,
    resets: bool,
}

/// The parsed layer with its source, for errors.
struct Scene<'a> {
    layer: &'a Layer,
    data: &'a [u8],
    path: &'a Path,
}

impl<'a> Scene<'a> {
    fn err(&self, offset: usize, msg: impl AsRef<str>) -> Error {
        error_at(self.path, self.data, offset, msg)
    }

    fn prim_err(&self, prim: &Prim, msg: impl AsRef<str>) -> Error {
        self.err(prim.offset, format!("prim {}: {}", prim.path, msg.as_ref()))
    }

    /// Whether `i` and all its ancestors are `def`s (`over`s and `class`es do not define prims).
    fn defined(&self, i: usize) -> bool {
        let mut cur = Some(i);
        while let Some(k) = cur {
            let p = &self.layer.prims[k];
            if p.specifier != Specifier::Def {
                return false;
            }
            cur = p.parent;
        }
        true
    }

    /// The transform operations of prim `p` (none for prims that are not transformable).
    fn xformable(&self, p: &'a Prim) -> Result<Xformable<'a>> {
        let none = Xformable {
            ops: Vec::new(),
            resets: false,
        };
        if matches!(
            p.type_name.as_str(),
            "" | "Scope" | "Material" | "Shader" | "NodeGraph" | "GeomSubset"
        ) {
            return Ok(none);
        }
        let Some(order) = p.attr("xformOpOrder") else {
            return Ok(none);
        };
        let names = match order
            .default
            .as_ref()
            .or(order.samples.first().map(|s| &s.1))
        {
            Some(Value::Tokens(t)) => t.as_slice(),
            Some(Value::Array { data, .. }) if data.is_empty() => &[],
            Some(Value::Blocked) | None => return Ok(none),
            Some(_) => {
                return Err(self.err(order.offset, "xformOpOrder: expected a list of tokens"))
            }
        };
        let mut x = none;
        for (k, name) in names.iter().enumerate() {
            if name == "!resetXformStack!" {
                if k != 0 {
                    return Err(self.err(
                        order.offset,
                        "xformOpOrder: '!resetXformStack!' must come first",
                    ));
                }
                x.resets = true;
                continue;
            }
            let (invert, attr_name) = match name.strip_prefix("!invert!") {
                Some(n) => (true, n),
                None => (false, name.as_str()),
            };
            let kind = attr_name
                .strip_prefix("xformOp:")
                .map(|rest| rest.split(':').next().unwrap_or_default())
                .and_then(OpKind::parse)
                .ok_or_else(|| {
                    self.err(order.offset, format!(
                        "xformOpOrder names '{name}': expected xformOp:translate, scale, rotateX/Y/Z, rotateXYZ (any axis order), orient or transform"
                    ))
                })?;
            let attr = p.attr(attr_name).ok_or_else(|| {
                self.err(
                    order.offset,
                    format!(
                        "xformOpOrder names '{attr_name}' but prim {} has no such attribute",
                        p.path
                    ),
                )
            })?;
            x.ops.push(Op {
                kind,
                invert,
                track: Track::new(attr),
            });
        }
        Ok(x)
    }

    /// The local transform of `x` at time code `t`.
    fn local(&self, x: &Xformable, t: f64) -> Result<Mat> {
        let mut m = IDENTITY;
        for op in &x.ops {
            let v = op.track.at(t, self, matches!(op.kind, OpKind::Orient))?;
            if v.len() != op.kind.arity() || v.iter().any(|c| !c.is_finite()) {
                return Err(self.err(
                    op.track.attr.offset,
                    format!(
                        "'{}' has {} numbers at time {t}: expected {} finite numbers",
                        op.track.attr.name,
                        v.len(),
                        op.kind.arity()
                    ),
                ));
            }
            let mut o = op.kind.matrix(&v);
            if op.invert {
                o = inverse_affine(&o).ok_or_else(|| {
                    self.err(
                        op.track.attr.offset,
                        format!(
                            "'{}' is singular at time {t}: cannot invert it",
                            op.track.attr.name
                        ),
                    )
                })?;
            }
            m = mul(&m, &o);
        }
        Ok(m)
    }

    /// The `Mesh` prims defined in the layer, in file order.
    fn meshes(&self) -> Vec<usize> {
        (0..self.layer.prims.len())
            .filter(|&i| self.layer.prims[i].type_name == "Mesh" && self.defined(i))
            .collect()
    }

    /// The transformable prims from the root (or the last one resetting the stack) to `i`.
    fn chain(&self, i: usize) -> Result<Vec<Xformable<'a>>> {
        let mut out = Vec::new();
        let mut cur = Some(i);
        while let Some(k) = cur {
            let p = &self.layer.prims[k];
            let x = self.xformable(p)?;
            let resets = x.resets;
            out.push(x);
            if resets {
                break;
            }
            cur = p.parent;
        }
        out.reverse();
        Ok(out)
    }

    /// Whether the mesh's points or any transform above it is time-sampled; `memo` holds
    /// (animated, resets the stack) of each prim already looked at, so that many meshes under
    /// one parent cost its operations once.
    fn animated(&self, i: usize, memo: &mut [Option<(bool, bool)>]) -> Result<bool> {
        let p = &self.layer.prims[i];
        if p.attr("points").is_some_and(|a| a.samples().len() > 1) {
            return Ok(true);
        }
        let mut cur = Some(i);
        while let Some(k) = cur {
            let (moves, resets) = match memo[k] {
                Some(m) => m,
                None => {
                    let x = self.xformable(&self.layer.prims[k])?;
                    let m = (x.ops.iter().any(|o| o.track.samples.len() > 1), x.resets);
                    memo[k] = Some(m);
                    m
                }
            };
            if moves {
                return Ok(true);
            }
            if resets {
                break;
            }
            cur = self.layer.prims[k].parent;
        }
        Ok(false)
    }

    fn animation(&self, prim: Option<&str>) -> Result<UsdAnimation> {
        let meshes = self.meshes();
        let list = || {
            let names: Vec<&str> = meshes
                .iter()
                .take(10)
                .map(|&i| self.layer.prims[i].path.as_str())
                .collect();
            if names.is_empty() {
                "the layer defines no Mesh prim".to_string()
            } else {
                format!("its meshes: {}", names.join(", "))
            }
        };
        let index = match prim {
            Some(want) => *meshes
                .iter()
                .find(|&&i| self.layer.prims[i].path == want)
                .ok_or_else(|| {
                    Error::file(
                        self.path,
                        format!("no Mesh prim '{want}' defined in this layer ({})", list()),
                    )
                })?,
            None => {
                let mut pick = None;
                let mut memo = vec![None; self.layer.prims.len()];
                for &i in &meshes {
                    if self.animated(i, &mut memo)? {
                        pick = Some(i);
                        break;
                    }
                }
                match pick.or(meshes.first().copied()) {
                    Some(i) => i,
                    None => {
                        return Err(Error::file(
                            self.path,
                            "no Mesh prim defined in this layer (references, payloads and variants \
                             are not followed: flatten the stage with `usdcat --flatten in.usda -o out.usda`)",
                        ))
                    }
                }
            }
        };
        self.bake(index)
    }

    /// The topology of mesh `p`: the value of `name`, refused if time samples differ.
    fn topology(&self, p: &'a Prim, name: &str) -> Result<&'a [f64]> {
        let attr = p
            .attr(name)
            .ok_or_else(|| self.prim_err(p, format!("the mesh has no {name}")))?;
        let samples = attr.samples();
        if let Some(w) = samples.windows(2).find(|w| w[0].1 != w[1].1) {
            return Err(self.err(
                attr.offset,
                format!(
                    "{name} of {} changes between time codes {} and {}: the topology must be the same in every frame",
                    p.path, w[0].0, w[1].0
                ),
            ));
        }
        match samples.first().map(|s| s.1).or(attr.default.as_ref()) {
            Some(Value::Array { data, width }) if *width <= 1 => Ok(data),
            _ => Err(self.err(attr.offset, format!("{name}: expected a list of integers"))),
        }
    }

    /// Fan-triangulated faces of mesh `p` with `n` points (the file's vertex order).
    fn faces(&self, p: &'a Prim, n: usize) -> Result<Vec<[usize; 3]>> {
        let counts = self.topology(p, "faceVertexCounts")?;
        let indices = self.topology(p, "faceVertexIndices")?;
        let offset = |name: &str| p.attr(name).map_or(p.offset, |a| a.offset);
        let int = |x: f64, limit: usize| -> Option<usize> {
            (x >= 0.0 && x.fract() == 0.0 && x < limit as f64).then_some(x as usize)
        };
        let left = matches!(
            p.attr("orientation").and_then(|a| a.default.as_ref()),
            Some(Value::Text(t)) if t == "leftHanded"
        );
        let total: f64 = counts.iter().sum();
        if total != indices.len() as f64 {
            return Err(self.err(
                offset("faceVertexCounts"),
                format!(
                    "faceVertexCounts of {} add up to {total} but faceVertexIndices has {} entries",
                    p.path,
                    indices.len()
                ),
            ));
        }
        let mut faces = Vec::with_capacity(indices.len().saturating_sub(2 * counts.len()));
        let mut at = 0;
        for (f, &c) in counts.iter().enumerate() {
            let c = int(c, usize::MAX).filter(|&c| c >= 3).ok_or_else(|| {
                self.err(
                    offset("faceVertexCounts"),
                    format!(
                        "face {f} of {} has {c} vertices: expected an integer of at least 3",
                        p.path
                    ),
                )
            })?;
            let idx = |k: usize| -> Result<usize> {
                int(indices[at + k], n).ok_or_else(|| {
                    self.err(
                        offset("faceVertexIndices"),
                        format!(
                            "faceVertexIndices[{}] of {} is {}: expected an index below the {n} points",
                            at + k,
                            p.path,
                            indices[at + k]
                        ),
                    )
                })
            };
            let v0 = idx(0)?;
            for k in 1..c - 1 {
                let (a, b) = (idx(k)?, idx(k + 1)?);
                faces.push(if left { [v0, b, a] } else { [v0, a, b] });
            }
            at += c;
        }
        Ok(faces)
    }

    /// Every frame of mesh `i` in world space.
    fn bake(&self, i: usize) -> Result<UsdAnimation> {
        let l = self.layer;
        let p = &l.prims[i];
        let tcps = l
            .time_codes_per_second
            .or(l.frames_per_second)
            .unwrap_or(24.0);
        if !(tcps > 0.0 && tcps.is_finite()) {
            return Err(Error::file(
                self.path,
                format!("timeCodesPerSecond is {tcps}: expected a positive number"),
            ));
        }
        let points_attr = p
            .attr("points")
            .ok_or_else(|| self.prim_err(p, "the mesh has no points"))?;
        let points = Track::new(points_attr);
        let chain = self.chain(i)?;
        let mut codes: Vec<f64> = points.samples.iter().map(|s| s.0).collect();
        for op in chain.iter().flat_map(|x| &x.ops) {
            codes.extend(op.track.samples.iter().map(|s| s.0));
        }
        codes.sort_by(f64::total_cmp);
        codes.dedup();
        if codes.is_empty() {
            codes.push(l.start_time_code.unwrap_or(0.0));
        }
        let ops: usize = chain.iter().map(|x| x.ops.len()).sum();
        if codes.len().saturating_mul(ops) > MAX_POSITIONS {
            return Err(self.prim_err(
                p,
                format!(
                    "{} frames × {ops} transform operations above the mesh exceed the limit of {MAX_POSITIONS} evaluations",
                    codes.len()
                ),
            ));
        }
        let first = points.at(codes[0], self, false)?;
        if first.len() % 3 != 0 || first.is_empty() {
            return Err(self.err(
                points_attr.offset,
                format!(
                    "points of {}: expected a non-empty list of 3-vectors",
                    p.path
                ),
            ));
        }
        let n = first.len() / 3;
        if codes.len().saturating_mul(n) > MAX_POSITIONS {
            return Err(self.prim_err(
                p,
                format!(
                    "{} frames × {n} points exceed the limit of {MAX_POSITIONS} positions",
                    codes.len()
                ),
            ));
        }
        let faces = self.faces(p, n)?;
        let mut frames = Vec::with_capacity(codes.len());
        for &t in &codes {
            let m = chain.iter().try_fold(IDENTITY, |acc, x| {
                Ok::<_, Error>(mul(&acc, &self.local(x, t)?))
            })?;
            let x = points.at(t, self, false)?;
            if x.len() != 3 * n {
                return Err(self.err(
                    points_attr.offset,
                    format!(
                        "points of {} has {} points at time code {t} but {n} at {}: every frame must have the same points",
                        p.path,
                        x.len() / 3,
                        codes[0]
                    ),
                ));
            }
            let frame: Vec<Point> = x
                .chunks_exact(3)
                .map(|q| transform(&m, [q[0], q[1], q[2]]))
                .collect();
            if let Some(k) = frame.iter().position(|q| q.iter().any(|c| !c.is_finite())) {
                return Err(self.err(
                    points_attr.offset,
                    format!("point {k} of {} is not finite at time code {t}", p.path),
                ));
            }
            frames.push(frame);
        }
        let times = codes.iter().map(|c| c / tcps).collect();
        let name = self
            .path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        Ok(UsdAnimation {
            animation: BakedAnimation {
                faces,
                frames,
                times,
                name: name.split('.').next().unwrap_or_default().to_string(),
            },
            mesh_path: p.path.clone(),
            time_codes: codes,
            time_codes_per_second: tcps,
            up_axis: l.up_axis.clone(),
            meters_per_unit: l.meters_per_unit,
        })
    }
}

/// Time codes per second and the time code of each frame for `times` (seconds): the frame rate
/// when the times are evenly spaced (time codes are then frame numbers), else 24 with time codes
/// = seconds × 24.
fn time_codes(times: &[f64]) -> (f64, Vec<f64>) {
    let snap = |x: f64| {
        let r = x.round();
        if (x - r).abs() <= 1e-6 * r.abs().max(1.0) {
            r
        } else {
            x
        }
    };
    if times.len() >= 2 {
        let dt = (times[times.len() - 1] - times[0]) / (times.len() - 1) as f64;
        let even = times
            .windows(2)
            .all(|w| ((w[1] - w[0]) - dt).abs() <= 1e-9 * dt.abs().max(1e-300));
        if even && dt > 0.0 {
            let tcps = snap(1.0 / dt);
            return (tcps, times.iter().map(|t| snap(t * tcps)).collect());
        }
    }
    (24.0, times.iter().map(|t| snap(t * 24.0)).collect())
}

/// Writes a number for USD text: integers without a fraction, else the shortest round-trip form.
fn push_f64(out: &mut Vec<u8>, x: f64) {
    if x.fract() == 0.0 && x.abs() < 1e15 {
        out.extend_from_slice(itoa::Buffer::new().format(x as i64).as_bytes());
    } else {
        out.extend_from_slice(ryu::Buffer::new().format(x).as_bytes());
    }
}

fn push_f32(out: &mut Vec<u8>, x: f32) {
    if x.fract() == 0.0 && x.abs() < 1e7 {
        out.extend_from_slice(itoa::Buffer::new().format(x as i32).as_bytes());
    } else {
        out.extend_from_slice(ryu::Buffer::new().format_finite(x).as_bytes());
    }
}

/// `[(x, y, z), ...]` of `points` as f32 (what `point3f[]` stores).
fn push_points(out: &mut Vec<u8>, points: &[[f32; 3]]) {
    out.push(b'[');
    for (i, p) in points.iter().enumerate() {
        if i > 0 {
            out.extend_from_slice(b", ");
        }
        out.push(b'(');
        for (c, &x) in p.iter().enumerate() {
            if c > 0 {
                out.extend_from_slice(b", ");
            }
            push_f32(out, x);
        }
        out.push(b')');
    }
    out.push(b']');
}

/// A USD string literal of `s` (quotes and backslashes escaped, control characters as `\n`...).
fn quoted(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if c.is_control() => out.push(' '),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// Writes a mesh animation as a USD text layer, atomically.
///
/// * `path`   the `.usda` file
/// * `rest`   #V by 3 rest positions (the points' default value) and #F by 3 faces
/// * `names`  F frame names (kept in the string array `cager:frameNames`)
/// * `times`  F frame times in seconds, strictly increasing: evenly spaced times give
///   `timeCodesPerSecond` = 1 / spacing and frame-number time codes, others 24 and seconds × 24
/// * `frame`  frame k → #V by 3 positions (called from several threads), stored as f32
///   `points.timeSamples`, with the per-frame `extent`
/// * `progress`  called with (frames written, F)
///
/// One `Mesh` prim `/<stem>/mesh` under an `Xform`, `upAxis = "Y"`, `metersPerUnit = 1`, start
/// and end time codes.
pub fn write_usda(
    path: &Path,
    rest: &TriMesh,
    names: &[String],
    times: &[f64],
    frame: &(dyn Fn(usize) -> Result<Vec<Point>> + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<()> {
    let invalid = |m: String| Error::file(path, format!("cannot write: {m}"));
    let (n, f) = (rest.vertices.len(), names.len());
    super::check_sequence_output(path, rest, f, times)?;
    let to_f32 = |k: Option<usize>, x: &[Point]| -> Result<Vec<[f32; 3]>> {
        x.iter()
            .enumerate()
            .map(|(i, p)| {
                let q = p.map(|c| c as f32);
                if q.iter().all(|c| c.is_finite()) {
                    Ok(q)
                } else {
                    let at = k.map_or("the rest mesh".to_string(), |k| format!("frame {k}"));
                    Err(invalid(format!(
                        "{at}, vertex {i}: position {p:?} is not finite in f32"
                    )))
                }
            })
            .collect()
    };
    let (tcps, codes) = time_codes(times);
    let stem: String = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    let root = if stem.starts_with(|c: char| c.is_ascii_alphabetic()) {
        stem
    } else {
        format!("cager_{stem}")
    };
    let mut out: Vec<u8> = Vec::with_capacity(1 << 16);
    out.extend_from_slice(b"#usda 1.0\n(\n");
    out.extend_from_slice(format!("    defaultPrim = \"{root}\"\n").as_bytes());
    out.extend_from_slice(b"    doc = \"Mesh animation written by cager\"\n    endTimeCode = ");
    push_f64(&mut out, codes[f - 1]);
    // cager's unit is the metre (glTF's, and FBX input is converted to it); USD's default when
    // unauthored is the centimetre, which made Blender show the mesh at a hundredth of its size.
    out.extend_from_slice(b"\n    metersPerUnit = 1");
    out.extend_from_slice(b"\n    startTimeCode = ");
    push_f64(&mut out, codes[0]);
    out.extend_from_slice(b"\n    timeCodesPerSecond = ");
    push_f64(&mut out, tcps);
    out.extend_from_slice(b"\n    upAxis = \"Y\"\n)\n\n");
    out.extend_from_slice(
        format!("def Xform \"{root}\"\n{{\n    def Mesh \"mesh\"\n    {{\n").as_bytes(),
    );
    out.extend_from_slice(b"        int[] faceVertexCounts = [");
    for k in 0..rest.faces.len() {
        out.extend_from_slice(if k == 0 { b"3" } else { b", 3" });
    }
    out.extend_from_slice(b"]\n        int[] faceVertexIndices = [");
    let mut ib = itoa::Buffer::new();
    for (k, v) in rest.faces.iter().flatten().enumerate() {
        if k > 0 {
            out.extend_from_slice(b", ");
        }
        out.extend_from_slice(ib.format(*v).as_bytes());
    }
    out.extend_from_slice(b"]\n        point3f[] points = ");
    push_points(&mut out, &to_f32(None, &rest.vertices)?);
    out.extend_from_slice(b"\n        point3f[] points.timeSamples = {\n");
    let mut file = AtomicFile::create(path)?;
    let io = |e: std::io::Error| Error::io(path, e);
    file.write_all(&out).map_err(io)?;
    const BLOCK: usize = 32;
    let mut extents: Vec<[[f32; 3]; 2]> = Vec::with_capacity(f);
    for start in (0..f).step_by(BLOCK) {
        let end = (start + BLOCK).min(f);
        let block: Vec<(Vec<u8>, [[f32; 3]; 2])> = crate::par_map_in_order(start..end, |k| {
            let x = frame(k)?;
            if x.len() != n {
                return Err(invalid(format!(
                    "frame {k} has {} vertices, the rest mesh has {n}",
                    x.len()
                )));
            }
            let q = to_f32(Some(k), &x)?;
            let ext = q
                .iter()
                .fold([[f32::MAX; 3], [f32::MIN; 3]], |[lo, hi], p| {
                    [
                        std::array::from_fn(|c| lo[c].min(p[c])),
                        std::array::from_fn(|c| hi[c].max(p[c])),
                    ]
                });
            let mut line = Vec::with_capacity(n * 30 + 32);
            line.extend_from_slice(b"            ");
            push_f64(&mut line, codes[k]);
            line.extend_from_slice(b": ");
            push_points(&mut line, &q);
            line.extend_from_slice(b",\n");
            Ok((line, ext))
        })?;
        for (line, ext) in block {
            file.write_all(&line).map_err(io)?;
            extents.push(ext);
        }
        progress(end, f);
    }
    out.clear();
    out.extend_from_slice(b"        }\n        float3[] extent.timeSamples = {\n");
    for (k, e) in extents.iter().enumerate() {
        out.extend_from_slice(b"            ");
        push_f64(&mut out, codes[k]);
        out.extend_from_slice(b": ");
        push_points(&mut out, e);
        out.extend_from_slice(b",\n");
    }
    out.extend_from_slice(b"        }\n        uniform token subdivisionScheme = \"none\"\n");
    out.extend_from_slice(b"        custom uniform string[] cager:frameNames = [");
    for (k, name) in names.iter().enumerate() {
        if k > 0 {
            out.extend_from_slice(b", ");
        }
        out.extend_from_slice(quoted(name).as_bytes());
    }
    out.extend_from_slice(b"]\n    }\n}\n\n");
    file.write_all(&out).map_err(io)?;
    file.commit()
}
