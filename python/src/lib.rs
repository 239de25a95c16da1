//! `cager._cager`: the cager library for Python, NumPy arrays in and out.
//!
//! Arrays are checked here (shape, dtype) and errors name the argument and the expected shape;
//! the library's errors become `cager.CagerError` with the library's message. Long calls run on
//! a worker thread while the caller waits without the GIL, checking for Ctrl-C every few
//! milliseconds (see [`interruptible`]).

mod arrays;
mod options;

use arrays::{faces_arg, frames_arg, matrix_arg, points_arg, to_array2, to_array3, to_index_array};
use cager::cage::{generate_cage_for_animation, motion_frame_indices};
use cager::codec::{
    compress as compress_bytes, write_obj_frames, write_pc2, CodecInput, Decoder, CGZ_MAGIC,
};
use cager::container::{CagerFile, CagerHeader};
use cager::coords::mean_value_coordinates as mvc;
use cager::fit::{apply_cage, CageFit as RustCageFit};
use cager::io::{atomic_write_bytes, read_mesh, BakedAnimation, FrameOptions, FrameSource};
use cager::maxvol::{select_handles as rust_select_handles, MaxvolOptions};
use cager::pipeline::{cager_header, fit_sequence, reconstruct_block, Fitted, HeldPhi};
use cager::{Point, TriMesh};
use faer::Mat;
use numpy::{PyArray1, PyArray2, PyArray3};
use pyo3::create_exception;
use pyo3::exceptions::{PyException, PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{channel, RecvTimeoutError};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::{Duration, Instant};

create_exception!(
    cager,
    CagerError,
    PyException,
    "An error of the cager library: bad input (the message names the file, the element and \
     what was expected) or a numerical failure the input causes."
);

/// The library's error as a `CagerError` carrying its message.
fn lib_err(e: cager::Error) -> PyErr {
    CagerError::new_err(e.to_string())
}

/// How often a waiting call looks for Ctrl-C.
const POLL: Duration = Duration::from_millis(20);

/// Runs `work` on a worker thread while the caller waits without the GIL, checking for signals
/// every [`POLL`]. On Ctrl-C (or any signal handler raising) the cancel flag is set and the
/// exception is raised at once; work that looks at the flag (fits, frame reading) stops at the
/// next frame, other work finishes in the background and its result is dropped.
fn interruptible<T: Send + 'static>(
    py: Python<'_>,
    work: impl FnOnce(&AtomicBool) -> cager::Result<T> + Send + 'static,
) -> PyResult<T> {
    let cancel = Arc::new(AtomicBool::new(false));
    let flag = cancel.clone();
    let (tx, rx) = channel();
    std::thread::Builder::new()
        .name("cager".into())
        .spawn(move || {
            let _ = tx.send(work(&flag));
        })
        .map_err(|e| PyRuntimeError::new_err(format!("cannot start a worker thread: {e}")))?;
    let mut rx = rx;
    loop {
        // The receiver is not Sync: it goes into the GIL-free wait and comes back out.
        let (received, back) = py.detach(move || (rx.recv_timeout(POLL), rx));
        rx = back;
        match received {
            Ok(result) => return result.map_err(lib_err),
            Err(RecvTimeoutError::Timeout) => {
                if let Err(e) = py.check_signals() {
                    cancel.store(true, Ordering::Relaxed);
                    return Err(e);
                }
            }
            Err(RecvTimeoutError::Disconnected) => {
                return Err(PyRuntimeError::new_err(
                    "cager: the computation panicked (a bug: please report it with the input)",
                ))
            }
        }
    }
}

/// The error a cancelled computation returns (never seen: the signal's exception is raised).
fn cancelled() -> cager::Error {
    cager::Error::Invalid("interrupted".into())
}

/// A JSON value as Python objects (dicts, lists, floats...), through the standard `json` module.
fn to_py_json<'py>(py: Python<'py>, value: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(value)
        .map_err(|e| PyRuntimeError::new_err(format!("cannot encode JSON: {e}")))?;
    py.import("json")?.call_method1("loads", (text,))
}

fn to_json(value: &impl serde::Serialize) -> PyResult<serde_json::Value> {
    serde_json::to_value(value)
        .map_err(|e| PyRuntimeError::new_err(format!("cannot encode JSON: {e}")))
}

/// Mean value coordinates Φ of points with respect to a closed triangle cage (Ju et al. 2005).
///
/// Inputs:
///   cage_v  #CV by 3 float64 cage vertex positions
///   cage_f  #CF by 3 integer triangles (zero-based, consistently oriented either way)
///   points  #P by 3 float64 query positions, inside or outside the cage
/// Outputs:
///   phi     #P by #CV float64, row i the coordinates of point i (rows sum to 1, phi @ cage_v
///           reproduces the points)
#[pyfunction]
fn mean_value_coordinates<'py>(
    py: Python<'py>,
    cage_v: &Bound<'py, PyAny>,
    cage_f: &Bound<'py, PyAny>,
    points: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let cv = points_arg(cage_v, "cage_v", "#CV")?.to_vec();
    let cf = faces_arg(cage_f, "cage_f")?;
    let p = points_arg(points, "points", "#P")?.to_vec();
    let phi = interruptible(py, move |_| mvc(&cv, &cf, &p))?;
    to_array2(py, &phi)
}

