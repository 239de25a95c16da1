//! Animation sequences: folders of per-frame mesh files in natural order, MD2 animations, and a
//! frame source that reads one frame at a time.

use std::cmp::Ordering;
use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};

use super::md2::{read_md2, Md2};
use super::{mesh_stem, read_mesh, MeshFormat};
use crate::{Error, Result, TriMesh};

/// Natural order of names: digit runs compare as numbers ("frame2" < "frame10",
/// "mesh_0009" < "mesh_0010"), everything else byte by byte; names that are equal this way
/// ("01" and "1") fall back to plain string order, so the order is total and deterministic.
///
/// ```
/// let mut names = vec!["f10.obj", "f2.obj", "f1.obj", "f11.obj"];
/// names.sort_by(|a, b| cager::io::natural_cmp(a, b));
/// assert_eq!(names, ["f1.obj", "f2.obj", "f10.obj", "f11.obj"]);
/// ```
pub fn natural_cmp(a: &str, b: &str) -> Ordering {
    let (x, y) = (a.as_bytes(), b.as_bytes());
    let (mut i, mut j) = (0, 0);
    while i < x.len() && j < y.len() {
        if x[i].is_ascii_digit() && y[j].is_ascii_digit() {
            let (si, sj) = (i, j);
            while i < x.len() && x[i].is_ascii_digit() {
                i += 1;
            }
            while j < y.len() && y[j].is_ascii_digit() {
                j += 1;
            }
            let trim = |d: &[u8]| -> usize { d.iter().take_while(|&&c| c == b'0').count() };
            let dx = &x[si..i][trim(&x[si..i])..];
            let dy = &y[sj..j][trim(&y[sj..j])..];
            let o = dx.len().cmp(&dy.len()).then_with(|| dx.cmp(dy));
            if o != Ordering::Equal {
                return o;
            }
        } else {
            if x[i] != y[j] {
                return x[i].cmp(&y[j]);
            }
            i += 1;
            j += 1;
        }
    }
    let rest = (x.len() - i).cmp(&(y.len() - j));
    rest.then_with(|| a.cmp(b))
}

/// The mesh files of a folder, in natural order of their names.
///
/// * `dir`  folder holding one mesh file per frame (`.obj`, `.off`, `.ply`, each optionally
///   `.gz`; extensions in any case). Not recursive; hidden files (`.name`) are ignored.
///
/// Errors if `dir` is missing, is not a folder, or holds no mesh file.
pub fn list_frame_files(dir: &Path) -> Result<Vec<PathBuf>> {
    let meta = std::fs::metadata(dir).map_err(|e| Error::io(dir, e))?;
    if !meta.is_dir() {
        return Err(Error::file(
            dir,
            "not a folder (expected a folder of mesh files)",
        ));
    }
    let mut files: Vec<(String, PathBuf)> = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(|e| Error::io(dir, e))? {
        let entry = entry.map_err(|e| Error::io(dir, e))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        if name.starts_with('.') {
            continue;
        }
        let path = entry.path();
        if MeshFormat::from_path(&path).is_none() || !path.is_file() {
            continue;
        }
        files.push((name, path));
    }
    if files.is_empty() {
        return Err(Error::file(
            dir,
            "no mesh files (.obj, .off, .ply, optionally .gz) in this folder",
        ));
    }
    files.sort_by(|a, b| natural_cmp(&a.0, &b.0));
    Ok(files.into_iter().map(|(_, p)| p).collect())
}

/// The frames of an animation, read on demand.
///
/// Either a list of mesh files (one per frame: only the requested file is read, so memory does
/// not grow with the number of frames) or an MD2 animation (held in memory: it is small).
/// `Sync`: frames can be read from several threads at once.
#[derive(Clone, Debug)]
pub struct FrameSource {
    kind: Kind,
    /// The absolute path [`FrameSource::open`] was given (`None` for lists and in-memory MD2).
    origin: Option<PathBuf>,
}

#[derive(Clone, Debug)]
enum Kind {
    Files(Vec<PathBuf>),
    Md2 {
        md2: Md2,
        name: String,
        names: Vec<String>,
    },
}

