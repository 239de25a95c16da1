//! Line plots as self-contained SVG (written by hand: no font or plotting dependency; browsers
//! render it offline): error per frame, jitter per frame, singular value spectra.
//!
//! Every series is one `<polyline class="series" data-name=".." data-count="N">` with N points;
//! every horizontal marker is one `<line class="marker" data-value="v">`, so tests and scripts
//! can read the plots back. Legends sit in a row above the data (`<g class="legend">`), and a
//! series may use a second y axis on the right (`data-axis="right"`), so that a small curve is
//! not flattened by a large one.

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
    /// Drawn against the right y axis (the plot's `y2_label`) instead of the left one.
    pub right_axis: bool,
}

/// A horizontal line across the plot at `value` (e.g. a cut-off or an error bound), with a
/// label at its end and, when `legend` is set, an entry in the legend row.
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    pub value: f64,
    pub label: String,
    pub colour: String,
    /// Measured on the right y axis (when the plot has one).
    pub right_axis: bool,
    /// Its entry in the legend row, if any.
    pub legend: Option<String>,
}

/// A plot: axes, series and markers.
#[derive(Clone, Debug, PartialEq)]
pub struct Plot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// Label of the right y axis, used by series with `right_axis` (empty: none).
    pub y2_label: String,
    /// Logarithmic y axis (values <= 0 are left out).
    pub log_y: bool,
    pub series: Vec<Series>,
    pub markers: Vec<Marker>,
}

const W: f64 = 720.0;
const H: f64 = 360.0;
const LEFT: f64 = 78.0;
const RIGHT: f64 = 78.0;
/// Title, then the legend row, then the data.
const TOP: f64 = 56.0;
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
        y_label: "RMS, % of the bounding-box diagonal".into(),
        y2_label: "max, % of the bounding-box diagonal".into(),
        log_y: false,
        series: vec![
            Series {
                name: "RMS (left axis)".into(),
                colour: "#1f77b4".into(),
                points: pts(|e| e.rms),
                right_axis: false,
            },
            Series {
                name: "max (right axis)".into(),
                colour: "#d62728".into(),
                points: pts(|e| e.max),
                right_axis: true,
            },
        ],
        markers: Vec::new(),
    }
}

/// Adds the line of `bound` to an [`error_plot`]: on the RMS (left) axis or the max (right)
/// axis, as the bound measures.
pub fn mark_bound(plot: &mut Plot, bound: &crate::ErrorBound) {
    let (what, right_axis) = match bound.kind {
        cager::codec::ErrorKind::Rms => ("RMS", false),
        cager::codec::ErrorKind::Max => ("max", true),
    };
    plot.markers.push(Marker {
        value: bound.percent,
        label: format!("{what} bound {} %", bound.percent),
        colour: "#444444".into(),
        right_axis,
        legend: Some(format!(
            "{what} bound ({} axis)",
            if right_axis { "right" } else { "left" }
        )),
    });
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
        right_axis: false,
    }];
    if let Some(m) = mesh {
        series.push(Series {
            name: "input mesh".into(),
            colour: "#2ca02c".into(),
            points: pts(m),
            right_axis: false,
        });
    }
    Plot {
        title: "Jitter per frame: mean |x(k+1) - 2x(k) + x(k-1)|".into(),
        x_label: "frame".into(),
        y_label: "% of the bounding-box diagonal".into(),
        y2_label: String::new(),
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
                    right_axis: false,
                    legend: None,
                });
            }
        }
    }
    Plot {
        title: "Singular values of Φ and of the handle rows Φ□".into(),
        x_label: "index i".into(),
        y_label: "σ_i".into(),
        y2_label: String::new(),
        log_y: true,
        series: vec![
            Series {
                name: "Φ (all rows)".into(),
                colour: c_phi.into(),
                points: pts(sigma_phi),
                right_axis: false,
            },
            Series {
                name: "Φ□ (handle rows)".into(),
                colour: c_h.into(),
                points: pts(sigma_handles),
                right_axis: false,
            },
        ],
        markers,
    }
}

/// A y axis: its range in data units and whether it is logarithmic.
#[derive(Clone, Copy)]
struct YAxis {
    lo: f64,
    hi: f64,
    log: bool,
}

impl YAxis {
    /// The axis over `ys` (and 0, on a linear axis), padded to round decades on a log one.
    fn over(ys: impl Iterator<Item = f64>, log: bool) -> YAxis {
        let ys = ys.filter(|&y| y.is_finite() && (!log || y > 0.0));
        let (mut lo, mut hi) = min_max(ys, if log { (0.1, 1.0) } else { (0.0, 1.0) });
        if !log {
            lo = lo.min(0.0);
            hi = if hi > lo { hi * 1.05 } else { lo + 1.0 };
        } else {
            lo = 10f64.powf(lo.log10().floor());
            hi = 10f64.powf(hi.log10().ceil());
            if hi <= lo {
                hi = lo * 10.0;
            }
        }
        YAxis { lo, hi, log }
    }

    /// 0 at the bottom, 1 at the top.
    fn t(&self, y: f64) -> f64 {
        if self.log {
            (y.log10() - self.lo.log10()) / (self.hi.log10() - self.lo.log10())
        } else {
            (y - self.lo) / (self.hi - self.lo)
        }
    }

    fn ticks(&self) -> Vec<f64> {
        if self.log {
            let (a, b) = (
                self.lo.log10().round() as i32,
                self.hi.log10().round() as i32,
            );
            (a..=b).map(|e| 10f64.powi(e)).collect()
        } else {
            nice_ticks(self.lo, self.hi, 6)
        }
    }
}

