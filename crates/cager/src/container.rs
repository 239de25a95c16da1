//! The `.cager` file: a versioned, little-endian, checksummed binary container that holds one
//! CageR result (rest mesh, rest cage, handle rows, one fitted cage per frame, metadata).
//!
//! Layout (the full specification, written for readers in other languages, is `docs/format.md`):
//!
//! ```text
//! offset  size  field
//!      0     8  magic "CAGER\0\r\n"        (the \r\n catches text-mode line-ending mangling)
//!      8     4  u32 format version (1, or 2 when META stores coordinate parameters)
//!     12     4  u32 flags (0)
//!     16     4  u32 section count S
//!     20        S sections, each: 4-byte ASCII tag, u64 payload length, u32 CRC-32 of the payload,
//!               then the payload
//! ```
//!
//! Sections of version 1: `MESH`, `CAGE`, `HNDL`, `FRMS`, `META` (all required; readers do not
//! depend on their order and skip tags they do not know). Writers emit them in that order, so the
//! streaming [`CagerWriter`] and [`CagerFile::write`] produce identical bytes.
//!
//! Reading validates everything before returning: magic, version, every section length against
//! the file size, every CRC, counts against payload sizes (before allocating), index ranges, and
//! finiteness. No input makes the reader panic or allocate more than the file's own size.

use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use serde::{Deserialize, Serialize};

use crate::{Error, Point, Result, TriMesh};

/// The newest container format version this code writes and reads. Version 2 adds
/// `META.coordinate_params` (the parameters of coordinates other than MVC, e.g. the harmonic grid
/// resolution); files without them are written as version 1, byte-identical to older writers.
pub const FORMAT_VERSION: u32 = 2;

/// The 8 magic bytes every `.cager` file starts with.
const MAGIC: [u8; 8] = *b"CAGER\0\r\n";
/// Magic, version, flags, section count.
const FILE_HEADER_LEN: usize = 20;
/// Tag, payload length, CRC.
const SECTION_HEADER_LEN: usize = 16;
/// Number of sections a version 1 writer emits.
const SECTION_COUNT: u32 = 5;

const TAG_META: [u8; 4] = *b"META";
const TAG_MESH: [u8; 4] = *b"MESH";
const TAG_CAGE: [u8; 4] = *b"CAGE";
const TAG_HNDL: [u8; 4] = *b"HNDL";
const TAG_FRMS: [u8; 4] = *b"FRMS";

/// Written into `META.created_by`.
const CREATED_BY: &str = concat!("cager ", env!("CARGO_PKG_VERSION"));

/// Everything in a `.cager` file but the per-frame cages and the summary.
#[derive(Clone, Debug, PartialEq)]
pub struct CagerHeader {
    /// Rest mesh: n vertices, f triangles (indices < n, stored as u32).
    pub rest_mesh: TriMesh,
    /// Rest cage: m vertices, g triangles (indices < m, stored as u32).
    pub rest_cage: TriMesh,
    /// k distinct handle row indices into the rest mesh vertices (each < n).
    pub handles: Vec<usize>,
    /// Name of the cage coordinates that define Φ (`"mvc"`: mean value coordinates,
    /// `"harmonic"`: harmonic coordinates).
    pub coordinates: String,
    /// Parameters of those coordinates, JSON (`{"resolution": 64}` for harmonic); null for MVC,
    /// which has none, and in version 1 files.
    pub coordinate_params: serde_json::Value,
    /// Solver parameters, free-form JSON.
    pub params: serde_json::Value,
    /// One name per frame: F names for the F cages.
    pub frame_names: Vec<String>,
    /// Where the frames were read from when the file was made (an absolute path to a folder or
    /// an `.md2` file), so that a later report can find them; `None` when unknown (older files,
    /// explicit file lists). Stored in META only when present.
    pub source: Option<String>,
    /// The input's time of each frame in seconds (F, increasing) when it stored them (glTF,
    /// MDD, FBX, Alembic, USD), so that animation outputs keep the input's timing; `None` for
    /// inputs without times (mesh folders, MD2, PC2) and older files. Stored in META when present.
    pub frame_times: Option<Vec<f64>>,
}

impl CagerHeader {
    /// The coordinates (and parameters) the file names; errors for ones this build does not know.
    pub fn coords(&self) -> Result<crate::coords::Coordinates> {
        crate::coords::Coordinates::from_stored(&self.coordinates, &self.coordinate_params)
            .map_err(|e| Error::Invalid(format!("the file's cage coordinates: {e}")))
    }

    /// Sets the coordinates' name and parameters.
    pub fn set_coords(&mut self, coords: crate::coords::Coordinates) {
        use crate::coords::CageCoordinates;
        self.coordinates = coords.name().to_string();
        self.coordinate_params = coordinate_params_of(coords);
    }

    /// Φ of the rest mesh w.r.t. the rest cage (n × m), recomputed with the coordinates the file
    /// names: a file made with coordinates this build does not know is refused, not misread.
    pub fn rest_coordinates(&self) -> Result<faer::Mat<f64>> {
        use crate::coords::CageCoordinates;
        crate::parallel::fix_linear_algebra_parallelism();
        self.coords()?.compute(
            &self.rest_cage.vertices,
            &self.rest_cage.faces,
            &self.rest_mesh.vertices,
        )
    }
}

