//! Error and quality measures, one definition each, shared by every command and benchmark.
//!
//! * RMS and max error: per-vertex Euclidean distance, in % of the rest bounding-box diagonal.
//! * KG error (Karni & Gotsman): 100 · ‖A − A′‖_F / ‖A − per-frame centroid‖_F.
//! * Jitter: mean over frames and vertices of ‖x_{k+1} − 2 x_k + x_{k−1}‖; the *jitter ratio*
//!   is the cages' jitter over the mesh's.
//! * Extent: the largest fitted-cage bounding-box diagonal over the rest cage's.
//! * Compression ratio: 1 − stored floats / raw floats, with stored = 3m·F (cages) + 3n + 3m
//!   (rest mesh and rest cage) and raw = 3n·F; bits per vertex per frame counts the stored cage
//!   floats at 32 bits over n·F.

use crate::mesh::bounding_box_diagonal;
use crate::Point;
use serde::{Deserialize, Serialize};

/// Error of one frame.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FrameError {
    /// RMS vertex error, % of the diagonal.
    pub rms: f64,
    /// Largest vertex error, % of the diagonal.
    pub max: f64,
    /// KG error of this frame alone.
    pub kg: f64,
}

/// Errors over a whole sequence.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SequenceError {
    /// RMS over every vertex of every frame, % of the diagonal.
    pub rms: f64,
    /// Largest vertex error of any frame, % of the diagonal.
    pub max: f64,
    /// KG error of the whole sequence.
    pub kg: f64,
    /// The frame with the largest RMS error, and that error.
    pub worst_frame: usize,
    pub worst_frame_rms: f64,
}

/// Sums of squared distances and the centred norm of one frame.
fn frame_sums(reference: &[Point], approx: &[Point]) -> (f64, f64, f64) {
    assert_eq!(
        reference.len(),
        approx.len(),
        "frame and approximation differ in size"
    );
    let n = reference.len().max(1) as f64;
    let mut c = [0.0; 3];
    for p in reference {
        for k in 0..3 {
            c[k] += p[k];
        }
    }
    let c = c.map(|x| x / n);
    let (mut err2, mut cen2, mut max2) = (0.0, 0.0, 0.0f64);
    for (p, q) in reference.iter().zip(approx) {
        let d2: f64 = (0..3).map(|k| (p[k] - q[k]).powi(2)).sum();
        err2 += d2;
        max2 = max2.max(d2);
        cen2 += (0..3).map(|k| (p[k] - c[k]).powi(2)).sum::<f64>();
    }
    (err2, cen2, max2)
}

/// Error of `approx` against `reference` (both n by 3), with `diag` the unit length.
pub fn frame_error(reference: &[Point], approx: &[Point], diag: f64) -> FrameError {
    let (err2, cen2, max2) = frame_sums(reference, approx);
    let n = reference.len().max(1) as f64;
    FrameError {
        rms: 100.0 * (err2 / n).sqrt() / diag,
        max: 100.0 * max2.sqrt() / diag,
        kg: kg(err2, cen2),
    }
}

fn kg(err2: f64, cen2: f64) -> f64 {
    if cen2 > 0.0 {
        100.0 * (err2 / cen2).sqrt()
    } else if err2 == 0.0 {
        0.0
    } else {
        f64::INFINITY
    }
}

/// Streams frames in order and accumulates the sequence error; memory does not grow with frames
/// beyond one [`FrameError`] each.
#[derive(Clone, Debug)]
pub struct ErrorAccumulator {
    diag: f64,
    err2: f64,
    cen2: f64,
    max2: f64,
    count: f64,
    frames: Vec<FrameError>,
}

