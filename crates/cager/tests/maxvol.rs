//! Tests of cager::maxvol: dominance, quasi-optimality against brute force, invariance under
//! right multiplication, rank-deficiency errors, the rectangular greedy against a from-scratch
//! reference, determinism, and (printed, not asserted) timings.

use cager::maxvol::{
    rect_maxvol, select_handles, square_maxvol, square_maxvol_from, square_maxvol_with_b,
    volume_log, MaxvolOptions, Selection,
};
use cager::Error;
use faer::linalg::solvers::{DenseSolveCore, Solve};
use faer::{Mat, MatRef};
use std::sync::{Mutex, MutexGuard};
use std::time::Instant;

/// Tests run one at a time, so that the timing prints are not skewed by the others.
fn serial() -> MutexGuard<'static, ()> {
    static LOCK: Mutex<()> = Mutex::new(());
    LOCK.lock().unwrap_or_else(|e| e.into_inner())
}

/// SplitMix64: a small deterministic generator (no rand crate).
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Standard normal (Box–Muller).
    fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.uniform();
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}

fn random_mat(n: usize, r: usize, seed: u64) -> Mat<f64> {
    let mut rng = Rng(seed);
    let mut a = Mat::zeros(n, r);
    for c in 0..r {
        for i in 0..n {
            a[(i, c)] = rng.normal();
        }
    }
    a
}

/// A Φ-like matrix: n mesh points in the unit cube, m cage points around it, rows = convex
/// combinations with inverse-distance weights (rows sum to 1, all entries positive). Cage vertex
/// m − 1 sits 1e-3 from cage vertex 0 and m − 2 sits 1e-3 from cage vertex 1, so those columns
/// are nearly (but not exactly) dependent and Φ is ill-conditioned.
fn phi_like(n: usize, m: usize, seed: u64) -> Mat<f64> {
    let mut rng = Rng(seed);
    let pts: Vec<[f64; 3]> = (0..n)
        .map(|_| [rng.uniform(), rng.uniform(), rng.uniform()])
        .collect();
    let mut cage: Vec<[f64; 3]> = (0..m)
        .map(|_| {
            [
                1.6 * rng.uniform() - 0.3,
                1.6 * rng.uniform() - 0.3,
                1.6 * rng.uniform() - 0.3,
            ]
        })
        .collect();
    if m >= 4 {
        cage[m - 1] = [cage[0][0] + 1e-3, cage[0][1], cage[0][2]];
        cage[m - 2] = [cage[1][0], cage[1][1] + 1e-3, cage[1][2]];
    }
    let mut phi = Mat::zeros(n, m);
    for i in 0..n {
        let mut s = 0.0;
        for j in 0..m {
            let d2: f64 = (0..3).map(|t| (pts[i][t] - cage[j][t]).powi(2)).sum();
            let w = 1.0 / (d2 + 1e-2).powi(2);
            phi[(i, j)] = w;
            s += w;
        }
        for j in 0..m {
            phi[(i, j)] /= s;
        }
    }
    phi
}

fn gather(a: MatRef<f64>, rows: &[usize]) -> Mat<f64> {
    Mat::from_fn(rows.len(), a.ncols(), |p, c| a[(rows[p], c)])
}

/// max |A A[rows]⁻¹|, computed independently of the library (LU solve).
fn max_coef(a: MatRef<f64>, rows: &[usize]) -> f64 {
    let lu = gather(a, rows).partial_piv_lu();
    // Bᵀ = A[I]⁻ᵀ Aᵀ.
    let bt = lu.solve_transpose(a.transpose().to_owned());
    bt.col_iter()
        .flat_map(|c| c.iter().map(|x| x.abs()).collect::<Vec<_>>())
        .fold(0.0, f64::max)
}

