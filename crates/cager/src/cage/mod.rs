//! Cages: the checks a cage must pass before coordinates are computed ([`prepare_cage`]),
//! generalized winding numbers and distances to tell whether a mesh lies inside its cage
//! ([`winding_number`], [`vertices_outside`]), and a simple, correct cage generator for small and
//! medium meshes ([`voxel_hull`]).

mod check;
mod decimate;
mod voxel_hull;
mod winding;

pub use check::{prepare_cage, signed_volume, CageReport};
pub use voxel_hull::voxel_hull;
pub use winding::{
    point_triangle_distance, vertices_outside, winding_number, winding_numbers, OutsideReport,
};