impl ErrorAccumulator {
    /// A new accumulator with `diag` as the unit length (the rest mesh's bounding-box diagonal).
    pub fn new(diag: f64) -> Self {
        ErrorAccumulator {
            diag,
            err2: 0.0,
            cen2: 0.0,
            max2: 0.0,
            count: 0.0,
            frames: Vec::new(),
        }
    }
    /// Adds the next frame (reference and approximation, n by 3 each) and returns its error.
    pub fn push(&mut self, reference: &[Point], approx: &[Point]) -> FrameError {
        let (err2, cen2, max2) = frame_sums(reference, approx);
        self.err2 += err2;
        self.cen2 += cen2;
        self.max2 = self.max2.max(max2);
        self.count += reference.len() as f64;
        let n = reference.len().max(1) as f64;
        let fe = FrameError {
            rms: 100.0 * (err2 / n).sqrt() / self.diag,
            max: 100.0 * max2.sqrt() / self.diag,
            kg: kg(err2, cen2),
        };
        self.frames.push(fe);
        fe
    }
    /// Per-frame errors so far.
    pub fn frames(&self) -> &[FrameError] {
        &self.frames
    }
    /// The sequence error so far.
    pub fn total(&self) -> SequenceError {
        let (worst_frame, worst_frame_rms) =
            self.frames
                .iter()
                .enumerate()
                .fold(
                    (0, 0.0),
                    |(bi, bv), (i, f)| if f.rms > bv { (i, f.rms) } else { (bi, bv) },
                );
        SequenceError {
            rms: 100.0 * (self.err2 / self.count.max(1.0)).sqrt() / self.diag,
            max: 100.0 * self.max2.sqrt() / self.diag,
            kg: kg(self.err2, self.cen2),
            worst_frame,
            worst_frame_rms,
        }
    }
}

/// Streams a point-set sequence and accumulates its jitter (mean norm of the second
/// time-difference) and its extent (largest bounding-box diagonal).
#[derive(Clone, Debug, Default)]
pub struct MotionAccumulator {
    prev2: Option<Vec<Point>>,
    prev1: Option<Vec<Point>>,
    sum: f64,
    count: usize,
    per_frame: Vec<f64>,
    max_diag: f64,
}

impl MotionAccumulator {
    /// A new, empty accumulator.
    pub fn new() -> Self {
        Self::default()
    }
    /// Adds the next point set (same size every time).
    pub fn push(&mut self, x: &[Point]) {
        self.max_diag = self.max_diag.max(bounding_box_diagonal(x));
        if let (Some(a), Some(b)) = (&self.prev2, &self.prev1) {
            let s: f64 = a
                .iter()
                .zip(b)
                .zip(x)
                .map(|((a, b), c)| {
                    let d = [
                        c[0] - 2.0 * b[0] + a[0],
                        c[1] - 2.0 * b[1] + a[1],
                        c[2] - 2.0 * b[2] + a[2],
                    ];
                    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
                })
                .sum();
            self.sum += s;
            self.count += x.len();
            self.per_frame.push(s / x.len().max(1) as f64);
        }
        self.prev2 = self.prev1.take();
        self.prev1 = Some(x.to_vec());
    }
    /// Mean second time-difference norm (0 with fewer than three frames).
    pub fn jitter(&self) -> f64 {
        if self.count == 0 {
            0.0
        } else {
            self.sum / self.count as f64
        }
    }
    /// Jitter of each frame that has two predecessors (frames 1..F−1, the middle of each triple).
    pub fn per_frame(&self) -> &[f64] {
        &self.per_frame
    }
    /// Largest bounding-box diagonal seen.
    pub fn max_diagonal(&self) -> f64 {
        self.max_diag
    }
}

/// Cage jitter over mesh jitter (1 when both are still).
pub fn jitter_ratio(cage_jitter: f64, mesh_jitter: f64) -> f64 {
    if mesh_jitter > 0.0 {
        cage_jitter / mesh_jitter
    } else if cage_jitter == 0.0 {
        1.0
    } else {
        f64::INFINITY
    }
}

