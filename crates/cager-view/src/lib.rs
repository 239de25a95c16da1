//! `cager view`: a local web page that plays a `.cager` fit (input beside or over the
//! reconstruction Φ·C, the cage, error colouring) and edits its cages: drag cage vertices, see the
//! mesh follow (the page computes Φ·C itself), propagate an edit over a frame range, save a new
//! `.cager` file. The front-end (`viewer/`) is bundled at build time and embedded here, so nothing
//! is fetched at run time.
//!
//! [`Viewer`] holds the data and answers requests ([`Viewer::handle`], no network involved, so
//! it is tested without a browser); [`ViewServer`] puts it behind an HTTP server on 127.0.0.1.
//! The HTTP API is documented in `docs/viewer.md`.

mod api;
mod server;

pub use api::{
    blend_body_max, decode_blend, decode_cages, default_save_path, edited_file, encode_f32,
    BlendRequest, EditStats, MAX_BLEND_KEYS, MAX_BLEND_WEIGHT,
};
pub use server::{
    host_allowed, origin_allowed, ViewServer, MAX_CONNECTIONS, MAX_HEAD_BYTES, REQUEST_TIMEOUT,
    SAVE_CONTENT_TYPE, TOKEN_HEADER, WRITE_TIMEOUT,
};

use std::borrow::Cow;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use cager::container::CagerFile;
use cager::coords::{TopK, TopKReport};
use cager::interp::{Blender, InterpMethod};
use cager::io::{FrameSource, OutputKind};
use cager::mesh::bounding_box_diagonal;
use cager::metrics::{frame_error, FrameError};
use cager::pipeline::CageProduct;
use cager::{Error, Result};

/// Where the page carries the per-run token (replaced in [`Viewer::new`]).
const TOKEN_PLACEHOLDER: &str = "%CAGER_TOKEN%";
/// The page, with [`TOKEN_PLACEHOLDER`] in a `<meta name="cager-token">`.
const INDEX_HTML: &str = include_str!("../../../viewer/index.html");
/// The bundled front-end (viewer/src/*.js and three.js), committed so that building needs no
/// Node: `npm --prefix viewer run build` remakes it, `viewer/check-bundle.sh` checks it.
const VIEWER_JS: &str = include_str!("../assets/viewer.js");
/// Prepared blends kept (method and key cages each): a page going back and forth between a few
/// key sets pays each setup once; the oldest is dropped first.
pub const BLEND_CACHE: usize = 4;
/// The most bytes of Φ the page is sent (1 GiB): a browser holds it in one array buffer and a
/// float texture; past it the viewer asks for `--top-k`.
pub const MAX_PAGE_PHI_BYTES: usize = 1 << 30;

/// Bytes of `/api/phi` for n mesh vertices and m cage vertices: n·m f32, or n·K (u32 + f32)
/// with `top_k` K. Errors past [`MAX_PAGE_PHI_BYTES`], saying which K would fit.
pub fn page_phi_bytes(n: usize, m: usize, top_k: Option<usize>) -> Result<usize> {
    let per_vertex = match top_k {
        Some(k) => 8 * k.min(m),
        None => 4 * m,
    };
    let bytes = n.saturating_mul(per_vertex);
    if bytes <= MAX_PAGE_PHI_BYTES {
        return Ok(bytes);
    }
    let fits = MAX_PAGE_PHI_BYTES / n.max(1) / 8;
    let what = match top_k {
        Some(k) => format!("the top-{k} Φ ({n} × {k} columns and weights)"),
        None => format!("Φ ({n} × {m} f32)"),
    };
    Err(Error::Invalid(format!(
        "{what} would be {:.1} GB for the page, past its {:.1} GB: start with --top-k K, K at \
         most {fits} (16 to 32 keep the gap to the dense Φ·C small; it is printed)",
        bytes as f64 / 1e9,
        MAX_PAGE_PHI_BYTES as f64 / 1e9
    )))
}

/// What [`Viewer::new`] and [`serve`] need besides the data.
#[derive(Clone, Debug)]
pub struct ViewOptions {
    /// The `.cager` file shown (names it on the page; the default save path is derived from it;
    /// it is never overwritten).
    pub input: PathBuf,
    /// Where Save writes; `None`: `NAME.edited.cager` beside the input.
    pub save_to: Option<PathBuf>,
    /// Port on 127.0.0.1; 0 lets the operating system choose a free one.
    pub port: u16,
    /// Stop serving after the first successful save (for scripts and tests).
    pub exit_after_save: bool,
    /// Why there are no input frames (shown in the page), when `frames` is `None`.
    pub frames_note: Option<String>,
    /// Serve Φ kept to K coordinates per vertex ([`cager::coords::TopK`], refitted to the
    /// file's cages) instead of the dense Φ: n·K instead of n·m numbers for the page.
    pub top_k: Option<usize>,
}

/// One HTTP answer: status, content type and body (borrowed for the large constant payloads).
#[derive(Debug)]
pub struct Reply<'a> {
    pub status: u16,
    pub content_type: &'static str,
    pub body: Cow<'a, [u8]>,
    /// Set when the request saved a file: its path.
    pub saved: Option<PathBuf>,
}

