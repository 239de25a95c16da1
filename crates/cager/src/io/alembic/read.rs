//! The Alembic layer over Ogawa, as far as animated meshes need it: the archive's time samplings
//! and indexed metadata, the object hierarchy (object headers), compound / scalar / array
//! property headers, samples (a 16-byte key before the values), PolyMesh / SubD geometry and Xform
//! operations.

use std::collections::{HashMap, HashSet};
use std::path::Path;

use super::ogawa::{Node, OgawaReader};
use crate::io::gltf::{mul, Mat4, IDENTITY};
use crate::io::BakedAnimation;
use crate::{Error, Point, Result};

/// Plain-old-data types of Alembic property values (`Alembic::Util::PlainOldDataType`).
pub(super) const POD_BOOL: u8 = 0;
pub(super) const POD_U8: u8 = 1;
pub(super) const POD_I32: u8 = 6;
pub(super) const POD_F32: u8 = 10;
pub(super) const POD_F64: u8 = 11;
/// Bytes of one value of each POD type, string types (12, 13) excluded.
const POD_BYTES: [usize; 12] = [1, 1, 1, 2, 2, 4, 4, 8, 8, 2, 4, 8];
/// The time per cycle that marks an acyclic time sampling (`f64::MAX / 32`).
pub(super) const ACYCLIC_TPC: f64 = f64::MAX / 32.0;
/// Two times closer than this are the same sample time (Alembic's `kCHRONO_EPSILON`).
const TIME_EPS: f64 = 1e-9;
/// Deepest object hierarchy accepted (real scenes are far shallower).
const MAX_DEPTH: usize = 512;

/// How an Alembic property stores its samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum PropKind {
    Compound,
    Scalar,
    Array,
}

/// A property header and where its samples are.
#[derive(Clone, Debug)]
pub(super) struct Prop {
    pub(super) name: String,
    pub(super) kind: PropKind,
    pub(super) pod: u8,
    pub(super) extent: usize,
    /// Samples in time (some may repeat a stored one).
    pub(super) samples: u32,
    /// Samples before this index repeat sample 0.
    pub(super) first_changed: u32,
    /// Samples after this index repeat it.
    pub(super) last_changed: u32,
    pub(super) time_sampling: usize,
    pub(super) node: Node,
}

impl Prop {
    /// The stored sample that sample `i` repeats: sample 0 is stored first, then the changed
    /// samples `first_changed..=last_changed` (those before repeat sample 0, those after the last).
    fn stored(&self, i: usize) -> usize {
        let (first, last) = (self.first_changed as usize, self.last_changed as usize);
        if i < first || (first == 0 && last == 0) {
            0
        } else {
            i.min(last).saturating_sub(first) + 1
        }
    }
}

/// A time sampling: uniform (one time, the step), cyclic (times within a cycle, the cycle
/// length) or acyclic (every time).
#[derive(Clone, Debug)]
pub(super) struct TimeSampling {
    pub(super) per_cycle: f64,
    pub(super) times: Vec<f64>,
}

impl TimeSampling {
    fn acyclic(&self) -> bool {
        self.per_cycle == ACYCLIC_TPC
    }

    /// The time of sample `i`.
    pub(super) fn time(&self, i: usize) -> f64 {
        let n = self.times.len().max(1);
        if self.acyclic() {
            self.times
                .get(i)
                .or(self.times.last())
                .copied()
                .unwrap_or(0.0)
        } else {
            let t0 = self.times.get(i % n).copied().unwrap_or(0.0);
            t0 + self.per_cycle * (i / n) as f64
        }
    }

