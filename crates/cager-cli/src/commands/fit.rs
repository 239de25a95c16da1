//! `cager fit`: frames + cage → .cager file and a summary.

use super::{open_frames_with, print_json, FrameInputArgs, SolverArgs};
use crate::{progress, summary};
use anyhow::{Context, Result};
use cager::io::{read_mesh, OutputKind};
use cager::pipeline::fit_to_file;
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct FitArgs {
    /// The frames: a folder of meshes (natural order of names), an MD2 file, a point cache
    /// (.pc2 / .mdd, with --mesh), a glTF (.glb / .gltf), a USD text layer (.usda, --prim), or a
    /// list of files.
    #[arg(long, required = true, num_args = 1..)]
    pub frames: Vec<PathBuf>,
    #[command(flatten)]
    pub input: FrameInputArgs,
    /// The rest cage: a closed triangle (or polygon) mesh enclosing the rest frame, or `auto`
    /// to generate one around the rest frame with its vertices placed for the frames' motion
    /// (see --cage-vertices, --cage-offset, and `cager cage`).
    #[arg(long)]
    pub cage: PathBuf,
    /// With --cage auto: cage vertices to aim for.
    #[arg(long, default_value_t = cager::cage::CageOptions::default().vertices)]
    pub cage_vertices: usize,
    /// With --cage auto: cage offset, as a fraction of the bounding-box diagonal.
    #[arg(long, default_value_t = cager::cage::CageOptions::default().offset)]
    pub cage_offset: f64,
    /// With --cage auto: keep the full offset everywhere (no separated parts; see
    /// `cager cage --full-offset`).
    #[arg(long)]
    pub cage_full_offset: bool,
    /// The .cager file to write.
    #[arg(short, long)]
    pub output: PathBuf,
    #[command(flatten)]
    pub solver: SolverArgs,
    /// Print the summary as JSON (no progress bar).
    #[arg(long)]
    pub json: bool,
    /// After the fit, write the visual report (PNG renders, plots, index.html) into this folder.
    #[arg(long, value_name = "DIR")]
    pub report: Option<PathBuf>,
    #[command(flatten)]
    pub report_args: super::report::ReportArgs,
}

pub fn run(a: FitArgs) -> Result<()> {
    let mut inputs = a.frames.clone();
    inputs.extend(a.input.mesh.clone());
    if a.cage.as_os_str() != "auto" {
        inputs.push(a.cage.clone());
    }
    super::check_output(&a.output, OutputKind::File, &inputs)?;
    if let Some(dir) = &a.report {
        inputs.push(a.output.clone());
        super::check_output(dir, OutputKind::Folder, &inputs)?;
    }
    let source = open_frames_with(&a.frames, &a.input.options())?;
    let cage = if a.cage.as_os_str() == "auto" {
        let options = cager::cage::CageOptions {
            vertices: a.cage_vertices,
            offset: a.cage_offset,
            min_clearance: super::cage::min_clearance(a.cage_full_offset),
            ..Default::default()
        };
        let rest = source.read_frame(a.solver.rest)?;
        let motion = super::cage::read_motion(&source, a.solver.rest)?;
        cager::cage::generate_cage_for_animation(&rest, &motion, &options)
            .context("--cage auto: cage generation failed")?
            .0
    } else {
        read_mesh(&a.cage)?
    };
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
    let visual = match &a.report {
        Some(dir) => {
            let file = cager::container::CagerFile::read(&a.output)?;
            Some(super::report::make(
                &file,
                Some(&source),
                &a.report_args,
                dir,
                a.json,
                true,
            )?)
        }
        None => None,
    };
    if a.json {
        let mut value = serde_json::to_value(&report)?;
        if let (Some(v), Some(obj)) = (&visual, value.as_object_mut()) {
            obj.insert("report".into(), serde_json::to_value(v)?);
        }
        print_json(&value)
    } else {
        outln!("wrote {}", a.output.display())?;
        out!("{}", summary::table(&report))?;
        if let Some(v) = &visual {
            outln!(
                "wrote {} ({} files)",
                v.out_dir.join("index.html").display(),
                v.files.len()
            )?;
        }
        Ok(())
    }
}
