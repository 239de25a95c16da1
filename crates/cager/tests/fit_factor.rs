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

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn phi_factored_in_place_fits_as_the_shared_compact_factor() {
    use cager::coords::MeanValueCage;
    use cager::pipeline::HeldPhi;
    use std::sync::atomic::{AtomicUsize, Ordering};
    // Φ handed over whole becomes maxvol's B: the same handles and spectrum as the compact
    // factor on a kept Φ, cages equal to rounding, Φ C through B Φ[H] equal to Φ C, and Φ's rows
    // recomputed only where maxvol's checks read them (not all n).
    for (name, tau, prior_weight) in [
        ("crane_f0_nestedcage_500", 0.1, Some(0.5)),
        ("crane_f0_loose_98", 0.1, Some(0.5)),
        ("crane_f0_loose_98", 0.1, None),
        ("crane_f0_loose_raw_99", 0.1, Some(0.5)),
    ] {
        let Some((cage, phi, frames)) = crane(name) else {
            return;
        };
        let Some((mesh, _)) = load(
            "sequences/crane/mesh_0000.obj.gz",
            &format!("cages/{name}.obj"),
        ) else {
            return;
        };
        let opts = FitOptions {
            tau,
            prior_weight,
            factor: FitFactor::Compact,
            ..FitOptions::default()
        };
        let kept = CageFit::new(phi.as_ref(), &cage, &opts).unwrap();
        let mvc = MeanValueCage::new(&cage.vertices, &cage.faces).unwrap();
        let whole = mvc.coordinates_col_major(&mesh.vertices).unwrap();
        assert_eq!(
            whole.as_ref(),
            phi.as_ref(),
            "{name}: the column-major Φ is Φ"
        );
        let calls = AtomicUsize::new(0);
        let row = |i: usize, out: &mut [f64]| {
            calls.fetch_add(1, Ordering::Relaxed);
            mvc.row(mesh.vertices[i], out)
        };
        let placed = CageFit::new_in_place(whole, &row, &cage, &opts)
            .unwrap()
            .expect("the in-place path applies");
        let (n, m) = phi.shape();
        let calls = calls.into_inner();
        eprintln!("{name}: {calls} rows recomputed of {n}");
        // A few rows where the swaps stay accurate; one full pass more where maxvol's drift
        // check recomputes B (the raw loose cage, cond(Φ) 1e5, as with Φ kept).
        let bound = if name.contains("raw") {
            n + n / 4
        } else {
            n / 4
        };
        assert!(calls < bound, "{name}: {calls} rows recomputed of {n}");
        assert_eq!(placed.handles(), kept.handles(), "{name}");
        assert_eq!(placed.spectrum().sigma_fitted, kept.spectrum().sigma_fitted);
        assert_eq!(placed.regularised(), kept.regularised());
        let Some(HeldPhi::Factored(f)) = placed.held_phi() else {
            panic!("{name}: Φ is held factored");
        };
        assert_eq!((f.b.nrows(), f.top.ncols()), (n, m));
        let refs: Vec<&[Point]> = frames.iter().map(Vec::as_slice).collect();
        let (a, b) = (
            kept.solve_block(&refs, None),
            placed.solve_block(&refs, None),
        );
        let diag = bounding_box_diagonal(&cage.vertices);
        let gap = a
            .iter()
            .zip(&b)
            .map(|(x, y)| max_dist(x, y) / diag)
            .fold(0.0, f64::max);
        eprintln!("{name} τ {tau} prior {prior_weight:?}: in place vs kept {gap:.2e}");
        assert!(
            gap < 1e-11,
            "{name}: cages differ by {gap:e} of the diagonal"
        );
        let held = placed.held_phi().unwrap();
        let through = held.reconstruct_block(&a);
        let direct = cager::pipeline::reconstruct_block(&phi, &a);
        let mesh_diag = bounding_box_diagonal(&mesh.vertices);
        for (x, y) in through.iter().zip(&direct) {
            let d = max_dist(x, y) / mesh_diag;
            assert!(d < 1e-12, "{name}: B Φ[H] C differs from Φ C by {d:e}");
        }
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn the_pipeline_holds_a_compact_mvc_phi_factored() {
    use cager::pipeline::{prepare, HeldPhi, SequenceOptions};
    let Some((mesh, cage)) = load(
        "sequences/crane/mesh_0000.obj.gz",
        "cages/crane_f0_loose_98.obj",
    ) else {
        return;
    };
    let held = |factor| {
        let options = SequenceOptions {
            fit: FitOptions {
                factor,
                ..FitOptions::default()
            },
            ..SequenceOptions::default()
        };
        let fitted = prepare(mesh.clone(), cage.clone(), "loose_98", &options, &|_| {}).unwrap();
        assert_eq!(fitted.solver.is_compact(), factor == FitFactor::Compact);
        assert_eq!(fitted.phi.nrows(), mesh.vertices.len());
        fitted.phi
    };
    // Compact: Φ became maxvol's B; dense, and auto at 10k × 98 (under 2^26 entries): Φ whole.
    assert!(matches!(held(FitFactor::Compact), HeldPhi::Factored(_)));
    assert!(matches!(held(FitFactor::Dense), HeldPhi::Dense(_)));
    assert!(matches!(held(FitFactor::Auto), HeldPhi::Dense(_)));
}
