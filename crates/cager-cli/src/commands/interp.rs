//! `cager interp`: new poses blended from key frames of a .cager file.

use super::print_json;
use crate::progress;
use anyhow::{Context, Result};
use cager::container::CagerFile;
use cager::interp::{check_weights, write_inbetweens, InterpMethod, PoseSpace};
use cager::io::write_mesh;
use clap::Args;
use serde::Serialize;
use std::path::PathBuf;
use std::time::Instant;

#[derive(Args, Debug)]
pub struct InterpArgs {
    /// The .cager file.
    pub file: PathBuf,
    /// Key frame indices, comma separated (with --weights; writes one mesh).
    #[arg(long, value_delimiter = ',', conflicts_with_all = ["from", "to", "steps"])]
    pub keys: Vec<usize>,
    /// One weight per key, comma separated, summing to 1 (negative extrapolates: -0.2,1.2).
    #[arg(
        long,
        value_delimiter = ',',
        requires = "keys",
        allow_hyphen_values = true
    )]
    pub weights: Vec<f64>,
    /// First frame of an in-between sequence (with --to and --steps; writes a folder).
    #[arg(long, requires_all = ["to", "steps"])]
    pub from: Option<usize>,
    /// Last frame of the in-between sequence.
    #[arg(long, requires = "from")]
    pub to: Option<usize>,
    /// Number of in-betweens, both end frames included (at least 2).
    #[arg(long, requires = "from")]
    pub steps: Option<usize>,
    /// Blend: linear (cage positions), rigid (rotation-aware, on the cage triangles) or shells
    /// (nonlinear: the cage's edge lengths and dihedral angles, Gauss-Newton).
    #[arg(long, default_value = "rigid")]
    pub method: InterpMethod,
    /// Output: a mesh file (with --keys) or a folder (with --from/--to).
    #[arg(short, long)]
    pub output: PathBuf,
    /// File format of each in-between: obj, off or ply (optionally with .gz).
    #[arg(long, default_value = "obj")]
    pub format: String,
    /// Print the summary as JSON (no progress bar).
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct Summary {
    method: InterpMethod,
    keys: Vec<usize>,
    weights: Option<Vec<f64>>,
    steps: Option<usize>,
    outputs: Vec<String>,
    mesh_vertices: usize,
    cage_vertices: usize,
    seconds_setup: f64,
    seconds_poses: f64,
}

pub fn run(a: InterpArgs) -> Result<()> {
    let file = CagerFile::read(&a.file)?;
    let kind = match a.steps {
        Some(_) => cager::io::OutputKind::Folder,
        None => cager::io::OutputKind::File,
    };
    super::check_output(&a.output, kind, &super::cager_inputs(&a.file, &file))?;
    let (keys, steps) = match (a.from, a.to, a.steps) {
        (Some(f), Some(t), Some(s)) => (vec![f, t], Some(s)),
        (None, None, None) if !a.keys.is_empty() => (a.keys.clone(), None),
        _ => anyhow::bail!("give either --keys K,.. --weights W,.. or --from A --to B --steps N"),
    };
    if steps.is_none() {
        check_weights(&a.weights, keys.len())?;
    }
    let t0 = Instant::now();
    let space = PoseSpace::new(&file, &keys, a.method)?;
    let seconds_setup = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let outputs = match steps {
        Some(s) => {
            let bar = progress::bar(s, "in-betweens", a.json);
            let names = super::write_folder(&a.output, |work| {
                Ok(write_inbetweens(&space, s, work, &a.format, &|d, _| {
                    bar.set_position(d as u64)
                })?)
            })
            .with_context(|| format!("cannot write the in-betweens to {}", a.output.display()))?;
            bar.finish_and_clear();
            names
                .iter()
                .map(|n| a.output.join(n).display().to_string())
                .collect()
        }
        None => {
            write_mesh(&a.output, &space.mesh(&a.weights)?)?;
            vec![a.output.display().to_string()]
        }
    };
    let summary = Summary {
        method: a.method,
        keys,
        weights: steps.is_none().then(|| a.weights.clone()),
        steps,
        mesh_vertices: file.header.rest_mesh.vertices.len(),
        cage_vertices: file.header.rest_cage.vertices.len(),
        seconds_setup,
        seconds_poses: t1.elapsed().as_secs_f64(),
        outputs,
    };
    if a.json {
        return print_json(&summary);
    }
    match summary.steps {
        Some(s) => outln!("wrote {s} in-betweens to {}", a.output.display())?,
        None => outln!("wrote {}", a.output.display())?,
    }
    outln!(
        "  {:?} blend of frames {:?}; setup {:.3} s, poses {:.3} s",
        summary.method,
        summary.keys,
        summary.seconds_setup,
        summary.seconds_poses
    )?;
    Ok(())
}