    /// The sample (of `count`) nearest time `t`, the earlier one on a tie (`getNearIndex`).
    pub(super) fn near(&self, t: f64, count: usize) -> usize {
        if count <= 1 || t <= self.time(0) {
            return 0;
        }
        if t >= self.time(count - 1) {
            return count - 1;
        }
        // Largest i with time(i) <= t (+ eps): times increase with the index.
        let (mut lo, mut hi) = (0, count - 1);
        while hi - lo > 1 {
            let mid = lo + (hi - lo) / 2;
            if self.time(mid) <= t + TIME_EPS {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        if (t - self.time(lo)).abs() <= (self.time(hi) - t).abs() {
            lo
        } else {
            hi
        }
    }
}

/// One object of the hierarchy.
struct Object {
    path: String,
    schema: String,
    /// The group of its top compound property (0: none).
    props: u64,
    parent: Option<usize>,
}

// Alembic matrices act on row vectors (Imath's convention: p' = p M, translation in row 3).
fn apply(m: &Mat4, p: Point) -> Point {
    let c = |j: usize| p[0] * m[0][j] + p[1] * m[1][j] + p[2] * m[2][j] + m[3][j];
    let w = p[0] * m[0][3] + p[1] * m[1][3] + p[2] * m[2][3] + m[3][3];
    let w = if w != 0.0 && w.is_finite() { w } else { 1.0 };
    [c(0) / w, c(1) / w, c(2) / w]
}

/// Rotation by `deg` degrees about `axis` for row vectors (Imath `setAxisAngle`).
fn axis_angle(axis: [f64; 3], deg: f64) -> Mat4 {
    let len = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    if len == 0.0 || !len.is_finite() {
        return IDENTITY;
    }
    let [x, y, z] = axis.map(|a| a / len);
    let (s, c) = deg.to_radians().sin_cos();
    let t = 1.0 - c;
    [
        [x * x * t + c, x * y * t + z * s, x * z * t - y * s, 0.0],
        [x * y * t - z * s, y * y * t + c, y * z * t + x * s, 0.0],
        [x * z * t + y * s, y * z * t - x * s, z * z * t + c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

/// The local matrix of Xform operations `ops` (one byte each: type << 4 | hint) with their
/// channel values: later operations apply to the points first (Alembic `XformSample::getMatrix`).
pub(super) fn xform_matrix(ops: &[u8], vals: &[f64]) -> std::result::Result<Mat4, String> {
    let mut m = IDENTITY;
    let mut at = 0;
    for (i, &op) in ops.iter().enumerate() {
        let n = match op >> 4 {
            0 | 1 => 3,
            2 => 4,
            3 => 16,
            4..=6 => 1,
            t => return Err(format!("operation {i} has unknown type {t}")),
        };
        let v = vals.get(at..at + n).ok_or_else(|| {
            format!(
                "operation {i} needs channels {at}..{} but the sample has {}",
                at + n,
                vals.len()
            )
        })?;
        at += n;
        let mut o = IDENTITY;
        match op >> 4 {
            0 => (0..3).for_each(|k| o[k][k] = v[k]),
            1 => o[3][..3].copy_from_slice(&v[..3]),
            2 => o = axis_angle([v[0], v[1], v[2]], v[3]),
            3 => (0..16).for_each(|k| o[k / 4][k % 4] = v[k]),
            4 => o = axis_angle([1.0, 0.0, 0.0], v[0]),
            5 => o = axis_angle([0.0, 1.0, 0.0], v[0]),
            _ => o = axis_angle([0.0, 0.0, 1.0], v[0]),
        }
        m = mul(&o, &m);
    }
    Ok(m)
}

/// Little-endian reads from a header buffer, with errors naming what is read.
struct Cursor<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> Cursor<'a> {
    fn take(&mut self, n: usize) -> Option<&'a [u8]> {
        let s = self.buf.get(self.pos..self.pos.checked_add(n)?)?;
        self.pos += n;
        Some(s)
    }
    fn u8(&mut self) -> Option<u8> {
        self.take(1).map(|b| b[0])
    }
    fn u32(&mut self) -> Option<u32> {
        self.take(4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }
    fn f64(&mut self) -> Option<f64> {
        self.take(8)
            .map(|b| f64::from_le_bytes(b.try_into().unwrap_or_default()))
    }
    /// A u8, u16 or u32 by the property header's size hint.
    fn sized(&mut self, hint: u32) -> Option<u32> {
        match hint {
            0 => self.u8().map(u32::from),
            1 => self
                .take(2)
                .map(|b| u16::from_le_bytes([b[0], b[1]]) as u32),
            2 => self.u32(),
            _ => None,
        }
    }
    fn done(&self) -> bool {
        self.pos >= self.buf.len()
    }
}

/// The value of `key` in Alembic metadata (`key=value;key=value`).
fn meta_value<'m>(meta: &'m str, key: &str) -> Option<&'m str> {
    meta.split(';')
        .filter_map(|kv| kv.split_once('='))
        .find(|(k, _)| *k == key)
        .map(|(_, v)| v)
}

/// An opened Alembic archive.
pub(super) struct Archive {
    ogawa: OgawaReader,
    time_samplings: Vec<TimeSampling>,
    metadata: Vec<String>,
    objects: Vec<Object>,
    file_len: u64,
    /// The children of property groups already read (a sample read costs one data read).
    groups: HashMap<u64, Vec<Node>>,
}

impl Archive {
    pub(super) fn open(path: &Path) -> Result<Archive> {
        let mut ogawa = OgawaReader::open(path)?;
        let file_len = std::fs::metadata(path)
            .map_err(|e| Error::io(path, e))?
            .len();
        let root = ogawa.group(ogawa.root, "the archive's root group")?;
        if root.len() < 5 {
            return Err(ogawa.err(format!(
                "the archive's root group has {} children: expected at least 5 (versions, top object, metadata, time samplings)",
                root.len()
            )));
        }
        let version = ogawa.data_node(root[0], "the archive's file version")?;
        if version.len() != 4
            || i32::from_le_bytes([version[0], version[1], version[2], version[3]]) != 0
        {
            return Err(ogawa.err(
                "unsupported Alembic archive version: expected version 0 (4 bytes) in the archive's first data",
            ));
        }
        let ts_bytes = ogawa.data_node(root[4], "the archive's time samplings")?;
        let time_samplings = parse_time_samplings(&ts_bytes).map_err(|m| ogawa.err(m))?;
        let mut metadata = vec![String::new()];
        if let Some(&node) = root.get(5) {
            let bytes = ogawa.data_node(node, "the archive's indexed metadata")?;
            let mut c = Cursor {
                buf: &bytes,
                pos: 0,
            };
            while !c.done() {
                let s = c
                    .u8()
                    .and_then(|n| c.take(n as usize))
                    .ok_or_else(|| ogawa.err("the indexed metadata is truncated"))?;
                metadata.push(String::from_utf8_lossy(s).into_owned());
            }
        }
        let top = match root[2] {
            Node::Group(o) => o,
            Node::Data(_) => return Err(ogawa.err("the archive's top object is data, not a group")),
        };
        let mut archive = Archive {
            ogawa,
            time_samplings,
            metadata,
            objects: Vec::new(),
            file_len,
            groups: HashMap::new(),
        };
        let mut seen = HashSet::new();
        archive.read_objects(top, "", None, 0, &mut seen)?;
        Ok(archive)
    }

    fn err(&self, msg: impl Into<String>) -> Error {
        self.ogawa.err(msg)
    }

    /// Reads the object group at `group` (full name `path`) and, depth first, its children.
    fn read_objects(
        &mut self,
        group: u64,
        path: &str,
        parent: Option<usize>,
        depth: usize,
        seen: &mut HashSet<u64>,
    ) -> Result<()> {
        if depth > MAX_DEPTH {
            return Err(self.err(format!(
                "object {path}: the hierarchy is deeper than {MAX_DEPTH} levels"
            )));
        }
        if group != 0 && !seen.insert(group) {
            return Err(self.err(format!(
                "object {path}: its group (offset {group}) is reached twice: the hierarchy has a cycle"
            )));
        }
        let what = if path.is_empty() { "/" } else { path };
        let children = self.ogawa.group(group, &format!("object {what}"))?;
        let props = match children.first() {
            Some(Node::Group(o)) => *o,
            _ => 0,
        };
        let me = if path.is_empty() {
            None
        } else {
            Some(self.objects.len())
        };
        if me.is_some() {
            // Schema filled in by the caller from the object header.
            self.objects.push(Object {
                path: path.to_string(),
                schema: String::new(),
                props,
                parent,
            });
        }
        let Some(Node::Data(headers_at)) = children.last().copied() else {
            return Ok(());
        };
        if children.len() < 2 {
            return Ok(());
        }
        let bytes = self
            .ogawa
            .data(headers_at, &format!("object {what}: child headers"))?;
        // The last 32 bytes are digests of the properties and the children.
        let list = &bytes[..bytes.len().saturating_sub(32)];
        let mut c = Cursor { buf: list, pos: 0 };
        let mut k = 0;
        while !c.done() {
            let bad = || self.err(format!("object {what}: child header {k} is truncated"));
            let name = c.u32().and_then(|n| c.take(n as usize)).ok_or_else(bad)?;
            let name = String::from_utf8_lossy(name).into_owned();
            let index = c.u8().ok_or_else(bad)?;
            let meta = if index == 0xff {
                let m = c.u32().and_then(|n| c.take(n as usize)).ok_or_else(bad)?;
                String::from_utf8_lossy(m).into_owned()
            } else {
                self.metadata.get(index as usize).cloned().ok_or_else(|| {
                    self.err(format!(
                        "object {what}: child {name} names metadata {index} of {}",
                        self.metadata.len()
                    ))
                })?
            };
            let child_path = format!("{path}/{name}");
            let node = children.get(k + 1).copied();
            let Some(Node::Group(child)) = node.filter(|_| k + 1 < children.len() - 1) else {
                return Err(self.err(format!(
                    "object {child_path}: its header has no object group (child {} of {what})",
                    k + 1
                )));
            };
            let index = self.objects.len();
            self.read_objects(child, &child_path, me, depth + 1, seen)?;
            if let Some(o) = self.objects.get_mut(index) {
                o.schema = meta_value(&meta, "schema").unwrap_or_default().to_string();
            }
            k += 1;
        }
        Ok(())
    }

    /// The property headers of the compound property group at `group`; `what` names it.
    fn props(&mut self, group: u64, what: &str) -> Result<Vec<Prop>> {
        let children = self.ogawa.group(group, what)?;
        let Some(Node::Data(at)) = children.last().copied() else {
            return Ok(Vec::new());
        };
        let bytes = self.ogawa.data(at, &format!("{what}: property headers"))?;
        let mut c = Cursor {
            buf: &bytes,
            pos: 0,
        };
        let mut out = Vec::new();
        while !c.done() {
            let k = out.len();
            let bad = |m: &str| self.err(format!("{what}: property header {k}: {m}"));
            let info = c.u32().ok_or_else(|| bad("truncated"))?;
            let kind = match info & 3 {
                0 => PropKind::Compound,
                1 => PropKind::Scalar,
                _ => PropKind::Array,
            };
            let hint = (info >> 2) & 3;
            let (mut pod, mut extent, mut samples, mut first, mut last, mut ts) =
                (0, 0, 0, 0, 0, 0);
            if kind != PropKind::Compound {
                pod = ((info >> 4) & 0xf) as u8;
                extent = ((info >> 12) & 0xff) as usize;
                let sized = |c: &mut Cursor| c.sized(hint).ok_or_else(|| bad("truncated"));
                samples = sized(&mut c)?;
                if info & 0x200 != 0 {
                    first = sized(&mut c)?;
                    last = sized(&mut c)?;
                } else if info & 0x800 != 0 {
                    (first, last) = (0, 0);
                } else {
                    (first, last) = (1, samples.saturating_sub(1));
                }
                if info & 0x100 != 0 {
                    ts = sized(&mut c)? as usize;
                }
                if samples > 0 && last >= samples {
                    return Err(bad(&format!(
                        "last changed sample {last} is past its {samples} samples"
                    )));
                }
                if ts >= self.time_samplings.len() {
                    return Err(bad(&format!(
                        "time sampling {ts} of {}",
                        self.time_samplings.len()
                    )));
                }
            }
            let name = c
                .sized(hint)
                .and_then(|n| c.take(n as usize))
                .ok_or_else(|| bad("truncated name"))?;
            let name = String::from_utf8_lossy(name).into_owned();
            if (info >> 20) & 0xff == 0xff {
                c.sized(hint)
                    .and_then(|n| c.take(n as usize))
                    .ok_or_else(|| bad("truncated metadata"))?;
            }
            let node = children.get(k).copied().filter(|_| k + 1 < children.len());
            let node = node.ok_or_else(|| bad("no group holds its samples"))?;
            out.push(Prop {
                name,
                kind,
                pod,
                extent,
                samples,
                first_changed: first,
                last_changed: last,
                time_sampling: ts,
                node,
            });
        }
        Ok(out)
    }

    /// The raw values of sample `i` of a scalar or array property (its key skipped).
    fn sample(&mut self, prop: &Prop, i: usize, what: &str) -> Result<Vec<u8>> {
        let what = format!("{what}, property {}, sample {i}", prop.name);
        let Node::Group(group) = prop.node else {
            return Err(self.err(format!("{what}: the property is data, not a group")));
        };
        if !self.groups.contains_key(&group) {
            let children = self.ogawa.group(group, &what)?;
            self.groups.insert(group, children);
        }
        let children = &self.groups[&group];
        let s = prop.stored(i);
        let (slot, per) = match prop.kind {
            PropKind::Array => (2 * s, 2),
            _ => (s, 1),
        };
        let held = children.len() / per;
        let node = children.get(slot).copied().ok_or_else(|| {
            self.err(format!(
                "{what}: stored sample {s} is missing (the property holds {held} samples)"
            ))
        })?;
        let mut bytes = self.ogawa.data_node(node, &what)?;
        if bytes.is_empty() {
            return Ok(bytes);
        }
        if bytes.len() < 16 {
            return Err(self.err(format!(
                "{what}: {} bytes, fewer than the 16-byte key",
                bytes.len()
            )));
        }
        bytes.drain(..16);
        let item = POD_BYTES.get(prop.pod as usize).copied().unwrap_or(0) * prop.extent.max(1);
        if item == 0 || bytes.len() % item != 0 {
            return Err(self.err(format!(
                "{what}: {} bytes of values are not whole items of {item} bytes (type {}, extent {})",
                bytes.len(),
                prop.pod,
                prop.extent
            )));
        }
        Ok(bytes)
    }

    fn find<'p>(
        &self,
        props: &'p [Prop],
        name: &str,
        kind: PropKind,
        what: &str,
    ) -> Result<&'p Prop> {
        let p = props
            .iter()
            .find(|p| p.name == name)
            .ok_or_else(|| self.err(format!("{what}: no property {name}")))?;
        if p.kind != kind {
            return Err(self.err(format!(
                "{what}: property {name} is {:?}, expected {kind:?}",
                p.kind
            )));
        }
        Ok(p)
    }

