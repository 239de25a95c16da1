//! Line plots as self-contained SVG (written by hand: no font or plotting dependency; browsers
//! render it offline): error per frame, jitter per frame, singular value spectra.
//!
//! Every series is one `<polyline class="series" data-name=".." data-count="N">` with N points;
//! every horizontal marker is one `<line class="marker" data-value="v">`, so tests and scripts
//! can read the plots back.

use crate::colour::{nice_ticks, tick_decimals};
use cager::metrics::FrameError;
use std::fmt::Write;

/// One polyline of a plot.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    pub name: String,
    /// CSS colour.
    pub colour: String,
    /// (x, y) points in data units, drawn in this order.
    pub points: Vec<(f64, f64)>,
}

/// A horizontal line across the plot at `value` (e.g. a cut-off), with a label.
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    pub value: f64,
    pub label: String,
    pub colour: String,
}

/// A plot: axes, series and markers.
#[derive(Clone, Debug, PartialEq)]
pub struct Plot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// Logarithmic y axis (values <= 0 are left out).
    pub log_y: bool,
    pub series: Vec<Series>,
    pub markers: Vec<Marker>,
}

const W: f64 = 720.0;
const H: f64 = 360.0;
const LEFT: f64 = 78.0;
const RIGHT: f64 = 20.0;
const TOP: f64 = 34.0;
const BOTTOM: f64 = 50.0;

/// Error per frame: RMS and max vertex error, % of the rest bounding-box diagonal.
///
/// * `errors`  F per-frame errors (index = frame)
pub fn error_plot(errors: &[FrameError]) -> Plot {
    let pts = |f: fn(&FrameError) -> f64| -> Vec<(f64, f64)> {
        errors
            .iter()
            .enumerate()
            .map(|(k, e)| (k as f64, f(e)))
            .collect()
    };
    Plot {
        title: "Reconstruction error per frame".into(),
        x_label: "frame".into(),
        y_label: "% of the bounding-box diagonal".into(),
        log_y: false,
        series: vec![
            Series {
                name: "max".into(),
                colour: "#d62728".into(),
                points: pts(|e| e.max),
            },
            Series {
                name: "RMS".into(),
                colour: "#1f77b4".into(),
                points: pts(|e| e.rms),
            },
        ],
        markers: Vec::new(),
    }
}

/// Jitter per frame: mean over vertices of ‖x(k+1) − 2 x(k) + x(k−1)‖ (the second temporal
/// difference, an acceleration), % of the rest bounding-box diagonal, for frames 1..F−2.
///
/// * `cage`  F−2 values of the fitted cages (frames 1..F−2), absolute units
/// * `mesh`  the same for the input frames, when they are available
/// * `diag`  the rest mesh's bounding-box diagonal (the unit)
pub fn jitter_plot(cage: &[f64], mesh: Option<&[f64]>, diag: f64) -> Plot {
    let pts = |v: &[f64]| -> Vec<(f64, f64)> {
        v.iter()
            .enumerate()
            .map(|(i, &j)| ((i + 1) as f64, 100.0 * j / diag))
            .collect()
    };
    let mut series = vec![Series {
        name: "cage".into(),
        colour: "#ff7f0e".into(),
        points: pts(cage),
    }];
    if let Some(m) = mesh {
        series.push(Series {
            name: "input mesh".into(),
            colour: "#2ca02c".into(),
            points: pts(m),
        });
    }
    Plot {
        title: "Jitter per frame: mean |x(k+1) - 2x(k) + x(k-1)|".into(),
        x_label: "frame".into(),
        y_label: "% of the bounding-box diagonal".into(),
        log_y: false,
        series,
        markers: Vec::new(),
    }
}

/// Singular value spectra of Φ (n × m, every rest vertex) and Φ□ (the handle rows), largest
/// first, on a log scale, with the regularisation cut-off τ · σ₁ of each marked.
///
/// * `sigma_phi`, `sigma_handles`  singular values, largest first
/// * `tau`  the fit's relative cut (directions with σ_i / σ₁ < τ are regularised)
pub fn spectrum_plot(sigma_phi: &[f64], sigma_handles: &[f64], tau: Option<f64>) -> Plot {
    let pts = |s: &[f64]| -> Vec<(f64, f64)> {
        s.iter()
            .enumerate()
            .map(|(i, &v)| ((i + 1) as f64, v))
            .collect()
    };
    let (c_phi, c_h) = ("#1f77b4", "#9467bd");
    let mut markers = Vec::new();
    if let Some(tau) = tau {
        for (s, name, colour) in [(sigma_phi, "Φ", c_phi), (sigma_handles, "Φ□", c_h)] {
            if let Some(&s1) = s.first() {
                markers.push(Marker {
                    value: tau * s1,
                    label: format!("cut-off τ·σ₁({name}) = {:.3e}", tau * s1),
                    colour: colour.into(),
                });
            }
        }
    }
    Plot {
        title: "Singular values of Φ and of the handle rows Φ□".into(),
        x_label: "index i".into(),
        y_label: "σ_i".into(),
        log_y: true,
        series: vec![
            Series {
                name: "Φ (all rows)".into(),
                colour: c_phi.into(),
                points: pts(sigma_phi),
            },
            Series {
                name: "Φ□ (handle rows)".into(),
                colour: c_h.into(),
                points: pts(sigma_handles),
            },
        ],
        markers,
    }
}