/// Largest row norm of A A[rows]⁺, via A[rows]⁺ = (A[I]ᵀ A[I])⁻¹ A[I]ᵀ on a Cholesky-free path:
/// B = A X with X = A[I]⁺ solved column by column from the QR of A[I].
fn max_rect_row_norm(a: MatRef<f64>, rows: &[usize]) -> f64 {
    let sub = gather(a, rows);
    let pinv = sub.thin_svd().unwrap().pseudoinverse();
    let b = a * pinv;
    (0..b.nrows())
        .map(|i| {
            (0..b.ncols())
                .map(|c| b[(i, c)].powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .fold(0.0, f64::max)
}

fn sigma_min(a: MatRef<f64>, rows: &[usize]) -> f64 {
    let s = gather(a, rows).singular_values().unwrap();
    *s.last().unwrap()
}

fn assert_valid_rows(rows: &[usize], n: usize, len: usize) {
    assert_eq!(rows.len(), len);
    let mut seen = vec![false; n];
    for &i in rows {
        assert!(i < n, "row {i} out of range {n}");
        assert!(!seen[i], "row {i} selected twice");
        seen[i] = true;
    }
}

/// All k-subsets of 0..n in lexicographic order.
fn subsets(n: usize, k: usize) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    let mut cur: Vec<usize> = (0..k).collect();
    loop {
        out.push(cur.clone());
        let mut t = k;
        while t > 0 && cur[t - 1] == n - k + t - 1 {
            t -= 1;
        }
        if t == 0 {
            return out;
        }
        cur[t - 1] += 1;
        for s in t..k {
            cur[s] = cur[s - 1] + 1;
        }
    }
}

fn opts(delta: f64) -> MaxvolOptions {
    MaxvolOptions {
        delta,
        ..Default::default()
    }
}

#[test]
fn square_random_tall_is_dominant() {
    let _serial = serial();
    let cases = [
        (10, 1, 1u64),
        (7, 7, 2),
        (50, 5, 3),
        (200, 20, 4),
        (1000, 40, 5),
        (3000, 64, 6),
    ];
    for &(n, r, seed) in &cases {
        let a = random_mat(n, r, seed);
        for delta in [0.0, 0.01, 0.5] {
            let s = square_maxvol(a.as_ref(), &opts(delta)).unwrap();
            assert_valid_rows(&s.rows, n, r);
            assert!(s.converged, "{n}x{r} delta {delta}: not converged");
            let m = max_coef(a.as_ref(), &s.rows);
            assert!(
                m <= 1.0 + delta + 1e-10,
                "{n}x{r} delta {delta}: max|B| = {m}"
            );
            assert!(
                (m - s.max_coefficient).abs() <= 1e-9 * m,
                "reported {} vs independent {m}",
                s.max_coefficient
            );
            if n == r {
                assert_eq!(s.iterations, 0);
                assert!((m - 1.0).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn square_maxvol_with_b_hands_on_its_b() {
    let _serial = serial();
    // The same rows as square_maxvol, and a B with Φ = B Φ[rows] (unit rows at the handles),
    // on a random matrix and on an ill-conditioned Φ-like one (swaps from the LU start).
    for (a, what) in [
        (random_mat(700, 15, 5), "random"),
        (phi_like(900, 24, 9), "phi-like"),
    ] {
        let (n, r) = a.shape();
        let plain = square_maxvol(a.as_ref(), &opts(0.01)).unwrap();
        let (s, b) = square_maxvol_with_b(a.as_ref(), &opts(0.01), |b| b.to_owned()).unwrap();
        assert_eq!(s, plain, "{what}");
        assert_eq!(b.shape(), (n, r));
        let top = gather(a.as_ref(), &s.rows);
        let back = &b * &top;
        let scale = (0..r).map(|c| a.col(c).norm_max()).fold(0.0f64, f64::max);
        let err = (&back - &a).norm_max();
        assert!(err <= 1e-12 * scale, "{what}: |B Φ[H] - Φ| = {err:.3e}");
        for (j, &i) in s.rows.iter().enumerate() {
            for c in 0..r {
                assert_eq!(b[(i, c)], if c == j { 1.0 } else { 0.0 }, "{what}: row {i}");
            }
        }
        assert!(b.norm_max() <= 1.01 + 1e-10, "{what}");
    }
}

#[test]
fn square_swaps_from_a_bad_start() {
    let _serial = serial();
    // Starting from the first r rows forces many swaps; the result must still be dominant and
    // have a larger volume than the start.
    let (n, r) = (500, 12);
    let a = random_mat(n, r, 11);
    let start: Vec<usize> = (0..r).collect();
    let s = square_maxvol_from(a.as_ref(), &start, &opts(0.01)).unwrap();
    assert!(s.iterations > 0);
    assert!(s.converged);
    assert_valid_rows(&s.rows, n, r);
    assert!(max_coef(a.as_ref(), &s.rows) <= 1.01 + 1e-10);
    assert!(volume_log(a.as_ref(), &s.rows) > volume_log(a.as_ref(), &start));
}

#[test]
fn square_quasi_optimal_against_brute_force() {
    let _serial = serial();
    let mut exact = 0;
    let mut total = 0;
    for &(n, r) in &[(8usize, 3usize), (10, 4), (9, 2), (12, 3)] {
        for seed in 0..25u64 {
            let a = random_mat(n, r, 100 + seed);
            let delta = 0.01;
            let s = square_maxvol(a.as_ref(), &opts(delta)).unwrap();
            let found = volume_log(a.as_ref(), &s.rows);
            let all = subsets(n, r);
            let best = all
                .iter()
                .map(|sub| volume_log(a.as_ref(), sub))
                .fold(f64::NEG_INFINITY, f64::max);
            // Dominance bound: vol >= max vol / ((1 + δ) √r)^r.
            let bound = best - r as f64 * ((1.0 + delta) * (r as f64).sqrt()).ln();
            assert!(
                found >= bound - 1e-12,
                "{n}x{r} seed {seed}: log vol {found} < bound {bound}"
            );
            // Local optimality: no single-row swap gains more than a factor 1 + δ.
            for j in 0..r {
                for i in (0..n).filter(|i| !s.rows.contains(i)) {
                    let mut t = s.rows.clone();
                    t[j] = i;
                    assert!(
                        volume_log(a.as_ref(), &t) <= found + (1.0 + delta).ln() + 1e-12,
                        "{n}x{r} seed {seed}: swapping {i} into {j} gains more than 1 + δ"
                    );
                }
            }
            total += 1;
            if (found - best).abs() < 1e-12 {
                exact += 1;
            }
        }
    }
    println!("brute force: maxvol found the exact maximum in {exact} of {total} cases");
    assert!(exact * 2 > total, "exact only in {exact} of {total}");
}

#[test]
fn square_finds_clear_cut_maximum() {
    let _serial = serial();
    // Small noise everywhere, and four rows that are 10·e_j plus noise: their submatrix beats
    // every other one by a wide margin.
    let (n, r) = (30, 4);
    let mut rng = Rng(77);
    let mut a = Mat::from_fn(n, r, |_, _| 0.0);
    for c in 0..r {
        for i in 0..n {
            a[(i, c)] = 0.2 * rng.uniform() - 0.1;
        }
    }
    let special = [21usize, 3, 17, 8];
    for (j, &i) in special.iter().enumerate() {
        a[(i, j)] += 10.0;
    }
    let all = subsets(n, r);
    let mut vols: Vec<(f64, &Vec<usize>)> =
        all.iter().map(|s| (volume_log(a.as_ref(), s), s)).collect();
    vols.sort_by(|p, q| q.0.total_cmp(&p.0));
    let mut best_set = vols[0].1.clone();
    best_set.sort();
    let mut want = special.to_vec();
    want.sort();
    assert_eq!(best_set, want);
    assert!(vols[0].0 - vols[1].0 > 1.0, "maximum not clear-cut");

    let s = square_maxvol(a.as_ref(), &opts(0.01)).unwrap();
    assert_eq!(
        s.rows,
        special.to_vec(),
        "position j holds the row with 10 e_j"
    );
    // From a start without any of the special rows.
    let s = square_maxvol_from(a.as_ref(), &[0, 1, 2, 4], &opts(0.01)).unwrap();
    assert!(s.iterations >= 4);
    let mut got = s.rows.clone();
    got.sort();
    assert_eq!(got, want, "slots are free here: compare as sets");
}

#[test]
fn invariant_under_right_multiplication() {
    let _serial = serial();
    let (n, m) = (3000, 40);
    let phi = phi_like(n, m, 5);
    let s = phi.singular_values().unwrap();
    let cond = s[0] / s[m - 1];
    println!("phi_like {n}x{m}: cond {cond:.3e}");
    assert!(
        cond > 1e3,
        "test matrix should be ill-conditioned, cond {cond}"
    );
    let mut rng = Rng(9);
    let g = Mat::from_fn(m, m, |i, j| {
        (if i == j { 1.0 } else { 0.0 }) + 0.5 * rng.normal() / (m as f64).sqrt()
    });
    let phig = &phi * &g;
    let q = phi.qr().compute_thin_Q();

    // Same start, same swaps: B = A A[I]⁻¹ does not depend on G.
    let start: Vec<usize> = (0..m).map(|t| t * (n / m) + 7).collect();
    let o = opts(0.01);
    let s1 = square_maxvol_from(phi.as_ref(), &start, &o).unwrap();
    let s2 = square_maxvol_from(phig.as_ref(), &start, &o).unwrap();
    let s3 = square_maxvol_from(q.as_ref(), &start, &o).unwrap();
    assert!(s1.iterations > 0);
    assert_eq!(s1.rows, s2.rows);
    assert_eq!(s1.rows, s3.rows);
    assert_eq!(s1.iterations, s3.iterations);

    // select_handles(Φ) and select_handles(ΦG) start from different LU pivots, but both are
    // dominant for Φ, hence within the dominance bound of each other in volume.
    let h1 = select_handles(phi.as_ref(), None, &o).unwrap();
    let h2 = select_handles(phig.as_ref(), None, &o).unwrap();
    assert!(h1.converged && h2.converged);
    for h in [&h1, &h2] {
        assert_valid_rows(&h.rows, n, m);
        let c = max_coef(phi.as_ref(), &h.rows);
        assert!(c <= 1.01 + 1e-8, "max |Φ Φ[I]⁻¹| = {c}");
        assert!((c - h.max_coefficient).abs() < 1e-8);
    }
    let gap = (volume_log(phi.as_ref(), &h1.rows) - volume_log(phi.as_ref(), &h2.rows)).abs();
    assert!(gap <= m as f64 * (1.01 * (m as f64).sqrt()).ln());
    // Square maxvol on Φ itself agrees with select_handles on the dominance criterion.
    let d = square_maxvol(phi.as_ref(), &o).unwrap();
    assert!(max_coef(phi.as_ref(), &d.rows) <= 1.01 + 1e-8);
}

fn numerical_message(r: cager::Result<Selection>) -> String {
    match r {
        Err(Error::Numerical(m)) => m,
        other => panic!("expected Error::Numerical, got {other:?}"),
    }
}

fn invalid_message(r: cager::Result<Selection>) -> String {
    match r {
        Err(Error::Invalid(m)) => m,
        other => panic!("expected Error::Invalid, got {other:?}"),
    }
}

#[test]
fn rank_deficient_phi_is_reported() {
    let _serial = serial();
    let (n, m) = (400, 12);
    let base = phi_like(n, m, 3);
    let o = MaxvolOptions::default();
    assert!(select_handles(base.as_ref(), None, &o).is_ok());

    // A cage vertex that influences nothing.
    let mut z = base.clone();
    for i in 0..n {
        z[(i, 3)] = 0.0;
    }
    let msg = numerical_message(select_handles(z.as_ref(), None, &o));
    println!("{msg}");
    assert!(msg.contains("cage vertex 3 "), "{msg}");
    assert!(msg.contains("influences no mesh vertex"), "{msg}");

    // Two cage vertices with identical influence: the later one is named, with its twin.
    let mut d = base.clone();
    for i in 0..n {
        d[(i, 7)] = d[(i, 2)];
    }
    let msg = numerical_message(select_handles(d.as_ref(), None, &o));
    println!("{msg}");
    assert!(msg.contains("cage vertex 7's"), "{msg}");
    assert!(msg.contains("combination"), "{msg}");
    assert!(msg.contains("1.0000 × column 2"), "{msg}");

    // A column that is a combination of two others (and rows still sum to 1 after scaling).
    let mut c = base.clone();
    for i in 0..n {
        c[(i, 9)] = 0.25 * c[(i, 1)] + 0.75 * c[(i, 5)];
    }
    let msg = numerical_message(select_handles(c.as_ref(), Some(20), &o));
    println!("{msg}");
    assert!(msg.contains("cage vertex 9's"), "{msg}");
    assert!(
        msg.contains("column 5") && msg.contains("column 1"),
        "{msg}"
    );

    // The raw maxvol entry points refuse rank-deficient input too.
    let msg = numerical_message(square_maxvol(d.as_ref(), &o));
    assert!(
        msg.contains("rank deficient") || msg.contains("singular"),
        "{msg}"
    );
    let msg = numerical_message(rect_maxvol(z.as_ref(), 20, &o));
    assert!(msg.contains("column 3"), "{msg}");
}

#[test]
fn bad_shapes_are_reported() {
    let _serial = serial();
    let o = MaxvolOptions::default();
    let phi = phi_like(10, 12, 1);
    let msg = invalid_message(select_handles(phi.as_ref(), None, &o));
    assert!(
        msg.contains("fewer mesh vertices (10) than cage vertices (12)"),
        "{msg}"
    );
    let phi = phi_like(30, 6, 1);
    let msg = invalid_message(select_handles(phi.as_ref(), Some(31), &o));
    assert!(msg.contains("only 30"), "{msg}");
    let msg = invalid_message(select_handles(phi.as_ref(), Some(5), &o));
    assert!(msg.contains("fewer than the 6"), "{msg}");
    let mut nan = phi.clone();
    nan[(4, 2)] = f64::NAN;
    let msg = invalid_message(select_handles(nan.as_ref(), None, &o));
    assert!(msg.contains("(4, 2)"), "{msg}");
    invalid_message(rect_maxvol(phi.as_ref(), 31, &o));
    invalid_message(rect_maxvol(phi.as_ref(), 5, &o));
    invalid_message(square_maxvol(phi.transpose(), &o));
    invalid_message(square_maxvol_from(phi.as_ref(), &[0, 1, 2, 3, 4, 4], &o));
    invalid_message(square_maxvol_from(phi.as_ref(), &[0, 1, 2, 3, 4, 30], &o));
    invalid_message(square_maxvol(phi.as_ref(), &opts(-1.0)));
}

/// Greedy rectangular maxvol from scratch: at each step the unselected row maximising
/// a_iᵀ (A[I]ᵀ A[I])⁻¹ a_i, computed with a fresh solve.
fn reference_rect(a: MatRef<f64>, square: &[usize], k: usize) -> Vec<usize> {
    let mut rows = square.to_vec();
    while rows.len() < k {
        let sub = gather(a, &rows);
        let gram = sub.transpose() * &sub;
        let lu = gram.partial_piv_lu();
        let ginv = lu.inverse();
        let z = a * &ginv;
        let mut best = (usize::MAX, -1.0);
        for i in 0..a.nrows() {
            if rows.contains(&i) {
                continue;
            }
            let l: f64 = (0..a.ncols()).map(|c| z[(i, c)] * a[(i, c)]).sum();
            if l > best.1 {
                best = (i, l);
            }
        }
        rows.push(best.0);
    }
    rows
}

#[test]
fn rect_maxvol_greedy_matches_reference() {
    let _serial = serial();
    let (n, r, k) = (300, 10, 45);
    let a = random_mat(n, r, 21);
    let o = MaxvolOptions {
        recompute_every: 7,
        ..Default::default()
    };
    let sq = square_maxvol(a.as_ref(), &o).unwrap();
    let s = rect_maxvol(a.as_ref(), k, &o).unwrap();
    assert_valid_rows(&s.rows, n, k);
    assert_eq!(&s.rows[..r], &sq.rows[..], "square rows come first");
    assert_eq!(s.iterations, sq.iterations + (k - r));
    assert!(s.converged);
    assert_eq!(s.rows, reference_rect(a.as_ref(), &sq.rows, k));

    // σ_min(A[I]) never decreases (1/σ_min = ‖A[I]⁺‖ never increases) as rows are added, and
    // the rectangular volume grows at every step.
    let mut prev_s = 0.0;
    let mut prev_v = f64::NEG_INFINITY;
    for t in r..=k {
        let smin = sigma_min(a.as_ref(), &s.rows[..t]);
        let v = volume_log(a.as_ref(), &s.rows[..t]);
        assert!(smin >= prev_s * (1.0 - 1e-12), "σ_min dropped at {t}");
        assert!(v > prev_v, "volume did not grow at {t}");
        prev_s = smin;
        prev_v = v;
    }
    let want = max_rect_row_norm(a.as_ref(), &s.rows);
    assert!(
        (s.max_coefficient - want).abs() < 1e-9,
        "{} vs {want}",
        s.max_coefficient
    );
    // Greedy rows shrink the criterion below the square one.
    assert!(s.max_coefficient < max_rect_row_norm(a.as_ref(), &sq.rows));

    // Recomputing every step, or never, gives the same rows.
    for every in [1, 0] {
        let o2 = MaxvolOptions {
            recompute_every: every,
            ..Default::default()
        };
        assert_eq!(rect_maxvol(a.as_ref(), k, &o2).unwrap().rows, s.rows);
    }
}

#[test]
fn rect_maxvol_edge_sizes() {
    let _serial = serial();
    let (n, r) = (40, 6);
    let a = random_mat(n, r, 31);
    let o = MaxvolOptions::default();
    let sq = square_maxvol(a.as_ref(), &o).unwrap();
    let s = rect_maxvol(a.as_ref(), r, &o).unwrap();
    assert_eq!(s.rows, sq.rows);
    // k = n: every row, and every row of A A⁺ has norm <= 1.
    let s = rect_maxvol(a.as_ref(), n, &o).unwrap();
    assert_valid_rows(&s.rows, n, n);
    assert!(s.max_coefficient <= 1.0 + 1e-12);
}

#[test]
fn select_handles_rectangular_on_phi_like() {
    let _serial = serial();
    let (n, m, k) = (2000, 30, 75);
    let phi = phi_like(n, m, 13);
    let o = MaxvolOptions::default();
    let sq = select_handles(phi.as_ref(), None, &o).unwrap();
    let same = select_handles(phi.as_ref(), Some(m), &o).unwrap();
    assert_eq!(sq, same);
    let s = select_handles(phi.as_ref(), Some(k), &o).unwrap();
    assert_valid_rows(&s.rows, n, k);
    assert_eq!(&s.rows[..m], &sq.rows[..]);
    // The criterion is invariant under right multiplication too: measure it on Φ directly.
    let want = max_rect_row_norm(phi.as_ref(), &s.rows);
    assert!(
        (s.max_coefficient - want).abs() < 1e-6,
        "{} vs {want}",
        s.max_coefficient
    );
    assert!(sigma_min(phi.as_ref(), &s.rows) > sigma_min(phi.as_ref(), &sq.rows));
}

#[test]
fn deterministic_across_runs_and_threads() {
    let _serial = serial();
    let (n, m) = (5000, 60);
    let phi = phi_like(n, m, 17);
    let o = MaxvolOptions::default();
    let a = select_handles(phi.as_ref(), None, &o).unwrap();
    let b = select_handles(phi.as_ref(), None, &o).unwrap();
    assert_eq!(a, b);
    let ra = select_handles(phi.as_ref(), Some(100), &o).unwrap();
    let rb = select_handles(phi.as_ref(), Some(100), &o).unwrap();
    assert_eq!(ra, rb);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let c = pool.install(|| select_handles(phi.as_ref(), None, &o).unwrap());
    let rc = pool.install(|| select_handles(phi.as_ref(), Some(100), &o).unwrap());
    assert_eq!(a.rows, c.rows);
    assert_eq!(ra.rows, rc.rows);
}

fn time_case(n: usize, r: usize, rect: bool) {
    let a = random_mat(n, r, 1000 + r as u64);
    let o = MaxvolOptions::default();
    let t = Instant::now();
    let s = square_maxvol(a.as_ref(), &o).unwrap();
    let dt = t.elapsed().as_secs_f64();
    println!(
        "square_maxvol gaussian {n} x {r}: {dt:.3} s, {} swaps, max|B| {:.4}",
        s.iterations, s.max_coefficient
    );
    assert!(s.converged);
    let phi = phi_like(n, r, 2000 + r as u64);
    let t = Instant::now();
    let s = select_handles(phi.as_ref(), None, &o).unwrap();
    let dt = t.elapsed().as_secs_f64();
    println!(
        "select_handles phi-like {n} x {r}: {dt:.3} s (QR + maxvol), {} swaps, max|B| {:.4}",
        s.iterations, s.max_coefficient
    );
    assert!(s.converged);
    if !rect {
        return;
    }
    let t = Instant::now();
    let s = select_handles(phi.as_ref(), Some(2 * r), &o).unwrap();
    let dt = t.elapsed().as_secs_f64();
    println!(
        "select_handles phi-like {n} x {r}, k = {}: {dt:.3} s (QR + square + {} added rows), \
         max row norm {:.4}",
        2 * r,
        r,
        s.max_coefficient
    );
}

#[test]
fn timing_square() {
    let _serial = serial();
    // Full size in release; smaller in debug builds, where the test binary is slower.
    let n = if cfg!(debug_assertions) { 2000 } else { 10000 };
    for r in [162, 250] {
        time_case(n, r, true);
    }
}

#[test]
#[ignore = "large: run with --release -- --ignored --nocapture"]
fn timing_large() {
    let _serial = serial();
    time_case(100_000, 642, false);
}

/// Row i of `a` on demand, as square_maxvol_in_place reads it.
fn rows_of(a: &Mat<f64>) -> impl Fn(usize, &mut [f64]) -> cager::Result<()> + Sync + '_ {
    move |i, out| {
        for (c, x) in out.iter_mut().enumerate() {
            *x = a[(i, c)];
        }
        Ok(())
    }
}

#[test]
fn square_maxvol_in_place_is_square_maxvol_with_b() {
    use cager::maxvol::{square_maxvol_in_place, ColMajor};
    let _serial = serial();
    let col_major = |a: &Mat<f64>| {
        let (n, r) = a.shape();
        let data = (0..r)
            .flat_map(|c| (0..n).map(move |i| a[(i, c)]))
            .collect();
        ColMajor::from_vec(data, n, r).unwrap()
    };
    // The same rows and, bit for bit, the same B as square_maxvol_with_b, A's rows read back
    // from the oracle.
    for (a, what) in [
        (random_mat(700, 15, 5), "random"),
        (phi_like(900, 24, 9), "phi-like"),
    ] {
        let (s, b) = square_maxvol_with_b(a.as_ref(), &opts(0.01), |b| b.to_owned()).unwrap();
        let row = rows_of(&a);
        let (t, bt) = square_maxvol_in_place(col_major(&a), &row, &opts(0.01))
            .unwrap()
            .unwrap();
        assert_eq!(t, s, "{what}");
        assert_eq!(bt.as_ref(), b.as_ref(), "{what}");
    }
    // An oracle whose rows differ from the buffer's by 1e-9: the swaps' drift checks see it and
    // B is recomputed from the oracle's rows, a tile at a time (B Φ'[H] = Φ' for its Φ').
    let a = phi_like(900, 24, 9);
    let (n, r) = a.shape();
    let shifted = Mat::from_fn(n, r, |i, c| a[(i, c)] * (1.0 + 1e-9 * ((i + c) % 7) as f64));
    let row = rows_of(&shifted);
    let (s, b) = square_maxvol_in_place(col_major(&a), &row, &opts(0.01))
        .unwrap()
        .unwrap();
    assert!(s.iterations > 0, "the start needs swaps");
    let back = b.as_ref() * gather(shifted.as_ref(), &s.rows);
    let err = (&back - &shifted).norm_max();
    assert!(
        err <= 1e-12 * shifted.norm_max(),
        "|B Φ'[H] - Φ'| = {err:.3e}"
    );
    // Rank deficient: the LU start fails and the buffer is gone (None); a bad oracle row is an
    // error naming the row.
    let mut low = random_mat(200, 6, 3);
    for i in 0..200 {
        low[(i, 5)] = low[(i, 0)] + low[(i, 1)];
    }
    let row = rows_of(&low);
    assert!(square_maxvol_in_place(col_major(&low), &row, &opts(0.01))
        .unwrap()
        .is_none());
    let a = phi_like(900, 24, 9);
    let nan = |_: usize, out: &mut [f64]| {
        out.fill(f64::NAN);
        Ok(())
    };
    let e = square_maxvol_in_place(col_major(&a), &nan, &opts(0.01)).unwrap_err();
    assert!(e.to_string().contains("non-finite"), "{e}");
}
