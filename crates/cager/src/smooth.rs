//! Temporal smoothing of the weakly seen cage directions: each direction's coefficient over
//! time is a 1-D signal, smoothed by the Whittaker smoother (a discrete smoothing spline)
//!
//!   z = argmin Σ_t (z_t − ẑ_t)² + s Σ_t (z_{t+1} − 2 z_t + z_{t−1})²,   (I + s DᵀD) z = ẑ,
//!
//! with D the second difference over time. The system is pentadiagonal and positive definite:
//! a banded Cholesky solves it in O(F) for F frames. [`FixedLag`] is the streaming form: frame t
//! is final once frames t + 1 ..= t + lag have arrived, and is the centre of the smoother
//! solved on the window t − lag ..= t + lag (clipped to the frames there are).
//!
//! The strength s of each direction is either given ([`Strength::Fixed`]) or read from the
//! direction's own signal ([`Strength::Estimated`]): with the coefficient modelled as a motion
//! x_t whose second differences are white (variance q) plus white noise e_t (variance r), the
//! Whittaker smoother is the exact posterior mean for s = r / q, and both variances follow from
//! the autocovariances γ_k of the observed second differences d_t = Δ²ẑ_t
//! (γ₀ = q + 6r, γ₁ = −4r, γ₂ = r): r = max(0, (γ₂ − 4γ₁) / 17), q = γ₀ − 6r.

use crate::geom::dot;
use crate::Point;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// How `FitOptions::smoothing` sets the strengths.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum SmoothingRule {
    /// λ = smoothing · σ₁², s_j = λ / Λ_j: one strength for the sequence, from the spectrum.
    #[default]
    Fixed,
    /// s_j = smoothing · r_j / q_j, each direction's noise over its motion's roughness,
    /// estimated from its own coefficients over the sequence ([`Roughness`]).
    Estimated,
}

impl SmoothingRule {
    /// True for the default rule (serde's `skip_serializing_if`).
    pub fn is_fixed(&self) -> bool {
        *self == SmoothingRule::Fixed
    }
}

impl std::str::FromStr for SmoothingRule {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "fixed" => Ok(SmoothingRule::Fixed),
            "estimated" => Ok(SmoothingRule::Estimated),
            _ => Err(format!(
                "unknown smoothing rule '{s}': expected fixed or estimated"
            )),
        }
    }
}

impl std::fmt::Display for SmoothingRule {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            SmoothingRule::Fixed => "fixed",
            SmoothingRule::Estimated => "estimated",
        })
    }
}

/// Solves (I + s DᵀD) x = y in place for each of the three columns of `y` (F by 3), with D the
/// (F − 2) by F second difference. F < 3 or s = 0 leaves `y` as it is.
pub fn whittaker(y: &mut [[f64; 3]], s: f64) {
    let n = y.len();
    if n < 3 || s <= 0.0 {
        return;
    }
    // The three bands of I + s DᵀD. Row r of D has 1, −2, 1 at columns r, r + 1, r + 2
    // (r = 0 ..= n − 3): diagonal a, first off-diagonal b, second off-diagonal c.
    let row = |r: isize| r >= 0 && r <= n as isize - 3;
    let a = |i: usize| {
        let i = i as isize;
        let d: f64 = [(i - 2, 1.0), (i - 1, 4.0), (i, 1.0)]
            .iter()
            .filter(|(r, _)| row(*r))
            .map(|(_, w)| w)
            .sum();
        1.0 + s * d
    };
    // entry (i, i + 1): rows i − 1 and i, −2 each
    let b = |i: usize| {
        let i = i as isize;
        -2.0 * s * [i - 1, i].iter().filter(|r| row(**r)).count() as f64
    };
    let c = s; // entry (i, i + 2): row i
               // LDLᵀ with unit lower L of bandwidth 2: l1[i] = L(i+1, i), l2[i] = L(i+2, i).
    let mut d = vec![0.0; n];
    let mut l1 = vec![0.0; n];
    let mut l2 = vec![0.0; n];
    for i in 0..n {
        let mut di = a(i);
        if i >= 1 {
            di -= l1[i - 1] * l1[i - 1] * d[i - 1];
        }
        if i >= 2 {
            di -= l2[i - 2] * l2[i - 2] * d[i - 2];
        }
        d[i] = di;
        if i + 1 < n {
            let mut v = b(i);
            if i >= 1 {
                v -= l2[i - 1] * l1[i - 1] * d[i - 1];
            }
            l1[i] = v / di;
        }
        if i + 2 < n {
            l2[i] = c / di;
        }
    }
    for k in 0..3 {
        for i in 0..n {
            let mut v = y[i][k];
            if i >= 1 {
                v -= l1[i - 1] * y[i - 1][k];
            }
            if i >= 2 {
                v -= l2[i - 2] * y[i - 2][k];
            }
            y[i][k] = v;
        }
        for yi in y.iter_mut().zip(&d) {
            yi.0[k] /= yi.1;
        }
        for i in (0..n).rev() {
            let mut v = y[i][k];
            if i + 1 < n {
                v -= l1[i] * y[i + 1][k];
            }
            if i + 2 < n {
                v -= l2[i] * y[i + 2][k];
            }
            y[i][k] = v;
        }
    }
}

