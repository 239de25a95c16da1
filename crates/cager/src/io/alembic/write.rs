//! Writes one animated PolyMesh under a static identity Xform as an Ogawa Alembic file.
//!
//! Layout: the header, then per frame the data of `P` and `.selfBnds` (streamed, fixed sizes),
//! then everything else (face lists, property and object headers, groups, time samplings,
//! metadata, the root group). Every size is known from the vertex and frame counts, so the tail
//! and the root offset are built before the first frame is written.

use std::io::Write;
use std::path::Path;

use super::ogawa::{header, NodeBuf, DATA_BIT, HEADER_LEN};
use super::read::{ACYCLIC_TPC, POD_BOOL, POD_F32, POD_F64, POD_I32};
use crate::io::AtomicFile;
use crate::{Error, Point, Result, TriMesh};

/// The Ogawa archive format version (root child 0).
const FILE_VERSION: i32 = 0;
/// The Alembic library version whose layout this follows (root child 1; readers need >= 9999).
const LIBRARY_VERSION: i32 = 10812;

/// Indexed metadata of the archive (entry 0 is the empty string, not stored).
const METADATA: [&str; 6] = [
    "interpretation=box",
    "geoScope=vtx;interpretation=point",
    "schema=AbcGeom_PolyMesh_v1;schemaBaseType=AbcGeom_GeomBase_v1",
    "schema=AbcGeom_PolyMesh_v1;schemaBaseType=AbcGeom_GeomBase_v1;schemaObjTitle=AbcGeom_PolyMesh_v1:.geom",
    "schema=AbcGeom_Xform_v3",
    "schema=AbcGeom_Xform_v3;schemaObjTitle=AbcGeom_Xform_v3:.xform",
];
const MD_BOX: u32 = 1;
const MD_POINT: u32 = 2;
const MD_GEOM: u32 = 3;
const MD_MESH_OBJECT: u8 = 4;
const MD_XFORM: u32 = 5;
const MD_XFORM_OBJECT: u8 = 6;

/// Property header flags (Alembic's Ogawa property header bit fields).
const HAS_TIME_SAMPLING: u32 = 0x100;
const HOMOGENOUS: u32 = 0x400;
const CONSTANT: u32 = 0x800;

/// A 128-bit FNV-1a digest: the sample key stored before each sample's values. Readers use keys
/// only to recognise repeated samples, so any digest that differs for different data will do.
pub(super) fn digest(bytes: &[u8]) -> [u8; 16] {
    const PRIME: u128 = 0x0000_0000_0100_0000_0000_0000_0000_013B;
    let mut h: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
    for &b in bytes {
        h ^= b as u128;
        h = h.wrapping_mul(PRIME);
    }
    h.to_le_bytes()
}

/// A sample's data: key then values.
fn keyed(values: &[u8]) -> Vec<u8> {
    let mut v = Vec::with_capacity(16 + values.len());
    v.extend_from_slice(&digest(values));
    v.extend_from_slice(values);
    v
}

/// One property header (size hint 2: every count and length as a u32).
struct PropHeader<'a> {
    name: &'a str,
    /// 0 compound, 1 scalar, 2 array.
    kind: u32,
    pod: u8,
    extent: u32,
    samples: u32,
    flags: u32,
    metadata: u32,
}

fn property_headers(props: &[PropHeader]) -> Vec<u8> {
    let mut out = Vec::new();
    for p in props {
        let mut info = p.kind | (2 << 2) | (p.metadata << 20);
        if p.kind != 0 {
            info |= ((p.pod as u32) << 4) | (p.extent << 12) | p.flags;
        }
        out.extend_from_slice(&info.to_le_bytes());
        if p.kind != 0 {
            out.extend_from_slice(&p.samples.to_le_bytes());
            if p.flags & HAS_TIME_SAMPLING != 0 {
                out.extend_from_slice(&1u32.to_le_bytes());
            }
        }
        out.extend_from_slice(&(p.name.len() as u32).to_le_bytes());
        out.extend_from_slice(p.name.as_bytes());
    }
    out
}

/// The child-headers data of the object at `path`: its child (name, metadata index) if any, then
/// the digests of its properties and of its children (readers use them to compare objects).
fn object_headers(child: Option<(&str, u8)>, path: &str) -> Vec<u8> {
    let mut out = Vec::new();
    if let Some((name, metadata)) = child {
        out.extend_from_slice(&(name.len() as u32).to_le_bytes());
        out.extend_from_slice(name.as_bytes());
        out.push(metadata);
    }
    out.extend_from_slice(&digest(format!("{path}/properties").as_bytes()));
    out.extend_from_slice(&digest(format!("{path}/children").as_bytes()));
    out
}

/// Uniform sampling `(step, [t0])` when the times are evenly spaced, else acyclic (every time).
fn time_sampling(times: &[f64]) -> (f64, Vec<f64>) {
    let f = times.len();
    if f == 1 {
        return (1.0, vec![times[0]]);
    }
    let step = (times[f - 1] - times[0]) / (f - 1) as f64;
    let uniform = times
        .iter()
        .enumerate()
        .all(|(k, &t)| (t - (times[0] + step * k as f64)).abs() <= 1e-9 * (1.0 + t.abs()));
    if uniform {
        (step, vec![times[0]])
    } else {
        (ACYCLIC_TPC, times.to_vec())
    }
}

