//! The human-readable summary table of a fit.

use cager::pipeline::FitReport;
use std::fmt::Write;

/// The summary table printed at the end of `cager fit` and `cager demo`, and by `cager info`.
pub fn table(r: &FitReport) -> String {
    let mut s = String::new();
    let mut row = |k: &str, v: String| {
        let _ = writeln!(s, "  {k:<28} {v}");
    };
    row("mesh vertices (n)", r.mesh_vertices.to_string());
    row("cage vertices (m)", r.cage_vertices.to_string());
    row(
        "frames (F)",
        format!("{} (rest frame {})", r.frames, r.rest_frame),
    );
    row("cond(Φ)", format!("{:.4e}", r.cond_phi));
    row("cond(Φ□) handles", format!("{:.4e}", r.cond_handles));
    row("cond(fitted rows)", format!("{:.4e}", r.cond_fitted));
    row(
        "regularised directions",
        format!("{} of {}", r.regularised_directions, r.cage_vertices),
    );
    row("RMS error", format!("{:.4} % of diagonal", r.error.rms));
    row("max error", format!("{:.4} % of diagonal", r.error.max));
    row("KG error", format!("{:.4}", r.error.kg));
    row(
        "worst frame",
        format!(
            "{} (RMS {:.4} %)",
            r.error.worst_frame, r.error.worst_frame_rms
        ),
    );
    row("cage jitter", format!("{:.3}x the mesh's", r.jitter_ratio));
    row("cage extent", format!("{:.3}x the rest cage", r.extent));
    row(
        "compression",
        format!(
            "{:.2} % ({:.3} bits per vertex per frame)",
            100.0 * r.compression.ratio,
            r.compression.bits_per_vertex_per_frame
        ),
    );
    let t = &r.times;
    // A report read back from a .cager file has no times (they are not stored).
    if t.total > 0.0 {
        row(
            "time",
            format!(
                "read rest {:.3} s, checks {:.3} s, coordinates {:.3} s, precompute {:.3} s, frames {:.3} s, total {:.3} s",
                t.read_rest, t.checks, t.coordinates, t.precompute, t.frames, t.total
            ),
        );
    }
    s
}