/// Harmonic coordinates Φ of points with respect to a closed triangle cage (Joshi et al. 2007),
/// solved on a grid.
///
/// Inputs:
///   cage_v      #CV by 3 float64 cage vertex positions
///   cage_f      #CF by 3 integer triangles of a closed cage
///   points      #P by 3 float64 query positions (inside the cage)
///   resolution  grid cells along the longest side of the cage's bounding box
/// Outputs:
///   phi         #P by #CV float64 (rows sum to 1, non-negative)
#[pyfunction]
#[pyo3(signature = (cage_v, cage_f, points, resolution=cager::coords::DEFAULT_RESOLUTION))]
fn harmonic_coordinates<'py>(
    py: Python<'py>,
    cage_v: &Bound<'py, PyAny>,
    cage_f: &Bound<'py, PyAny>,
    points: &Bound<'py, PyAny>,
    resolution: usize,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let cv = points_arg(cage_v, "cage_v", "#CV")?.to_vec();
    let cf = faces_arg(cage_f, "cage_f")?;
    let p = points_arg(points, "points", "#P")?.to_vec();
    let phi = interruptible(py, move |_| {
        cager::coords::harmonic_coordinates(&cv, &cf, &p, resolution)
    })?;
    to_array2(py, &phi)
}

/// Picks handle rows of Φ by maxvol (square, or rectangular for k > #CV rows).
///
/// Inputs:
///   phi    #V by #CV float64 cage coordinates (#V >= #CV)
///   k      number of rows, #CV <= k <= #V; None: #CV (square maxvol)
///   delta  stop when every coefficient is at most 1 + delta (None: the library's default)
/// Outputs:
///   rows   k distinct int64 mesh vertex indices
#[pyfunction]
#[pyo3(signature = (phi, k=None, delta=None))]
fn select_handles<'py>(
    py: Python<'py>,
    phi: &Bound<'py, PyAny>,
    k: Option<usize>,
    delta: Option<f64>,
) -> PyResult<Bound<'py, PyArray1<i64>>> {
    let phi = matrix_arg(phi, "phi")?;
    let mut opts = MaxvolOptions::default();
    if let Some(d) = delta {
        opts.delta = d;
    }
    let sel = interruptible(py, move |_| rust_select_handles(phi.as_ref(), k, &opts))?;
    Ok(to_index_array(py, &sel.rows))
}

/// The per-frame solver: precomputes once from Φ and the rest cage, then turns a frame into a
/// cage with one small matrix product.
///
/// CageFit(phi, cage_v, cage_f, **options)
///   phi     #V by #CV float64 coordinates of the rest mesh
///   cage_v  #CV by 3 float64 rest cage, cage_f #CF by 3 integer triangles
///   options the solver's options of `cager fit` (see `default_options()`): tau, laplacian,
///           temporal, rows, maxvol_delta, rotation_iterations, prior_weight, hard_split
#[pyclass(module = "cager", frozen)]
struct CageFit {
    solver: RustCageFit,
}

#[pymethods]
impl CageFit {
    #[new]
    #[pyo3(signature = (phi, cage_v, cage_f, **options))]
    fn new(
        py: Python<'_>,
        phi: &Bound<'_, PyAny>,
        cage_v: &Bound<'_, PyAny>,
        cage_f: &Bound<'_, PyAny>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let phi = matrix_arg(phi, "phi")?;
        let cage = TriMesh::new(
            points_arg(cage_v, "cage_v", "#CV")?.to_vec(),
            faces_arg(cage_f, "cage_f")?,
        );
        let fit = options::fit_options(options, false)?.sequence.fit;
        let solver = interruptible(py, move |_| RustCageFit::new(phi.as_ref(), &cage, &fit))?;
        Ok(CageFit { solver })
    }

