//! File input/output: triangle meshes (OBJ, OFF, PLY, each optionally gzip-compressed), Quake II
//! MD2 animations, PC2 / MDD point caches, glTF 2.0 animations (skinning, morph targets), frame
//! sequences read one frame at a time, NumPy arrays, atomic writes.
//!
//! Vertex order is always the file's order (no renumbering, no dropping of unused vertices):
//! correspondence across the frames of an animation relies on it. Malformed input gives an
//! [`Error`] naming the file and the line or element, never a panic or an unbounded allocation.

mod atomic;
mod frames;
mod gltf;
mod md2;
mod npy;
mod obj;
mod off;
mod outputs;
mod ply;
mod pointcache;
mod text;

use std::io::{Read, Write};
use std::path::Path;

pub use atomic::{atomic_write, atomic_write_bytes, AtomicFile, FolderOutput, INCOMPLETE_MARKER};
pub use frames::{list_frame_files, natural_cmp, BakedAnimation, FrameOptions, FrameSource};
pub use gltf::{write_glb_animation, GltfAnimation};

pub use md2::{parse_md2, read_md2, Md2};
pub use npy::{read_npy, write_npy};
pub use obj::{write_obj, CoordPrecision, ObjFrameWriter};
pub use outputs::{check_output, OutputKind};
pub use pointcache::{write_point_cache, PointCache, PointCacheFormat, PointCacheWriter};

use crate::{Error, Result, TriMesh};

/// A mesh file format, chosen by file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshFormat {
    Obj,
    Off,
    Ply,
}

impl MeshFormat {
    /// The format of `path` from its extension, ignoring a trailing `.gz` and case
    /// (`a.OBJ`, `a.ply.gz`); `None` if it is not a mesh extension.
    pub fn from_path(path: &Path) -> Option<MeshFormat> {
        split_mesh_name(path).map(|(f, _, _)| f)
    }
}

/// (format, gzip extension?, stem) of a mesh file name.
fn split_mesh_name(path: &Path) -> Option<(MeshFormat, bool, String)> {
    let name = path.file_name()?.to_string_lossy();
    let lower = name.to_ascii_lowercase();
    let (base, gz) = match lower.strip_suffix(".gz") {
        Some(b) => (b, true),
        None => (lower.as_str(), false),
    };
    let (stem_len, format) = [
        (".obj", MeshFormat::Obj),
        (".off", MeshFormat::Off),
        (".ply", MeshFormat::Ply),
    ]
    .iter()
    .find_map(|(ext, f)| base.strip_suffix(ext).map(|s| (s.len(), *f)))?;
    // ASCII lowering keeps byte lengths, so the stem is a prefix of the original name.
    let stem = name.get(..stem_len).unwrap_or_default().to_string();
    Some((format, gz, stem))
}

/// The file name of a mesh file without its mesh extension(s): `mesh_0003` for `mesh_0003.obj.gz`.
pub(crate) fn mesh_stem(path: &Path) -> String {
    match split_mesh_name(path) {
        Some((_, _, stem)) => stem,
        None => path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default(),
    }
}

/// Reads a triangle mesh.
///
/// * `path`  an `.obj`, `.off` or `.ply` file (ascii or binary, either endianness), optionally
///   gzip-compressed (detected by its magic bytes; the format comes from the extension before `.gz`)
///
/// Returns `vertices` #V by 3 in the file's order (unused vertices kept) and `faces` #F by 3;
/// polygons are fan-triangulated. Errors name the file and the line (text) or element (binary).
pub fn read_mesh(path: &Path) -> Result<TriMesh> {
    let format = MeshFormat::from_path(path).ok_or_else(|| {
        Error::file(
            path,
            "unknown mesh extension: expected .obj, .off or .ply, optionally followed by .gz",
        )
    })?;
    let raw = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let data = if raw.starts_with(&[0x1f, 0x8b]) {
        gunzip(&raw, path)?
    } else {
        raw
    };
    parse_mesh(&data, format, path)
}

/// Parses the (uncompressed) bytes of a mesh file; `name_for_errors` names it in errors.
pub fn parse_mesh(data: &[u8], format: MeshFormat, name_for_errors: &Path) -> Result<TriMesh> {
    let path = name_for_errors;
    let mesh = match format {
        MeshFormat::Obj => obj::parse_obj(data, path)?,
        MeshFormat::Off => off::parse_off(data, path)?,
        MeshFormat::Ply => ply::parse_ply(data, path)?,
    };
    if mesh.vertices.is_empty() {
        return Err(Error::file(path, "empty mesh: no vertices"));
    }
    Ok(mesh)
}

