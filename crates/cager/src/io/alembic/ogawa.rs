//! The Ogawa container under Alembic: a 16-byte header (`"Ogawa"`, a frozen flag, a 2-byte
//! version, the u64 offset of the root group) and two kinds of nodes addressed by u64 offsets,
//! little endian. A group is a u64 child count and that many u64 child offsets (the top bit set
//! marks a data child, offset 0 an empty child); a data node is a u64 byte size and the bytes.
//!
//! The reader checks every offset and size against the file size before seeking or allocating.

use std::fs::File;
use std::io::{Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};

use crate::io::pointcache::read_up_to;
use crate::{Error, Result};

pub(super) const MAGIC: &[u8; 5] = b"Ogawa";
/// Header length: magic, frozen flag, version (2 bytes), root group offset.
pub(super) const HEADER_LEN: u64 = 16;
/// Marks a data child in a group's child list.
pub(super) const DATA_BIT: u64 = 1 << 63;
/// The frozen flag of a file closed cleanly by its writer.
pub(super) const FROZEN: u8 = 0xff;
/// HDF5's signature: Alembic archives from before Ogawa (Alembic < 1.5) start with it.
const HDF5_MAGIC: &[u8; 8] = b"\x89HDF\r\n\x1a\n";

/// A child of a group: another group or a data node, by its offset (0: empty).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Node {
    Group(u64),
    Data(u64),
}

impl Node {
    fn from_raw(raw: u64) -> Node {
        if raw & DATA_BIT != 0 {
            Node::Data(raw & !DATA_BIT)
        } else {
            Node::Group(raw)
        }
    }
}

/// An Ogawa file opened for reading; nodes are read on demand by seeking.
pub(super) struct OgawaReader {
    file: File,
    len: u64,
    path: PathBuf,
    /// The root group's offset.
    pub(super) root: u64,
}

impl OgawaReader {
    /// Opens `path` and checks the header (refusing HDF5 Alembic and unfinished files).
    pub(super) fn open(path: &Path) -> Result<OgawaReader> {
        let mut file = File::open(path).map_err(|e| Error::io(path, e))?;
        let len = file.metadata().map_err(|e| Error::io(path, e))?.len();
        let mut head = [0u8; HEADER_LEN as usize];
        let n = read_up_to(&mut file, &mut head).map_err(|e| Error::io(path, e))?;
        if n >= HDF5_MAGIC.len() && &head[..8] == HDF5_MAGIC {
            return Err(Error::file(
                path,
                "HDF5 Alembic is not supported: re-export as Ogawa (the default since Alembic 1.5)",
            ));
        }
        if n < HEADER_LEN as usize || &head[..5] != MAGIC {
            return Err(Error::file(
                path,
                "not an Alembic file: expected the \"Ogawa\" header (16 bytes)",
            ));
        }
        if head[5] != FROZEN {
            return Err(Error::file(
                path,
                "the Alembic file was not closed by its writer (Ogawa frozen flag unset): it is incomplete",
            ));
        }
        let root = u64::from_le_bytes(head[8..16].try_into().unwrap_or_default());
        let reader = OgawaReader {
            file,
            len,
            path: path.to_path_buf(),
            root,
        };
        if root < HEADER_LEN || root >= len {
            return Err(reader.err(format!(
                "the root group offset {root} is outside the file ({len} bytes)"
            )));
        }
        Ok(reader)
    }

    pub(super) fn err(&self, msg: impl Into<String>) -> Error {
        Error::file(&self.path, msg)
    }

    fn read_at(&mut self, offset: u64, buf: &mut [u8], what: &str) -> Result<()> {
        let end = offset.checked_add(buf.len() as u64);
        if end.is_none_or(|e| e > self.len) {
            return Err(self.err(format!(
                "{what}: {} bytes at offset {offset} run past the end of the file ({} bytes)",
                buf.len(),
                self.len
            )));
        }
        self.file
            .seek(SeekFrom::Start(offset))
            .and_then(|_| self.file.read_exact(buf))
            .map_err(|e| Error::io(&self.path, e))
    }