    /// The compound property `name` among the top properties of object `obj`.
    fn schema_props(&mut self, obj: usize, name: &str) -> Result<Option<Vec<Prop>>> {
        let what = format!("object {}", self.objects[obj].path);
        let top = self.props(self.objects[obj].props, &what)?;
        let Some(p) = top
            .iter()
            .find(|p| p.name == name && p.kind == PropKind::Compound)
        else {
            return Ok(None);
        };
        let Node::Group(g) = p.node else {
            return Err(self.err(format!("{what}: property {name} is data, not a group")));
        };
        Ok(Some(self.props(g, &format!("{what}, property {name}"))?))
    }
}

/// Parses the archive's time samplings: per sampling, u32 max sample count, f64 time per cycle,
/// u32 time count, that many f64 times.
fn parse_time_samplings(bytes: &[u8]) -> std::result::Result<Vec<TimeSampling>, String> {
    let mut c = Cursor { buf: bytes, pos: 0 };
    let mut out = Vec::new();
    while !c.done() {
        let k = out.len();
        let bad = || format!("time sampling {k} is truncated");
        c.u32().ok_or_else(bad)?;
        let per_cycle = c.f64().ok_or_else(bad)?;
        let n = c.u32().ok_or_else(bad)? as usize;
        if n > (bytes.len() - c.pos) / 8 {
            return Err(format!(
                "time sampling {k} claims {n} times, past the end of its data"
            ));
        }
        let times: Vec<f64> = (0..n).filter_map(|_| c.f64()).collect();
        if times.is_empty() || times.iter().any(|t| !t.is_finite()) || !per_cycle.is_finite() {
            return Err(format!(
                "time sampling {k}: expected finite times and time per cycle, at least one time"
            ));
        }
        out.push(TimeSampling { per_cycle, times });
    }
    if out.is_empty() {
        out.push(TimeSampling {
            per_cycle: 1.0,
            times: vec![0.0],
        });
    }
    Ok(out)
}

