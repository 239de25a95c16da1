//! Laplacians of the cage: the geometric prior that fixes the directions the data cannot.

use crate::geom::{cross, dot, norm, sub};
use crate::{Error, Point, Result};
use faer::Mat;
use serde::{Deserialize, Serialize};

/// Which discrete Laplacian regularises the cage.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum LaplacianKind {
    /// Graph Laplacian with equal neighbour weights: depends on connectivity only.
    #[default]
    Uniform,
    /// Cotangent Laplacian of the rest cage, rows normalised by their diagonal: follows the
    /// rest geometry, so irregular cage triangulations are not penalised for their irregularity.
    Cotangent,
}

impl std::str::FromStr for LaplacianKind {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "uniform" => Ok(LaplacianKind::Uniform),
            "cotangent" | "cotan" => Ok(LaplacianKind::Cotangent),
            _ => Err(format!(
                "unknown Laplacian '{s}': expected uniform or cotangent"
            )),
        }
    }
}

/// Dense Laplacian of a triangle mesh (the cage), unit diagonal.
///
/// * `vertices`  #V by 3 rest positions (used by the cotangent weights)
/// * `faces`     #F by 3 triangles
///
/// Returns L, #V by #V, with L·1 = 0 and L_ii = 1 (rows normalised so that the energy
/// ‖L X‖² does not depend on the cage's scale or valences). Errors on an isolated vertex or,
/// for cotangent weights, a vertex whose weights sum to zero or less.
pub fn cage_laplacian(
    vertices: &[Point],
    faces: &[[usize; 3]],
    kind: LaplacianKind,
) -> Result<Mat<f64>> {
    let m = vertices.len();
    let mut l = Mat::<f64>::zeros(m, m);
    for f in faces {
        for c in 0..3 {
            let (i, j, k) = (f[c], f[(c + 1) % 3], f[(c + 2) % 3]);
            // Edge (j, k) is opposite corner i.
            let w = match kind {
                LaplacianKind::Uniform => 0.5,
                LaplacianKind::Cotangent => {
                    let a = sub(vertices[j], vertices[i]);
                    let b = sub(vertices[k], vertices[i]);
                    let s = norm(cross(a, b));
                    if s <= 0.0 {
                        return Err(Error::Invalid(format!(
                            "cage face {f:?} is degenerate: no cotangent weight at corner {i}"
                        )));
                    }
                    0.5 * dot(a, b) / s
                }
            };
            // Each interior edge is seen from two faces; uniform weights then sum to 1 per edge.
            l[(j, k)] -= w;
            l[(k, j)] -= w;
            l[(j, j)] += w;
            l[(k, k)] += w;
        }
    }
    for i in 0..m {
        let d = l[(i, i)];
        if d.is_nan() || d <= 0.0 {
            return Err(Error::Invalid(format!(
                "cage vertex {i} has no positive Laplacian weight (isolated, or only obtuse neighbours)"
            )));
        }
        for j in 0..m {
            l[(i, j)] /= d;
        }
    }
    Ok(l)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn octahedron() -> (Vec<Point>, Vec<[usize; 3]>) {
        let v = vec![
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
        ];
        let f = vec![
            [0, 2, 4],
            [2, 1, 4],
            [1, 3, 4],
            [3, 0, 4],
            [2, 0, 5],
            [1, 2, 5],
            [3, 1, 5],
            [0, 3, 5],
        ];
        (v, f)
    }

    #[test]
    fn rows_sum_to_zero_and_diagonal_is_one() {
        let (v, f) = octahedron();
        for kind in [LaplacianKind::Uniform, LaplacianKind::Cotangent] {
            let l = cage_laplacian(&v, &f, kind).unwrap();
            for i in 0..6 {
                let s: f64 = (0..6).map(|j| l[(i, j)]).sum();
                assert!(s.abs() < 1e-14, "{kind:?} row {i} sums to {s}");
                assert!((l[(i, i)] - 1.0).abs() < 1e-15);
            }
            // Vertex 0 neighbours 2, 3, 4, 5 equally; not 1 (the antipode).
            assert_eq!(l[(0, 1)], 0.0);
            assert!((l[(0, 2)] + 0.25).abs() < 1e-14, "{kind:?}: {}", l[(0, 2)]);
        }
    }

    #[test]
    fn cotangent_reproduces_flat_linear_functions() {
        // A planar fan: the cotangent Laplacian of a linear function vanishes at the interior vertex.
        let v = vec![
            [0.1, -0.2, 0.0],
            [1.0, 0.0, 0.0],
            [0.3, 1.1, 0.0],
            [-0.9, 0.4, 0.0],
            [-0.5, -1.0, 0.0],
            [0.8, -0.9, 0.0],
        ];
        let f = vec![[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5], [0, 5, 1]];
        let l = cage_laplacian(&v, &f, LaplacianKind::Cotangent).unwrap();
        let lin = |p: Point| 2.0 * p[0] - 3.0 * p[1] + 0.5;
        let r: f64 = (0..6).map(|j| l[(0, j)] * lin(v[j])).sum();
        assert!(r.abs() < 1e-12, "L·linear at the centre = {r}");
        // Uniform weights do not have that property on this irregular fan.
        let u = cage_laplacian(&v, &f, LaplacianKind::Uniform).unwrap();
        let ru: f64 = (0..6).map(|j| u[(0, j)] * lin(v[j])).sum();
        assert!(ru.abs() > 1e-3);
    }

    #[test]
    fn isolated_vertex_is_an_error() {
        let (mut v, f) = octahedron();
        v.push([5.0, 5.0, 5.0]);
        let e = cage_laplacian(&v, &f, LaplacianKind::Uniform).unwrap_err();
        assert!(e.to_string().contains("vertex 6"), "{e}");
    }
}
