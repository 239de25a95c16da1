//! Point caches: PC2 (3ds Max / Blender "Mesh Cache", little endian) and MDD (LightWave / Blender,
//! big endian). Positions only, one sample per frame, the same points in every frame; the
//! connectivity comes from a rest mesh loaded beside the cache.
//!
//! * PC2: `"POINTCACHE2\0"`, i32 version 1, i32 point count n, f32 start frame, f32 sample
//!   interval (frames between samples, 1 = every frame), i32 sample count F, then F × n × 3 f32.
//! * MDD: i32 frame count F, i32 point count n, F f32 times (seconds), then F × n × 3 f32.
//!
//! Readers check the header counts against the file size before allocating anything and read
//! frame k by seeking (an uncompressed cache is never loaded whole); writers stream frame by frame
//! into a temporary file renamed into place at [`PointCacheWriter::finish`].

use std::fs::File;
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

use super::atomic::OutFile;
use crate::{Error, Point, Result};

const PC2_MAGIC: &[u8; 12] = b"POINTCACHE2\0";
const PC2_HEADER_LEN: u64 = 32;

/// A point-cache format, chosen by file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PointCacheFormat {
    /// `.pc2`, little endian.
    Pc2,
    /// `.mdd`, big endian.
    Mdd,
}

impl PointCacheFormat {
    /// The format of `path` from its extension (`.pc2`, `.mdd`, either optionally followed by
    /// `.gz`, any case); `None` otherwise.
    pub fn from_path(path: &Path) -> Option<PointCacheFormat> {
        let name = path.file_name()?.to_string_lossy().to_ascii_lowercase();
        let base = name.strip_suffix(".gz").unwrap_or(&name);
        if base.ends_with(".pc2") {
            Some(PointCacheFormat::Pc2)
        } else if base.ends_with(".mdd") {
            Some(PointCacheFormat::Mdd)
        } else {
            None
        }
    }

    fn name(self) -> &'static str {
        match self {
            PointCacheFormat::Pc2 => "PC2",
            PointCacheFormat::Mdd => "MDD",
        }
    }

    /// Bytes of the header (MDD: grows with the frame count).
    fn header_len(self, frames: u64) -> u64 {
        match self {
            PointCacheFormat::Pc2 => PC2_HEADER_LEN,
            PointCacheFormat::Mdd => 8 + 4 * frames,
        }
    }

    fn f32_from(self, b: [u8; 4]) -> f32 {
        match self {
            PointCacheFormat::Pc2 => f32::from_le_bytes(b),
            PointCacheFormat::Mdd => f32::from_be_bytes(b),
        }
    }

    fn f32_to(self, x: f32) -> [u8; 4] {
        match self {
            PointCacheFormat::Pc2 => x.to_le_bytes(),
            PointCacheFormat::Mdd => x.to_be_bytes(),
        }
    }
}

/// Where the samples are: the file itself (read by seeking) or, for `.gz`, the decompressed bytes.
#[derive(Clone, Debug)]
enum Data {
    File,
    Memory(Vec<u8>),
}

/// An opened point cache; frames are read on demand by [`PointCache::read_frame`].
///
/// * `points`  n, points per frame
/// * `frames`  F, number of samples
/// * `times`   F sample times in seconds for MDD; for PC2 `start_frame + k * sample_interval`
///   in frames (PC2 stores no frame rate)
///
/// `Sync`: frames can be read from several threads at once (each read opens its own handle).
#[derive(Clone, Debug)]
pub struct PointCache {
    path: PathBuf,
    format: PointCacheFormat,
    pub points: usize,
    pub frames: usize,
    pub times: Vec<f64>,
    /// Byte offset of frame 0's samples.
    data_offset: u64,
    data: Data,
}

impl PointCache {
    /// Opens a `.pc2` / `.mdd` file (optionally `.gz`, detected by its magic bytes) and checks its
    /// header: version, counts, and that the file holds exactly header + F × n × 12 bytes,
    /// before anything is allocated from the counts. Samples are checked when read.
    pub fn open(path: &Path) -> Result<PointCache> {
        let format = PointCacheFormat::from_path(path).ok_or_else(|| {
            Error::file(
                path,
                "unknown point cache extension: expected .pc2 or .mdd, optionally followed by .gz",
            )
        })?;
        let mut file = File::open(path).map_err(|e| Error::io(path, e))?;
        let mut magic = [0u8; 2];
        let n = read_up_to(&mut file, &mut magic).map_err(|e| Error::io(path, e))?;
        let data = if super::is_gzip(&magic[..n]) {
            let raw = std::fs::read(path).map_err(|e| Error::io(path, e))?;
            Data::Memory(super::gunzip(&raw, path)?)
        } else {
            Data::File
        };
        let file_len = match &data {
            Data::File => file.metadata().map_err(|e| Error::io(path, e))?.len(),
            Data::Memory(b) => b.len() as u64,
        };
        PointCache::from_data(path, format, data, file_len)
    }