fn f64s(bytes: &[u8], pod: u8) -> Vec<f64> {
    match pod {
        POD_F32 => bytes
            .chunks_exact(4)
            .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64)
            .collect(),
        _ => bytes
            .chunks_exact(8)
            .map(|b| f64::from_le_bytes(b.try_into().unwrap_or_default()))
            .collect(),
    }
}

fn i32s(bytes: &[u8]) -> Vec<i64> {
    bytes
        .chunks_exact(4)
        .map(|b| i32::from_le_bytes([b[0], b[1], b[2], b[3]]) as i64)
        .collect()
}

/// An Xform above the mesh: its samples and time sampling, matrices cached per stored sample.
struct XformChain {
    ops: Option<Prop>,
    vals: Option<Prop>,
    path: String,
    cache: HashMap<usize, Mat4>,
}

/// Reads the animated mesh of an Alembic (Ogawa) file.
///
/// * `path`    an `.abc` file
/// * `object`  the PolyMesh to read: its full path (`/rig/body`) or its name (`body`); `None`:
///   the first animated one in depth-first file order (points sampled more than once, or an
///   animated Xform above it), else the first mesh (one frame)
///
/// Returns faces #F by 3 (fan triangles, counter-clockwise from Alembic's clockwise polygons),
/// one frame of #V by 3 world positions per sample of `P` at its sample times in seconds (per
/// sample of the most sampled Xform above it when `P` is constant), the mesh's name. Errors
/// name the file, the object, the property and the sample at fault: a topology that changes
/// over time, a file that is not Ogawa, offsets or counts past the end of the file.
pub fn read_alembic(path: &Path, object: Option<&str>) -> Result<BakedAnimation> {
    let mut a = Archive::open(path)?;
    let m = choose_mesh(&mut a, object)?;
    let mesh_path = a.objects[m].path.clone();
    let what = format!("mesh {mesh_path}");
    let geom = a
        .schema_props(m, ".geom")?
        .ok_or_else(|| a.err(format!("{what}: no .geom property")))?;
    let p = a.find(&geom, "P", PropKind::Array, &what)?.clone();
    let fi = a
        .find(&geom, ".faceIndices", PropKind::Array, &what)?
        .clone();
    let fc = a
        .find(&geom, ".faceCounts", PropKind::Array, &what)?
        .clone();
    if !(p.pod == POD_F32 || p.pod == POD_F64) || p.extent != 3 {
        return Err(a.err(format!(
            "{what}: P holds type {} extent {}: expected 3 float32 (V3f) or float64 per point",
            p.pod, p.extent
        )));
    }
    for q in [&fi, &fc] {
        if q.pod != POD_I32 || q.extent != 1 {
            return Err(a.err(format!(
                "{what}: {} holds type {} extent {}: expected int32",
                q.name, q.pod, q.extent
            )));
        }
    }
    if p.samples == 0 {
        return Err(a.err(format!("{what}: P has no sample")));
    }
    let indices = i32s(&a.sample(&fi, 0, &what)?);
    let counts = i32s(&a.sample(&fc, 0, &what)?);
    // Topology changing over time is refused: the frames must share one connectivity.
    for (q, first) in [(&fc, &counts), (&fi, &indices)] {
        for s in q.first_changed.max(1) as usize..=q.last_changed as usize {
            if i32s(&a.sample(q, s, &what)?) != *first {
                return Err(a.err(format!(
                    "{what}: {} changes at sample {s}: the topology changes over time, which is not supported (every frame must have the same faces)",
                    q.name
                )));
            }
        }
    }
    let p0 = a.sample(&p, 0, &what)?;
    let n = p0.len() / (POD_BYTES[p.pod as usize] * 3);
    let faces = triangulate(&counts, &indices, n).map_err(|e| a.err(format!("{what}: {e}")))?;
    let chain = xform_chain(&mut a, m)?;
    let ts = a.time_samplings[p.time_sampling].clone();
    // Frame times: P's, or those of the most sampled Xform when the points are constant.
    let times: Vec<f64> = if p.samples > 1 {
        (0..p.samples as usize).map(|i| ts.time(i)).collect()
    } else {
        let best = chain
            .iter()
            .filter_map(|x| x.vals.as_ref())
            .filter(|v| v.last_changed > 0)
            .max_by_key(|v| v.samples);
        match best {
            Some(v) => {
                let vts = &a.time_samplings[v.time_sampling];
                (0..v.samples as usize).map(|i| vts.time(i)).collect()
            }
            None => vec![ts.time(0)],
        }
    };
    if let Some(k) = times.iter().position(|t| !t.is_finite()) {
        return Err(a.err(format!("{what}: the time of sample {k} is not finite")));
    }
    if let Some(k) = times.windows(2).position(|w| w[1] <= w[0]) {
        return Err(a.err(format!(
            "{what}: sample times must increase: sample {k} is at {} s, sample {} at {} s",
            times[k],
            k + 1,
            times[k + 1]
        )));
    }
    // Decoded frames are bounded by the file size: repeated samples cost nothing in the file.
    let decoded = (times.len() as u64).saturating_mul(n as u64 * 12);
    if decoded > a.file_len.saturating_mul(64) + (256 << 20) {
        return Err(a.err(format!(
            "{what}: {} frames of {n} points would decode to {decoded} bytes, more than 64 times the file size",
            times.len()
        )));
    }
    let mut chain = chain;
    let mut frames = Vec::with_capacity(times.len());
    for (k, &t) in times.iter().enumerate() {
        let raw = if p.samples > 1 {
            a.sample(&p, k, &what)?
        } else {
            p0.clone()
        };
        let values = f64s(&raw, p.pod);
        if values.len() != n * 3 {
            return Err(a.err(format!(
                "{what}: P sample {k} has {} points but sample 0 has {n}: the topology changes over time, which is not supported",
                values.len() / 3
            )));
        }
        let world = world_matrix(&mut a, &mut chain, t)?;
        let pts: Vec<Point> = values
            .chunks_exact(3)
            .map(|v| apply(&world, [v[0], v[1], v[2]]))
            .collect();
        if let Some(i) = pts.iter().position(|q| q.iter().any(|x| !x.is_finite())) {
            return Err(a.err(format!("{what}: point {i} of sample {k} is not finite")));
        }
        frames.push(pts);
    }
    let name = mesh_path
        .rsplit('/')
        .next()
        .unwrap_or("alembic")
        .to_string();
    Ok(BakedAnimation {
        faces,
        frames,
        times,
        name,
    })
}

