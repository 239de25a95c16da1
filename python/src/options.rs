//! Keyword options → the library's option structs. Defaults are the library's own
//! (`Default` impls, the ones `cager fit` and `cager compress` use); only the names live here.

use cager::cage::CageOptions;
use cager::codec::{parse_percent, CompressOptions};
use cager::coords::Coordinates;
use cager::io::FrameOptions;
use cager::pipeline::SequenceOptions;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// Options of the solver (`CageFit`), named as `cager fit`'s flags.
pub const SOLVER_KEYS: &[&str] = &[
    "tau",
    "laplacian",
    "temporal",
    "rows",
    "maxvol_delta",
    "rotation_iterations",
    "prior_weight",
    "hard_split",
];

/// The options of `fit` beyond the solver's: the sequence's, reading the frames, `cage="auto"`.
pub const SEQUENCE_KEYS: &[&str] = &[
    "rest",
    "strict",
    "block",
    "mesh",
    "fps",
    "animation",
    "cage_vertices",
    "cage_offset",
    "cage_full_offset",
    "coords",
    "coords_resolution",
];

/// The parsed options of `fit`.
pub struct Parsed {
    pub sequence: SequenceOptions,
    pub frames: FrameOptions,
    pub cage: CageOptions,
}

fn get<'py, T: FromPyObjectOwned<'py>>(
    v: &Bound<'py, PyAny>,
    key: &str,
    what: &str,
) -> PyResult<T> {
    v.extract::<T>().map_err(|_| {
        let got = v
            .get_type()
            .name()
            .map(|n| n.to_string())
            .unwrap_or_else(|_| "?".into());
        PyTypeError::new_err(format!("option {key}: expected {what}, got {got}"))
    })
}

fn parse<T: std::str::FromStr<Err = String>>(v: &Bound<'_, PyAny>, key: &str) -> PyResult<T> {
    let s: String = get(v, key, "a string")?;
    s.parse()
        .map_err(|e: String| PyValueError::new_err(format!("option {key}: {e}")))
}

fn unknown(key: &str, allowed: &[&str]) -> PyErr {
    PyTypeError::new_err(format!(
        "unexpected option '{key}': expected one of {}",
        allowed.join(", ")
    ))
}

/// `cage="auto"` options: the library's defaults with the three `cager fit --cage-*` settings
/// and the cage coordinates the candidates are judged with.
pub fn cage_options(
    vertices: Option<usize>,
    offset: Option<f64>,
    full_offset: bool,
    max_genus: Option<usize>,
    coords: Coordinates,
) -> CageOptions {
    let d = CageOptions::default();
    CageOptions {
        vertices: vertices.unwrap_or(d.vertices),
        offset: offset.unwrap_or(d.offset),
        max_genus: max_genus.unwrap_or(d.max_genus),
        // As `cager cage --full-offset`: a clearance of one offset leaves no part separated.
        min_clearance: if full_offset { 1.0 } else { d.min_clearance },
        coords,
        ..d
    }
}

/// Keyword options over the library's defaults: the solver's, and with `sequence` those of a
/// whole fit ([`SEQUENCE_KEYS`]).
pub fn fit_options(kw: Option<&Bound<'_, PyDict>>, sequence: bool) -> PyResult<Parsed> {
    let allowed: Vec<&str> = SOLVER_KEYS
        .iter()
        .chain(if sequence { SEQUENCE_KEYS } else { &[] })
        .copied()
        .collect();
    let mut s = SequenceOptions::default();
    let mut frames = FrameOptions::default();
    let (mut vertices, mut offset, mut full) = (None, None, false);
    let mut hard_split = false;
    let (mut coords, mut resolution) = ("mvc".to_string(), None);
    for (k, v) in kw.into_iter().flat_map(|d| d.iter()) {
        let key: String = k.extract()?;
        if !allowed.contains(&key.as_str()) {
            return Err(unknown(&key, &allowed));
        }
        let f = &mut s.fit;
        match key.as_str() {
            "tau" => f.tau = get(&v, &key, "a float")?,
            "laplacian" => f.laplacian = parse(&v, &key)?,
            "temporal" => f.temporal = get(&v, &key, "a float")?,
            "rows" => f.rows = parse(&v, &key)?,
            "maxvol_delta" => f.maxvol_delta = get(&v, &key, "a float")?,
            "rotation_iterations" => f.rotation_iterations = get(&v, &key, "an int >= 0")?,
            "prior_weight" => f.prior_weight = get(&v, &key, "a float or None")?,
            "hard_split" => hard_split = get(&v, &key, "a bool")?,
            "rest" => s.rest = get(&v, &key, "an int >= 0")?,
            "strict" => s.strict = get(&v, &key, "a bool")?,
            "block" => s.block = get(&v, &key, "an int >= 1")?,
            "mesh" => frames.mesh = get::<Option<PathBuf>>(&v, &key, "a path")?,
            "fps" => frames.fps = get(&v, &key, "a float or None")?,
            "animation" => frames.animation = get(&v, &key, "an int or None")?,
            "cage_vertices" => vertices = Some(get(&v, &key, "an int")?),
            "cage_offset" => offset = Some(get(&v, &key, "a float")?),
            "cage_full_offset" => full = get(&v, &key, "a bool")?,
            "coords" => coords = get(&v, &key, "'mvc' or 'harmonic'")?,
            "coords_resolution" => resolution = get(&v, &key, "an int or None")?,
            _ => return Err(unknown(&key, &allowed)),
        }
    }
    // As `cager fit --hard-split`: the prior alone fixes the regularised directions.
    if hard_split {
        s.fit.prior_weight = None;
    }
    s.coords = Coordinates::from_option(&coords, resolution)
        .map_err(|e| PyValueError::new_err(format!("option coords: {e}")))?;
    Ok(Parsed {
        cage: cage_options(vertices, offset, full, None, s.coords),
        sequence: s,
        frames,
    })
}

