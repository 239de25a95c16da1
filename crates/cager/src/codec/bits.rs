//! Byte-level building blocks of the `.cgz` payloads: zigzag varints, a bounds-checked reader,
//! and the uniform quantisers.

use super::CodecError;
use crate::Point;

/// Maps signed to unsigned so that small magnitudes get short varints: 0, −1, 1, −2 → 0, 1, 2, 3.
pub(crate) fn zigzag(v: i64) -> u64 {
    ((v << 1) ^ (v >> 63)) as u64
}

/// Inverse of [`zigzag`].
pub(crate) fn unzigzag(u: u64) -> i64 {
    ((u >> 1) as i64) ^ -((u & 1) as i64)
}

/// Appends `u` as an LEB128 varint (7 bits per byte, high bit = more bytes follow).
pub(crate) fn put_varint(out: &mut Vec<u8>, mut u: u64) {
    while u >= 0x80 {
        out.push((u as u8) | 0x80);
        u >>= 7;
    }
    out.push(u as u8);
}

/// Appends `v` zigzag-mapped as a varint.
pub(crate) fn put_ivarint(out: &mut Vec<u8>, v: i64) {
    put_varint(out, zigzag(v));
}

pub(crate) fn put_u32(out: &mut Vec<u8>, v: u32) {
    out.extend_from_slice(&v.to_le_bytes());
}
pub(crate) fn put_u64(out: &mut Vec<u8>, v: u64) {
    out.extend_from_slice(&v.to_le_bytes());
}
pub(crate) fn put_f64(out: &mut Vec<u8>, v: f64) {
    out.extend_from_slice(&v.to_le_bytes());
}

/// Reads a payload front to back; every read checks the remaining length, so a short or
/// malformed payload gives an error naming `what` instead of a panic.
pub(crate) struct Reader<'a> {
    data: &'a [u8],
    pos: usize,
    what: &'static str,
}

pub(crate) type Msg<T> = std::result::Result<T, CodecError>;

impl<'a> Reader<'a> {
    pub(crate) fn new(data: &'a [u8], what: &'static str) -> Self {
        Reader { data, pos: 0, what }
    }
    pub(crate) fn remaining(&self) -> usize {
        self.data.len() - self.pos
    }
    pub(crate) fn bytes(&mut self, len: usize) -> Msg<&'a [u8]> {
        if len > self.remaining() {
            return Err(CodecError::PayloadEnds {
                section: self.what,
                needed: len,
                offset: self.pos,
                left: self.remaining(),
            });
        }
        let s = &self.data[self.pos..self.pos + len];
        self.pos += len;
        Ok(s)
    }
    pub(crate) fn u8(&mut self) -> Msg<u8> {
        Ok(self.bytes(1)?[0])
    }
    pub(crate) fn u32(&mut self) -> Msg<u32> {
        Ok(u32::from_le_bytes(
            self.bytes(4)?.try_into().expect("4 bytes"),
        ))
    }
    pub(crate) fn u64(&mut self) -> Msg<u64> {
        Ok(u64::from_le_bytes(
            self.bytes(8)?.try_into().expect("8 bytes"),
        ))
    }
    /// A finite f64.
    pub(crate) fn f64(&mut self, field: &str) -> Msg<f64> {
        let v = f64::from_le_bytes(self.bytes(8)?.try_into().expect("8 bytes"));
        if !v.is_finite() {
            return Err(CodecError::NotFinite {
                section: self.what,
                field: field.to_string(),
                value: v,
            });
        }
        Ok(v)
    }
    pub(crate) fn varint(&mut self) -> Msg<u64> {
        let mut v = 0u64;
        for shift in (0..64).step_by(7) {
            let b = self.u8()?;
            let bits = (b & 0x7f) as u64;
            if shift == 63 && bits > 1 {
                break;
            }
            v |= bits << shift;
            if b & 0x80 == 0 {
                return Ok(v);
            }
        }
        Err(CodecError::Varint {
            section: self.what,
            offset: self.pos,
        })
    }
    pub(crate) fn ivarint(&mut self) -> Msg<i64> {
        Ok(unzigzag(self.varint()?))
    }
    /// A count that the rest of the payload must hold at least `min_bytes_each` bytes for: checked
    /// before anything is allocated from it.
    pub(crate) fn count(&mut self, field: &str, min_bytes_each: usize) -> Msg<usize> {
        let v = self.u64()?;
        let fits = usize::try_from(v)
            .ok()
            .filter(|&c| c.saturating_mul(min_bytes_each) <= self.remaining());
        fits.ok_or_else(|| CodecError::Count {
            section: self.what,
            field: field.to_string(),
            value: v,
            left: self.remaining(),
        })
    }
    pub(crate) fn finish(&self) -> Msg<()> {
        if self.remaining() != 0 {
            return Err(CodecError::TrailingContent {
                section: self.what,
                extra: self.remaining(),
            });
        }
        Ok(())
    }
    pub(crate) fn what(&self) -> &'static str {
        self.what
    }
}

/// A uniform grid for points: `p ≈ origin + q · step` with integer `q`, the same `step` on every
/// axis (isotropic error, at most `step / 2` per coordinate).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Grid {
    pub origin: [f64; 3],
    pub step: f64,
}

impl Grid {
    /// The grid with `2^bits − 1` steps across the largest extent of the bounding box of `points`.
    pub(crate) fn fit<'p>(points: impl Iterator<Item = &'p Point>, bits: u32) -> Grid {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in points {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        if !lo[0].is_finite() {
            return Grid {
                origin: [0.0; 3],
                step: 1.0,
            };
        }
        let extent = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max);
        let step = if extent > 0.0 {
            extent / ((1u64 << bits) - 1) as f64
        } else {
            1.0
        };
        Grid { origin: lo, step }
    }
    pub(crate) fn quantise(&self, p: &Point) -> [i64; 3] {
        std::array::from_fn(|k| ((p[k] - self.origin[k]) / self.step).round() as i64)
    }
    pub(crate) fn dequantise(&self, q: [i64; 3]) -> Point {
        std::array::from_fn(|k| self.origin[k] + q[k] as f64 * self.step)
    }
}

/// Step of a symmetric uniform quantiser with `bits` bits for values of magnitude ≤ `max_abs`.
pub(crate) fn scalar_step(max_abs: f64, bits: u32) -> f64 {
    if max_abs > 0.0 {
        max_abs / ((1u64 << (bits - 1)) - 1) as f64
    } else {
        1.0
    }
}
