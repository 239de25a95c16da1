//! File input/output: triangle meshes (OBJ, OFF, PLY, each optionally gzip-compressed), Quake II
//! MD2 animations, PC2 / MDD point caches, glTF 2.0 animations (skinning, morph targets), FBX
//! animations (feature `fbx`), Alembic (Ogawa) and USD animated meshes, frame sequences read one
//! frame at a time, NumPy arrays, atomic writes.
//!
//! Vertex order is always the file's order (no renumbering, no dropping of unused vertices):
//! correspondence across the frames of an animation relies on it. Malformed input gives an
//! [`Error`] naming the file and the line or element, never a panic or an unbounded allocation.

mod alembic;
mod atomic;
#[cfg(feature = "draco")]
mod draco;
#[cfg(feature = "fbx")]
mod fbx;
mod frames;
mod glb;
mod gltf;
mod md2;
#[cfg(feature = "meshopt")]
mod meshopt;
mod npy;
mod obj;
mod off;
mod outputs;
mod ply;
mod pointcache;
mod text;
mod usd;

use std::io::{Read, Write};
use std::path::Path;

pub use alembic::{read_alembic, write_alembic};
pub use atomic::{atomic_write, atomic_write_bytes, AtomicFile, FolderOutput, INCOMPLETE_MARKER};
#[cfg(feature = "fbx")]
pub use fbx::read_fbx;
pub use frames::{
    check_frame_names, frame_name_problem, list_frame_files, natural_cmp, BakedAnimation,
    FrameOptions, FrameSource, MAX_FRAME_NAME_BYTES,
};
pub use glb::{write_glb_animation, GLB_FRAMES_PER_MESH};
pub use gltf::GltfAnimation;

pub use md2::{parse_md2, read_md2, Md2};
pub use npy::{read_npy, write_npy};
pub use obj::{write_obj, CoordPrecision, ObjFrameWriter};
pub use outputs::{check_output, OutputKind};
pub use pointcache::{write_point_cache, PointCache, PointCacheFormat, PointCacheWriter};
pub use usd::{parse_usda, read_usd, write_usda, UsdAnimation};

use crate::{Error, Result, TriMesh};

/// True if `path` ends in `.fbx` (any case).
pub(crate) fn is_fbx_path(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("fbx"))
}

/// Without the `fbx` feature an FBX file is refused with a message that says so.
#[cfg(not(feature = "fbx"))]
pub(crate) fn read_fbx(
    path: &Path,
    _animation: Option<usize>,
    _fps: Option<f64>,
) -> Result<BakedAnimation> {
    Err(Error::file(
        path,
        "this build of cager reads no FBX (built without its `fbx` feature): rebuild with it, or export the animation as glTF / PC2",
    ))
}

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
    let data = read_maybe_gzipped(path)?;
    parse_mesh(&data, format, path)
}

