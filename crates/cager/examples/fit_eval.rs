//! The regulariser on the evaluation corpus (built by scripts/fit_corpus.sh): per cage, least
//! squares, the per-frame soft split and each variant asked for, with RMS, jitter, extent and
//! KG over the whole sequence; then the worst case of each column and how many cages meet the
//! goal (jitter ≤ 2x, RMS ≤ 1.03 × least squares', extent ≤ 1.3x, KG ≤ least squares' + 3 %).
//! Prints Markdown for BENCHMARKS.md.
//!
//! CARGO_PROFILE_DEV_OPT_LEVEL=3 cargo run -p cager --example fit_eval [-- CORPUS_DIR]
//!
//! FIT_VARIANTS="tau,w,temporal,smoothing[,fixed|estimated][,meshK|absK];..." lists the variants
//! (default: the default options); EVAL_ONLY=a,b keeps the cages whose name contains a or b.
//! meshK: the Laplacian prior pulls toward each frame's rigid targets (every rest-cage vertex
//! moved by the best rigid motion of its K nearest rest-mesh vertices; w = 0: the targets as the
//! cages); absK: Tikhonov toward those targets on every direction, μ = w σ₁².
//! FRONTIER=1 prints, per cage, the jitter of the best whole-sequence smoother at RMS 1.03 × least
//! squares'; GRID=1 the point of a (λ, μ) grid of the whole-sequence solve toward the rigid
//! targets that comes closest to the goal (the worst bar's ratio; ≤ 1 meets it).

use cager::cage::prepare_cage;
use cager::coords::mean_value_coordinates;
use cager::fit::{CageFit, FitOptions};
use cager::io::{read_mesh, FrameSource};
use cager::mesh::bounding_box_diagonal;
use cager::pipeline::{evaluate, Evaluation};
use cager::smooth::SmoothingRule;
use cager::Point;
use rayon::prelude::*;
use std::path::PathBuf;

/// The goal on loose cages.
const JITTER_MAX: f64 = 2.0;
const RMS_MAX_OVER_LS: f64 = 1.03;
const EXTENT_MAX: f64 = 1.3;
const KG_MAX_OVER_LS: f64 = 1.03;

/// What a variant's prior pulls toward.
#[derive(Clone, Copy, PartialEq)]
enum Target {
    /// The rest cage (the solver's own prior).
    Rest,
    /// The solver's Laplacian prior toward each frame's rigid targets (K neighbours), or with
    /// w = 0 those targets themselves as the cages.
    Mesh(usize),
    /// Tikhonov on every direction toward the rigid targets (K neighbours), μ = w σ₁².
    Absolute(usize),
}

/// A variant: its label, options and prior target.
type Variant = (String, FitOptions, Target);

fn variant(spec: &str) -> Variant {
    let mut fields: Vec<&str> = spec.split(',').map(str::trim).collect();
    // A trailing "meshK" moves the prior's target with the mesh: each cage vertex follows the
    // best rigid motion of its K nearest rest-mesh vertices.
    let last = fields.last().copied().unwrap_or("");
    let count = |k: &str| k.parse::<usize>().expect("FIT_VARIANTS: meshK or absK");
    let target = if let Some(k) = last.strip_prefix("mesh") {
        Target::Mesh(count(k))
    } else if let Some(k) = last.strip_prefix("abs") {
        Target::Absolute(count(k))
    } else {
        Target::Rest
    };
    if target != Target::Rest {
        fields.pop();
    }
    // A trailing "estimated" or "fixed" names the smoothing rule (default: fixed).
    let rule: SmoothingRule = match fields.last().and_then(|f| f.parse().ok()) {
        Some(r) => {
            fields.pop();
            r
        }
        None => SmoothingRule::Fixed,
    };
    let v: Vec<f64> = fields
        .iter()
        .map(|x| x.parse().expect("FIT_VARIANTS: numbers"))
        .collect();
    assert_eq!(v.len(), 4, "FIT_VARIANTS: tau,w,temporal,smoothing[,rule]");
    let target_label = match target {
        Target::Rest => String::new(),
        Target::Mesh(k) => format!(" target mesh {k}"),
        Target::Absolute(k) => format!(" absolute pull to mesh {k} (μ = w σ₁²)"),
    };
    (
        format!(
            "τ {} w {} pull {} smooth {} {rule}{target_label}",
            v[0], v[1], v[2], v[3]
        ),
        FitOptions {
            tau: v[0],
            prior_weight: Some(v[1]),
            temporal: v[2],
            smoothing: v[3],
            smoothing_rule: rule,
            ..FitOptions::default()
        },
        target,
    )
}

