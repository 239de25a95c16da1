//! `cager coords`: Φ of some points w.r.t. a cage, as a NumPy file.

use anyhow::Result;
use cager::cage::prepare_cage;
use cager::io::{read_mesh, write_npy};
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct CoordsArgs {
    /// The cage (closed mesh).
    #[arg(long)]
    pub cage: PathBuf,
    /// A mesh whose vertices are the points.
    #[arg(long)]
    pub points: PathBuf,
    /// The .npy file to write (n × m, f64, C order).
    #[arg(short, long)]
    pub output: PathBuf,
    #[command(flatten)]
    pub coords: super::CoordinatesArgs,
    #[command(flatten)]
    pub device: super::DeviceArgs,
}

pub fn run(a: CoordsArgs) -> Result<()> {
    super::check_output(
        &a.output,
        cager::io::OutputKind::File,
        &[a.cage.clone(), a.points.clone()],
    )?;
    let (cage, report) = prepare_cage(read_mesh(&a.cage)?, &a.cage.display().to_string())?;
    if report.flipped {
        eprintln!(
            "warning: {}: the cage faced inward; its faces were flipped",
            a.cage.display()
        );
    }
    let points = read_mesh(&a.points)?.vertices;
    let engine = a.device.engine(&a.coords)?;
    let phi = a
        .coords
        .coordinates()
        .compute_with(engine.as_deref(), &cage.vertices, &cage.faces, &points)
        .map_err(|e| {
            e.context(format!(
                "points {} in the cage {}",
                a.points.display(),
                a.cage.display()
            ))
        })?;
    let (n, m) = (phi.nrows(), phi.ncols());
    let mut data = Vec::with_capacity(n * m);
    for i in 0..n {
        for j in 0..m {
            data.push(phi[(i, j)]);
        }
    }
    write_npy(&a.output, n, m, &data)?;
    outln!("wrote {} ({n} × {m})", a.output.display())?;
    Ok(())
}