/// Bytes of one frame's `P` data node and `.selfBnds` data node (size word included).
fn frame_node_sizes(n: usize) -> (u64, u64) {
    (8 + 16 + 12 * n as u64, 8 + 16 + 48)
}

/// Everything after the frames, built for `tail_start`; returns (bytes, root group offset).
fn build_tail(
    tail_start: u64,
    n: usize,
    faces: &[[usize; 3]],
    times: &[f64],
    name: &str,
) -> (Vec<u8>, u64) {
    let f = times.len();
    let (p_size, b_size) = frame_node_sizes(n);
    let stride = p_size + b_size;
    let mut t = NodeBuf::new(tail_start);
    // Faces: Alembic winds polygons clockwise.
    let indices: Vec<u8> = faces
        .iter()
        .flat_map(|&[a, b, c]| [a, c, b])
        .flat_map(|v| (v as i32).to_le_bytes())
        .collect();
    let counts: Vec<u8> = faces.iter().flat_map(|_| 3i32.to_le_bytes()).collect();
    let face_indices = t.data(&if indices.is_empty() {
        Vec::new()
    } else {
        keyed(&indices)
    });
    let face_counts = t.data(&if counts.is_empty() {
        Vec::new()
    } else {
        keyed(&counts)
    });
    let mut p_children = Vec::with_capacity(2 * f);
    let mut b_children = Vec::with_capacity(f);
    for k in 0..f as u64 {
        let at = HEADER_LEN + k * stride;
        p_children.extend([at | DATA_BIT, DATA_BIT]);
        b_children.push((at + p_size) | DATA_BIT);
    }
    let bounds = t.group(&b_children);
    let p = t.group(&p_children);
    let fi = t.group(&[face_indices, DATA_BIT]);
    let fc = t.group(&[face_counts, DATA_BIT]);
    let animated = if f > 1 { 0 } else { CONSTANT };
    let faces_prop = |name| PropHeader {
        name,
        kind: 2,
        pod: POD_I32,
        extent: 1,
        samples: f as u32,
        flags: HAS_TIME_SAMPLING | HOMOGENOUS | CONSTANT,
        metadata: 0,
    };
    let geom_headers = property_headers(&[
        PropHeader {
            name: ".selfBnds",
            kind: 1,
            pod: POD_F64,
            extent: 6,
            samples: f as u32,
            flags: HAS_TIME_SAMPLING | HOMOGENOUS | animated,
            metadata: MD_BOX,
        },
        PropHeader {
            name: "P",
            kind: 2,
            pod: POD_F32,
            extent: 3,
            samples: f as u32,
            flags: HAS_TIME_SAMPLING | animated,
            metadata: MD_POINT,
        },
        faces_prop(".faceIndices"),
        faces_prop(".faceCounts"),
    ]);
    let geom_headers = t.data(&geom_headers);
    let geom = t.group(&[bounds, p, fi, fc, geom_headers]);
    let mesh_props_headers = t.data(&property_headers(&[PropHeader {
        name: ".geom",
        kind: 0,
        pod: 0,
        extent: 0,
        samples: 0,
        flags: 0,
        metadata: MD_GEOM,
    }]));
    let mesh_props = t.group(&[geom, mesh_props_headers]);
    let shape = format!("{name}Shape");
    let mesh_path = format!("/{name}/{shape}");
    let mesh_hashes = t.data(&object_headers(None, &mesh_path));
    let mesh = t.group(&[mesh_props, mesh_hashes]);
    // The static identity Xform: `.inherits` only (no operations).
    let inherits_value = t.data(&keyed(&[1]));
    let inherits = t.group(&[inherits_value]);
    let xform_headers = t.data(&property_headers(&[PropHeader {
        name: ".inherits",
        kind: 1,
        pod: POD_BOOL,
        extent: 1,
        samples: 1,
        flags: HOMOGENOUS | CONSTANT,
        metadata: 0,
    }]));
    let xform_compound = t.group(&[inherits, xform_headers]);
    let xform_props_headers = t.data(&property_headers(&[PropHeader {
        name: ".xform",
        kind: 0,
        pod: 0,
        extent: 0,
        samples: 0,
        flags: 0,
        metadata: MD_XFORM,
    }]));
    let xform_props = t.group(&[xform_compound, xform_props_headers]);
    let xform_children = t.data(&object_headers(
        Some((&shape, MD_MESH_OBJECT)),
        &format!("/{name}"),
    ));
    let xform = t.group(&[xform_props, mesh, xform_children]);
    let top_children = t.data(&object_headers(Some((name, MD_XFORM_OBJECT)), ""));
    let top = t.group(&[0, xform, top_children]);
    // Archive: versions, top object, metadata, time samplings, indexed metadata.
    let version = t.data(&FILE_VERSION.to_le_bytes());
    let library = t.data(&LIBRARY_VERSION.to_le_bytes());
    let archive_md = t.data(b"_ai_Application=cager");
    let (per_cycle, ts_times) = time_sampling(times);
    let mut ts = Vec::new();
    for (max, tpc, list) in [(1u32, 1.0, vec![0.0]), (f as u32, per_cycle, ts_times)] {
        ts.extend_from_slice(&max.to_le_bytes());
        ts.extend_from_slice(&tpc.to_le_bytes());
        ts.extend_from_slice(&(list.len() as u32).to_le_bytes());
        list.iter()
            .for_each(|x: &f64| ts.extend_from_slice(&x.to_le_bytes()));
    }
    let ts = t.data(&ts);
    let mut md = Vec::new();
    for m in METADATA {
        md.push(m.len() as u8);
        md.extend_from_slice(m.as_bytes());
    }
    let md = t.data(&md);
    let root = t.group(&[version, library, top, archive_md, ts, md]);
    (t.bytes, root)
}