    /// The cage of one frame.
    ///
    ///   frame  #V by 3 float64 mesh positions
    ///   prev   #CV by 3 float64 cage of the previous frame (temporal term); None: rest cage
    /// Returns #CV by 3 float64.
    #[pyo3(signature = (frame, prev=None))]
    fn solve<'py>(
        &self,
        py: Python<'py>,
        frame: &Bound<'py, PyAny>,
        prev: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let f = points_arg(frame, "frame", "#V")?;
        self.check_len(f.points().len(), "frame", self.solver.mesh_len(), "#V")?;
        let p = self.prev_arg(prev)?;
        let (fp, pp) = (f.points(), p.as_ref().map(|p| p.points()));
        let cage = py.detach(|| self.solver.solve(fp, pp));
        arrays::points_to_array(py, &cage)
    }

    /// Cages of consecutive frames in one product (faster than solve per frame).
    ///
    ///   frames  F by #V by 3 float64
    ///   prev    #CV by 3 float64 cage before the first frame; None: rest cage
    /// Returns F by #CV by 3 float64.
    #[pyo3(signature = (frames, prev=None))]
    fn solve_block<'py>(
        &self,
        py: Python<'py>,
        frames: &Bound<'py, PyAny>,
        prev: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let f = frames_arg(frames, "frames")?;
        self.check_len(f.vertices(), "frames", self.solver.mesh_len(), "#V")?;
        let p = self.prev_arg(prev)?;
        let list = f.frames();
        let pp = p.as_ref().map(|p| p.points());
        let cages = py.detach(|| self.solver.solve_block(&list, pp));
        to_array3(py, &cages, self.solver.cage_len())
    }

    /// The #CV square-maxvol handle rows (int64 mesh vertex indices).
    #[getter]
    fn handles<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        to_index_array(py, self.solver.handles())
    }

    /// The rows the data term fits (int64 mesh vertex indices).
    #[getter]
    fn rows<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        to_index_array(py, self.solver.fitted_rows())
    }

    /// Number of directions fixed by the prior rather than the data.
    #[getter]
    fn regularised(&self) -> usize {
        self.solver.regularised()
    }

    /// Singular values of the fitted rows and of the handle submatrix, as a dict.
    #[getter]
    fn spectrum<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py_json(py, &to_json(self.solver.spectrum())?)
    }

    fn __repr__(&self) -> String {
        format!(
            "CageFit(#V={}, #CV={}, rows={}, regularised={})",
            self.solver.mesh_len(),
            self.solver.cage_len(),
            self.solver.fitted_rows().len(),
            self.solver.regularised()
        )
    }
}

impl CageFit {
    fn check_len(&self, got: usize, name: &str, want: usize, sym: &str) -> PyResult<()> {
        if got != want {
            return Err(PyValueError::new_err(format!(
                "{name}: expected {sym} = {want} vertices (the rest mesh's), got {got}"
            )));
        }
        Ok(())
    }

    fn prev_arg<'py>(
        &self,
        prev: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Option<arrays::Points<'py>>> {
        let Some(p) = prev else { return Ok(None) };
        let p = points_arg(p, "prev", "#CV")?;
        self.check_len(p.points().len(), "prev", self.solver.cage_len(), "#CV")?;
        Ok(Some(p))
    }
}

/// A CageR result: the rest mesh, the rest cage, the handle rows and one cage per frame, with
/// the fit's summary. Made by `fit()` or read from a `.cager` file by `read()`.
#[pyclass(module = "cager", frozen)]
struct Fit {
    header: CagerHeader,
    /// F cages, #CV by 3 each.
    cages: Vec<Vec<Point>>,
    summary: serde_json::Value,
    /// Φ of the rest mesh (#V by #CV), computed on first use when read from a file.
    phi: OnceLock<Mat<f64>>,
}

impl Fit {
    fn phi_mat(&self, py: Python<'_>) -> PyResult<&Mat<f64>> {
        if let Some(p) = self.phi.get() {
            return Ok(p);
        }
        let h = self.header.clone();
        let phi = interruptible(py, move |_| h.rest_coordinates())?;
        Ok(self.phi.get_or_init(|| phi))
    }

    fn from_file(file: CagerFile) -> Fit {
        let cages = (0..file.frame_count()).map(|k| file.cage_f64(k)).collect();
        Fit {
            header: file.header,
            cages,
            summary: file.summary,
            phi: OnceLock::new(),
        }
    }

    fn to_file(&self) -> CagerFile {
        CagerFile {
            header: self.header.clone(),
            cages: self
                .cages
                .iter()
                .map(|c| {
                    c.iter()
                        .map(|p| [p[0] as f32, p[1] as f32, p[2] as f32])
                        .collect()
                })
                .collect(),
            summary: self.summary.clone(),
        }
    }

    fn frame_index(&self, k: isize) -> PyResult<usize> {
        let f = self.cages.len() as isize;
        let i = if k < 0 { k + f } else { k };
        if !(0..f).contains(&i) {
            return Err(pyo3::exceptions::PyIndexError::new_err(format!(
                "frame {k} out of range: the fit has {f} frames"
            )));
        }
        Ok(i as usize)
    }
}

#[pymethods]
impl Fit {
    /// F by #CV by 3 float64: the fitted cage of every frame (float32-rounded when read from a
    /// file, which stores float32).
    #[getter]
    fn cages<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<f64>>> {
        to_array3(py, &self.cages, self.header.rest_cage.vertices.len())
    }

