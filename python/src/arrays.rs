//! NumPy arguments in (checked shapes and dtypes, float64 C-contiguous arrays borrowed without a
//! copy) and NumPy results out.

use faer::Mat;
use numpy::{
    PyArray1, PyArray2, PyArray3, PyArrayDescrMethods, PyArrayDyn, PyArrayMethods,
    PyReadonlyArrayDyn, PyUntypedArray, PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use cager::Point;

/// `obj` as a NumPy array of numbers (bool, integer or float), or a TypeError naming `name`.
fn numeric<'py>(
    obj: &Bound<'py, PyAny>,
    name: &str,
    expect: &str,
) -> PyResult<Bound<'py, PyUntypedArray>> {
    let py = obj.py();
    let arr = py
        .import("numpy")?
        .call_method1("asarray", (obj,))
        .map_err(|e| PyTypeError::new_err(format!("{name}: expected {expect}, got {e}")))?;
    let arr = arr.cast_into::<PyUntypedArray>()?;
    let dtype = arr.dtype();
    if !matches!(dtype.kind(), b'f' | b'i' | b'u') {
        return Err(PyTypeError::new_err(format!(
            "{name}: expected {expect}, got an array of dtype {}",
            dtype.str()?
        )));
    }
    Ok(arr)
}

/// Checks the shape against `want` (None: any size on that axis).
fn check_shape(
    arr: &Bound<'_, PyUntypedArray>,
    name: &str,
    expect: &str,
    want: &[Option<usize>],
) -> PyResult<()> {
    let shape = arr.shape();
    let ok = shape.len() == want.len()
        && shape
            .iter()
            .zip(want)
            .all(|(s, w)| w.is_none_or(|w| *s == w));
    if ok {
        Ok(())
    } else {
        let dims: Vec<String> = shape.iter().map(usize::to_string).collect();
        let tuple = match dims.as_slice() {
            [one] => format!("({one},)"),
            _ => format!("({})", dims.join(", ")),
        };
        Err(PyValueError::new_err(format!(
            "{name}: expected {expect}, got shape {tuple}"
        )))
    }
}

/// A float64 C-contiguous view (the input itself when it already is one).
fn float64<'py>(arr: &Bound<'py, PyUntypedArray>) -> PyResult<PyReadonlyArrayDyn<'py, f64>> {
    let py = arr.py();
    let np = py.import("numpy")?;
    let c = np.call_method1("ascontiguousarray", (arr, np.getattr("float64")?))?;
    Ok(c.cast_into::<PyArrayDyn<f64>>()?.readonly())
}

/// An (n, 3) float64 array viewed as n points.
pub struct Points<'py> {
    arr: PyReadonlyArrayDyn<'py, f64>,
}

impl Points<'_> {
    /// The points, borrowed from the array.
    pub fn points(&self) -> &[Point] {
        self.arr
            .as_slice()
            .ok()
            .and_then(|s| bytemuck::try_cast_slice(s).ok())
            .unwrap_or_default()
    }

    pub fn to_vec(&self) -> Vec<Point> {
        self.points().to_vec()
    }
}

/// An `n` by 3 array of coordinates (`sym` names n in messages, e.g. "#CV").
pub fn points_arg<'py>(obj: &Bound<'py, PyAny>, name: &str, sym: &str) -> PyResult<Points<'py>> {
    let expect = format!("a {sym} by 3 float64 array");
    let arr = numeric(obj, name, &expect)?;
    check_shape(&arr, name, &expect, &[None, Some(3)])?;
    Ok(Points {
        arr: float64(&arr)?,
    })
}

/// An F by n by 3 array: F frames of the same n points.
pub struct Frames<'py> {
    arr: PyReadonlyArrayDyn<'py, f64>,
    count: usize,
    n: usize,
}

impl Frames<'_> {
    /// Points per frame n.
    pub fn vertices(&self) -> usize {
        self.n
    }

    /// The F frames, borrowed from the array.
    pub fn frames(&self) -> Vec<&[Point]> {
        let all: &[Point] = self
            .arr
            .as_slice()
            .ok()
            .and_then(|s| bytemuck::try_cast_slice(s).ok())
            .unwrap_or_default();
        if self.n == 0 {
            return vec![&[]; self.count];
        }
        all.chunks_exact(self.n).collect()
    }
}