/// What `coordinate_params` stores for `coords`: null when they have no parameters (MVC), so
/// that such files stay version 1.
pub(crate) fn coordinate_params_of(coords: crate::coords::Coordinates) -> serde_json::Value {
    let p = coords.params();
    if p.as_object().is_some_and(|o| o.is_empty()) {
        serde_json::Value::Null
    } else {
        p
    }
}

/// The version a file with this header is written as: 2 when META stores coordinate
/// parameters, else 1 (readable by every reader).
fn version_for(h: &CagerHeader) -> u32 {
    if h.coordinate_params.is_null() {
        1
    } else {
        FORMAT_VERSION
    }
}

/// A whole `.cager` file in memory (cages are small: F × m × 3 f32).
#[derive(Clone, Debug, PartialEq)]
pub struct CagerFile {
    pub header: CagerHeader,
    /// F cages of m vertices each (m = `header.rest_cage.vertices.len()`), frame-major.
    pub cages: Vec<Vec<[f32; 3]>>,
    /// Free-form metrics of the fit, JSON.
    pub summary: serde_json::Value,
}

impl CagerFile {
    /// Reads and fully validates the `.cager` file at `path`.
    pub fn read(path: &Path) -> Result<CagerFile> {
        let data = std::fs::read(path).map_err(|e| Error::io(path, e))?;
        CagerFile::from_bytes(&data, path)
    }

    /// Parses and fully validates a `.cager` file held in memory; `path` only names it in errors.
    pub fn from_bytes(data: &[u8], path: &Path) -> Result<CagerFile> {
        decode(data).map_err(|error| Error::Container {
            path: path.to_path_buf(),
            error: Box::new(error),
        })
    }

    /// The file's bytes, exactly as [`CagerFile::write`] stores them.
    ///
    /// Errors (`Error::Invalid`) if the content would not read back: an index out of range or
    /// beyond u32, repeated handles, a non-finite coordinate, or cage/frame counts that disagree.
    pub fn to_bytes(&self) -> Result<Vec<u8>> {
        self.validate().map_err(|e| Error::Invalid(e.to_string()))?;
        let h = &self.header;
        let m = h.rest_cage.vertices.len();
        let frms_len =
            frms_payload_len(self.cages.len(), m).map_err(|e| Error::Invalid(e.to_string()))?;
        let mut out = Vec::new();
        out.extend_from_slice(&file_header(version_for(h)));
        for (tag, payload) in [
            (TAG_MESH, mesh_payload(&h.rest_mesh)),
            (TAG_CAGE, mesh_payload(&h.rest_cage)),
            (TAG_HNDL, handles_payload(&h.handles)),
        ] {
            push_section(&mut out, tag, &payload);
        }
        let mut frms = Vec::with_capacity(usize::try_from(frms_len).unwrap_or(0));
        frms.extend_from_slice(&(self.cages.len() as u64).to_le_bytes());
        frms.extend_from_slice(&(m as u64).to_le_bytes());
        for cage in &self.cages {
            for p in cage {
                for c in p {
                    frms.extend_from_slice(&c.to_le_bytes());
                }
            }
        }
        push_section(&mut out, TAG_FRMS, &frms);
        push_section(&mut out, TAG_META, &meta_payload(h, &self.summary)?);
        Ok(out)
    }

    /// Writes the file atomically: a temporary file in the same folder, fsync, rename.
    /// On any error the destination is left untouched and the temporary file is removed.
    pub fn write(&self, path: &Path) -> Result<()> {
        let bytes = self
            .to_bytes()
            .map_err(|e| Error::Invalid(format!("{}: cannot write: {e}", path.display())))?;
        let mut tmp = TempFile::create(path)?;
        tmp.write_all(&bytes)?;
        tmp.commit(path)
    }

    /// Cage of frame `k` as f64 points (m × 3). Panics if `k >= self.frame_count()`.
    pub fn cage_f64(&self, k: usize) -> Vec<Point> {
        self.cages[k]
            .iter()
            .map(|p| [p[0] as f64, p[1] as f64, p[2] as f64])
            .collect()
    }

    /// Number of frames F.
    pub fn frame_count(&self) -> usize {
        self.cages.len()
    }

    fn validate(&self) -> Msg<()> {
        validate_header(&self.header)?;
        let f = self.header.frame_names.len();
        if self.cages.len() != f {
            return Err(ContainerError::CagesAndNames {
                cages: self.cages.len(),
                names: f,
            });
        }
        let m = self.header.rest_cage.vertices.len();
        for (k, cage) in self.cages.iter().enumerate() {
            if cage.len() != m {
                return Err(ContainerError::FrameCageSize {
                    frame: k,
                    found: cage.len(),
                    expected: m,
                });
            }
            if let Some(i) = cage.iter().position(|p| !p.iter().all(|c| c.is_finite())) {
                return Err(ContainerError::NonFiniteCage {
                    at: String::new(),
                    frame: k,
                    vertex: i,
                    value: cage[i],
                });
            }
        }
        Ok(())
    }
}

