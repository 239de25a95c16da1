//! Animation sequences: folders of per-frame mesh files in natural order, MD2 animations, and a
//! frame source that reads one frame at a time.

use std::cmp::Ordering;
use std::collections::HashMap;
#[cfg(test)]
use std::collections::HashSet;
use std::path::{Path, PathBuf};

use super::gltf::GltfAnimation;
use super::md2::{read_md2, Md2};
use super::pointcache::{PointCache, PointCacheFormat};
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
/// not grow with the number of frames), an MD2 animation (held in memory: it is small), a point
/// cache with a rest mesh for the connectivity (frame k is read by seeking), or a glTF animation
/// (its buffers are in memory; frame k is evaluated at its time on demand).
/// `Sync`: frames can be read from several threads at once.
#[derive(Clone, Debug)]
pub struct FrameSource {
    kind: Kind,
    /// The absolute path [`FrameSource::open`] was given (`None` for lists and in-memory MD2).
    origin: Option<PathBuf>,
}

#[derive(Clone, Debug)]
enum Kind {
    Files {
        files: Vec<PathBuf>,
        /// One name per file, unique (see [`FrameSource::frame_name`]).
        names: Vec<String>,
    },
    Md2 {
        md2: Md2,
        name: String,
        names: Vec<String>,
    },
    PointCache {
        cache: PointCache,
        faces: Vec<[usize; 3]>,
        name: String,
    },
    Gltf {
        anim: Box<GltfAnimation>,
        times: Vec<f64>,
        name: String,
    },
    Baked(std::sync::Arc<BakedAnimation>),
}

/// An animation decoded whole into memory by a reader that cannot seek one frame cheaply
/// (FBX, Alembic, USD): the faces shared by every frame, the positions of each frame, and
/// the frames' times.
#[derive(Clone, Debug)]
pub struct BakedAnimation {
    /// #F by 3 triangles, shared by every frame (indices into the file's vertex order).
    pub faces: Vec<[usize; 3]>,
    /// One entry per frame: #V by 3 positions, the same #V in every frame.
    pub frames: Vec<Vec<crate::Point>>,
    /// One time per frame, in seconds, strictly increasing.
    pub times: Vec<f64>,
    /// Names the frames (`<name>_0000`) and the source in errors; made safe for file names.
    pub name: String,
}

/// What [`FrameSource::open_with`] says of a path it cannot read: every input it takes.
const UNKNOWN_INPUT: &str =
    "unknown animation input: expected a folder of mesh files (.obj, .off, .ply, optionally .gz), \
     an .md2 file, a point cache (.pc2, .mdd, with --mesh), a glTF (.gltf, .glb), an FBX (.fbx), \
     an Alembic (.abc) or a USD file (.usda, .usd)";

/// How [`FrameSource::open_with`] reads files that need more than their own content.
#[derive(Clone, Debug, Default)]
pub struct FrameOptions {
    /// Rest mesh giving the connectivity of a point cache (`.pc2`, `.mdd`).
    pub mesh: Option<PathBuf>,
    /// glTF: sample at this rate (frames per second) instead of the animation's keyframe times;
    /// FBX: instead of the scene's frame rate.
    pub fps: Option<f64>,
    /// glTF / FBX: the animation (FBX: animation stack) to play (index into the file's; default 0).
    pub animation: Option<usize>,
    /// Alembic: the PolyMesh to read, by full path (`/rig/body`) or name (`body`); default the
    /// first animated one.
    pub object: Option<String>,
    /// USD: the `Mesh` prim to read, by path (`/World/Body`); default the first animated mesh.
    pub prim: Option<String>,
}

impl FrameSource {
    /// [`FrameSource::open_with`] with default options: a folder of mesh files (see
    /// [`list_frame_files`]), an `.md2`, or a glTF sampled at its keyframes.
    pub fn open(path: &Path) -> Result<FrameSource> {
        Self::open_with(path, &FrameOptions::default())
    }