pub fn frames_arg<'py>(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Frames<'py>> {
    let expect = "an F by #V by 3 float64 array";
    let arr = numeric(obj, name, expect)?;
    check_shape(&arr, name, expect, &[None, None, Some(3)])?;
    let (count, n) = (arr.shape()[0], arr.shape()[1]);
    Ok(Frames {
        arr: float64(&arr)?,
        count,
        n,
    })
}

/// An n by m float64 matrix (copied into faer's column-major layout).
pub fn matrix_arg(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Mat<f64>> {
    let expect = "a #V by #CV float64 array";
    let arr = numeric(obj, name, expect)?;
    check_shape(&arr, name, expect, &[None, None])?;
    let (n, m) = (arr.shape()[0], arr.shape()[1]);
    let a = float64(&arr)?;
    let s = a
        .as_slice()
        .map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?;
    Ok(Mat::from_fn(n, m, |i, j| s[i * m + j]))
}

/// A #F by 3 array of non-negative integer vertex indices.
pub fn faces_arg(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<[usize; 3]>> {
    let expect = "a #F by 3 integer array of vertex indices";
    let arr = numeric(obj, name, expect)?;
    if arr.dtype().kind() == b'f' {
        return Err(PyTypeError::new_err(format!(
            "{name}: expected {expect}, got an array of dtype {}",
            arr.dtype().str()?
        )));
    }
    check_shape(&arr, name, expect, &[None, Some(3)])?;
    let py = obj.py();
    let np = py.import("numpy")?;
    let c = np.call_method1("ascontiguousarray", (&arr, np.getattr("int64")?))?;
    let c = c.cast_into::<PyArrayDyn<i64>>()?.readonly();
    let s = c
        .as_slice()
        .map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?;
    s.chunks_exact(3)
        .enumerate()
        .map(|(i, f)| {
            let idx = |x: i64| {
                usize::try_from(x).map_err(|_| {
                    PyValueError::new_err(format!(
                        "{name}: face {i} has the negative vertex index {x}"
                    ))
                })
            };
            Ok([idx(f[0])?, idx(f[1])?, idx(f[2])?])
        })
        .collect()
}

/// An n by m matrix as a C-order (n, m) float64 array.
pub fn to_array2<'py>(py: Python<'py>, a: &Mat<f64>) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (n, m) = (a.nrows(), a.ncols());
    let mut data = Vec::with_capacity(n * m);
    for i in 0..n {
        data.extend((0..m).map(|j| a[(i, j)]));
    }
    PyArray1::from_vec(py, data).reshape([n, m])
}

/// n rows of k values (row-major `data`) as an (n, k) array.
pub fn rows_to_array<'py, T: numpy::Element>(
    py: Python<'py>,
    data: Vec<T>,
    n: usize,
    k: usize,
) -> PyResult<Bound<'py, PyArray2<T>>> {
    PyArray1::from_vec(py, data).reshape([n, k])
}

/// n points as an (n, 3) float64 array.
pub fn points_to_array<'py>(py: Python<'py>, p: &[Point]) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: &[f64] = bytemuck::cast_slice(p);
    PyArray1::from_slice(py, flat).reshape([p.len(), 3])
}

/// F sets of m points as an (F, m, 3) float64 array.
pub fn to_array3<'py>(
    py: Python<'py>,
    sets: &[Vec<Point>],
    m: usize,
) -> PyResult<Bound<'py, PyArray3<f64>>> {
    let mut data = Vec::with_capacity(sets.len() * m * 3);
    for s in sets {
        if s.len() != m {
            return Err(PyValueError::new_err(format!(
                "expected {m} points per frame, got {}",
                s.len()
            )));
        }
        data.extend_from_slice(bytemuck::cast_slice::<Point, f64>(s));
    }
    PyArray1::from_vec(py, data).reshape([sets.len(), m, 3])
}

/// Triangles as an (F, 3) int64 array.
pub fn faces_to_array<'py>(
    py: Python<'py>,
    f: &[[usize; 3]],
) -> PyResult<Bound<'py, PyArray2<i64>>> {
    let data: Vec<i64> = f.iter().flatten().map(|&i| i as i64).collect();
    PyArray1::from_vec(py, data).reshape([f.len(), 3])
}

/// Indices as a 1-D int64 array.
pub fn to_index_array<'py>(py: Python<'py>, rows: &[usize]) -> Bound<'py, PyArray1<i64>> {
    PyArray1::from_vec(py, rows.iter().map(|&i| i as i64).collect())
}
