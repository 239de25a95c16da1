//! `cager reconstruct` and `cager export-cages`: one mesh file per frame, or one animation file
//! (PC2 / MDD point cache with its rest mesh beside it, or GLB).

use super::{cager_inputs, check_frames_output, write_folder};
use crate::device::PhiFrom;
use crate::progress;
use anyhow::{Context, Result};
use cager::container::CagerFile;
use cager::coords::Coordinates;
use cager::io::{is_animation_file, output_times, write_animation, write_mesh};
use cager::pipeline::CageProduct;
use cager::Point;
use cager::TriMesh;
use clap::Args;
use std::collections::hash_map::{Entry, HashMap};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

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
    /// Frame rate of an animation file (MDD times, GLB keyframes, USD time codes; PC2 stores
    /// one sample per frame). Default: the input's own frame times when the file stores them, else 30.
    #[arg(long)]
    pub fps: Option<f64>,
    #[command(flatten)]
    pub device: super::ProductDeviceArgs,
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
    /// Frame rate of an animation file (MDD times, GLB keyframes, USD time codes; PC2 stores
    /// one sample per frame). Default: the input's own frame times when the file stores them, else 30.
    #[arg(long)]
    pub fps: Option<f64>,
}

pub(crate) fn check_format(f: &str) -> Result<&str> {
    match f {
        "obj" | "off" | "ply" => Ok(f),
        _ => anyhow::bail!("unknown format '{f}': expected obj, off or ply"),
    }
}

/// Writes the frames `mesh_of(k)` as one `NAME.ext` file each in `dir` (created if missing).
pub(crate) fn write_frames(
    names: &[String],
    dir: &Path,
    ext: &str,
    what: &str,
    mesh_of: &(dyn Fn(usize) -> Result<TriMesh> + Sync),
) -> Result<()> {
    let bar = progress::bar(names.len(), what, false);
    write_folder(dir, |work| {
        cager::par_map_in_order(0..names.len(), |k| {
            write_mesh(&work.join(format!("{}.{ext}", names[k])), &mesh_of(k)?)?;
            bar.inc(1);
            Ok::<(), anyhow::Error>(())
        })?;
        Ok(())
    })?;
    bar.finish_and_clear();
    outln!("wrote {} {what} files to {}", names.len(), dir.display())?;
    Ok(())
}

/// Writes the F frames `frame(k)` as one animation file on `rest` (see [`write_animation`]),
/// at `times` (F seconds).
pub(crate) fn write_animation_file(
    names: &[String],
    times: &[f64],
    path: &Path,
    rest: &TriMesh,
    what: &str,
    frame: &(dyn Fn(usize) -> cager::Result<Vec<Point>> + Sync),
) -> Result<()> {
    let bar = progress::bar(names.len(), what, false);
    let rest_path = write_animation(path, rest, names, times, frame, &|done, _| {
        bar.set_position(done as u64)
    })
    .with_context(|| format!("cannot write {}", path.display()))?;
    bar.finish_and_clear();
    outln!(
        "wrote {} frames ({what}) to {}",
        names.len(),
        path.display()
    )?;
    if let Some(r) = rest_path {
        outln!(
            "wrote the rest {what} to {}: load the point cache on it (e.g. Blender's Mesh Cache modifier)",
            r.display()
        )?;
    }
    Ok(())
}

/// The output times of F frames: every 1 / `fps` if given (positive), else the input's own
/// `stored` times, else 30 fps.
pub(crate) fn frame_times(stored: Option<&[f64]>, fps: Option<f64>, f: usize) -> Result<Vec<f64>> {
    if let Some(r) = fps {
        anyhow::ensure!(r.is_finite() && r > 0.0, "frame rate {r} must be positive");
    }
    Ok(output_times(stored, fps, f))
}

fn times_of(f: &CagerFile, fps: Option<f64>) -> Result<Vec<f64>> {
    frame_times(f.header.frame_times.as_deref(), fps, f.cages.len())
}

