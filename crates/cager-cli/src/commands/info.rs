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
    let diag = cager::mesh::bounding_box_diagonal(&h.rest_mesh.vertices);
    outln!("{} ({bytes} bytes)", a.file.display())?;
    let row = |k: &str, v: String| outln!("  {k:<28} {v}");
    let size =
        |m: &cager::TriMesh| format!("{} vertices, {} faces", m.vertices.len(), m.faces.len());
    row("rest mesh", size(&h.rest_mesh))?;
    row("rest cage", size(&h.rest_cage))?;
    row("frames", f.frame_count().to_string())?;
    row("coordinates", h.coordinates.clone())?;
    if let Some(src) = &h.source {
        row("input frames", src.clone())?;
    }
    outln!("  parameters:")?;
    for (k, v) in flatten_json(&h.params) {
        row(&format!("  {k}"), v)?;
    }
    let mut fit_summary = &f.summary;
    if let Some(frames) = cager::edit::edited_frames(&f.summary) {
        let from = &f.summary["edited_from"];
        outln!(
            "  EDITED from {}: {} of {} frames changed ({}), {} of {} cage vertices moved",
            from.as_str().unwrap_or("?"),
            frames.len(),
            f.frame_count(),
            cager::edit::index_ranges(&frames),
            f.summary["edited_cage_vertices"],
            h.rest_cage.vertices.len()
        )?;
        outln!(
            "  the errors below are the original fit's, before the edit (`cager report` with \
             the frames measures the edited cages)"
        )?;
        fit_summary = &f.summary["fit_summary"];
    }
    match serde_json::from_value::<FitReport>(fit_summary.clone()) {
        Ok(r) => {
            out!("{}", summary::table(&r, diag))?;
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
        Err(_) => {
            outln!("  summary:")?;
            for (k, v) in flatten_json(fit_summary) {
                row(&format!("  {k}"), v)?;
            }
        }
    }
    Ok(())
}

/// The leaves of a JSON value as (dotted path, value) rows; arrays longer than 8 are shown
/// by their length.
fn flatten_json(v: &serde_json::Value) -> Vec<(String, String)> {
    fn walk(prefix: &str, v: &serde_json::Value, out: &mut Vec<(String, String)>) {
        let key = |k: &str| {
            if prefix.is_empty() {
                k.to_string()
            } else {
                format!("{prefix}.{k}")
            }
        };
        match v {
            serde_json::Value::Object(map) => {
                for (k, v) in map {
                    walk(&key(k), v, out);
                }
            }
            serde_json::Value::Array(a) if a.len() > 8 => {
                out.push((prefix.to_string(), format!("[{} values]", a.len())))
            }
            serde_json::Value::String(s) => out.push((prefix.to_string(), s.clone())),
            v => out.push((prefix.to_string(), v.to_string())),
        }
    }
    let mut out = Vec::new();
    walk("", v, &mut out);
    out
}
