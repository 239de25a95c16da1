//! The `.cgz` container: file header, checksummed sections, each stored or zstd-compressed.
//! The byte-level specification is `docs/codec.md`.

use super::bits::Msg;
use super::CodecError;

/// The newest `.cgz` format version this code writes and reads. Version 2 adds the META keys
/// `coordinates` and `coordinate_params` (coordinates other than MVC); files without them are
/// written as version 1, byte-identical to older writers.
pub const CGZ_VERSION: u32 = 2;

/// The 8 magic bytes of a `.cgz` file: `"CGZ\0\r\n\x1a\n"` (the PNG trick: `\0` stops text tools,
/// `\r\n` and `\n` catch line-ending conversion, `\x1a` stops DOS `type`).
pub const CGZ_MAGIC: [u8; 8] = *b"CGZ\0\r\n\x1a\n";

/// Magic, version, flags, section count.
pub(crate) const FILE_HEADER_LEN: usize = 20;
/// Tag, encoding, 3 reserved bytes, stored length, raw length, CRC-32.
pub(crate) const SECTION_HEADER_LEN: usize = 28;

pub(crate) const TAG_MESH: [u8; 4] = *b"MESH";
pub(crate) const TAG_CAGE: [u8; 4] = *b"CAGE";
pub(crate) const TAG_TRAJ: [u8; 4] = *b"TRAJ";
pub(crate) const TAG_RESI: [u8; 4] = *b"RESI";
pub(crate) const TAG_META: [u8; 4] = *b"META";
/// Required sections, in the order writers emit them (and streaming readers expect them).
pub(crate) const REQUIRED: [[u8; 4]; 5] = [TAG_MESH, TAG_CAGE, TAG_TRAJ, TAG_RESI, TAG_META];

const ENC_STORED: u8 = 0;
const ENC_ZSTD: u8 = 1;

/// Largest raw length a section may declare for its stored length: an upper bound on how much
/// memory a reader commits per byte of input (writers store a section uncompressed rather than
/// exceed it).
pub(crate) fn max_raw_len(stored_len: u64) -> u64 {
    stored_len.saturating_mul(4096).saturating_add(1 << 16)
}

/// The 20-byte file header of a `version` file with `sections` sections.
pub(crate) fn file_header(version: u32, sections: u32) -> Vec<u8> {
    let mut h = Vec::with_capacity(FILE_HEADER_LEN);
    h.extend_from_slice(&CGZ_MAGIC);
    h.extend_from_slice(&version.to_le_bytes());
    h.extend_from_slice(&0u32.to_le_bytes());
    h.extend_from_slice(&sections.to_le_bytes());
    h
}

/// Appends one section holding `raw`, zstd-compressed at `level` (stored as is when compression
/// does not pay or would exceed [`max_raw_len`]).
pub(crate) fn push_section(out: &mut Vec<u8>, tag: [u8; 4], raw: &[u8], level: i32) -> Msg<()> {
    let packed = zstd::bulk::compress(raw, level).map_err(|e| CodecError::Compress {
        section: tag_str(&tag),
        error: e.to_string(),
    })?;
    let (enc, stored): (u8, &[u8]) =
        if packed.len() < raw.len() && raw.len() as u64 <= max_raw_len(packed.len() as u64) {
            (ENC_ZSTD, &packed)
        } else {
            (ENC_STORED, raw)
        };
    out.extend_from_slice(&tag);
    out.push(enc);
    out.extend_from_slice(&[0, 0, 0]);
    out.extend_from_slice(&(stored.len() as u64).to_le_bytes());
    out.extend_from_slice(&(raw.len() as u64).to_le_bytes());
    out.extend_from_slice(&crc32fast::hash(stored).to_le_bytes());
    out.extend_from_slice(stored);
    Ok(())
}

pub(crate) fn tag_str(tag: &[u8; 4]) -> String {
    tag.iter()
        .map(|&b| {
            if b.is_ascii_graphic() {
                (b as char).to_string()
            } else {
                format!("\\x{b:02x}")
            }
        })
        .collect()
}

/// One section as found in a file, before decompression.
pub(crate) struct RawSection<'a> {
    pub tag: [u8; 4],
    /// Total bytes of the section in the file (header + stored payload).
    pub stored_total: usize,
    enc: u8,
    raw_len: u64,
    stored: &'a [u8],
}

