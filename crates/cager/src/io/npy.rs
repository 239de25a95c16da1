//! NumPy `.npy` files of 2-D float64 arrays, for inspecting results in Python.

use std::path::Path;

use super::atomic::atomic_write;
use crate::{Error, Result};

const MAGIC: &[u8] = b"\x93NUMPY";

/// Writes a 2-D float64 array as `.npy` (format 1.0, `<f8`, C order), atomically.
///
/// * `rows`, `cols`      shape of the array
/// * `data_row_major`    rows*cols values, row after row
pub fn write_npy(path: &Path, rows: usize, cols: usize, data_row_major: &[f64]) -> Result<()> {
    if rows.checked_mul(cols) != Some(data_row_major.len()) {
        return Err(Error::Invalid(format!(
            "{}: {} values cannot fill a {rows} x {cols} array",
            path.display(),
            data_row_major.len()
        )));
    }
    let mut header =
        format!("{{'descr': '<f8', 'fortran_order': False, 'shape': ({rows}, {cols}), }}");
    // Magic (6) + version (2) + length (2) + header + '\n' is a multiple of 64 (NumPy aligns data).
    let unpadded = MAGIC.len() + 4 + header.len() + 1;
    header.extend(std::iter::repeat_n(' ', (64 - unpadded % 64) % 64));
    header.push('\n');
    let hlen = u16::try_from(header.len())
        .map_err(|_| Error::Invalid(format!("{}: npy header too long", path.display())))?;
    atomic_write(path, |w| {
        w.write_all(MAGIC)?;
        w.write_all(&[1, 0])?;
        w.write_all(&hlen.to_le_bytes())?;
        w.write_all(header.as_bytes())?;
        let mut buf = Vec::with_capacity(8 * 4096);
        for chunk in data_row_major.chunks(4096) {
            buf.clear();
            for x in chunk {
                buf.extend_from_slice(&x.to_le_bytes());
            }
            w.write_all(&buf)?;
        }
        Ok(())
    })
}

/// Reads a 2-D float64 `.npy` array (`<f8`, C order; format 1.0, 2.0 or 3.0).
///
/// Returns (rows, cols, values row after row).
pub fn read_npy(path: &Path) -> Result<(usize, usize, Vec<f64>)> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let err = |m: String| Error::file(path, m);
    if bytes.get(..MAGIC.len()) != Some(MAGIC) {
        return Err(err(
            "not a .npy file: it does not start with \\x93NUMPY".into()
        ));
    }
    let (hlen, start): (usize, usize) = match bytes.get(6..8) {
        Some([1, _]) => match bytes.get(8..10) {
            Some(&[a, b]) => (usize::from(u16::from_le_bytes([a, b])), 10),
            _ => return Err(err("truncated .npy header".into())),
        },
        Some([2 | 3, _]) => match bytes.get(8..12) {
            Some(&[a, b, c, d]) => (u32::from_le_bytes([a, b, c, d]) as usize, 12),
            _ => return Err(err("truncated .npy header".into())),
        },
        Some([v, _]) => return Err(err(format!("unsupported .npy format version {v}"))),
        _ => return Err(err("truncated .npy header".into())),
    };
    let header = start
        .checked_add(hlen)
        .and_then(|end| bytes.get(start..end))
        .ok_or_else(|| err(format!("truncated .npy header: it declares {hlen} bytes")))?;
    let header = String::from_utf8_lossy(header);
    let descr = dict_value(&header, "descr")
        .and_then(quoted)
        .ok_or_else(|| err(format!("the .npy header has no 'descr': {header}")))?;
    if descr != "<f8" {
        return Err(err(format!(
            "unsupported dtype '{descr}': expected '<f8' (little-endian float64)"
        )));
    }
    match dict_value(&header, "fortran_order") {
        Some(v) if v.starts_with("False") => {}
        Some(v) if v.starts_with("True") => {
            return Err(err(
                "Fortran-ordered arrays are not supported: expected C order".into(),
            ))
        }
        _ => {
            return Err(err(format!(
                "the .npy header has no 'fortran_order': {header}"
            )))
        }
    }
    let shape = dict_value(&header, "shape")
        .and_then(|v| v.strip_prefix('('))
        .and_then(|v| v.split(')').next())
        .ok_or_else(|| err(format!("the .npy header has no 'shape': {header}")))?;
    let dims: Vec<&str> = shape
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    let (rows, cols) = match dims.as_slice() {
        [r, c] => match (r.parse::<usize>(), c.parse::<usize>()) {
            (Ok(r), Ok(c)) => (r, c),
            _ => return Err(err(format!("bad .npy shape ({shape})"))),
        },
        _ => {
            return Err(err(format!(
                "expected a 2-D array, the .npy shape is ({shape})"
            )))
        }
    };
    let data = bytes.get(start + hlen..).unwrap_or_default();
    let need = rows.checked_mul(cols).and_then(|n| n.checked_mul(8));
    if need != Some(data.len()) {
        return Err(err(format!(
            "the .npy data has {} bytes, but shape ({rows}, {cols}) of float64 needs {}",
            data.len(),
            need.map_or("more than the address space".to_string(), |n| n.to_string())
        )));
    }
    let values = data
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]]))
        .collect();
    Ok((rows, cols, values))
}

/// The text after `'key':` in a Python dict literal, leading spaces removed.
fn dict_value<'a>(header: &'a str, key: &str) -> Option<&'a str> {
    let i = header
        .find(&format!("'{key}'"))
        .or_else(|| header.find(&format!("\"{key}\"")))?;
    let rest = header.get(i + key.len() + 2..)?.trim_start();
    Some(rest.strip_prefix(':')?.trim_start())
}

/// The content of a leading Python string literal.
fn quoted(v: &str) -> Option<&str> {
    let q = v.chars().next().filter(|&c| c == '\'' || c == '"')?;
    let rest = &v[1..];
    rest.split(q).next()
}
