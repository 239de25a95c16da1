//! Alembic (`.abc`, Ogawa container): animated PolyMesh read and written, without the Alembic
//! library. HDF5-based Alembic (before 1.5) is refused.
//!
//! Reading takes one PolyMesh (or SubD) object: `P` per sample, `.faceCounts` / `.faceIndices`
//! fan-triangulated in file vertex order, and the Xforms above it (matrix, translate, rotate,
//! scale operations) applied to the points at their samples nearest each frame time. Writing
//! stores one animated PolyMesh under a static identity Xform.

mod ogawa;
mod read;
mod write;

use std::path::Path;

pub use read::read_alembic;
pub use write::write_alembic;

/// True if `path` ends in `.abc` (any case).
pub(crate) fn is_alembic_path(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("abc"))
}

#[cfg(test)]
mod tests {
    use super::read::{triangulate, xform_matrix, TimeSampling, ACYCLIC_TPC};

    #[test]
    fn time_samplings_give_times_and_nearest_samples() {
        let uniform = TimeSampling {
            per_cycle: 0.5,
            times: vec![1.0],
        };
        assert_eq!(uniform.time(3), 2.5);
        assert_eq!(uniform.near(2.2, 10), 2);
        assert_eq!(uniform.near(2.3, 10), 3);
        assert_eq!(uniform.near(-4.0, 10), 0);
        assert_eq!(uniform.near(99.0, 10), 9);
        // A tie goes to the earlier sample.
        assert_eq!(uniform.near(1.25, 10), 0);
        let cyclic = TimeSampling {
            per_cycle: 1.0,
            times: vec![0.0, 0.25],
        };
        assert_eq!(cyclic.time(3), 1.25);
        assert_eq!(cyclic.near(0.7, 6), 2);
        let acyclic = TimeSampling {
            per_cycle: ACYCLIC_TPC,
            times: vec![0.0, 0.1, 0.9],
        };
        assert_eq!(acyclic.time(2), 0.9);
        assert_eq!(acyclic.near(0.6, 3), 2);
        assert_eq!(acyclic.near(0.4, 3), 1);
    }

    #[test]
    fn xform_operations_compose_like_alembic() {
        // translate (1,2,3), rotate Z 90 degrees, scale (2,2,2): scale first, translate last.
        let ops = [0x10, 0x60, 0x00];
        let vals = [1.0, 2.0, 3.0, 90.0, 2.0, 2.0, 2.0];
        let m = xform_matrix(&ops, &vals).unwrap();
        let p = [1.0, 0.0, 0.0];
        let q: Vec<f64> = (0..3)
            .map(|j| p[0] * m[0][j] + p[1] * m[1][j] + p[2] * m[2][j] + m[3][j])
            .collect();
        // (1,0,0) -> scaled (2,0,0) -> rotated (0,2,0) -> translated (1,4,3).
        assert!(
            (q[0] - 1.0).abs() < 1e-12 && (q[1] - 4.0).abs() < 1e-12 && (q[2] - 3.0).abs() < 1e-12,
            "{q:?}"
        );
        assert!(xform_matrix(&[0x10], &[1.0]).is_err());
        assert!(xform_matrix(&[0x70], &[0.0; 16]).is_err());
    }

    #[test]
    fn polygons_fan_into_counter_clockwise_triangles() {
        let faces = triangulate(&[4, 3], &[0, 1, 2, 3, 3, 2, 4], 5).unwrap();
        assert_eq!(faces, vec![[0, 2, 1], [0, 3, 2], [3, 4, 2]]);
        assert!(triangulate(&[4], &[0, 1, 2], 5).is_err());
        assert!(triangulate(&[3], &[0, 1, 7], 5).is_err());
        assert!(triangulate(&[3], &[0, 1, 2, 3], 5).is_err());
        assert!(triangulate(&[-1], &[], 5).is_err());
    }
}
