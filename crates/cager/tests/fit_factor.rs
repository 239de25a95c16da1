//! The compact factor (G m × m with Φ, Σ and V from maxvol's B) against the dense one (K from
//! Φ's thin SVD): the same cages to rounding on tight and loose cages, every split; refused
//! where it would lose accuracy; the default keeps the dense path's bits below its threshold.

mod common;

use cager::coords::mean_value_coordinates;
use cager::fit::{CageFit, FitFactor, FitOptions, FitRows};
use cager::io::read_mesh;
use cager::mesh::bounding_box_diagonal;
use cager::{Point, TriMesh};
use common::{data, load, max_dist};
use faer::Mat;

/// Crane frame 0 with a shared cage, its Φ, and crane frames 0, 40, 80, 120 (real motion).
fn crane(cage: &str) -> Option<(TriMesh, Mat<f64>, Vec<Vec<Point>>)> {
    let (mesh, cage) = load(
        "sequences/crane/mesh_0000.obj.gz",
        &format!("cages/{cage}.obj"),
    )?;
    let phi = mean_value_coordinates(&cage.vertices, &cage.faces, &mesh.vertices).unwrap();
    let mut frames = Vec::new();
    for k in [0, 40, 80, 120] {
        let p = data(&format!("sequences/crane/mesh_{k:04}.obj.gz"))?;
        frames.push(read_mesh(&p).unwrap().vertices);
    }
    Some((cage, phi, frames))
}

/// Largest distance between the cages of the two factors over `frames`, solved as one block
/// with the temporal term (over the cage's diagonal), and whether each took its path.
fn factor_gap(cage: &TriMesh, phi: &Mat<f64>, frames: &[Vec<Point>], opts: &FitOptions) -> f64 {
    let fit = |factor| {
        let o = FitOptions {
            factor,
            ..opts.clone()
        };
        CageFit::new(phi.as_ref(), cage, &o).unwrap()
    };
    let (dense, compact) = (fit(FitFactor::Dense), fit(FitFactor::Compact));
    assert!(!dense.is_compact() && compact.is_compact());
    assert_eq!(dense.regularised(), compact.regularised());
    // Both paths pick the handles by square maxvol on Φ itself.
    assert_eq!(dense.handles(), compact.handles());
    let refs: Vec<&[Point]> = frames.iter().map(Vec::as_slice).collect();
    let (a, b) = (
        dense.solve_block(&refs, None),
        compact.solve_block(&refs, None),
    );
    // The per-frame solve goes through the same product.
    let one = compact.solve(&frames[1], Some(&b[0]));
    assert!(max_dist(&one, &b[1]) <= 1e-12 * bounding_box_diagonal(&cage.vertices));
    let diag = bounding_box_diagonal(&cage.vertices);
    a.iter()
        .zip(&b)
        .map(|(x, y)| max_dist(x, y) / diag)
        .fold(0.0, f64::max)
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn compact_equals_dense_to_rounding_on_tight_and_loose_cages() {
    // (cage, τ, prior weight: None is the hard split, smoothing)
    let cases: [(&str, f64, Option<f64>, f64); 6] = [
        ("crane_f0_nestedcage_500", 0.1, Some(0.5), 0.0),
        ("crane_f0_nestedcage_500", 0.0, Some(0.5), 0.0),
        ("crane_f0_loose_98", 0.1, Some(0.5), 0.0),
        ("crane_f0_loose_98", 0.1, Some(0.5), 0.01),
        ("crane_f0_loose_98", 0.1, None, 0.0),
        ("crane_f0_loose_raw_99", 0.1, Some(0.5), 0.0),
    ];
    for (name, tau, prior_weight, smoothing) in cases {
        let Some((cage, phi, frames)) = crane(name) else {
            return;
        };
        let opts = FitOptions {
            tau,
            prior_weight,
            smoothing,
            ..FitOptions::default()
        };
        let gap = factor_gap(&cage, &phi, &frames, &opts);
        eprintln!("{name} τ {tau} prior {prior_weight:?} smoothing {smoothing}: gap {gap:.2e}");
        assert!(
            gap < 1e-11,
            "{name} τ {tau} prior {prior_weight:?}: the factors differ by {gap:e} of the diagonal"
        );
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn auto_keeps_the_dense_bits_below_the_threshold_and_compact_refuses_what_it_cannot_do() {
    let Some((cage, phi, frames)) = crane("crane_f0_loose_raw_99") else {
        return;
    };
    assert!(phi.nrows() * phi.ncols() < cager::fit::COMPACT_MIN_ENTRIES);
    let with = |factor, tau, rows| FitOptions {
        factor,
        tau,
        rows,
        ..FitOptions::default()
    };
    let auto = CageFit::new(
        phi.as_ref(),
        &cage,
        &with(FitFactor::Auto, 0.1, FitRows::AllVertices),
    )
    .unwrap();
    let dense = CageFit::new(
        phi.as_ref(),
        &cage,
        &with(FitFactor::Dense, 0.1, FitRows::AllVertices),
    )
    .unwrap();
    assert!(!auto.is_compact());
    let refs: Vec<&[Point]> = frames.iter().map(Vec::as_slice).collect();
    assert_eq!(
        auto.solve_block(&refs, None),
        dense.solve_block(&refs, None)
    );
    assert_eq!(auto.handles(), dense.handles());
    // Pure least squares on the ill-conditioned raw cage: σ_min / σ₁ is below the limit.
    let err = CageFit::new(
        phi.as_ref(),
        &cage,
        &with(FitFactor::Compact, 0.0, FitRows::AllVertices),
    )
    .err()
    .expect("compact must refuse τ = 0 on an ill-conditioned cage")
    .to_string();
    assert!(err.contains("smallest seen singular value"), "{err}");
    let err = CageFit::new(
        phi.as_ref(),
        &cage,
        &with(FitFactor::Compact, 0.1, FitRows::Handles),
    )
    .err()
    .expect("compact fits every row only")
    .to_string();
    assert!(err.contains("every row"), "{err}");
    // The option is not stored when it is the default, so old files keep their bytes.
    let json = serde_json::to_value(FitOptions::default()).unwrap();
    assert!(json.get("factor").is_none());
    let json = serde_json::to_value(with(FitFactor::Compact, 0.1, FitRows::AllVertices)).unwrap();
    assert_eq!(json["factor"], "compact");
}
