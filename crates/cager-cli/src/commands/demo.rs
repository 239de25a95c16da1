//! `cager demo`: the whole pipeline on an embedded MD2 character (Irrlicht's faerie, zlib-style
//! licence: see assets/faerie-source.txt), with a cage generated for its first frame.

use super::{print_json, SolverArgs};
use crate::summary;
use anyhow::Result;
use cager::cage::{generate_cage, CageOptions};
use cager::io::{parse_md2, FrameSource};
use cager::pipeline::{fit_sequence, fit_to_file, FitRun};
use clap::Args;
use std::path::{Path, PathBuf};

const FAERIE: &[u8] = include_bytes!("../../assets/faerie.md2");

#[derive(Args, Debug)]
pub struct DemoArgs {
    /// Also write the fit as a .cager file.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Cage vertices to aim for.
    #[arg(long, default_value_t = 80)]
    pub cage_vertices: usize,
    /// Cage offset from the mesh, as a fraction of the bounding-box diagonal.
    #[arg(long, default_value_t = 0.04)]
    pub cage_offset: f64,
    #[command(flatten)]
    pub solver: SolverArgs,
    /// Print the summary as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: DemoArgs) -> Result<()> {
    if let Some(out) = &a.output {
        super::check_output(out, cager::io::OutputKind::File, &[])?;
    }
    let md2 = parse_md2(FAERIE, Path::new("faerie.md2 (embedded)"))?;
    let rest = cager::TriMesh::new(
        md2.frames[a.solver.rest.min(md2.frames.len() - 1)].clone(),
        md2.faces.clone(),
    );
    let options = CageOptions {
        vertices: a.cage_vertices,
        offset: a.cage_offset,
        ..CageOptions::default()
    };
    let (cage, _) = generate_cage(&rest, &options)?;
    let source = FrameSource::from_md2(md2, "faerie");
    let options = a.solver.sequence_options()?;
    let report = match &a.output {
        Some(path) => {
            fit_to_file(
                &source,
                cage,
                "generated cage",
                &options,
                path,
                &FitRun::default(),
            )?
            .report
        }
        None => {
            fit_sequence(
                &source,
                cage,
                "generated cage",
                &options,
                &|_, _| {},
                &mut |_, _| Ok(()),
            )?
            .1
        }
    };
    for w in &report.warnings {
        eprintln!("warning: {w}");
    }
    if a.json {
        return print_json(&report);
    }
    outln!(
        "cager demo: Irrlicht's faerie.md2 ({} frames), cage generated around frame {}",
        report.frames,
        report.rest_frame
    )?;
    out!("{}", summary::table(&report, 0.0))?;
    if let Some(text) = explain_error(&report) {
        outln!("{text}")?;
    }
    match &a.output {
        Some(p) => outln!("wrote {}", p.display())?,
        None => outln!(
            "Nothing was written: `cager demo -o faerie.cager` keeps the fit, for `cager report`,\n\
             `cager view` or `cager info`."
        )?,
    }
    Ok(())
}

/// Why the demo's max error is large, when it is: the faerie's legs share one region of the
/// generated cage, and in the run they move apart, which no cage motion can follow.
fn explain_error(r: &cager::pipeline::FitReport) -> Option<String> {
    let (frame, worst) = r
        .per_frame
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.max.total_cmp(&b.1.max))?;
    (worst.max > 10.0).then(|| {
        format!(
            "Why the max error is large: it is {:.1} % in frame {frame}, at the feet, where the\n\
             legs are apart. The {}-vertex cage at this offset encloses both legs in one region,\n\
             and points of one region move together; the RMS error ({:.2} %) is what most of\n\
             the mesh sees. More cage vertices or a tighter cage (--cage-vertices,\n\
             --cage-offset) separate the legs.",
            worst.max, r.cage_vertices, r.error.rms
        )
    })
}
