//! The human-readable summary table of a fit.

use cager::pipeline::FitReport;
use std::fmt::Write;

/// The summary table printed at the end of `cager fit` and `cager demo`, and by `cager info`.
/// `diagonal`: the rest mesh's bounding-box diagonal in scene units, for reports that do not
/// store it (0: `r.diagonal`).
pub fn table(r: &FitReport, diagonal: f64) -> String {
    let diag = if r.diagonal > 0.0 {
        r.diagonal
    } else {
        diagonal
    };
    // Errors are % of the diagonal; artists also need them in the scene's own units.
    let pct = |p: f64| {
        if diag > 0.0 {
            format!("{p:.4} % of diagonal = {} units", sig(p / 100.0 * diag))
        } else {
            format!("{p:.4} % of diagonal")
        }
    };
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
    if diag > 0.0 {
        row("bounding-box diagonal", format!("{} units", sig(diag)));
    }
    row("RMS error", pct(r.error.rms));
    row("max error", pct(r.error.max));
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
        let cage = if t.cage > 0.0 {
            format!("cage build {:.3} s, ", t.cage)
        } else {
            String::new()
        };
        row(
            "time",
            format!(
                "{cage}read rest {:.3} s, checks {:.3} s, coordinates {:.3} s, precompute {:.3} s, frames {:.3} s, total {:.3} s",
                t.read_rest, t.checks, t.coordinates, t.precompute, t.frames, t.total
            ),
        );
    }
    s
}

/// `x` with 4 significant digits, in plain or scientific notation by its size.
pub fn sig(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        format!("{x}")
    } else if x.abs() < 1e-3 || x.abs() >= 1e5 {
        format!("{x:.3e}")
    } else {
        let digits = (3 - x.abs().log10().floor() as i64).clamp(0, 6) as usize;
        format!("{x:.digits$}")
    }
}
