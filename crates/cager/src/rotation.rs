//! Small 3 × 3 rotation tools: the closest rotation to a matrix (Kabsch / polar factor). They
//! live in [`crate::geom`]; this module names them for the callers that import them from here.

pub use crate::geom::{closest_rotation, symmetric_eigen3, Mat3};

/// The rotation matrix of a unit quaternion `q` = (w, x, y, z): [`crate::geom::Quat::to_matrix`].
pub fn matrix_from_quat(q: [f64; 4]) -> Mat3 {
    crate::geom::Quat(q).to_matrix()
}
