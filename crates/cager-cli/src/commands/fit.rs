//! `cager fit`: frames + cage → .cager file and a summary.

use super::{open_frames, print_json, SolverArgs};
use crate::{progress, summary};
use anyhow::{Context, Result};
use cager::io::read_mesh;
use cager::pipeline::fit_to_file;
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct FitArgs {
    /// The frames: a folder of meshes (natural order of names), an MD2 file, or a list of files.
    #[arg(long, required = true, num_args = 1..)]
    pub frames: Vec<PathBuf>,
    /// The rest cage: a closed triangle (or polygon) mesh enclosing the rest frame.
    #[arg(long)]
    pub cage: PathBuf,
    /// The .cager file to write.
    #[arg(short, long)]
    pub output: PathBuf,
    #[command(flatten)]
    pub solver: SolverArgs,
    /// Print the summary as JSON (no progress bar).
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: FitArgs) -> Result<()> {
    let source = open_frames(&a.frames)?;
    let cage = read_mesh(&a.cage)?;
    let options = a.solver.sequence_options();
    let bar = progress::bar(source.len(), "fitting", a.json);
    let report = fit_to_file(
        &source,
        cage,
        &a.cage.display().to_string(),
        &options,
        &a.output,
        &|done, _| bar.set_position(done as u64),
    )
    .with_context(|| format!("fit failed; {} was not written", a.output.display()))?;
    bar.finish_and_clear();
    for w in &report.warnings {
        eprintln!("warning: {w}");
    }
    if a.json {
        print_json(&report)
    } else {
        println!("wrote {}", a.output.display());
        print!("{}", summary::table(&report));
        Ok(())
    }
}