/// The largest strength the estimated rule gives (a direction whose signal is all noise): at
/// s = 1e6 the window's solution is already the straight line through it to 1e-6, and the
/// banded system stays well conditioned (condition number about 16 s).
pub const MAX_ESTIMATED_STRENGTH: f64 = 1e6;

/// How each direction's smoothing strength is chosen.
#[derive(Clone, Debug, PartialEq)]
pub enum Strength {
    /// One given strength per direction (0: not smoothed).
    Fixed(Vec<f64>),
    /// Read from each direction's own signal: s_j = scale · r_j / q_j (see the module
    /// documentation) for directions `from .. directions`; those before `from` (the ones the
    /// data fixes, whose noise is the mesh's own) are left as they are.
    Estimated {
        scale: f64,
        from: usize,
        directions: usize,
    },
}

/// Running autocovariances (lags 0, 1, 2) of one direction's second differences over time,
/// pooled over x, y, z: all the estimated rule needs, in O(1) memory per direction.
#[derive(Clone, Debug, Default)]
pub struct Roughness {
    /// The last three values pushed, newest last, and how many there were (at most 3).
    last: [[f64; 3]; 3],
    seen: usize,
    /// The last two second differences, newest last.
    d: [[f64; 3]; 2],
    /// Σ d_t·d_{t−k} and the number of terms, k = 0, 1, 2.
    sum: [f64; 3],
    count: [usize; 3],
}

impl Roughness {
    /// Adds the next frame's coefficient (x, y, z).
    pub fn push(&mut self, v: [f64; 3]) {
        self.last = [self.last[1], self.last[2], v];
        self.seen += 1;
        if self.seen < 3 {
            return;
        }
        let [a, b, c] = self.last;
        let d = [0, 1, 2].map(|k| a[k] - 2.0 * b[k] + c[k]);
        let nd = self.seen - 2; // second differences so far, d included
        self.sum[0] += dot(d, d);
        self.count[0] += 1;
        if nd >= 2 {
            self.sum[1] += dot(d, self.d[1]);
            self.count[1] += 1;
        }
        if nd >= 3 {
            self.sum[2] += dot(d, self.d[0]);
            self.count[2] += 1;
        }
        self.d = [self.d[1], d];
    }

    /// The noise variance r and the motion's roughness q (per coordinate), from what was
    /// pushed; `None` before four frames (two lags of second differences).
    pub fn variances(&self) -> Option<(f64, f64)> {
        if self.count[2] == 0 {
            return None;
        }
        let g = [0, 1, 2].map(|k| self.sum[k] / (3.0 * self.count[k] as f64));
        let r = ((g[2] - 4.0 * g[1]) / 17.0).max(0.0);
        Some((r, g[0] - 6.0 * r))
    }

