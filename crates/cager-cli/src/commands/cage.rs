//! `cager cage`: a checked cage around a mesh (or measure an existing one the same way).

use super::{open_frames_with, print_json, FrameInputArgs};
use anyhow::{Context, Result};
use cager::cage::{
    cage_quality_with, generate_cage_for_animation, motion_frame_indices, CageOptions, CageQuality,
};
use cager::io::FrameSource;
use cager::io::{read_mesh, write_mesh};
use clap::Args;
use serde::Serialize;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct CageArgs {
    /// The mesh to enclose: a mesh file, or a folder of frames / an MD2 file (see --frame).
    pub mesh: PathBuf,
    #[command(flatten)]
    pub frame_input: FrameInputArgs,
    /// The cage to write (OBJ, OFF or PLY by extension; .gz allowed).
    #[arg(short, long, required_unless_present = "measure")]
    pub output: Option<PathBuf>,
    /// Cage vertices to aim for.
    #[arg(long, default_value_t = CageOptions::default().vertices)]
    pub vertices: usize,
    /// Distance between mesh and cage, as a fraction of the bounding-box diagonal (0.01 tight,
    /// 0.05-0.10 loose).
    #[arg(long, default_value_t = CageOptions::default().offset)]
    pub offset: f64,
    /// Largest genus accepted (handles of the shape wider than the offset survive).
    #[arg(long, default_value_t = 0)]
    pub genus: usize,
    /// Keep the full offset everywhere. By default, facing parts that the offset would merge
    /// (legs) get their own branches where there is room, with at least 0.3 × offset of
    /// clearance between them; with this flag every clearance below the offset is refused.
    #[arg(long)]
    pub full_offset: bool,
    /// Frame to enclose when MESH is a sequence.
    #[arg(long, default_value_t = 0)]
    pub frame: usize,
    /// When MESH is a sequence: build the cage for --frame alone, not for the whole animation.
    /// By default a few evenly spaced frames show where the parts move apart, and the cage keeps
    /// vertices there (it still encloses --frame only).
    #[arg(long)]
    pub ignore_motion: bool,
    /// Measure this existing cage around MESH instead of generating one (nothing is written).
    #[arg(long, conflicts_with = "output")]
    pub measure: Option<PathBuf>,
    /// Print the measurements as JSON.
    #[arg(long)]
    pub json: bool,
    /// The cage coordinates Φ is measured with: the candidate cages are judged (Φ's smallest
    /// column, trial fits) with them, or, with --measure, the given cage.
    #[command(flatten)]
    pub coords: super::CoordinatesArgs,
}

#[derive(Serialize)]
struct Summary<'a> {
    mesh: String,
    mesh_vertices: usize,
    cage: String,
    #[serde(flatten)]
    quality: &'a CageQuality,
    failures: Vec<String>,
}

/// The `min_clearance` that `--full-offset` asks for (1: nothing below the offset, so no
/// separated parts), or the default.
pub fn min_clearance(full_offset: bool) -> f64 {
    if full_offset {
        1.0
    } else {
        CageOptions::default().min_clearance
    }
}

pub fn run(a: CageArgs) -> Result<()> {
    if let Some(out) = &a.output {
        super::check_output(
            out,
            cager::io::OutputKind::File,
            std::slice::from_ref(&a.mesh),
        )?;
    }
    let source = open_frames_with(std::slice::from_ref(&a.mesh), &a.frame_input.options())?;
    anyhow::ensure!(
        a.frame < source.len(),
        "{}: frame {} asked, {} frames",
        a.mesh.display(),
        a.frame,
        source.len()
    );
    let mesh = source.read_frame(a.frame)?;
    let options = CageOptions {
        vertices: a.vertices,
        offset: a.offset,
        max_genus: a.genus,
        min_clearance: min_clearance(a.full_offset),
        coords: a.coords.coordinates(),
        ..CageOptions::default()
    };
    let (quality, cage_name, failures) = match &a.measure {
        Some(path) => {
            let cage = read_mesh(path)?;
            let q = cage_quality_with(&mesh, &cage, options.coords)?;
            let f = q.failures(&options);
            (q, path.display().to_string(), f)
        }
        None => {
            let motion = if a.ignore_motion {
                Vec::new()
            } else {
                read_motion(&source, a.frame)?
            };
            let (cage, q) = generate_cage_for_animation(&mesh, &motion, &options)
                .with_context(|| format!("no cage written for {}", a.mesh.display()))?;
            let out = a
                .output
                .as_ref()
                .expect("clap requires -o without --measure");
            write_mesh(out, &cage)?;
            (q, out.display().to_string(), Vec::new())
        }
    };
    let failed = failures.len();
    if a.json {
        print_json(&Summary {
            mesh: a.mesh.display().to_string(),
            mesh_vertices: mesh.vertices.len(),
            cage: cage_name.clone(),
            quality: &quality,
            failures,
        })?;
    } else {
        if a.measure.is_none() {
            outln!("wrote {cage_name}")?;
        } else {
            outln!("measured {cage_name}")?;
        }
        print_table(&quality)?;
        for f in &failures {
            outln!("FAILS: {f}")?;
        }
    }
    // A measured cage that fails a check is a failure of the command (scripts test the status).
    anyhow::ensure!(
        failed == 0,
        "{cage_name} fails {failed} of the cage checks (listed above)"
    );
    Ok(())
}

/// The frames of a sequence that show its motion (none for a single mesh), without `rest`.
pub fn read_motion(source: &FrameSource, rest: usize) -> Result<Vec<Vec<cager::Point>>> {
    motion_frame_indices(source.len())
        .into_iter()
        .filter(|&k| k != rest)
        .map(|k| Ok(source.read_frame(k)?.vertices))
        .collect()
}

fn print_table(q: &CageQuality) -> Result<(), crate::stdout::StdoutError> {
    let yes = |b: bool| if b { "yes" } else { "NO" };
    outln!(
        "  vertices            {} (asked {})",
        q.vertices,
        q.requested_vertices
    )?;
    outln!("  faces               {}", q.faces)?;
    outln!("  closed 2-manifold   {}", yes(q.closed_manifold))?;
    outln!("  outward             {}", yes(q.outward))?;
    outln!("  genus               {}", q.genus)?;
    outln!("  self-intersections  {}", q.self_intersections)?;
    outln!("  min angle           {:.1}°", q.min_angle_deg)?;
    outln!(
        "  min winding number  {:.6} ({} mesh vertices outside)",
        q.min_winding_number,
        q.vertices_outside
    )?;
    outln!("  clearance           {:.4} of the diagonal", q.clearance)?;
    outln!(
        "  cage-mesh distance  mean {:.4}, max {:.4} of the diagonal (offset asked {})",
        q.mean_distance,
        q.max_distance,
        q.offset
    )?;
    if let Some(v) = q.volume_ratio {
        outln!("  volume ratio        {v:.3} (cage / mesh)")?;
    }
    outln!(
        "  Φ min column        {:.3} of the median (cage vertex {})",
        q.min_column_ratio,
        q.min_column_vertex
    )?;
    if let Some(r) = q.trial_fit_rms {
        outln!("  trial fit RMS       {r:.4} % of the diagonal, over the animation's frames")?;
    }
    outln!("  method              {}", q.method)?;
    outln!(
        "  time                {:.2} s build, {:.2} s checks",
        q.seconds_build,
        q.seconds_check
    )
}