    /// A folder of mesh files, an `.md2` file, a point cache (`.pc2` / `.mdd`, optionally `.gz`,
    /// with `options.mesh`), a glTF (`.gltf` / `.glb`, optionally `.gz`, see
    /// [`GltfAnimation::sample_times`] for the frame times) or a USD text layer (`.usda`, see
    /// [`super::read_usd`]).
    pub fn open_with(path: &Path, options: &FrameOptions) -> Result<FrameSource> {
        if PointCacheFormat::from_path(path).is_some() && !path.is_dir() {
            let mesh = options.mesh.as_deref().ok_or_else(|| {
                Error::file(
                    path,
                    "a point cache holds positions only: give the rest mesh for its connectivity (--mesh rest.obj)",
                )
            })?;
            return Self::from_point_cache(PointCache::open(path)?, &read_mesh(mesh)?, mesh);
        }
        if super::gltf::is_gltf_path(path) && !path.is_dir() {
            let anim = GltfAnimation::read(path, options.animation)?;
            let times = anim.sample_times(options.fps)?;
            return Ok(Self::from_gltf(anim, times, &stem_of(path)));
        }
        if super::alembic::is_alembic_path(path) && !path.is_dir() {
            return FrameSource::from_baked(super::read_alembic(path, options.object.as_deref())?);
        }
        if super::usd::is_usd_path(path) && !path.is_dir() {
            return Self::from_baked(
                super::usd::read_usd(path, options.prim.as_deref())?.animation,
            );
        }
        if super::is_fbx_path(path) && !path.is_dir() {
            return Self::from_baked(super::read_fbx(path, options.animation, options.fps)?);
        }
        // Absolute, so that a `.cager` file can name its frames wherever it is read from (folders
        // and MD2 only: point caches and glTF need options that a bare path does not carry).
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
        Err(Error::file(path, UNKNOWN_INPUT))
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
        let stems: Vec<String> = files.iter().map(|f| mesh_stem(f)).collect();
        let names = unique_names(stems);
        Ok(FrameSource {
            kind: Kind::Files { files, names },
            origin: None,
        })
    }

    /// A point cache with `rest` giving the connectivity (its vertices are ignored).
    ///
    /// Errors if the cache's point count is not `rest`'s vertex count; `rest_path` names the mesh.
    pub fn from_point_cache(
        cache: PointCache,
        rest: &TriMesh,
        rest_path: &Path,
    ) -> Result<FrameSource> {
        if cache.points != rest.vertices.len() {
            return Err(Error::file(
                rest_path,
                format!(
                    "the rest mesh has {} vertices but the point cache has {} points per frame: they must match (same vertex order)",
                    rest.vertices.len(),
                    cache.points
                ),
            ));
        }
        let name = safe_name(&stem_of(cache.path()));
        Ok(FrameSource {
            kind: Kind::PointCache {
                cache,
                faces: rest.faces.clone(),
                name,
            },
            origin: None,
        })
    }

    /// A glTF animation sampled at `times` (seconds); `name` names the frames (`<name>_0000`).
    pub fn from_gltf(anim: GltfAnimation, times: Vec<f64>, name: &str) -> FrameSource {
        FrameSource {
            kind: Kind::Gltf {
                anim: Box::new(anim),
                times,
                name: safe_name(name),
            },
            origin: None,
        }
    }