/// Per frame, the prior's target: each rest-cage vertex moved by the best rigid motion (Kabsch)
/// of its `k` nearest rest-mesh vertices from the rest frame to that frame.
fn rigid_targets(cage0: &[Point], frames: &[Vec<Point>], k: usize) -> Vec<Vec<Point>> {
    let rest = &frames[0];
    let k = k.min(rest.len());
    let d2 = |a: Point, b: Point| (0..3).map(|c| (a[c] - b[c]).powi(2)).sum::<f64>();
    let near: Vec<Vec<usize>> = cage0
        .par_iter()
        .map(|&c| {
            let mut d: Vec<(f64, usize)> = rest
                .iter()
                .enumerate()
                .map(|(i, &p)| (d2(p, c), i))
                .collect();
            d.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            d[..k].iter().map(|x| x.1).collect()
        })
        .collect();
    let mean = |pts: &[Point], idx: &[usize]| {
        let mut s = [0.0; 3];
        for &i in idx {
            for c in 0..3 {
                s[c] += pts[i][c] / idx.len() as f64;
            }
        }
        s
    };
    frames
        .par_iter()
        .map(|f| {
            cage0
                .iter()
                .zip(&near)
                .map(|(&c0, idx)| {
                    let (m0, mk) = (mean(rest, idx), mean(f, idx));
                    let mut s = [[0.0; 3]; 3];
                    for &i in idx {
                        for a in 0..3 {
                            for b in 0..3 {
                                s[a][b] += (f[i][a] - mk[a]) * (rest[i][b] - m0[b]);
                            }
                        }
                    }
                    let r = cager::geom::closest_rotation(s);
                    let rel = [c0[0] - m0[0], c0[1] - m0[1], c0[2] - m0[2]];
                    let t = cager::geom::mat_vec(&r, rel);
                    [t[0] + mk[0], t[1] + mk[1], t[2] + mk[2]]
                })
                .collect()
        })
        .collect()
}

/// The best cage sequence for jitter at a given RMS, whatever the regulariser, in the quadratic
/// sense: per direction i of Φ = U Σ Vᵀ and coordinate, the coefficients a_i over the frames
/// minimise σ_i² ‖a_i − â_i‖² + λ ‖D² a_i‖² (â_i least squares', D² the second difference), the
/// exact trade-off between Σ ‖Φ C_k − M_k‖² and Σ ‖D² C‖² (V is orthonormal). λ is bisected
/// (in log) until the RMS is `rms` (% of the diagonal); returns that evaluation and λ.
fn frontier(
    phi: &faer::Mat<f64>,
    frames: &[Vec<Point>],
    cage0: &[Point],
    rms: f64,
    diag: f64,
) -> (Evaluation, f64) {
    let seq = SequenceSolver::new(phi, frames, cage0, &[]);
    let s1 = seq.sig[0] * seq.sig[0];
    let (mut lo, mut hi) = (-12.0f64, 4.0f64);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if seq.eval(s1 * 10f64.powf(mid), 0.0, diag).error.rms > rms {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    (seq.eval(s1 * 10f64.powf(lo), 0.0, diag), 10f64.powf(lo))
}

/// The whole-sequence quadratic solve: per direction i of Φ = U Σ Vᵀ and coordinate, the
/// coefficients a_i over the frames minimise σ_i² ‖a_i − â_i‖² + λ ‖D² a_i‖² + μ ‖a_i − t_i‖²
/// (â_i least squares', t_i the targets' coefficients, D² the second difference).
struct SequenceSolver<'a> {
    phi: &'a faer::Mat<f64>,
    frames: &'a [Vec<Point>],
    cage0: &'a [Point],
    sig: Vec<f64>,
    v: faer::Mat<f64>,
    ahat: faer::Mat<f64>,
    t: Option<faer::Mat<f64>>,
    dtd: faer::Mat<f64>,
}

