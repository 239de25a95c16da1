//! `cager reconstruct` and `cager export-cages`: one mesh file per frame, or one animation file
//! (PC2 / MDD point cache with its rest mesh beside it, or GLB).

use crate::progress;
use anyhow::{Context, Result};
use cager::container::CagerFile;
use cager::fit::apply_cage;
use cager::io::{is_animation_file, write_animation, write_mesh};
use cager::Point;
use cager::TriMesh;
use clap::Args;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct ReconstructArgs {
    /// The .cager file.
    pub file: PathBuf,
    /// Output folder (created if missing), or one animation file chosen by its extension:
    /// .pc2 / .mdd (point cache, the rest mesh written beside it as `<name>.rest.obj`) or .glb
    /// (morph-target animation), each optionally .gz, or .usda (time-sampled points).
    #[arg(short, long)]
    pub output: PathBuf,
    /// File format of each frame in a folder: obj, off or ply.
    #[arg(long, default_value = "obj")]
    pub format: String,
    /// Frame rate of an animation file (MDD times, GLB keyframes, USD time codes; PC2 stores one
    /// sample per frame).
    #[arg(long, default_value_t = 30.0)]
    pub fps: f64,
}

#[derive(Args, Debug)]
pub struct ExportCagesArgs {
    /// The .cager file.
    pub file: PathBuf,
    /// Output folder (created if missing), or one animation file chosen by its extension:
    /// .pc2 / .mdd (point cache, the rest cage written beside it as `<name>.rest.obj`) or .glb
    /// (morph-target animation), each optionally .gz, or .usda (time-sampled points).
    #[arg(short, long)]
    pub output: PathBuf,
    /// File format of each cage in a folder: obj, off or ply.
    #[arg(long, default_value = "obj")]
    pub format: String,
    /// Frame rate of an animation file (MDD times, GLB keyframes, USD time codes; PC2 stores one
    /// sample per frame).
    #[arg(long, default_value_t = 30.0)]
    pub fps: f64,
}

fn check_format(f: &str) -> Result<&str> {
    match f {
        "obj" | "off" | "ply" => Ok(f),
        _ => anyhow::bail!("unknown format '{f}': expected obj, off or ply"),
    }
}

fn write_frames(
    file: &CagerFile,
    dir: &Path,
    ext: &str,
    what: &str,
    mesh_of: &(dyn Fn(usize) -> TriMesh + Sync),
) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let names = &file.header.frame_names;
    let bar = progress::bar(names.len(), what, false);
    cager::par_map_in_order(0..names.len(), |k| {
        write_mesh(&dir.join(format!("{}.{ext}", names[k])), &mesh_of(k))?;
        bar.inc(1);
        Ok::<(), anyhow::Error>(())
    })?;
    bar.finish_and_clear();
    println!("wrote {} {what} files to {}", names.len(), dir.display());
    Ok(())
}

/// Writes the F frames `frame(k)` as one animation file on `rest` (see [`write_animation`]).
fn write_animation_file(
    file: &CagerFile,
    path: &Path,
    rest: &TriMesh,
    fps: f64,
    what: &str,
    frame: &(dyn Fn(usize) -> Vec<Point> + Sync),
) -> Result<()> {
    let names = &file.header.frame_names;
    let bar = progress::bar(names.len(), what, false);
    let rest_path = write_animation(path, rest, names, fps, &|k| Ok(frame(k)), &|done, _| {
        bar.set_position(done as u64)
    })
    .with_context(|| format!("cannot write {}", path.display()))?;
    bar.finish_and_clear();
    println!(
        "wrote {} frames ({what}) to {}",
        names.len(),
        path.display()
    );
    if let Some(r) = rest_path {
        println!(
            "wrote the rest {what} to {}: load the point cache on it (e.g. Blender's Mesh Cache modifier)",
            r.display()
        );
    }
    Ok(())
}

pub fn reconstruct(a: ReconstructArgs) -> Result<()> {
    let f = CagerFile::read(&a.file)?;
    let h = &f.header;
    let phi = h.rest_coordinates()?;
    if is_animation_file(&a.output) {
        return write_animation_file(&f, &a.output, &h.rest_mesh, a.fps, "mesh", &|k| {
            apply_cage(phi.as_ref(), &f.cage_f64(k))
        });
    }
    let ext = check_format(&a.format)?;
    write_frames(&f, &a.output, ext, "mesh", &|k| {
        TriMesh::new(
            apply_cage(phi.as_ref(), &f.cage_f64(k)),
            h.rest_mesh.faces.clone(),
        )
    })
}

pub fn export_cages(a: ExportCagesArgs) -> Result<()> {
    let f = CagerFile::read(&a.file)?;
    if is_animation_file(&a.output) {
        return write_animation_file(&f, &a.output, &f.header.rest_cage, a.fps, "cage", &|k| {
            f.cage_f64(k)
        });
    }
    let ext = check_format(&a.format)?;
    write_frames(&f, &a.output, ext, "cage", &|k| {
        TriMesh::new(f.cage_f64(k), f.header.rest_cage.faces.clone())
    })
}