impl Reply<'_> {
    fn json(status: u16, value: &serde_json::Value) -> Reply<'static> {
        Reply {
            status,
            content_type: "application/json",
            body: Cow::Owned(value.to_string().into_bytes()),
            saved: None,
        }
    }

    /// An error answer: `{"error": msg}`.
    fn error(status: u16, msg: impl Into<String>) -> Reply<'static> {
        Reply::json(status, &serde_json::json!({ "error": msg.into() }))
    }

    fn bytes<'a>(content_type: &'static str, body: &'a [u8]) -> Reply<'a> {
        Reply {
            status: 200,
            content_type,
            body: Cow::Borrowed(body),
            saved: None,
        }
    }
}

/// The routes of [`Viewer::handle`].
enum Page<'a> {
    Index,
    Script,
    Meta,
    Rest,
    Phi,
    Cages,
    Save,
    Blend,
    /// `/api/frame/K`, with K unparsed.
    Frame(&'a str),
}

/// The viewer's data, encoded once for the page, and the request handler.
pub struct Viewer {
    file: CagerFile,
    frames: Option<FrameSource>,
    save_to: PathBuf,
    input: PathBuf,
    /// `/api/meta` JSON.
    meta: Vec<u8>,
    /// `/api/rest` JSON.
    rest: Vec<u8>,
    /// Φ, n × m row-major f32 little-endian; with top-K, n × K u32 column indices then n × K
    /// f32 weights, row-major, little-endian.
    phi: Vec<u8>,
    /// What the top-K Φ costs, when it is served.
    top_k: Option<TopKReport>,
    /// The file's cages, F × m × 3 f32 little-endian.
    cages: Vec<u8>,
    /// The per-run random token every write must carry (see [`TOKEN_HEADER`]).
    token: String,
    /// The page with the token.
    index: String,
    /// Prepared blends, most recently used last (at most [`BLEND_CACHE`]).
    blends: Mutex<Vec<CachedBlend>>,
}

/// A prepared blend and what it was prepared for: the method and the key cages' bytes.
struct CachedBlend {
    method: InterpMethod,
    cage_bytes: Vec<u8>,
    blender: Arc<Blender>,
}

impl Viewer {
    /// Prepares everything the page asks for.
    ///
    /// * `file`    the fit (n rest-mesh vertices, m cage vertices, F frames)
    /// * `frames`  the input sequence (F frames of n vertices), or `None` to show the
    ///   reconstruction only (no error colouring)
    ///
    /// Computes Φ (n × m) with the file's coordinates. Errors if the frames do not match the
    /// file (count, or vertex count of frame 0), or if the save path is the input file.
    pub fn new(
        file: CagerFile,
        frames: Option<FrameSource>,
        options: &ViewOptions,
    ) -> Result<Viewer> {
        let h = &file.header;
        let (n, m, f) = (
            h.rest_mesh.vertices.len(),
            h.rest_cage.vertices.len(),
            file.frame_count(),
        );
        if let Some(src) = &frames {
            if src.len() != f {
                return Err(Error::Invalid(format!(
                    "the frames hold {} frames but {} has {f} cages",
                    src.len(),
                    options.input.display()
                )));
            }
            let first = src.read_frame(0)?;
            if first.vertices.len() != n {
                return Err(Error::Invalid(format!(
                    "frame 0 ({}) has {} vertices but the rest mesh of {} has {n}",
                    src.frame_name(0),
                    first.vertices.len(),
                    options.input.display()
                )));
            }
        }
        let save_to = match &options.save_to {
            Some(p) => p.clone(),
            None => default_save_path(&options.input),
        };
        cager::io::check_output(&save_to, OutputKind::File, &[&options.input])?;
        let folder = match save_to.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        if !folder.is_dir() {
            return Err(Error::file(
                &save_to,
                format!(
                    "cannot save here: the folder {} does not exist",
                    folder.display()
                ),
            ));
        }
        page_phi_bytes(n, m, options.top_k)?;
        let (product, phi, top_k): (Box<dyn CageProduct>, Vec<u8>, Option<TopKReport>) =
            match options.top_k {
                Some(k) => {
                    let cages: Vec<Vec<cager::Point>> = (0..f).map(|k| file.cage_f64(k)).collect();
                    let (top, report) = TopK::for_cages(
                        h.coords()?,
                        &h.rest_cage,
                        &h.rest_mesh.vertices,
                        &cages,
                        k,
                    )?;
                    let kk = top.k();
                    let mut bytes = Vec::with_capacity(8 * n * kk);
                    for i in 0..n {
                        bytes.extend(top.row(i).0.iter().flat_map(|j| j.to_le_bytes()));
                    }
                    for i in 0..n {
                        bytes.extend(top.row(i).1.iter().flat_map(|w| (*w as f32).to_le_bytes()));
                    }
                    (Box::new(top), bytes, Some(report))
                }
                None => {
                    let phi = h.rest_coordinates()?;
                    let bytes = encode_f32(
                        (0..n)
                            .flat_map(|i| (0..m).map(move |j| (i, j)))
                            .map(|(i, j)| phi[(i, j)] as f32),
                    );
                    (Box::new(phi), bytes, None)
                }
            };
        let diag = bounding_box_diagonal(&h.rest_mesh.vertices);
        // A frame that cannot be measured costs the strip, not the viewer (that frame's own
        // request answers with the reason).
        let (frame_errors, frame_errors_note) = match &frames {
            Some(src) => match frame_errors(src, product.as_ref(), &file, diag) {
                Ok(e) => (Some(e), None),
                Err(e) => (
                    None,
                    Some(format!("cannot measure the frames' errors: {e}")),
                ),
            },
            None => (None, None),
        };
        let cages = encode_f32(file.cages.iter().flatten().flatten().copied());
        let meta = serde_json::json!({
            "file": options.input.display().to_string(),
            "mesh_vertices": n,
            "mesh_faces": h.rest_mesh.faces.len(),
            "cage_vertices": m,
            "cage_faces": h.rest_cage.faces.len(),
            "frames": f,
            "frame_names": h.frame_names,
            "diagonal": diag,
            "has_frames": frames.is_some(),
            "frames_note": options.frames_note,
            // Per frame: RMS and max error (% of the diagonal) of the file's cages, for the
            // page's error strip; the page re-measures the frames it edits.
            "frame_errors": frame_errors.map(|e| serde_json::json!({
                "rms": e.iter().map(|x| x.rms).collect::<Vec<_>>(),
                "max": e.iter().map(|x| x.max).collect::<Vec<_>>(),
            })),
            "frame_errors_note": frame_errors_note,
            "save_to": save_to.display().to_string(),
            // The fit's RMS error (% of the diagonal) when the summary has it: the page's
            // default error-colour scale.
            "fit_rms": file.summary.pointer("/error/rms").and_then(|v| v.as_f64()),
            // With top-K: K and what it costs (`/api/phi` then holds indices and weights).
            "phi_top_k": top_k,
        });
        let rest = serde_json::json!({
            "mesh_vertices": h.rest_mesh.vertices,
            "mesh_faces": h.rest_mesh.faces,
            "cage_vertices": h.rest_cage.vertices,
            "cage_faces": h.rest_cage.faces,
            "handles": h.handles,
        });
        let token = server::random_token()?;
        Ok(Viewer {
            index: INDEX_HTML.replace(TOKEN_PLACEHOLDER, &token),
            token,
            meta: meta.to_string().into_bytes(),
            rest: rest.to_string().into_bytes(),
            phi,
            top_k,
            cages,
            file,
            frames,
            save_to,
            input: options.input.clone(),
            blends: Mutex::new(Vec::new()),
        })
    }