/// The defaults of every `fit` option, keyed as `fit` takes them.
pub fn defaults<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
    let s = SequenceOptions::default();
    let c = CageOptions::default();
    let d = PyDict::new(py);
    d.set_item("tau", s.fit.tau)?;
    d.set_item(
        "laplacian",
        serde_json::to_value(s.fit.laplacian)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string)),
    )?;
    d.set_item("temporal", s.fit.temporal)?;
    d.set_item("rows", s.fit.rows.to_string())?;
    d.set_item("maxvol_delta", s.fit.maxvol_delta)?;
    d.set_item("rotation_iterations", s.fit.rotation_iterations)?;
    d.set_item("prior_weight", s.fit.prior_weight)?;
    d.set_item("hard_split", s.fit.prior_weight.is_none())?;
    d.set_item("rest", s.rest)?;
    d.set_item("strict", s.strict)?;
    d.set_item("block", s.block)?;
    d.set_item("mesh", py.None())?;
    d.set_item("fps", py.None())?;
    d.set_item("animation", py.None())?;
    d.set_item("cage_vertices", c.vertices)?;
    d.set_item("cage_offset", c.offset)?;
    d.set_item("cage_full_offset", c.min_clearance >= 1.0)?;
    d.set_item("coords", "mvc")?;
    d.set_item("coords_resolution", py.None())?;
    Ok(d)
}

/// Keyword options of `compress` over the library's defaults.
pub fn compress_options(kw: Option<&Bound<'_, PyDict>>) -> PyResult<CompressOptions> {
    const KEYS: &[&str] = &[
        "max_error",
        "max_error_kind",
        "bits",
        "residual_bits",
        "residual_frame",
        "max_rank",
        "rest_bits",
        "level",
    ];
    let mut o = CompressOptions::default();
    for (k, v) in kw.into_iter().flat_map(|d| d.iter()) {
        let key: String = k.extract()?;
        match key.as_str() {
            "max_error" => {
                o.max_error = if v.is_none() {
                    None
                } else if let Ok(s) = v.extract::<String>() {
                    Some(parse_percent(&s).map_err(|e| PyValueError::new_err(e.to_string()))?)
                } else {
                    Some(get(
                        &v,
                        &key,
                        "a float (% of the diagonal), a string such as '0.2%' or None",
                    )?)
                }
            }
            "max_error_kind" => o.error_kind = parse(&v, &key)?,
            "bits" => o.bits = get(&v, &key, "an int")?,
            "residual_bits" => o.residual_bits = get(&v, &key, "an int")?,
            "residual_frame" => o.residual_frame = parse(&v, &key)?,
            "max_rank" => o.max_rank = get(&v, &key, "an int or None")?,
            "rest_bits" => o.rest_bits = get(&v, &key, "an int")?,
            "level" => o.level = get(&v, &key, "an int")?,
            _ => return Err(unknown(&key, KEYS)),
        }
    }
    Ok(o)
}

/// The defaults of every `compress` option.
pub fn compress_defaults<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
    let o = CompressOptions::default();
    let d = PyDict::new(py);
    d.set_item("max_error", o.max_error)?;
    d.set_item("max_error_kind", o.error_kind.to_string())?;
    d.set_item("bits", o.bits)?;
    d.set_item("residual_bits", o.residual_bits)?;
    d.set_item(
        "residual_frame",
        serde_json::to_value(o.residual_frame)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string)),
    )?;
    d.set_item("max_rank", o.max_rank)?;
    d.set_item("rest_bits", o.rest_bits)?;
    d.set_item("level", o.level)?;
    Ok(d)
}