/// Storage figures of a cage representation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Compression {
    /// 1 − stored floats / raw floats.
    pub ratio: f64,
    /// Stored cage bits (32-bit floats) per mesh vertex per frame.
    pub bits_per_vertex_per_frame: f64,
    pub stored_floats: u64,
    pub raw_floats: u64,
}

/// Compression of `frames` frames of an `n`-vertex mesh by `m`-vertex cages (module docs).
///
/// ```
/// // crane: 10002 vertices, a 252-vertex cage, 175 frames.
/// let c = cager::metrics::compression(10002, 252, 175);
/// assert!((c.ratio - 0.96895).abs() < 1e-4);
/// assert!((c.bits_per_vertex_per_frame - 32.0 * 3.0 * 252.0 / 10002.0).abs() < 1e-12);
/// ```
pub fn compression(n: usize, m: usize, frames: usize) -> Compression {
    let (n, m, f) = (n as u64, m as u64, frames as u64);
    let stored = 3 * m * f + 3 * n + 3 * m;
    let raw = 3 * n * f;
    Compression {
        ratio: if raw > 0 {
            1.0 - stored as f64 / raw as f64
        } else {
            0.0
        },
        bits_per_vertex_per_frame: if n * f > 0 {
            32.0 * (3 * m * f) as f64 / (n * f) as f64
        } else {
            0.0
        },
        stored_floats: stored,
        raw_floats: raw,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_of_a_known_offset() {
        // Unit cube corners; approximation shifted by 0.03 along x: every error is 0.03.
        let a: Vec<Point> = (0..8)
            .map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64])
            .collect();
        let b: Vec<Point> = a.iter().map(|p| [p[0] + 0.03, p[1], p[2]]).collect();
        let diag = 3f64.sqrt();
        let e = frame_error(&a, &b, diag);
        assert!((e.rms - 3.0 / diag).abs() < 1e-12);
        assert!((e.max - 3.0 / diag).abs() < 1e-12);
        // ‖A − centroid‖² = 8 · 0.75 = 6; ‖A − B‖² = 8 · 0.0009.
        assert!((e.kg - 100.0 * (0.0072f64 / 6.0).sqrt()).abs() < 1e-12);
        let mut acc = ErrorAccumulator::new(diag);
        acc.push(&a, &a);
        acc.push(&a, &b);
        let t = acc.total();
        assert_eq!(t.worst_frame, 1);
        assert!((t.rms - e.rms / 2f64.sqrt()).abs() < 1e-12);
        assert!((t.max - e.max).abs() < 1e-12);
    }

    #[test]
    fn jitter_of_uniform_motion_is_zero_and_of_a_kick_is_known() {
        let mut m = MotionAccumulator::new();
        for k in 0..5 {
            m.push(&[[k as f64, 0.0, 0.0], [0.0, 2.0 * k as f64, 0.0]]);
        }
        assert_eq!(m.jitter(), 0.0);
        let mut j = MotionAccumulator::new();
        for x in [0.0, 0.0, 1.0, 0.0] {
            j.push(&[[x, 0.0, 0.0]]);
        }
        // Second differences: 1, −2 → mean norm 1.5.
        assert!((j.jitter() - 1.5).abs() < 1e-15);
        assert_eq!(j.per_frame(), &[1.0, 2.0]);
        assert!((j.max_diagonal() - 0.0).abs() < 1e-15);
        assert!((jitter_ratio(3.0, 1.5) - 2.0).abs() < 1e-15);
    }

    #[test]
    fn compression_counts_floats() {
        let c = compression(10_000, 100, 100);
        assert_eq!(c.raw_floats, 3_000_000);
        assert_eq!(c.stored_floats, 30_000 + 30_000 + 300);
        assert!((c.ratio - (1.0 - 60_300.0 / 3_000_000.0)).abs() < 1e-15);
        assert!((c.bits_per_vertex_per_frame - 0.96).abs() < 1e-12);
    }
}