impl<'a> SequenceSolver<'a> {
    fn new(
        phi: &'a faer::Mat<f64>,
        frames: &'a [Vec<Point>],
        cage0: &'a [Point],
        targets: &[Vec<Point>],
    ) -> Self {
        let svd = phi.thin_svd().expect("svd");
        let (n, m, nf) = (phi.nrows(), phi.ncols(), frames.len());
        let sig: Vec<f64> = (0..m).map(|i| svd.S()[i]).collect();
        let ms = faer::Mat::<f64>::from_fn(n, 3 * nf, |i, c| frames[c / 3][i][c % 3]);
        let mut ahat = svd.U().transpose() * &ms;
        for i in 0..m {
            for c in 0..3 * nf {
                ahat[(i, c)] /= sig[i];
            }
        }
        let v = svd.V().to_owned();
        let t = (!targets.is_empty()).then(|| {
            let tm = faer::Mat::<f64>::from_fn(m, 3 * nf, |j, c| targets[c / 3][j][c % 3]);
            v.transpose() * &tm
        });
        let mut dtd = faer::Mat::<f64>::zeros(nf, nf);
        for k in 1..nf.saturating_sub(1) {
            let idx = [k - 1, k, k + 1];
            let w = [1.0, -2.0, 1.0];
            for a in 0..3 {
                for b in 0..3 {
                    dtd[(idx[a], idx[b])] += w[a] * w[b];
                }
            }
        }
        SequenceSolver {
            phi,
            frames,
            cage0,
            sig,
            v,
            ahat,
            t,
            dtd,
        }
    }

    fn eval(&self, lambda: f64, mu: f64, diag: f64) -> Evaluation {
        use faer::linalg::solvers::Solve;
        let (m, nf) = (self.sig.len(), self.frames.len());
        let mut a = faer::Mat::<f64>::zeros(m, 3 * nf);
        for i in 0..m {
            let s2 = self.sig[i] * self.sig[i];
            let mut sys = &self.dtd * faer::Scale(lambda);
            for k in 0..nf {
                sys[(k, k)] += s2 + mu;
            }
            let rhs = faer::Mat::<f64>::from_fn(nf, 3, |k, c| {
                let t = self.t.as_ref().map_or(0.0, |t| t[(i, 3 * k + c)]);
                s2 * self.ahat[(i, 3 * k + c)] + mu * t
            });
            let x = sys.partial_piv_lu().solve(&rhs);
            for k in 0..nf {
                for c in 0..3 {
                    a[(i, 3 * k + c)] = x[(k, c)];
                }
            }
        }
        let cages = cages_of(&(&self.v * &a));
        measure(self.phi, self.frames, &cages, self.cage0, diag)
    }
}

/// The F cages held as the columns of an m by 3F matrix (frame k in columns 3k..3k+3).
fn cages_of(y: &faer::Mat<f64>) -> Vec<Vec<Point>> {
    (0..y.ncols() / 3)
        .map(|f| {
            (0..y.nrows())
                .map(|j| [y[(j, 3 * f)], y[(j, 3 * f + 1)], y[(j, 3 * f + 2)]])
                .collect()
        })
        .collect()
}

/// RMS, KG, jitter and extent of `cages` (one per frame) as [`evaluate`] measures them.
fn measure(
    phi: &faer::Mat<f64>,
    frames: &[Vec<Point>],
    cages: &[Vec<Point>],
    cage0: &[Point],
    diag: f64,
) -> Evaluation {
    use cager::metrics::{jitter_ratio, ErrorAccumulator, MotionAccumulator};
    let (mut errors, mut mesh, mut cage) = (
        ErrorAccumulator::new(diag),
        MotionAccumulator::new(),
        MotionAccumulator::new(),
    );
    for (chunk, cchunk) in frames.chunks(16).zip(cages.chunks(16)) {
        let recon = cager::pipeline::reconstruct_block(phi, cchunk);
        for ((m, r), c) in chunk.iter().zip(&recon).zip(cchunk) {
            errors.push(m, r);
            mesh.push(m);
            cage.push(c);
        }
    }
    Evaluation {
        error: errors.total(),
        jitter_ratio: jitter_ratio(cage.jitter(), mesh.jitter()),
        extent: cage.max_diagonal() / bounding_box_diagonal(cage0),
    }
}

