//! `cager info`: what a .cager file holds.

use super::print_json;
use crate::summary;
use anyhow::Result;
use cager::container::CagerFile;
use cager::pipeline::FitReport;
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct InfoArgs {
    /// The .cager file.
    pub file: PathBuf,
    /// Print everything as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: InfoArgs) -> Result<()> {
    let f = CagerFile::read(&a.file)?;
    let h = &f.header;
    let bytes = std::fs::metadata(&a.file).map(|m| m.len()).unwrap_or(0);
    if a.json {
        return print_json(&serde_json::json!({
            "file": a.file.display().to_string(),
            "bytes": bytes,
            "mesh_vertices": h.rest_mesh.vertices.len(),
            "mesh_faces": h.rest_mesh.faces.len(),
            "cage_vertices": h.rest_cage.vertices.len(),
            "cage_faces": h.rest_cage.faces.len(),
            "frames": f.frame_count(),
            "coordinates": h.coordinates,
            "params": h.params,
            "summary": f.summary,
        }));
    }
    outln!("{} ({bytes} bytes)", a.file.display())?;
    outln!(
        "  rest mesh {} vertices / {} faces; cage {} vertices / {} faces; {} frames; {} coordinates",
        h.rest_mesh.vertices.len(),
        h.rest_mesh.faces.len(),
        h.rest_cage.vertices.len(),
        h.rest_cage.faces.len(),
        f.frame_count(),
        h.coordinates
    )?;
    outln!("  parameters: {}", h.params)?;
    match serde_json::from_value::<FitReport>(f.summary.clone()) {
        Ok(r) => {
            out!("{}", summary::table(&r))?;
            outln!("  per-frame error (% of diagonal):")?;
            outln!(
                "  {:>6} {:<24} {:>9} {:>9} {:>8}",
                "frame",
                "name",
                "RMS",
                "max",
                "KG"
            )?;
            for (k, e) in r.per_frame.iter().enumerate() {
                let name = h.frame_names.get(k).map(String::as_str).unwrap_or("");
                outln!(
                    "  {k:>6} {name:<24} {:>9.4} {:>9.4} {:>8.4}",
                    e.rms,
                    e.max,
                    e.kg
                )?;
            }
        }
        Err(_) => outln!("  summary: {}", f.summary)?,
    }
    Ok(())
}