    /// #V by 3 float64 rest mesh vertices.
    #[getter]
    fn rest_vertices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        arrays::points_to_array(py, &self.header.rest_mesh.vertices)
    }

    /// #F by 3 int64 rest mesh triangles.
    #[getter]
    fn rest_faces<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<i64>>> {
        arrays::faces_to_array(py, &self.header.rest_mesh.faces)
    }

    /// #CV by 3 float64 rest cage vertices.
    #[getter]
    fn cage_vertices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        arrays::points_to_array(py, &self.header.rest_cage.vertices)
    }

    /// #CF by 3 int64 cage triangles.
    #[getter]
    fn cage_faces<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<i64>>> {
        arrays::faces_to_array(py, &self.header.rest_cage.faces)
    }

    /// #CV int64 handle rows (mesh vertex indices).
    #[getter]
    fn handles<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        to_index_array(py, &self.header.handles)
    }

    /// One name per frame.
    #[getter]
    fn frame_names(&self) -> Vec<String> {
        self.header.frame_names.clone()
    }

    /// The solver's options, as stored in the file (a dict).
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py_json(py, &self.header.params)
    }

    /// The summary of the fit (the table of `cager fit`, as `cager fit --json` prints it).
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py_json(py, &self.summary)
    }

    /// #V by #CV float64 coordinates Φ of the rest mesh (computed once on first use).
    #[getter]
    fn phi<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let phi = self.phi_mat(py)?;
        to_array2(py, phi)
    }

    /// The mesh of frame k, Φ · C_k: #V by 3 float64 (negative k counts from the end).
    fn reconstruct<'py>(&self, py: Python<'py>, k: isize) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let k = self.frame_index(k)?;
        let phi = self.phi_mat(py)?;
        let cage = &self.cages[k];
        let mesh = py.detach(|| apply_cage(phi.as_ref(), cage));
        arrays::points_to_array(py, &mesh)
    }

    /// The mesh that any cage makes, Φ · C: cage #CV by 3 float64 → #V by 3 float64 (an edited
    /// cage deforms the rest mesh live).
    fn deform<'py>(
        &self,
        py: Python<'py>,
        cage: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let c = points_arg(cage, "cage", "#CV")?;
        let m = self.header.rest_cage.vertices.len();
        if c.points().len() != m {
            return Err(PyValueError::new_err(format!(
                "cage: expected #CV = {m} vertices (the rest cage's), got {}",
                c.points().len()
            )));
        }
        let phi = self.phi_mat(py)?;
        let pts = c.points();
        let mesh = py.detach(|| apply_cage(phi.as_ref(), pts));
        arrays::points_to_array(py, &mesh)
    }

    /// Φ kept to its k largest coordinates per vertex, refitted to this fit's cages (as
    /// `cager reconstruct --top-k`): (cols #V by k int64, weights #V by k float64, report dict:
    /// bytes, the gap to Φ · C measured on sampled vertices and the bound, % of the diagonal).
    /// The mesh of a cage C is `(weights[..., None] * C[cols]).sum(1)`.
    fn top_k<'py>(&self, py: Python<'py>, k: usize) -> PyResult<Bound<'py, PyTuple>> {
        let (h, cages) = (self.header.clone(), self.cages.clone());
        let (top, report) = interruptible(py, move |_| {
            let coords = h.coords()?;
            cager::coords::TopK::for_cages(coords, &h.rest_cage, &h.rest_mesh.vertices, &cages, k)
        })?;
        let (n, kk) = (top.nrows(), top.k());
        let (mut cols, mut weights) = (Vec::with_capacity(n * kk), Vec::with_capacity(n * kk));
        for i in 0..n {
            let (c, w) = top.row(i);
            cols.extend(c.iter().map(|&j| j as i64));
            weights.extend_from_slice(w);
        }
        let cols = arrays::rows_to_array(py, cols, n, kk)?;
        let weights = arrays::rows_to_array(py, weights, n, kk)?;
        let report = to_py_json(py, &to_json(&report)?)?;
        PyTuple::new(py, [cols.into_any(), weights.into_any(), report])
    }

    /// A copy of this fit with other cages (F by #CV by 3 float64, any F >= 1): the frame names
    /// are kept where there are enough and numbered otherwise; the summary notes the edit.
    fn with_cages(&self, cages: &Bound<'_, PyAny>) -> PyResult<Fit> {
        let c = frames_arg(cages, "cages")?;
        let m = self.header.rest_cage.vertices.len();
        if c.vertices() != m {
            return Err(PyValueError::new_err(format!(
                "cages: expected F by #CV by 3 with #CV = {m} (the rest cage's), got #CV = {}",
                c.vertices()
            )));
        }
        let cages: Vec<Vec<Point>> = c.frames().iter().map(|f| f.to_vec()).collect();
        let mut header = self.header.clone();
        header.frame_names = (0..cages.len())
            .map(|k| {
                self.header
                    .frame_names
                    .get(k)
                    .cloned()
                    .unwrap_or_else(|| format!("frame_{k:04}"))
            })
            .collect();
        let mut summary = self.summary.clone();
        if let Some(obj) = summary.as_object_mut() {
            obj.insert("edited_cages".into(), serde_json::Value::Bool(true));
        }
        let phi = OnceLock::new();
        if let Some(p) = self.phi.get() {
            let _ = phi.set(p.clone());
        }
        Ok(Fit {
            header,
            cages,
            summary,
            phi,
        })
    }

    /// Writes the `.cager` file atomically (cages stored as float32, as `cager fit` does).
    fn save(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        let file = self.to_file();
        interruptible(py, move |_| file.write(&path))
    }

    fn __len__(&self) -> usize {
        self.cages.len()
    }

    fn __repr__(&self) -> String {
        format!(
            "Fit(frames={}, #V={}, #CV={})",
            self.cages.len(),
            self.header.rest_mesh.vertices.len(),
            self.header.rest_cage.vertices.len()
        )
    }
}