impl RawSection<'_> {
    /// The decompressed payload. Memory grows with what zstd actually produces, never beyond the
    /// declared raw length (itself bounded by [`max_raw_len`]).
    pub(crate) fn payload(&self) -> Msg<Vec<u8>> {
        use std::io::Read;
        let name = tag_str(&self.tag);
        match self.enc {
            ENC_STORED => Ok(self.stored.to_vec()),
            _ => {
                let mut dec =
                    zstd::stream::read::Decoder::with_buffer(self.stored).map_err(|e| {
                        CodecError::ZstdStart {
                            section: name.clone(),
                            error: e.to_string(),
                        }
                    })?;
                let mut out = Vec::new();
                (&mut dec)
                    .take(self.raw_len + 1)
                    .read_to_end(&mut out)
                    .map_err(|e| CodecError::ZstdCorrupt {
                        section: name.clone(),
                        error: e.to_string(),
                    })?;
                if out.len() as u64 != self.raw_len {
                    return Err(CodecError::RawLength {
                        section: name,
                        found: out.len(),
                        declared: self.raw_len,
                    });
                }
                Ok(out)
            }
        }
    }
}

/// Checks the file header of `data` and returns the declared section count.
pub(crate) fn parse_file_header(data: &[u8]) -> Msg<u32> {
    if data.len() < FILE_HEADER_LEN {
        if !CGZ_MAGIC.starts_with(&data[..data.len().min(8)]) {
            return Err(CodecError::NotCgz);
        }
        return Err(CodecError::TruncatedHeader { len: data.len() });
    }
    if data[..8] != CGZ_MAGIC {
        return Err(CodecError::NotCgz);
    }
    let version = u32::from_le_bytes(data[8..12].try_into().expect("4 bytes"));
    if version == 0 || version > CGZ_VERSION {
        return Err(CodecError::Version { version });
    }
    let flags = u32::from_le_bytes(data[12..16].try_into().expect("4 bytes"));
    if flags != 0 {
        return Err(CodecError::Flags { flags });
    }
    Ok(u32::from_le_bytes(
        data[16..20].try_into().expect("4 bytes"),
    ))
}

/// Reads the section starting at `data[0]`, checking its bounds and CRC.
pub(crate) fn parse_section(data: &[u8], offset: usize) -> Msg<RawSection<'_>> {
    if data.len() < SECTION_HEADER_LEN {
        return Err(CodecError::TruncatedSectionHeader {
            offset,
            left: data.len(),
        });
    }
    let tag: [u8; 4] = data[0..4].try_into().expect("4 bytes");
    let name = tag_str(&tag);
    let enc = data[4];
    if enc != ENC_STORED && enc != ENC_ZSTD {
        return Err(CodecError::Encoding {
            section: name,
            encoding: enc,
        });
    }
    if data[5..8] != [0, 0, 0] {
        return Err(CodecError::Reserved { section: name });
    }
    let stored_len = u64::from_le_bytes(data[8..16].try_into().expect("8 bytes"));
    let raw_len = u64::from_le_bytes(data[16..24].try_into().expect("8 bytes"));
    let crc = u32::from_le_bytes(data[24..28].try_into().expect("4 bytes"));
    let left = (data.len() - SECTION_HEADER_LEN) as u64;
    if stored_len > left {
        return Err(CodecError::TruncatedSection {
            section: name,
            offset,
            declared: stored_len,
            left,
        });
    }
    if enc == ENC_STORED && raw_len != stored_len {
        return Err(CodecError::StoredLength {
            section: name,
            raw: raw_len,
            stored: stored_len,
        });
    }
    if raw_len > max_raw_len(stored_len) {
        return Err(CodecError::RawLimit {
            section: name,
            raw: raw_len,
            stored: stored_len,
        });
    }
    let stored = &data[SECTION_HEADER_LEN..SECTION_HEADER_LEN + stored_len as usize];
    let actual = crc32fast::hash(stored);
    if actual != crc {
        return Err(CodecError::Checksum {
            section: name,
            offset,
            stored: crc,
            computed: actual,
        });
    }
    Ok(RawSection {
        tag,
        stored_total: SECTION_HEADER_LEN + stored_len as usize,
        enc,
        raw_len,
        stored,
    })
}
