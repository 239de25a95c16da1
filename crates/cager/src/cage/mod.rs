//! Cages: the checks a cage must pass before coordinates are computed ([`prepare_cage`]),
//! generalized winding numbers and distances to tell whether a mesh lies inside its cage
//! ([`winding_number`], [`vertices_outside`]), a simple, correct cage generator
//! ([`voxel_hull`]), and the checked automatic generator with its quality report
//! ([`generate_cage`], [`cage_quality`]).

mod aabb;
mod check;
mod decimate;
mod generate;
mod offset_box;
mod options;
mod quality;
mod voxel_hull;
mod winding;

pub use check::{prepare_cage, signed_volume, CageReport};
pub use generate::{
    generate_cage, generate_cage_for_animation, motion_frame_indices, MOTION_FRAMES,
};
pub use offset_box::offset_box;
pub use options::CageOptions;
pub use quality::{cage_quality, cage_quality_with, CageQuality};
pub use voxel_hull::voxel_hull;
pub(crate) use winding::closest_on_triangle;
pub use winding::{
    point_triangle_distance, vertices_outside, winding_number, winding_numbers, OutsideReport,
    WindingTree,
};
