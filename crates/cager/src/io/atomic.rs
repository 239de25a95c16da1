//! Atomic file replacement: readers never see a half-written file, a failed write leaves the old
//! file in place.

use std::ffi::OsString;
use std::fs::{self, File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use crate::{Error, Result};

static COUNTER: AtomicU64 = AtomicU64::new(0);

/// Removes the temporary file unless the write completed (also on panic in the writer).
struct TempGuard {
    path: PathBuf,
    armed: bool,
}

impl Drop for TempGuard {
    fn drop(&mut self) {
        if self.armed {
            let _ = fs::remove_file(&self.path);
        }
    }
}

/// A file being written through a temporary file beside its destination: readers never see it
/// half-written. [`AtomicFile::commit`] flushes, fsyncs and renames it into place; dropping it
/// uncommitted (an error, a panic) removes the temporary file and leaves the destination as it was.
/// Streaming writers (point caches, GLB) write through it frame by frame.
pub struct AtomicFile {
    dest: PathBuf,
    writer: Option<BufWriter<File>>,
    guard: TempGuard,
}

impl AtomicFile {
    /// Starts writing `path` (its folder must exist) into `.name.tmp.<pid>.<n>` beside it
    /// (same file system, so the final rename is atomic).
    pub fn create(path: &Path) -> Result<AtomicFile> {
        let file_name = path
            .file_name()
            .ok_or_else(|| Error::file(path, "cannot write: the path has no file name"))?;
        let dir = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
        let mut tmp_name = OsString::from(".");
        tmp_name.push(file_name);
        tmp_name.push(format!(
            ".tmp.{}.{}",
            std::process::id(),
            COUNTER.fetch_add(1, Ordering::Relaxed)
        ));
        let tmp = dir.join(tmp_name);
        let file = OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&tmp)
            .map_err(|e| Error::io(path, e))?;
        Ok(AtomicFile {
            dest: path.to_path_buf(),
            writer: Some(BufWriter::with_capacity(1 << 16, file)),
            guard: TempGuard {
                path: tmp,
                armed: true,
            },
        })
    }

    /// The destination path.
    pub fn path(&self) -> &Path {
        &self.dest
    }

    /// Flushes, fsyncs and renames the temporary file over the destination.
    pub fn commit(mut self) -> Result<()> {
        let dest = self.dest.clone();
        let result = (|| -> std::io::Result<()> {
            let w = self
                .writer
                .take()
                .ok_or_else(|| std::io::Error::other("file already committed"))?;
            let file: File = w.into_inner().map_err(|e| e.into_error())?;
            file.sync_all()?;
            drop(file);
            fs::rename(&self.guard.path, &dest)
        })();
        result.map_err(|e| Error::io(&dest, e))?;
        self.guard.armed = false;
        // Make the rename itself durable (best effort: not every platform can sync a folder).
        #[cfg(unix)]
        if let Some(d) = dest.parent().map(|p| {
            if p.as_os_str().is_empty() {
                Path::new(".")
            } else {
                p
            }
        }) {
            if let Ok(d) = File::open(d) {
                let _ = d.sync_all();
            }
        }
        Ok(())
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match &mut self.writer {
            Some(w) => w.write(buf),
            None => Err(std::io::Error::other("file already committed")),
        }
    }
    fn write_all(&mut self, buf: &[u8]) -> std::io::Result<()> {
        match &mut self.writer {
            Some(w) => w.write_all(buf),
            None => Err(std::io::Error::other("file already committed")),
        }
    }
    fn flush(&mut self) -> std::io::Result<()> {
        match &mut self.writer {
            Some(w) => w.flush(),
            None => Ok(()),
        }
    }
}

/// Writes `path` atomically.
///
/// * `path`   destination; its folder must exist
/// * `write`  produces the whole content into the (buffered) writer it is given
///
/// The content goes to an [`AtomicFile`] that is committed once `write` succeeds. On any error
/// the temporary file is removed and `path` is untouched.
pub fn atomic_write(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<()> {
    let mut file = AtomicFile::create(path)?;
    write(&mut file).map_err(|e| Error::io(path, e))?;
    file.commit()
}

/// Writes `bytes` to `path` atomically (see [`atomic_write`]).
pub fn atomic_write_bytes(path: &Path, bytes: &[u8]) -> Result<()> {
    atomic_write(path, |w| w.write_all(bytes))
}

/// An [`AtomicFile`], gzip-compressed or not: the sink of the streaming writers.
pub(crate) enum OutFile {
    Plain(AtomicFile),
    Gz(Box<flate2::write::GzEncoder<AtomicFile>>),
}

impl OutFile {
    /// Starts writing `path`, through gzip when `gz`.
    pub(crate) fn create(path: &Path, gz: bool) -> Result<OutFile> {
        let f = AtomicFile::create(path)?;
        Ok(if gz {
            OutFile::Gz(Box::new(flate2::write::GzEncoder::new(
                f,
                flate2::Compression::new(6),
            )))
        } else {
            OutFile::Plain(f)
        })
    }

    /// Finishes the gzip stream (if any) and commits the file.
    pub(crate) fn commit(self) -> Result<()> {
        match self {
            OutFile::Plain(f) => f.commit(),
            OutFile::Gz(enc) => {
                let path = enc.get_ref().path().to_path_buf();
                enc.finish().map_err(|e| Error::io(path, e))?.commit()
            }
        }
    }
}

impl Write for OutFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match self {
            OutFile::Plain(f) => f.write(buf),
            OutFile::Gz(f) => f.write(buf),
        }
    }
    fn flush(&mut self) -> std::io::Result<()> {
        match self {
            OutFile::Plain(f) => f.flush(),
            OutFile::Gz(f) => f.flush(),
        }
    }
}