/// Streaming writer: frames are appended one at a time (memory does not grow with F); the file
/// appears atomically at [`CagerWriter::finish`]. Dropping the writer before `finish` removes the
/// temporary file and leaves the destination as it was.
///
/// Produces exactly the bytes [`CagerFile::write`] would for the same content.
#[derive(Debug)]
pub struct CagerWriter {
    dest: PathBuf,
    tmp: TempFile,
    coordinates: String,
    coordinate_params: serde_json::Value,
    params: serde_json::Value,
    frame_names: Vec<String>,
    source: Option<String>,
    frame_times: Option<Vec<f64>>,
    /// Vertices per cage.
    m: usize,
    pushed: usize,
    /// Byte offset of the FRMS CRC field, patched at finish.
    frms_crc_at: u64,
    frms_crc: crc32fast::Hasher,
    /// Reused f32 encoding buffer (m × 12 bytes).
    buf: Vec<u8>,
}

impl CagerWriter {
    /// Starts writing `path` through a temporary file in the same folder.
    /// The frame count F is `header.frame_names.len()`; exactly F cages must be pushed.
    pub fn create(path: &Path, header: &CagerHeader) -> Result<CagerWriter> {
        let invalid =
            |e: ContainerError| Error::Invalid(format!("{}: cannot write: {e}", path.display()));
        validate_header(header).map_err(invalid)?;
        let m = header.rest_cage.vertices.len();
        let frames = header.frame_names.len();
        let frms_len = frms_payload_len(frames, m).map_err(invalid)?;
        // Fail on a bad META before touching the disk.
        meta_payload(header, &serde_json::Value::Null)?;

        let mut tmp = TempFile::create(path)?;
        let mut head = Vec::new();
        head.extend_from_slice(&file_header(version_for(header)));
        push_section(&mut head, TAG_MESH, &mesh_payload(&header.rest_mesh));
        push_section(&mut head, TAG_CAGE, &mesh_payload(&header.rest_cage));
        push_section(&mut head, TAG_HNDL, &handles_payload(&header.handles));
        let frms_crc_at = (head.len() + 12) as u64;
        head.extend_from_slice(&TAG_FRMS);
        head.extend_from_slice(&frms_len.to_le_bytes());
        head.extend_from_slice(&0u32.to_le_bytes()); // CRC, patched at finish
        let mut prefix = Vec::with_capacity(16);
        prefix.extend_from_slice(&(frames as u64).to_le_bytes());
        prefix.extend_from_slice(&(m as u64).to_le_bytes());
        let mut frms_crc = crc32fast::Hasher::new();
        frms_crc.update(&prefix);
        head.extend_from_slice(&prefix);
        tmp.write_all(&head)?;
        Ok(CagerWriter {
            dest: path.to_path_buf(),
            tmp,
            coordinates: header.coordinates.clone(),
            coordinate_params: header.coordinate_params.clone(),
            params: header.params.clone(),
            frame_names: header.frame_names.clone(),
            source: header.source.clone(),
            frame_times: header.frame_times.clone(),
            m,
            pushed: 0,
            frms_crc_at,
            frms_crc,
            buf: Vec::with_capacity(m * 12),
        })
    }

    /// Appends the next frame's cage (m points), stored as f32.
    ///
    /// Errors, writing nothing, if the length is not m, a coordinate is not finite or overflows
    /// f32, or all F frames were already pushed.
    pub fn push_cage(&mut self, cage: &[Point]) -> Result<()> {
        let frames = self.frame_names.len();
        let invalid =
            |msg: String| Error::Invalid(format!("{}: cannot write: {msg}", self.dest.display()));
        if self.pushed >= frames {
            return Err(invalid(format!("all {frames} frames were already pushed")));
        }
        let k = self.pushed;
        if cage.len() != self.m {
            return Err(invalid(format!(
                "cage of frame {k} has {} vertices, the rest cage has {}",
                cage.len(),
                self.m
            )));
        }
        self.buf.clear();
        for (i, p) in cage.iter().enumerate() {
            for &c in p {
                let s = c as f32;
                if !s.is_finite() {
                    return Err(invalid(format!(
                        "cage of frame {k}: vertex {i} coordinate {c} is not a finite f32"
                    )));
                }
                self.buf.extend_from_slice(&s.to_le_bytes());
            }
        }
        self.tmp.write_all(&self.buf)?;
        self.frms_crc.update(&self.buf);
        self.pushed += 1;
        Ok(())
    }

    /// Writes META (with `summary`), patches the FRMS checksum, fsyncs and renames the file into
    /// place. Errors, leaving no file behind, if fewer than F frames were pushed.
    pub fn finish(mut self, summary: &serde_json::Value) -> Result<()> {
        let frames = self.frame_names.len();
        if self.pushed != frames {
            return Err(Error::Invalid(format!(
                "{}: cannot write: only {} of the {frames} frames were pushed",
                self.dest.display(),
                self.pushed
            )));
        }
        let header = MetaOut {
            coordinates: &self.coordinates,
            coordinate_params: &self.coordinate_params,
            params: &self.params,
            frame_names: &self.frame_names,
            source: self.source.as_deref(),
            frame_times: self.frame_times.as_deref(),
            summary,
            created_by: CREATED_BY,
        };
        let meta = serde_json::to_vec(&header)
            .map_err(|e| Error::Invalid(format!("cannot encode META: {e}")))?;
        let mut tail = Vec::with_capacity(meta.len() + SECTION_HEADER_LEN);
        push_section(&mut tail, TAG_META, &meta);
        self.tmp.write_all(&tail)?;
        let crc = std::mem::take(&mut self.frms_crc).finalize();
        self.tmp.patch(self.frms_crc_at, &crc.to_le_bytes())?;
        self.tmp.commit(&self.dest)
    }
}