/// Tikhonov toward the targets, every direction: C_k = (ΦᵀΦ + μ I)⁻¹ (Φᵀ M_k + μ T_k) with
/// μ = w σ₁², through Φ's SVD.
fn evaluate_absolute(
    phi: &faer::Mat<f64>,
    frames: &[Vec<Point>],
    cage0: &[Point],
    targets: &[Vec<Point>],
    w: f64,
    diag: f64,
) -> Evaluation {
    let svd = phi.thin_svd().expect("svd");
    let m = phi.ncols();
    let sig: Vec<f64> = (0..m).map(|i| svd.S()[i]).collect();
    let mu = w * sig[0] * sig[0];
    let v = svd.V().to_owned();
    let filt = faer::Mat::<f64>::from_fn(m, m, |i, j| v[(i, j)] / (sig[j] * sig[j] + mu));
    let a = &filt * v.transpose(); // (ΦᵀΦ + μ I)⁻¹
    let mut cages = Vec::with_capacity(frames.len());
    for (chunk, tchunk) in frames.chunks(16).zip(targets.chunks(16)) {
        let b = chunk.len();
        let ms = faer::Mat::<f64>::from_fn(phi.nrows(), 3 * b, |i, c| chunk[c / 3][i][c % 3]);
        let mut rhs = phi.transpose() * &ms;
        for c in 0..3 * b {
            for j in 0..m {
                rhs[(j, c)] += mu * tchunk[c / 3][j][c % 3];
            }
        }
        cages.extend(cages_of(&(&a * &rhs)));
    }
    measure(phi, frames, &cages, cage0, diag)
}

/// [`evaluate`] with the prior's target moved to `targets[k]` in frame k (temporal pull 0: the
/// cages do not depend on each other).
fn evaluate_toward(
    fit: &CageFit,
    phi: &faer::Mat<f64>,
    frames: &[Vec<Point>],
    cage0: &[Point],
    targets: &[Vec<Point>],
    diag: f64,
) -> Evaluation {
    let mut cages = Vec::with_capacity(frames.len());
    for (chunk, tchunk) in frames.chunks(16).zip(targets.chunks(16)) {
        let refs: Vec<&[Point]> = chunk.iter().map(Vec::as_slice).collect();
        let mut block = fit.solve_block(&refs, None);
        if let Some(hq) = fit.prior_response() {
            for (c, t) in block.iter_mut().zip(tchunk) {
                for (i, ci) in c.iter_mut().enumerate() {
                    for (j, (tj, c0)) in t.iter().zip(cage0).enumerate() {
                        let h = hq[(i, j)];
                        for a in 0..3 {
                            ci[a] += h * (tj[a] - c0[a]);
                        }
                    }
                }
            }
        }
        cages.extend(block);
    }
    measure(phi, frames, &cages, cage0, diag)
}

struct Row {
    name: String,
    m: usize,
    regularised: usize,
    ls: Evaluation,
    old: Evaluation,
    new: Vec<Evaluation>,
}

fn meets(e: &Evaluation, ls: &Evaluation) -> bool {
    e.jitter_ratio <= JITTER_MAX
        && e.error.rms <= RMS_MAX_OVER_LS * ls.error.rms
        && e.extent <= EXTENT_MAX
        && e.error.kg <= KG_MAX_OVER_LS * ls.error.kg
}

fn cell(e: &Evaluation) -> String {
    format!(
        "{:.3} / {:.2}x / {:.2}x / {:.3}",
        e.error.rms, e.jitter_ratio, e.extent, e.error.kg
    )
}

