//! Why a `.cgz` file is refused (and the rare encoder failure): one variant per check, carrying
//! the element at fault (section, field, offset, index) and what was expected against what was
//! found. The messages are those docs/codec.md lists; [`crate::Error::Cgz`] adds the file.

use super::format::{CGZ_VERSION, FILE_HEADER_LEN, SECTION_HEADER_LEN};

/// A `.cgz` check that failed. `section` fields name the section by its tag (`MESH`, `TRAJ`, …).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CodecError {
    #[error("not a .cgz file (wrong magic bytes)")]
    NotCgz,
    #[error("truncated: {len} bytes, shorter than the {FILE_HEADER_LEN}-byte file header")]
    TruncatedHeader { len: usize },
    #[error("unsupported .cgz version {version} (this build reads versions 1 to {CGZ_VERSION})")]
    Version { version: u32 },
    #[error("unknown flags {flags:#x} (version 1 defines none)")]
    Flags { flags: u32 },
    #[error("truncated: the header announces {count} sections, the file ends after {found}")]
    SectionCount { count: u32, found: u32 },
    #[error("truncated: section header at offset {offset} needs {SECTION_HEADER_LEN} bytes, {left} left")]
    TruncatedSectionHeader { offset: usize, left: usize },
    #[error("section {section}: unknown encoding {encoding}")]
    Encoding { section: String, encoding: u8 },
    #[error("section {section}: reserved header bytes are not zero")]
    Reserved { section: String },
    #[error("truncated: section {section} at offset {offset} declares {declared} bytes, only {left} remain")]
    TruncatedSection {
        section: String,
        offset: usize,
        declared: u64,
        left: u64,
    },
    #[error(
        "section {section}: stored uncompressed but its raw length {raw} differs from {stored}"
    )]
    StoredLength {
        section: String,
        raw: u64,
        stored: u64,
    },
    #[error("section {section}: declares {raw} decompressed bytes for {stored} stored, beyond the format's limit")]
    RawLimit {
        section: String,
        raw: u64,
        stored: u64,
    },
    #[error("section {section} at offset {offset}: checksum mismatch (stored {stored:#010x}, computed {computed:#010x}): the file is corrupt")]
    Checksum {
        section: String,
        offset: usize,
        stored: u32,
        computed: u32,
    },
    #[error("zstd failed on section {section}: {error}")]
    Compress { section: String, error: String },
    #[error("section {section}: cannot start zstd: {error}")]
    ZstdStart { section: String, error: String },
    #[error("section {section}: corrupt zstd data: {error}")]
    ZstdCorrupt { section: String, error: String },
    #[error("section {section}: decompresses to {found} bytes, its header says {declared}")]
    RawLength {
        section: String,
        found: usize,
        declared: u64,
    },
    #[error("section {section} appears twice")]
    RepeatedSection { section: String },
    #[error("{extra} unexpected bytes after the last of the {count} sections")]
    TrailingBytes { extra: usize, count: u32 },
    #[error("section {section} is missing")]
    MissingSection { section: String },
    #[error("section {section}: payload ends early (needs {needed} more bytes at offset {offset}, {left} left)")]
    PayloadEnds {
        section: &'static str,
        needed: usize,
        offset: usize,
        left: usize,
    },
    #[error("section {section}: {field} is not finite ({value})")]
    NotFinite {
        section: &'static str,
        field: String,
        value: f64,
    },
    #[error("section {section}: malformed varint ending at offset {offset}")]
    Varint {
        section: &'static str,
        offset: usize,
    },
    #[error("section {section}: {field} = {value} does not fit in the {left} bytes left")]
    Count {
        section: &'static str,
        field: String,
        value: u64,
        left: usize,
    },
    #[error("section {section}: {extra} unexpected bytes after the content")]
    TrailingContent { section: &'static str, extra: usize },
    #[error("section {section}: {field} {value} is out of range (|value| ≤ 2^40)")]
    OutOfRange {
        section: &'static str,
        field: &'static str,
        value: i64,
    },
    #[error("section {section}: {field} = {value}, expected {lo} to {hi}")]
    Bits {
        section: &'static str,
        field: &'static str,
        value: u32,
        lo: u32,
        hi: u32,
    },
    #[error("section {section}: triangle {triangle} has index {index}, expected 0 to {}", *.vertices as i64 - 1)]
    TriangleIndex {
        section: &'static str,
        triangle: usize,
        index: i64,
        vertices: usize,
    },
    #[error("section {section}: step {step} is not positive")]
    Step { section: &'static str, step: f64 },
    #[error("section {section}: vertex {vertex} decodes to a non-finite point")]
    NonFiniteVertex {
        section: &'static str,
        vertex: usize,
    },
    #[error(
        "section MESH: {vertices} vertices and {triangles} triangles cannot fit in {left} bytes"
    )]
    MeshCounts {
        vertices: usize,
        triangles: usize,
        left: usize,
    },
    #[error("section CAGE: {vertices} vertices and {triangles} triangles: not a closed cage, or more than {left} bytes hold")]
    CageCounts {
        vertices: usize,
        triangles: usize,
        left: usize,
    },
    #[error("section TRAJ: {found} cage vertices, the rest cage has {expected}")]
    TrajCageSize { found: usize, expected: usize },
    #[error(
        "section TRAJ: {frames} frames of {vertices} cage vertices cannot fit in {left} bytes"
    )]
    TrajCounts {
        frames: usize,
        vertices: usize,
        left: usize,
    },
    /// Coordinate `axis` of cage vertex `vertex` in frame `frame`.
    #[error("section TRAJ: a cage coordinate decodes to a non-finite value")]
    TrajNonFinite {
        frame: usize,
        vertex: usize,
        axis: usize,
    },
    #[error("section RESI: {vertices} vertices and {frames} frames, the mesh has {expected_vertices} and the cages {expected_frames}")]
    ResiSize {
        vertices: usize,
        frames: usize,
        expected_vertices: usize,
        expected_frames: usize,
    },
    #[error("section RESI: unknown residual frame {value}")]
    ResiFrame { value: u8 },
    #[error("section RESI: rank {rank} for {vertices} vertices and {frames} frames cannot fit in {left} bytes")]
    ResiCounts {
        rank: usize,
        vertices: usize,
        frames: usize,
        left: usize,
    },
    /// The steps of component `component`.
    #[error("section RESI: quantisation steps {basis}, {coefficient} are out of range")]
    ResiSteps {
        component: usize,
        basis: f64,
        coefficient: f64,
    },
    #[error("section META: not valid metadata JSON: {error}")]
    MetaJson { error: String },
    #[error("section META: {names} frame names for {frames} frames")]
    MetaFrameCount { names: usize, frames: usize },
    #[error("section META: {error}")]
    MetaFrameNames { error: String },
    #[error("section META: diagonal {diagonal} is not a positive length")]
    MetaDiagonal { diagonal: f64 },
}