/// Frames from a path (folder, MD2, point cache, glTF), a list of mesh files, or an array.
fn frame_source(
    frames: &Bound<'_, PyAny>,
    faces: Option<&Bound<'_, PyAny>>,
    options: &FrameOptions,
) -> PyResult<FrameSource> {
    if let Ok(path) = frames.extract::<PathBuf>() {
        return open_paths(&[path], options);
    }
    if frames.is_instance_of::<PyList>() || frames.is_instance_of::<PyTuple>() {
        if let Ok(paths) = frames.extract::<Vec<PathBuf>>() {
            return open_paths(&paths, options);
        }
    }
    let f = frames_arg(frames, "frames")?;
    let faces = match faces {
        Some(x) => faces_arg(x, "faces")?,
        None => Vec::new(),
    };
    let count = f.frames().len();
    let anim = BakedAnimation {
        faces,
        frames: f.frames().iter().map(|x| x.to_vec()).collect(),
        times: (0..count).map(|k| k as f64).collect(),
        name: "frames".into(),
    };
    FrameSource::from_baked(anim).map_err(lib_err)
}

/// As `cager fit --frames`: one folder or animation file, or a list of mesh files.
fn open_paths(paths: &[PathBuf], options: &FrameOptions) -> PyResult<FrameSource> {
    match paths {
        [] => Err(PyValueError::new_err("frames: the list of files is empty")),
        [one] if one.is_dir() || !is_mesh_file(one) => {
            FrameSource::open_with(one, options).map_err(lib_err)
        }
        many => FrameSource::from_files(many.to_vec()).map_err(lib_err),
    }
}

fn is_mesh_file(p: &Path) -> bool {
    cager::io::MeshFormat::from_path(p).is_some()
}

/// The cage argument of `fit`: a path, `"auto"`, or a (vertices, faces) pair.
enum CageArg {
    Mesh(TriMesh, String),
    Auto,
}

fn cage_arg(cage: &Bound<'_, PyAny>) -> PyResult<CageArg> {
    if let Ok(s) = cage.extract::<String>() {
        if s == "auto" {
            return Ok(CageArg::Auto);
        }
    }
    if let Ok(path) = cage.extract::<PathBuf>() {
        let mesh = read_mesh(&path).map_err(lib_err)?;
        return Ok(CageArg::Mesh(mesh, path.display().to_string()));
    }
    if let Ok((v, f)) = cage.extract::<(Bound<'_, PyAny>, Bound<'_, PyAny>)>() {
        let mesh = TriMesh::new(
            points_arg(&v, "cage[0] (vertices)", "#CV")?.to_vec(),
            faces_arg(&f, "cage[1] (faces)")?,
        );
        return Ok(CageArg::Mesh(mesh, "the cage".into()));
    }
    Err(PyTypeError::new_err(format!(
        "cage: expected a mesh file path, \"auto\" or a (vertices #CV by 3, faces #CF by 3) pair, \
         got {}",
        cage.get_type().name()?
    )))
}