    fn u64_at(&mut self, offset: u64, what: &str) -> Result<u64> {
        let mut b = [0u8; 8];
        self.read_at(offset, &mut b, what)?;
        Ok(u64::from_le_bytes(b))
    }

    /// The children of the group at `offset` (an empty list for offset 0); `what` names it.
    pub(super) fn group(&mut self, offset: u64, what: &str) -> Result<Vec<Node>> {
        if offset == 0 {
            return Ok(Vec::new());
        }
        let n = self.u64_at(offset, what)?;
        let room = (self.len.saturating_sub(offset + 8)) / 8;
        if n > room {
            return Err(self.err(format!(
                "{what}: the group at offset {offset} claims {n} children, more than the file can hold"
            )));
        }
        let mut raw = vec![0u8; n as usize * 8];
        self.read_at(offset + 8, &mut raw, what)?;
        Ok(raw
            .chunks_exact(8)
            .map(|c| Node::from_raw(u64::from_le_bytes(c.try_into().unwrap_or_default())))
            .collect())
    }

    /// The byte size of the data node at `offset` (0 for offset 0), checked against the file.
    pub(super) fn data_len(&mut self, offset: u64, what: &str) -> Result<u64> {
        if offset == 0 {
            return Ok(0);
        }
        let size = self.u64_at(offset, what)?;
        if size > self.len.saturating_sub(offset + 8) {
            return Err(self.err(format!(
                "{what}: the data at offset {offset} claims {size} bytes, past the end of the file ({} bytes)",
                self.len
            )));
        }
        Ok(size)
    }

    /// The bytes of the data node at `offset` (empty for offset 0).
    pub(super) fn data(&mut self, offset: u64, what: &str) -> Result<Vec<u8>> {
        let size = self.data_len(offset, what)?;
        let mut buf = vec![0u8; size as usize];
        if size > 0 {
            self.read_at(offset + 8, &mut buf, what)?;
        }
        Ok(buf)
    }

    /// `child` of a group as a data node's bytes; errors name `what` if it is a group.
    pub(super) fn data_node(&mut self, child: Node, what: &str) -> Result<Vec<u8>> {
        match child {
            Node::Data(o) => self.data(o, what),
            Node::Group(_) => Err(self.err(format!("{what}: expected data, found a group"))),
        }
    }
}

/// Builds the bytes of Ogawa nodes placed from a known file offset on: each node is appended and
/// its offset returned, so groups are written after their children.
pub(super) struct NodeBuf {
    pub(super) base: u64,
    pub(super) bytes: Vec<u8>,
}

impl NodeBuf {
    pub(super) fn new(base: u64) -> NodeBuf {
        NodeBuf {
            base,
            bytes: Vec::new(),
        }
    }

    fn here(&self) -> u64 {
        self.base + self.bytes.len() as u64
    }

    /// Appends a data node; returns it as a child (empty data is offset 0).
    pub(super) fn data(&mut self, body: &[u8]) -> u64 {
        if body.is_empty() {
            return DATA_BIT;
        }
        let at = self.here();
        self.bytes
            .extend_from_slice(&(body.len() as u64).to_le_bytes());
        self.bytes.extend_from_slice(body);
        at | DATA_BIT
    }

    /// Appends a group of `children` (raw child words); returns it as a child (empty: 0).
    pub(super) fn group(&mut self, children: &[u64]) -> u64 {
        if children.is_empty() {
            return 0;
        }
        let at = self.here();
        self.bytes
            .extend_from_slice(&(children.len() as u64).to_le_bytes());
        for c in children {
            self.bytes.extend_from_slice(&c.to_le_bytes());
        }
        at
    }
}

/// The 16-byte header of a finished Ogawa file whose root group is at `root`.
pub(super) fn header(root: u64) -> [u8; HEADER_LEN as usize] {
    let mut h = [0u8; HEADER_LEN as usize];
    h[..5].copy_from_slice(MAGIC);
    h[5] = FROZEN;
    h[6..8].copy_from_slice(&[0, 1]);
    h[8..].copy_from_slice(&root.to_le_bytes());
    h
}
