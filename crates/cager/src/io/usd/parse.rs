//! The `.usda` text syntax, read into a flat list of prims with the attributes a mesh animation
//! needs (points, topology, transform operations); everything else is parsed and skipped.
//!
//! One pass over the bytes, no per-token allocation; nesting of prims and values is limited, and
//! skipped groups are matched by an iterative bracket counter, so hostile files cannot overflow
//! the stack. Errors name the file, the line and column, and what was expected.

use std::collections::HashMap;
use std::path::Path;

use super::super::text::{parse_f64, show};
use crate::{Error, Result};

/// Deepest prim nesting accepted (real scenes rarely exceed 20).
const MAX_PRIM_DEPTH: usize = 256;
/// Deepest nesting of tuples and lists in a kept value (a matrix array needs 3).
const MAX_VALUE_DEPTH: usize = 16;

/// `def`, `over` or `class`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Specifier {
    Def,
    Over,
    Class,
}

/// A value kept from the file: numbers flattened (tuples and matrices in reading order), tokens
/// and strings as text, anything else only as "present".
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Value {
    /// A single number.
    Num(f64),
    /// A tuple of numbers, nested tuples flattened (`((1,0),(0,1))` is 4 numbers).
    Tuple(Vec<f64>),
    /// A list of numbers (`width` 1) or of tuples of `width` numbers each, flattened.
    Array { data: Vec<f64>, width: usize },
    /// A list of strings or tokens.
    Tokens(Vec<String>),
    /// A string, token or identifier.
    Text(String),
    /// `None`: a blocked value.
    Blocked,
    /// Any other value (dictionaries, paths, assets, mixed lists).
    Other,
}

/// An attribute of a prim: its declared type, default value and time samples.
#[derive(Clone, Debug)]
pub(super) struct Attr {
    pub name: String,
    /// The value type without `[]` (`point3f`, `double3`, `token`).
    pub type_name: String,
    pub default: Option<Value>,
    /// (time code, value), in file order (sorted and deduplicated by [`Attr::samples`]).
    pub samples: Vec<(f64, Value)>,
    /// Byte offset of the declaration, for errors.
    pub offset: usize,
}

impl Attr {
    /// The time samples sorted by time code; a repeated time keeps its last value, as USD does.
    pub fn samples(&self) -> Vec<(f64, &Value)> {
        let mut s: Vec<(usize, f64, &Value)> = self
            .samples
            .iter()
            .enumerate()
            .map(|(i, (t, v))| (i, *t, v))
            .collect();
        s.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
        let mut out: Vec<(f64, &Value)> = Vec::with_capacity(s.len());
        for (_, t, v) in s {
            match out.last_mut() {
                Some(last) if last.0 == t => last.1 = v,
                _ => out.push((t, v)),
            }
        }
        out
    }
}

/// A prim spec: where it sits in the tree and the attributes kept from it.
#[derive(Clone, Debug)]
pub(super) struct Prim {
    pub specifier: Specifier,
    pub type_name: String,
    /// The prim path (`/World/Body`).
    pub path: String,
    pub parent: Option<usize>,
    /// The kept attributes by name (a map: a prim may declare very many).
    pub attrs: HashMap<String, Attr>,
    /// Byte offset of the prim's specifier, for errors.
    pub offset: usize,
}

impl Prim {
    pub fn attr(&self, name: &str) -> Option<&Attr> {
        self.attrs.get(name)
    }
}

/// The layer metadata cager uses, and the prims in file order (parents before children).
#[derive(Clone, Debug, Default)]
pub(super) struct Layer {
    pub time_codes_per_second: Option<f64>,
    pub frames_per_second: Option<f64>,
    pub start_time_code: Option<f64>,
    pub end_time_code: Option<f64>,
    pub up_axis: Option<String>,
    pub meters_per_unit: Option<f64>,
    pub prims: Vec<Prim>,
}

/// Whether the value of an attribute is kept: the mesh's points and topology, its orientation,
/// and transform operations. Other values are skipped without being stored.
fn keeps_value(name: &str) -> bool {
    matches!(
        name,
        "points" | "faceVertexCounts" | "faceVertexIndices" | "orientation" | "xformOpOrder"
    ) || name.starts_with("xformOp:")
}