    /// The per-run token the served page holds and every write must send in [`TOKEN_HEADER`].
    pub fn token(&self) -> &str {
        &self.token
    }

    /// What the top-K Φ costs, when [`ViewOptions::top_k`] asked for it.
    pub fn top_k_report(&self) -> Option<&TopKReport> {
        self.top_k.as_ref()
    }

    /// Where Save writes.
    pub fn save_path(&self) -> &Path {
        &self.save_to
    }

    /// Answers one request. `path` may carry a query string (ignored). Never panics: unknown
    /// routes are 404, wrong methods 405, bad bodies 400/413, failures to read or write 500.
    pub fn handle(&self, method: &str, path: &str, body: &[u8]) -> Reply<'_> {
        let route = path.split(['?', '#']).next().unwrap_or("");
        let (page, post) = match route {
            "/" | "/index.html" => (Page::Index, false),
            "/viewer.js" => (Page::Script, false),
            "/api/meta" => (Page::Meta, false),
            "/api/rest" => (Page::Rest, false),
            "/api/phi" => (Page::Phi, false),
            "/api/cages" => (Page::Cages, false),
            "/api/save" => (Page::Save, true),
            "/api/blend" => (Page::Blend, true),
            _ => match route.strip_prefix("/api/frame/") {
                Some(k) => (Page::Frame(k), false),
                None => return Reply::error(404, format!("no such page: {route}")),
            },
        };
        let allowed = if post {
            method.eq_ignore_ascii_case("POST")
        } else {
            method.eq_ignore_ascii_case("GET") || method.eq_ignore_ascii_case("HEAD")
        };
        if !allowed {
            return Reply::error(405, format!("{method} is not allowed on {route}"));
        }
        match page {
            Page::Index => Reply::bytes("text/html; charset=utf-8", self.index.as_bytes()),
            Page::Script => Reply::bytes("text/javascript; charset=utf-8", VIEWER_JS.as_bytes()),
            Page::Meta => Reply::bytes("application/json", &self.meta),
            Page::Rest => Reply::bytes("application/json", &self.rest),
            Page::Phi => Reply::bytes("application/octet-stream", &self.phi),
            Page::Cages => Reply::bytes("application/octet-stream", &self.cages),
            Page::Save => self.save(body),
            Page::Blend => self.blend(body),
            Page::Frame(k) => self.frame(k),
        }
    }

    /// The body length `/api/save` expects: F × m × 3 f32.
    pub fn save_body_len(&self) -> usize {
        self.cages.len()
    }

    /// The longest body the route of `path` takes (a query string is ignored): the save's
    /// length, the largest blend's, 0 for every other route.
    pub fn body_limit(&self, path: &str) -> usize {
        match path.split(['?', '#']).next().unwrap_or("") {
            "/api/save" => self.save_body_len(),
            "/api/blend" => blend_body_max(self.file.header.rest_cage.vertices.len()),
            _ => 0,
        }
    }

    /// `/api/blend`: the cage blended from the posted key cages and weights ([`decode_blend`]),
    /// by a [`Blender`] prepared once per method and key cages (cached). Answers JSON: `cage`
    /// (m × 3 numbers, flat), `iterations`, `energy` ([start, end] or null), `solve_ms`,
    /// `setup_ms` (0 when cached), `cached`.
    fn blend(&self, body: &[u8]) -> Reply<'static> {
        let h = &self.file.header;
        let m = h.rest_cage.vertices.len();
        let req = match decode_blend(body, m) {
            Ok(r) => r,
            Err(e) => {
                let status = if body.len() > blend_body_max(m) {
                    413
                } else {
                    400
                };
                return Reply::error(status, e.to_string());
            }
        };
        let t = Instant::now();
        let (blender, cached) = match self.blender(&req) {
            Ok(b) => b,
            Err(e) => return Reply::error(status_of(&e), format!("cannot prepare the blend: {e}")),
        };
        let setup_ms = if cached { 0.0 } else { ms(t) };
        let t = Instant::now();
        match blender.pose(&req.weights) {
            Ok(p) => Reply::json(
                200,
                &serde_json::json!({
                    "cage": p.positions.iter().flatten().collect::<Vec<_>>(),
                    "iterations": p.iterations,
                    "energy": p.energy,
                    "solve_ms": ms(t),
                    "setup_ms": setup_ms,
                    "cached": cached,
                }),
            ),
            Err(e) => Reply::error(status_of(&e), format!("cannot blend: {e}")),
        }
    }

    /// The prepared blend of `req`'s method and key cages, from the cache or made (and cached);
    /// true when cached. The lock is not held while a blend is prepared.
    fn blender(&self, req: &BlendRequest) -> Result<(Arc<Blender>, bool)> {
        let lock = || self.blends.lock().unwrap_or_else(|p| p.into_inner());
        {
            let mut cache = lock();
            if let Some(i) = cache
                .iter()
                .position(|c| c.method == req.method && c.cage_bytes == req.cage_bytes)
            {
                let hit = cache.remove(i);
                let blender = Arc::clone(&hit.blender);
                cache.push(hit);
                return Ok((blender, true));
            }
        }
        let h = &self.file.header;
        let keys: Vec<Vec<cager::Point>> = req
            .cages
            .iter()
            .map(|c| c.iter().map(|p| p.map(f64::from)).collect())
            .collect();
        let refs: Vec<&[cager::Point]> = keys.iter().map(Vec::as_slice).collect();
        let blender = Arc::new(Blender::new(
            &h.rest_cage.vertices,
            &h.rest_cage.faces,
            &refs,
            req.method,
        )?);
        let mut cache = lock();
        if cache.len() >= BLEND_CACHE {
            cache.remove(0);
        }
        cache.push(CachedBlend {
            method: req.method,
            cage_bytes: req.cage_bytes.clone(),
            blender: Arc::clone(&blender),
        });
        Ok((blender, false))
    }

    /// `/api/frame/K`: input frame K's positions, n × 3 f32.
    fn frame(&self, k: &str) -> Reply<'static> {
        let Some(src) = &self.frames else {
            return Reply::error(
                404,
                "no input frames: start the viewer with --frames to see them",
            );
        };
        let Ok(k) = k.parse::<usize>() else {
            return Reply::error(400, format!("frame index {k:?} is not a number"));
        };
        if k >= src.len() {
            return Reply::error(
                404,
                format!("frame {k} does not exist: there are {} frames", src.len()),
            );
        }
        let n = self.file.header.rest_mesh.vertices.len();
        match src.read_frame(k) {
            Ok(mesh) if mesh.vertices.len() == n => Reply {
                status: 200,
                content_type: "application/octet-stream",
                body: Cow::Owned(encode_f32(
                    mesh.vertices.iter().flatten().map(|&c| c as f32),
                )),
                saved: None,
            },
            Ok(mesh) => Reply::error(
                500,
                format!(
                    "frame {k} ({}) has {} vertices, the rest mesh {n}",
                    src.frame_name(k),
                    mesh.vertices.len()
                ),
            ),
            Err(e) => Reply::error(500, e.to_string()),
        }
    }

    /// `/api/save`: the edited cages (F × m × 3 f32) become a new `.cager` file.
    fn save(&self, body: &[u8]) -> Reply<'static> {
        let h = &self.file.header;
        let cages = match decode_cages(body, self.file.frame_count(), h.rest_cage.vertices.len()) {
            Ok(c) => c,
            Err(e) => {
                return Reply::error(
                    if body.len() > self.save_body_len() {
                        413
                    } else {
                        400
                    },
                    e.to_string(),
                )
            }
        };
        // Checked at start too; again here in case a link appeared since.
        if let Err(e) = cager::io::check_output(&self.save_to, OutputKind::File, &[&self.input]) {
            return Reply::error(409, e.to_string());
        }
        let (edited, stats) = edited_file(&self.file, cages, &self.input);
        match edited.write(&self.save_to) {
            Ok(()) => {
                let mut reply = Reply::json(
                    200,
                    &serde_json::json!({
                        "path": self.save_to.display().to_string(),
                        "changed_frames": stats.frames,
                        "changed_cage_vertices": stats.vertices,
                    }),
                );
                reply.saved = Some(self.save_to.clone());
                reply
            }
            Err(e) => Reply::error(500, e.to_string()),
        }
    }
}

