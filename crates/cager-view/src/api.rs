//! The data the page and the server exchange: f32 little-endian arrays, the edited cage
//! sequence, the edited file.

use std::path::{Path, PathBuf};

use cager::{Error, Result};

/// Little-endian bytes of `values` (4 per value): the layout of every binary API answer.
pub fn encode_f32(values: impl Iterator<Item = f32>) -> Vec<u8> {
    let mut out = Vec::with_capacity(values.size_hint().0 * 4);
    for v in values {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out
}

/// The cage sequence the page posts to `/api/save`.
///
/// * `body`    F × m × 3 f32 little-endian (frame-major, then vertex, then x y z)
/// * `frames`  F
/// * `m`       cage vertices
///
/// Returns F cages of m points. Errors (naming the frame and vertex) on a wrong length or a
/// non-finite coordinate.
pub fn decode_cages(body: &[u8], frames: usize, m: usize) -> Result<Vec<Vec<[f32; 3]>>> {
    let expected = frames
        .checked_mul(m)
        .and_then(|x| x.checked_mul(12))
        .ok_or_else(|| Error::Invalid(format!("{frames} frames × {m} cage vertices overflow")))?;
    if body.len() != expected {
        return Err(Error::Invalid(format!(
            "edited cages: {} bytes, expected {expected} ({frames} frames × {m} vertices × 3 f32)",
            body.len()
        )));
    }
    let mut cages = Vec::with_capacity(frames);
    for (k, frame) in body.chunks_exact(m * 12).enumerate() {
        let mut cage = Vec::with_capacity(m);
        for (i, p) in frame.chunks_exact(12).enumerate() {
            let c =
                |j: usize| f32::from_le_bytes([p[4 * j], p[4 * j + 1], p[4 * j + 2], p[4 * j + 3]]);
            let point = [c(0), c(1), c(2)];
            if !point.iter().all(|v| v.is_finite()) {
                return Err(Error::Invalid(format!(
                    "edited cages: frame {k}, vertex {i} has a non-finite coordinate {point:?}"
                )));
            }
            cage.push(point);
        }
        cages.push(cage);
    }
    Ok(cages)
}

/// Where Save writes by default: `NAME.edited.cager` beside `input` (`crane.cager` →
/// `crane.edited.cager`; a name without `.cager` gets `.edited.cager` appended).
pub fn default_save_path(input: &Path) -> PathBuf {
    let name = input
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "view".into());
    let stem = name.strip_suffix(".cager").unwrap_or(&name);
    input.with_file_name(format!("{stem}.edited.cager"))
}

pub use cager::edit::{edited_file, EditStats};