/// Whether values of `type_name` are stored in single (or half) precision: `float3`, `point3f`,
/// `quatf`, `half3`... (half precision is rounded to f32, not to f16).
pub(super) fn is_float_type(type_name: &str) -> bool {
    type_name.starts_with("float")
        || type_name.starts_with("half")
        || (type_name.len() > 1
            && (type_name.ends_with('f') || type_name.ends_with('h'))
            && type_name.as_bytes()[type_name.len() - 2].is_ascii_digit())
        || type_name == "quatf"
        || type_name == "quath"
}

/// 1-based line and column of byte `offset` in `data`.
pub(super) fn line_col(data: &[u8], offset: usize) -> (usize, usize) {
    let before = &data[..offset.min(data.len())];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |i| i + 1);
    (line, offset.min(data.len()) - start + 1)
}

/// An error at byte `offset` of the file: "path:line: column c: msg".
pub(super) fn error_at(path: &Path, data: &[u8], offset: usize, msg: impl AsRef<str>) -> Error {
    let (line, col) = line_col(data, offset);
    Error::parse(path, line, format!("column {col}: {}", msg.as_ref()))
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    /// One of `( ) [ ] { } = , : . ;`.
    Punct(u8),
    Ident,
    Number,
    /// A quoted string (single, double or triple quotes), quotes included.
    Str,
    /// `@path@` or `@@@path@@@`.
    Asset,
    /// `</path>`.
    PathRef,
    Eof,
}

#[derive(Clone, Copy, Debug)]
struct Token {
    kind: Kind,
    start: usize,
    end: usize,
}

struct Lexer<'a> {
    data: &'a [u8],
    pos: usize,
    peeked: Option<Token>,
    path: &'a Path,
}

impl<'a> Lexer<'a> {
    fn err(&self, offset: usize, msg: impl AsRef<str>) -> Error {
        error_at(self.path, self.data, offset, msg)
    }

