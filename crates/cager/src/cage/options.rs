//! What a cage generation is asked for: the vertex count and offset, the acceptance thresholds
//! of [`super::CageQuality::failures`] and the cage coordinates the candidates are judged with.

use serde::{Deserialize, Serialize};

use crate::coords::Coordinates;

/// What [`super::generate_cage`] is asked for.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CageOptions {
    /// Cage vertices to aim for (>= 4, at most the mesh's vertex count).
    pub vertices: usize,
    /// Distance between mesh and cage, as a fraction of the mesh's bounding-box diagonal (> 0):
    /// about 0.01 is tight (like Nested Cages), 0.05–0.10 loose (like hand-made cages).
    pub offset: f64,
    /// Largest genus accepted (0: the cage must be a topological sphere). The voxel offset keeps
    /// the handles of the shape that are wider than the offset.
    pub max_genus: usize,
    /// Smallest clearance accepted, as a fraction of `offset`. The generator keeps the full
    /// offset except between facing parts it separates, where it keeps 1.2 × this (1 or more:
    /// the full offset everywhere, no separation).
    pub min_clearance: f64,
    /// Largest relative difference between the vertex count reached and the one asked for.
    pub vertex_tolerance: f64,
    /// Smallest interior angle accepted, in degrees.
    pub min_angle_deg: f64,
    /// Smallest accepted ratio of Φ's smallest column norm to its median column norm (a cage
    /// vertex the mesh barely sees makes Φ ill-conditioned).
    pub min_column_ratio: f64,
    /// The cage coordinates the candidates are judged with: Φ's column check, the removal of
    /// barely seen vertices and the trial fits use them, as the fit will.
    #[serde(default)]
    pub coords: Coordinates,
}

impl Default for CageOptions {
    fn default() -> Self {
        CageOptions {
            vertices: 150,
            offset: 0.03,
            max_genus: 0,
            min_clearance: 0.25,
            vertex_tolerance: 0.2,
            min_angle_deg: 5.0,
            min_column_ratio: 0.05,
            coords: Coordinates::MeanValue,
        }
    }
}
