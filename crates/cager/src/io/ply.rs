//! Stanford PLY: ascii, binary_little_endian and binary_big_endian. Reads vertex x/y/z of any
//! numeric type and the face list `vertex_indices` (or `vertex_index`); skips everything else.

use std::io::Write;
use std::path::Path;

use super::text::{parse_f64, parse_i64, show, tokens, Lines};
use crate::{Error, Point, Result, TriMesh};

#[derive(Clone, Copy, Debug, PartialEq)]
enum Ty {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Ty {
    fn parse(s: &[u8]) -> Option<Ty> {
        Some(match s {
            b"char" | b"int8" => Ty::I8,
            b"uchar" | b"uint8" => Ty::U8,
            b"short" | b"int16" => Ty::I16,
            b"ushort" | b"uint16" => Ty::U16,
            b"int" | b"int32" => Ty::I32,
            b"uint" | b"uint32" => Ty::U32,
            b"float" | b"float32" => Ty::F32,
            b"double" | b"float64" => Ty::F64,
            _ => return None,
        })
    }
    fn size(self) -> usize {
        match self {
            Ty::I8 | Ty::U8 => 1,
            Ty::I16 | Ty::U16 => 2,
            Ty::I32 | Ty::U32 | Ty::F32 => 4,
            Ty::F64 => 8,
        }
    }
    fn is_int(self) -> bool {
        !matches!(self, Ty::F32 | Ty::F64)
    }
}

#[derive(Clone, Copy, Debug)]
enum Kind {
    Scalar(Ty),
    List(Ty, Ty),
}

#[derive(Debug)]
struct Prop {
    name: String,
    kind: Kind,
}

#[derive(Debug)]
struct Element {
    name: String,
    count: u64,
    props: Vec<Prop>,
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Format {
    Ascii,
    Le,
    Be,
}

struct Header {
    format: Format,
    elements: Vec<Element>,
    /// Byte offset of the body.
    body: usize,
    /// Number of header lines (the body's first line is `lines + 1`).
    lines: usize,
}

fn parse_header(data: &[u8], path: &Path) -> Result<Header> {
    let mut lines = Lines::new(data);
    match lines.next() {
        Some((_, l)) if l.strip_suffix(b" ").unwrap_or(l) == b"ply" => {}
        _ => {
            return Err(Error::parse(
                path,
                1,
                "not a PLY file: the first line must be 'ply'",
            ))
        }
    }
    let mut format = None;
    let mut elements: Vec<Element> = Vec::new();
    loop {
        let (ln, line) = lines
            .next()
            .ok_or_else(|| Error::file(path, "the PLY header has no 'end_header' line"))?;
        let toks: Vec<&[u8]> = tokens(line).collect();
        let name = |t: &[u8]| String::from_utf8_lossy(t).into_owned();
        match toks.as_slice() {
            [] => {}
            [b"end_header"] => break,
            [b"comment", ..] | [b"obj_info", ..] => {}
            [b"format", f, _version] => {
                format = Some(match *f {
                    b"ascii" => Format::Ascii,
                    b"binary_little_endian" => Format::Le,
                    b"binary_big_endian" => Format::Be,
                    _ => {
                        return Err(Error::parse(
                            path,
                            ln,
                            format!(
                                "unknown PLY format {}: expected ascii, binary_little_endian or binary_big_endian",
                                show(f)
                            ),
                        ))
                    }
                })
            }
            [b"element", n, c] => {
                let count = parse_i64(c).and_then(|c| u64::try_from(c).ok()).ok_or_else(|| {
                    Error::parse(path, ln, format!("bad element count {} (expected an integer >= 0)", show(c)))
                })?;
                elements.push(Element {
                    name: name(n),
                    count,
                    props: Vec::new(),
                });
            }
            [b"property", b"list", ct, it, n] => {
                let (Some(ct), Some(it)) = (Ty::parse(ct), Ty::parse(it)) else {
                    return Err(Error::parse(path, ln, "unknown property type in list property"));
                };
                if !ct.is_int() {
                    return Err(Error::parse(path, ln, "the count type of a list property must be an integer type"));
                }
                let el = elements
                    .last_mut()
                    .ok_or_else(|| Error::parse(path, ln, "property before any element"))?;
                el.props.push(Prop {
                    name: name(n),
                    kind: Kind::List(ct, it),
                });
            }
            [b"property", t, n] => {
                let t = Ty::parse(t)
                    .ok_or_else(|| Error::parse(path, ln, format!("unknown property type {}", show(t))))?;
                let el = elements
                    .last_mut()
                    .ok_or_else(|| Error::parse(path, ln, "property before any element"))?;
                el.props.push(Prop {
                    name: name(n),
                    kind: Kind::Scalar(t),
                });
            }
            _ => {
                return Err(Error::parse(
                    path,
                    ln,
                    format!("unexpected PLY header line {}", show(line)),
                ))
            }
        }
    }
    let format = format.ok_or_else(|| Error::file(path, "the PLY header has no 'format' line"))?;
    Ok(Header {
        format,
        elements,
        body: lines.pos(),
        lines: lines.line(),
    })
}

/// Why a value could not be read.
enum Miss {
    /// The data ends.
    End,
    /// A token that is not a number of the expected kind (ascii only).
    Bad(String),
}

/// The body of a PLY file, value by value.
trait Source {
    fn float(&mut self, t: Ty) -> std::result::Result<f64, Miss>;
    fn int(&mut self, t: Ty) -> std::result::Result<i64, Miss>;
    fn skip(&mut self, t: Ty, n: u64) -> std::result::Result<(), Miss>;
    /// An error at the current position.
    fn error(&self, path: &Path, msg: String) -> Error;
}

struct Binary<'a> {
    data: &'a [u8],
    pos: usize,
    big: bool,
}

impl Binary<'_> {
    fn take<const N: usize>(&mut self) -> std::result::Result<[u8; N], Miss> {
        let end = self.pos.checked_add(N).ok_or(Miss::End)?;
        let bytes: [u8; N] = self
            .data
            .get(self.pos..end)
            .and_then(|s| s.try_into().ok())
            .ok_or(Miss::End)?;
        self.pos = end;
        Ok(bytes)
    }
}