    fn text(&self, t: Token) -> &'a [u8] {
        &self.data[t.start..t.end]
    }

    fn peek(&mut self) -> Result<Token> {
        match self.peeked {
            Some(t) => Ok(t),
            None => {
                let t = self.lex()?;
                self.peeked = Some(t);
                Ok(t)
            }
        }
    }

    fn next(&mut self) -> Result<Token> {
        match self.peeked.take() {
            Some(t) => Ok(t),
            None => self.lex(),
        }
    }

    /// Skips blanks and `#`, `//` and `/* */` comments.
    fn skip_blank(&mut self) -> Result<()> {
        let d = self.data;
        loop {
            match d.get(self.pos) {
                Some(b' ' | b'\t' | b'\n' | b'\r' | 0x0c) => self.pos += 1,
                Some(b'#') => self.skip_line(),
                Some(b'/') if d.get(self.pos + 1) == Some(&b'/') => self.skip_line(),
                Some(b'/') if d.get(self.pos + 1) == Some(&b'*') => {
                    let start = self.pos;
                    match find(&d[self.pos + 2..], b"*/") {
                        Some(i) => self.pos += 2 + i + 2,
                        None => return Err(self.err(start, "unterminated /* comment")),
                    }
                }
                _ => return Ok(()),
            }
        }
    }

    fn skip_line(&mut self) {
        match self.data[self.pos..].iter().position(|&b| b == b'\n') {
            Some(i) => self.pos += i + 1,
            None => self.pos = self.data.len(),
        }
    }

    fn lex(&mut self) -> Result<Token> {
        self.skip_blank()?;
        let d = self.data;
        let start = self.pos;
        let Some(&c) = d.get(start) else {
            return Ok(Token {
                kind: Kind::Eof,
                start,
                end: start,
            });
        };
        let tok = |kind, end| Token { kind, start, end };
        let number_start = |b: Option<&u8>| {
            b.is_some_and(|b| b.is_ascii_digit() || *b == b'.' || *b == b'i' || *b == b'n')
        };
        let t = match c {
            b'(' | b')' | b'[' | b']' | b'{' | b'}' | b'=' | b',' | b':' | b';' => {
                tok(Kind::Punct(c), start + 1)
            }
            b'.' if !d.get(start + 1).is_some_and(u8::is_ascii_digit) => {
                tok(Kind::Punct(b'.'), start + 1)
            }
            b'"' | b'\'' => tok(Kind::Str, self.string_end(start, c)?),
            b'@' => tok(Kind::Asset, self.asset_end(start)?),
            b'<' => match d[start..].iter().position(|&b| b == b'>' || b == b'\n') {
                Some(i) if d[start + i] == b'>' => tok(Kind::PathRef, start + i + 1),
                _ => return Err(self.err(start, "unterminated path: expected '>'")),
            },
            b'0'..=b'9' | b'.' => tok(Kind::Number, number_end(d, start)),
            b'-' | b'+' if number_start(d.get(start + 1)) => {
                tok(Kind::Number, number_end(d, start))
            }
            _ if c == b'_' || c.is_ascii_alphabetic() || c >= 0x80 => {
                let len = d[start..]
                    .iter()
                    .position(|&b| {
                        !(b == b'_' || b == b':' || b.is_ascii_alphanumeric() || b >= 0x80)
                    })
                    .unwrap_or(d.len() - start);
                tok(Kind::Ident, start + len)
            }
            _ => {
                return Err(self.err(
                    start,
                    format!("unexpected character {}", show(&d[start..start + 1])),
                ))
            }
        };
        self.pos = t.end;
        Ok(t)
    }

    /// End (past the closing quote) of the string opened by `quote` at `start`; backslash escapes
    /// are skipped, triple quotes may span lines, single quotes may not.
    fn string_end(&self, start: usize, quote: u8) -> Result<usize> {
        let d = self.data;
        let triple = d.get(start + 1) == Some(&quote) && d.get(start + 2) == Some(&quote);
        let mut i = start + if triple { 3 } else { 1 };
        while i < d.len() {
            match d[i] {
                b'\\' => i += 2,
                b'\n' if !triple => break,
                b if b == quote => {
                    if !triple {
                        return Ok(i + 1);
                    }
                    if d.get(i + 1) == Some(&quote) && d.get(i + 2) == Some(&quote) {
                        return Ok(i + 3);
                    }
                    i += 1;
                }
                _ => i += 1,
            }
        }
        Err(self.err(start, "unterminated string: expected a closing quote"))
    }

    /// End of the asset path at `start` (`@a.usda@`, or `@@@a@@@` with `\@@@` escapes).
    fn asset_end(&self, start: usize) -> Result<usize> {
        let d = self.data;
        if d[start..].starts_with(b"@@@") {
            let mut i = start + 3;
            while i < d.len() {
                if d[i] == b'\\' {
                    i += 2;
                } else if d[i..].starts_with(b"@@@") {
                    return Ok(i + 3);
                } else {
                    i += 1;
                }
            }
        } else if let Some(i) = d[start + 1..]
            .iter()
            .position(|&b| b == b'@' || b == b'\n')
            .filter(|&i| d[start + 1 + i] == b'@')
        {
            return Ok(start + 1 + i + 1);
        }
        Err(self.err(start, "unterminated asset path: expected a closing '@'"))
    }
}

