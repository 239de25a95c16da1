//! glTF buffer views compressed with `EXT_meshopt_compression` (what gltfpack `-c` writes),
//! decoded with meshoptimizer's own decoders (the extension's reference implementation).

use std::collections::HashMap;
use std::path::Path;

use serde_json::Value;

use crate::{Error, Result};

/// Name of the extension in the glTF JSON.
pub(crate) const EXT: &str = "EXT_meshopt_compression";

/// Largest ratio of decoded to compressed bytes accepted (meshoptimizer's vertex codec packs a
/// constant stream into about 1/64 of its size; the cap keeps a tiny file from asking for GiBs).
const MAX_RATIO: usize = 1024;

/// Indices of the buffers that only stand in for compressed data (`"fallback": true`): they
/// have no bytes to load.
pub(crate) fn fallback_buffers(json: &Value) -> Vec<usize> {
    let buffers = json.get("buffers").and_then(Value::as_array);
    buffers.map_or_else(Vec::new, |b| {
        b.iter()
            .enumerate()
            .filter(|(_, b)| {
                b.pointer(&format!("/extensions/{EXT}/fallback"))
                    .and_then(Value::as_bool)
                    .unwrap_or(false)
            })
            .map(|(i, _)| i)
            .collect()
    })
}

/// The decoded bytes of every buffer view that carries the extension, by view index.
///
/// * `json`     the glTF JSON
/// * `buffers`  the loaded buffers (fallback buffers empty)
///
/// Errors name the view: a field missing or out of range, compressed bytes outside their
/// buffer, a stride or count the mode does not allow, a decoder failure.
pub(crate) fn decode_views(
    json: &Value,
    buffers: &[&[u8]],
    path: &Path,
) -> Result<HashMap<usize, Vec<u8>>> {
    let mut out = HashMap::new();
    let Some(views) = json.get("bufferViews").and_then(Value::as_array) else {
        return Ok(out);
    };
    for (i, view) in views.iter().enumerate() {
        let Some(ext) = view.pointer(&format!("/extensions/{EXT}")) else {
            continue;
        };
        let err = |m: String| Error::file(path, format!("buffer view {i} ({EXT}): {m}"));
        let field = |name: &str, default: Option<usize>| -> Result<usize> {
            match ext.get(name) {
                Some(v) => v
                    .as_u64()
                    .and_then(|x| usize::try_from(x).ok())
                    .ok_or_else(|| err(format!("{name} is {v}, expected a non-negative integer"))),
                None => default.ok_or_else(|| err(format!("{name} is missing"))),
            }
        };
        let buffer = field("buffer", None)?;
        let offset = field("byteOffset", Some(0))?;
        let length = field("byteLength", None)?;
        let stride = field("byteStride", None)?;
        let count = field("count", None)?;
        let mode = ext.get("mode").and_then(Value::as_str).unwrap_or_default();
        let filter = ext.get("filter").and_then(Value::as_str).unwrap_or("NONE");
        let data = buffers
            .get(buffer)
            .and_then(|b| b.get(offset..offset.checked_add(length)?))
            .ok_or_else(|| {
                err(format!(
                    "bytes {offset}..+{length} of buffer {buffer} are not there ({} bytes)",
                    buffers.get(buffer).map_or(0, |b| b.len())
                ))
            })?;
        let size = count
            .checked_mul(stride)
            .filter(|&s| s <= length.saturating_mul(MAX_RATIO).saturating_add(1 << 16))
            .ok_or_else(|| {
                err(format!(
                    "{count} elements of {stride} bytes from {length} compressed bytes: more than {MAX_RATIO} times its size"
                ))
            })?;
        let decoded = decode(data, count, stride, mode, filter).map_err(err)?;
        debug_assert_eq!(decoded.len(), size);
        out.insert(i, decoded);
    }
    Ok(out)
}

