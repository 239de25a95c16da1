//! Writing decoded frames: one OBJ per frame, or one Blender point cache (PC2) file.

use super::decode::Decoder;
use crate::io::{atomic_write, CoordPrecision, ObjFrameWriter};
use crate::{Error, Result};
use rayon::prelude::*;
use std::path::Path;

/// Writes every frame of `decoder` as `dir/<frame name>.obj` (created if missing), each file
/// atomically, a block at a time (memory does not grow with F).
///
/// Coordinates are written at f32 round-trip precision: decoded positions carry the codec's
/// error (1e-3 of the diagonal and more), so f64 digits would only double the text.
///
/// * `progress`  called with (frames written, F)
///
/// Returns the number of files written.
pub fn write_obj_frames(
    decoder: &Decoder,
    dir: &Path,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<usize> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let frames = decoder.frame_count();
    let obj = ObjFrameWriter::new(decoder.vertex_count(), decoder.faces(), CoordPrecision::F32)
        .map_err(|e| Error::io(dir, e))?;
    for b in 0..decoder.block_count() {
        let block = decoder.decode_block(b);
        block.par_iter().enumerate().try_for_each(|(i, x)| {
            let k = b * super::BLOCK + i;
            let path = dir.join(format!("{}.obj", decoder.frame_name(k)));
            atomic_write(&path, |w| obj.write(w, x))
        })?;
        progress((b * super::BLOCK + block.len()).min(frames), frames);
    }
    Ok(frames)
}

/// Writes every frame of `decoder` into one PC2 file (Blender's point cache), atomically.
///
/// Layout (little endian): `"POINTCACHE2\0"`, i32 version 1, i32 point count n, f32 start frame
/// (0), f32 sample rate (1), i32 sample count F, then F × n × 3 f32 (x, y, z per point per sample).
pub fn write_pc2(
    decoder: &Decoder,
    path: &Path,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<()> {
    let n = decoder.vertex_count();
    let frames = decoder.frame_count();
    let (n32, f32_) = match (i32::try_from(n), i32::try_from(frames)) {
        (Ok(a), Ok(b)) => (a, b),
        _ => {
            return Err(Error::Invalid(format!(
                "{}: {n} points × {frames} samples do not fit the PC2 header's i32 fields",
                path.display()
            )))
        }
    };
    atomic_write(path, |w| {
        w.write_all(b"POINTCACHE2\0")?;
        w.write_all(&1i32.to_le_bytes())?;
        w.write_all(&n32.to_le_bytes())?;
        w.write_all(&0f32.to_le_bytes())?;
        w.write_all(&1f32.to_le_bytes())?;
        w.write_all(&f32_.to_le_bytes())?;
        let mut buf = Vec::with_capacity(12 * n);
        for b in 0..decoder.block_count() {
            let block = decoder.decode_block(b);
            for x in &block {
                buf.clear();
                for p in x {
                    for &c in p {
                        buf.extend_from_slice(&(c as f32).to_le_bytes());
                    }
                }
                w.write_all(&buf)?;
            }
            progress((b * super::BLOCK + block.len()).min(frames), frames);
        }
        Ok(())
    })
}