impl Drop for CagerWriter {
    /// Removes the temporary file if [`CagerWriter::finish`] did not complete.
    fn drop(&mut self) {
        self.tmp.discard();
    }
}

// ---------------------------------------------------------------------------------------------
// Encoding

fn file_header(version: u32) -> [u8; FILE_HEADER_LEN] {
    let mut h = [0u8; FILE_HEADER_LEN];
    h[..8].copy_from_slice(&MAGIC);
    h[8..12].copy_from_slice(&version.to_le_bytes());
    h[12..16].copy_from_slice(&0u32.to_le_bytes());
    h[16..20].copy_from_slice(&SECTION_COUNT.to_le_bytes());
    h
}

fn push_section(out: &mut Vec<u8>, tag: [u8; 4], payload: &[u8]) {
    out.extend_from_slice(&tag);
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&crc32fast::hash(payload).to_le_bytes());
    out.extend_from_slice(payload);
}

/// u64 n, u64 f, n × 3 f64, f × 3 u32 (indices already validated to fit u32).
fn mesh_payload(mesh: &TriMesh) -> Vec<u8> {
    let mut p = Vec::with_capacity(16 + 24 * mesh.vertices.len() + 12 * mesh.faces.len());
    p.extend_from_slice(&(mesh.vertices.len() as u64).to_le_bytes());
    p.extend_from_slice(&(mesh.faces.len() as u64).to_le_bytes());
    for v in &mesh.vertices {
        for c in v {
            p.extend_from_slice(&c.to_le_bytes());
        }
    }
    for t in &mesh.faces {
        for &i in t {
            p.extend_from_slice(&(i as u32).to_le_bytes());
        }
    }
    p
}

/// u64 k, k × u32.
fn handles_payload(handles: &[usize]) -> Vec<u8> {
    let mut p = Vec::with_capacity(8 + 4 * handles.len());
    p.extend_from_slice(&(handles.len() as u64).to_le_bytes());
    for &h in handles {
        p.extend_from_slice(&(h as u32).to_le_bytes());
    }
    p
}

#[derive(Serialize)]
struct MetaOut<'a> {
    coordinates: &'a str,
    #[serde(skip_serializing_if = "serde_json::Value::is_null")]
    coordinate_params: &'a serde_json::Value,
    params: &'a serde_json::Value,
    frame_names: &'a [String],
    #[serde(skip_serializing_if = "Option::is_none")]
    source: Option<&'a str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    frame_times: Option<&'a [f64]>,
    summary: &'a serde_json::Value,
    created_by: &'a str,
}

#[derive(Deserialize)]
struct MetaIn {
    coordinates: String,
    #[serde(default)]
    coordinate_params: serde_json::Value,
    #[serde(default)]
    params: serde_json::Value,
    frame_names: Vec<String>,
    #[serde(default)]
    source: Option<String>,
    #[serde(default)]
    frame_times: Option<Vec<f64>>,
    #[serde(default)]
    summary: serde_json::Value,
}

fn meta_payload(h: &CagerHeader, summary: &serde_json::Value) -> Result<Vec<u8>> {
    serde_json::to_vec(&MetaOut {
        coordinates: &h.coordinates,
        coordinate_params: &h.coordinate_params,
        params: &h.params,
        frame_names: &h.frame_names,
        source: h.source.as_deref(),
        frame_times: h.frame_times.as_deref(),
        summary,
        created_by: CREATED_BY,
    })
    .map_err(|e| Error::Invalid(format!("cannot encode META: {e}")))
}

/// 16 + 12 F m, or an error if it overflows.
fn frms_payload_len(frames: usize, m: usize) -> Msg<u64> {
    (frames as u64)
        .checked_mul(m as u64)
        .and_then(|x| x.checked_mul(12))
        .and_then(|x| x.checked_add(16))
        .ok_or(ContainerError::TooManyFrames {
            frames,
            vertices: m,
        })
}

/// Everything a reader will check, so that no writer produces a file its reader refuses.
fn validate_header(h: &CagerHeader) -> Msg<()> {
    crate::io::check_frame_names(&h.frame_names).map_err(|error| ContainerError::FrameNames {
        at: String::new(),
        error,
    })?;
    validate_mesh(&h.rest_mesh, "rest mesh")?;
    validate_mesh(&h.rest_cage, "rest cage")?;
    let n = h.rest_mesh.vertices.len();
    let mut seen = vec![false; n];
    for (j, &r) in h.handles.iter().enumerate() {
        check_handle(String::new(), j, r, &mut seen)?;
    }
    if let Some(t) = &h.frame_times {
        check_frame_times(String::new(), t, h.frame_names.len())?;
    }
    Ok(())
}