    /// Parses an uncompressed point cache held in memory, as [`PointCache::open`] does a file;
    /// `name` only names it in errors.
    pub fn from_bytes(bytes: Vec<u8>, format: PointCacheFormat, name: &Path) -> Result<PointCache> {
        let len = bytes.len() as u64;
        PointCache::from_data(name, format, Data::Memory(bytes), len)
    }

    /// Checks the header of `data` (`file_len` bytes) and reads the frame times.
    fn from_data(
        path: &Path,
        format: PointCacheFormat,
        data: Data,
        file_len: u64,
    ) -> Result<PointCache> {
        let mut cache = PointCache {
            path: path.to_path_buf(),
            format,
            points: 0,
            frames: 0,
            times: Vec::new(),
            data_offset: 0,
            data,
        };
        let head_len = match format {
            PointCacheFormat::Pc2 => PC2_HEADER_LEN,
            PointCacheFormat::Mdd => 8,
        };
        if file_len < head_len {
            return Err(cache.err(format!(
                "truncated: {file_len} bytes, the {} header alone has {head_len}",
                format.name()
            )));
        }
        let head = cache.read_at(0, head_len as usize)?;
        let i32_at = |i: usize| {
            let b = [head[i], head[i + 1], head[i + 2], head[i + 3]];
            match format {
                PointCacheFormat::Pc2 => i32::from_le_bytes(b),
                PointCacheFormat::Mdd => i32::from_be_bytes(b),
            }
        };
        let f32_at = |i: usize| format.f32_from([head[i], head[i + 1], head[i + 2], head[i + 3]]);
        let (points, frames, start, step) = match format {
            PointCacheFormat::Pc2 => {
                if &head[..12] != PC2_MAGIC {
                    return Err(cache.err(format!(
                        "not a PC2 file: magic is {:?}, expected \"POINTCACHE2\\0\"",
                        String::from_utf8_lossy(&head[..12])
                    )));
                }
                if i32_at(12) != 1 {
                    return Err(cache.err(format!(
                        "unsupported PC2 version {}, expected 1",
                        i32_at(12)
                    )));
                }
                let (start, step) = (f32_at(20), f32_at(24));
                if !start.is_finite() || !step.is_finite() {
                    return Err(cache.err(format!(
                        "non-finite start frame {start} or sample interval {step} in the PC2 header"
                    )));
                }
                (i32_at(16), i32_at(28), f64::from(start), f64::from(step))
            }
            PointCacheFormat::Mdd => (i32_at(4), i32_at(0), 0.0, 0.0),
        };
        let (points, frames) = match (usize::try_from(points), usize::try_from(frames)) {
            (Ok(p), Ok(f)) if p > 0 && f > 0 => (p, f),
            _ => {
                return Err(cache.err(format!(
                "the {} header declares {points} points and {frames} frames; both must be positive",
                format.name()
            )))
            }
        };
        // Counts are below 2^31 each: the products fit u128.
        let expected =
            u128::from(format.header_len(frames as u64)) + frames as u128 * points as u128 * 12;
        // Blender's exporters before 2.8 wrote one rest frame before the F frames without
        // counting it in the header: accept that layout and skip the rest frame.
        let legacy_rest = format == PointCacheFormat::Mdd
            && u128::from(file_len) == expected + points as u128 * 12;
        if u128::from(file_len) != expected && !legacy_rest {
            return Err(cache.err(format!(
                "{} the header's {frames} frames × {points} points need {expected} bytes, the file has {file_len}",
                if u128::from(file_len) < expected { "truncated:" } else { "wrong counts:" }
            )));
        }
        cache.points = points;
        cache.frames = frames;
        cache.data_offset =
            format.header_len(frames as u64) + if legacy_rest { points as u64 * 12 } else { 0 };
        cache.times = match format {
            PointCacheFormat::Pc2 => (0..frames).map(|k| start + k as f64 * step).collect(),
            PointCacheFormat::Mdd => {
                let t = cache.read_at(8, 4 * frames)?;
                let mut times = Vec::with_capacity(frames);
                for (k, c) in t.chunks_exact(4).enumerate() {
                    let x = format.f32_from([c[0], c[1], c[2], c[3]]);
                    if !x.is_finite() {
                        return Err(cache.err(format!("time of frame {k} is not finite ({x})")));
                    }
                    times.push(f64::from(x));
                }
                times
            }
        };
        Ok(cache)
    }