/// The plot as a standalone SVG document (720 × 360).
pub fn plot_svg(plot: &Plot) -> String {
    let usable = |y: f64| !plot.log_y || y > 0.0;
    let xs = plot
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0));
    let ys = plot
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .chain(plot.markers.iter().map(|m| m.value))
        .filter(|&y| y.is_finite() && usable(y));
    let (x_lo, x_hi) = min_max(xs, (0.0, 1.0));
    let (mut y_lo, mut y_hi) = min_max(ys, if plot.log_y { (0.1, 1.0) } else { (0.0, 1.0) });
    if !plot.log_y {
        y_lo = y_lo.min(0.0);
        y_hi = if y_hi > y_lo { y_hi * 1.05 } else { y_lo + 1.0 };
    } else {
        y_lo = 10f64.powf(y_lo.log10().floor());
        y_hi = 10f64.powf(y_hi.log10().ceil());
        if y_hi <= y_lo {
            y_hi = y_lo * 10.0;
        }
    }
    let x_hi = if x_hi > x_lo { x_hi } else { x_lo + 1.0 };
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let sx = |x: f64| LEFT + (x - x_lo) / (x_hi - x_lo) * pw;
    let sy = |y: f64| {
        let t = if plot.log_y {
            (y.log10() - y_lo.log10()) / (y_hi.log10() - y_lo.log10())
        } else {
            (y - y_lo) / (y_hi - y_lo)
        };
        TOP + (1.0 - t) * ph
    };

    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(s, r#"<rect width="{W}" height="{H}" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{}" y="20" text-anchor="middle" font-size="14" font-weight="bold">{}</text>"#,
        W / 2.0,
        esc(&plot.title)
    );
    // Grid and ticks.
    let x_ticks = nice_ticks(x_lo, x_hi, 8);
    let xd = tick_decimals(&x_ticks);
    for &t in &x_ticks {
        let x = sx(t);
        let _ = writeln!(
            s,
            r##"<line x1="{x:.1}" y1="{TOP}" x2="{x:.1}" y2="{:.1}" stroke="#e4e4e4"/><text x="{x:.1}" y="{:.1}" text-anchor="middle">{t:.xd$}</text>"##,
            TOP + ph,
            TOP + ph + 16.0
        );
    }
    let y_ticks: Vec<f64> = if plot.log_y {
        let (a, b) = (y_lo.log10().round() as i32, y_hi.log10().round() as i32);
        (a..=b).map(|e| 10f64.powi(e)).collect()
    } else {
        nice_ticks(y_lo, y_hi, 6)
    };
    let yd = tick_decimals(&y_ticks);
    for &t in &y_ticks {
        let y = sy(t);
        let label = if plot.log_y {
            format!("1e{}", t.log10().round() as i32)
        } else {
            format!("{t:.yd$}")
        };
        let _ = writeln!(
            s,
            r##"<line x1="{LEFT}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#e4e4e4"/><text x="{:.1}" y="{:.1}" text-anchor="end">{label}</text>"##,
            LEFT + pw,
            LEFT - 6.0,
            y + 4.0
        );
    }
    let _ = writeln!(
        s,
        r##"<rect x="{LEFT}" y="{TOP}" width="{pw}" height="{ph}" fill="none" stroke="#333"/>"##
    );
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
        LEFT + pw / 2.0,
        H - 12.0,
        esc(&plot.x_label)
    );
    let _ = writeln!(
        s,
        r#"<text transform="translate(16 {:.1}) rotate(-90)" text-anchor="middle">{}</text>"#,
        TOP + ph / 2.0,
        esc(&plot.y_label)
    );
    for m in &plot.markers {
        if !(m.value.is_finite() && usable(m.value)) {
            continue;
        }
        let y = sy(m.value);
        let _ = writeln!(
            s,
            r#"<line class="marker" data-value="{:e}" x1="{LEFT}" y1="{y:.2}" x2="{:.1}" y2="{y:.2}" stroke="{}" stroke-dasharray="6 4" stroke-width="1.5"/><text x="{:.1}" y="{:.1}" text-anchor="end" fill="{}">{}</text>"#,
            m.value,
            LEFT + pw,
            esc(&m.colour),
            LEFT + pw - 6.0,
            y - 5.0,
            esc(&m.colour),
            esc(&m.label)
        );
    }
    for (i, series) in plot.series.iter().enumerate() {
        let pts: Vec<String> = series
            .points
            .iter()
            .filter(|p| p.0.is_finite() && p.1.is_finite() && usable(p.1))
            .map(|&(x, y)| format!("{:.2},{:.2}", sx(x), sy(y)))
            .collect();
        let _ = writeln!(
            s,
            r#"<polyline class="series" data-name="{}" data-count="{}" fill="none" stroke="{}" stroke-width="1.6" stroke-linejoin="round" points="{}"/>"#,
            esc(&series.name),
            pts.len(),
            esc(&series.colour),
            pts.join(" ")
        );
        // Legend, top right inside the plot.
        let ly = TOP + 16.0 + 16.0 * i as f64;
        let lx = LEFT + pw - 150.0;
        let _ = writeln!(
            s,
            r#"<line x1="{lx:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="{}" stroke-width="3"/><text x="{:.1}" y="{ly:.1}">{}</text>"#,
            ly - 4.0,
            lx + 18.0,
            ly - 4.0,
            esc(&series.colour),
            lx + 24.0,
            esc(&series.name)
        );
    }
    s.push_str("</svg>\n");
    s
}

fn min_max(values: impl Iterator<Item = f64>, empty: (f64, f64)) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if lo.is_finite() {
        (lo, hi)
    } else {
        empty
    }
}

/// Escapes text for XML and HTML content and attributes.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
