//! Wavefront OBJ: `v` and `f` lines; everything else (normals, texture coordinates, groups,
//! materials) is ignored.

use std::io::Write;
use std::path::Path;

use super::text::{parse_coord, parse_i64, show, strip_comment, tokens, Lines};
use crate::{Error, Point, Result, TriMesh};

/// Parses OBJ text; `path` only names the file in errors.
pub(super) fn parse_obj(data: &[u8], path: &Path) -> Result<TriMesh> {
    let mut vertices: Vec<Point> = Vec::new();
    let mut faces: Vec<[usize; 3]> = Vec::new();
    let mut poly: Vec<usize> = Vec::with_capacity(8);
    // Faces that refer to vertices defined later in the file: (face, line, largest index).
    let mut forward: Vec<(usize, usize, usize)> = Vec::new();
    let mut nfaces = 0usize;

    for (ln, line) in Lines::new(data) {
        let line = strip_comment(line);
        let mut toks = tokens(line);
        let Some(keyword) = toks.next() else { continue };
        match keyword {
            b"v" => {
                let mut p = [0.0; 3];
                for (c, slot) in p.iter_mut().enumerate() {
                    let tok = toks.next().ok_or_else(|| {
                        Error::parse(
                            path,
                            ln,
                            format!("vertex has {c} coordinates, expected 'v x y z'"),
                        )
                    })?;
                    *slot = parse_coord(tok).map_err(|m| Error::parse(path, ln, m))?;
                }
                vertices.push(p);
            }
            b"f" => {
                poly.clear();
                let nv = vertices.len();
                for tok in toks {
                    let i = vertex_index(tok).ok_or_else(|| {
                        Error::parse(
                            path,
                            ln,
                            format!(
                                "face {nfaces}: bad vertex index {} (expected an integer)",
                                show(tok)
                            ),
                        )
                    })?;
                    let k = if i > 0 {
                        usize::try_from(i - 1).map_err(|_| {
                            Error::parse(
                                path,
                                ln,
                                format!("face {nfaces}: vertex index {i} is too large"),
                            )
                        })?
                    } else if i < 0 {
                        let back = usize::try_from(i.unsigned_abs()).unwrap_or(usize::MAX);
                        if back > nv {
                            return Err(Error::parse(
                                path,
                                ln,
                                format!(
                                    "face {nfaces}: relative vertex index {i} points before the first vertex \
                                     (only {nv} vertices are defined so far)"
                                ),
                            ));
                        }
                        nv - back
                    } else {
                        return Err(Error::parse(
                            path,
                            ln,
                            format!(
                                "face {nfaces}: vertex index 0 is invalid (OBJ indices start at 1)"
                            ),
                        ));
                    };
                    poly.push(k);
                }
                if poly.len() < 3 {
                    return Err(Error::parse(
                        path,
                        ln,
                        format!(
                            "face {nfaces} has {} vertices; at least 3 are needed",
                            poly.len()
                        ),
                    ));
                }
                let max = poly.iter().copied().max().unwrap_or(0);
                if max >= nv {
                    forward.push((nfaces, ln, max));
                }
                let a = poly[0];
                for w in poly[1..].windows(2) {
                    faces.push([a, w[0], w[1]]);
                }
                nfaces += 1;
            }
            _ => {}
        }
    }

    let nv = vertices.len();
    if nv == 0 {
        return Err(Error::file(
            path,
            "empty mesh: no vertices (expected lines 'v x y z')",
        ));
    }
    if let Some(&(f, ln, k)) = forward.iter().find(|&&(_, _, k)| k >= nv) {
        return Err(Error::parse(
            path,
            ln,
            format!(
                "face {f}: vertex index {} is out of range (the file has {nv} vertices)",
                k + 1
            ),
        ));
    }
    Ok(TriMesh { vertices, faces })
}