/// The mesh to read: `object` by full path or name, else the first animated one in depth-first
/// file order, else the first mesh.
fn choose_mesh(a: &mut Archive, object: Option<&str>) -> Result<usize> {
    let is_mesh = |s: &str| s.starts_with("AbcGeom_PolyMesh_v") || s.starts_with("AbcGeom_SubD_v");
    let meshes: Vec<usize> = (0..a.objects.len())
        .filter(|&i| is_mesh(&a.objects[i].schema))
        .collect();
    if meshes.is_empty() {
        return Err(a.err("no PolyMesh (or SubD) object in the Alembic file"));
    }
    let listing = meshes
        .iter()
        .map(|&i| a.objects[i].path.as_str())
        .collect::<Vec<_>>()
        .join(", ");
    let mut chosen = None;
    for &m in &meshes {
        let obj = &a.objects[m];
        let name = obj.path.rsplit('/').next().unwrap_or_default();
        if let Some(want) = object {
            if obj.path == want || name == want {
                chosen = Some(m);
                break;
            }
            continue;
        }
        let geom = a.schema_props(m, ".geom")?.unwrap_or_default();
        let p_changes = geom
            .iter()
            .find(|p| p.name == "P")
            .map_or(0, |p| p.last_changed);
        let animated = p_changes > 0
            || xform_chain(a, m)?
                .iter()
                .any(|x| x.vals.as_ref().is_some_and(|v| v.last_changed > 0));
        if animated {
            chosen = Some(m);
            break;
        }
    }
    Ok(match (chosen, object) {
        (Some(m), _) => m,
        (None, Some(want)) => {
            return Err(a.err(format!(
                "no mesh object {want} in the Alembic file: its meshes are {listing}"
            )))
        }
        (None, None) => meshes[0],
    })
}

