//! Quake II MD2 vertex animations: one triangle list, many frames of 8-bit quantised positions.

use std::path::Path;

use crate::{Error, Point, Result};

/// An MD2 animation (libigl-style arrays).
///
/// * `frame_names`  #frames names as stored in the file (e.g. `stand01`)
/// * `frames`       #frames by #V by 3 positions, same vertex order in every frame (the file's)
/// * `faces`        #F by 3 zero-based vertex indices, shared by all frames
#[derive(Clone, Debug, PartialEq)]
pub struct Md2 {
    pub frame_names: Vec<String>,
    pub frames: Vec<Vec<Point>>,
    pub faces: Vec<[usize; 3]>,
}

const HEADER_LEN: usize = 68;

/// Reads an MD2 file (see [`parse_md2`]).
pub fn read_md2(path: &Path) -> Result<Md2> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    parse_md2(&bytes, path)
}

/// Parses the bytes of an MD2 file.
///
/// * `bytes`            the whole file
/// * `name_for_errors`  names the file in error messages
///
/// Every offset and count is checked against `bytes` (malformed input gives an error, never a
/// panic or an unbounded allocation). Triangles that repeat a vertex are dropped; the vertex array
/// is kept whole so that vertex `i` is the same point in every frame. Triangles are reversed
/// (`a c b`) from the file's clockwise order to counter-clockwise seen from outside; positions
/// keep the file's axes (`scale * packed + translate`, Z up).
pub fn parse_md2(bytes: &[u8], name_for_errors: &Path) -> Result<Md2> {
    let path = name_for_errors;
    let err = |m: String| Error::file(path, m);
    let head = bytes.get(..HEADER_LEN).ok_or_else(|| {
        err(format!(
            "too short for an MD2 file: {} bytes, the header alone has {HEADER_LEN}",
            bytes.len()
        ))
    })?;
    if head.get(..4) != Some(&b"IDP2"[..]) {
        return Err(err(format!(
            "not an MD2 file: magic is {:?}, expected \"IDP2\"",
            String::from_utf8_lossy(&head[..4])
        )));
    }
    let mut h = [0i32; 17];
    for (v, c) in h.iter_mut().zip(head.chunks_exact(4)) {
        *v = i32::from_le_bytes([c[0], c[1], c[2], c[3]]);
    }
    if h[1] != 8 {
        return Err(err(format!("unsupported MD2 version {}, expected 8", h[1])));
    }
    let field = |i: usize, what: &str| -> Result<usize> {
        usize::try_from(h[i])
            .map_err(|_| err(format!("negative {what} {} in the MD2 header", h[i])))
    };
    let framesize = field(4, "frame size")?;
    let nv = field(6, "vertex count")?;
    let ntris = field(8, "triangle count")?;
    let nframes = field(10, "frame count")?;
    let nskins = field(5, "skin count")?;
    let nst = field(7, "texture coordinate count")?;
    let nglcmds = field(9, "GL command count")?;
    let ofs_skins = field(11, "skin offset")?;
    let ofs_st = field(12, "texture coordinate offset")?;
    let ofs_tris = field(13, "triangle offset")?;
    let ofs_frames = field(14, "frame offset")?;
    let ofs_glcmds = field(15, "GL command offset")?;
    let ofs_end = field(16, "end offset")?;
    if nv == 0 {
        return Err(err("empty mesh: the MD2 header declares 0 vertices".into()));
    }
    if nframes == 0 {
        return Err(err("the MD2 header declares 0 frames".into()));
    }
    let min_framesize = nv.checked_mul(4).and_then(|n| n.checked_add(40));
    if min_framesize.is_none_or(|m| framesize < m) {
        return Err(err(format!(
            "MD2 frame size {framesize} is too small for {nv} vertices (needs 40 + 4 per vertex)"
        )));
    }
    let region = |ofs: usize, count: usize, size: usize, what: &str| -> Result<&[u8]> {
        count
            .checked_mul(size)
            .and_then(|len| ofs.checked_add(len))
            .and_then(|end| bytes.get(ofs..end))
            .ok_or_else(|| {
                err(format!(
                    "{count} {what} of {size} bytes at offset {ofs} run past the end of the file ({} bytes)",
                    bytes.len()
                ))
            })
    };

    if ofs_end > bytes.len() {
        return Err(err(format!(
            "the MD2 header says the file ends at byte {ofs_end}, but it has {} bytes (truncated?)",
            bytes.len()
        )));
    }
    region(ofs_skins, nskins, 64, "skin names")?;
    region(ofs_st, nst, 4, "texture coordinates")?;
    region(ofs_glcmds, nglcmds, 4, "GL commands")?;
    let tri_bytes = region(ofs_tris, ntris, 12, "triangles")?;
    let mut faces = Vec::with_capacity(ntris);
    for (t, c) in tri_bytes.chunks_exact(12).enumerate() {
        let idx = [
            u16::from_le_bytes([c[0], c[1]]) as usize,
            u16::from_le_bytes([c[2], c[3]]) as usize,
            u16::from_le_bytes([c[4], c[5]]) as usize,
        ];
        if let Some(&i) = idx.iter().find(|&&i| i >= nv) {
            return Err(err(format!(
                "triangle {t} refers to vertex {i}, but the file has {nv} vertices"
            )));
        }
        if idx[0] == idx[1] || idx[1] == idx[2] || idx[0] == idx[2] {
            continue;
        }
        // MD2 triangles are clockwise seen from outside (Quake's front faces); TriMesh faces are
        // counter-clockwise.
        faces.push([idx[0], idx[2], idx[1]]);
    }

    let frame_bytes = region(ofs_frames, nframes, framesize, "frames")?;
    let mut frame_names = Vec::with_capacity(nframes);
    let mut frames = Vec::with_capacity(nframes);
    for (k, fr) in frame_bytes.chunks_exact(framesize).enumerate() {
        let f32_at = |i: usize| f32::from_le_bytes([fr[i], fr[i + 1], fr[i + 2], fr[i + 3]]);
        let scale = [f32_at(0), f32_at(4), f32_at(8)].map(f64::from);
        let translate = [f32_at(12), f32_at(16), f32_at(20)].map(f64::from);
        if !scale.iter().chain(&translate).all(|x| x.is_finite()) {
            return Err(err(format!(
                "frame {k} has a non-finite scale {scale:?} or translation {translate:?}"
            )));
        }
        let name = &fr[24..40];
        let end = name.iter().position(|&b| b == 0).unwrap_or(name.len());
        frame_names.push(String::from_utf8_lossy(&name[..end]).trim().to_string());
        let verts: Vec<Point> = fr[40..40 + 4 * nv]
            .chunks_exact(4)
            .map(|v| {
                [
                    scale[0] * f64::from(v[0]) + translate[0],
                    scale[1] * f64::from(v[1]) + translate[1],
                    scale[2] * f64::from(v[2]) + translate[2],
                ]
            })
            .collect();
        frames.push(verts);
    }
    Ok(Md2 {
        frame_names,
        frames,
        faces,
    })
}