pub fn reconstruct(a: ReconstructArgs) -> Result<()> {
    let f = CagerFile::read(&a.file)?;
    check_frames_output(&a.output, &cager_inputs(&a.file, &f))?;
    let h = &f.header;
    let device = a.device.device;
    if let Some(k) = a.device.checked_top_k()? {
        let cages: Vec<Vec<Point>> = (0..f.cages.len()).map(|k| f.cage_f64(k)).collect();
        let (top, report) = cager::coords::TopK::for_cages(
            h.coords()?,
            &h.rest_cage,
            &h.rest_mesh.vertices,
            &cages,
            k,
        )
        .with_context(|| format!("{}: --top-k {k}", a.file.display()))?;
        eprintln!("{report}");
        return write_reconstruction(&a, &f, Box::new(top), 1);
    }
    // Mean value Φ can be computed on the GPU itself; other coordinates are uploaded. The CPU
    // multiplies one frame at a time (its bytes), the GPU a block of frames per call.
    let host_phi = match h.coords()? {
        Coordinates::MeanValue => None,
        _ => Some(h.rest_coordinates()?),
    };
    let from = match &host_phi {
        Some(phi) => PhiFrom::Host(phi.as_ref()),
        None => PhiFrom::MeanValue(&h.rest_cage, &h.rest_mesh.vertices),
    };
    let (product, per_call): (Box<dyn CageProduct>, usize) = match device.cage_product(from)? {
        Some(p) => (p, GPU_FRAMES_PER_CALL),
        None => match host_phi {
            Some(phi) => (Box::new(phi), 1),
            None => (Box::new(h.rest_coordinates()?), 1),
        },
    };
    write_reconstruction(&a, &f, product, per_call)
}

/// Writes every frame's mesh of `f`, computed by `product` `per_call` frames at a time.
fn write_reconstruction(
    a: &ReconstructArgs,
    f: &CagerFile,
    product: Box<dyn CageProduct>,
    per_call: usize,
) -> Result<()> {
    let h = &f.header;
    let blocks = Blocks {
        product: product.as_ref(),
        file: f,
        per_call,
        kept: Mutex::new(HashMap::new()),
    };
    let mesh = |k: usize| -> cager::Result<Vec<Point>> {
        blocks
            .frame(k)
            .map_err(|e| cager::Error::file(&a.file, format!("frame {k}: {e}")))
    };
    let names = &h.frame_names;
    if is_animation_file(&a.output) {
        let times = times_of(f, a.fps)?;
        return write_animation_file(names, &times, &a.output, &h.rest_mesh, "mesh", &mesh);
    }
    let ext = check_format(&a.format)?;
    write_frames(names, &a.output, ext, "mesh", &|k| {
        Ok(TriMesh::new(mesh(k)?, h.rest_mesh.faces.clone()))
    })
}

/// Frames a GPU computes per call of [`CageProduct::reconstruct`]: a call costs a submit and a
/// read-back whatever its size, and the product's 64-column blocks fill with 16 frames' xyz.
const GPU_FRAMES_PER_CALL: usize = 16;

/// The meshes of a `.cager` file's frames, computed `per_call` frames at a time and handed out
/// one by one, in any order (the writers ask for several frames in parallel): a block is kept
/// until each of its frames was handed out once.
struct Blocks<'a> {
    product: &'a dyn CageProduct,
    file: &'a CagerFile,
    per_call: usize,
    /// Block index → its meshes.
    kept: Mutex<HashMap<usize, Kept>>,
}

/// A computed block: its meshes and how many of them were handed out.
struct Kept {
    meshes: Vec<Vec<Point>>,
    handed: usize,
}

impl Blocks<'_> {
    fn frame(&self, k: usize) -> cager::Result<Vec<Point>> {
        if self.per_call == 1 {
            // Nothing to keep: frames computed in parallel, without the lock.
            let mut x = self.product.reconstruct(&[self.file.cage_f64(k)])?;
            return Ok(x.swap_remove(0));
        }
        let b = k / self.per_call;
        let mut kept = self.kept.lock().unwrap_or_else(|e| e.into_inner());
        let block = match kept.entry(b) {
            Entry::Occupied(e) => e.into_mut(),
            Entry::Vacant(e) => {
                let end = ((b + 1) * self.per_call).min(self.file.cages.len());
                let cages: Vec<Vec<Point>> = (b * self.per_call..end)
                    .map(|j| self.file.cage_f64(j))
                    .collect();
                e.insert(Kept {
                    meshes: self.product.reconstruct(&cages)?,
                    handed: 0,
                })
            }
        };
        let x = block.meshes[k - b * self.per_call].clone();
        block.handed += 1;
        if block.handed == block.meshes.len() {
            kept.remove(&b);
        }
        Ok(x)
    }
}

pub fn export_cages(a: ExportCagesArgs) -> Result<()> {
    let f = CagerFile::read(&a.file)?;
    check_frames_output(&a.output, &cager_inputs(&a.file, &f))?;
    let (names, cage) = (&f.header.frame_names, &f.header.rest_cage);
    if is_animation_file(&a.output) {
        let times = times_of(&f, a.fps)?;
        return write_animation_file(names, &times, &a.output, cage, "cage", &|k| {
            Ok(f.cage_f64(k))
        });
    }
    let ext = check_format(&a.format)?;
    write_frames(names, &a.output, ext, "cage", &|k| {
        Ok(TriMesh::new(f.cage_f64(k), cage.faces.clone()))
    })
}