macro_rules! num {
    ($self:ident, $t:ty) => {{
        let b = $self.take::<{ std::mem::size_of::<$t>() }>()?;
        if $self.big {
            <$t>::from_be_bytes(b)
        } else {
            <$t>::from_le_bytes(b)
        }
    }};
}

impl Source for Binary<'_> {
    fn float(&mut self, t: Ty) -> std::result::Result<f64, Miss> {
        Ok(match t {
            Ty::I8 => f64::from(num!(self, i8)),
            Ty::U8 => f64::from(num!(self, u8)),
            Ty::I16 => f64::from(num!(self, i16)),
            Ty::U16 => f64::from(num!(self, u16)),
            Ty::I32 => f64::from(num!(self, i32)),
            Ty::U32 => f64::from(num!(self, u32)),
            Ty::F32 => f64::from(num!(self, f32)),
            Ty::F64 => num!(self, f64),
        })
    }
    fn int(&mut self, t: Ty) -> std::result::Result<i64, Miss> {
        Ok(match t {
            Ty::I8 => i64::from(num!(self, i8)),
            Ty::U8 => i64::from(num!(self, u8)),
            Ty::I16 => i64::from(num!(self, i16)),
            Ty::U16 => i64::from(num!(self, u16)),
            Ty::I32 => i64::from(num!(self, i32)),
            Ty::U32 => i64::from(num!(self, u32)),
            Ty::F32 | Ty::F64 => return Err(Miss::Bad("a floating-point value".into())),
        })
    }
    fn skip(&mut self, t: Ty, n: u64) -> std::result::Result<(), Miss> {
        let len = usize::try_from(n)
            .ok()
            .and_then(|n| n.checked_mul(t.size()))
            .ok_or(Miss::End)?;
        let end = self.pos.checked_add(len).ok_or(Miss::End)?;
        if end > self.data.len() {
            return Err(Miss::End);
        }
        self.pos = end;
        Ok(())
    }
    fn error(&self, path: &Path, msg: String) -> Error {
        Error::file(path, format!("{msg} (byte offset {})", self.pos))
    }
}

struct Ascii<'a> {
    data: &'a [u8],
    pos: usize,
    /// Line at `pos`.
    line: usize,
    /// Line of the last token read (where errors point).
    tok_line: usize,
}

impl<'a> Ascii<'a> {
    fn token(&mut self) -> Option<&'a [u8]> {
        let data = self.data;
        while let Some(&b) = data.get(self.pos) {
            if !b.is_ascii_whitespace() {
                break;
            }
            if b == b'\n' {
                self.line += 1;
            }
            self.pos += 1;
        }
        let start = self.pos;
        while data.get(self.pos).is_some_and(|b| !b.is_ascii_whitespace()) {
            self.pos += 1;
        }
        if self.pos == start {
            return None;
        }
        self.tok_line = self.line;
        data.get(start..self.pos)
    }
}

