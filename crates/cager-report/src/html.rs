//! `index.html`: one self-contained offline page (inline CSS, relative image links only) with the
//! summary table of the fit and every image of the report.

use crate::plots::esc;
use cager::container::CagerFile;
use cager::metrics::{FrameError, SequenceError};
use serde_json::Value;
use std::fmt::Write;

/// One rendered frame, as the page lists it.
pub(crate) struct FrameImage {
    pub frame: usize,
    pub name: String,
    /// File name inside the report folder.
    pub file: String,
    /// The frame's error against the input, when it was available.
    pub error: Option<FrameError>,
    /// Why the frame is shown.
    pub why: String,
}

/// Everything the page shows.
pub(crate) struct Page<'a> {
    pub file: &'a CagerFile,
    /// The sequence error measured by the report against the input.
    pub measured: Option<SequenceError>,
    pub frames: &'a [FrameImage],
    /// SVG file names inside the report folder.
    pub plots: &'a [String],
    pub notes: &'a [String],
    pub colour_bar_max: f64,
    /// The largest vertex error of the shown frames.
    pub error_max: f64,
    /// σ(Φ), σ(Φ□), τ.
    pub spectrum: (&'a [f64], &'a [f64], Option<f64>),
    /// The camera and how it was chosen.
    pub view: &'a crate::ViewChoice,
    /// Whether the frame images show the fitted cage.
    pub cage_overlay: bool,
    /// The error bound asked for and the frames above it.
    pub bound: Option<(crate::ErrorBound, &'a [usize])>,
}

const STYLE: &str = "body{font-family:system-ui,sans-serif;margin:2em auto;max-width:1240px;\
color:#222;padding:0 1em}h1{font-size:1.6em}h2{margin-top:1.6em;border-bottom:1px solid #ddd}\
table{border-collapse:collapse;margin:.5em 0}td,th{padding:.25em .8em;border-bottom:1px solid #eee;\
text-align:left}td.n{text-align:right;font-variant-numeric:tabular-nums}img{max-width:100%;\
border:1px solid #ddd;margin:.4em 0}.note{background:#fff4e0;border-left:4px solid #f0a020;\
padding:.5em 1em}figure{margin:1em 0}figcaption{color:#555}";