/// One cage's row: least squares, the per-frame soft split and each variant on `frames`.
fn evaluate_cage(
    name: &str,
    cage_path: &std::path::Path,
    frames: &[Vec<Point>],
    ls: &FitOptions,
    old: &FitOptions,
    variants: &[Variant],
) -> cager::Result<Row> {
    let rest = &frames[0];
    let diag = bounding_box_diagonal(rest);
    let (cage, _) = prepare_cage(read_mesh(cage_path)?, name)?;
    let phi = mean_value_coordinates(&cage.vertices, &cage.faces, rest)?;
    let run = |o: &FitOptions| -> cager::Result<(Evaluation, usize)> {
        let fit = CageFit::new(phi.as_ref(), &cage, o)?;
        Ok((
            evaluate(&fit, &phi, frames, &cage.vertices, diag),
            fit.regularised(),
        ))
    };
    let (ls_e, _) = run(ls)?;
    if let Ok(spec) = std::env::var("GRID") {
        // GRID=1: log10 λ in -8..=2, log10 μ in -7..=0 by decades; or "l0,l1,m0,m1,step".
        let g: Vec<f64> = spec.split(',').filter_map(|x| x.parse().ok()).collect();
        let (l0, l1, m0, m1, step) = match g[..] {
            [a, b, c, d, e] => (a, b, c, d, e),
            _ => (-8.0, 2.0, -7.0, 0.0, 1.0),
        };
        let steps = |a: f64, b: f64| ((b - a) / step).round() as i32;
        let targets = rigid_targets(&cage.vertices, frames, 32);
        let seq = SequenceSolver::new(&phi, frames, &cage.vertices, &targets);
        let s1 = seq.sig[0] * seq.sig[0];
        let mut best: Option<(f64, String)> = None;
        for li in 0..=steps(l0, l1) {
            for mi in 0..=steps(m0, m1) {
                let (le, me) = (l0 + li as f64 * step, m0 + mi as f64 * step);
                let (l, mu) = (s1 * 10f64.powf(le), s1 * 10f64.powf(me));
                let e = seq.eval(l, mu, diag);
                // How far past the goal, the worst bar (≤ 1 meets it).
                let worst = (e.jitter_ratio / JITTER_MAX)
                    .max(e.error.rms / (RMS_MAX_OVER_LS * ls_e.error.rms))
                    .max(e.extent / EXTENT_MAX)
                    .max(e.error.kg / (KG_MAX_OVER_LS * ls_e.error.kg));
                if best.as_ref().is_none_or(|b| worst < b.0) {
                    best = Some((worst, format!("λ 1e{le:.2} μ 1e{me:.2}: {}", cell(&e))));
                }
            }
        }
        let (w, b) = best.expect("grid");
        println!(
            "grid {name}: best worst-bar ratio {w:.3} at {b} (LS {})",
            cell(&ls_e)
        );
    }
    if std::env::var("FRONTIER").is_ok() {
        let f = frontier(
            &phi,
            frames,
            &cage.vertices,
            RMS_MAX_OVER_LS * ls_e.error.rms,
            diag,
        );
        println!(
            "frontier {name}: at RMS {:.4} (LS {:.4}): jitter {:.3}x, extent {:.3}x, KG {:.3} \
             (LS {:.3}x / {:.3}x), λ {:.3e}",
            f.0.error.rms,
            ls_e.error.rms,
            f.0.jitter_ratio,
            f.0.extent,
            f.0.error.kg,
            ls_e.jitter_ratio,
            ls_e.extent,
            f.1
        );
    }
    let (old_e, regularised) = run(old)?;
    let new = variants
        .iter()
        .map(|(_, o, target)| {
            let k = match *target {
                Target::Rest => return run(o).map(|r| r.0),
                Target::Absolute(k) => {
                    let targets = rigid_targets(&cage.vertices, frames, k);
                    let w = o.prior_weight.unwrap_or(0.0);
                    return Ok(evaluate_absolute(
                        &phi,
                        frames,
                        &cage.vertices,
                        &targets,
                        w,
                        diag,
                    ));
                }
                Target::Mesh(k) => k,
            };
            assert!(
                o.temporal == 0.0 && o.smoothing == 0.0,
                "meshK: pull 0, smooth 0"
            );
            let targets = rigid_targets(&cage.vertices, frames, k);
            // w 0: the targets themselves are the cages (no fit).
            if o.prior_weight == Some(0.0) {
                return Ok(measure(&phi, frames, &targets, &cage.vertices, diag));
            }
            let fit = CageFit::new(phi.as_ref(), &cage, o)?;
            Ok(evaluate_toward(
                &fit,
                &phi,
                frames,
                &cage.vertices,
                &targets,
                diag,
            ))
        })
        .collect::<cager::Result<Vec<_>>>()?;
    Ok(Row {
        name: name.into(),
        m: cage.vertices.len(),
        regularised,
        ls: ls_e,
        old: old_e,
        new,
    })
}

