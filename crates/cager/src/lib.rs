//! cager: cage-based reverse engineering of animated 3D shapes (CageR, Thiery et al. 2012).
//!
//! Pipeline: [`coords`] computes cage coordinates Φ of the rest mesh, [`maxvol`] picks the handle
//! rows, [`fit::CageFit`] precomputes the regularised inverse once and then turns each frame into a
//! cage with one small matrix product. [`metrics`] measures the result, [`container`] stores it.
//!
//! The modules below are the public API (docs/architecture.md lists what each exports); the
//! deterministic parallel map and the vector-state reset are re-exported here from crate-private
//! modules.

pub mod cage;
pub mod codec;
pub mod container;
pub mod coords;
pub mod edit;
pub mod error;
pub mod fit;
pub mod geom;
pub mod interp;
pub mod io;
pub mod laplacian;
mod linalg;
pub mod maxvol;
pub mod mesh;
pub mod metrics;
pub mod pipeline;
pub mod rotation;
pub mod shells;
pub mod smooth;
pub mod subdivide;
pub mod transfer;

pub(crate) mod parallel;
pub(crate) mod simd;

pub use error::{Error, Result};
pub use mesh::{Point, TriMesh};
pub use parallel::{fix_linear_algebra_parallelism, par_map_in_order};