/// One compressed stream: `count` elements of `stride` bytes, `mode` ATTRIBUTES / TRIANGLES /
/// INDICES, `filter` NONE / OCTAHEDRAL / QUATERNION / EXPONENTIAL / COLOR (attributes only).
fn decode(
    data: &[u8],
    count: usize,
    stride: usize,
    mode: &str,
    filter: &str,
) -> std::result::Result<Vec<u8>, String> {
    use meshopt::ffi;
    let mut out = vec![0u8; count * stride];
    let dst = out.as_mut_ptr().cast::<std::ffi::c_void>();
    let code = match mode {
        "ATTRIBUTES" => {
            if stride == 0 || !stride.is_multiple_of(4) || stride > 256 {
                return Err(format!(
                    "byteStride {stride}: ATTRIBUTES need a multiple of 4 up to 256"
                ));
            }
            // SAFETY: `out` holds exactly count × stride bytes, the decoder writes no more;
            // it reads at most `data.len()` bytes of `data`.
            unsafe {
                ffi::meshopt_decodeVertexBuffer(dst, count, stride, data.as_ptr(), data.len())
            }
        }
        "TRIANGLES" | "INDICES" => {
            if stride != 2 && stride != 4 {
                return Err(format!("byteStride {stride}: indices are 2 or 4 bytes"));
            }
            if mode == "TRIANGLES" && !count.is_multiple_of(3) {
                return Err(format!("{count} TRIANGLES indices is not a multiple of 3"));
            }
            // SAFETY: as above, `count` indices of `stride` bytes fit in `out`.
            unsafe {
                if mode == "TRIANGLES" {
                    ffi::meshopt_decodeIndexBuffer(dst, count, stride, data.as_ptr(), data.len())
                } else {
                    ffi::meshopt_decodeIndexSequence(dst, count, stride, data.as_ptr(), data.len())
                }
            }
        }
        other => {
            return Err(format!(
                "mode {other:?}: expected ATTRIBUTES, TRIANGLES or INDICES"
            ))
        }
    };
    if code != 0 {
        return Err(format!(
            "the {mode} stream does not decode (meshoptimizer error {code}): corrupt or truncated"
        ));
    }
    if filter != "NONE" && mode != "ATTRIBUTES" {
        return Err(format!(
            "filter {filter} on {mode}: filters apply to ATTRIBUTES only"
        ));
    }
    let ok = match filter {
        "NONE" => true,
        "OCTAHEDRAL" | "COLOR" => stride == 4 || stride == 8,
        "QUATERNION" => stride == 8,
        "EXPONENTIAL" => stride.is_multiple_of(4),
        other => return Err(format!("unknown filter {other:?}")),
    };
    if !ok {
        return Err(format!(
            "byteStride {stride} is not allowed with filter {filter}"
        ));
    }
    // SAFETY: `out` holds count elements of `stride` bytes, the stride the filter was checked for.
    unsafe {
        match filter {
            "OCTAHEDRAL" => ffi::meshopt_decodeFilterOct(dst, count, stride),
            "QUATERNION" => ffi::meshopt_decodeFilterQuat(dst, count, stride),
            "EXPONENTIAL" => ffi::meshopt_decodeFilterExp(dst, count, stride),
            "COLOR" => ffi::meshopt_decodeFilterColor(dst, count, stride),
            _ => {}
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_round_trip_and_garbage_is_refused() {
        let v: Vec<[u16; 4]> = (0..300u16).map(|i| [i, i * 3, 7, i / 5]).collect();
        let enc = meshopt::encoding::encode_vertex_buffer(&v).unwrap();
        let dec = decode(&enc, v.len(), 8, "ATTRIBUTES", "NONE").unwrap();
        let back: Vec<u16> = dec
            .chunks_exact(2)
            .map(|c| u16::from_le_bytes([c[0], c[1]]))
            .collect();
        assert_eq!(back, v.iter().flatten().copied().collect::<Vec<_>>());
        let idx: Vec<u32> = (0..99).map(|i| (i * 7) % 50).collect();
        let enc = meshopt::encoding::encode_index_buffer(&idx, 50).unwrap();
        let dec = decode(&enc, idx.len(), 4, "TRIANGLES", "NONE").unwrap();
        let back: Vec<u32> = dec
            .chunks_exact(4)
            .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect();
        // The codec may rotate a triangle's corners (winding kept).
        let rotated = |t: &[u32]| {
            let r = (0..3).min_by_key(|&i| t[i]).unwrap_or(0);
            [t[r], t[(r + 1) % 3], t[(r + 2) % 3]]
        };
        let a: Vec<[u32; 3]> = back.chunks_exact(3).map(rotated).collect();
        let b: Vec<[u32; 3]> = idx.chunks_exact(3).map(rotated).collect();
        assert_eq!(a, b);
        assert!(decode(&[0xa0, 1, 2, 3], 300, 8, "ATTRIBUTES", "NONE").is_err());
        assert!(decode(&enc, idx.len(), 3, "TRIANGLES", "NONE").is_err());
        assert!(decode(&enc, idx.len(), 4, "LINES", "NONE").is_err());
    }
}