impl Source for Ascii<'_> {
    fn float(&mut self, _t: Ty) -> std::result::Result<f64, Miss> {
        let tok = self.token().ok_or(Miss::End)?;
        parse_f64(tok).ok_or_else(|| Miss::Bad(show(tok)))
    }
    fn int(&mut self, _t: Ty) -> std::result::Result<i64, Miss> {
        let tok = self.token().ok_or(Miss::End)?;
        parse_i64(tok).ok_or_else(|| Miss::Bad(show(tok)))
    }
    fn skip(&mut self, _t: Ty, n: u64) -> std::result::Result<(), Miss> {
        for _ in 0..n {
            self.token().ok_or(Miss::End)?;
        }
        Ok(())
    }
    fn error(&self, path: &Path, msg: String) -> Error {
        Error::parse(path, self.tok_line, msg)
    }
}

/// Parses a PLY file; `path` only names the file in errors.
pub(super) fn parse_ply(data: &[u8], path: &Path) -> Result<TriMesh> {
    let h = parse_header(data, path)?;
    let vi = h
        .elements
        .iter()
        .position(|e| e.name == "vertex")
        .ok_or_else(|| Error::file(path, "the PLY header has no 'vertex' element"))?;
    let vel = &h.elements[vi];
    // Role of each vertex property: Some(axis) for x, y, z.
    let mut roles: Vec<Option<usize>> = vec![None; vel.props.len()];
    for (axis, want) in ["x", "y", "z"].iter().enumerate() {
        let p = vel
            .props
            .iter()
            .position(|p| p.name == *want)
            .ok_or_else(|| {
                Error::file(
                    path,
                    format!("the PLY vertex element has no '{want}' property"),
                )
            })?;
        if !matches!(vel.props[p].kind, Kind::Scalar(_)) {
            return Err(Error::file(
                path,
                format!("the PLY vertex property '{want}' is a list, expected a number"),
            ));
        }
        roles[p] = Some(axis);
    }
    let nv_u64 = vel.count;
    if nv_u64 == 0 {
        return Err(Error::file(
            path,
            "empty mesh: the PLY header declares 0 vertices",
        ));
    }
    let fi = h.elements.iter().position(|e| e.name == "face");
    let fpi = match fi {
        Some(fi) => {
            let fel = &h.elements[fi];
            let p = fel
                .props
                .iter()
                .position(|p| p.name == "vertex_indices" || p.name == "vertex_index")
                .ok_or_else(|| {
                    Error::file(path, "the PLY face element has no 'vertex_indices' list")
                })?;
            match fel.props[p].kind {
                Kind::List(_, it) if it.is_int() => {}
                _ => {
                    return Err(Error::file(
                        path,
                        "the PLY face property 'vertex_indices' must be a list of integers",
                    ))
                }
            }
            Some(p)
        }
        None => None,
    };

    // Never trust header counts: every element needs bytes that must be in the file.
    let remaining = data.len().saturating_sub(h.body) as u128;
    let mut need: u128 = 0;
    for el in &h.elements {
        let per: u128 = el
            .props
            .iter()
            .map(|p| match (h.format, p.kind) {
                (Format::Ascii, _) => 2,
                (_, Kind::Scalar(t)) | (_, Kind::List(t, _)) => t.size() as u128,
            })
            .sum();
        need += per * u128::from(el.count);
        let slack = if h.format == Format::Ascii { 1 } else { 0 };
        if need > remaining + slack {
            return Err(Error::file(
                path,
                format!(
                    "the PLY header declares {} '{}' elements; with the elements before them they need at least \
                     {need} bytes, but only {remaining} bytes follow the header: the file cannot hold them",
                    el.count, el.name
                ),
            ));
        }
    }
    let nv = usize::try_from(nv_u64).map_err(|_| Error::file(path, "too many vertices"))?;
    let body = data.get(h.body..).unwrap_or_default();
    let ctx = Ctx {
        path,
        elements: &h.elements,
        vi,
        roles: &roles,
        fi,
        fpi,
        nv,
    };
    match h.format {
        Format::Ascii => read_body(
            &mut Ascii {
                data: body,
                pos: 0,
                line: h.lines + 1,
                tok_line: h.lines + 1,
            },
            &ctx,
        ),
        Format::Le | Format::Be => read_body(
            &mut Binary {
                data: body,
                pos: 0,
                big: h.format == Format::Be,
            },
            &ctx,
        ),
    }
}