/// End of the number starting at `start`: digits, `.`, exponents, `inf` / `nan` letters.
fn number_end(d: &[u8], start: usize) -> usize {
    let mut i = start + 1;
    while i < d.len() {
        let b = d[i];
        let exp_sign = (b == b'-' || b == b'+') && matches!(d[i - 1], b'e' | b'E');
        if b.is_ascii_alphanumeric() || b == b'.' || exp_sign {
            i += 1;
        } else {
            break;
        }
    }
    i
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

/// The content of a quoted string token, with the common escapes resolved.
fn unquote(raw: &[u8]) -> String {
    let q = if raw.len() >= 6 && (raw.starts_with(b"\"\"\"") || raw.starts_with(b"'''")) {
        3
    } else {
        1
    };
    let inner = if raw.len() >= 2 * q {
        &raw[q..raw.len() - q]
    } else {
        &[][..]
    };
    let mut out = Vec::with_capacity(inner.len());
    let mut i = 0;
    while i < inner.len() {
        if inner[i] == b'\\' && i + 1 < inner.len() {
            out.push(match inner[i + 1] {
                b'n' => b'\n',
                b't' => b'\t',
                b'r' => b'\r',
                b'0' => 0,
                other => other,
            });
            i += 2;
        } else {
            out.push(inner[i]);
            i += 1;
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Parses a `.usda` layer: the `#usda 1.0` header, the layer metadata and every prim.
pub(super) fn parse_layer(data: &[u8], path: &Path) -> Result<Layer> {
    if !data.starts_with(b"#usda ") {
        let what = if data.starts_with(b"PXR-USDC") {
            "this is a binary USD crate (.usdc), not text"
        } else {
            "not a USD text layer"
        };
        return Err(Error::parse(
            path,
            1,
            format!("column 1: {what}: expected '#usda 1.0' on the first line"),
        ));
    }
    let mut p = Parser {
        lx: Lexer {
            data,
            pos: 0,
            peeked: None,
            path,
        },
        layer: Layer::default(),
    };
    p.lx.skip_line();
    if p.lx.peek()?.kind == Kind::Punct(b'(') {
        p.metadata(true)?;
    }
    loop {
        let t = p.lx.peek()?;
        match t.kind {
            Kind::Eof => break,
            Kind::Ident if is_specifier(p.lx.text(t)) => p.prim(None, 0)?,
            Kind::Punct(b';') => {
                p.lx.next()?;
            }
            _ => return Err(p.unexpected(t, "a prim ('def', 'over' or 'class') at the top level")),
        }
    }
    Ok(p.layer)
}

fn is_specifier(s: &[u8]) -> bool {
    matches!(s, b"def" | b"over" | b"class")
}

struct Parser<'a> {
    lx: Lexer<'a>,
    layer: Layer,
}

impl Parser<'_> {
    fn unexpected(&self, t: Token, expected: &str) -> Error {
        let found = match t.kind {
            Kind::Eof => "the end of the file".to_string(),
            _ => show(self.lx.text(t)),
        };
        self.lx
            .err(t.start, format!("expected {expected}, found {found}"))
    }

    fn expect(&mut self, c: u8, expected: &str) -> Result<Token> {
        let t = self.lx.next()?;
        if t.kind == Kind::Punct(c) {
            Ok(t)
        } else {
            Err(self.unexpected(t, expected))
        }
    }

    fn ident(&mut self, expected: &str) -> Result<Token> {
        let t = self.lx.next()?;
        if t.kind == Kind::Ident {
            Ok(t)
        } else {
            Err(self.unexpected(t, expected))
        }
    }

    fn eat(&mut self, c: u8) -> Result<bool> {
        if self.lx.peek()?.kind == Kind::Punct(c) {
            self.lx.next()?;
            Ok(true)
        } else {
            Ok(false)
        }
    }

    /// A metadata block `( ... )`: a doc string and `key = value` entries (optionally list-edited);
    /// at the layer level the timing, axis and unit entries are kept.
    fn metadata(&mut self, layer: bool) -> Result<()> {
        self.expect(b'(', "'('")?;
        loop {
            let t = self.lx.next()?;
            match t.kind {
                Kind::Punct(b')') => return Ok(()),
                Kind::Punct(b';') | Kind::Str => continue,
                Kind::Ident => {}
                _ => return Err(self.unexpected(t, "a metadata entry ('key = value') or ')'")),
            }
            let mut key = t;
            if matches!(
                self.lx.text(t),
                b"prepend" | b"append" | b"add" | b"delete" | b"reorder"
            ) {
                key = self.ident("a metadata key after the list operation")?;
            }
            self.expect(b'=', "'=' after the metadata key")?;
            let name = self.lx.text(key);
            let wanted = layer
                && matches!(
                    name,
                    b"timeCodesPerSecond"
                        | b"framesPerSecond"
                        | b"startTimeCode"
                        | b"endTimeCode"
                        | b"upAxis"
                        | b"metersPerUnit"
                );
            if !wanted {
                self.skip_value()?;
                if self.lx.peek()?.kind == Kind::Punct(b'(') {
                    // A layer offset after an asset path: `@a.usda@ (offset = 10)`.
                    self.skip_value()?;
                }
                continue;
            }
            let at = self.lx.peek()?.start;
            let v = self.value(false, 0)?;
            let l = &mut self.layer;
            let number = match (&v, name) {
                (Value::Num(x), _) => Some(*x),
                (Value::Text(s), b"upAxis") => {
                    l.up_axis = Some(s.clone());
                    continue;
                }
                _ => None,
            };
            let Some(x) = number.filter(|x| x.is_finite()) else {
                return Err(self.lx.err(
                    at,
                    format!(
                        "layer metadata '{}' must be a finite number",
                        String::from_utf8_lossy(name)
                    ),
                ));
            };
            let slot = match name {
                b"timeCodesPerSecond" => &mut l.time_codes_per_second,
                b"framesPerSecond" => &mut l.frames_per_second,
                b"startTimeCode" => &mut l.start_time_code,
                b"endTimeCode" => &mut l.end_time_code,
                b"metersPerUnit" => &mut l.meters_per_unit,
                _ => {
                    return Err(self
                        .lx
                        .err(at, "'upAxis' must be a string (\"Y\" or \"Z\")"))
                }
            };
            *slot = Some(x);
        }
    }

    /// A prim `def|over|class [Type] "name" [( metadata )] { ... }` and everything in it.
    fn prim(&mut self, parent: Option<usize>, depth: usize) -> Result<()> {
        let spec_tok = self.lx.next()?;
        if depth >= MAX_PRIM_DEPTH {
            return Err(self.lx.err(
                spec_tok.start,
                format!("prims nested deeper than {MAX_PRIM_DEPTH} levels"),
            ));
        }
        let specifier = match self.lx.text(spec_tok) {
            b"def" => Specifier::Def,
            b"over" => Specifier::Over,
            _ => Specifier::Class,
        };
        let mut type_name = String::new();
        if self.lx.peek()?.kind == Kind::Ident {
            let t = self.lx.next()?;
            type_name = String::from_utf8_lossy(self.lx.text(t)).into_owned();
        }
        let name_tok = self.lx.next()?;
        if name_tok.kind != Kind::Str {
            return Err(self.unexpected(name_tok, "the prim's name in quotes"));
        }
        let name = unquote(self.lx.text(name_tok));
        let path = match parent {
            Some(p) => format!("{}/{name}", self.layer.prims[p].path),
            None => format!("/{name}"),
        };
        if self.lx.peek()?.kind == Kind::Punct(b'(') {
            self.metadata(false)?;
        }
        self.expect(b'{', "'{' opening the prim's body")?;
        let index = self.layer.prims.len();
        self.layer.prims.push(Prim {
            specifier,
            type_name,
            path,
            parent,
            attrs: HashMap::new(),
            offset: spec_tok.start,
        });
        loop {
            let t = self.lx.peek()?;
            match t.kind {
                Kind::Punct(b'}') => {
                    self.lx.next()?;
                    return Ok(());
                }
                Kind::Punct(b';') => {
                    self.lx.next()?;
                }
                Kind::Ident => {
                    let word = self.lx.text(t);
                    if is_specifier(word) {
                        self.prim(Some(index), depth + 1)?;
                    } else if word == b"variantSet" {
                        // Variants are not composed: the set is skipped whole.
                        self.lx.next()?;
                        let n = self.lx.next()?;
                        if n.kind != Kind::Str {
                            return Err(self.unexpected(n, "the variant set's name in quotes"));
                        }
                        self.expect(b'=', "'=' after the variant set's name")?;
                        self.skip_value()?;
                    } else if word == b"reorder" {
                        self.lx.next()?;
                        self.ident("'nameChildren' or 'properties' after 'reorder'")?;
                        self.expect(b'=', "'=' after the reorder statement")?;
                        self.skip_value()?;
                    } else {
                        self.property(index)?;
                    }
                }
                _ => {
                    return Err(self.unexpected(
                        t,
                        "a prim ('def', 'over', 'class'), a property or '}' closing the prim",
                    ))
                }
            }
        }
    }

    /// An attribute or relationship: `[list-op] [custom] [uniform|varying|config] type[[]] name`
    /// or `... rel name`, then `= value`, `.timeSamples = { ... }`, `.connect = ...`, and
    /// optional metadata.
    fn property(&mut self, prim: usize) -> Result<()> {
        let mut t = self.lx.next()?;
        let mut list_op = false;
        while matches!(
            self.lx.text(t),
            b"prepend"
                | b"append"
                | b"add"
                | b"delete"
                | b"custom"
                | b"uniform"
                | b"varying"
                | b"config"
        ) {
            list_op |= matches!(self.lx.text(t), b"prepend" | b"append" | b"add" | b"delete");
            t = self.ident("a property type or 'rel'")?;
        }
        let is_rel = self.lx.text(t) == b"rel";
        let type_name = String::from_utf8_lossy(self.lx.text(t)).into_owned();
        if !is_rel && self.eat(b'[')? {
            self.expect(b']', "']' after '[' in an array type")?;
        }
        let name_tok = self.ident("the property's name")?;
        let name = String::from_utf8_lossy(self.lx.text(name_tok)).into_owned();
        let keep = !is_rel && !list_op && keeps_value(&name);
        let float32 = is_float_type(&type_name);
        let mut suffix: Option<Token> = None;
        if self.eat(b'.')? {
            suffix = Some(self.ident("'timeSamples', 'connect' or 'default' after '.'")?);
        }
        let mut default = None;
        let mut samples = Vec::new();
        if self.eat(b'=')? {
            match suffix.map(|s| self.lx.text(s)) {
                Some(b"timeSamples") if keep => samples = self.time_samples(float32)?,
                None | Some(b"default") if keep => default = Some(self.value(float32, 0)?),
                _ => self.skip_value()?,
            }
        }
        if self.lx.peek()?.kind == Kind::Punct(b'(') {
            self.metadata(false)?;
        }
        if !keep {
            return Ok(());
        }
        let attrs = &mut self.layer.prims[prim].attrs;
        match attrs.get_mut(&name) {
            Some(a) => {
                if default.is_some() {
                    a.default = default;
                }
                a.samples.extend(samples);
            }
            None => {
                let attr = Attr {
                    name: name.clone(),
                    type_name,
                    default,
                    samples,
                    offset: t.start,
                };
                attrs.insert(name, attr);
            }
        }
        Ok(())
    }

    /// `{ time: value, ... }` (the trailing comma is optional).
    fn time_samples(&mut self, float32: bool) -> Result<Vec<(f64, Value)>> {
        self.expect(b'{', "'{' opening the time samples")?;
        let mut out = Vec::new();
        loop {
            let t = self.lx.next()?;
            match t.kind {
                Kind::Punct(b'}') => return Ok(out),
                Kind::Punct(b',') => continue,
                Kind::Number => {}
                _ => return Err(self.unexpected(t, "a time code (a number) or '}'")),
            }
            let time = parse_f64(self.lx.text(t))
                .filter(|x| x.is_finite())
                .ok_or_else(|| self.unexpected(t, "a finite time code"))?;
            self.expect(b':', "':' after the time code")?;
            out.push((time, self.value(float32, 0)?));
        }
    }

    /// A value, kept (see [`Value`]); `float32` rounds numbers to f32 as USD stores them.
    fn value(&mut self, float32: bool, depth: usize) -> Result<Value> {
        let t = self.lx.next()?;
        if depth >= MAX_VALUE_DEPTH {
            return Err(self.lx.err(
                t.start,
                format!("values nested deeper than {MAX_VALUE_DEPTH} levels"),
            ));
        }
        Ok(match t.kind {
            Kind::Number => Value::Num(self.number(t, float32)?),
            Kind::Ident => match self.lx.text(t) {
                b"None" => Value::Blocked,
                b"inf" | b"nan" => Value::Num(self.number(t, float32)?),
                s => Value::Text(String::from_utf8_lossy(s).into_owned()),
            },
            Kind::Str => Value::Text(unquote(self.lx.text(t))),
            Kind::Punct(b'(') => {
                let mut nums = Vec::new();
                if self.tuple_into(t, &mut nums, float32, depth)? {
                    Value::Tuple(nums)
                } else {
                    Value::Other
                }
            }
            Kind::Punct(b'[') => self.list(float32, depth)?,
            Kind::Punct(b'{') => {
                self.skip_group_from(t)?;
                Value::Other
            }
            Kind::Asset => {
                if self.lx.peek()?.kind == Kind::PathRef {
                    self.lx.next()?;
                }
                Value::Other
            }
            Kind::PathRef => Value::Other,
            _ => return Err(self.unexpected(t, "a value")),
        })
    }

    /// The rest of a list after its `[`.
    fn list(&mut self, float32: bool, depth: usize) -> Result<Value> {
        let mut data = Vec::new();
        let mut tokens = Vec::new();
        let mut width: Option<usize> = None;
        let mut mixed = false;
        loop {
            let t = self.lx.peek()?;
            if t.kind == Kind::Punct(b']') {
                self.lx.next()?;
                break;
            }
            // Fast paths for the bulk of a file: plain numbers, tuples of numbers.
            let (w, v) = if t.kind == Kind::Number {
                self.lx.next()?;
                data.push(self.number(t, float32)?);
                (1, None)
            } else if t.kind == Kind::Punct(b'(') {
                self.lx.next()?;
                let before = data.len();
                mixed |= !self.tuple_into(t, &mut data, float32, depth + 1)?;
                (data.len() - before, None)
            } else {
                match self.value(float32, depth + 1)? {
                    Value::Num(x) => {
                        data.push(x);
                        (1, None)
                    }
                    Value::Tuple(v) => {
                        let n = v.len();
                        data.extend(v);
                        (n, None)
                    }
                    Value::Text(s) => (0, Some(s)),
                    _ => {
                        mixed = true;
                        (0, None)
                    }
                }
            };
            if let Some(s) = v {
                tokens.push(s);
            }
            match width {
                None => width = Some(w),
                Some(x) if x != w => mixed = true,
                _ => {}
            }
            if !self.eat(b',')? {
                self.expect(b']', "',' or ']' in a list")?;
                break;
            }
        }
        Ok(match width {
            _ if mixed => Value::Other,
            None => Value::Array {
                data: Vec::new(),
                width: 0,
            },
            Some(0) => Value::Tokens(tokens),
            Some(w) => Value::Array { data, width: w },
        })
    }

    /// The rest of a tuple opened by `open` (at nesting `depth`), its numbers (nested tuples
    /// flattened) appended to `out`; false if an element is not a number or a tuple.
    fn tuple_into(
        &mut self,
        open: Token,
        out: &mut Vec<f64>,
        float32: bool,
        depth: usize,
    ) -> Result<bool> {
        if depth >= MAX_VALUE_DEPTH {
            return Err(self.lx.err(
                open.start,
                format!("values nested deeper than {MAX_VALUE_DEPTH} levels"),
            ));
        }
        let mut numeric = true;
        loop {
            let t = self.lx.peek()?;
            match t.kind {
                Kind::Punct(b')') => {
                    self.lx.next()?;
                    return Ok(numeric);
                }
                Kind::Number => {
                    self.lx.next()?;
                    out.push(self.number(t, float32)?);
                }
                _ => match self.value(float32, depth + 1)? {
                    Value::Num(x) => out.push(x),
                    Value::Tuple(v) => out.extend(v),
                    _ => numeric = false,
                },
            }
            if !self.eat(b',')? {
                self.expect(b')', "',' or ')' in a tuple")?;
                return Ok(numeric);
            }
        }
    }

    fn number(&self, t: Token, float32: bool) -> Result<f64> {
        let x = parse_f64(self.lx.text(t)).ok_or_else(|| self.unexpected(t, "a number"))?;
        Ok(if float32 { x as f32 as f64 } else { x })
    }

    /// Skips one value: an atom (an asset path with its prim path) or a bracketed group.
    fn skip_value(&mut self) -> Result<()> {
        let t = self.lx.next()?;
        match t.kind {
            Kind::Punct(b'(' | b'[' | b'{') => self.skip_group_from(t),
            Kind::Asset => {
                if self.lx.peek()?.kind == Kind::PathRef {
                    self.lx.next()?;
                }
                Ok(())
            }
            Kind::Number | Kind::Ident | Kind::Str | Kind::PathRef => Ok(()),
            _ => Err(self.unexpected(t, "a value")),
        }
    }

    /// Skips to the bracket closing `open` (already read), matching brackets with a stack of
    /// their kinds (no recursion).
    fn skip_group_from(&mut self, open: Token) -> Result<()> {
        let closing = |c: u8| match c {
            b'(' => b')',
            b'[' => b']',
            _ => b'}',
        };
        let Kind::Punct(c) = open.kind else {
            return Ok(());
        };
        let mut stack = vec![(closing(c), open.start)];
        while let Some(&(want, at)) = stack.last() {
            let t = self.lx.next()?;
            match t.kind {
                Kind::Punct(c @ (b'(' | b'[' | b'{')) => stack.push((closing(c), t.start)),
                Kind::Punct(c @ (b')' | b']' | b'}')) => {
                    if c != want {
                        return Err(self.unexpected(t, &format!("'{}'", want as char)));
                    }
                    stack.pop();
                }
                Kind::Eof => {
                    return Err(self.lx.err(
                        at,
                        format!("this bracket is never closed: expected '{}'", want as char),
                    ))
                }
                _ => {}
            }
        }
        Ok(())
    }
}
