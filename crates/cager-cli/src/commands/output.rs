//! `cager reconstruct` and `cager export-cages`: one mesh file per frame.

use crate::progress;
use anyhow::{Context, Result};
use cager::container::CagerFile;
use cager::fit::apply_cage;
use cager::io::write_mesh;
use cager::TriMesh;
use clap::Args;
use rayon::prelude::*;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct ReconstructArgs {
    /// The .cager file.
    pub file: PathBuf,
    /// Output folder (created if missing).
    #[arg(short, long)]
    pub output: PathBuf,
    /// File format of each frame: obj, off or ply.
    #[arg(long, default_value = "obj")]
    pub format: String,
}

#[derive(Args, Debug)]
pub struct ExportCagesArgs {
    /// The .cager file.
    pub file: PathBuf,
    /// Output folder (created if missing).
    #[arg(short, long)]
    pub output: PathBuf,
    /// File format of each cage: obj, off or ply.
    #[arg(long, default_value = "obj")]
    pub format: String,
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
    names.par_iter().enumerate().try_for_each(|(k, name)| {
        write_mesh(&dir.join(format!("{name}.{ext}")), &mesh_of(k))?;
        bar.inc(1);
        Ok::<(), anyhow::Error>(())
    })?;
    bar.finish_and_clear();
    println!("wrote {} {what} files to {}", names.len(), dir.display());
    Ok(())
}

pub fn reconstruct(a: ReconstructArgs) -> Result<()> {
    let ext = check_format(&a.format)?;
    let f = CagerFile::read(&a.file)?;
    let h = &f.header;
    let phi = h.rest_coordinates()?;
    write_frames(&f, &a.output, ext, "mesh", &|k| {
        TriMesh::new(
            apply_cage(phi.as_ref(), &f.cage_f64(k)),
            h.rest_mesh.faces.clone(),
        )
    })
}

pub fn export_cages(a: ExportCagesArgs) -> Result<()> {
    let ext = check_format(&a.format)?;
    let f = CagerFile::read(&a.file)?;
    write_frames(&f, &a.output, ext, "cage", &|k| {
        TriMesh::new(f.cage_f64(k), f.header.rest_cage.faces.clone())
    })
}