/// The page as HTML text: what was fitted (input, cage, solver), the images (rest pose, frames,
/// plots), then the tables (summary, parameters) and the fit's warnings.
pub(crate) fn index_html(p: &Page) -> String {
    let h = &p.file.header;
    let edited = cager::edit::edited_frames(&p.file.summary);
    // An edited file keeps the fit's summary under `fit_summary`: its rows describe the cages
    // before the edit.
    let s = match edited {
        Some(_) => &p.file.summary["fit_summary"],
        None => &p.file.summary,
    };
    let mut o = String::new();
    let _ = write!(
        o,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <title>cager report</title><style>{STYLE}</style></head><body>\n\
         <h1>cager report</h1>\n"
    );
    for n in p.notes {
        let _ = writeln!(o, "<p class=\"note\">{}</p>", esc(n));
    }
    if let Some(frames) = &edited {
        o.push_str(&edited_note(p, frames, s));
    }
    o.push_str("<table>\n");
    let input = h.source.clone().unwrap_or_else(|| "not recorded".into());
    let cage = match s.get("cage_source").and_then(Value::as_str) {
        Some(c) => format!("{c}; {} vertices", h.rest_cage.vertices.len()),
        None => format!(
            "{} vertices (its file is not recorded)",
            h.rest_cage.vertices.len()
        ),
    };
    for (k, v) in [
        ("input", input),
        ("cage", cage),
        ("solver", solver_line(&h.params)),
    ] {
        let _ = writeln!(o, "<tr><th>{k}</th><td>{}</td></tr>", esc(&v));
    }
    o.push_str("</table>\n");

    let _ = writeln!(
        o,
        "<h2>Rest pose</h2>\n<figure><img src=\"rest.png\" alt=\"rest mesh, cage and handles\">\
         <figcaption>The rest mesh (grey), its cage (orange wireframe: hidden edges faint) and \
         the handle vertices chosen by maxvol (red dots), from the front (left, the camera of \
         every image: azimuth {:.0}°, elevation {:.0}°; {}) and from the side (right, azimuth \
         {:.0}°).</figcaption></figure>",
        p.view.azimuth_deg,
        p.view.elevation_deg,
        esc(&p.view.rule),
        p.view.side_azimuth_deg
    );

    o.push_str("<h2>Frames</h2>\n");
    if p.frames.iter().any(|f| f.error.is_some()) {
        let _ = writeln!(
            o,
            "<p>Each image shows the input (left) and the reconstruction Φ·C<sub>k</sub> \
             (right) from one camera, the reconstruction coloured by per-vertex error in % of \
             the rest bounding-box diagonal. The colour bar, the same for every frame, runs \
             from 0 to {:.3} %, the {:.0}th percentile of the shown vertex errors, so that \
             the bulk of the error spans the colours; the largest, {:.3} %, and every error \
             above the top share its colour.{}</p>",
            p.colour_bar_max,
            crate::COLOUR_BAR_PERCENTILE,
            p.error_max,
            if p.cage_overlay {
                " The fitted cage of the frame is drawn over the reconstruction (orange: \
                 edges faint where hidden, vertices as dots)."
            } else {
                ""
            }
        );
    }
    for f in p.frames {
        let caption = match &f.error {
            Some(e) => format!(
                "frame {} ({}): RMS {:.4} %, max {:.4} %, KG {:.3}; shown for its {}",
                f.frame, f.name, e.rms, e.max, e.kg, f.why
            ),
            None => format!(
                "frame {} ({}): reconstruction only; shown: {}",
                f.frame, f.name, f.why
            ),
        };
        let _ = writeln!(
            o,
            "<figure><img src=\"{}\" alt=\"frame {}\"><figcaption>{}</figcaption></figure>",
            esc(&f.file),
            f.frame,
            esc(&caption)
        );
    }

    o.push_str("<h2>Plots</h2>\n");
    for plot in p.plots {
        let caption = match plot.as_str() {
            "error.svg" if p.bound.is_some() => {
                "RMS and max vertex error per frame, % of the rest diagonal; dashed: the \
                 error bound asked for."
            }
            "error.svg" => "RMS and max vertex error per frame, % of the rest diagonal.",
            "jitter.svg" => {
                "Jitter per frame: the mean norm of the second temporal difference \
                 x(k+1) − 2x(k) + x(k−1) of the cage vertices (and of the input mesh vertices, \
                 when available), % of the rest diagonal."
            }
            _ => {
                "Singular values of Φ (all rest vertices) and of Φ□ (the handle rows), log \
                 scale; dashed: the cut-off τ·σ₁ below which directions are regularised."
            }
        };
        let _ = writeln!(
            o,
            "<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>",
            esc(plot),
            esc(plot),
            esc(caption)
        );
    }
    let (sp, sh, tau) = p.spectrum;
    if let Some(tau) = tau {
        let below = |s: &[f64]| {
            let cut = tau * s.first().copied().unwrap_or(0.0);
            s.iter().filter(|&&v| v < cut).count()
        };
        let _ = writeln!(
            o,
            "<p>τ = {tau}: {} of the {} singular values of Φ and {} of the {} of Φ□ lie below \
             their cut-off.</p>",
            below(sp),
            sp.len(),
            below(sh),
            sh.len()
        );
    }

    let title = if edited.is_some() {
        "Summary of the fit, before the edit"
    } else {
        "Summary"
    };
    let _ = writeln!(o, "<h2>{title}</h2>\n<table>");
    o.push_str(&summary_rows(p, s));
    if let Some(m) = &p.measured {
        let _ = writeln!(
            o,
            "<tr><th>RMS / max error of these cages, measured by the report</th>\
             <td class=\"n\">{:.4} / {:.4}</td></tr>",
            m.rms, m.max
        );
    }
    if let Some((b, over)) = &p.bound {
        let what = match b.kind {
            cager::codec::ErrorKind::Rms => "RMS",
            cager::codec::ErrorKind::Max => "max",
        };
        let list = if over.is_empty() {
            String::new()
        } else {
            format!(" ({})", cager::edit::index_ranges(over))
        };
        let _ = writeln!(
            o,
            "<tr><th>frames over the {what} bound of {} %</th><td class=\"n\">{} of {}{}</td></tr>",
            b.percent,
            over.len(),
            p.file.frame_count(),
            esc(&list)
        );
    }
    o.push_str("</table>\n");

    o.push_str("<h2>Parameters</h2>\n<table>\n");
    let mut params = Vec::new();
    flatten("", &h.params, &mut params);
    let _ = writeln!(
        o,
        "<tr><th>coordinates</th><td>{}</td></tr>",
        esc(&h.coordinates)
    );
    for (k, v) in params {
        let _ = writeln!(o, "<tr><th>{}</th><td>{}</td></tr>", esc(&k), esc(&v));
    }
    o.push_str("</table>\n");
    if let Some(w) = s.get("warnings").and_then(Value::as_array) {
        if !w.is_empty() {
            o.push_str("<h2>Warnings of the fit</h2>\n<ul>\n");
            for x in w {
                let _ = writeln!(o, "<li>{}</li>", esc(x.as_str().unwrap_or_default()));
            }
            o.push_str("</ul>\n");
        }
    }
    let _ = writeln!(
        o,
        "<p><small>Written by cager-report {}.</small></p>\n</body></html>",
        env!("CARGO_PKG_VERSION")
    );
    o
}

