//! The data the page and the server exchange: f32 little-endian arrays, the edited cage
//! sequence, the edited file.

use std::path::{Path, PathBuf};

use cager::interp::InterpMethod;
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
    decode_points(body, frames, m, "edited cages", "frame")
}

/// `frames` cages of `m` points from f32 bytes; errors name `what` and each cage as `unit` N.
fn decode_points(
    body: &[u8],
    frames: usize,
    m: usize,
    what: &str,
    unit: &str,
) -> Result<Vec<Vec<[f32; 3]>>> {
    let expected = frames
        .checked_mul(m)
        .and_then(|x| x.checked_mul(12))
        .ok_or_else(|| Error::Invalid(format!("{frames} frames × {m} cage vertices overflow")))?;
    if m == 0 {
        return Err(Error::Invalid(format!("{what}: the cage has no vertices")));
    }
    if body.len() != expected {
        return Err(Error::Invalid(format!(
            "{what}: {} bytes, expected {expected} ({frames} {unit}s × {m} vertices × 3 f32)",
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
                    "{what}: {unit} {k}, vertex {i} has a non-finite coordinate {point:?}"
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

/// Key frames a blend may have at most (the page offers 2 to 4).
pub const MAX_BLEND_KEYS: usize = 4;
/// Largest |weight| of a blend: 4 is 300 % past a key, far beyond any useful extrapolation,
/// and bounds the shells solve (its continuation stages grow with the weights).
pub const MAX_BLEND_WEIGHT: f64 = 4.0;
/// The bytes before the weights of a `/api/blend` body: method and K, u32 each.
const BLEND_HEAD: usize = 8;

/// A pose asked of `/api/blend`: the method, K weights and the K key cages (the page's, so that
/// edited keys blend as edited).
#[derive(Clone, Debug, PartialEq)]
pub struct BlendRequest {
    pub method: InterpMethod,
    /// K weights, each finite with |w| ≤ [`MAX_BLEND_WEIGHT`] (their sum is checked by the
    /// blend).
    pub weights: Vec<f64>,
    /// The K key cages' bytes as posted (K × m × 3 f32): the cache's key.
    pub cage_bytes: Vec<u8>,
    /// The same, decoded: K cages of m points.
    pub cages: Vec<Vec<[f32; 3]>>,
}

/// The longest `/api/blend` body for cages of `m` vertices.
pub fn blend_body_max(m: usize) -> usize {
    BLEND_HEAD + MAX_BLEND_KEYS * (8 + 12 * m)
}

/// Decodes a `/api/blend` body (all little-endian):
///
/// * u32 method: 0 linear, 1 rigid, 2 shells
/// * u32 K, 2 ≤ K ≤ [`MAX_BLEND_KEYS`]
/// * K f64 weights
/// * K × m × 3 f32 key cages (key-major, then vertex, then x y z)
///
/// Errors (naming the field, the key and the vertex) on a wrong length, an unknown method, a
/// K out of range, a weight that is not finite or too large, a non-finite coordinate.
pub fn decode_blend(body: &[u8], m: usize) -> Result<BlendRequest> {
    let u32_at = |at: usize| {
        body.get(at..at + 4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    };
    let (Some(code), Some(k)) = (u32_at(0), u32_at(4)) else {
        return Err(Error::Invalid(format!(
            "blend: {} bytes, shorter than its {BLEND_HEAD}-byte head (method, key count)",
            body.len()
        )));
    };
    let method = match code {
        0 => InterpMethod::Linear,
        1 => InterpMethod::Rigid,
        2 => InterpMethod::Shells,
        _ => {
            return Err(Error::Invalid(format!(
                "blend: method {code} is unknown: 0 linear, 1 rigid or 2 shells"
            )))
        }
    };
    let k = k as usize;
    if !(2..=MAX_BLEND_KEYS).contains(&k) {
        return Err(Error::Invalid(format!(
            "blend: {k} key frames; 2 to {MAX_BLEND_KEYS} expected"
        )));
    }
    let expected = BLEND_HEAD + k * (8 + 12 * m);
    if body.len() != expected {
        return Err(Error::Invalid(format!(
            "blend: {} bytes, expected {expected} (8 + {k} weights × 8 + {k} keys × {m} \
             vertices × 3 f32)",
            body.len()
        )));
    }
    let weights: Vec<f64> = body[BLEND_HEAD..BLEND_HEAD + 8 * k]
        .chunks_exact(8)
        .map(|b| f64::from_le_bytes(b.try_into().unwrap_or([0; 8])))
        .collect();
    if let Some((i, w)) = weights
        .iter()
        .enumerate()
        .find(|(_, w)| !(w.is_finite() && w.abs() <= MAX_BLEND_WEIGHT))
    {
        return Err(Error::Invalid(format!(
            "blend: weight {i} is {w}; each weight must be finite, within ±{MAX_BLEND_WEIGHT}"
        )));
    }
    let cage_bytes = body[BLEND_HEAD + 8 * k..].to_vec();
    let cages = decode_points(&cage_bytes, k, m, "blend", "key")?;
    Ok(BlendRequest {
        method,
        weights,
        cage_bytes,
        cages,
    })
}
