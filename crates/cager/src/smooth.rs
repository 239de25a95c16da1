//! Temporal smoothing of the weakly seen cage directions: each direction's coefficient over
//! time is a 1-D signal, smoothed by the Whittaker smoother (a discrete smoothing spline)
//!
//!   z = argmin Σ_t (z_t − ẑ_t)² + s Σ_t (z_{t+1} − 2 z_t + z_{t−1})²,   (I + s DᵀD) z = ẑ,
//!
//! with D the second difference over time. The system is pentadiagonal and positive definite:
//! a banded Cholesky solves it in O(F) for F frames. [`FixedLag`] is the streaming form: frame t
//! is final once frames t + 1 ..= t + lag have arrived, and is the centre of the smoother
//! solved on the window t − lag ..= t + lag (clipped to the frames there are).

use crate::Point;
use std::collections::VecDeque;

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
/// 2 · lag + 1 unknowns per smoothed direction and coordinate.
pub struct FixedLag {
    strength: Vec<f64>,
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
    /// A smoother with one strength per direction (0: not smoothed) and `lag` frames of
    /// look-ahead.
    pub fn new(strength: Vec<f64>, lag: usize) -> Self {
        FixedLag {
            strength,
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
        for (j, &s) in self.strength.iter().enumerate() {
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
        let mut s = FixedLag::new(strength.clone(), 20);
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
        let mut s = FixedLag::new(strength, 2);
        let mut out: Vec<Vec<Point>> = raw.iter().filter_map(|z| s.push(z.clone())).collect();
        assert_eq!(out.len(), raw.len() - 2);
        out.extend(s.finish());
        assert_eq!(out.len(), raw.len());
        for (a, b) in raw.iter().zip(&out) {
            assert_eq!(a[0], b[0]);
        }
    }
}