/// The vertex index of a face corner `i`, `i/j`, `i//k` or `i/j/k` (the part before the first
/// slash), parsed in one pass.
#[inline]
fn vertex_index(tok: &[u8]) -> Option<i64> {
    let (neg, digits) = match tok.split_first()? {
        (b'-', rest) => (true, rest),
        (b'+', rest) => (false, rest),
        _ => (false, tok),
    };
    let mut v: i64 = 0;
    let mut n = 0usize;
    for &d in digits {
        if d == b'/' {
            break;
        }
        if !d.is_ascii_digit() || n >= 18 {
            // Not a plain short integer: let the careful parser decide (overflow, garbage).
            let end = tok.iter().position(|&b| b == b'/').unwrap_or(tok.len());
            return parse_i64(&tok[..end]);
        }
        v = v * 10 + i64::from(d - b'0');
        n += 1;
    }
    if n == 0 {
        return None;
    }
    Some(if neg { -v } else { v })
}

/// Writes a triangle mesh as OBJ text.
///
/// * `w`         destination (wrap it in a `BufWriter`: many small writes)
/// * `vertices`  #V by 3 positions, written as `v x y z` with round-trip precision
/// * `faces`     #F by 3 zero-based indices into `vertices`, written 1-based as `f a b c`
///
/// Errors with `InvalidInput` if a face refers to a vertex beyond `vertices`.
pub fn write_obj<W: Write>(w: W, vertices: &[Point], faces: &[[usize; 3]]) -> std::io::Result<()> {
    ObjFrameWriter::new(vertices.len(), faces, CoordPrecision::F64)?.write(w, vertices)
}

/// How many digits written vertex coordinates keep.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CoordPrecision {
    /// The shortest text that reads back to the same f64: lossless.
    F64,
    /// The shortest text that reads back to the same f32: about half the digits, for positions
    /// that are only f32-accurate anyway (decoded or quantised frames).
    F32,
}

/// Writes many frames of one connectivity as OBJ files: the face lines are formatted once, and
/// coordinates go through `ryu` (shortest round-trip digits, several times faster than `{}`).
#[derive(Clone, Debug)]
pub struct ObjFrameWriter {
    vertex_count: usize,
    precision: CoordPrecision,
    /// The `f a b c` lines of every face, as written.
    face_text: Vec<u8>,
}

impl ObjFrameWriter {
    /// * `vertex_count`  #V of every frame
    /// * `faces`         #F by 3 zero-based indices (< `vertex_count`)
    ///
    /// Errors with `InvalidInput` if a face refers to a vertex beyond `vertex_count`.
    pub fn new(
        vertex_count: usize,
        faces: &[[usize; 3]],
        precision: CoordPrecision,
    ) -> std::io::Result<ObjFrameWriter> {
        let n = vertex_count;
        if let Some((f, t)) = faces
            .iter()
            .enumerate()
            .find(|(_, t)| t.iter().any(|&i| i >= n))
        {
            return Err(std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                format!("face {f} {t:?} refers to a vertex beyond the {n} vertices"),
            ));
        }
        let mut face_text = Vec::with_capacity(faces.len() * 20);
        let mut num = itoa::Buffer::new();
        for t in faces {
            face_text.push(b'f');
            for &i in t {
                face_text.push(b' ');
                face_text.extend_from_slice(num.format(i + 1).as_bytes());
            }
            face_text.push(b'\n');
        }
        Ok(ObjFrameWriter {
            vertex_count,
            precision,
            face_text,
        })
    }

    /// Writes one frame: `vertices` (#V by 3) as `v` lines, then the faces.
    ///
    /// Errors with `InvalidInput` if `vertices` does not have #V rows.
    pub fn write<W: Write>(&self, mut w: W, vertices: &[Point]) -> std::io::Result<()> {
        if vertices.len() != self.vertex_count {
            return Err(std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                format!(
                    "{} vertices given, the faces were set up for {}",
                    vertices.len(),
                    self.vertex_count
                ),
            ));
        }
        let mut num = ryu::Buffer::new();
        let mut line = Vec::with_capacity(80);
        for p in vertices {
            line.clear();
            line.push(b'v');
            for &c in p {
                line.push(b' ');
                let text = match self.precision {
                    CoordPrecision::F64 => num.format(c),
                    CoordPrecision::F32 => num.format(c as f32),
                };
                // ryu writes integers as "1.0"; keep OBJ text free of the redundant ".0".
                let text = text.strip_suffix(".0").unwrap_or(text);
                line.extend_from_slice(text.as_bytes());
            }
            line.push(b'\n');
            w.write_all(&line)?;
        }
        w.write_all(&self.face_text)?;
        w.flush()
    }
}
