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
    /// (same file system, so the final rename is atomic). Such files of killed writers (their
    /// process gone) are removed first (see [`remove_stale_temps`]).
    pub fn create(path: &Path) -> Result<AtomicFile> {
        let tmp = temp_beside(path, "file")?;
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

/// The unique temporary name `.NAME.tmp.<pid>.<n>` beside `path` (a `what`: file or folder),
/// after removing those of killed writers in that folder.
fn temp_beside(path: &Path, what: &str) -> Result<PathBuf> {
    let name = path
        .file_name()
        .ok_or_else(|| Error::file(path, format!("cannot write: the path has no {what} name")))?;
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    remove_stale_temps(dir);
    let mut tmp_name = OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(format!(
        ".tmp.{}.{}",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    Ok(dir.join(tmp_name))
}

/// Folders [`remove_stale_temps`] has tidied in this process (each once: a folder output
/// writes thousands of files into one folder).
static TIDIED: std::sync::Mutex<Vec<PathBuf>> = std::sync::Mutex::new(Vec::new());

/// Removes the temporary files and folders `.NAME.tmp.<pid>.<n>` in `dir` left by killed
/// writers: those whose process no longer runs. Once per folder and process, and only where that
/// can be told (Linux: no `/proc/<pid>`); elsewhere they stay. Errors are ignored: this is
/// tidying, not the write.
fn remove_stale_temps(dir: &Path) {
    if !cfg!(target_os = "linux") || !Path::new("/proc/self").exists() {
        return;
    }
    let key = fs::canonicalize(dir).unwrap_or_else(|_| dir.to_path_buf());
    {
        let mut tidied = TIDIED.lock().unwrap_or_else(|e| e.into_inner());
        if tidied.contains(&key) {
            return;
        }
        tidied.push(key);
    }
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(pid) = name.to_str().and_then(temp_owner) else {
            continue;
        };
        if pid != std::process::id() && !Path::new(&format!("/proc/{pid}")).exists() {
            let p = entry.path();
            let _ = if p.is_dir() {
                fs::remove_dir_all(p)
            } else {
                fs::remove_file(p)
            };
        }
    }
}

/// The writer's process id in a temporary name `.NAME.tmp.<pid>.<n>`, or `None`.
fn temp_owner(name: &str) -> Option<u32> {
    let (head, n) = name.strip_prefix('.')?.rsplit_once('.')?;
    let (head, pid) = head.rsplit_once('.')?;
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    if !digits(n) || !digits(pid) || head.strip_suffix(".tmp").is_none_or(str::is_empty) {
        return None;
    }
    pid.parse().ok()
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

/// The name of the marker a folder output holds while it is being rewritten in place.
pub const INCOMPLETE_MARKER: &str = ".cager-incomplete";

/// A folder of output files written all at once where it can be: a new folder is assembled as a
/// hidden sibling `.NAME.tmp.<pid>.<n>` and renamed into place by [`FolderOutput::finish`]
/// (so it appears whole or not at all); an existing folder is rewritten in place, file by file
/// (each atomic), holding [`INCOMPLETE_MARKER`] until `finish`: a folder with the marker holds
/// a mix of old and new files.
pub struct FolderOutput {
    dest: PathBuf,
    work: PathBuf,
    fresh: bool,
    done: bool,
}

impl FolderOutput {
    /// Starts writing the folder `dest` (its parents are created).
    pub fn begin(dest: &Path) -> Result<FolderOutput> {
        if dest.is_dir() {
            fs::write(
                dest.join(INCOMPLETE_MARKER),
                b"a cager command is writing this folder\n",
            )
            .map_err(|e| Error::io(dest, e))?;
            return Ok(FolderOutput {
                dest: dest.to_path_buf(),
                work: dest.to_path_buf(),
                fresh: false,
                done: false,
            });
        }
        if let Some(parent) = dest.parent().filter(|p| !p.as_os_str().is_empty()) {
            fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
        }
        let work = temp_beside(dest, "folder")?;
        fs::create_dir(&work).map_err(|e| Error::io(&work, e))?;
        Ok(FolderOutput {
            dest: dest.to_path_buf(),
            work,
            fresh: true,
            done: false,
        })
    }

    /// The folder to write the files into (a hidden sibling of the destination when it is new).
    pub fn path(&self) -> &Path {
        &self.work
    }

    /// True if the destination existed, so it is rewritten in place.
    pub fn in_place(&self) -> bool {
        !self.fresh
    }

    /// Puts the finished folder in place (or removes the marker).
    pub fn finish(mut self) -> Result<()> {
        if self.fresh {
            if self.dest.exists() {
                return Err(Error::file(
                    &self.dest,
                    "appeared while it was being written: nothing replaced",
                ));
            }
            fs::rename(&self.work, &self.dest).map_err(|e| Error::io(&self.dest, e))?;
        } else {
            fs::remove_file(self.dest.join(INCOMPLETE_MARKER))
                .map_err(|e| Error::io(&self.dest, e))?;
        }
        self.done = true;
        Ok(())
    }
}

impl Drop for FolderOutput {
    /// Unfinished: a new folder is removed whole; an existing one keeps its marker.
    fn drop(&mut self) {
        if !self.done && self.fresh {
            let _ = fs::remove_dir_all(&self.work);
        }
    }
}
