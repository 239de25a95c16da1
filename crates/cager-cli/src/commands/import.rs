//! `cager import-cages`: a cage animation edited in another tool (exported by `export-cages`)
//! back into a `.cager` file, with what changed.

use super::{check_output, print_json};
use anyhow::{Context, Result};
use cager::container::CagerFile;
use cager::edit::{edited_file, imported_cages};
use cager::io::{FrameOptions, FrameSource, PointCache, PointCacheFormat};
use cager::Point;
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct ImportCagesArgs {
    /// The .cager file the cages were exported from (never overwritten).
    pub file: PathBuf,
    /// The edited cage animation: a folder of cage meshes, a .pc2 / .mdd point cache, or any
    /// animation file `fit` reads (.glb, ...): same vertices in the same order, every frame.
    #[arg(long)]
    pub cages: PathBuf,
    /// The new .cager file.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Print what changed as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: ImportCagesArgs) -> Result<()> {
    check_output(
        &a.output,
        cager::io::OutputKind::File,
        &[a.file.clone(), a.cages.clone()],
    )?;
    let original = CagerFile::read(&a.file)?;
    let (frames, faces) = read_cages(&a.cages)
        .with_context(|| format!("cannot read the cages {}", a.cages.display()))?;
    let cages = imported_cages(&original, &frames, faces.as_deref(), &a.cages)?;
    let (edited, stats) = edited_file(&original, cages, &a.file);
    edited.write(&a.output)?;
    let frames_changed = &edited.summary["edited_frames"];
    if a.json {
        return print_json(&serde_json::json!({
            "output": a.output.display().to_string(),
            "changed_frames": stats.frames,
            "changed_cage_vertices": stats.vertices,
            "edited_frames": frames_changed,
        }));
    }
    outln!(
        "wrote {}: {} of {} frames and {} of {} cage vertices changed",
        a.output.display(),
        stats.frames,
        edited.cages.len(),
        stats.vertices,
        edited.header.rest_cage.vertices.len()
    )?;
    Ok(())
}

/// Every frame's cage positions, and the triangles when the format stores them.
type Cages = (Vec<Vec<Point>>, Option<Vec<[usize; 3]>>);

/// The cage frames of `path`: a point cache needs no rest mesh here (the fit has the cage's
/// topology), any other animation is read as frames.
fn read_cages(path: &std::path::Path) -> Result<Cages> {
    if PointCacheFormat::from_path(path).is_some() && !path.is_dir() {
        let cache = PointCache::open(path)?;
        let frames = (0..cache.frames)
            .map(|k| cache.read_frame(k))
            .collect::<cager::Result<_>>()?;
        return Ok((frames, None));
    }
    let source = FrameSource::open_with(path, &FrameOptions::default())?;
    let faces = source.read_frame(0)?.faces;
    let frames = cager::par_map_in_order(0..source.len(), |k| {
        source.read_frame(k).map(|m| m.vertices)
    })?;
    Ok((frames, Some(faces)))
}