impl FrameSource {
    /// A folder of mesh files (see [`list_frame_files`]) or one `.md2` file.
    pub fn open(path: &Path) -> Result<FrameSource> {
        // Absolute, so that a `.cager` file can name its frames wherever it is read from.
        let origin = std::path::absolute(path).ok();
        if path.is_dir() {
            let mut source = Self::from_files(list_frame_files(path)?)?;
            source.origin = origin;
            return Ok(source);
        }
        let is_md2 = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("md2"));
        if is_md2 {
            let md2 = read_md2(path)?;
            let name = path
                .file_stem()
                .map_or_else(|| "md2".to_string(), |s| s.to_string_lossy().into_owned());
            let mut source = Self::from_md2(md2, &name);
            source.origin = origin;
            return Ok(source);
        }
        if !path.exists() {
            return Err(Error::file(path, "no such file or folder"));
        }
        Err(Error::file(
            path,
            "expected a folder of mesh files or an .md2 file",
        ))
    }

    /// An explicit list of mesh files, one per frame, in the given order.
    ///
    /// Errors if the list is empty or a file has no mesh extension; files are read only by
    /// [`FrameSource::read_frame`].
    pub fn from_files(files: Vec<PathBuf>) -> Result<FrameSource> {
        if files.is_empty() {
            return Err(Error::Invalid("no frame files given".into()));
        }
        if let Some(f) = files.iter().find(|f| MeshFormat::from_path(f).is_none()) {
            return Err(Error::file(
                f,
                "unknown mesh extension: expected .obj, .off or .ply, optionally followed by .gz",
            ));
        }
        Ok(FrameSource {
            kind: Kind::Files(files),
            origin: None,
        })
    }

    /// An MD2 animation; `name` names the source in errors and unnamed frames.
    pub fn from_md2(md2: Md2, name: &str) -> FrameSource {
        let names = unique_frame_names(&md2.frame_names, name);
        FrameSource {
            kind: Kind::Md2 {
                md2,
                name: name.to_string(),
                names,
            },
            origin: None,
        }
    }

    /// The folder or `.md2` file the frames were opened from, as an absolute path; `None` for
    /// an explicit file list or an MD2 animation given in memory.
    pub fn origin(&self) -> Option<&Path> {
        self.origin.as_deref()
    }

    /// Number of frames.
    pub fn len(&self) -> usize {
        match &self.kind {
            Kind::Files(f) => f.len(),
            Kind::Md2 { md2, .. } => md2.frames.len(),
        }
    }

    /// True if there are no frames.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The mesh files, one per frame (`None` for MD2).
    pub fn files(&self) -> Option<&[PathBuf]> {
        match &self.kind {
            Kind::Files(f) => Some(f),
            Kind::Md2 { .. } => None,
        }
    }

    /// Name of frame `k`, unique within the source and safe in a file name: the file name without
    /// its mesh extension(s) (`mesh_0003` for `mesh_0003.obj.gz`), or the MD2 frame's name (with
    /// the index appended when names repeat).
    ///
    /// Panics if `k >= self.len()`.
    pub fn frame_name(&self, k: usize) -> String {
        match &self.kind {
            Kind::Files(f) => mesh_stem(&f[k]),
            Kind::Md2 { names, .. } => names[k].clone(),
        }
    }

    /// Frame `k` as a triangle mesh (reads only that frame's file).
    pub fn read_frame(&self, k: usize) -> Result<TriMesh> {
        match &self.kind {
            Kind::Files(f) => match f.get(k) {
                Some(p) => read_mesh(p),
                None => Err(Error::Invalid(format!(
                    "frame {k} out of range: the sequence has {} frames",
                    f.len()
                ))),
            },
            Kind::Md2 { md2, name, .. } => match md2.frames.get(k) {
                Some(v) => Ok(TriMesh::new(v.clone(), md2.faces.clone())),
                None => Err(Error::Invalid(format!(
                    "{name}: frame {k} out of range: the animation has {} frames",
                    md2.frames.len()
                ))),
            },
        }
    }
}

/// Frame names safe in file names (`[A-Za-z0-9_-]`), unique: repeated names get `_<index>`.
fn unique_frame_names(raw: &[String], source: &str) -> Vec<String> {
    let clean: Vec<String> = raw
        .iter()
        .map(|n| {
            let s: String = n
                .chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() || c == '_' || c == '-' {
                        c
                    } else {
                        '_'
                    }
                })
                .collect();
            if s.is_empty() {
                let src: String = source
                    .chars()
                    .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
                    .collect();
                format!("{src}_frame")
            } else {
                s
            }
        })
        .collect();
    let mut count: HashMap<&str, usize> = HashMap::new();
    for n in &clean {
        *count.entry(n).or_default() += 1;
    }
    let names: Vec<String> = clean
        .iter()
        .enumerate()
        .map(|(k, n)| {
            if count.get(n.as_str()).copied().unwrap_or(0) > 1 {
                format!("{n}_{k:03}")
            } else {
                n.clone()
            }
        })
        .collect();
    let distinct: HashSet<&String> = names.iter().collect();
    if distinct.len() == names.len() {
        names
    } else {
        // A renamed duplicate collides with another name: number every frame.
        clean
            .iter()
            .enumerate()
            .map(|(k, n)| format!("{k:03}_{n}"))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn md2_names_are_unique_and_safe() {
        let raw: Vec<String> = ["run", "run", "stand01", "", "a/b", "run_001"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        let names = unique_frame_names(&raw, "x");
        let set: HashSet<&String> = names.iter().collect();
        assert_eq!(set.len(), names.len(), "{names:?}");
        assert!(names.iter().all(|n| !n.contains('/') && !n.is_empty()));
        assert!(names.iter().any(|n| n.ends_with("stand01")));
    }
}
