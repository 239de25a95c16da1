//! `cager fit`: frames + cage → .cager file and a summary.

use super::{open_frames_with, print_json, FrameInputArgs, SolverArgs};
use crate::{progress, summary};
use anyhow::{Context, Result};
use cager::io::{read_mesh, write_mesh, OutputKind};
use cager::pipeline::{fit_to_file, FitOutput, FitRun};
use clap::Args;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Args, Debug)]
pub struct FitArgs {
    /// The frames: a folder of meshes (natural order of names), an MD2 file, a point cache
    /// (.pc2 / .mdd, with --mesh), a glTF (.glb / .gltf), a USD text layer (.usda, --prim), or a
    /// list of files.
    #[arg(long, required = true, num_args = 1.., help_heading = "Input")]
    pub frames: Vec<PathBuf>,
    #[command(flatten, next_help_heading = "Input")]
    pub input: FrameInputArgs,
    /// The rest cage: a closed triangle (or polygon) mesh enclosing the rest frame, or `auto`
    /// to generate one around the rest frame with its vertices placed for the frames' motion
    /// (see --cage-vertices, --cage-offset, and `cager cage`).
    #[arg(long, help_heading = "Cage")]
    pub cage: PathBuf,
    /// With --cage auto: write the generated cage here (default: beside the output, as
    /// NAME.cage.obj).
    #[arg(long, value_name = "PATH", help_heading = "Cage")]
    pub save_cage: Option<PathBuf>,
    /// With --cage auto: cage vertices to aim for.
    #[arg(long, help_heading = "Cage", default_value_t = cager::cage::CageOptions::default().vertices)]
    pub cage_vertices: usize,
    /// With --cage auto: cage offset, as a fraction of the bounding-box diagonal.
    #[arg(long, help_heading = "Cage", default_value_t = cager::cage::CageOptions::default().offset)]
    pub cage_offset: f64,
    /// With --cage auto: keep the full offset everywhere (no separated parts; see
    /// `cager cage --full-offset`).
    #[arg(long, help_heading = "Cage")]
    pub cage_full_offset: bool,
    #[command(flatten, next_help_heading = "Solver")]
    pub solver: SolverArgs,
    /// The .cager file to write.
    #[arg(short, long, help_heading = "Output")]
    pub output: PathBuf,
    /// Print the summary as JSON (no progress bar).
    #[arg(long, help_heading = "Output")]
    pub json: bool,
    /// After the fit, write the visual report (PNG renders, plots, index.html) into this folder.
    #[arg(long, value_name = "DIR", help_heading = "Report")]
    pub report: Option<PathBuf>,
    #[command(flatten, next_help_heading = "Report")]
    pub report_args: super::report::ReportArgs,
}

pub fn run(a: FitArgs) -> Result<()> {
    let start = Instant::now();
    let auto = a.cage.as_os_str() == "auto";
    let mut inputs = a.frames.clone();
    inputs.extend(a.input.mesh.clone());
    if !auto {
        inputs.push(a.cage.clone());
    }
    anyhow::ensure!(
        auto || a.save_cage.is_none(),
        "--save-cage writes a generated cage: it needs --cage auto (the cage {} is already a file)",
        a.cage.display()
    );
    super::check_output(&a.output, OutputKind::File, &inputs)?;
    let cage_out = auto.then(|| {
        a.save_cage
            .clone()
            .unwrap_or_else(|| cage_beside(&a.output))
    });
    if let Some(p) = &cage_out {
        anyhow::ensure!(
            p != &a.output,
            "--save-cage {} is the output .cager file",
            p.display()
        );
        super::check_output(p, OutputKind::File, &inputs)?;
    }
    if let Some(dir) = &a.report {
        inputs.push(a.output.clone());
        super::check_output(dir, OutputKind::Folder, &inputs)?;
    }
    let stages = progress::Stages::new(a.json);
    stages.stage("opening the frames");
    let source = open_frames_with(&a.frames, &a.input.options())?;
    let mut cage_secs = 0.0;
    let (cage, cage_name) = match &cage_out {
        Some(path) => {
            let options = cager::cage::CageOptions {
                vertices: a.cage_vertices,
                offset: a.cage_offset,
                min_clearance: super::cage::min_clearance(a.cage_full_offset),
                // The candidates are judged with the coordinates the fit will use.
                coords: a.solver.coords.coordinates(),
                ..Default::default()
            };
            stages.stage("reading the frames that show the motion");
            let rest = source.read_frame(a.solver.rest)?;
            let motion = super::cage::read_motion(&source, a.solver.rest)?;
            stages.stage(&format!(
                "building the cage ({} vertices asked, trial fits on {} frames)",
                a.cage_vertices,
                motion.len() + 1
            ));
            let t = Instant::now();
            let (cage, _) = cager::cage::generate_cage_for_animation(&rest, &motion, &options)
                .context("--cage auto: cage generation failed")?;
            write_mesh(path, &cage)?;
            cage_secs = t.elapsed().as_secs_f64();
            let name = format!(
                "{} (generated: {} vertices, offset {})",
                path.display(),
                cage.vertices.len(),
                a.cage_offset
            );
            (cage, name)
        }
        None => (read_mesh(&a.cage)?, a.cage.display().to_string()),
    };
    let options = a.solver.sequence_options()?;
    let progress = |done, total| stages.steps(done, total);
    let stage = |s: cager::pipeline::Stage| stages.stage(&s.to_string());
    let run = FitRun {
        progress: &progress,
        stage: &stage,
        // With --report, the file's content is kept in memory for the report.
        keep: a.report.is_some(),
    };
    let FitOutput { mut report, file } =
        fit_to_file(&source, cage, &cage_name, &options, &a.output, &run)
            .with_context(|| format!("fit failed; {} was not written", a.output.display()))?;
    stages.finish();
    for w in &report.warnings {
        eprintln!("warning: {w}");
    }
    let visual = match (&a.report, &file) {
        (Some(dir), Some(file)) => Some(super::report::make(
            file,
            Some(&source),
            Some(&report),
            &a.report_args,
            dir,
            a.json,
        )?),
        _ => None,
    };
    report.times.cage = cage_secs;
    report.times.total = start.elapsed().as_secs_f64();
    if a.json {
        let mut value = serde_json::to_value(&report)?;
        if let Some(obj) = value.as_object_mut() {
            if let Some(v) = &visual {
                obj.insert("report".into(), serde_json::to_value(v)?);
            }
            if let Some(p) = &cage_out {
                obj.insert("cage_file".into(), p.display().to_string().into());
            }
        }
        print_json(&value)
    } else {
        outln!("wrote {}", a.output.display())?;
        if let Some(p) = &cage_out {
            outln!(
                "wrote {} (the generated cage: {} vertices, offset {} of the diagonal)",
                p.display(),
                report.cage_vertices,
                a.cage_offset
            )?;
        }
        out!("{}", summary::table(&report, 0.0))?;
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

/// Where `fit --cage auto` writes its cage without --save-cage: `NAME.cage.obj` beside the
/// output `NAME.cager`.
fn cage_beside(output: &Path) -> PathBuf {
    let stem = output
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "fit".into());
    output.with_file_name(format!("{stem}.cage.obj"))
}