/// The plot as a standalone SVG document (720 × 360).
pub fn plot_svg(plot: &Plot) -> String {
    let usable = |y: f64| !plot.log_y || y > 0.0;
    let xs = plot
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0));
    let axis_of = |right: bool| {
        let ys = plot
            .series
            .iter()
            .filter(|s| s.right_axis == right)
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .chain(
                plot.markers
                    .iter()
                    .filter(|m| m.right_axis == right)
                    .map(|m| m.value),
            );
        YAxis::over(ys, plot.log_y)
    };
    let left = axis_of(false);
    let right = plot
        .series
        .iter()
        .any(|s| s.right_axis)
        .then(|| axis_of(true));
    let (x_lo, x_hi) = min_max(xs, (0.0, 1.0));
    let x_hi = if x_hi > x_lo { x_hi } else { x_lo + 1.0 };
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let sx = |x: f64| LEFT + (x - x_lo) / (x_hi - x_lo) * pw;
    let sy = |axis: &YAxis, y: f64| TOP + (1.0 - axis.t(y)) * ph;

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
    let label = |t: f64, d: usize| {
        if plot.log_y {
            format!("1e{}", t.log10().round() as i32)
        } else {
            format!("{t:.d$}")
        }
    };
    let y_ticks = left.ticks();
    let yd = tick_decimals(&y_ticks);
    for &t in &y_ticks {
        let y = sy(&left, t);
        let _ = writeln!(
            s,
            r##"<line x1="{LEFT}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#e4e4e4"/><text x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"##,
            LEFT + pw,
            LEFT - 6.0,
            y + 4.0,
            label(t, yd)
        );
    }
    if let Some(r) = &right {
        let ticks = r.ticks();
        let d = tick_decimals(&ticks);
        for &t in &ticks {
            let _ = writeln!(
                s,
                r#"<text class="y2" x="{:.1}" y="{:.1}" text-anchor="start">{}</text>"#,
                LEFT + pw + 6.0,
                sy(r, t) + 4.0,
                label(t, d)
            );
        }
        let _ = writeln!(
            s,
            r#"<text transform="translate({:.1} {:.1}) rotate(90)" text-anchor="middle">{}</text>"#,
            W - 16.0,
            TOP + ph / 2.0,
            esc(&plot.y2_label)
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
    for (i, m) in plot.markers.iter().enumerate() {
        if !(m.value.is_finite() && usable(m.value)) {
            continue;
        }
        let axis = match &right {
            Some(r) if m.right_axis => r,
            _ => &left,
        };
        let y = sy(axis, m.value);
        // Labels alternate between the right and left ends (two cut-offs close together do
        // not overprint), on a white halo so that no line strikes them through.
        let (lx, anchor) = if i % 2 == 0 {
            (LEFT + pw - 6.0, "end")
        } else {
            (LEFT + 6.0, "start")
        };
        let _ = writeln!(
            s,
            r#"<line class="marker" data-value="{:e}"{} x1="{LEFT}" y1="{y:.2}" x2="{:.1}" y2="{y:.2}" stroke="{}" stroke-dasharray="6 4" stroke-width="1.5"/>"#,
            m.value,
            if m.right_axis {
                r#" data-axis="right""#
            } else {
                ""
            },
            LEFT + pw,
            esc(&m.colour),
        );
        let _ = writeln!(
            s,
            r#"<text class="marker-label" x="{lx:.1}" y="{:.1}" text-anchor="{anchor}" fill="{}" stroke="white" stroke-width="4" paint-order="stroke">{}</text>"#,
            y - 5.0,
            esc(&m.colour),
            esc(&m.label)
        );
    }
    let mut legend_x = LEFT;
    for series in &plot.series {
        let axis = match &right {
            Some(r) if series.right_axis => r,
            _ => &left,
        };
        let pts: Vec<String> = series
            .points
            .iter()
            .filter(|p| p.0.is_finite() && p.1.is_finite() && usable(p.1))
            .map(|&(x, y)| format!("{:.2},{:.2}", sx(x), sy(axis, y)))
            .collect();
        let _ = writeln!(
            s,
            r#"<polyline class="series" data-name="{}" data-count="{}" data-axis="{}" fill="none" stroke="{}" stroke-width="1.6" stroke-linejoin="round" points="{}"/>"#,
            esc(&series.name),
            pts.len(),
            if series.right_axis { "right" } else { "left" },
            esc(&series.colour),
            pts.join(" ")
        );
        // Legend: one row between the title and the data, left to right.
        let ly = TOP - 12.0;
        let _ = writeln!(
            s,
            r#"<g class="legend"><line x1="{legend_x:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="{}" stroke-width="3"/><text x="{:.1}" y="{ly:.1}">{}</text></g>"#,
            ly - 4.0,
            legend_x + 18.0,
            ly - 4.0,
            esc(&series.colour),
            legend_x + 24.0,
            esc(&series.name)
        );
        legend_x += 24.0 + 7.0 * series.name.chars().count() as f64 + 24.0;
    }
    // Markers join the legend row as dashed lines, so that each is named outside the data.
    for (m, name) in plot
        .markers
        .iter()
        .filter_map(|m| Some((m, m.legend.as_ref()?)))
    {
        let ly = TOP - 12.0;
        let _ = writeln!(
            s,
            r#"<g class="legend"><line x1="{legend_x:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="{}" stroke-width="2" stroke-dasharray="6 4"/><text x="{:.1}" y="{ly:.1}">{}</text></g>"#,
            ly - 4.0,
            legend_x + 18.0,
            ly - 4.0,
            esc(&m.colour),
            legend_x + 24.0,
            esc(name)
        );
        legend_x += 24.0 + 7.0 * name.chars().count() as f64 + 24.0;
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
