//! The one check every command makes before it writes: an output never replaces or changes an
//! input, and never replaces something that is not a regular file (a device, a FIFO, a socket).

use std::path::{Component, Path, PathBuf};

use crate::{Error, Result};

/// What a command writes at a path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutputKind {
    /// One file, replaced atomically.
    File,
    /// A folder of files, replaced whole.
    Folder,
}

/// Refuses to write `output` when that would overwrite or change one of `inputs`.
///
/// * `output`  the path the command writes (it may not exist yet)
/// * `kind`    a file or a folder
/// * `inputs`  every file and folder the command reads
///
/// Refused, with an error naming both paths: `output` is an input (the same path, or the same
/// file through a hard or symbolic link: equal (device, inode)); `output` lies inside an input
/// folder; a folder `output` holds an input; an existing file `output` that is not a regular
/// file, or an existing folder `output` that is not a folder.
pub fn check_output(output: &Path, kind: OutputKind, inputs: &[&Path]) -> Result<()> {
    if let Ok(meta) = std::fs::metadata(output) {
        let ok = match kind {
            OutputKind::File => meta.is_file(),
            OutputKind::Folder => meta.is_dir(),
        };
        if !ok {
            let (want, what) = match kind {
                OutputKind::File => ("a regular file", describe(&meta)),
                OutputKind::Folder => ("a folder", describe(&meta)),
            };
            return Err(Error::file(
                output,
                format!("refusing to write here: it is {what}, and an output must be {want}"),
            ));
        }
    }
    let out = resolve(output);
    for &input in inputs {
        let refuse = |why: String| {
            Err(Error::file(
                output,
                format!(
                    "refusing to write: {why} {} (an input is never overwritten: choose another output)",
                    input.display()
                ),
            ))
        };
        if same_file(output, input) {
            return refuse("the output is the input".into());
        }
        let (Some(out), Some(inp)) = (&out, resolve(input)) else {
            continue;
        };
        if out == &inp {
            return refuse("the output is the input".into());
        }
        if input.is_dir() && out.starts_with(&inp) {
            return refuse("the output lies inside the input folder".into());
        }
        if kind == OutputKind::Folder && inp.starts_with(out) {
            return refuse("the output folder would replace the input".into());
        }
    }
    Ok(())
}

/// What a file system entry is, for messages.
fn describe(meta: &std::fs::Metadata) -> &'static str {
    let t = meta.file_type();
    if t.is_dir() {
        return "a folder";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_file() {
        "a regular file"
    } else {
        "not a regular file"
    }
}

/// True if both paths exist and are the same file (equal device and inode on Unix).
fn same_file(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        match (std::fs::metadata(a), std::fs::metadata(b)) {
            (Ok(x), Ok(y)) => x.dev() == y.dev() && x.ino() == y.ino(),
            _ => false,
        }
    }
    #[cfg(not(unix))]
    {
        matches!(
            (std::fs::canonicalize(a), std::fs::canonicalize(b)),
            (Ok(x), Ok(y)) if x == y
        )
    }
}

/// The absolute path `p` names, links resolved: its longest existing prefix canonicalized, the
/// rest appended (`..` taken lexically). `None` if not even the current folder resolves.
fn resolve(p: &Path) -> Option<PathBuf> {
    let abs = if p.is_absolute() {
        p.to_path_buf()
    } else {
        std::env::current_dir().ok()?.join(p)
    };
    let mut base = abs.clone();
    let mut rest = Vec::new();
    let canon = loop {
        if let Ok(c) = std::fs::canonicalize(&base) {
            break c;
        }
        rest.push(base.file_name()?.to_os_string());
        base = base.parent()?.to_path_buf();
    };
    let mut out = canon;
    for name in rest.iter().rev() {
        match Path::new(name).components().next() {
            Some(Component::ParentDir) => {
                out.pop();
            }
            Some(Component::CurDir) | None => {}
            _ => out.push(name),
        }
    }
    Some(out)
}