/// Fits a cage to every frame of an animation: what `cager fit` does, in memory.
///
/// Inputs:
///   frames   F by #V by 3 float64 array, or a path (folder of meshes, .md2, .pc2/.mdd with
///            mesh=, .glb/.gltf), or a list of mesh files
///   cage     the rest cage: a mesh file path, a (#CV by 3 vertices, #CF by 3 faces) pair, or
///            "auto" (generated around the rest frame: cage_vertices, cage_offset,
///            cage_full_offset)
///   faces    #F by 3 integer triangles of an array `frames` (stored in the result; optional)
///   progress callable(done, total) called as frames are fitted (optional)
///   options  the options of `cager fit`, same names and defaults (see default_options()):
///            tau, laplacian, temporal, rows, maxvol_delta, rotation_iterations, prior_weight,
///            hard_split, rest, strict, block; mesh, fps, animation (reading the frames)
/// Outputs:
///   a Fit (.cages F by #CV by 3, .summary, .reconstruct(k), .save(path))
#[pyfunction]
#[pyo3(signature = (frames, cage, faces=None, progress=None, **options))]
fn fit(
    py: Python<'_>,
    frames: &Bound<'_, PyAny>,
    cage: &Bound<'_, PyAny>,
    faces: Option<&Bound<'_, PyAny>>,
    progress: Option<Py<PyAny>>,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<Fit> {
    let opts = options::fit_options(options, true)?;
    let source = frame_source(frames, faces, &opts.frames)?;
    let cage = cage_arg(cage)?;
    let seq = opts.sequence;
    let cage_opts = opts.cage;
    let failure: Arc<Mutex<Option<PyErr>>> = Arc::new(Mutex::new(None));
    let fail = failure.clone();
    let result = interruptible(py, move |cancel| {
        let t0 = Instant::now();
        let (cage, name) = match cage {
            CageArg::Mesh(m, name) => (m, name),
            CageArg::Auto => {
                let rest = source.read_frame(seq.rest)?;
                let motion = motion_frame_indices(source.len())
                    .into_iter()
                    .filter(|&k| k != seq.rest)
                    .map(|k| Ok(source.read_frame(k)?.vertices))
                    .collect::<cager::Result<Vec<_>>>()?;
                let cage = generate_cage_for_animation(&rest, &motion, &cage_opts)
                    .map_err(|e| {
                        cager::Error::Invalid(format!("cage=\"auto\": cage generation failed: {e}"))
                    })?
                    .0;
                (cage, "auto".to_string())
            }
        };
        let mut cages = Vec::with_capacity(source.len());
        let report_progress = |done: usize, total: usize| {
            if let Some(cb) = &progress {
                Python::attach(|py| {
                    if let Err(e) = cb.call1(py, (done, total)) {
                        fail.lock().unwrap().get_or_insert(e);
                    }
                });
            }
        };
        let (fitted, mut report) =
            fit_sequence(&source, cage, &name, &seq, &report_progress, &mut |_, c| {
                if cancel.load(Ordering::Relaxed) || fail.lock().unwrap().is_some() {
                    return Err(cancelled());
                }
                cages.push(c.to_vec());
                Ok(())
            })?;
        report.times.total = t0.elapsed().as_secs_f64();
        let header = cager_header(&fitted, &source, &seq)?;
        let summary = serde_json::to_value(&report)
            .map_err(|e| cager::Error::Invalid(format!("cannot encode the report: {e}")))?;
        let phi = OnceLock::new();
        let Fitted {
            phi: shared,
            solver,
            ..
        } = fitted;
        // The compact solver shares Φ: once it is gone, Φ moves out without a copy. A Φ held
        // factored (a large fit) is recomputed from the header when first asked for.
        drop(solver);
        if let HeldPhi::Dense(shared) = shared {
            let _ = phi.set(Arc::unwrap_or_clone(shared));
        }
        Ok(Fit {
            header,
            cages,
            summary,
            phi,
        })
    });
    if let Some(e) = failure.lock().unwrap().take() {
        return Err(e);
    }
    result
}

/// Reads a `.cager` file as a Fit, or decodes a `.cgz` file into (frames F by #V by 3 float64,
/// faces #F by 3 int64). The kind is told by the file's first bytes.
#[pyfunction]
fn read<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyAny>> {
    let data = std::fs::read(&path).map_err(|e| lib_err(cager::Error::io(&path, e)))?;
    if data.starts_with(&CGZ_MAGIC) {
        let p = path.clone();
        let dec = interruptible(py, move |_| Decoder::from_bytes(&data, &p))?;
        return decoded(py, dec).map(|t| t.into_any());
    }
    let p = path.clone();
    let file = interruptible(py, move |_| CagerFile::from_bytes(&data, &p))?;
    Ok(Bound::new(py, Fit::from_file(file))?.into_any())
}

/// Every frame of a decoder, as (frames, faces).
fn decoded<'py>(py: Python<'py>, dec: Decoder) -> PyResult<Bound<'py, PyTuple>> {
    let n = dec.vertex_count();
    let faces = dec.faces().to_vec();
    let frames = interruptible(py, move |cancel| {
        let mut out = Vec::with_capacity(dec.frame_count());
        for b in 0..dec.block_count() {
            if cancel.load(Ordering::Relaxed) {
                return Err(cancelled());
            }
            out.extend(dec.decode_block(b)?);
        }
        Ok(out)
    })?;
    let f = to_array3(py, &frames, n)?;
    let faces = arrays::faces_to_array(py, &faces)?;
    PyTuple::new(py, [f.into_any(), faces.into_any()])
}

/// Reads every frame of an animation, as `cager fit --frames` does.
///
/// Inputs:
///   path       a folder of meshes, an .md2, a .pc2/.mdd (with mesh=), a .glb/.gltf, one mesh
///              file, or a list of mesh files
///   mesh       rest mesh of a point cache (its connectivity)
///   fps        glTF: sample at this rate instead of the keyframe times
///   animation  glTF / FBX: index of the animation (default: the first)
///   object     Alembic: the PolyMesh to read, by path or name (default: the first animated)
///   prim       USD: the Mesh prim to read, by path (default: the first animated)
/// Outputs:
///   frames  F by #V by 3 float64
///   faces   #F by 3 int64 (of the first frame)
#[pyfunction]
#[pyo3(signature = (path, mesh=None, fps=None, animation=None, object=None, prim=None))]
#[allow(clippy::too_many_arguments)]
fn read_frames<'py>(
    py: Python<'py>,
    path: &Bound<'py, PyAny>,
    mesh: Option<PathBuf>,
    fps: Option<f64>,
    animation: Option<usize>,
    object: Option<String>,
    prim: Option<String>,
) -> PyResult<Bound<'py, PyTuple>> {
    let options = FrameOptions {
        mesh,
        fps,
        animation,
        object,
        prim,
    };
    let source = match path.extract::<PathBuf>() {
        Ok(p) => open_paths(&[p], &options)?,
        Err(_) => {
            let paths = path.extract::<Vec<PathBuf>>().map_err(|_| {
                PyTypeError::new_err("path: expected a path or a list of mesh file paths")
            })?;
            open_paths(&paths, &options)?
        }
    };
    let (frames, faces) = interruptible(py, move |cancel| read_all(&source, cancel))?;
    let n = frames.first().map_or(0, Vec::len);
    let f = to_array3(py, &frames, n)?;
    let faces = arrays::faces_to_array(py, &faces)?;
    PyTuple::new(py, [f.into_any(), faces.into_any()])
}