struct Ctx<'a> {
    path: &'a Path,
    elements: &'a [Element],
    vi: usize,
    roles: &'a [Option<usize>],
    fi: Option<usize>,
    fpi: Option<usize>,
    nv: usize,
}

fn read_body<S: Source>(src: &mut S, c: &Ctx) -> Result<TriMesh> {
    let path = c.path;
    let mut vertices: Vec<Point> = Vec::with_capacity(c.nv);
    let mut faces: Vec<[usize; 3]> = Vec::new();
    let mut poly: Vec<usize> = Vec::with_capacity(8);
    for (ei, el) in c.elements.iter().enumerate() {
        if el.props.is_empty() {
            continue;
        }
        let is_v = ei == c.vi;
        let is_f = Some(ei) == c.fi;
        if is_f {
            faces.reserve(usize::try_from(el.count).unwrap_or(0));
        }
        let name = &el.name;
        let count = el.count;
        for k in 0..count {
            let miss = |src: &S, m: Miss, prop: &str| match m {
                Miss::End => src.error(
                    path,
                    format!("truncated data: {name} {k} (of {count}) is incomplete"),
                ),
                Miss::Bad(tok) => src.error(
                    path,
                    format!("{name} {k}: bad value {tok} for property '{prop}'"),
                ),
            };
            let mut p = [0.0; 3];
            for (pi, prop) in el.props.iter().enumerate() {
                match prop.kind {
                    Kind::Scalar(t) => match if is_v { c.roles[pi] } else { None } {
                        Some(axis) => {
                            p[axis] = src.float(t).map_err(|m| miss(src, m, &prop.name))?;
                        }
                        None => src.skip(t, 1).map_err(|m| miss(src, m, &prop.name))?,
                    },
                    Kind::List(ct, it) => {
                        let n = src.int(ct).map_err(|m| miss(src, m, &prop.name))?;
                        let n = u64::try_from(n).map_err(|_| {
                            src.error(path, format!("{name} {k}: negative list length {n}"))
                        })?;
                        if is_f && Some(pi) == c.fpi {
                            if n < 3 {
                                return Err(src.error(
                                    path,
                                    format!("face {k} has {n} vertices; at least 3 are needed"),
                                ));
                            }
                            poly.clear();
                            for _ in 0..n {
                                let i = src.int(it).map_err(|m| miss(src, m, &prop.name))?;
                                match usize::try_from(i) {
                                    Ok(v) if v < c.nv => poly.push(v),
                                    _ => {
                                        return Err(src.error(
                                            path,
                                            format!(
                                                "face {k}: vertex index {i} is out of range (the file has {} vertices)",
                                                c.nv
                                            ),
                                        ))
                                    }
                                }
                            }
                            let a = poly[0];
                            for w in poly[1..].windows(2) {
                                faces.push([a, w[0], w[1]]);
                            }
                        } else {
                            src.skip(it, n).map_err(|m| miss(src, m, &prop.name))?;
                        }
                    }
                }
            }
            if is_v {
                if !p.iter().all(|x| x.is_finite()) {
                    return Err(src.error(
                        path,
                        format!("vertex {k} has a non-finite coordinate {p:?}"),
                    ));
                }
                vertices.push(p);
            }
        }
    }
    Ok(TriMesh { vertices, faces })
}

/// Writes `mesh` as binary little-endian PLY: double coordinates, int indices.
pub(super) fn write_ply(w: &mut dyn Write, mesh: &TriMesh) -> std::io::Result<()> {
    if mesh.vertices.len() > i32::MAX as usize {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            "too many vertices for 32-bit PLY indices",
        ));
    }
    write!(
        w,
        "ply\nformat binary_little_endian 1.0\ncomment written by cager\n\
         element vertex {}\nproperty double x\nproperty double y\nproperty double z\n\
         element face {}\nproperty list uchar int vertex_indices\nend_header\n",
        mesh.vertices.len(),
        mesh.faces.len()
    )?;
    for p in &mesh.vertices {
        let mut b = [0u8; 24];
        for (chunk, x) in b.chunks_exact_mut(8).zip(p) {
            chunk.copy_from_slice(&x.to_le_bytes());
        }
        w.write_all(&b)?;
    }
    for t in &mesh.faces {
        let mut b = [3u8; 13];
        for (chunk, &i) in b[1..].chunks_exact_mut(4).zip(t) {
            chunk.copy_from_slice(&(i as i32).to_le_bytes());
        }
        w.write_all(&b)?;
    }
    Ok(())
}
