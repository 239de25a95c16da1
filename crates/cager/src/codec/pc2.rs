//! Writing decoded frames: one OBJ per frame, or one Blender point cache (PC2) file.

use super::decode::Decoder;
use crate::io::{atomic_write, CoordPrecision, ObjFrameWriter, PointCacheFormat, PointCacheWriter};
use crate::{Error, Result};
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
    // More writers than cores: each file ends in an fsync that waits on the disk, not the CPU,
    // and concurrent fsyncs share journal commits.
    let writers = rayon::ThreadPoolBuilder::new()
        .num_threads(super::BLOCK)
        .build()
        .map_err(|e| Error::Invalid(format!("cannot start the OBJ writer threads: {e}")))?;
    for b in 0..decoder.block_count() {
        let block = decoder.decode_block(b)?;
        writers.install(|| {
            crate::par_map_in_order(0..block.len(), |i| {
                let k = b * super::BLOCK + i;
                let path = dir.join(format!("{}.obj", decoder.frame_name(k)));
                atomic_write(&path, |w| obj.write(w, &block[i]))
            })
        })?;
        progress((b * super::BLOCK + block.len()).min(frames), frames);
    }
    Ok(frames)
}

/// Writes every frame of `decoder` into one PC2 file (Blender's point cache), atomically, a block
/// at a time (see [`PointCacheWriter`]: start frame 0, one sample per frame).
pub fn write_pc2(
    decoder: &Decoder,
    path: &Path,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<()> {
    let frames = decoder.frame_count();
    let mut w = PointCacheWriter::with_format(
        path,
        PointCacheFormat::Pc2,
        decoder.vertex_count(),
        &crate::io::uniform_times(frames, 30.0),
    )?;
    for b in 0..decoder.block_count() {
        let block = decoder.decode_block(b)?;
        for x in &block {
            w.push_frame(x)?;
        }
        progress((b * super::BLOCK + block.len()).min(frames), frames);
    }
    w.finish()
}