/// Handle `j` must be a row of the rest mesh (`seen` has one flag per row) not taken before.
fn check_handle(at: String, handle: usize, row: usize, seen: &mut [bool]) -> Msg<()> {
    let vertices = seen.len();
    if row >= vertices {
        return Err(ContainerError::HandleRow {
            at,
            handle,
            row,
            vertices,
        });
    }
    if std::mem::replace(&mut seen[row], true) {
        return Err(ContainerError::HandleRepeats { at, handle, row });
    }
    Ok(())
}

/// One time per frame, finite and increasing.
fn check_frame_times(at: String, times: &[f64], frames: usize) -> Msg<()> {
    if times.len() != frames {
        return Err(ContainerError::FrameTimesCount {
            at,
            times: times.len(),
            frames,
        });
    }
    crate::io::check_times(times).map_err(|error| ContainerError::FrameTimes { at, error })
}

fn validate_mesh(mesh: &TriMesh, what: &str) -> Msg<()> {
    mesh.validate_indices(what)
        .map_err(|e| ContainerError::MeshIndices {
            mesh: what.to_string(),
            error: e.to_string(),
        })?;
    if mesh.vertices.len() > u32::MAX as usize + 1 {
        return Err(ContainerError::TooManyVertices {
            mesh: what.to_string(),
            vertices: mesh.vertices.len(),
        });
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Decoding. Errors are [`ContainerError`]s; `CagerFile::from_bytes` attaches the path.

/// Why a `.cager` file, or a header about to be written, is refused: the element at fault
/// (section, frame, vertex, face, handle) and what was expected against what was found.
/// `section` fields hold the section's name as messages show it ("section MESH at byte offset
/// 20"); `at` is that name followed by ": " where the check also runs before writing (empty there).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ContainerError {
    #[error("not a .cager file: bad magic bytes, expected \"CAGER\\0\\r\\n\"{}", if *.text_mode { " (the magic's line-ending bytes are altered: was the file copied in text mode?)" } else { "" })]
    BadMagic { text_mode: bool },
    #[error("truncated: the file has {len} bytes, its header needs {FILE_HEADER_LEN}")]
    TruncatedHeader { len: usize },
    #[error(
        "written by a newer cager: format version {version}, this reader knows {FORMAT_VERSION}"
    )]
    NewerVersion { version: u32 },
    #[error("invalid format version 0")]
    VersionZero,
    #[error("unknown flags 0x{flags:08x} (format version {version} defines none)")]
    UnknownFlags { flags: u32, version: u32 },
    #[error("truncated: section {index} of {count} at byte offset {offset} needs a {SECTION_HEADER_LEN}-byte header, only {remaining} bytes remain")]
    TruncatedSectionHeader {
        index: u32,
        count: u32,
        offset: usize,
        remaining: usize,
    },
    #[error("truncated or corrupt: section {tag} ({index} of {count}) at byte offset {offset} declares a {len}-byte payload but only {available} bytes remain")]
    TruncatedPayload {
        tag: String,
        index: u32,
        count: u32,
        offset: usize,
        len: u64,
        available: usize,
    },
    #[error("{section}: CRC-32 mismatch (stored 0x{stored:08x}, computed 0x{computed:08x}): the file is corrupt")]
    Checksum {
        section: String,
        stored: u32,
        computed: u32,
    },
    #[error(
        "{extra} unexpected bytes at byte offset {offset}, after the last of the {count} sections"
    )]
    TrailingBytes {
        extra: usize,
        offset: usize,
        count: u32,
    },
    /// `counts` lists the header's counts as "n = 3, f = 1".
    #[error("{section}: payload is {len} bytes but {counts} need {expected}")]
    PayloadLength {
        section: String,
        len: usize,
        counts: String,
        expected: u128,
    },
    #[error("{section}: payload is {len} bytes, shorter than its {prefix}-byte count header")]
    ShortPayload {
        section: String,
        len: usize,
        prefix: usize,
    },
    #[error("{section}: {mesh} vertex {vertex} has a non-finite coordinate {value:?}")]
    NonFiniteVertex {
        section: String,
        mesh: String,
        vertex: usize,
        value: [f64; 3],
    },
    #[error("{section}: {mesh} face {face} {indices:?} has index {index}, beyond the {vertices} vertices")]
    FaceIndex {
        section: String,
        mesh: String,
        face: usize,
        indices: [usize; 3],
        index: usize,
        vertices: usize,
    },
    #[error("{at}handle {handle} is row {row}, beyond the {vertices} rest mesh vertices")]
    HandleRow {
        at: String,
        handle: usize,
        row: usize,
        vertices: usize,
    },
    #[error("{at}handle {handle} repeats row {row}")]
    HandleRepeats {
        at: String,
        handle: usize,
        row: usize,
    },
    #[error("{section}: cages of {found} vertices, but the rest cage (CAGE) has {expected}")]
    CageSize {
        section: String,
        found: u64,
        expected: usize,
    },
    #[error("{section}: {found} frames, but META lists {expected} frame names")]
    FrameCount {
        section: String,
        found: u64,
        expected: usize,
    },
    #[error("{at}cage of frame {frame}: vertex {vertex} has a non-finite coordinate {value:?}")]
    NonFiniteCage {
        at: String,
        frame: usize,
        vertex: usize,
        value: [f32; 3],
    },
    #[error("{section} repeats {first}")]
    RepeatedSection { section: String, first: String },
    /// `present` lists the tags the file has ("no sections" when none).
    #[error("missing required section {tag} (the file has {present})")]
    MissingSection { tag: String, present: String },
    #[error("{section}: invalid JSON metadata: {error}")]
    MetadataJson { section: String, error: String },
    #[error("{section}: the metadata is not a JSON object")]
    MetadataNotObject { section: String },
    #[error("{at}{error}")]
    FrameNames { at: String, error: String },
    #[error("{at}{times} frame times for {frames} frames")]
    FrameTimesCount {
        at: String,
        times: usize,
        frames: usize,
    },
    #[error("{at}{error}")]
    FrameTimes { at: String, error: String },
    #[error("{cages} cages but {names} frame names")]
    CagesAndNames { cages: usize, names: usize },
    #[error("cage of frame {frame} has {found} vertices, the rest cage has {expected}")]
    FrameCageSize {
        frame: usize,
        found: usize,
        expected: usize,
    },
    /// The rest mesh or cage fails [`TriMesh::validate_indices`] (its message in `error`).
    #[error("{error}")]
    MeshIndices { mesh: String, error: String },
    #[error("{mesh}: {vertices} vertices cannot be indexed by u32")]
    TooManyVertices { mesh: String, vertices: usize },
    #[error("{frames} frames of {vertices} cage vertices are too many")]
    TooManyFrames { frames: usize, vertices: usize },
}