/// The Xforms above mesh `m` that move it, nearest first, up to the first that does not inherit.
fn xform_chain(a: &mut Archive, m: usize) -> Result<Vec<XformChain>> {
    let mut out = Vec::new();
    let mut cur = a.objects[m].parent;
    while let Some(x) = cur {
        cur = a.objects[x].parent;
        if !a.objects[x].schema.starts_with("AbcGeom_Xform_v") {
            continue;
        }
        let path = a.objects[x].path.clone();
        let props = a.schema_props(x, ".xform")?.unwrap_or_default();
        let get = |name: &str| {
            props
                .iter()
                .find(|p| p.name == name && p.kind != PropKind::Compound)
                .cloned()
        };
        let (ops, vals, inherits) = (get(".ops"), get(".vals"), get(".inherits"));
        let stop = match &inherits {
            Some(p) if p.pod == POD_BOOL => {
                // Inheritance is taken from the first sample: it rarely changes over time.
                let b = a.sample(p, 0, &format!("xform {path}"))?;
                b.first() == Some(&0)
            }
            _ => false,
        };
        if let Some(o) = &ops {
            if o.pod != POD_U8 {
                return Err(a.err(format!(
                    "xform {path}: .ops holds type {}, expected uint8",
                    o.pod
                )));
            }
        }
        if let Some(v) = &vals {
            if !(v.pod == POD_F64 || v.pod == POD_F32) {
                return Err(a.err(format!(
                    "xform {path}: .vals holds type {}, expected float64",
                    v.pod
                )));
            }
        }
        out.push(XformChain {
            ops,
            vals,
            path,
            cache: HashMap::new(),
        });
        if stop {
            break;
        }
    }
    Ok(out)
}

