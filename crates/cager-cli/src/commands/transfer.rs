//! `cager transfer`: drive another mesh with the cage sequence of a .cager file.

use super::print_json;
use crate::progress;
use anyhow::{Context, Result};
use cager::container::CagerFile;
use cager::io::read_mesh;
use cager::transfer::{transfer_to_dir, TransferOptions};
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct TransferArgs {
    /// The .cager file whose cage sequence drives the target.
    pub file: PathBuf,
    /// The mesh to animate (OBJ/OFF/PLY, optionally .gz): any connectivity, placed inside the
    /// rest cage (or use --align).
    #[arg(long)]
    pub target: PathBuf,
    /// Output folder, one mesh per frame named like the frames (created if missing).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Scale and move the target so that its bounding box fits the rest mesh's.
    #[arg(long)]
    pub align: bool,
    /// Refuse a target with vertices outside the rest cage.
    #[arg(long)]
    pub strict: bool,
    /// File format of each frame: obj, off or ply (optionally with .gz).
    #[arg(long, default_value = "obj")]
    pub format: String,
    /// Print the summary as JSON (no progress bar).
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: TransferArgs) -> Result<()> {
    let file = CagerFile::read(&a.file)?;
    let mut inputs = super::cager_inputs(&a.file, &file);
    inputs.push(a.target.clone());
    super::check_output(&a.output, cager::io::OutputKind::Folder, &inputs)?;
    let target = read_mesh(&a.target)?;
    let options = TransferOptions {
        align: a.align,
        strict: a.strict,
    };
    let bar = progress::bar(file.frame_count(), "transferring", a.json);
    let report = super::write_folder(&a.output, |work| {
        Ok(transfer_to_dir(
            &file,
            target,
            &options,
            work,
            &a.format,
            &|done, _| bar.set_position(done as u64),
        )?)
    })
    .with_context(|| format!("cannot transfer the motion to {}", a.target.display()))?;
    bar.finish_and_clear();
    if report.outside.count > 0 {
        eprintln!(
            "warning: {} of the {} target vertices lie outside the rest cage (worst {:.3} % of \
             the rest diagonal); they follow the cage by extrapolation",
            report.outside.count, report.target_vertices, report.outside_distance_percent
        );
    }
    if a.json {
        return print_json(&report);
    }
    outln!(
        "wrote {} frames of {} vertices to {}",
        report.frames,
        report.target_vertices,
        a.output.display()
    )?;
    if let Some(s) = report.alignment {
        outln!(
            "  aligned: scale {:.6}, translation [{:.6}, {:.6}, {:.6}]",
            s.scale,
            s.translation[0],
            s.translation[1],
            s.translation[2]
        )?;
    }
    outln!(
        "  outside the rest cage: {} vertices (worst {:.4} % of the rest diagonal)",
        report.outside.count,
        report.outside_distance_percent
    )?;
    if let Some(s) = report.stretch {
        outln!(
            "  edge length ratios: {:.4} to {:.4} (1st to 99th percentile {:.4} to {:.4})",
            s.min,
            s.max,
            s.p01,
            s.p99
        )?;
    }
    outln!(
        "  time: coordinates {:.3} s, frames {:.3} s",
        report.seconds_coordinates,
        report.seconds_frames
    )?;
    Ok(())
}