    /// The file's format.
    pub fn format(&self) -> PointCacheFormat {
        self.format
    }

    /// The file it was opened from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Positions of frame `k`: n by 3. Errors if `k >= frames` or a coordinate is not finite
    /// (naming the frame and the point).
    pub fn read_frame(&self, k: usize) -> Result<Vec<Point>> {
        if k >= self.frames {
            return Err(self.err(format!(
                "frame {k} out of range: the cache has {} frames",
                self.frames
            )));
        }
        let offset = self.data_offset + (k * self.points * 12) as u64;
        let bytes = self.read_at(offset, self.points * 12)?;
        let mut out = Vec::with_capacity(self.points);
        for (i, c) in bytes.chunks_exact(12).enumerate() {
            let p = [0, 4, 8].map(|j| self.format.f32_from([c[j], c[j + 1], c[j + 2], c[j + 3]]));
            if !p.iter().all(|x| x.is_finite()) {
                return Err(self.err(format!("frame {k}, point {i}: non-finite coordinate {p:?}")));
            }
            out.push(p.map(f64::from));
        }
        Ok(out)
    }

    fn err(&self, msg: String) -> Error {
        Error::file(
            &self.path,
            format!("{} point cache: {msg}", self.format.name()),
        )
    }

    /// `len` bytes at `offset` (of the file, opened anew, or of the bytes in memory).
    fn read_at(&self, offset: u64, len: usize) -> Result<Vec<u8>> {
        match &self.data {
            Data::Memory(b) => {
                let o = offset as usize;
                b.get(o..o.saturating_add(len))
                    .map(<[u8]>::to_vec)
                    .ok_or_else(|| {
                        self.err(format!("truncated: no {len} bytes at offset {offset}"))
                    })
            }
            Data::File => {
                let mut file = File::open(&self.path).map_err(|e| Error::io(&self.path, e))?;
                let mut buf = vec![0u8; len];
                file.seek(SeekFrom::Start(offset))
                    .and_then(|_| file.read_exact(&mut buf))
                    .map_err(|e| Error::io(&self.path, e))?;
                Ok(buf)
            }
        }
    }
}

/// Fills as much of `buf` as the reader has; returns the bytes read.
pub(crate) fn read_up_to(r: &mut impl Read, buf: &mut [u8]) -> std::io::Result<usize> {
    let mut n = 0;
    while n < buf.len() {
        match r.read(&mut buf[n..])? {
            0 => break,
            m => n += m,
        }
    }
    Ok(n)
}

/// Streaming point-cache writer: the header is written first (F and n are fixed up front), then
/// one frame per [`PointCacheWriter::push_frame`]; the file appears atomically at
/// [`PointCacheWriter::finish`] (dropping the writer earlier leaves no file behind).
pub struct PointCacheWriter {
    out: OutFile,
    path: PathBuf,
    format: PointCacheFormat,
    points: usize,
    frames: usize,
    pushed: usize,
    buf: Vec<u8>,
}

impl PointCacheWriter {
    /// Starts writing `path` (format from its extension, `.gz` compresses).
    ///
    /// * `points`  n, points per frame
    /// * `frames`  F, frames that will be pushed
    /// * `fps`     frame rate: MDD stores times k / fps; PC2 stores start frame 0 and sample
    ///   interval 1 (one sample per scene frame: the scene's frame rate sets the speed)
    pub fn create(path: &Path, points: usize, frames: usize, fps: f64) -> Result<PointCacheWriter> {
        if !(fps.is_finite() && fps > 0.0) {
            return Err(Error::file(
                path,
                format!("cannot write: frame rate {fps} must be positive"),
            ));
        }
        Self::create_timed(path, points, &super::uniform_times(frames, fps))
    }

