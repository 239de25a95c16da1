//! `cager convert`: any animation cager reads to any it writes (a mesh folder or one file),
//! keeping the frames' vertex order and times.

use super::output::{check_format, frame_times, write_animation_file, write_frames};
use super::{check_frames_output, open_frames_with, FrameInputArgs};
use anyhow::{Context, Result};
use cager::io::is_animation_file;
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct ConvertArgs {
    /// The input: a folder of meshes, mesh files, an MD2, a point cache (.pc2 / .mdd, with
    /// --mesh) or any animation file `fit` reads (glTF, ...).
    #[arg(required = true, num_args = 1..)]
    pub input: Vec<PathBuf>,
    #[command(flatten)]
    pub frames: FrameInputArgs,
    /// Output folder (one mesh file per frame, created if missing), or one animation file chosen
    /// by its extension (.pc2 / .mdd with the rest mesh beside it, .glb, ...).
    #[arg(short, long)]
    pub output: PathBuf,
    /// File format of each frame in a folder: obj, off or ply.
    #[arg(long, default_value = "obj")]
    pub format: String,
    /// Frame times of the output at this rate (default: the input's own times, else 30 fps).
    #[arg(long)]
    pub output_fps: Option<f64>,
    /// Index of the frame whose mesh a point cache or GLB output is written on.
    #[arg(long, default_value_t = 0)]
    pub rest: usize,
}

pub fn run(a: ConvertArgs) -> Result<()> {
    let mut inputs = a.input.clone();
    inputs.extend(a.frames.mesh.clone());
    check_frames_output(&a.output, &inputs)?;
    let source = open_frames_with(&a.input, &a.frames.options())?;
    let names: Vec<String> = (0..source.len()).map(|k| source.frame_name(k)).collect();
    let frame = |k: usize| source.read_frame(k);
    if is_animation_file(&a.output) {
        anyhow::ensure!(
            a.rest < source.len(),
            "--rest {} is past the last frame ({} frames)",
            a.rest,
            source.len()
        );
        let rest = source
            .read_frame(a.rest)
            .with_context(|| format!("cannot read the rest frame {}", a.rest))?;
        let times = frame_times(source.times().as_deref(), a.output_fps, names.len())?;
        return write_animation_file(&names, &times, &a.output, &rest, "frame", &|k| {
            Ok(frame(k)?.vertices)
        });
    }
    let ext = check_format(&a.format)?;
    write_frames(&names, &a.output, ext, "frame", &|k| Ok(frame(k)?))
}