type Msg<T> = std::result::Result<T, ContainerError>;

/// One section located in the file, CRC already verified.
struct Section<'a> {
    tag: [u8; 4],
    /// Byte offset of the section header in the file.
    offset: usize,
    payload: &'a [u8],
}

impl Section<'_> {
    fn name(&self) -> String {
        format!(
            "section {} at byte offset {}",
            tag_name(self.tag),
            self.offset
        )
    }
}

/// The tag as text if it is printable ASCII, else as hex bytes.
fn tag_name(tag: [u8; 4]) -> String {
    if tag.iter().all(|b| (0x20..0x7f).contains(b)) {
        tag.iter().map(|&b| b as char).collect()
    } else {
        format!("0x{:02x}{:02x}{:02x}{:02x}", tag[0], tag[1], tag[2], tag[3])
    }
}

fn u32_at(b: &[u8], at: usize) -> u32 {
    let mut a = [0u8; 4];
    a.copy_from_slice(&b[at..at + 4]);
    u32::from_le_bytes(a)
}

fn u64_at(b: &[u8], at: usize) -> u64 {
    let mut a = [0u8; 8];
    a.copy_from_slice(&b[at..at + 8]);
    u64::from_le_bytes(a)
}

/// Splits the file into its sections, checking magic, version, lengths and CRCs.
fn sections(data: &[u8]) -> Msg<Vec<Section<'_>>> {
    let head = &data[..data.len().min(MAGIC.len())];
    if head != &MAGIC[..head.len()] {
        return Err(ContainerError::BadMagic {
            text_mode: data.starts_with(b"CAGER"),
        });
    }
    if data.len() < FILE_HEADER_LEN {
        return Err(ContainerError::TruncatedHeader { len: data.len() });
    }
    let version = u32_at(data, 8);
    if version > FORMAT_VERSION {
        return Err(ContainerError::NewerVersion { version });
    }
    if version == 0 {
        return Err(ContainerError::VersionZero);
    }
    let flags = u32_at(data, 12);
    if flags != 0 {
        return Err(ContainerError::UnknownFlags { flags, version });
    }
    let count = u32_at(data, 16);
    let mut out = Vec::new();
    let mut pos = FILE_HEADER_LEN;
    for i in 1..=count {
        let remaining = data.len() - pos;
        if remaining < SECTION_HEADER_LEN {
            return Err(ContainerError::TruncatedSectionHeader {
                index: i,
                count,
                offset: pos,
                remaining,
            });
        }
        let mut tag = [0u8; 4];
        tag.copy_from_slice(&data[pos..pos + 4]);
        let len = u64_at(data, pos + 4);
        let crc = u32_at(data, pos + 12);
        let available = remaining - SECTION_HEADER_LEN;
        if len > available as u64 {
            return Err(ContainerError::TruncatedPayload {
                tag: tag_name(tag),
                index: i,
                count,
                offset: pos,
                len,
                available,
            });
        }
        let start = pos + SECTION_HEADER_LEN;
        let payload = &data[start..start + len as usize];
        let section = Section {
            tag,
            offset: pos,
            payload,
        };
        let actual = crc32fast::hash(payload);
        if actual != crc {
            return Err(ContainerError::Checksum {
                section: section.name(),
                stored: crc,
                computed: actual,
            });
        }
        out.push(section);
        pos = start + len as usize;
    }
    if pos != data.len() {
        return Err(ContainerError::TrailingBytes {
            extra: data.len() - pos,
            offset: pos,
            count,
        });
    }
    Ok(out)
}

/// The payload must be exactly `prefix + Σ count × bytes_per_item` bytes for the header's counts
/// (`(count, bytes_per_item, name)`), computed in u128 so that no count can overflow it; checked
/// before anything is allocated from a count.
fn check_len(s: &Section, prefix: usize, counts: &[(u64, u64, &str)]) -> Msg<()> {
    let expected = counts.iter().fold(prefix as u128, |acc, &(n, per, _)| {
        acc + n as u128 * per as u128
    });
    if s.payload.len() as u128 != expected {
        let what: Vec<String> = counts
            .iter()
            .map(|(n, _, w)| format!("{w} = {n}"))
            .collect();
        return Err(ContainerError::PayloadLength {
            section: s.name(),
            len: s.payload.len(),
            counts: what.join(", "),
            expected,
        });
    }
    Ok(())
}

