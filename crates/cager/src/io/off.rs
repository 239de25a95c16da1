//! Object File Format (text): `OFF` header (or `COFF`, `NOFF`, `STOFF`...), counts, one vertex per
//! line, one polygon per line. Extra values on a line (colours, normals) are ignored.

use std::io::Write;
use std::path::Path;

use super::text::{parse_coord, parse_i64, show, tokens, Lines};
use crate::{Error, Point, Result, TriMesh};

/// Parses OFF text; `path` only names the file in errors.
pub(super) fn parse_off(data: &[u8], path: &Path) -> Result<TriMesh> {
    let mut lines = Lines::new(data);
    let (hl, hline) = lines
        .next_content()
        .ok_or_else(|| Error::file(path, "empty file: expected an 'OFF' header"))?;
    let mut htoks = tokens(hline);
    let head = htoks.next().unwrap_or_default();
    let prefix = head.strip_suffix(b"OFF").ok_or_else(|| {
        Error::parse(
            path,
            hl,
            format!("expected an 'OFF' header, found {}", show(head)),
        )
    })?;
    if prefix.iter().any(|&b| b == b'4' || b == b'n') {
        return Err(Error::parse(
            path,
            hl,
            format!("{}: only 3-D OFF files are supported", show(head)),
        ));
    }
    if !prefix
        .iter()
        .all(|&b| matches!(b, b'S' | b'T' | b'C' | b'N'))
    {
        return Err(Error::parse(
            path,
            hl,
            format!("expected an 'OFF' header, found {}", show(head)),
        ));
    }

    // Counts: on the header line or on the next line with content.
    let first = htoks.next();
    if first == Some(&b"BINARY"[..]) {
        return Err(Error::parse(path, hl, "binary OFF is not supported"));
    }
    let (cl, c0, c1) = match first {
        Some(t) => (hl, Some(t), htoks.next()),
        None => {
            let (l, line) = lines.next_content().ok_or_else(|| {
                Error::parse(
                    path,
                    hl,
                    "file ends after the header: expected vertex and face counts",
                )
            })?;
            let mut t = tokens(line);
            (l, t.next(), t.next())
        }
    };
    let count = |tok: Option<&[u8]>, what: &str| -> Result<usize> {
        let tok = tok.ok_or_else(|| {
            Error::parse(
                path,
                cl,
                format!("expected vertex and face counts, the {what} count is missing"),
            )
        })?;
        parse_i64(tok)
            .and_then(|c| usize::try_from(c).ok())
            .ok_or_else(|| {
                Error::parse(
                    path,
                    cl,
                    format!("bad {what} count {} (expected an integer >= 0)", show(tok)),
                )
            })
    };
    let nv = count(c0, "vertex")?;
    let nf = count(c1, "face")?;
    if nv == 0 {
        return Err(Error::parse(
            path,
            cl,
            "empty mesh: the header declares 0 vertices",
        ));
    }
    // Bound the counts (and so the memory) by the file size: a vertex or face line has at least
    // two bytes. Finer problems are reported at the line where they occur.
    let remaining = data.len().saturating_sub(lines.pos());
    let need = nv.saturating_add(nf).saturating_mul(2);
    if need > remaining.saturating_add(1) {
        return Err(Error::parse(
            path,
            cl,
            format!(
                "the header declares {nv} vertices and {nf} faces, which need at least {need} bytes, \
                 but only {remaining} bytes follow: the file cannot hold them"
            ),
        ));
    }

    let mut vertices: Vec<Point> = Vec::with_capacity(nv);
    for k in 0..nv {
        let (ln, line) = lines.next_content().ok_or_else(|| {
            Error::parse(
                path,
                lines.line(),
                format!("file ends after {k} of the {nv} vertices the header declares"),
            )
        })?;
        let mut toks = tokens(line);
        let mut p = [0.0; 3];
        for (c, slot) in p.iter_mut().enumerate() {
            let tok = toks.next().ok_or_else(|| {
                Error::parse(
                    path,
                    ln,
                    format!("vertex {k} has {c} coordinates, expected 3"),
                )
            })?;
            *slot =
                parse_coord(tok).map_err(|m| Error::parse(path, ln, format!("vertex {k}: {m}")))?;
        }
        vertices.push(p);
    }

    let mut faces: Vec<[usize; 3]> = Vec::with_capacity(nf);
    let mut poly: Vec<usize> = Vec::with_capacity(8);
    for f in 0..nf {
        let (ln, line) = lines.next_content().ok_or_else(|| {
            Error::parse(
                path,
                lines.line(),
                format!("file ends after {f} of the {nf} faces the header declares"),
            )
        })?;
        let mut toks = tokens(line);
        let ntok = toks.next().unwrap_or_default();
        let n = parse_i64(ntok).ok_or_else(|| {
            Error::parse(
                path,
                ln,
                format!(
                    "face {f}: bad vertex count {} (expected an integer)",
                    show(ntok)
                ),
            )
        })?;
        if n < 3 {
            return Err(Error::parse(
                path,
                ln,
                format!("face {f} has {n} vertices; at least 3 are needed"),
            ));
        }
        poly.clear();
        let mut listed = 0i64;
        while listed < n {
            let tok = toks.next().ok_or_else(|| {
                Error::parse(
                    path,
                    ln,
                    format!("face {f} declares {n} vertices but lists {listed}"),
                )
            })?;
            let i = parse_i64(tok).ok_or_else(|| {
                Error::parse(
                    path,
                    ln,
                    format!(
                        "face {f}: bad vertex index {} (expected an integer)",
                        show(tok)
                    ),
                )
            })?;
            match usize::try_from(i) {
                Ok(k) if k < nv => poly.push(k),
                _ => {
                    return Err(Error::parse(
                        path,
                        ln,
                        format!(
                        "face {f}: vertex index {i} is out of range (the file has {nv} vertices)"
                    ),
                    ))
                }
            }
            listed += 1;
        }
        let a = poly[0];
        for w in poly[1..].windows(2) {
            faces.push([a, w[0], w[1]]);
        }
    }
    Ok(TriMesh { vertices, faces })
}

/// Writes `mesh` as OFF text (round-trip precision).
pub(super) fn write_off(w: &mut dyn Write, mesh: &TriMesh) -> std::io::Result<()> {
    writeln!(w, "OFF")?;
    writeln!(w, "{} {} 0", mesh.vertices.len(), mesh.faces.len())?;
    for p in &mesh.vertices {
        writeln!(w, "{} {} {}", p[0], p[1], p[2])?;
    }
    for t in &mesh.faces {
        writeln!(w, "3 {} {} {}", t[0], t[1], t[2])?;
    }
    Ok(())
}