fn main() {
    let corpus = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../corpus")));
    let only: Option<String> = std::env::var("EVAL_ONLY").ok();
    let variants: Vec<Variant> = match std::env::var("FIT_VARIANTS") {
        Ok(v) => v.split(';').map(variant).collect(),
        Err(_) => vec![("default".into(), FitOptions::default(), Target::Rest)],
    };
    let old = FitOptions {
        smoothing: 0.0,
        temporal: 1.0,
        tau: 0.1,
        prior_weight: Some(0.5),
        ..FitOptions::default()
    };
    let ls = FitOptions {
        tau: 0.0,
        ..old.clone()
    };
    let manifest = std::fs::read_to_string(corpus.join("corpus.tsv")).expect("corpus.tsv");
    let mut entries: Vec<(String, PathBuf, PathBuf)> = Vec::new();
    let mut refused: Vec<String> = Vec::new();
    for line in manifest.lines() {
        let f: Vec<&str> = line.split('\t').collect();
        if f.len() < 4 {
            continue;
        }
        if f[3].starts_with("failed") {
            refused.push(format!("{} ({})", f[0], f[3]));
            continue;
        }
        if only
            .as_deref()
            .is_some_and(|o| !o.split(',').any(|p| f[0].contains(p)))
        {
            continue;
        }
        entries.push((f[0].into(), f[1].into(), f[2].into()));
    }
    // One sequence in memory at a time.
    entries.sort_by(|a, b| a.1.cmp(&b.1));
    let mut rows: Vec<Row> = Vec::new();
    let mut loaded: Option<(PathBuf, Vec<Vec<Point>>)> = None;
    for (name, seq, cage_path) in &entries {
        if loaded.as_ref().is_none_or(|(p, _)| p != seq) {
            let frames = FrameSource::open(seq).and_then(|src| {
                (0..src.len())
                    .into_par_iter()
                    .map(|k| src.read_frame(k).map(|f| f.vertices))
                    .collect::<cager::Result<Vec<Vec<Point>>>>()
            });
            match frames {
                Ok(f) => loaded = Some((seq.clone(), f)),
                Err(e) => {
                    refused.push(format!("{name} (sequence: {e})"));
                    loaded = None;
                    continue;
                }
            }
        }
        let frames = &loaded.as_ref().expect("loaded").1;
        match evaluate_cage(name, cage_path, frames, &ls, &old, &variants) {
            Ok(row) => {
                eprintln!("{name} done");
                rows.push(row);
            }
            Err(e) => {
                eprintln!("{name}: {e}");
                refused.push(format!("{name} (fit_eval: {e})"));
            }
        }
    }
    for (vi, (label, _, _)) in variants.iter().enumerate() {
        println!("\n### {label}\n");
        println!("Each cell: RMS % / jitter / extent / KG.\n");
        println!(
            "| cage | m | regularised | least squares | per-frame soft split | {label} | goal |"
        );
        println!("|---|---|---|---|---|---|---|");
        for r in &rows {
            let e = &r.new[vi];
            println!(
                "| {} | {} | {} | {} | {} | **{}** | {} |",
                r.name,
                r.m,
                r.regularised,
                cell(&r.ls),
                cell(&r.old),
                cell(e),
                if meets(e, &r.ls) {
                    "met"
                } else {
                    "**not met**"
                }
            );
        }
    }
    println!("\n### Worst case per column\n");
    println!(
        "| method | RMS / LS | jitter | extent | KG / LS | cages meeting the goal \
         | each bar: jitter / RMS / extent / KG |"
    );
    println!("|---|---|---|---|---|---|---|");
    let worst = |label: &str, get: &dyn Fn(&Row) -> &Evaluation| {
        let f =
            |q: &dyn Fn(&Row) -> f64| {
                rows.iter().map(|r| (q(r), r.name.as_str())).fold(
                    (f64::NEG_INFINITY, ""),
                    |a, b| if b.0 > a.0 { b } else { a },
                )
            };
        let rms = f(&|r| get(r).error.rms / r.ls.error.rms);
        let jit = f(&|r| get(r).jitter_ratio);
        let ext = f(&|r| get(r).extent);
        let kg = f(&|r| get(r).error.kg / r.ls.error.kg);
        let ok = rows.iter().filter(|r| meets(get(r), &r.ls)).count();
        let count = |bar: &dyn Fn(&Evaluation, &Evaluation) -> bool| {
            rows.iter().filter(|r| bar(get(r), &r.ls)).count()
        };
        let bars = [
            count(&|e, _| e.jitter_ratio <= JITTER_MAX),
            count(&|e, ls| e.error.rms <= RMS_MAX_OVER_LS * ls.error.rms),
            count(&|e, _| e.extent <= EXTENT_MAX),
            count(&|e, ls| e.error.kg <= KG_MAX_OVER_LS * ls.error.kg),
        ];
        println!(
            "| {label} | {:.3} ({}) | {:.2}x ({}) | {:.2}x ({}) | {:.3} ({}) | {ok} of {} | {} |",
            rms.0,
            rms.1,
            jit.0,
            jit.1,
            ext.0,
            ext.1,
            kg.0,
            kg.1,
            rows.len(),
            bars.map(|b| b.to_string()).join(" / ")
        );
    };
    worst("least squares", &|r| &r.ls);
    worst("per-frame soft split", &|r| &r.old);
    for (vi, (label, _, _)) in variants.iter().enumerate() {
        worst(label, &|r| &r.new[vi]);
    }
    if !refused.is_empty() {
        println!(
            "\nNot evaluated (refused by the generator, or fit_eval failed): {}",
            refused.join("; ")
        );
    }
}
