//! One module per subcommand; shared argument groups live here.

pub mod cage;
pub mod codec;
pub mod convert;
pub mod coords;
pub mod demo;
pub mod fit;
pub mod import;
pub mod info;
pub mod interp;
pub mod output;
pub mod report;
pub mod transfer;
#[cfg(feature = "viewer")]
pub mod view;

use anyhow::{Context, Result};
use cager::coords::Coordinates;
use cager::fit::{FitFactor, FitOptions, FitRows, DEFAULT_PRIOR_WEIGHT};
use cager::io::{
    is_animation_file, rest_mesh_path, FolderOutput, FrameOptions, FrameSource, OutputKind,
    PointCacheFormat, INCOMPLETE_MARKER,
};
use cager::laplacian::LaplacianKind;
use cager::pipeline::SequenceOptions;
use cager::smooth::SmoothingRule;
use clap::Args;
use std::path::{Path, PathBuf};

/// Solver options shared by `fit` and `demo`.
#[derive(Args, Clone, Debug)]
pub struct SolverArgs {
    /// Relative singular-value cut: directions with σ_i/σ_1 >= TAU are fixed by the data,
    /// the others by the Laplacian prior.
    #[arg(long, default_value_t = FitOptions::default().tau)]
    pub tau: f64,
    /// Laplacian of the prior: uniform or cotangent.
    #[arg(long, default_value = "uniform")]
    pub laplacian: LaplacianKind,
    /// Weight of the pull toward the previous cage on the regularised directions (0: off).
    #[arg(long, default_value_t = FitOptions::default().temporal)]
    pub temporal: f64,
    /// Rows fitted by the data term: handles (square maxvol), rect:K (K rows, rectangular
    /// maxvol) or all (every vertex).
    #[arg(long, default_value_t = FitOptions::default().rows)]
    pub rows: FitRows,
    /// Maxvol stops when every coefficient is at most 1 + DELTA.
    #[arg(long, default_value_t = FitOptions::default().maxvol_delta)]
    pub maxvol_delta: f64,
    /// Rotation-aware prior: re-solve the regularised directions this many times with the rest
    /// cage's Laplacian coordinates rotated by the fitted local rotations (0: linear prior).
    #[arg(long, default_value_t = FitOptions::default().rotation_iterations)]
    pub rotation_iterations: usize,
    /// Weight of the prior against the data on the regularised directions (1: equal strength
    /// at the cut).
    #[arg(long, default_value_t = DEFAULT_PRIOR_WEIGHT)]
    pub prior_weight: f64,
    /// Temporal smoothing of the regularised directions over the whole sequence (0: off):
    /// larger gives a steadier cage for a little more error (a banded solve per direction).
    #[arg(long, default_value_t = FitOptions::default().smoothing)]
    pub smoothing: f64,
    /// Frames of look-ahead of the temporal smoother (a cage is final this many frames later).
    #[arg(long, default_value_t = FitOptions::default().smoothing_lag)]
    pub smoothing_lag: usize,
    /// How --smoothing sets the strength: fixed (λ = S·σ₁²) or estimated (S times each
    /// direction's noise-to-roughness ratio, read from the sequence).
    #[arg(long, default_value_t = FitOptions::default().smoothing_rule)]
    pub smoothing_rule: SmoothingRule,
    /// The paper's hard split: the prior alone fixes the regularised directions (ignores
    /// --prior-weight).
    #[arg(long)]
    pub hard_split: bool,
    /// The all-rows fit's data term: dense (K, n × m, from Φ's thin SVD), compact (G, m × m,
    /// with Φ: a fraction of the memory, equal to rounding) or auto (compact from 2^26 Φ
    /// entries, dense below).
    #[arg(long, default_value_t = FitFactor::Auto)]
    pub factor: FitFactor,
    /// Index of the rest frame.
    #[arg(long, default_value_t = 0)]
    pub rest: usize,
    /// Make rest-mesh vertices outside the cage an error instead of a warning.
    #[arg(long)]
    pub strict: bool,
    /// Fit even when most rest-mesh vertices lie outside the cage (refused by default: that
    /// is usually the cage of another mesh, and Φ is then nearly singular).
    #[arg(long)]
    pub allow_outside: bool,
    #[command(flatten)]
    pub coords: CoordinatesArgs,
    #[command(flatten)]
    pub device: DeviceArgs,
}