    /// The Whittaker strength s = scale · r / q, in [0, [`MAX_ESTIMATED_STRENGTH`]] (0 before
    /// four frames, or when the signal shows no noise).
    pub fn strength(&self, scale: f64) -> f64 {
        match self.variances() {
            Some((r, _)) if r <= 0.0 => 0.0,
            Some((r, q)) if q > r / MAX_ESTIMATED_STRENGTH => {
                (scale * r / q).min(MAX_ESTIMATED_STRENGTH)
            }
            Some(_) => MAX_ESTIMATED_STRENGTH,
            None => 0.0,
        }
    }
}

impl Strength {
    /// The strengths of `z` (F frames of m coefficients): the given ones, or each direction's
    /// estimate from all of `z`.
    pub fn resolve(&self, z: &[Vec<Point>]) -> Vec<f64> {
        match self {
            Strength::Fixed(s) => s.clone(),
            Strength::Estimated {
                scale,
                from,
                directions,
            } => (0..*directions)
                .map(|j| {
                    if j < *from {
                        return 0.0;
                    }
                    let mut r = Roughness::default();
                    z.iter().for_each(|f| r.push(f[j]));
                    r.strength(*scale)
                })
                .collect(),
        }
    }
}

/// Smooths every direction of a whole sequence: `z` holds F frames of m coefficients (m by 3
/// each), `strength` the m smoothing strengths (0: left as it is).
pub fn smooth_sequence(z: &mut [Vec<Point>], strength: &[f64]) {
    let mut col = vec![[0.0; 3]; z.len()];
    for (j, &s) in strength.iter().enumerate() {
        if s <= 0.0 {
            continue;
        }
        for (c, f) in col.iter_mut().zip(z.iter()) {
            *c = f[j];
        }
        whittaker(&mut col, s);
        for (c, f) in col.iter().zip(z.iter_mut()) {
            f[j] = *c;
        }
    }
}

/// The streaming smoother: push each frame's raw coefficients, receive each frame's smoothed
/// ones `lag` frames later (and the last `lag` from [`FixedLag::finish`]).
///
/// Memory: 2 · lag + 1 frames of m coefficients. Cost per frame: one banded solve of at most
/// 2 · lag + 1 unknowns per smoothed direction and coordinate. With [`Strength::Estimated`],
/// frame t is smoothed with the strengths estimated from frames 0 ..= t + lag (all pushed so
/// far), three running sums per direction.
pub struct FixedLag {
    rule: Strength,
    /// The estimated rule's running moments, one per direction.
    roughness: Vec<Roughness>,
    lag: usize,
    /// Raw coefficients of frames `first ..`, at most 2 · lag + 1 of them.
    window: VecDeque<Vec<Point>>,
    /// Index of the window's first frame.
    first: usize,
    /// Next frame to emit.
    next: usize,
    /// Frames pushed.
    pushed: usize,
}

impl FixedLag {
    /// A smoother with one strength per direction (given, 0: not smoothed; or estimated) and
    /// `lag` frames of look-ahead.
    pub fn new(rule: Strength, lag: usize) -> Self {
        let roughness = match &rule {
            Strength::Fixed(_) => Vec::new(),
            Strength::Estimated { directions, .. } => vec![Roughness::default(); *directions],
        };
        FixedLag {
            rule,
            roughness,
            lag,
            window: VecDeque::new(),
            first: 0,
            next: 0,
            pushed: 0,
        }
    }

    /// Adds the next frame's raw coefficients (m by 3); returns the frame that became final, if
    /// one did.
    pub fn push(&mut self, z: Vec<Point>) -> Option<Vec<Point>> {
        for (r, v) in self.roughness.iter_mut().zip(&z) {
            r.push(*v);
        }
        self.window.push_back(z);
        self.pushed += 1;
        if self.pushed > self.next + self.lag {
            Some(self.emit())
        } else {
            None
        }
    }

    /// The frames still held, smoothed with what the sequence has left (call once, at the end).
    pub fn finish(&mut self) -> Vec<Vec<Point>> {
        let mut out = Vec::new();
        while self.next < self.pushed {
            out.push(self.emit());
        }
        out
    }