    /// As [`PointCacheWriter::create`] with one time per frame (seconds, increasing): MDD stores
    /// them; PC2 stores start frame 0 and sample interval 1 as before.
    pub fn create_timed(path: &Path, points: usize, times: &[f64]) -> Result<PointCacheWriter> {
        let format = PointCacheFormat::from_path(path).ok_or_else(|| {
            Error::file(
                path,
                "unknown point cache extension: expected .pc2 or .mdd, optionally followed by .gz",
            )
        })?;
        Self::with_format(path, format, points, times)
    }

    /// As [`PointCacheWriter::create_timed`], in `format` whatever the extension (`.gz` still
    /// compresses).
    pub fn with_format(
        path: &Path,
        format: PointCacheFormat,
        points: usize,
        times: &[f64],
    ) -> Result<PointCacheWriter> {
        let frames = times.len();
        let invalid = |m: String| Error::file(path, format!("cannot write: {m}"));
        let (n32, f32_) = match (i32::try_from(points), i32::try_from(frames)) {
            (Ok(a), Ok(b)) if a > 0 && b > 0 => (a, b),
            _ => {
                return Err(invalid(format!(
                    "{points} points × {frames} frames: both must be positive and fit the header's i32 fields"
                )))
            }
        };
        super::check_times(times).map_err(invalid)?;
        let gz = path.to_string_lossy().to_ascii_lowercase().ends_with(".gz");
        let mut out = OutFile::create(path, gz)?;
        let mut head = Vec::new();
        match format {
            PointCacheFormat::Pc2 => {
                head.extend_from_slice(PC2_MAGIC);
                head.extend_from_slice(&1i32.to_le_bytes());
                head.extend_from_slice(&n32.to_le_bytes());
                head.extend_from_slice(&0f32.to_le_bytes());
                head.extend_from_slice(&1f32.to_le_bytes());
                head.extend_from_slice(&f32_.to_le_bytes());
            }
            PointCacheFormat::Mdd => {
                head.extend_from_slice(&f32_.to_be_bytes());
                head.extend_from_slice(&n32.to_be_bytes());
                for &t in times {
                    head.extend_from_slice(&(t as f32).to_be_bytes());
                }
            }
        }
        out.write_all(&head).map_err(|e| Error::io(path, e))?;
        Ok(PointCacheWriter {
            out,
            path: path.to_path_buf(),
            format,
            points,
            frames,
            pushed: 0,
            buf: Vec::with_capacity(points * 12),
        })
    }

    /// Appends the next frame: n points, stored as f32. Errors, writing nothing, on a wrong point
    /// count, a coordinate that is not a finite f32, or a frame beyond F.
    pub fn push_frame(&mut self, points: &[Point]) -> Result<()> {
        let k = self.pushed;
        let invalid = |m: String| Error::file(&self.path, format!("cannot write: {m}"));
        if k >= self.frames {
            return Err(invalid(format!(
                "all {} frames were already written",
                self.frames
            )));
        }
        if points.len() != self.points {
            return Err(invalid(format!(
                "frame {k} has {} points, the cache has {}",
                points.len(),
                self.points
            )));
        }
        self.buf.clear();
        for (i, p) in points.iter().enumerate() {
            for &c in p {
                let s = c as f32;
                if !s.is_finite() {
                    return Err(invalid(format!(
                        "frame {k}, point {i}: coordinate {c} is not a finite f32"
                    )));
                }
                self.buf.extend_from_slice(&self.format.f32_to(s));
            }
        }
        self.out
            .write_all(&self.buf)
            .map_err(|e| Error::io(&self.path, e))?;
        self.pushed += 1;
        Ok(())
    }

    /// Commits the file. Errors, leaving no file, if fewer than F frames were pushed.
    pub fn finish(self) -> Result<()> {
        if self.pushed != self.frames {
            return Err(Error::file(
                &self.path,
                format!(
                    "cannot write: only {} of the {} frames were written",
                    self.pushed, self.frames
                ),
            ));
        }
        self.out.commit()
    }
}

/// Writes a whole sequence as a point cache (see [`PointCacheWriter`]).
///
/// * `path`    `.pc2` / `.mdd`, optionally `.gz`
/// * `frames`  F by n by 3 positions
/// * `fps`     frame rate (MDD times)
pub fn write_point_cache(path: &Path, frames: &[Vec<Point>], fps: f64) -> Result<()> {
    let n = frames.first().map_or(0, Vec::len);
    let mut w = PointCacheWriter::create(path, n, frames.len(), fps)?;
    for f in frames {
        w.push_frame(f)?;
    }
    w.finish()
}