/// The cage coordinates of Φ, taken by every command that computes Φ from a cage.
#[derive(Args, Clone, Debug, Default)]
pub struct CoordinatesArgs {
    /// Cage coordinates of Φ: mvc (mean value; smooth, linearly precise, also outside the cage)
    /// or harmonic (non-negative and interior-local; a Laplace solve on a grid) [default: mvc].
    #[arg(long = "coords", value_name = "KIND", value_parser = ["mvc", "harmonic"])]
    pub coords: Option<String>,
    /// Harmonic coordinates: grid cells along the longest side of the cage's bounding box.
    #[arg(
        long = "coords-resolution",
        value_name = "CELLS",
        value_parser = clap::value_parser!(u64).range(
            cager::coords::MIN_RESOLUTION as u64..=cager::coords::MAX_RESOLUTION as u64
        ),
        default_value_t = cager::coords::DEFAULT_RESOLUTION as u64,
    )]
    pub resolution: u64,
}

/// Where Φ is computed, taken by the commands that compute mean value coordinates of a mesh.
#[derive(Args, Clone, Debug, Default)]
pub struct DeviceArgs {
    /// Where mean value coordinates are computed: cpu (f64, the reference), gpu (f32; needs a
    /// binary built with the gpu feature and a GPU) or auto (a hardware GPU when there is one).
    #[arg(long, value_enum, default_value_t = crate::device::Device::Cpu)]
    pub device: crate::device::Device,
}

/// Where `reconstruct` and `decompress` compute their meshes Φ C.
#[derive(Args, Clone, Debug, Default)]
pub struct ProductDeviceArgs {
    /// Where the meshes Φ C are computed: cpu (f64, the reference), gpu (f32, within about
    /// 1e-5 of the mesh's diagonal; mean value Φ is computed there too; needs a binary built
    /// with the gpu feature and a GPU) or auto (a hardware GPU when there is one).
    #[arg(long, value_enum, default_value_t = crate::device::Device::Cpu)]
    pub device: crate::device::Device,
    /// Compute the meshes from Φ kept to its K largest coordinates per vertex, refitted to the
    /// file's own cages: n·K numbers instead of n·m, for captures whose dense Φ does not fit in
    /// memory. Says what it costs (the gap measured on sampled vertices, and a bound); CPU only.
    #[arg(long, value_name = "K")]
    pub top_k: Option<usize>,
}

impl ProductDeviceArgs {
    /// `--top-k` with `--device`: the top-K product runs on the CPU only.
    pub fn checked_top_k(&self) -> Result<Option<usize>> {
        if self.top_k.is_some() && self.device != crate::device::Device::Cpu {
            anyhow::bail!("--top-k runs on the CPU: leave out --device or give --device cpu");
        }
        Ok(self.top_k)
    }
}

impl CoordinatesArgs {
    /// The coordinates the options name (MVC when `--coords` is not given).
    pub fn coordinates(&self) -> Coordinates {
        match self.coords.as_deref() {
            Some("harmonic") => Coordinates::Harmonic {
                resolution: self.resolution as usize,
            },
            _ => Coordinates::MeanValue,
        }
    }

    /// The coordinates of a `.cager` file, refusing a `--coords` that names others: its cages
    /// were fitted for its own Φ.
    pub fn of_file(
        &self,
        header: &cager::container::CagerHeader,
        file: &Path,
    ) -> Result<Coordinates> {
        let stored = header.coords()?;
        if self.coords.is_some() && self.coordinates() != stored {
            anyhow::bail!(
                "{} was fitted with {:?} coordinates; --coords cannot change them (refit instead)",
                file.display(),
                stored
            );
        }
        Ok(stored)
    }
}

impl DeviceArgs {
    /// Where mean value Φ is computed for `coords`: `None` for the CPU. `--device gpu` with
    /// harmonic coordinates is refused (they are solved on the CPU).
    pub fn engine(
        &self,
        coords: &CoordinatesArgs,
    ) -> Result<Option<std::sync::Arc<dyn cager::coords::MeanValueEngine>>> {
        match coords.coordinates() {
            Coordinates::MeanValue => self.device.mvc_engine(),
            _ if self.device == crate::device::Device::Gpu => {
                anyhow::bail!("--device gpu computes mean value coordinates only (--coords mvc)")
            }
            _ => Ok(None),
        }
    }
}

impl SolverArgs {
    /// The fit's options; opens the GPU when `--device` asks for it.
    pub fn sequence_options(&self) -> Result<SequenceOptions> {
        Ok(SequenceOptions {
            fit: FitOptions {
                tau: self.tau,
                laplacian: self.laplacian,
                temporal: self.temporal,
                rows: self.rows,
                maxvol_delta: self.maxvol_delta,
                rotation_iterations: self.rotation_iterations,
                prior_weight: (!self.hard_split).then_some(self.prior_weight),
                smoothing: self.smoothing,
                smoothing_lag: self.smoothing_lag,
                smoothing_rule: self.smoothing_rule,
                factor: self.factor,
            },
            rest: self.rest,
            strict: self.strict,
            allow_outside: self.allow_outside,
            coords: self.coords.coordinates(),
            mvc_engine: self.device.engine(&self.coords)?,
            ..SequenceOptions::default()
        })
    }
}