    /// An animation held in memory (see [`BakedAnimation`]).
    ///
    /// Errors if it has no frame, if frames differ in vertex count, if a face indexes past the
    /// vertices, or if `times` does not have one strictly increasing time per frame.
    pub fn from_baked(mut anim: BakedAnimation) -> Result<FrameSource> {
        let name = anim.name.clone();
        let Some(n) = anim.frames.first().map(Vec::len) else {
            return Err(Error::Invalid(format!(
                "{name}: the animation has no frame"
            )));
        };
        if let Some(k) = anim.frames.iter().position(|f| f.len() != n) {
            return Err(Error::Invalid(format!(
                "{name}: frame {k} has {} vertices but frame 0 has {n}: every frame must have the same vertices",
                anim.frames[k].len()
            )));
        }
        if let Some(i) = anim.faces.iter().position(|f| f.iter().any(|&v| v >= n)) {
            return Err(Error::Invalid(format!(
                "{name}: face {i} indexes a vertex past the {n} vertices of the mesh"
            )));
        }
        if anim.times.len() != anim.frames.len() {
            return Err(Error::Invalid(format!(
                "{name}: {} frame times for {} frames",
                anim.times.len(),
                anim.frames.len()
            )));
        }
        if let Some(k) = anim.times.iter().position(|t| !t.is_finite()) {
            return Err(Error::Invalid(format!(
                "{name}: frame {k}'s time is {}: expected a finite number of seconds",
                anim.times[k]
            )));
        }
        if let Some(k) = anim.times.windows(2).position(|w| w[1] <= w[0]) {
            return Err(Error::Invalid(format!(
                "{name}: frame times must increase: frame {} is at {} s, frame {} at {} s",
                k,
                anim.times[k],
                k + 1,
                anim.times[k + 1]
            )));
        }
        anim.name = safe_name(&name);
        Ok(FrameSource {
            kind: Kind::Baked(std::sync::Arc::new(anim)),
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
            Kind::Files { files, .. } => files.len(),
            Kind::Md2 { md2, .. } => md2.frames.len(),
            Kind::PointCache { cache, .. } => cache.frames,
            Kind::Gltf { times, .. } => times.len(),
            Kind::Baked(a) => a.frames.len(),
        }
    }

    /// True if there are no frames.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The mesh files, one per frame (`None` for the other kinds).
    pub fn files(&self) -> Option<&[PathBuf]> {
        match &self.kind {
            Kind::Files { files, .. } => Some(files),
            _ => None,
        }
    }

    /// Name of frame `k`, unique within the source (ignoring ASCII case) and a plain file name
    /// (see [`check_frame_names`]): the file name without its mesh extension(s) (`mesh_0003` for
    /// `mesh_0003.obj.gz`), or the MD2 frame's name, either with `_<k>` appended when names
    /// repeat (`a/mesh.obj`, `b/mesh.obj`) and made safe when unusable; or `<file stem>_<k>` for
    /// point caches and glTF.
    ///
    /// Panics if `k >= self.len()`.
    pub fn frame_name(&self, k: usize) -> String {
        match &self.kind {
            Kind::Files { names, .. } => names[k].clone(),
            Kind::Md2 { names, .. } => names[k].clone(),
            Kind::PointCache { name, .. } | Kind::Gltf { name, .. } => format!("{name}_{k:04}"),
            Kind::Baked(a) => format!("{}_{k:04}", a.name),
        }
    }

    /// Frame `k` as a triangle mesh (reads only that frame's file).
    pub fn read_frame(&self, k: usize) -> Result<TriMesh> {
        match &self.kind {
            Kind::Files { files, .. } => match files.get(k) {
                Some(p) => read_mesh(p),
                None => Err(Error::Invalid(format!(
                    "frame {k} out of range: the sequence has {} frames",
                    files.len()
                ))),
            },
            Kind::Md2 { md2, name, .. } => match md2.frames.get(k) {
                Some(v) => Ok(TriMesh::new(v.clone(), md2.faces.clone())),
                None => Err(Error::Invalid(format!(
                    "{name}: frame {k} out of range: the animation has {} frames",
                    md2.frames.len()
                ))),
            },
            Kind::PointCache { cache, faces, .. } => {
                Ok(TriMesh::new(cache.read_frame(k)?, faces.clone()))
            }
            Kind::Gltf { anim, times, name } => match times.get(k) {
                Some(&t) => anim.evaluate(t),
                None => Err(Error::Invalid(format!(
                    "{name}: frame {k} out of range: the animation has {} frames",
                    times.len()
                ))),
            },
            Kind::Baked(a) => match a.frames.get(k) {
                Some(v) => Ok(TriMesh::new(v.clone(), a.faces.clone())),
                None => Err(Error::Invalid(format!(
                    "{}: frame {k} out of range: the animation has {} frames",
                    a.name,
                    a.frames.len()
                ))),
            },
        }
    }

    /// What the reader repaired in the file (glTF skin weights that did not sum to 1, ...), one
    /// line each, for the caller to show; empty for most sources.
    pub fn warnings(&self) -> &[String] {
        match &self.kind {
            Kind::Gltf { anim, .. } => &anim.warnings,
            _ => &[],
        }
    }

    /// The time of each frame in seconds where the source stores one (glTF key or sample times,
    /// MDD times, in-memory animations); `None` for mesh folders, MD2 and PC2 (which stores frame
    /// numbers, not a rate), and for stored times that do not increase (some MDD writers store
    /// zeros), which outputs cannot keep.
    pub fn times(&self) -> Option<Vec<f64>> {
        let t = match &self.kind {
            Kind::Gltf { times, .. } => Some(times.clone()),
            Kind::Baked(a) => Some(a.times.clone()),
            Kind::PointCache { cache, .. } => {
                (cache.format() == PointCacheFormat::Mdd).then(|| cache.times.clone())
            }
            Kind::Files { .. } | Kind::Md2 { .. } => None,
        }?;
        super::check_times(&t).is_ok().then_some(t)
    }
}

/// A file name without its extensions (`walk` for `walk.glb.gz`).
pub(crate) fn stem_of(path: &Path) -> String {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    name.split('.').next().unwrap_or_default().to_string()
}

/// `name` with every character outside `[A-Za-z0-9_-]` replaced by `_` (`frame` if empty).
fn safe_name(name: &str) -> String {
    let s = sanitize(name);
    if s.is_empty() {
        "frame".into()
    } else {
        s
    }
}

/// `name` with every character outside `[A-Za-z0-9_-]` replaced by `_`.
fn sanitize(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// Frame names safe in file names (`[A-Za-z0-9_-]`), unique: repeated names get `_<index>`.
fn unique_frame_names(raw: &[String], source: &str) -> Vec<String> {
    let clean: Vec<String> = raw
        .iter()
        .map(|n| {
            let s = sanitize(n);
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
    unique_names(clean)
}

/// Longest frame name in bytes: a name plus the longest output extension (`.rest.obj.gz`) must
/// fit the 255-byte file-name limit of common file systems.
pub const MAX_FRAME_NAME_BYTES: usize = 200;

/// Why `name` cannot name a frame's file inside an output folder, or `None` if it can: it must
/// be non-empty, not `.` or `..`, at most [`MAX_FRAME_NAME_BYTES`], with no `/`, `\`, `:` (a
/// drive or stream separator on Windows) or control character (NUL included).
pub fn frame_name_problem(name: &str) -> Option<&'static str> {
    if name.is_empty() {
        Some("is empty")
    } else if name == "." || name == ".." {
        Some("names a folder")
    } else if name.len() > MAX_FRAME_NAME_BYTES {
        Some("is longer than 200 bytes")
    } else if name.contains(['/', '\\']) {
        Some("contains a path separator")
    } else if name.contains(':') {
        Some("contains ':'")
    } else if name.chars().any(char::is_control) {
        Some("contains a control character")
    } else {
        None
    }
}

/// The rule every frame name of a `.cager` or `.cgz` file obeys, checked on read and write:
/// each a plain file name ([`frame_name_problem`]) and all distinct ignoring ASCII case (so that
/// no two frames write the same file, even on a case-insensitive file system).
///
/// Errors with a message naming the first offending frame.
pub fn check_frame_names(names: &[String]) -> std::result::Result<(), String> {
    let shown = |n: &str| {
        let cut: String = n.chars().take(60).collect();
        if cut.len() < n.len() {
            format!("{cut:?}…")
        } else {
            format!("{n:?}")
        }
    };
    let mut seen: HashMap<String, usize> = HashMap::with_capacity(names.len());
    for (k, n) in names.iter().enumerate() {
        if let Some(p) = frame_name_problem(n) {
            return Err(format!(
                "frame {k}: name {} {p}: frame names must be plain file names",
                shown(n)
            ));
        }
        if let Some(j) = seen.insert(n.to_ascii_lowercase(), k) {
            return Err(format!(
                "frame {k}: name {} repeats the name of frame {j} (names must differ, ignoring case)",
                shown(n)
            ));
        }
    }
    Ok(())
}

/// `names` made to pass [`check_frame_names`]: an unusable name is replaced by its safe form
/// (`[A-Za-z0-9_-]`, cut to the length limit), names that repeat (ignoring ASCII case) get
/// `_<index>` appended; should that collide too, every name gets its index in front.
fn unique_names(names: Vec<String>) -> Vec<String> {
    let clean: Vec<String> = names
        .into_iter()
        .map(|n| {
            if frame_name_problem(&n).is_none() {
                n
            } else {
                let mut s = safe_name(&n);
                s.truncate(MAX_FRAME_NAME_BYTES - 16); // ASCII: any byte is a boundary
                s
            }
        })
        .collect();
    let key = |n: &str| n.to_ascii_lowercase();
    let mut count: HashMap<String, usize> = HashMap::new();
    for n in &clean {
        *count.entry(key(n)).or_default() += 1;
    }
    let names: Vec<String> = clean
        .iter()
        .enumerate()
        .map(|(k, n)| {
            if count.get(&key(n)).copied().unwrap_or(0) > 1 {
                format!("{n}_{k:03}")
            } else {
                n.clone()
            }
        })
        .collect();
    if check_frame_names(&names).is_ok() {
        names
    } else {
        // A renamed duplicate collides with another name (or grew past the limit).
        clean
            .iter()
            .enumerate()
            .map(|(k, n)| {
                let s = format!("{k:03}_{n}");
                let mut end = s.len().min(MAX_FRAME_NAME_BYTES);
                while !s.is_char_boundary(end) {
                    end -= 1;
                }
                s[..end].to_string()
            })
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

    fn baked(frames: Vec<Vec<crate::Point>>, times: Vec<f64>) -> BakedAnimation {
        BakedAnimation {
            faces: vec![[0, 1, 2]],
            frames,
            times,
            name: "a b/c".into(),
        }
    }

    #[test]
    fn baked_animation_is_checked_and_read_back() {
        let tri = |z: f64| vec![[0.0, 0.0, z], [1.0, 0.0, z], [0.0, 1.0, z]];
        let s = FrameSource::from_baked(baked(vec![tri(0.0), tri(1.0)], vec![0.0, 0.5])).unwrap();
        assert_eq!(s.len(), 2);
        assert_eq!(s.frame_name(1), "a_b_c_0001");
        assert_eq!(s.read_frame(1).unwrap().vertices[2], [0.0, 1.0, 1.0]);
        assert_eq!(s.times(), Some(vec![0.0, 0.5]));
        assert!(s.read_frame(2).is_err());
        let bad = [
            baked(vec![tri(0.0), tri(1.0)[..2].to_vec()], vec![0.0, 0.5]),
            baked(vec![tri(0.0), tri(1.0)], vec![0.5, 0.5]),
            baked(vec![tri(0.0), tri(1.0)], vec![0.0]),
            baked(vec![], vec![]),
        ];
        for b in bad {
            assert!(FrameSource::from_baked(b).is_err());
        }
        let mut f = baked(vec![tri(0.0)], vec![0.0]);
        f.faces = vec![[0, 1, 3]];
        assert!(FrameSource::from_baked(f).is_err());
    }
}