/// Parses the (uncompressed) bytes of a mesh file; `name_for_errors` names it in errors.
pub fn parse_mesh(data: &[u8], format: MeshFormat, name_for_errors: &Path) -> Result<TriMesh> {
    let path = name_for_errors;
    // A UTF-8 byte order mark (some Windows editors write one) is not part of the first line.
    let data = data.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(data);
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

/// Default cap on the bytes one gzip file may expand to (override: `CAGER_MAX_GUNZIP_BYTES`).
pub const DEFAULT_MAX_GUNZIP_BYTES: u64 = 4 << 30;
/// Default cap on expanded / compressed size (override: `CAGER_MAX_GUNZIP_RATIO`); files that
/// expand to at most [`GUNZIP_RATIO_FLOOR`] bytes are not held to it.
pub const DEFAULT_MAX_GUNZIP_RATIO: u64 = 100;
/// Expanded size below which the ratio limit does not apply (small, very regular files).
pub const GUNZIP_RATIO_FLOOR: u64 = 16 << 20;

/// Default cap on the frames one animation may be sampled to (override: `CAGER_MAX_FRAMES`).
pub const DEFAULT_MAX_FRAMES: u64 = 1_000_000;

/// The frame-count limit: `CAGER_MAX_FRAMES` or [`DEFAULT_MAX_FRAMES`]. A few bytes of glTF can
/// ask for millions of sampled frames; this refuses them before any work.
pub(crate) fn max_frames() -> Result<u64> {
    env_limit("CAGER_MAX_FRAMES", DEFAULT_MAX_FRAMES)
}

/// A positive integer from environment variable `var`, or `default` when it is unset.
pub(crate) fn env_limit(var: &str, default: u64) -> Result<u64> {
    match std::env::var(var) {
        Err(std::env::VarError::NotPresent) => Ok(default),
        Ok(v) => v
            .trim()
            .parse::<u64>()
            .ok()
            .filter(|&x| x > 0)
            .ok_or_else(|| {
                Error::Invalid(format!(
                    "environment variable {var}={v:?}: expected a positive whole number"
                ))
            }),
        Err(e) => Err(Error::Invalid(format!("environment variable {var}: {e}"))),
    }
}

/// Whether `bytes` start with the gzip magic number (1f 8b): how every reader tells a
/// compressed file, whatever its name.
pub(crate) fn is_gzip(bytes: &[u8]) -> bool {
    bytes.starts_with(&[0x1f, 0x8b])
}

/// The bytes of the file at `path`, gunzipped when [`is_gzip`] (within [`gunzip`]'s limits).
pub(crate) fn read_maybe_gzipped(path: &Path) -> Result<Vec<u8>> {
    let raw = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    if is_gzip(&raw) {
        gunzip(&raw, path)
    } else {
        Ok(raw)
    }
}

/// The decompressed bytes of a gzip file (every member), refusing a "gzip bomb": the output may
/// not exceed `CAGER_MAX_GUNZIP_BYTES` (default 4 GiB) nor, above 16 MiB, `CAGER_MAX_GUNZIP_RATIO`
/// (default 100) times the compressed size. Decoding stops at the limit: memory stays bounded.
/// The one gzip reader of every format (meshes, point caches, glTF).
fn gunzip(raw: &[u8], path: &Path) -> Result<Vec<u8>> {
    let max_bytes = env_limit("CAGER_MAX_GUNZIP_BYTES", DEFAULT_MAX_GUNZIP_BYTES)?;
    let ratio = env_limit("CAGER_MAX_GUNZIP_RATIO", DEFAULT_MAX_GUNZIP_RATIO)?;
    let by_ratio = (raw.len() as u64)
        .saturating_mul(ratio)
        .max(GUNZIP_RATIO_FLOOR);
    let limit = max_bytes.min(by_ratio);
    // The gzip trailer holds the uncompressed size mod 2^32: a capacity hint, capped.
    let hint = raw
        .len()
        .checked_sub(4)
        .and_then(|i| raw.get(i..))
        .and_then(|t| t.try_into().ok())
        .map_or(0, |t: [u8; 4]| u32::from_le_bytes(t) as u64)
        .min(limit);
    let mut out = Vec::with_capacity(usize::try_from(hint).unwrap_or(0));
    flate2::bufread::MultiGzDecoder::new(raw)
        .take(limit.saturating_add(1))
        .read_to_end(&mut out)
        .map_err(|e| Error::file(path, format!("bad gzip data: {e}")))?;
    if out.len() as u64 > limit {
        let why = if by_ratio < max_bytes {
            format!(
                "more than {ratio} times its {} compressed bytes (limit CAGER_MAX_GUNZIP_RATIO={ratio})",
                raw.len()
            )
        } else {
            format!("more than {max_bytes} bytes (limit CAGER_MAX_GUNZIP_BYTES={max_bytes})")
        };
        return Err(Error::file(
            path,
            format!(
                "refused: the gzip data expands to {why}; if the file is trusted, raise the limit \
                 by setting that environment variable"
            ),
        ));
    }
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
/// each optionally `.gz`, or `.abc`, or `.usda`) rather than a folder of mesh files.
pub fn is_animation_file(path: &Path) -> bool {
    PointCacheFormat::from_path(path).is_some()
        || gltf::is_glb_output(path)
        || alembic::is_alembic_path(path)
        || usd::is_usda_output(path)
}

/// `count` times k / `fps` (seconds), for outputs of inputs that store no time.
pub fn uniform_times(count: usize, fps: f64) -> Vec<f64> {
    (0..count).map(|k| k as f64 / fps).collect()
}

/// The frame times an output gets: every 1 / `fps` when a rate is asked for, else the input's
/// own `stored` times (when it had one per frame), else 30 frames per second.
pub fn output_times(stored: Option<&[f64]>, fps: Option<f64>, count: usize) -> Vec<f64> {
    match (fps, stored) {
        (Some(r), _) => uniform_times(count, r),
        (None, Some(t)) if t.len() == count => t.to_vec(),
        _ => uniform_times(count, 30.0),
    }
}

/// Checks frame times for writing: at least one, finite, strictly increasing.
pub(crate) fn check_times(times: &[f64]) -> std::result::Result<(), String> {
    if times.is_empty() {
        return Err("no frame times".into());
    }
    if let Some(k) = times.iter().position(|t| !t.is_finite()) {
        return Err(format!("frame {k}'s time {} is not finite", times[k]));
    }
    match times.windows(2).position(|w| w[1] <= w[0]) {
        Some(k) => Err(format!(
            "frame times must increase: frame {k} at {} s, frame {} at {} s",
            times[k],
            k + 1,
            times[k + 1]
        )),
        None => Ok(()),
    }
}

/// Writes a frame sequence as one animation file, chosen by the extension of `path`.
///
/// * `path`    `.pc2` / `.mdd` (point cache; the rest mesh goes beside it as `<stem>.rest.obj`,
///   the mesh to load the cache on), `.glb` (rest mesh + morph-target animation), each
///   optionally `.gz`, `.abc` (Alembic PolyMesh) or `.usda` (time-sampled points); written
///   atomically
/// * `rest`    #V by 3 rest positions and #F by 3 faces
/// * `names`   F frame names
/// * `times`   F frame times in seconds, increasing (MDD times, GLB keyframe times; PC2 stores
///   one sample per frame and no rate)
/// * `frame`   frame k → #V by 3 positions (called from several threads)
/// * `progress`  called with (frames written, F)
///
/// Returns the rest mesh file written beside a point cache (`None` for GLB, Alembic and USD).
pub fn write_animation(
    path: &Path,
    rest: &TriMesh,
    names: &[String],
    times: &[f64],
    frame: &(dyn Fn(usize) -> Result<Vec<crate::Point>> + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Option<std::path::PathBuf>> {
    if times.len() != names.len() {
        return Err(Error::file(
            path,
            format!(
                "cannot write: {} frame times for {} frames",
                times.len(),
                names.len()
            ),
        ));
    }
    if gltf::is_glb_output(path) {
        write_glb_animation(path, rest, names, times, frame, progress)?;
        return Ok(None);
    }
    if alembic::is_alembic_path(path) {
        write_alembic(path, rest, names, times, frame, progress)?;
        return Ok(None);
    }
    if usd::is_usda_output(path) {
        write_usda(path, rest, names, times, frame, progress)?;
        return Ok(None);
    }
    if PointCacheFormat::from_path(path).is_none() {
        return Err(Error::file(
            path,
            "unknown animation extension: expected .pc2, .mdd or .glb (optionally followed by .gz), .abc or .usda",
        ));
    }
    let f = names.len();
    let mut w = PointCacheWriter::create_timed(path, rest.vertices.len(), times)?;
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

/// Checks what every sequence writer needs before touching the disk: vertices and frames,
/// face indices in range, and one finite, strictly increasing time per frame.
pub(crate) fn check_sequence_output(
    path: &Path,
    rest: &TriMesh,
    frames: usize,
    times: &[f64],
) -> Result<()> {
    let invalid = |m: String| Error::file(path, format!("cannot write: {m}"));
    let n = rest.vertices.len();
    if n == 0 || frames == 0 {
        return Err(invalid(format!(
            "{n} vertices and {frames} frames: both must be positive"
        )));
    }
    if times.len() != frames {
        return Err(invalid(format!(
            "{} frame times for {frames} frames",
            times.len()
        )));
    }
    check_times(times).map_err(invalid)?;
    rest.validate_indices(&path.display().to_string())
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