/// Milliseconds since `t`.
fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1e3
}

/// 400 for input the blend refuses (weights that do not sum to 1, a degenerate cage), 500 for
/// a numerical failure.
fn status_of(e: &Error) -> u16 {
    match e {
        Error::Invalid(_) => 400,
        _ => 500,
    }
}

/// Error of every frame's reconstruction Φ·C_k against input frame k, reading frames in parallel
/// blocks (memory bounded by the block).
///
/// * `phi`   the product Φ C (n rows)
/// * `diag`  the rest mesh's bounding-box diagonal (the unit of the errors)
fn frame_errors(
    src: &FrameSource,
    phi: &dyn CageProduct,
    file: &CagerFile,
    diag: f64,
) -> Result<Vec<FrameError>> {
    const BLOCK: usize = 16;
    let n = phi.vertex_count();
    let f = file.frame_count();
    let mut out = Vec::with_capacity(f);
    for start in (0..f).step_by(BLOCK) {
        let end = (start + BLOCK).min(f);
        let cages: Vec<Vec<cager::Point>> = (start..end).map(|k| file.cage_f64(k)).collect();
        let meshes = cager::par_map_in_order(start..end, |k| {
            let mesh = src.read_frame(k)?;
            if mesh.vertices.len() != n {
                return Err(Error::Invalid(format!(
                    "input frame {k} ({}) has {} vertices, the rest mesh {n}",
                    src.frame_name(k),
                    mesh.vertices.len()
                )));
            }
            Ok(mesh.vertices)
        })?;
        let recon = phi.reconstruct(&cages)?;
        out.extend(
            meshes
                .iter()
                .zip(&recon)
                .map(|(x, r)| frame_error(x, r, diag)),
        );
    }
    Ok(out)
}