/// Every frame's vertices (F by #V by 3) and the triangles of frame 0.
type FramesAndFaces = (Vec<Vec<Point>>, Vec<[usize; 3]>);

/// Frames read in parallel a block at a time (stopping when cancelled); the faces of frame 0.
fn read_all(source: &FrameSource, cancel: &AtomicBool) -> cager::Result<FramesAndFaces> {
    let count = source.len();
    let mut frames = Vec::with_capacity(count);
    let mut faces = Vec::new();
    let block = cager::pipeline::SequenceOptions::default().block;
    for start in (0..count).step_by(block) {
        if cancel.load(Ordering::Relaxed) {
            return Err(cancelled());
        }
        let meshes =
            cager::par_map_in_order(start..(start + block).min(count), |k| source.read_frame(k))?;
        for (i, m) in meshes.into_iter().enumerate() {
            let k = start + i;
            if let Some(first) = frames.first().map(Vec::len) {
                if m.vertices.len() != first {
                    return Err(cager::Error::Invalid(format!(
                        "frame {k} ({}) has {} vertices, frame 0 has {first}",
                        source.frame_name(k),
                        m.vertices.len()
                    )));
                }
            } else {
                faces = m.faces;
            }
            frames.push(m.vertices);
        }
    }
    Ok((frames, faces))
}

/// Generates a closed cage around a mesh, as `cager cage` does.
///
/// Inputs:
///   v        #V by 3 float64 vertices, f #F by 3 integer triangles
///   vertices cage vertices to aim for (None: the library's default)
///   offset   cage offset, fraction of the bounding-box diagonal (None: the default)
///   frames   K by #V by 3 float64 frames of the motion the cage is for (optional; a dozen
///            evenly spaced ones are enough)
///   full_offset  keep the full offset everywhere (no separated parts)
///   max_genus    largest genus accepted (None: the default, 0)
///   coords       'mvc' or 'harmonic': the coordinates the candidates are judged with
///   coords_resolution  harmonic grid cells (None: the default)
/// Outputs:
///   (cage_v #CV by 3 float64, cage_f #CF by 3 int64, quality dict)
#[pyfunction]
#[pyo3(signature = (v, f, vertices=None, offset=None, frames=None, full_offset=false, max_genus=None, coords="mvc", coords_resolution=None))]
#[allow(clippy::too_many_arguments)]
fn generate_cage<'py>(
    py: Python<'py>,
    v: &Bound<'py, PyAny>,
    f: &Bound<'py, PyAny>,
    vertices: Option<usize>,
    offset: Option<f64>,
    frames: Option<&Bound<'py, PyAny>>,
    full_offset: bool,
    max_genus: Option<usize>,
    coords: &str,
    coords_resolution: Option<usize>,
) -> PyResult<Bound<'py, PyTuple>> {
    let coords = cager::coords::Coordinates::from_option(coords, coords_resolution)
        .map_err(|e| PyValueError::new_err(format!("coords: {e}")))?;
    let mesh = TriMesh::new(points_arg(v, "v", "#V")?.to_vec(), faces_arg(f, "f")?);
    let motion: Vec<Vec<Point>> = match frames {
        Some(x) => frames_arg(x, "frames")?
            .frames()
            .iter()
            .map(|p| p.to_vec())
            .collect(),
        None => Vec::new(),
    };
    let opts = options::cage_options(vertices, offset, full_offset, max_genus, coords);
    let (cage, quality) = interruptible(py, move |_| {
        generate_cage_for_animation(&mesh, &motion, &opts)
    })?;
    let cv = arrays::points_to_array(py, &cage.vertices)?;
    let cf = arrays::faces_to_array(py, &cage.faces)?;
    let q = to_py_json(py, &to_json(&quality)?)?;
    PyTuple::new(py, [cv.into_any(), cf.into_any(), q])
}