/// Options for frames from a point cache or an animation file, taken by every command that
/// reads frames.
#[derive(Args, Clone, Debug, Default)]
pub struct FrameInputArgs {
    /// Rest mesh giving the connectivity of a point cache (anim.pc2 / anim.mdd): same vertex
    /// count and order as the cache.
    #[arg(long = "mesh", id = "point_cache_mesh", value_name = "MESH")]
    pub mesh: Option<PathBuf>,
    /// glTF input: sample the animation at this rate (frames per second) instead of at its
    /// keyframe times.
    #[arg(long)]
    pub fps: Option<f64>,
    /// glTF input: index of the animation to play (default: the first).
    #[arg(long)]
    pub animation: Option<usize>,
    /// Alembic input: the mesh to read, by path (/rig/body) or name (default: the first animated).
    #[arg(long)]
    pub object: Option<String>,
    /// USD input: the Mesh prim to read, by path (default: the first animated mesh).
    #[arg(long)]
    pub prim: Option<String>,
}

impl FrameInputArgs {
    pub fn options(&self) -> FrameOptions {
        FrameOptions {
            mesh: self.mesh.clone(),
            fps: self.fps,
            animation: self.animation,
            object: self.object.clone(),
            prim: self.prim.clone(),
        }
    }
}

/// Frames from one folder, MD2, point cache (with `options.mesh`) or glTF file, or an explicit
/// list of mesh files.
pub fn open_frames_with(paths: &[PathBuf], options: &FrameOptions) -> Result<FrameSource> {
    match paths {
        [] => anyhow::bail!("no frames given"),
        [one] if one.is_dir() || !is_mesh_file(one) => {
            let source = FrameSource::open_with(one, options)
                .with_context(|| format!("cannot open the frames {}", one.display()))?;
            for w in source.warnings() {
                eprintln!("warning: {}: {w}", one.display());
            }
            Ok(source)
        }
        many => Ok(FrameSource::from_files(many.to_vec())?),
    }
}

fn is_mesh_file(p: &std::path::Path) -> bool {
    cager::io::MeshFormat::from_path(p).is_some()
}

/// The inputs a command that reads the .cager file `path` never overwrites: the file and the
/// captured frames it names (its `source`).
pub fn cager_inputs(path: &Path, file: &cager::container::CagerFile) -> Vec<PathBuf> {
    let mut inputs = vec![path.to_path_buf()];
    inputs.extend(file.header.source.as_ref().map(PathBuf::from));
    inputs
}

/// Refuses an `output` that would overwrite one of `inputs` or a non-regular file (see
/// [`cager::io::check_output`]).
pub fn check_output(output: &Path, kind: OutputKind, inputs: &[PathBuf]) -> Result<()> {
    let inputs: Vec<&Path> = inputs.iter().map(PathBuf::as_path).collect();
    Ok(cager::io::check_output(output, kind, &inputs)?)
}

/// [`check_output`] for the frames a command writes: one animation file (and, for a point
/// cache, the rest mesh `NAME.rest.obj` beside it) or a folder.
pub fn check_frames_output(output: &Path, inputs: &[PathBuf]) -> Result<()> {
    if !is_animation_file(output) {
        return check_output(output, OutputKind::Folder, inputs);
    }
    check_output(output, OutputKind::File, inputs)?;
    if PointCacheFormat::from_path(output).is_some() {
        check_output(&rest_mesh_path(output), OutputKind::File, inputs)?;
    }
    Ok(())
}

/// Writes the folder `dest` through a [`FolderOutput`]: `write` gets the folder to write into.
/// A new folder appears whole or not at all; an existing one that a failure leaves half
/// rewritten keeps the marker [`INCOMPLETE_MARKER`], and the error says so.
pub fn write_folder<T>(dest: &Path, write: impl FnOnce(&Path) -> Result<T>) -> Result<T> {
    let out = FolderOutput::begin(dest)?;
    let in_place = out.in_place();
    match write(out.path()) {
        Ok(v) => {
            out.finish()?;
            Ok(v)
        }
        Err(e) if in_place => Err(e.context(format!(
            "{} now holds a mix of old and new files: its file {INCOMPLETE_MARKER} marks that \
             until a write of the whole folder completes",
            dest.display()
        ))),
        Err(e) => Err(e.context(format!("nothing written to {}", dest.display()))),
    }
}

/// Prints `value` as pretty JSON on stdout.
pub fn print_json(value: &impl serde::Serialize) -> Result<()> {
    outln!("{}", serde_json::to_string_pretty(value)?)?;
    Ok(())
}