/// The product of the local matrices of `chain` at time `t` (each Xform at its nearest sample).
fn world_matrix(a: &mut Archive, chain: &mut [XformChain], t: f64) -> Result<Mat4> {
    let mut world = IDENTITY;
    for x in chain.iter_mut() {
        let Some(ops) = x.ops.clone() else { continue };
        let (count, ts) = match &x.vals {
            Some(v) => (v.samples as usize, v.time_sampling),
            None => (0, ops.time_sampling),
        };
        let i = a.time_samplings[ts].near(t, count.max(1));
        let key = x.vals.as_ref().map_or(0, |v| v.stored(i));
        let local = match x.cache.get(&key) {
            Some(m) => *m,
            None => {
                let what = format!("xform {}", x.path);
                let op_bytes =
                    a.sample(&ops, i.min(ops.samples.saturating_sub(1) as usize), &what)?;
                let vals = match &x.vals {
                    Some(v) => f64s(&a.sample(v, i, &what)?, v.pod),
                    None => Vec::new(),
                };
                let m = xform_matrix(&op_bytes, &vals)
                    .map_err(|e| a.err(format!("{what}, sample {i}: {e}")))?;
                x.cache.insert(key, m);
                m
            }
        };
        world = mul(&world, &local);
    }
    Ok(world)
}

