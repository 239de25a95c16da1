//! Triangle meshes as plain arrays, and the geometric checks every input goes through.

use crate::geom::Aabb;
use crate::{Error, Result};

/// A point in 3D.
pub type Point = [f64; 3];

/// Triangle mesh as plain arrays (libigl style).
///
/// * `vertices`  #V by 3 positions, in the file's order (correspondence across frames relies on it)
/// * `faces`     #F by 3 zero-based vertex indices, counter-clockwise seen from outside
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriMesh {
    pub vertices: Vec<Point>,
    pub faces: Vec<[usize; 3]>,
}

impl TriMesh {
    /// A mesh from positions and triangles (no checks; see [`TriMesh::validate_indices`]).
    pub fn new(vertices: Vec<Point>, faces: Vec<[usize; 3]>) -> Self {
        TriMesh { vertices, faces }
    }

    /// Errors if a face index is out of range or a coordinate is not finite; `what` names the mesh.
    pub fn validate_indices(&self, what: &str) -> Result<()> {
        let n = self.vertices.len();
        if let Some((i, v)) = self
            .vertices
            .iter()
            .enumerate()
            .find(|(_, v)| !v.iter().all(|c| c.is_finite()))
        {
            return Err(Error::Invalid(format!(
                "{what}: vertex {i} has a non-finite coordinate {v:?}"
            )));
        }
        if let Some((f, t)) = self
            .faces
            .iter()
            .enumerate()
            .find(|(_, t)| t.iter().any(|&i| i >= n))
        {
            return Err(Error::Invalid(format!(
                "{what}: face {f} {t:?} refers to a vertex beyond the {n} vertices"
            )));
        }
        Ok(())
    }
}

/// Axis-aligned bounding box of `points` as (min, max); `None` for no points.
pub fn bounding_box(points: &[Point]) -> Option<(Point, Point)> {
    Aabb::of(points.iter().copied()).map(|b| (b.min, b.max))
}

/// Length of the bounding-box diagonal of `points` (0 for no points): the unit of every error.
pub fn bounding_box_diagonal(points: &[Point]) -> f64 {
    Aabb::of(points.iter().copied()).map_or(0.0, |b| b.diagonal())
}