/// Prepares the viewer, listens, calls `on_ready` with the page's URL, and serves (see
/// [`ViewServer::run`]).
///
/// * `file`     the fit to show and edit
/// * `frames`   the input sequence, or `None` for the reconstruction only
/// * `options`  input path, save path, port, exit after save
pub fn serve(
    file: CagerFile,
    frames: Option<FrameSource>,
    options: &ViewOptions,
    on_ready: impl FnOnce(&str),
) -> Result<Option<PathBuf>> {
    let server = ViewServer::bind(Viewer::new(file, frames, options)?, options)?;
    on_ready(&server.url());
    server.run()
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use cager::container::CagerHeader;
    use cager::TriMesh;

    /// A cube cage (8 vertices, 12 triangles, outward) around a tetrahedron mesh, 3 frames.
    pub(crate) fn fixture() -> CagerFile {
        let v = |x: f64, y: f64, z: f64| [x, y, z];
        let cube = TriMesh::new(
            vec![
                v(-1., -1., -1.),
                v(1., -1., -1.),
                v(1., 1., -1.),
                v(-1., 1., -1.),
                v(-1., -1., 1.),
                v(1., -1., 1.),
                v(1., 1., 1.),
                v(-1., 1., 1.),
            ],
            vec![
                [0, 2, 1],
                [0, 3, 2],
                [4, 5, 6],
                [4, 6, 7],
                [0, 1, 5],
                [0, 5, 4],
                [2, 3, 7],
                [2, 7, 6],
                [1, 2, 6],
                [1, 6, 5],
                [0, 4, 7],
                [0, 7, 3],
            ],
        );
        let tet = TriMesh::new(
            vec![
                v(0.1, 0.2, 0.3),
                v(0.5, -0.2, 0.1),
                v(-0.4, 0.3, -0.2),
                v(0.0, -0.5, 0.6),
            ],
            vec![[0, 1, 2], [0, 3, 1], [1, 3, 2], [2, 3, 0]],
        );
        let cage: Vec<[f32; 3]> = cube.vertices.iter().map(|p| p.map(|c| c as f32)).collect();
        let cages = (0..3)
            .map(|k| {
                cage.iter()
                    .map(|p| [p[0] + 0.1 * k as f32, p[1], p[2]])
                    .collect()
            })
            .collect();
        CagerFile {
            header: CagerHeader {
                rest_mesh: tet,
                rest_cage: cube,
                handles: vec![0, 1, 2, 3],
                coordinates: "mvc".into(),
                coordinate_params: serde_json::Value::Null,
                params: serde_json::json!({}),
                frame_names: vec!["a".into(), "b".into(), "c".into()],
                source: None,
                frame_times: None,
            },
            cages,
            summary: serde_json::json!({"rms": 0.1}),
        }
    }

    fn viewer(dir: &Path) -> Viewer {
        let input = dir.join("t.cager");
        let file = fixture();
        file.write(&input).unwrap();
        let options = ViewOptions {
            input,
            save_to: None,
            port: 0,
            exit_after_save: false,
            frames_note: None,
            top_k: None,
        };
        Viewer::new(file, None, &options).unwrap()
    }

    fn f32s(bytes: &[u8]) -> Vec<f32> {
        bytes
            .chunks_exact(4)
            .map(|b| f32::from_le_bytes(b.try_into().unwrap()))
            .collect()
    }

    #[test]
    fn routes_answer_with_the_data() {
        let dir = tempfile::tempdir().unwrap();
        let v = viewer(dir.path());
        assert_eq!(v.handle("GET", "/", b"").status, 200);
        assert!(String::from_utf8_lossy(&v.handle("GET", "/?x=1", b"").body).contains("viewer.js"));
        let js = v.handle("GET", "/viewer.js", b"");
        assert_eq!(
            (js.status, js.content_type),
            (200, "text/javascript; charset=utf-8")
        );
        assert!(js.body.len() > 100_000, "the bundle holds three.js");
        let meta: serde_json::Value =
            serde_json::from_slice(&v.handle("GET", "/api/meta", b"").body).unwrap();
        assert_eq!(
            (
                meta["mesh_vertices"].as_u64(),
                meta["cage_vertices"].as_u64(),
                meta["frames"].as_u64()
            ),
            (Some(4), Some(8), Some(3))
        );
        assert_eq!(meta["has_frames"], false);
        assert!(meta["save_to"]
            .as_str()
            .unwrap()
            .ends_with("t.edited.cager"));
        // Φ: 4 × 8, rows sum to 1 and reproduce the rest mesh from the rest cage.
        let phi = f32s(&v.handle("GET", "/api/phi", b"").body);
        assert_eq!(phi.len(), 32);
        let f = fixture();
        for i in 0..4 {
            let row = &phi[8 * i..8 * i + 8];
            assert!((row.iter().sum::<f32>() - 1.0).abs() < 1e-5);
            for d in 0..3 {
                let x: f64 = (0..8)
                    .map(|j| row[j] as f64 * f.header.rest_cage.vertices[j][d])
                    .sum();
                assert!((x - f.header.rest_mesh.vertices[i][d]).abs() < 1e-5);
            }
        }
        let cages = f32s(&v.handle("GET", "/api/cages", b"").body);
        assert_eq!(cages.len(), 3 * 8 * 3);
        assert_eq!(cages[3 * 8 * 2], f.cages[2][0][0]);
        let rest: serde_json::Value =
            serde_json::from_slice(&v.handle("GET", "/api/rest", b"").body).unwrap();
        assert_eq!(rest["cage_faces"].as_array().unwrap().len(), 12);
        assert_eq!(rest["handles"], serde_json::json!([0, 1, 2, 3]));
    }

    #[test]
    fn bad_requests_are_4xx() {
        let dir = tempfile::tempdir().unwrap();
        let v = viewer(dir.path());
        assert_eq!(v.handle("GET", "/nope", b"").status, 404);
        assert_eq!(
            v.handle("GET", "/api/frame/0", b"").status,
            404,
            "no frames given"
        );
        assert_eq!(v.handle("POST", "/api/meta", b"").status, 405);
        assert_eq!(v.handle("GET", "/api/save", b"").status, 405);
        assert_eq!(v.handle("DELETE", "/", b"").status, 405);
        let good = v.handle("GET", "/api/cages", b"").body.into_owned();
        assert_eq!(
            v.handle("POST", "/api/save", &good[..good.len() - 4])
                .status,
            400
        );
        assert_eq!(v.handle("POST", "/api/save", b"").status, 400);
        let mut long = good.clone();
        long.extend_from_slice(&[0; 12]);
        assert_eq!(v.handle("POST", "/api/save", &long).status, 413);
        let mut nan = good.clone();
        nan[12 * 9 + 4..12 * 9 + 8].copy_from_slice(&f32::NAN.to_le_bytes());
        let r = v.handle("POST", "/api/save", &nan);
        assert_eq!(r.status, 400);
        let msg = String::from_utf8_lossy(&r.body).into_owned();
        assert!(msg.contains("frame 1, vertex 1"), "{msg}");
        assert!(
            !dir.path().join("t.edited.cager").exists(),
            "nothing saved by a bad request"
        );
    }

    #[test]
    fn save_writes_a_new_file_that_differs_only_where_edited() {
        let dir = tempfile::tempdir().unwrap();
        let v = viewer(dir.path());
        let input_bytes = std::fs::read(dir.path().join("t.cager")).unwrap();
        let mut body = v.handle("GET", "/api/cages", b"").body.into_owned();
        let at = (8 + 5) * 12 + 8; // frame 1, vertex 5, z
        body[at..at + 4].copy_from_slice(&2.5f32.to_le_bytes());
        let r = v.handle("POST", "/api/save", &body);
        assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
        let saved = dir.path().join("t.edited.cager");
        assert_eq!(r.saved.as_deref(), Some(saved.as_path()));
        let answer: serde_json::Value = serde_json::from_slice(&r.body).unwrap();
        assert_eq!(
            (
                answer["changed_frames"].as_u64(),
                answer["changed_cage_vertices"].as_u64()
            ),
            (Some(1), Some(1))
        );
        assert_eq!(
            std::fs::read(dir.path().join("t.cager")).unwrap(),
            input_bytes,
            "input untouched"
        );
        let (a, b) = (fixture(), CagerFile::read(&saved).unwrap());
        assert_eq!(a.header, b.header);
        for k in 0..3 {
            for i in 0..8 {
                let expect = if (k, i) == (1, 5) {
                    [a.cages[k][i][0], a.cages[k][i][1], 2.5]
                } else {
                    a.cages[k][i]
                };
                assert_eq!(b.cages[k][i], expect, "frame {k} vertex {i}");
            }
        }
        assert_eq!(b.summary["edited_frames"], serde_json::json!([1]));
        assert_eq!(b.summary["fit_summary"], a.summary);
    }

    #[test]
    fn the_input_is_never_the_save_path() {
        let dir = tempfile::tempdir().unwrap();
        let input = dir.path().join("t.cager");
        fixture().write(&input).unwrap();
        let via_dot = dir.path().join(".").join("t.cager");
        let options = ViewOptions {
            input: input.clone(),
            save_to: Some(via_dot),
            port: 0,
            exit_after_save: false,
            frames_note: None,
            top_k: None,
        };
        let err = Viewer::new(fixture(), None, &options)
            .err()
            .expect("refused");
        assert!(err.to_string().contains("is the input"), "{err}");
    }

    #[test]
    fn frames_must_match_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let input = dir.path().join("t.cager");
        let f = fixture();
        f.write(&input).unwrap();
        let mut files = Vec::new();
        for k in 0..2 {
            let p = dir.path().join(format!("f{k}.obj"));
            cager::io::write_mesh(&p, &f.header.rest_mesh).unwrap();
            files.push(p);
        }
        let options = ViewOptions {
            input,
            save_to: None,
            port: 0,
            exit_after_save: false,
            frames_note: None,
            top_k: None,
        };
        let frames = FrameSource::from_files(files.clone()).unwrap();
        let err = Viewer::new(f.clone(), Some(frames), &options)
            .err()
            .expect("2 frames for 3 cages");
        assert!(err.to_string().contains("2 frames"), "{err}");
        let p = dir.path().join("f2.obj");
        cager::io::write_mesh(&p, &f.header.rest_mesh).unwrap();
        files.push(p);
        let v = Viewer::new(
            f.clone(),
            Some(FrameSource::from_files(files.clone()).unwrap()),
            &options,
        )
        .unwrap();
        let frame = f32s(&v.handle("GET", "/api/frame/2", b"").body);
        assert_eq!(frame.len(), 12);
        assert_eq!(frame[3], f.header.rest_mesh.vertices[1][0] as f32);
        assert_eq!(v.handle("GET", "/api/frame/3", b"").status, 404);
        assert_eq!(v.handle("GET", "/api/frame/x", b"").status, 400);
        assert_eq!(v.handle("GET", "/api/frame/-1", b"").status, 400);
        let good_meta: serde_json::Value =
            serde_json::from_slice(&v.handle("GET", "/api/meta", b"").body).unwrap();
        assert_eq!(good_meta["frame_errors_note"], serde_json::Value::Null);
        // A frame of another mesh: no strip, and why; the viewer still starts.
        let odd = dir.path().join("odd.obj");
        let mut other = f.header.rest_mesh.clone();
        other.vertices.push([0.0; 3]);
        cager::io::write_mesh(&odd, &other).unwrap();
        let mut odd_files = files.clone();
        odd_files[2] = odd;
        let w = Viewer::new(
            f.clone(),
            Some(FrameSource::from_files(odd_files).unwrap()),
            &options,
        )
        .unwrap();
        let odd_meta: serde_json::Value =
            serde_json::from_slice(&w.handle("GET", "/api/meta", b"").body).unwrap();
        assert_eq!(odd_meta["frame_errors"], serde_json::Value::Null);
        let note = odd_meta["frame_errors_note"].as_str().unwrap();
        assert!(
            note.contains("frame 2") && note.contains("5 vertices"),
            "{note}"
        );
        // Cage k is the rest cage moved by 0.1·k in x and every frame is the rest mesh, so
        // every vertex of frame k is off by 0.1·k (MVC reproduce translations).
        let meta: serde_json::Value =
            serde_json::from_slice(&v.handle("GET", "/api/meta", b"").body).unwrap();
        let diag = bounding_box_diagonal(&f.header.rest_mesh.vertices);
        for key in ["rms", "max"] {
            let e = meta["frame_errors"][key].as_array().unwrap();
            assert_eq!(e.len(), 3);
            for (k, x) in e.iter().enumerate() {
                let want = 100.0 * 0.1 * k as f64 / diag;
                assert!(
                    (x.as_f64().unwrap() - want).abs() < 1e-4,
                    "{key}[{k}] = {x}, not {want}"
                );
            }
        }
    }

    /// A `/api/blend` body: method code, weights, key cages (frames `keys` of the fixture).
    pub(crate) fn blend_body(method: u32, weights: &[f64], keys: &[usize]) -> Vec<u8> {
        let f = fixture();
        let mut b = method.to_le_bytes().to_vec();
        b.extend_from_slice(&(weights.len() as u32).to_le_bytes());
        for w in weights {
            b.extend_from_slice(&w.to_le_bytes());
        }
        for &k in keys {
            b.extend(encode_f32(f.cages[k].iter().flatten().copied()));
        }
        b
    }

    fn blend_json(v: &Viewer, body: &[u8]) -> (u16, serde_json::Value) {
        let r = v.handle("POST", "/api/blend", body);
        (r.status, serde_json::from_slice(&r.body).unwrap())
    }

    fn cage_of(answer: &serde_json::Value) -> Vec<cager::Point> {
        let flat: Vec<f64> = answer["cage"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        flat.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect()
    }

    #[test]
    fn blend_answers_the_library_pose_for_each_method_and_caches() {
        let dir = tempfile::tempdir().unwrap();
        let v = viewer(dir.path());
        let f = fixture();
        let (rest, faces) = (&f.header.rest_cage.vertices, &f.header.rest_cage.faces);
        // Cage k is the rest cage moved by 0.1·k in x: the linear blend of 0 and 2 at
        // (−0.25, 1.25) is moved by 0.25 (extrapolated past key 2).
        let (status, lin) = blend_json(&v, &blend_body(0, &[-0.25, 1.25], &[0, 2]));
        assert_eq!(status, 200, "{lin}");
        for (p, q) in cage_of(&lin).iter().zip(rest) {
            assert!((p[0] - q[0] - 0.25).abs() < 1e-6 && p[1] == q[1] && p[2] == q[2]);
        }
        assert_eq!(lin["energy"], serde_json::Value::Null);
        for (code, method) in [(1, InterpMethod::Rigid), (2, InterpMethod::Shells)] {
            let w = [0.3, 0.2, 0.5];
            let keys: Vec<Vec<cager::Point>> = [0, 1, 2].iter().map(|&k| f.cage_f64(k)).collect();
            let refs: Vec<&[cager::Point]> = keys.iter().map(Vec::as_slice).collect();
            let want = Blender::new(rest, faces, &refs, method)
                .unwrap()
                .pose(&w)
                .unwrap();
            let body = blend_body(code, &w, &[0, 1, 2]);
            let (status, first) = blend_json(&v, &body);
            assert_eq!(status, 200, "{first}");
            assert_eq!(
                cage_of(&first),
                want.positions,
                "{method:?}: the library's pose"
            );
            assert_eq!(first["cached"], false);
            assert_eq!(first["iterations"], want.iterations);
            let (_, again) = blend_json(&v, &body);
            assert_eq!(
                again["cached"], true,
                "the same keys and method: prepared once"
            );
            assert_eq!(again["setup_ms"], 0.0);
            assert_eq!(cage_of(&again), want.positions);
        }
        // Other keys, another method: prepared anew; the cache keeps the last BLEND_CACHE.
        let bodies: Vec<Vec<u8>> = (0..BLEND_CACHE + 1)
            .map(|i| blend_body(2, &[0.5, 0.5], &[i % 3, (i + 1 + i / 3) % 3]))
            .collect();
        for b in &bodies {
            assert_eq!(blend_json(&v, b).0, 200);
        }
        assert!(v.blends.lock().unwrap().len() <= BLEND_CACHE);
    }

    #[test]
    fn bad_blends_are_refused_with_the_reason() {
        let dir = tempfile::tempdir().unwrap();
        let v = viewer(dir.path());
        let good = blend_body(2, &[0.5, 0.5], &[0, 1]);
        assert_eq!(v.handle("POST", "/api/blend", &good).status, 200);
        assert_eq!(v.handle("GET", "/api/blend", b"").status, 405);
        let refused = |body: &[u8], status: u16, says: &str| {
            let (got, answer) = blend_json(&v, body);
            let msg = answer["error"].as_str().unwrap_or_default().to_string();
            assert_eq!(got, status, "{msg}");
            assert!(msg.contains(says), "{msg:?} does not say {says:?}");
        };
        let mut method = good.clone();
        method[0] = 7;
        refused(&method, 400, "method 7 is unknown");
        refused(&blend_body(2, &[1.0], &[0]), 400, "1 key frames; 2 to 4");
        // Longer than any blend: 413, and why.
        refused(
            &blend_body(2, &[0.2; 5], &[0, 1, 2, 0, 1]),
            413,
            "5 key frames",
        );
        refused(&blend_body(2, &[0.6, 0.6], &[0, 1]), 400, "sum to 1.2");
        refused(
            &blend_body(2, &[-4.5, 5.5], &[0, 1]),
            400,
            "weight 0 is -4.5",
        );
        refused(
            &blend_body(2, &[f64::NAN, 0.5], &[0, 1]),
            400,
            "weight 0 is NaN",
        );
        refused(&good[..good.len() - 1], 400, "expected 216");
        refused(&good[..5], 400, "head");
        let mut nan = good.clone();
        let at = 8 + 16 + (8 + 3) * 12 + 4; // key 1, vertex 3, y
        nan[at..at + 4].copy_from_slice(&f32::NAN.to_le_bytes());
        refused(
            &nan,
            400,
            "blend: key 1, vertex 3 has a non-finite coordinate",
        );
        let mut long = blend_body(2, &[0.25; 4], &[0, 1, 2, 0]);
        long.push(0);
        assert_eq!(long.len(), v.body_limit("/api/blend?x") + 1);
        refused(&long, 413, "bytes");
        assert!(
            v.blends.lock().unwrap().len() == 1,
            "only the good blend was prepared"
        );
    }

    #[test]
    fn a_phi_too_large_for_the_page_is_refused_naming_top_k() {
        assert_eq!(page_phi_bytes(10_002, 252, None).unwrap(), 10_002 * 252 * 4);
        assert_eq!(
            page_phi_bytes(10_002, 252, Some(16)).unwrap(),
            10_002 * 16 * 8
        );
        assert_eq!(page_phi_bytes(100, 8, Some(16)).unwrap(), 100 * 8 * 8);
        let dense = page_phi_bytes(640_002, 2000, None).unwrap_err().to_string();
        assert!(
            dense.contains("5.1 GB") && dense.contains("--top-k"),
            "{dense}"
        );
        assert!(dense.contains("at most 209"), "{dense}");
        assert!(page_phi_bytes(640_002, 2000, Some(16)).is_ok());
        let big_k = page_phi_bytes(640_002, 2000, Some(500))
            .unwrap_err()
            .to_string();
        assert!(big_k.contains("top-500"), "{big_k}");
    }

    #[test]
    fn default_save_path_is_beside_the_input() {
        assert_eq!(
            default_save_path(Path::new("a/crane.cager")),
            Path::new("a/crane.edited.cager")
        );
        assert_eq!(
            default_save_path(Path::new("fit.bin")),
            Path::new("fit.bin.edited.cager")
        );
    }

    #[test]
    fn only_this_host_may_call() {
        assert!(host_allowed(Some("127.0.0.1:8080"), 8080));
        assert!(host_allowed(Some("localhost:8080"), 8080));
        assert!(!host_allowed(Some("LOCALHOST:8080"), 8080));
        assert!(!host_allowed(Some("127.0.0.1:8080 "), 8080));
        assert!(!host_allowed(Some("evil.example:8080"), 8080));
        assert!(!host_allowed(Some("127.0.0.1:8081"), 8080));
        assert!(!host_allowed(None, 8080));
    }
}