fn need_prefix(s: &Section, prefix: usize) -> Msg<()> {
    if s.payload.len() < prefix {
        return Err(ContainerError::ShortPayload {
            section: s.name(),
            len: s.payload.len(),
            prefix,
        });
    }
    Ok(())
}

fn decode_mesh(s: &Section, what: &str) -> Msg<TriMesh> {
    need_prefix(s, 16)?;
    let n = u64_at(s.payload, 0);
    let f = u64_at(s.payload, 8);
    check_len(s, 16, &[(n, 24, "n"), (f, 12, "f")])?;
    // The exact length check bounds n and f by the payload size, so these fit usize.
    let n = n as usize;
    let split = 16 + 24 * n;
    let mut vertices = Vec::with_capacity(n);
    for (i, c) in s.payload[16..split].chunks_exact(24).enumerate() {
        let v = [0, 8, 16].map(|o| f64::from_le_bytes(c[o..o + 8].try_into().unwrap_or([0; 8])));
        if !v.iter().all(|x| x.is_finite()) {
            return Err(ContainerError::NonFiniteVertex {
                section: s.name(),
                mesh: what.to_string(),
                vertex: i,
                value: v,
            });
        }
        vertices.push(v);
    }
    let mut faces = Vec::with_capacity(f as usize);
    for (j, c) in s.payload[split..].chunks_exact(12).enumerate() {
        let t = [0, 4, 8].map(|o| u32_at(c, o) as usize);
        if let Some(&bad) = t.iter().find(|&&i| i >= n) {
            return Err(ContainerError::FaceIndex {
                section: s.name(),
                mesh: what.to_string(),
                face: j,
                indices: t,
                index: bad,
                vertices: n,
            });
        }
        faces.push(t);
    }
    Ok(TriMesh { vertices, faces })
}

fn decode_handles(s: &Section, n: usize) -> Msg<Vec<usize>> {
    need_prefix(s, 8)?;
    let k = u64_at(s.payload, 0);
    check_len(s, 8, &[(k, 4, "k")])?;
    let mut seen = vec![false; n];
    let mut handles = Vec::with_capacity(k as usize);
    for (j, c) in s.payload[8..].chunks_exact(4).enumerate() {
        let r = u32_at(c, 0) as usize;
        check_handle(format!("{}: ", s.name()), j, r, &mut seen)?;
        handles.push(r);
    }
    Ok(handles)
}

fn decode_frames(s: &Section, m_cage: usize, frame_names: usize) -> Msg<Vec<Vec<[f32; 3]>>> {
    need_prefix(s, 16)?;
    let frames = u64_at(s.payload, 0);
    let m = u64_at(s.payload, 8);
    if m != m_cage as u64 {
        return Err(ContainerError::CageSize {
            section: s.name(),
            found: m,
            expected: m_cage,
        });
    }
    if frames != frame_names as u64 {
        return Err(ContainerError::FrameCount {
            section: s.name(),
            found: frames,
            expected: frame_names,
        });
    }
    check_len(s, 16, &[(frames.saturating_mul(m), 12, "F × m")])?;
    let mut cages = Vec::with_capacity(frame_names);
    if m_cage == 0 {
        cages.resize(frame_names, Vec::new());
        return Ok(cages);
    }
    for (k, frame) in s.payload[16..].chunks_exact(12 * m_cage).enumerate() {
        let mut cage = Vec::with_capacity(m_cage);
        for (i, c) in frame.chunks_exact(12).enumerate() {
            let p = [0, 4, 8].map(|o| f32::from_bits(u32_at(c, o)));
            if !p.iter().all(|x| x.is_finite()) {
                return Err(ContainerError::NonFiniteCage {
                    at: format!("{}: ", s.name()),
                    frame: k,
                    vertex: i,
                    value: p,
                });
            }
            cage.push(p);
        }
        cages.push(cage);
    }
    Ok(cages)
}