/// The object name written for the file `path`: its stem, characters outside `[A-Za-z0-9_]`
/// replaced by `_` (`mesh` if empty).
fn object_name(path: &Path) -> String {
    let stem = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let stem = stem.split('.').next().unwrap_or_default();
    let s: String = stem
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() {
        "mesh".into()
    } else {
        s
    }
}

/// Writes an animated mesh as an Alembic (Ogawa) file, atomically, streaming frame by frame.
///
/// * `path`   destination `.abc`
/// * `rest`   #V by 3 rest positions (unused: the frames carry the positions) and #F by 3 faces
/// * `names`  F frame names (F frames)
/// * `times`  F frame times in seconds, strictly increasing: uniform time sampling when evenly
///   spaced, acyclic otherwise
/// * `frame`  frame k → #V by 3 positions (called from several threads, 32 frames at a time)
/// * `progress`  called with (frames written, F)
///
/// The file holds Xform `/<stem>` (identity) over PolyMesh `/<stem>/<stem>Shape` with `P`
/// (float32), `.faceIndices`, `.faceCounts` (triangles, clockwise as Alembic winds them) and
/// `.selfBnds` per frame.
pub fn write_alembic(
    path: &Path,
    rest: &TriMesh,
    names: &[String],
    times: &[f64],
    frame: &(dyn Fn(usize) -> Result<Vec<Point>> + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<()> {
    let invalid = |m: String| Error::file(path, format!("cannot write: {m}"));
    let (n, f) = (rest.vertices.len(), names.len());
    super::super::check_sequence_output(path, rest, f, times)?;
    if n > i32::MAX as usize || f > u32::MAX as usize {
        return Err(invalid(format!(
            "{n} vertices, {f} frames: too many for Alembic's counts"
        )));
    }
    rest.validate_indices(&path.display().to_string())?;
    let (p_size, b_size) = frame_node_sizes(n);
    let tail_start = HEADER_LEN + f as u64 * (p_size + b_size);
    let (tail, root) = build_tail(tail_start, n, &rest.faces, times, &object_name(path));
    let mut out = AtomicFile::create(path)?;
    let io = |e: std::io::Error| Error::io(path, e);
    out.write_all(&header(root)).map_err(io)?;
    // Frames are computed a block at a time in parallel, written in order.
    const BLOCK: usize = 32;
    let mut values = Vec::with_capacity(12 * n);
    for start in (0..f).step_by(BLOCK) {
        let block: Vec<Vec<Point>> = crate::par_map_in_order(start..(start + BLOCK).min(f), frame)?;
        for (j, x) in block.iter().enumerate() {
            let k = start + j;
            if x.len() != n {
                return Err(invalid(format!(
                    "frame {k} has {} vertices, the rest mesh has {n}",
                    x.len()
                )));
            }
            values.clear();
            let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
            for (i, p) in x.iter().enumerate() {
                let q = p.map(|c| c as f32);
                if q.iter().any(|c| !c.is_finite()) {
                    return Err(invalid(format!(
                        "frame {k}, vertex {i}: position {p:?} is not a finite 32-bit float"
                    )));
                }
                for c in 0..3 {
                    lo[c] = lo[c].min(q[c] as f64);
                    hi[c] = hi[c].max(q[c] as f64);
                    values.extend_from_slice(&q[c].to_le_bytes());
                }
            }
            out.write_all(&((16 + values.len()) as u64).to_le_bytes())
                .and_then(|_| out.write_all(&digest(&values)))
                .and_then(|_| out.write_all(&values))
                .map_err(io)?;
            let bounds: Vec<u8> = lo.iter().chain(&hi).flat_map(|v| v.to_le_bytes()).collect();
            out.write_all(&64u64.to_le_bytes())
                .and_then(|_| out.write_all(&keyed(&bounds)))
                .map_err(io)?;
        }
        progress(start + block.len(), f);
    }
    out.write_all(&tail).map_err(io)?;
    out.commit()
}