/// Compresses a fit to a `.cgz` file with an optional error bound, as `cager compress` does.
///
/// Inputs:
///   fit      a Fit, or the path of a .cager file
///   output   the .cgz file to write (atomically)
///   frames   the reference frames the bound is measured against: F by #V by 3 float64, or a
///            path; None: the frames the fit names when still there, else its reconstruction
///   options  max_error (% of the diagonal), max_error_kind ("rms"/"max"), bits, residual_bits,
///            residual_frame ("local"/"world"), max_rank, rest_bits, level (see
///            default_compress_options())
/// Outputs:
///   the report (a dict, as `cager compress --json` prints it)
#[pyfunction]
#[pyo3(signature = (fit, output, frames=None, **options))]
fn compress<'py>(
    py: Python<'py>,
    fit: &Bound<'py, PyAny>,
    output: PathBuf,
    frames: Option<&Bound<'py, PyAny>>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let mut opts = options::compress_options(options)?;
    opts.validate().map_err(lib_err)?;
    let file = match fit.cast::<Fit>() {
        Ok(f) => f.get().to_file(),
        Err(_) => {
            let path = fit.extract::<PathBuf>().map_err(|_| {
                PyTypeError::new_err("fit: expected a Fit or the path of a .cager file")
            })?;
            CagerFile::read(&path).map_err(lib_err)?
        }
    };
    let header = file.header.clone();
    // Φ as the fit made it: the file's own coordinates.
    opts.coords = header.coords().map_err(lib_err)?;
    let cages: Vec<Vec<Point>> = (0..file.frame_count()).map(|k| file.cage_f64(k)).collect();
    let n = header.rest_mesh.vertices.len();
    enum Reference {
        Given(Vec<Vec<Point>>),
        Source(FrameSource),
        Reconstruction,
    }
    let reference = match frames {
        Some(x) => match x.extract::<PathBuf>() {
            Ok(p) => Reference::Source(open_paths(&[p], &FrameOptions::default())?),
            Err(_) => Reference::Given(
                frames_arg(x, "frames")?
                    .frames()
                    .iter()
                    .map(|p| p.to_vec())
                    .collect(),
            ),
        },
        None => match header
            .source
            .as_ref()
            .map(|s| FrameSource::open(Path::new(s)))
        {
            Some(Ok(source)) => Reference::Source(source),
            _ => Reference::Reconstruction,
        },
    };
    let report = interruptible(py, move |cancel| {
        let frames = match reference {
            Reference::Given(f) => f,
            Reference::Source(s) => read_all(&s, cancel)?.0,
            Reference::Reconstruction => {
                let phi = header.rest_coordinates()?;
                cages
                    .chunks(16)
                    .flat_map(|c| reconstruct_block(&phi, c))
                    .collect()
            }
        };
        if frames.len() != cages.len() || frames.iter().any(|f| f.len() != n) {
            return Err(cager::Error::Invalid(format!(
                "frames: expected {} frames of {n} vertices (the fit's), got {} frames",
                cages.len(),
                frames.len()
            )));
        }
        let input = CodecInput {
            rest_mesh: &header.rest_mesh,
            rest_cage: &header.rest_cage,
            cages: &cages,
            frames: &frames,
            frame_names: &header.frame_names,
        };
        let (bytes, report) = compress_bytes(&input, &opts, &|_, _, _| {})?;
        if cancel.load(Ordering::Relaxed) {
            return Err(cancelled());
        }
        atomic_write_bytes(&output, &bytes)?;
        Ok(report)
    })?;
    to_py_json(py, &to_json(&report)?)
}

/// Decodes a `.cgz` file, as `cager decompress` does.
///
/// Inputs:
///   path    the .cgz file
///   output  optional: a folder (format "obj": one OBJ per frame) or a .pc2 file (format "pc2")
///           to write as well
///   format  "obj" or "pc2" (with output)
/// Outputs:
///   (frames F by #V by 3 float64, faces #F by 3 int64)
#[pyfunction]
#[pyo3(signature = (path, output=None, format="obj"))]
fn decompress<'py>(
    py: Python<'py>,
    path: PathBuf,
    output: Option<PathBuf>,
    format: &str,
) -> PyResult<Bound<'py, PyTuple>> {
    if format != "obj" && format != "pc2" {
        return Err(PyValueError::new_err(format!(
            "format: unknown format '{format}': expected obj or pc2"
        )));
    }
    let pc2 = format == "pc2";
    let dec = interruptible(py, move |_| {
        let dec = Decoder::open(&path)?;
        if let Some(out) = &output {
            if pc2 {
                write_pc2(&dec, out, &|_, _| {})?;
            } else {
                write_obj_frames(&dec, out, &|_, _| {})?;
            }
        }
        Ok(dec)
    })?;
    decoded(py, dec)
}

/// The options of `cager fit` with their defaults (the library's), as a dict.
#[pyfunction]
fn default_options<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
    options::defaults(py)
}

/// The options of `compress` with their defaults (the library's), as a dict.
#[pyfunction]
fn default_compress_options<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
    options::compress_defaults(py)
}

#[pymodule]
fn _cager(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("CagerError", m.py().get_type::<CagerError>())?;
    m.add_class::<CageFit>()?;
    m.add_class::<Fit>()?;
    m.add_function(wrap_pyfunction!(harmonic_coordinates, m)?)?;
    m.add_function(wrap_pyfunction!(mean_value_coordinates, m)?)?;
    m.add_function(wrap_pyfunction!(select_handles, m)?)?;
    m.add_function(wrap_pyfunction!(fit, m)?)?;
    m.add_function(wrap_pyfunction!(read, m)?)?;
    m.add_function(wrap_pyfunction!(read_frames, m)?)?;
    m.add_function(wrap_pyfunction!(generate_cage, m)?)?;
    m.add_function(wrap_pyfunction!(compress, m)?)?;
    m.add_function(wrap_pyfunction!(decompress, m)?)?;
    m.add_function(wrap_pyfunction!(default_options, m)?)?;
    m.add_function(wrap_pyfunction!(default_compress_options, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