fn decode(data: &[u8]) -> Msg<CagerFile> {
    let all = sections(data)?;
    let mut found: [Option<&Section>; 5] = [None; 5];
    let tags = [TAG_META, TAG_MESH, TAG_CAGE, TAG_HNDL, TAG_FRMS];
    for s in &all {
        // Unknown tags are skipped: later versions may add sections.
        if let Some(slot) = tags.iter().position(|t| *t == s.tag) {
            if let Some(first) = found[slot] {
                return Err(ContainerError::RepeatedSection {
                    section: s.name(),
                    first: first.name(),
                });
            }
            found[slot] = Some(s);
        }
    }
    let get = |slot: usize| {
        found[slot].ok_or_else(|| ContainerError::MissingSection {
            tag: tag_name(tags[slot]),
            present: if all.is_empty() {
                "no sections".to_string()
            } else {
                all.iter()
                    .map(|s| tag_name(s.tag))
                    .collect::<Vec<_>>()
                    .join(", ")
            },
        })
    };
    let (meta_s, mesh_s, cage_s, hndl_s, frms_s) = (get(0)?, get(1)?, get(2)?, get(3)?, get(4)?);

    let meta: serde_json::Value =
        serde_json::from_slice(meta_s.payload).map_err(|e| ContainerError::MetadataJson {
            section: meta_s.name(),
            error: e.to_string(),
        })?;
    if !meta.is_object() {
        return Err(ContainerError::MetadataNotObject {
            section: meta_s.name(),
        });
    }
    let meta: MetaIn = serde_json::from_value(meta).map_err(|e| ContainerError::MetadataJson {
        section: meta_s.name(),
        error: e.to_string(),
    })?;
    crate::io::check_frame_names(&meta.frame_names).map_err(|error| {
        ContainerError::FrameNames {
            at: format!("{}: ", meta_s.name()),
            error,
        }
    })?;
    let rest_mesh = decode_mesh(mesh_s, "rest mesh")?;
    let rest_cage = decode_mesh(cage_s, "rest cage")?;
    let handles = decode_handles(hndl_s, rest_mesh.vertices.len())?;
    let cages = decode_frames(frms_s, rest_cage.vertices.len(), meta.frame_names.len())?;
    if let Some(t) = &meta.frame_times {
        check_frame_times(format!("{}: ", meta_s.name()), t, meta.frame_names.len())?;
    }
    Ok(CagerFile {
        header: CagerHeader {
            rest_mesh,
            rest_cage,
            handles,
            coordinates: meta.coordinates,
            coordinate_params: meta.coordinate_params,
            params: meta.params,
            frame_names: meta.frame_names,
            source: meta.source,
            frame_times: meta.frame_times,
        },
        cages,
        summary: meta.summary,
    })
}

// ---------------------------------------------------------------------------------------------
// Atomic writing (private; the io module has its own, this keeps the container independent).

static TEMP_COUNTER: AtomicU64 = AtomicU64::new(0);

/// A temporary file `.NAME.tmp.<pid>.<n>` beside the destination, removed on drop unless
/// committed (fsync + rename over the destination).
#[derive(Debug)]
struct TempFile {
    path: PathBuf,
    file: Option<BufWriter<File>>,
}

impl TempFile {
    fn create(dest: &Path) -> Result<TempFile> {
        let name = dest.file_name().ok_or_else(|| {
            Error::Invalid(format!("{}: not a file name to write to", dest.display()))
        })?;
        let dir = match dest.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => PathBuf::from("."),
        };
        loop {
            let n = TEMP_COUNTER.fetch_add(1, Ordering::Relaxed);
            let mut tmp_name = std::ffi::OsString::from(".");
            tmp_name.push(name);
            tmp_name.push(format!(".tmp.{}.{n}", std::process::id()));
            let path = dir.join(tmp_name);
            match OpenOptions::new().write(true).create_new(true).open(&path) {
                Ok(f) => {
                    return Ok(TempFile {
                        path,
                        file: Some(BufWriter::new(f)),
                    })
                }
                // A leftover of a crashed process with a recycled pid: try the next name.
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(e) => return Err(Error::io(path, e)),
            }
        }
    }

    fn writer(&mut self) -> Result<&mut BufWriter<File>> {
        let path = &self.path;
        self.file
            .as_mut()
            .ok_or_else(|| Error::io(path, std::io::Error::other("temporary file already closed")))
    }

    fn write_all(&mut self, bytes: &[u8]) -> Result<()> {
        let r = self.writer()?.write_all(bytes);
        r.map_err(|e| Error::io(&self.path, e))
    }

    /// Overwrites bytes at `offset`, then returns to the end.
    fn patch(&mut self, offset: u64, bytes: &[u8]) -> Result<()> {
        let w = self.writer()?;
        let r = w
            .seek(SeekFrom::Start(offset))
            .and_then(|_| w.write_all(bytes))
            .and_then(|_| w.seek(SeekFrom::End(0)))
            .map(|_| ());
        r.map_err(|e| Error::io(&self.path, e))
    }

    fn commit(&mut self, dest: &Path) -> Result<()> {
        let w = self.file.take().ok_or_else(|| {
            Error::io(
                &self.path,
                std::io::Error::other("temporary file already closed"),
            )
        })?;
        let file = w
            .into_inner()
            .map_err(|e| Error::io(&self.path, e.into_error()))?;
        file.sync_all().map_err(|e| Error::io(&self.path, e))?;
        drop(file);
        std::fs::rename(&self.path, dest).map_err(|e| Error::io(dest, e))?;
        // Renamed: nothing left to remove.
        self.path = PathBuf::new();
        // Make the rename itself durable (best effort: not every platform can fsync a folder).
        if let Some(dir) = dest.parent() {
            let dir = if dir.as_os_str().is_empty() {
                Path::new(".")
            } else {
                dir
            };
            if let Ok(d) = File::open(dir) {
                let _ = d.sync_all();
            }
        }
        Ok(())
    }

    /// Closes and removes the temporary file unless it was committed.
    fn discard(&mut self) {
        drop(self.file.take());
        if !self.path.as_os_str().is_empty() {
            let _ = std::fs::remove_file(&self.path);
            self.path = PathBuf::new();
        }
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        self.discard();
    }
}
