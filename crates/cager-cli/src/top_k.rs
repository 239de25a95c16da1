//! `--top-k K`: the meshes Φ C from Φ kept to K coordinates per vertex ([`TopK`]), refitted to
//! the file's own cages, with the gap to the dense product measured on sampled vertices and
//! bounded on every vertex.

use anyhow::{Context, Result};
use cager::coords::{CageCoordinates, Coordinates, MeanValueCage, TopK, Weights};
use cager::mesh::bounding_box_diagonal;
use cager::{Point, TriMesh};

/// Mesh vertices whose dense rows measure the gap (every ⌈n / SAMPLE⌉-th vertex).
const SAMPLE: usize = 1024;

/// What `--top-k` cost, for the summary; gaps are % of the rest mesh's diagonal, over every
/// frame.
#[derive(serde::Serialize, Debug, Clone)]
pub struct Report {
    pub k: usize,
    /// Bytes of the kept indices and weights, and of the dense f64 Φ they stand for.
    pub bytes: usize,
    pub dense_bytes: usize,
    /// Vertices whose dense rows were computed to measure the gap.
    pub sampled_vertices: usize,
    pub gap_max_percent: f64,
    pub gap_rms_percent: f64,
    /// The a-priori bound ([`TopK::bound`]) over every vertex and frame.
    pub bound_percent: f64,
}

impl std::fmt::Display for Report {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "top-{} Φ ({:.1} MB instead of {:.1} MB): gap to the dense Φ·C on {} sampled vertices \
             max {:.3} %, RMS {:.4} % of the diagonal; bound on every vertex {:.2} %",
            self.k,
            self.bytes as f64 / 1e6,
            self.dense_bytes as f64 / 1e6,
            self.sampled_vertices,
            self.gap_max_percent,
            self.gap_rms_percent,
            self.bound_percent
        )
    }
}

/// Top-K Φ of `points` (n by 3) in `rest_cage` under `coords`, its weights fitted to `cages`
/// (F, m by 3 each), and what it costs on them.
pub fn product(
    coords: Coordinates,
    rest_cage: &TriMesh,
    points: &[Point],
    cages: &[Vec<Point>],
    k: usize,
) -> Result<(TopK, Report)> {
    anyhow::ensure!(k >= 1, "--top-k {k}: keep at least 1 coordinate per vertex");
    let (cv, cf) = (&rest_cage.vertices, &rest_cage.faces);
    let n = points.len();
    let sample: Vec<usize> = (0..n).step_by(n.div_ceil(SAMPLE).max(1)).collect();
    let (top, rows) = match coords {
        Coordinates::MeanValue => {
            let mvc = MeanValueCage::new(cv, cf)?;
            let top = TopK::mean_value(&mvc, cv, points, k, Weights::Fitted(cages))?;
            let at: Vec<Point> = sample.iter().map(|&i| points[i]).collect();
            (top, mvc.map_rows(&at, |_, row| row.to_vec())?)
        }
        other => {
            let phi = other
                .compute(cv, cf, points)
                .context("cannot compute the coordinates")?;
            let top = TopK::from_dense(phi.as_ref(), cv, points, k, Weights::Fitted(cages))?;
            let rows = sample
                .iter()
                .map(|&i| (0..phi.ncols()).map(|j| phi[(i, j)]).collect())
                .collect();
            (top, rows)
        }
    };
    let (mut max, mut sq, mut bound) = (0.0f64, 0.0, 0.0f64);
    for c in cages {
        bound = bound.max(top.bound(c)?);
        for (&i, row) in sample.iter().zip(&rows) {
            let (cols, w) = top.row(i);
            let mut d = [0.0; 3];
            for (phi, cj) in row.iter().zip(c) {
                for a in 0..3 {
                    d[a] -= phi * cj[a];
                }
            }
            for (&j, wj) in cols.iter().zip(w) {
                for a in 0..3 {
                    d[a] += wj * c[j as usize][a];
                }
            }
            let d2 = d.iter().map(|x| x * x).sum::<f64>();
            max = max.max(d2.sqrt());
            sq += d2;
        }
    }
    let pct = 100.0 / bounding_box_diagonal(points);
    let count = (sample.len() * cages.len()).max(1) as f64;
    let report = Report {
        k: top.k(),
        bytes: top.bytes(),
        dense_bytes: n * cv.len() * 8,
        sampled_vertices: sample.len(),
        gap_max_percent: max * pct,
        gap_rms_percent: (sq / count).sqrt() * pct,
        bound_percent: bound * pct,
    };
    Ok((top, report))
}
