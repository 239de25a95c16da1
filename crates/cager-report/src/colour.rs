//! The error colour map (viridis), its colour bar with labelled ticks, and "nice" tick values
//! shared with the plots.

use crate::render::{Image, Rgb};

/// Viridis (matplotlib's perceptually uniform map) sampled at 9 even steps, 8-bit sRGB.
const VIRIDIS: [[u8; 3]; 9] = [
    [68, 1, 84],
    [71, 44, 122],
    [59, 81, 139],
    [44, 113, 142],
    [33, 144, 141],
    [39, 173, 129],
    [92, 200, 99],
    [170, 220, 50],
    [253, 231, 37],
];

/// The viridis colour of `t` in [0, 1] (clamped; NaN maps to 0), linearly interpolated between
/// the 9 stored samples: `viridis(0)` is dark purple, `viridis(1)` yellow.
pub fn viridis(t: f64) -> Rgb {
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    let x = t * (VIRIDIS.len() - 1) as f64;
    let i = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = (x - i as f64) as f32;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    [0, 1, 2].map(|k| ((1.0 - f) * a[k] as f32 + f * b[k] as f32) / 255.0)
}

/// `colour` as 8-bit values (rounded).
pub fn to_rgb8(colour: Rgb) -> [u8; 3] {
    colour.map(|c| (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8)
}

/// Per-vertex colours of `values` mapped from [0, `max`] to the colour map.
pub fn map_values(values: &[f64], max: f64) -> Vec<Rgb> {
    let inv = if max > 0.0 { 1.0 / max } else { 0.0 };
    values.iter().map(|&v| viridis(v * inv)).collect()
}

/// Font pixel size of the colour bar's labels (16-pixel-high characters).
const TEXT: i64 = 2;

/// Where a colour bar is drawn: the ramp's rectangle in image pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BarRect {
    pub x: i64,
    pub y: i64,
    pub width: i64,
    pub height: i64,
}

/// Draws a vertical colour bar for values in [0, `max`] with tick labels on its right.
///
/// * `rect`   the ramp; its top row is exactly `viridis(1)` (= `max`), its bottom row
///   `viridis(0)` (= 0)
/// * `max`    the value of the top (e.g. % of the diagonal)
/// * `unit`   appended to each tick label (e.g. "%")
/// * `title`  drawn above the bar
pub fn draw_colour_bar(image: &mut Image, rect: BarRect, max: f64, unit: &str, title: &str) {
    let ink = [40, 40, 40];
    let h = rect.height.max(2);
    for row in 0..h {
        let t = 1.0 - row as f64 / (h - 1) as f64;
        image.fill_rect(rect.x, rect.y + row, rect.width, 1, to_rgb8(viridis(t)));
    }
    // Frame around the ramp.
    image.fill_rect(rect.x - 1, rect.y - 1, rect.width + 2, 1, ink);
    image.fill_rect(rect.x - 1, rect.y + h, rect.width + 2, 1, ink);
    image.fill_rect(rect.x - 1, rect.y - 1, 1, h + 2, ink);
    image.fill_rect(rect.x + rect.width, rect.y - 1, 1, h + 2, ink);
    let title_x = rect.x + rect.width / 2 - Image::text_width(title, TEXT) / 2;
    image.draw_text(title_x.max(0), rect.y - 26, title, TEXT, ink);
    if max.is_nan() || max <= 0.0 || max.is_infinite() {
        image.draw_text(rect.x + rect.width + 9, rect.y + h - 8, "0", TEXT, ink);
        return;
    }
    let ticks = nice_ticks(0.0, max, 6);
    let decimals = tick_decimals(&ticks);
    for v in ticks.iter().copied().filter(|&v| v <= max * (1.0 + 1e-9)) {
        let row = ((1.0 - v / max) * (h - 1) as f64).round() as i64;
        let y = rect.y + row;
        image.fill_rect(rect.x + rect.width, y, 6, 1, ink);
        let label = format!("{v:.decimals$}{unit}");
        image.draw_text(rect.x + rect.width + 9, y - 8, &label, TEXT, ink);
    }
}

/// Round tick values covering [lo, hi]: multiples of 1, 2 or 5 × 10^k, about `target` of them,
/// from the first multiple >= lo to the last <= hi.
///
/// ```
/// assert_eq!(cager_report::colour::nice_ticks(0.0, 1.0, 5), vec![0.0, 0.2, 0.4, 0.6, 0.8, 1.0]);
/// ```
pub fn nice_ticks(lo: f64, hi: f64, target: usize) -> Vec<f64> {
    if !lo.is_finite() || !hi.is_finite() || hi <= lo {
        return vec![lo];
    }
    let (mantissa, exp) = nice_step((hi - lo) / target.max(1) as f64);
    // i · mantissa / 10^−exp rounds correctly (0.6, not 0.6000000000000001).
    let value = |i: i64| {
        if exp >= 0 {
            i as f64 * mantissa * 10f64.powi(exp)
        } else {
            i as f64 * mantissa / 10f64.powi(-exp)
        }
    };
    let step = value(1);
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    (first..=last).map(value).collect()
}

/// The 1-2-5 step nearest above `raw`, as (mantissa, power of ten).
fn nice_step(raw: f64) -> (f64, i32) {
    let e = raw.log10().floor() as i32;
    let f = raw / 10f64.powi(e);
    if f <= 1.0 {
        (1.0, e)
    } else if f <= 2.0 {
        (2.0, e)
    } else if f <= 5.0 {
        (5.0, e)
    } else {
        (1.0, e + 1)
    }
}

/// Decimals needed to print every tick distinctly.
pub(crate) fn tick_decimals(ticks: &[f64]) -> usize {
    if ticks.len() < 2 {
        return 2;
    }
    let step = (ticks[1] - ticks[0]).abs();
    if step <= 0.0 {
        return 2;
    }
    (-(step.log10().floor())).clamp(0.0, 8.0) as usize
}
