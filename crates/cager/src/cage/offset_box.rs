//! The smallest useful cage: a box around the mesh, an offset away from it on every side.
//!
//! Hand-made cages of 8 vertices are boxes (see the cylinder, spring, worm... pairs). The voxel
//! offset plus decimation cannot reach 8 vertices on spiky or wiry shapes (the enclosure and
//! angle checks stop it at 11-19), while a box around the mesh encloses it by construction.

use faer::Mat;

use crate::geom::{norm, sub};
use crate::mesh::bounding_box;
use crate::{Point, TriMesh};

/// Corner order: bit 0 → +axis 0, bit 1 → +axis 1, bit 2 → +axis 2.
const BOX_FACES: [[usize; 3]; 12] = [
    [0, 2, 3],
    [0, 3, 1], // -axis 2
    [4, 5, 7],
    [4, 7, 6], // +axis 2
    [0, 1, 5],
    [0, 5, 4], // -axis 1
    [2, 6, 7],
    [2, 7, 3], // +axis 1
    [0, 4, 6],
    [0, 6, 2], // -axis 0
    [1, 3, 7],
    [1, 7, 5], // +axis 0
];

/// An 8-vertex, 12-triangle outward box around `mesh`, `offset` × its bounding-box diagonal away
/// from the extreme vertices along each box axis.
///
/// Inputs:
///   mesh    #V by 3 vertices (faces unused), at least one vertex
///   offset  gap between mesh and box, as a fraction of the bounding-box diagonal (> 0)
/// Output: the box, in the frame (world axes or the vertices' principal axes) that gives the
///   smaller volume; `None` for a mesh without vertices.
pub fn offset_box(mesh: &TriMesh, offset: f64) -> Option<TriMesh> {
    let (lo, hi) = bounding_box(&mesh.vertices)?;
    let gap = offset * norm(sub(hi, lo));
    let world = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let candidates = [Some(world), principal_axes(&mesh.vertices)];
    candidates
        .into_iter()
        .flatten()
        .map(|axes| box_in_frame(&mesh.vertices, axes, gap))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(cage, _)| cage)
}

/// The box in the frame `axes` (orthonormal rows) and its volume.
fn box_in_frame(vertices: &[Point], axes: [Point; 3], gap: f64) -> (TriMesh, f64) {
    let dotp = |a: Point, b: Point| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    // A right-handed frame keeps the faces outward.
    let [c, d, _] = axes;
    let e = [
        c[1] * d[2] - c[2] * d[1],
        c[2] * d[0] - c[0] * d[2],
        c[0] * d[1] - c[1] * d[0],
    ];
    let axes = [c, d, e];
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for &p in vertices {
        for k in 0..3 {
            let t = dotp(p, axes[k]);
            lo[k] = lo[k].min(t - gap);
            hi[k] = hi[k].max(t + gap);
        }
    }
    let corners = (0..8)
        .map(|i| {
            let t: [f64; 3] = std::array::from_fn(|k| if i >> k & 1 == 1 { hi[k] } else { lo[k] });
            std::array::from_fn(|j| (0..3).map(|k| t[k] * axes[k][j]).sum())
        })
        .collect();
    let volume = (0..3).map(|k| hi[k] - lo[k]).product();
    (TriMesh::new(corners, BOX_FACES.to_vec()), volume)
}

/// Principal axes of the vertices (rows, orthonormal), from the SVD of the centred positions.
fn principal_axes(vertices: &[Point]) -> Option<[Point; 3]> {
    let n = vertices.len() as f64;
    let mean: Point = std::array::from_fn(|k| vertices.iter().map(|p| p[k]).sum::<f64>() / n);
    let mut cov = Mat::<f64>::zeros(3, 3);
    for p in vertices {
        for i in 0..3 {
            for j in 0..3 {
                cov[(i, j)] += (p[i] - mean[i]) * (p[j] - mean[j]);
            }
        }
    }
    let svd = cov.svd().ok()?;
    let v = svd.V();
    let axes: [Point; 3] = std::array::from_fn(|k| std::array::from_fn(|j| v[(j, k)]));
    axes.iter().flatten().all(|x| x.is_finite()).then_some(axes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cage::{prepare_cage, signed_volume, winding_numbers};

    #[test]
    fn encloses_a_rotated_rod_tightly_and_outward() {
        // A thin rod along a diagonal direction: its principal-axes box is far smaller.
        let dir = [1.0 / 3f64.sqrt(); 3];
        let vertices: Vec<Point> = (0..50)
            .flat_map(|i| {
                let t = i as f64 / 49.0;
                [0.0, 0.02].map(|w| [t * dir[0] + w, t * dir[1] - w, t * dir[2]])
            })
            .collect();
        let mesh = TriMesh::new(vertices.clone(), vec![]);
        let cage = offset_box(&mesh, 0.05).unwrap();
        assert_eq!((cage.vertices.len(), cage.faces.len()), (8, 12));
        assert!(signed_volume(&cage.vertices, &cage.faces) > 0.0);
        assert!(prepare_cage(cage.clone(), "box").is_ok());
        let w = winding_numbers(&cage.vertices, &cage.faces, &vertices);
        assert!(w.iter().all(|&w| (w - 1.0).abs() < 1e-9), "{w:?}");
        let aabb_volume = 1.0 / 3f64.sqrt() + 0.1; // ≥ each side of the world box
        assert!(signed_volume(&cage.vertices, &cage.faces) < 0.1 * aabb_volume.powi(3));
    }
}
