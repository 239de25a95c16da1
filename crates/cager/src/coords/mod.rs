//! Cage coordinates Φ: each point of a mesh as a fixed linear combination of cage vertices,
//! `x_i = Σ_j Φ_ij CV_j`, so that moving the cage moves the mesh by `Φ · CV'`.
//!
//! [`CageCoordinates`] is the interface every kind of linear cage coordinates implements;
//! [`MeanValue`] (Ju, Schaefer, Warren 2005) is the one CageR uses. Harmonic or Green coordinates
//! can be added as further implementations.

mod dd;
mod mvc;

pub use mvc::{mean_value_coordinates, mean_value_coordinates_row, MeanValue, MeanValueCage};

use crate::{Point, Result};

/// Linear cage coordinates of points with respect to a closed triangle cage.
pub trait CageCoordinates: Sync {
    /// Short name for reports and file headers (e.g. `"mvc"`).
    fn name(&self) -> &'static str;

    /// Coordinates of `points` with respect to the cage.
    ///
    /// Inputs:
    /// * `cage_vertices`  #CV by 3 cage vertex positions
    /// * `cage_faces`     #CF by 3 zero-based indices into `cage_vertices`, consistently oriented
    /// * `points`         #P by 3 query positions
    ///
    /// Output: Φ, #P by #CV; row i holds the coordinates of point i
    /// (Σ_j Φ_ij = 1 and Φ · CV = points for linearly precise coordinates).
    fn compute(
        &self,
        cage_vertices: &[Point],
        cage_faces: &[[usize; 3]],
        points: &[Point],
    ) -> Result<faer::Mat<f64>>;
}