/// Fan-triangulates Alembic polygons (`counts`, `indices` into `n` points). Alembic winds
/// polygons clockwise; the triangles are counter-clockwise as in OBJ: (v0, v[j+1], v[j]).
pub(super) fn triangulate(
    counts: &[i64],
    indices: &[i64],
    n: usize,
) -> std::result::Result<Vec<[usize; 3]>, String> {
    let mut faces = Vec::new();
    let mut at = 0usize;
    for (f, &c) in counts.iter().enumerate() {
        if c < 0 {
            return Err(format!("face {f} has {c} vertices"));
        }
        let c = c as usize;
        let poly = indices.get(at..at.saturating_add(c)).ok_or_else(|| {
            format!(
                "face {f} needs indices {at}..{} but .faceIndices has {}",
                at.saturating_add(c),
                indices.len()
            )
        })?;
        at += c;
        if let Some(&v) = poly.iter().find(|&&v| v < 0 || v as usize >= n) {
            return Err(format!(
                "face {f} indexes point {v}, outside the {n} points"
            ));
        }
        for j in 1..c.saturating_sub(1) {
            faces.push([poly[0] as usize, poly[j + 1] as usize, poly[j] as usize]);
        }
    }
    if at != indices.len() {
        return Err(format!(
            "the face counts use {at} indices but .faceIndices has {}",
            indices.len()
        ));
    }
    Ok(faces)
}