/// The note at the top of an edited file's page: where it came from, what changed, and the
/// error before and after the edit.
fn edited_note(p: &Page, frames: &[usize], before: &Value) -> String {
    let sm = &p.file.summary;
    let err = |v: Option<f64>| v.map_or("unknown".to_string(), |x| format!("{x:.4} %"));
    let after = match &p.measured {
        Some(m) => format!(
            "after the edit (measured now against the input): RMS {}, max {}",
            err(Some(m.rms)),
            err(Some(m.max))
        ),
        None => "after the edit: not measured (the input frames were not available)".into(),
    };
    format!(
        "<p class=\"note\">Edited file, from <code>{}</code>: {} of {} frames changed ({}), \
         {} of {} cage vertices moved. Error before the edit (the fit's): RMS {}, max {}; \
         {}.</p>\n",
        esc(sm["edited_from"].as_str().unwrap_or("?")),
        frames.len(),
        p.file.frame_count(),
        esc(&cager::edit::index_ranges(frames)),
        sm["edited_cage_vertices"],
        p.file.header.rest_cage.vertices.len(),
        err(before.pointer("/error/rms").and_then(Value::as_f64)),
        err(before.pointer("/error/max").and_then(Value::as_f64)),
        esc(&after)
    )
}

/// The solver's settings in one line, from the file's parameters.
fn solver_line(params: &Value) -> String {
    let get = |k: &str| {
        params.pointer(k).map(|v| match v {
            Value::String(s) => s.clone(),
            v => v.to_string(),
        })
    };
    let mut parts = Vec::new();
    for (label, key) in [
        ("τ", "/fit/tau"),
        ("prior weight", "/fit/prior_weight"),
        ("Laplacian", "/fit/laplacian"),
        ("temporal", "/fit/temporal"),
        ("rows", "/fit/rows/kind"),
        ("rotation iterations", "/fit/rotation_iterations"),
        ("rest frame", "/rest"),
    ] {
        if let Some(v) = get(key) {
            let v = if v == "null" {
                "none (hard split)".to_string()
            } else {
                v
            };
            parts.push(format!("{label} {v}"));
        }
    }
    if parts.is_empty() {
        "not recorded".into()
    } else {
        parts.join(", ")
    }
}

/// The summary table's rows (`<tr>` lines) from the fit's summary `s`.
fn summary_rows(p: &Page, s: &Value) -> String {
    let h = &p.file.header;
    let num = |path: &str| s.pointer(path).and_then(Value::as_f64);
    let rows: Vec<(&str, String)> = vec![
        (
            "mesh vertices n",
            int(s, "/mesh_vertices", h.rest_mesh.vertices.len()),
        ),
        ("mesh triangles", h.rest_mesh.faces.len().to_string()),
        (
            "cage vertices m",
            int(s, "/cage_vertices", h.rest_cage.vertices.len()),
        ),
        ("handles", h.handles.len().to_string()),
        ("frames F", int(s, "/frames", p.file.frame_count())),
        ("cond(Φ)", sci(num("/cond_phi"))),
        ("cond(Φ□)", sci(num("/cond_handles"))),
        ("cond(fitted rows)", sci(num("/cond_fitted"))),
        (
            "regularised directions",
            opt_int(s, "/regularised_directions"),
        ),
        ("RMS error (% of diagonal)", fix(num("/error/rms"), 4)),
        ("KG error", fix(num("/error/kg"), 3)),
        ("max error (% of diagonal)", fix(num("/error/max"), 4)),
        ("worst frame (RMS %)", worst(s)),
        ("jitter ratio (cage / mesh)", fix(num("/jitter_ratio"), 3)),
        ("cage extent (over rest cage)", fix(num("/extent"), 3)),
        ("compression ratio", fix(num("/compression/ratio"), 4)),
        (
            "bits / vertex / frame",
            fix(num("/compression/bits_per_vertex_per_frame"), 3),
        ),
        ("time: coordinates (s)", fix(num("/times/coordinates"), 3)),
        ("time: precompute (s)", fix(num("/times/precompute"), 3)),
        ("time: frames (s)", fix(num("/times/frames"), 3)),
        ("time: total fit (s)", fix(num("/times/total"), 3)),
    ];
    let mut o = String::new();
    for (k, v) in rows {
        let _ = writeln!(
            o,
            "<tr><th>{}</th><td class=\"n\">{}</td></tr>",
            esc(k),
            esc(&v)
        );
    }
    o
}

fn int(s: &Value, path: &str, fallback: usize) -> String {
    s.pointer(path)
        .and_then(Value::as_u64)
        .map_or(fallback.to_string(), |v| v.to_string())
}

fn opt_int(s: &Value, path: &str) -> String {
    s.pointer(path)
        .and_then(Value::as_u64)
        .map_or("—".to_string(), |v| v.to_string())
}

fn sci(v: Option<f64>) -> String {
    v.map_or("—".to_string(), |x| format!("{x:.3e}"))
}

fn fix(v: Option<f64>, d: usize) -> String {
    v.map_or("—".to_string(), |x| format!("{x:.d$}"))
}

fn worst(s: &Value) -> String {
    match (
        s.pointer("/error/worst_frame").and_then(Value::as_u64),
        s.pointer("/error/worst_frame_rms").and_then(Value::as_f64),
    ) {
        (Some(k), Some(r)) => format!("{k} ({r:.4})"),
        _ => "—".to_string(),
    }
}

/// `a.b.c = value` rows of a JSON object, in its key order.
fn flatten(prefix: &str, v: &Value, out: &mut Vec<(String, String)>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&key, x, out);
            }
        }
        Value::Null if prefix.is_empty() => {}
        other => out.push((prefix.to_string(), other.to_string())),
    }
}