    /// Smooths the window around frame `next` and returns that frame.
    fn emit(&mut self) -> Vec<Point> {
        // Drop frames more than `lag` before the one to emit.
        while self.first + self.lag < self.next {
            self.window.pop_front();
            self.first += 1;
        }
        let end = (self.next + self.lag + 1).min(self.pushed);
        let frames: Vec<&Vec<Point>> = self.window.iter().take(end - self.first).collect();
        let at = self.next - self.first;
        let mut out = frames[at].clone();
        let mut col = vec![[0.0; 3]; frames.len()];
        let strength: Vec<f64> = match &self.rule {
            Strength::Fixed(s) => s.clone(),
            Strength::Estimated { scale, from, .. } => self
                .roughness
                .iter()
                .enumerate()
                .map(|(j, r)| if j < *from { 0.0 } else { r.strength(*scale) })
                .collect(),
        };
        for (j, &s) in strength.iter().enumerate() {
            if s <= 0.0 {
                continue;
            }
            for (c, f) in col.iter_mut().zip(&frames) {
                *c = f[j];
            }
            whittaker(&mut col, s);
            out[j] = col[at];
        }
        self.next += 1;
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Dense (I + s DᵀD) x for checking the banded solve.
    fn apply(x: &[[f64; 3]], s: f64) -> Vec<[f64; 3]> {
        let n = x.len();
        let mut y = x.to_vec();
        for t in 1..n - 1 {
            for k in 0..3 {
                let d = x[t + 1][k] - 2.0 * x[t][k] + x[t - 1][k];
                y[t - 1][k] += s * d;
                y[t][k] -= 2.0 * s * d;
                y[t + 1][k] += s * d;
            }
        }
        y
    }

    #[test]
    fn banded_solve_inverts_the_pentadiagonal_system() {
        for n in [3usize, 4, 5, 9, 40] {
            let x: Vec<[f64; 3]> = (0..n)
                .map(|i| {
                    let t = i as f64;
                    [t.sin(), (0.3 * t).cos() * t, ((i * 7919) % 13) as f64]
                })
                .collect();
            let mut y = apply(&x, 250.0);
            whittaker(&mut y, 250.0);
            for (a, b) in x.iter().zip(&y) {
                for k in 0..3 {
                    assert!(
                        (a[k] - b[k]).abs() < 1e-8 * (1.0 + a[k].abs()),
                        "{n}: {a:?} {b:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn a_straight_line_passes_and_noise_is_damped() {
        let line: Vec<[f64; 3]> = (0..30).map(|i| [i as f64, 2.0, -0.5 * i as f64]).collect();
        let mut y = line.clone();
        whittaker(&mut y, 1e4);
        for (a, b) in line.iter().zip(&y) {
            for k in 0..3 {
                assert!((a[k] - b[k]).abs() < 1e-8);
            }
        }
        let noisy: Vec<[f64; 3]> = (0..30)
            .map(|i| [if i % 2 == 0 { 1.0 } else { -1.0 }; 3])
            .collect();
        let mut y = noisy.clone();
        whittaker(&mut y, 10.0);
        let rough = |v: &[[f64; 3]]| -> f64 {
            v.windows(3)
                .map(|w| (w[2][0] - 2.0 * w[1][0] + w[0][0]).abs())
                .sum()
        };
        assert!(rough(&y) < 0.05 * rough(&noisy));
    }

    #[test]
    fn fixed_lag_with_a_long_lag_is_the_whole_sequence_smoother() {
        let raw: Vec<Vec<Point>> = (0..12)
            .map(|t| {
                (0..3)
                    .map(|j| {
                        let v = ((t * 31 + j * 17) % 11) as f64;
                        [v, -v, 0.5 * v]
                    })
                    .collect()
            })
            .collect();
        let strength = vec![0.0, 3.0, 100.0];
        let mut whole = raw.clone();
        smooth_sequence(&mut whole, &strength);
        let mut s = FixedLag::new(Strength::Fixed(strength.clone()), 20);
        let mut out: Vec<Vec<Point>> = raw.iter().filter_map(|z| s.push(z.clone())).collect();
        assert!(out.is_empty());
        out.extend(s.finish());
        assert_eq!(out.len(), raw.len());
        for (a, b) in whole.iter().zip(&out) {
            for (p, q) in a.iter().zip(b) {
                for k in 0..3 {
                    assert!((p[k] - q[k]).abs() < 1e-9);
                }
            }
        }
        // Direction 0 is not smoothed; a short lag emits as it goes and keeps every frame.
        let mut s = FixedLag::new(Strength::Fixed(strength), 2);
        let mut out: Vec<Vec<Point>> = raw.iter().filter_map(|z| s.push(z.clone())).collect();
        assert_eq!(out.len(), raw.len() - 2);
        out.extend(s.finish());
        assert_eq!(out.len(), raw.len());
        for (a, b) in raw.iter().zip(&out) {
            assert_eq!(a[0], b[0]);
        }
    }

    /// A deterministic stand-in for white noise in [−0.5, 0.5).
    fn hash_noise(i: usize) -> f64 {
        ((i as f64 * 12.9898).sin() * 43758.5453).fract().abs() - 0.5
    }

    #[test]
    fn the_estimated_noise_is_the_noise_and_a_smooth_motion_is_left_alone() {
        // A random walk in slope (the model's motion) plus white noise of known variance.
        let (q_true, r_true) = (0.1f64, 0.04f64);
        let n = 4000;
        let mut x = [0.0; 3];
        let mut v = [0.0; 3];
        let mut rough = Roughness::default();
        for t in 0..n {
            for k in 0..3 {
                // uniform on [−0.5, 0.5) has variance 1/12
                v[k] += (12.0 * q_true).sqrt() * hash_noise(3 * t + k + 7);
                x[k] += v[k];
            }
            let y =
                [0, 1, 2].map(|k| x[k] + (12.0 * r_true).sqrt() * hash_noise(3 * t + k + 90001));
            rough.push(y);
        }
        let (r, q) = rough.variances().unwrap();
        assert!((r / r_true - 1.0).abs() < 0.15, "r {r} for {r_true}");
        assert!((q / q_true - 1.0).abs() < 0.3, "q {q} for {q_true}");
        let s = rough.strength(1.0);
        assert!((s / (r_true / q_true) - 1.0).abs() < 0.4, "s {s}");
        // A smooth motion (no noise): its second differences are correlated, not white.
        let mut smooth = Roughness::default();
        for t in 0..200 {
            let a = t as f64 * 0.05;
            smooth.push([a.sin(), (0.7 * a).cos(), a * a * 1e-3]);
        }
        assert_eq!(smooth.strength(1.0), 0.0);
        // Pure noise: smoothed as hard as the rule allows.
        let mut noise = Roughness::default();
        for t in 0..200 {
            noise.push([hash_noise(t), hash_noise(t + 999), 0.0]);
        }
        assert!(noise.strength(1.0) > 100.0, "{}", noise.strength(1.0));
        // Too few frames to estimate: not smoothed.
        let mut few = Roughness::default();
        (0..3).for_each(|t| few.push([hash_noise(t); 3]));
        assert_eq!(few.strength(1.0), 0.0);
    }

    #[test]
    fn the_estimated_rule_streamed_with_a_long_lag_is_the_whole_sequence_one() {
        let raw: Vec<Vec<Point>> = (0..40)
            .map(|t| {
                let a = t as f64 * 0.1;
                vec![
                    [a.sin(), a.cos(), a],
                    [a.sin() + 0.3 * hash_noise(t), 0.2 * hash_noise(t + 50), 1.0],
                ]
            })
            .collect();
        let rule = Strength::Estimated {
            scale: 1.0,
            from: 0,
            directions: 2,
        };
        let strength = rule.resolve(&raw);
        assert_eq!(strength[0], 0.0);
        assert!(strength[1] > 0.0);
        let mut whole = raw.clone();
        smooth_sequence(&mut whole, &strength);
        let mut s = FixedLag::new(rule, 100);
        let mut out: Vec<Vec<Point>> = raw.iter().filter_map(|z| s.push(z.clone())).collect();
        out.extend(s.finish());
        for (a, b) in whole.iter().zip(&out) {
            for (p, q) in a.iter().zip(b) {
                for k in 0..3 {
                    assert!((p[k] - q[k]).abs() < 1e-9);
                }
            }
        }
    }
}
