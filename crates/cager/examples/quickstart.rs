//! The README's ten lines, runnable: fit one frame of crane with the shared cage.
//!
//! cargo run --release -p cager --example quickstart [-- DATA_DIR]

use cager::{
    cage::prepare_cage,
    coords::mean_value_coordinates,
    fit::{apply_cage, CageFit, FitOptions},
    io::read_mesh,
    metrics::frame_error,
};
use std::path::PathBuf;

fn main() -> cager::Result<()> {
    let data = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data"))
        });
    let frames = data.join("sequences/crane");
    let cage_path = data.join("cages/crane_f0_nestedcage_500.obj");

    let rest = read_mesh(&frames.join("mesh_0000.obj.gz"))?;
    let (cage, _) = prepare_cage(read_mesh(&cage_path)?, "crane_f0_nestedcage_500.obj")?;
    let phi = mean_value_coordinates(&cage.vertices, &cage.faces, &rest.vertices)?; // n × m
    let fit = CageFit::new(phi.as_ref(), &cage, &FitOptions::default())?; // precompute once
    let frame = read_mesh(&frames.join("mesh_0042.obj.gz"))?;
    let cage_42 = fit.solve(&frame.vertices, None); // m × 3, one small product
    let mesh_42 = apply_cage(phi.as_ref(), &cage_42); // n × 3

    let diag = cager::mesh::bounding_box_diagonal(&rest.vertices);
    let e = frame_error(&frame.vertices, &mesh_42, diag);
    println!(
        "frame 42: {} cage vertices, RMS {:.3} %, max {:.3} % of the diagonal",
        cage_42.len(),
        e.rms,
        e.max
    );
    Ok(())
}