fn gunzip(raw: &[u8], path: &Path) -> Result<Vec<u8>> {
    // The gzip trailer holds the uncompressed size mod 2^32: a capacity hint, capped.
    let hint = raw
        .len()
        .checked_sub(4)
        .and_then(|i| raw.get(i..))
        .and_then(|t| t.try_into().ok())
        .map_or(0, |t: [u8; 4]| u32::from_le_bytes(t) as usize)
        .min(raw.len().saturating_mul(64));
    let mut out = Vec::with_capacity(hint);
    flate2::bufread::MultiGzDecoder::new(raw)
        .read_to_end(&mut out)
        .map_err(|e| Error::file(path, format!("bad gzip data: {e}")))?;
    Ok(out)
}

/// Writes a triangle mesh, atomically (see [`atomic_write`]).
///
/// * `path`  `.obj`, `.off` (text, round-trip precision) or `.ply` (binary little endian,
///   double coordinates), optionally followed by `.gz` for gzip compression
/// * `mesh`  #V by 3 vertices (finite) and #F by 3 faces indexing them
pub fn write_mesh(path: &Path, mesh: &TriMesh) -> Result<()> {
    let (format, gz, _) = split_mesh_name(path).ok_or_else(|| {
        Error::file(
            path,
            "unknown mesh extension: expected .obj, .off or .ply, optionally followed by .gz",
        )
    })?;
    mesh.validate_indices(&path.display().to_string())?;
    let body = |w: &mut dyn Write| -> std::io::Result<()> {
        match format {
            MeshFormat::Obj => obj::write_obj(&mut *w, &mesh.vertices, &mesh.faces),
            MeshFormat::Off => off::write_off(w, mesh),
            MeshFormat::Ply => ply::write_ply(w, mesh),
        }
    };
    atomic_write(path, |w| {
        if gz {
            let mut enc = flate2::write::GzEncoder::new(w, flate2::Compression::new(6));
            body(&mut enc)?;
            enc.finish()?;
            Ok(())
        } else {
            body(w)
        }
    })
}

/// True if `path` names a sequence file that [`write_animation`] writes (`.pc2`, `.mdd`, `.glb`,
/// each optionally `.gz`) rather than a folder of mesh files.
pub fn is_animation_file(path: &Path) -> bool {
    PointCacheFormat::from_path(path).is_some() || gltf::is_glb_output(path)
}

/// Writes a frame sequence as one animation file, chosen by the extension of `path`.
///
/// * `path`    `.pc2` / `.mdd` (point cache; the rest mesh goes beside it as `<stem>.rest.obj`,
///   the mesh to load the cache on) or `.glb` (rest mesh + morph-target animation); each
///   optionally `.gz`; written atomically
/// * `rest`    #V by 3 rest positions and #F by 3 faces
/// * `names`   F frame names
/// * `fps`     frame rate (MDD times, GLB keyframe times; PC2 stores one sample per frame)
/// * `frame`   frame k → #V by 3 positions (called from several threads)
/// * `progress`  called with (frames written, F)
///
/// Returns the rest mesh file written beside a point cache (`None` for GLB).
pub fn write_animation(
    path: &Path,
    rest: &TriMesh,
    names: &[String],
    fps: f64,
    frame: &(dyn Fn(usize) -> Result<Vec<crate::Point>> + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Option<std::path::PathBuf>> {
    if gltf::is_glb_output(path) {
        write_glb_animation(path, rest, names, fps, frame, progress)?;
        return Ok(None);
    }
    if PointCacheFormat::from_path(path).is_none() {
        return Err(Error::file(
            path,
            "unknown animation extension: expected .pc2, .mdd or .glb, optionally followed by .gz",
        ));
    }
    let f = names.len();
    let mut w = PointCacheWriter::create(path, rest.vertices.len(), f, fps)?;
    // Frames are computed a block at a time in parallel, written in order.
    const BLOCK: usize = 32;
    for start in (0..f).step_by(BLOCK) {
        let block: Vec<Vec<crate::Point>> =
            crate::par_map_in_order(start..(start + BLOCK).min(f), frame)?;
        for x in &block {
            w.push_frame(x)?;
        }
        progress(start + block.len(), f);
    }
    let rest_path = rest_mesh_path(path);
    write_mesh(&rest_path, rest)?;
    w.finish()?;
    Ok(Some(rest_path))
}

/// `<stem>.rest.obj` beside a point cache `<stem>.pc2[.gz]` / `<stem>.mdd[.gz]`.
pub fn rest_mesh_path(cache: &Path) -> std::path::PathBuf {
    let name = cache
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let lower = name.to_ascii_lowercase();
    let base = lower.strip_suffix(".gz").unwrap_or(&lower);
    let stem_len = [".pc2", ".mdd", ".glb"]
        .iter()
        .find_map(|e| base.strip_suffix(e).map(str::len))
        .unwrap_or(base.len());
    cache.with_file_name(format!(
        "{}.rest.obj",
        name.get(..stem_len).unwrap_or("cache")
    ))
}
