//! Handle selection by maxvol: pick the rows of Φ whose submatrix has quasi-maximal volume.
//!
//! CageR inverts the cage coordinates Φ (n mesh vertices × m cage vertices) through m or more
//! "handle" rows. The handles are chosen so that the square submatrix Φ□ = Φ\[I\] is *dominant*:
//! every row of Φ is a combination of the handle rows with coefficients at most 1 + δ in
//! magnitude, i.e. max |Φ Φ\[I\]⁻¹| ≤ 1 + δ. A dominant submatrix has a volume |det Φ\[I\]| within
//! a factor ((1 + δ)√m)^m of the maximum (Goreinov, Oseledets, Savostyanov, Tyrtyshnikov,
//! Zamarashkin 2010, "How to find a good submatrix"), and keeps the inverse well conditioned.
//! [`rect_maxvol`] then adds rows greedily for an over-determined fit (Mikhalev & Oseledets 2018,
//! "Rectangular maximum-volume submatrices and their applications").
//!
//! Numerics: the row choice is invariant under A ↦ A G for any invertible G (B = A A\[I\]⁻¹ does not
//! change). [`select_handles`] makes the selection of maxvol on an orthonormal basis Q = Φ R⁻¹
//! of Φ's column space without forming Q: with R⁻¹ upper triangular, the LU factorisation with
//! partial pivoting of Φ has the same pivot rows and the same L as that of Q, and the starting
//! B = Pᵀ L L₁⁻¹ comes from L alone (L is bounded by 1 and L₁ is the well-conditioned block that
//! partial pivoting chose, so B is accurate however ill-conditioned Φ is).
//!
//! Swaps: the rank-1 updates of B are held back and applied up to [`BLOCK`] at a time, in one
//! pass over B (the pass, not the flops, is what a swap costs on a large B). Between passes the
//! next swap is still the exact argmax: per tile of [`TILE`] rows and column, the largest |B| of
//! the last pass plus the held-back updates' largest contributions bounds every entry, and only
//! the tiles whose bound reaches the best value found are evaluated. So the swaps are those of
//! the textbook loop. Every [`MaxvolOptions::recompute_every`] swaps a sample of B's rows is
//! recomputed from scratch, and B with them when they drifted by more than [`DRIFT_TOL`]; before
//! declaring convergence, the rows of B within 10⁻⁸ of its maximum are recomputed from scratch
//! (all of B when they show drift), so the reported coefficient is not drift.
//!
//! Determinism: repeated runs give identical results. This module's own reductions run in a fixed
//! order (per-column or per-row results reduced sequentially), independent of the thread count;
//! faer's factorisations and products might round differently under another thread count, which
//! could only change a choice at a near-tie. Ties are broken by the lowest column index, then the
//! lowest row index (square), or by the lowest row index (rectangular).

pub use crate::linalg::ColMajor;
use crate::{Error, Result};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::factor::{lu_in_place, lu_in_place_scratch};
use faer::linalg::solvers::{DenseSolveCore, Solve};
use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_unit_upper_triangular_in_place,
    solve_upper_triangular_in_place,
};
use faer::reborrow::Reborrow;
use faer::{Accum, Mat, MatMut, MatRef, Par};
use rayon::prelude::*;

/// Relative tolerance below which a column counts as (numerically) zero or dependent.
///
/// Column j is rejected when its residual after orthogonalisation against the columns before
/// it is at most `RANK_TOL` times its own norm (scale invariant, as maxvol is). Rounding puts an
/// exactly dependent column's residual near 1e-15; a full-rank Φ with condition number κ has
/// residuals of at least about 1/κ, so 1e-12 separates the two for any κ up to about 1e11.
pub const RANK_TOL: f64 = 1e-12;

/// Minimum number of matrix entries per parallel task (smaller jobs run on one thread).
const PAR_GRAIN: usize = 1 << 15;

/// Rows per tile of the tile maxima (max |B| over `TILE` rows of one column), which bound B's
/// entries while rank-1 updates are held back.
pub const TILE: usize = 128;

/// Most swaps whose rank-1 updates are held back before B is updated in one pass (a rank-BLOCK
/// update: one read and write of B for BLOCK swaps). Measured in BENCHMARKS.md ("Square maxvol").
pub const BLOCK: usize = 16;

/// Largest drift of B's recomputed sample rows from their updated values that is left alone;
/// above it B is recomputed from scratch (the drift seen after 50 swaps is about 1e-15).
pub const DRIFT_TOL: f64 = 1e-12;

/// Columns per task, and rows per product, of the pass that applies the held-back updates (a
/// block of B stays in cache from its product to its tile maxima).
const FLUSH_COLS: usize = 16;
const FLUSH_ROWS: usize = 32 * TILE;

/// Options of the maxvol iterations.
#[derive(Clone, Debug, PartialEq)]
pub struct MaxvolOptions {
    /// Stop when max |B| ≤ 1 + delta (square) — each swap multiplies the volume by more than
    /// 1 + delta, so a larger delta means fewer swaps and a looser dominance bound. Default 0.01.
    pub delta: f64,
    /// Most swaps of the square phase; 0 means 100 · r. Default 0 (automatic).
    pub max_iters: usize,
    /// Square: every this many swaps, recompute a sample of B's rows from scratch and all of B
    /// when they drifted by more than [`DRIFT_TOL`]. Rectangular: recompute the row norms from
    /// scratch every this many added rows. 0 means never (the rows of B that could hold its
    /// maximum are still recomputed before convergence is declared). Default 50.
    pub recompute_every: usize,
}

impl Default for MaxvolOptions {
    fn default() -> Self {
        MaxvolOptions {
            delta: 0.01,
            max_iters: 0,
            recompute_every: 50,
        }
    }
}

/// Result of a maxvol selection.
#[derive(Clone, Debug, PartialEq)]
pub struct Selection {
    /// Selected row indices, all distinct. Square: rows\[j\] is the row in position j of A\[I\]
    /// (B = A A\[I\]⁻¹ has B\[rows\[j\], :\] = e_j). Rectangular: the r square rows, then the added
    /// rows in the order they were added.
    pub rows: Vec<usize>,
    /// Swaps of the square phase, plus (rectangular) the number of added rows.
    pub iterations: usize,
    /// Square: max |B_ij| of B = A A\[I\]⁻¹, freshly computed (the rows that hold it).
    /// Rectangular: the largest row
    /// 2-norm of B = A A\[I\]⁺ (n × k), freshly computed; ≤ 1 for the selected rows.
    pub max_coefficient: f64,
    /// Whether the square phase reached max |B| ≤ 1 + delta within max_iters swaps.
    pub converged: bool,
}

/// Column-major dense n × r matrix with stride n (a contiguous copy that rayon can split).
struct Dense {
    n: usize,
    r: usize,
    data: Vec<f64>,
}

impl Dense {
    fn zeros(n: usize, r: usize) -> Self {
        Dense {
            n,
            r,
            data: vec![0.0; n * r],
        }
    }
    fn as_mut(&mut self) -> MatMut<'_, f64> {
        MatMut::from_column_major_slice_mut(&mut self.data, self.n, self.r)
    }
    fn as_ref(&self) -> MatRef<'_, f64> {
        MatRef::from_column_major_slice(&self.data, self.n, self.r)
    }
    #[inline]
    fn at(&self, i: usize, c: usize) -> f64 {
        self.data[c * self.n + i]
    }
    /// Columns per parallel task, so that a task holds about PAR_GRAIN entries.
    fn cols_per_task(&self) -> usize {
        (PAR_GRAIN / self.n.max(1)).max(1)
    }
}

/// Computes row i of A (r entries) into the slice: how maxvol reads A once A's own buffer has
/// become B (see [`square_maxvol_in_place`]). Must give the same values on every call.
pub type RowFn<'a> = dyn Fn(usize, &mut [f64]) -> Result<()> + Sync + 'a;

/// The matrix maxvol runs on, A = Φ D⁻¹ (D: Φ's column norms, or none), read in place or row by
/// row from a [`RowFn`]: no n × r copy besides B.
#[derive(Clone, Copy)]
struct Source<'a> {
    n: usize,
    r: usize,
    entries: Entries<'a>,
    norms: Option<&'a [f64]>,
}

#[derive(Clone, Copy)]
enum Entries<'a> {
    Matrix(MatRef<'a, f64>),
    Rows(&'a RowFn<'a>),
}

impl<'a> Source<'a> {
    fn new(phi: MatRef<'a, f64>, norms: Option<&'a [f64]>) -> Self {
        let (n, r) = phi.shape();
        Source {
            n,
            r,
            entries: Entries::Matrix(phi),
            norms,
        }
    }
    fn rows(n: usize, r: usize, row: &'a RowFn<'a>) -> Self {
        Source {
            n,
            r,
            entries: Entries::Rows(row),
            norms: None,
        }
    }
    /// Row i of A into `out` (r entries).
    fn row(&self, i: usize, out: &mut [f64]) -> Result<()> {
        match self.entries {
            Entries::Matrix(phi) => {
                for (c, x) in out.iter_mut().enumerate() {
                    *x = phi[(i, c)];
                }
            }
            Entries::Rows(f) => {
                f(i, out)?;
                if let Some(c) = out.iter().position(|x| !x.is_finite()) {
                    return Err(Error::Numerical(format!(
                        "maxvol: recomputed row {i} has a non-finite entry in column {c}"
                    )));
                }
            }
        }
        if let Some(d) = self.norms {
            for (x, d) in out.iter_mut().zip(d) {
                *x /= d;
            }
        }
        Ok(())
    }
    /// Rows `rows` as a |rows| × r matrix.
    fn gather(&self, rows: &[usize]) -> Result<Mat<f64>> {
        let mut out = Mat::<f64>::zeros(rows.len(), self.r);
        let mut buf = vec![0.0; self.r];
        for (p, &i) in rows.iter().enumerate() {
            self.row(i, &mut buf)?;
            for (c, &x) in buf.iter().enumerate() {
                out[(p, c)] = x;
            }
        }
        Ok(out)
    }
    /// A as a column-major copy (a matrix source only: a row source's buffer is B already).
    fn to_dense(self, phi: MatRef<'_, f64>) -> Dense {
        let mut data = Vec::with_capacity(self.n * self.r);
        for c in 0..self.r {
            match self.norms {
                Some(d) => data.extend(phi.col(c).iter().map(|x| x / d[c])),
                None => data.extend(phi.col(c).iter().copied()),
            }
        }
        Dense {
            n: self.n,
            r: self.r,
            data,
        }
    }
}

fn par() -> Par {
    faer::get_global_parallelism()
}

fn check_options(opts: &MaxvolOptions) -> Result<()> {
    if !(opts.delta.is_finite() && opts.delta >= 0.0) {
        return Err(Error::Invalid(format!(
            "maxvol: delta must be finite and >= 0, got {}",
            opts.delta
        )));
    }
    Ok(())
}

fn check_finite(a: MatRef<f64>, what: &str) -> Result<()> {
    for c in 0..a.ncols() {
        for (i, x) in a.col(c).iter().enumerate() {
            if !x.is_finite() {
                return Err(Error::Invalid(format!(
                    "{what}: entry ({i}, {c}) is not finite ({x})"
                )));
            }
        }
    }
    Ok(())
}

fn check_shape(a: MatRef<f64>, what: &str) -> Result<()> {
    let (n, r) = a.shape();
    if r == 0 {
        return Err(Error::Invalid(format!("{what}: the matrix has no columns")));
    }
    if n < r {
        return Err(Error::Invalid(format!(
            "{what}: the matrix is {n} × {r}; maxvol needs at least as many rows as columns"
        )));
    }
    Ok(())
}

/// x > t, false when either is NaN (a NaN pivot or norm fails the rank tests).
fn above(x: f64, t: f64) -> bool {
    x.partial_cmp(&t) == Some(std::cmp::Ordering::Greater)
}

fn col_norm(a: MatRef<f64>, c: usize) -> f64 {
    a.col(c).iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// max |x_i| (0 when empty). Fixed-order chunked reduction: vectorisable and deterministic.
#[inline]
fn abs_max(x: &[f64]) -> f64 {
    let mut m = [0.0f64; 8];
    let mut chunks = x.chunks_exact(8);
    for ch in &mut chunks {
        for t in 0..8 {
            let v = ch[t].abs();
            m[t] = if v > m[t] { v } else { m[t] };
        }
    }
    let mut best = m.iter().fold(0.0f64, |a, &b| if b > a { b } else { a });
    for v in chunks.remainder() {
        best = if v.abs() > best { v.abs() } else { best };
    }
    best
}

/// x · y with a fixed-order chunked sum (vectorisable, deterministic).
#[inline]
fn dot(x: &[f64], y: &[f64]) -> f64 {
    let mut acc = [0.0f64; 8];
    let mut xc = x.chunks_exact(8);
    let mut yc = y.chunks_exact(8);
    for (xs, ys) in (&mut xc).zip(&mut yc) {
        for t in 0..8 {
            acc[t] += xs[t] * ys[t];
        }
    }
    let mut s = ((acc[0] + acc[4]) + (acc[1] + acc[5])) + ((acc[2] + acc[6]) + (acc[3] + acc[7]));
    for (xv, yv) in xc.remainder().iter().zip(yc.remainder()) {
        s += xv * yv;
    }
    s
}

/// (row, column, |value|) of the largest |B_ij| given B's tile maxima: the lowest column on
/// ties, then the lowest row in that column.
fn locate_max(b: &Dense, tm: &[f64]) -> (usize, usize, f64) {
    let nt = b.n.div_ceil(TILE);
    let mut c_best = 0;
    let mut v = -1.0;
    for (c, col) in tm.chunks(nt.max(1)).enumerate() {
        let m = col.iter().fold(0.0f64, |a, &x| if x > a { x } else { a });
        if m > v {
            v = m;
            c_best = c;
        }
    }
    let col = &b.data[c_best * b.n..(c_best + 1) * b.n];
    let i = col.iter().position(|x| x.abs() == v).unwrap_or(0);
    (i, c_best, v)
}

/// B = A A\[rows\]⁻¹ (n × r) into `b`, with the selected rows set exactly to unit vectors.
/// Returns B's tile maxima and the location and value of max |B| (see [`locate_max`]).
fn compute_b(a: &Source, rows: &[usize], b: &mut Dense) -> Result<Scan> {
    let mut inv = inverse_on_rows(a, rows)?;
    // A A[rows]⁻¹ = Φ (D⁻¹ A[rows]⁻¹).
    if let Some(d) = a.norms {
        for c in 0..a.r {
            for (k, x) in inv.col_mut(c).iter_mut().enumerate() {
                *x /= d[k];
            }
        }
    }
    match a.entries {
        Entries::Matrix(phi) => {
            faer::linalg::matmul::matmul(b.as_mut(), Accum::Replace, phi, inv.as_ref(), 1.0, par())
        }
        Entries::Rows(_) => {
            // A's rows again, a tile at a time (in parallel), each tile times the inverse.
            let unscaled = Source { norms: None, ..*a };
            let tile = ((1 << 20) / a.r.max(1)).clamp(64, 4096);
            let mut rows_buf = vec![0.0; tile * a.r];
            for t0 in (0..a.n).step_by(tile) {
                let len = tile.min(a.n - t0);
                rows_buf[..len * a.r]
                    .par_chunks_mut(a.r)
                    .enumerate()
                    .try_for_each(|(p, row)| unscaled.row(t0 + p, row))?;
                let block = MatRef::from_row_major_slice(&rows_buf[..len * a.r], len, a.r);
                faer::linalg::matmul::matmul(
                    b.as_mut().subrows_mut(t0, len),
                    Accum::Replace,
                    block,
                    inv.as_ref(),
                    1.0,
                    par(),
                );
            }
        }
    }
    Ok(set_unit_rows(b, rows))
}

/// A\[rows\]⁻¹ (r × r), or an error when A\[rows\] is (numerically) singular.
fn inverse_on_rows(a: &Source, rows: &[usize]) -> Result<Mat<f64>> {
    let r = a.r;
    let sub = a.gather(rows)?;
    let lu = sub.partial_piv_lu();
    let u = lu.U();
    for j in 0..r {
        let norm = col_norm(sub.as_ref(), j);
        let piv = u[(j, j)].abs();
        if !above(piv, RANK_TOL * norm) {
            return Err(Error::Numerical(format!(
                "maxvol: the {r} × {r} submatrix on the selected rows is (numerically) singular \
                 (column {j}: LU pivot {piv:.3e} vs column norm {norm:.3e})"
            )));
        }
    }
    let inv = lu.inverse();
    if inv.col_iter().any(|c| c.iter().any(|x| !x.is_finite())) {
        return Err(Error::Numerical(format!(
            "maxvol: the {r} × {r} submatrix on the selected rows has no finite inverse"
        )));
    }
    Ok(inv)
}

/// Relative margin of [`confirm_max`]: rows of the updated B more than this (times max |B|)
/// below the largest cannot hold the fresh maximum unless B drifted by as much, which the
/// recomputed rows rule out.
const CONFIRM_MARGIN: f64 = 1e-8;

/// max |B| of a fresh B = A A\[rows\]⁻¹ without recomputing all of B: `val` is max |B| of the
/// updated B; only its rows within CONFIRM_MARGIN val of it are recomputed (one r × r inverse and
/// r² per row instead of 2 n r²). `None` when a recomputed row differs from the updated one by
/// more than a quarter of the margin (drift larger than assumed: recompute B in full). The drift
/// of the rows not recomputed is taken to be of the same order as that of the recomputed ones
/// (the rank-1 updates treat every row alike).
fn confirm_max(a: &Source, rows: &[usize], b: &Dense, val: f64) -> Result<Option<f64>> {
    let (n, r) = (b.n, b.r);
    let mut row_max = vec![0.0f64; n];
    for c in 0..r {
        for (m, x) in row_max.iter_mut().zip(&b.data[c * n..(c + 1) * n]) {
            let v = x.abs();
            *m = if v > *m { v } else { *m };
        }
    }
    let mut selected = vec![false; n];
    for &i in rows {
        selected[i] = true;
    }
    // The rows within the margin of the largest, and always the largest unselected row (so
    // that the drift is measured at least once). Selected rows are exact unit vectors in both.
    let cut = val * (1.0 - CONFIRM_MARGIN);
    let mut top: Option<usize> = None;
    for i in (0..n).filter(|&i| !selected[i]) {
        if top.is_none_or(|t| row_max[i] > row_max[t]) {
            top = Some(i);
        }
    }
    let candidates: Vec<usize> = (0..n)
        .filter(|&i| !selected[i] && (row_max[i] >= cut || Some(i) == top))
        .collect();
    let mut fresh_max = if rows.is_empty() { 0.0 } else { 1.0f64 };
    let inv = inverse_on_rows(a, rows)?;
    let mut ai = vec![0.0; r];
    for &i in &candidates {
        a.row(i, &mut ai)?;
        for c in 0..r {
            let x: f64 = (0..r).map(|k| ai[k] * inv[(k, c)]).sum();
            if (x - b.at(i, c)).abs() > 0.25 * CONFIRM_MARGIN * val {
                return Ok(None);
            }
            fresh_max = fresh_max.max(x.abs());
        }
    }
    Ok(Some(fresh_max))
}

/// B's tile maxima, tm\[c ⌈n / TILE⌉ + T\] = max |B\[T TILE.., c\]| over the tile's rows, and the
/// location and value of max |B|.
struct Scan {
    tm: Vec<f64>,
    at: (usize, usize, f64),
}

/// Sets the selected rows of B to their exact unit vectors; returns its tile maxima and the
/// location and value of max |B| (see [`locate_max`]).
fn set_unit_rows(b: &mut Dense, rows: &[usize]) -> Scan {
    let n = b.n;
    let nt = n.div_ceil(TILE);
    let cpt = b.cols_per_task();
    let mut tm = vec![0.0; nt * b.r];
    b.data
        .par_chunks_mut(n)
        .zip(tm.par_chunks_mut(nt.max(1)))
        .with_min_len(cpt)
        .enumerate()
        .for_each(|(c, (col, t))| {
            for (p, &i) in rows.iter().enumerate() {
                col[i] = if p == c { 1.0 } else { 0.0 };
            }
            for (x, tile) in t.iter_mut().zip(col.chunks(TILE)) {
                *x = abs_max(tile);
            }
        });
    let at = locate_max(b, &tm);
    Scan { tm, at }
}

/// Rank-1 updates of B held back: B_t = B − Σ_{s<t} u_s w_sᵀ, with u_s = B_{s−1}\[:, j_s\] (the
/// selected rows exact) and w_s = (B_{s−1}\[i_s, :\] − e_{j_s}ᵀ) / B_{s−1}\[i_s, j_s\], and per tile
/// and column a bound on |B_t|: the tile maximum of B plus Σ_s max_tile |u_s| |w_s\[c\]|.
struct Delayed {
    t: usize,
    /// n × BLOCK, u_s at s n.
    u: Vec<f64>,
    /// r × BLOCK, w_s\[c\] at c BLOCK + s.
    w: Vec<f64>,
    /// As the tile maxima.
    bound: Vec<f64>,
    /// Index of the largest bound (the first on ties).
    top: usize,
}

impl Delayed {
    fn new(n: usize, r: usize) -> Self {
        Delayed {
            t: 0,
            u: vec![0.0; n * BLOCK],
            w: vec![0.0; r * BLOCK],
            bound: Vec::new(),
            top: 0,
        }
    }

    /// Starts a block on B with tile maxima `tm`.
    fn reset(&mut self, tm: Vec<f64>) {
        self.t = 0;
        self.bound = tm;
        self.top = first_max(&self.bound);
    }

    /// Σ_{s<t} u_s\[i\] w_s\[c\] for the rows i0..i0 + acc.len() of column c, into `acc` (the
    /// same sums, in the same order, as [`Delayed::value`]; B after the pass that applies them
    /// agrees to rounding).
    #[inline]
    fn sums(&self, n: usize, c: usize, i0: usize, acc: &mut [f64]) {
        acc.fill(0.0);
        for s in 0..self.t {
            let ws = self.w[c * BLOCK + s];
            let us = &self.u[s * n + i0..s * n + i0 + acc.len()];
            for (a, u) in acc.iter_mut().zip(us) {
                *a += ws * u;
            }
        }
    }

    /// B_t\[i, c\].
    #[inline]
    fn value(&self, b: &Dense, i: usize, c: usize) -> f64 {
        let mut acc = 0.0;
        for s in 0..self.t {
            acc += self.w[c * BLOCK + s] * self.u[s * b.n + i];
        }
        b.at(i, c) - acc
    }

    /// Holds back the swap of row i into position j (`rows` before the swap): appends u_t and
    /// w_t and raises the bounds by their contributions.
    fn push(&mut self, b: &Dense, rows: &[usize], i: usize, j: usize) {
        let (n, r, t) = (b.n, b.r, self.t);
        let mut wt: Vec<f64> = (0..r).map(|c| self.value(b, i, c)).collect();
        let bij = wt[j];
        wt[j] -= 1.0;
        let mut ut = vec![0.0; n];
        for (tile, x) in ut.chunks_mut(TILE).enumerate() {
            let i0 = tile * TILE;
            self.sums(n, j, i0, x);
            for (v, bq) in x.iter_mut().zip(&b.data[j * n + i0..]) {
                *v = bq - *v;
            }
        }
        for (p, &q) in rows.iter().enumerate() {
            ut[q] = if p == j { 1.0 } else { 0.0 };
        }
        self.u[t * n..(t + 1) * n].copy_from_slice(&ut);
        for (c, x) in wt.iter().enumerate() {
            self.w[c * BLOCK + t] = x / bij;
        }
        let nt = n.div_ceil(TILE);
        let umax: Vec<f64> = ut.chunks(TILE).map(abs_max).collect();
        for c in 0..r {
            let wc = self.w[c * BLOCK + t].abs();
            for (x, um) in self.bound[c * nt..(c + 1) * nt].iter_mut().zip(&umax) {
                *x += um * wc;
            }
        }
        self.top = first_max(&self.bound);
        self.t += 1;
    }

    /// The exact argmax of |B_t| over the unselected rows, evaluating only the tiles whose bound
    /// reaches the best value found; returns (row, column, max |B_t|) with the selected rows'
    /// unit entries counted (the tie rules of [`locate_max`]), and the number of tiles evaluated.
    fn argmax(&self, b: &Dense, selected: &[bool]) -> ((usize, usize, f64), usize) {
        let n = b.n;
        let nt = n.div_ceil(TILE);
        let mut best = (-1.0f64, usize::MAX, usize::MAX);
        let mut acc = [0.0f64; TILE];
        let mut eval = |p: usize, best: &mut (f64, usize, usize)| {
            let (c, tile) = (p / nt, p % nt);
            let i0 = tile * TILE;
            let len = TILE.min(n - i0);
            self.sums(n, c, i0, &mut acc[..len]);
            let col = &b.data[c * n + i0..c * n + i0 + len];
            for (k, (x, a)) in col.iter().zip(&acc[..len]).enumerate() {
                let v = (x - a).abs();
                let i = i0 + k;
                if !selected[i] && (v > best.0 || (v == best.0 && (c, i) < (best.1, best.2))) {
                    *best = (v, c, i);
                }
            }
        };
        // The tile with the largest bound first, for a good threshold.
        let first = self.top;
        eval(first, &mut best);
        let mut evaluated = 1;
        for (p, &x) in self.bound.iter().enumerate() {
            // The bound and the values round differently; the margin covers it.
            if p != first && x * (1.0 + 1e-12) >= best.0 {
                eval(p, &mut best);
                evaluated += 1;
            }
        }
        let at = if best.0 > 1.0 {
            (best.2, best.1, best.0)
        } else {
            // A selected row's unit entry is the maximum: max |B| = 1, converged for any δ.
            (0, 0, 1.0)
        };
        (at, evaluated)
    }

    /// Applies the held-back updates to B in one pass (B ← B − U Wᵀ, a rank-t product per block
    /// of rows and columns), sets the selected rows (`rows`, after the swaps) to their exact unit
    /// vectors, and returns B's tile maxima and max |B|.
    fn flush(&mut self, b: &mut Dense, rows: &[usize]) -> Scan {
        let (n, r, t) = (b.n, b.r, self.t);
        let nt = n.div_ceil(TILE);
        let mut in_tile: Vec<Vec<(usize, usize)>> = vec![Vec::new(); nt];
        for (p, &q) in rows.iter().enumerate() {
            in_tile[q / TILE].push((q, p));
        }
        let u = MatRef::from_column_major_slice(&self.u, n, BLOCK).get(.., ..t);
        let w = MatRef::from_row_major_slice(&self.w, r, BLOCK).get(.., ..t);
        let mut tm = vec![0.0; nt * r];
        b.data
            .par_chunks_mut(n * FLUSH_COLS)
            .zip(tm.par_chunks_mut(nt * FLUSH_COLS))
            .enumerate()
            .for_each(|(k, (cols, tms))| {
                let c0 = k * FLUSH_COLS;
                let kc = cols.len() / n;
                let wk = w.get(c0..c0 + kc, ..);
                for i0 in (0..n).step_by(FLUSH_ROWS) {
                    let len = FLUSH_ROWS.min(n - i0);
                    let blk = MatMut::from_column_major_slice_mut(cols, n, kc);
                    faer::linalg::matmul::matmul(
                        blk.get_mut(i0..i0 + len, ..),
                        Accum::Add,
                        u.get(i0..i0 + len, ..),
                        wk.transpose(),
                        -1.0,
                        Par::Seq,
                    );
                    for (dc, col) in cols.chunks_mut(n).enumerate() {
                        let c = c0 + dc;
                        for tile in i0 / TILE..(i0 + len).div_ceil(TILE) {
                            let y = &mut col[tile * TILE..((tile + 1) * TILE).min(n)];
                            for &(q, p) in &in_tile[tile] {
                                y[q - tile * TILE] = if p == c { 1.0 } else { 0.0 };
                            }
                            tms[dc * nt + tile] = abs_max(y);
                        }
                    }
                }
            });
        self.reset(tm.clone());
        let at = locate_max(b, &tm);
        Scan { tm, at }
    }
}

/// Rows `sample` of a fresh B = A A\[rows\]⁻¹, as the columns of an r × |sample| matrix: one
/// LU of A\[rows\]ᵀ and a solve (about r³ / 1.5 flops, a third of forming the inverse).
fn fresh_rows(a: &Source, rows: &[usize], sample: &[usize]) -> Result<Mat<f64>> {
    let r = a.r;
    let sub_t = a.gather(rows)?.transpose().to_owned();
    let rhs = a.gather(sample)?.transpose().to_owned();
    let x = sub_t.partial_piv_lu().solve(&rhs);
    if x.col_iter().any(|c| c.iter().any(|v| !v.is_finite())) {
        return Err(Error::Numerical(format!(
            "maxvol: the {r} × {r} submatrix on the selected rows has no finite inverse"
        )));
    }
    Ok(x)
}

/// Index of the largest entry (the first on ties; 0 when empty or all NaN).
fn first_max(x: &[f64]) -> usize {
    let mut best = 0;
    for (p, &v) in x.iter().enumerate() {
        if v > x[best] {
            best = p;
        }
    }
    best
}

/// max |fresh B − B| over the rows `sample` of B.
fn sample_drift(a: &Source, rows: &[usize], b: &Dense, sample: &[usize]) -> Result<f64> {
    let x = fresh_rows(a, rows, sample)?;
    let mut drift = 0.0f64;
    for (q, &i) in sample.iter().enumerate() {
        for c in 0..a.r {
            drift = drift.max((x[(c, q)] - b.at(i, c)).abs());
        }
    }
    Ok(drift)
}

/// The starting rows and B = A A\[rows\]⁻¹ of square maxvol from one LU factorisation of A with
/// partial pivoting, P A = L U: the rows are the first r pivot rows, and B = Pᵀ L L₁⁻¹ (L₁ the
/// top r × r block of L), one triangular solve (n r² flops) instead of a second factorisation
/// and a product. All in B's own buffer: LU in place, the solve on L's lower rows, then the rows
/// put back in A's order. `None` when a pivot fails the rank test of [`lu_pivot_rows`].
fn lu_start(a: &Source) -> Option<(Vec<usize>, Dense)> {
    let Entries::Matrix(phi) = a.entries else {
        return None;
    };
    lu_start_in(a.to_dense(phi))
}

/// [`lu_start`] on A given as B's buffer (overwritten, also when the rank test fails).
fn lu_start_in(mut b: Dense) -> Option<(Vec<usize>, Dense)> {
    let (n, r) = (b.n, b.r);
    let norms: Vec<f64> = b
        .data
        .chunks(n.max(1))
        .take(r)
        .map(|col| col.iter().map(|x| x.powi(2)).sum::<f64>().sqrt())
        .collect();
    let mut fwd = vec![0usize; n];
    let mut bwd = vec![0usize; n];
    let mut mem = MemBuffer::new(lu_in_place_scratch::<usize, f64>(
        n,
        r,
        par(),
        Default::default(),
    ));
    lu_in_place(
        b.as_mut(),
        &mut fwd,
        &mut bwd,
        par(),
        MemStack::new(&mut mem),
        Default::default(),
    );
    drop(bwd);
    for (j, norm) in norms.iter().enumerate() {
        if !above(b.at(j, j).abs(), RANK_TOL * norm) {
            return None;
        }
    }
    // X with X L₁ = L₂ (the rows below the top block), solved as L₁ᵀ Xᵀ = L₂ᵀ (unit upper
    // triangular: only L₁'s strict lower part is read) on the transposed view of L₂, in place.
    {
        let (top, bottom) = b.as_mut().split_at_row_mut(r);
        solve_unit_upper_triangular_in_place(top.rb().transpose(), bottom.transpose_mut(), par());
    }
    // Row p of P A is row fwd[p] of A: B's pivot rows are unit vectors (set by the caller), and
    // row fwd[p] of B is row p of Pᵀ L L₁⁻¹.
    let cpt = b.cols_per_task();
    b.data.par_chunks_mut(n).with_min_len(cpt).for_each(|col| {
        let lower = col.to_vec();
        for (&i, &v) in fwd[r..].iter().zip(&lower[r..]) {
            col[i] = v;
        }
    });
    Some((fwd[..r].to_vec(), b))
}

/// Initial rows: the first r pivot rows of A's LU factorisation with partial pivoting.
fn lu_pivot_rows(a: MatRef<f64>, what: &str) -> Result<Vec<usize>> {
    let r = a.ncols();
    let lu = a.partial_piv_lu();
    let u = lu.U();
    for j in 0..r {
        let norm = col_norm(a, j);
        let piv = u[(j, j)].abs();
        if !above(piv, RANK_TOL * norm) {
            return Err(Error::Numerical(if norm == 0.0 {
                format!("{what}: column {j} is zero, so no {r} rows are linearly independent")
            } else {
                format!(
                    "{what}: the matrix is (numerically) rank deficient: column {j} is a \
                     combination of the columns before it (LU pivot {piv:.3e} vs column norm \
                     {norm:.3e})"
                )
            }));
        }
    }
    // P A = L U: row p of P A is row fwd[p] of A.
    let (fwd, _) = lu.P().arrays();
    Ok(fwd[..r].to_vec())
}

/// Square maxvol: r rows of A whose r × r submatrix is dominant (quasi-maximal volume).
///
/// Starts from the pivot rows of A's LU factorisation with partial pivoting (already a good
/// submatrix; B = A A\[I\]⁻¹ comes from the same LU), then swaps greedily: (i, j) = argmax |B_ij|;
/// while |B_ij| > 1 + δ, row i replaces position j (multiplying |det A\[I\]| by |B_ij|) and B
/// gets the rank-1 update B ← B − B\[:,j\] (B\[i,:\] − e_jᵀ) / B_ij, O(n r) per swap.
///
/// Inputs:
///   a     n by r matrix, n >= r, finite, of full column rank
///   opts  options; opts.delta is the dominance tolerance
/// Outputs:
///   Selection with rows: r distinct indices in 0..n (rows\[j\] is position j), max_coefficient
///   = max |A A\[rows\]⁻¹|, converged = (max_coefficient <= 1 + delta)
///
/// Errors: Invalid for a bad shape, a non-finite entry or a bad delta; Numerical when A is
/// (numerically) rank deficient.
pub fn square_maxvol(a: MatRef<f64>, opts: &MaxvolOptions) -> Result<Selection> {
    let _block = crate::linalg::block();
    check_options(opts)?;
    check_shape(a, "square_maxvol")?;
    check_finite(a, "square_maxvol")?;
    Ok(square_run(a, opts)?.0)
}

/// Square maxvol on a checked `a` from its LU's pivot rows, and its final B.
fn square_run(a: MatRef<f64>, opts: &MaxvolOptions) -> Result<(Selection, Dense)> {
    let source = Source::new(a, None);
    square_from_lu(&source, opts).unwrap_or_else(|| {
        // The LU's rank test failed: its message names the column.
        let start = lu_pivot_rows(a, "square_maxvol")?;
        square_core(&source, start, opts)
    })
}

/// Square maxvol from the pivot rows of `a`'s LU with B from the same LU (in B's buffer), and
/// its final B; `None` when the LU finds `a` (nearly) rank deficient.
fn square_from_lu(a: &Source, opts: &MaxvolOptions) -> Option<Result<(Selection, Dense)>> {
    let (start, mut b) = lu_start(a)?;
    let first = set_unit_rows(&mut b, &start);
    Some(square_swaps(a, start, b, first, opts))
}

/// `count` rows at a fixed stride through 0..n, leaving out the selected ones: the rows whose
/// drift from a fresh B is sampled.
fn stride_sample(n: usize, count: usize, selected: &[bool]) -> impl Iterator<Item = usize> + '_ {
    (0..count)
        .map(move |k| k * n / count)
        .filter(|&q| !selected[q])
}

/// Largest drift of B's sample rows that [`square_maxvol_with_b`] hands on; above it, B is
/// recomputed from scratch first. B's entries are at most 1 + δ, so this is about 10⁴ ulp.
pub const FINAL_DRIFT_TOL: f64 = 1e-13;

/// [`square_maxvol`], then `finish` on its final B = A A\[rows\]⁻¹ (n by r, the selected rows
/// exact unit vectors) before B is dropped: B is the well-conditioned basis of A's columns that
/// maxvol already paid for (A = B A\[rows\], |B| ≤ 1 + δ), so a caller can take AᵀA =
/// A\[rows\]ᵀ (BᵀB) A\[rows\] from it without another pass of factorisation over A.
///
/// Inputs:
///   a       n by r matrix, n >= r, finite
///   opts    options
///   finish  called once with B (n by r)
/// Outputs:
///   the Selection of [`square_maxvol`] (the same rows) and what `finish` returned. B's drift
///   from the swaps' updates is checked on sample rows and B recomputed when it exceeds
///   [`FINAL_DRIFT_TOL`].
pub fn square_maxvol_with_b<T>(
    a: MatRef<f64>,
    opts: &MaxvolOptions,
    finish: impl FnOnce(MatRef<'_, f64>) -> T,
) -> Result<(Selection, T)> {
    let _block = crate::linalg::block();
    check_options(opts)?;
    check_shape(a, "square_maxvol")?;
    check_finite(a, "square_maxvol")?;
    let (selection, mut b) = square_run(a, opts)?;
    refresh_drifted(&Source::new(a, None), &selection, &mut b)?;
    let out = finish(b.as_ref());
    Ok((selection, out))
}

/// Recomputes the final B when its sample rows drifted by more than [`FINAL_DRIFT_TOL`] from a
/// fresh B (only after swaps: the LU's B is fresh).
fn refresh_drifted(source: &Source, selection: &Selection, b: &mut Dense) -> Result<()> {
    if selection.iterations == 0 {
        return Ok(());
    }
    let mut selected = vec![false; source.n];
    for &q in &selection.rows {
        selected[q] = true;
    }
    let sample: Vec<usize> = stride_sample(source.n, 16, &selected).collect();
    if sample_drift(source, &selection.rows, b, &sample)? > FINAL_DRIFT_TOL {
        compute_b(source, &selection.rows, b)?;
    }
    Ok(())
}

/// [`square_maxvol_with_b`] on A handed over whole, for an A too large to keep beside B: A's
/// buffer becomes B = A A\[rows\]⁻¹ in place (LU in place, the triangular solve, the swaps'
/// rank-1 updates), and `row` recomputes the rows of A that the swaps' checks read (the
/// selected rows, a few sample rows; all of them, a tile at a time, only if B drifted).
///
/// Inputs:
///   a     n by r matrix, n >= r, finite (consumed)
///   row   row i of the same A, on demand, with the same values
///   opts  options
/// Outputs:
///   `Some` of the Selection of [`square_maxvol`] (the same rows) and B (n by r, the selected
///   rows exact unit vectors); `None` when A's LU start fails its rank test: A is then lost, and
///   [`square_maxvol`] on a recomputed A names the column at fault.
pub fn square_maxvol_in_place(
    a: ColMajor,
    row: &RowFn<'_>,
    opts: &MaxvolOptions,
) -> Result<Option<(Selection, ColMajor)>> {
    let _block = crate::linalg::block();
    check_options(opts)?;
    check_shape(a.as_ref(), "square_maxvol")?;
    check_finite(a.as_ref(), "square_maxvol")?;
    let (n, r) = (a.nrows(), a.ncols());
    let source = Source::rows(n, r, row);
    let buffer = Dense {
        n,
        r,
        data: a.into_vec(),
    };
    let Some((start, mut b)) = lu_start_in(buffer) else {
        return Ok(None);
    };
    let first = set_unit_rows(&mut b, &start);
    let (selection, mut b) = square_swaps(&source, start, b, first, opts)?;
    refresh_drifted(&source, &selection, &mut b)?;
    Ok(Some((selection, ColMajor::from_vec(b.data, n, r)?)))
}

/// Square maxvol from given starting rows (a warm start, or a start chosen for a test).
///
/// Inputs:
///   a      n by r matrix, n >= r, finite
///   start  r distinct row indices in 0..n with A\[start\] nonsingular
///   opts   options
/// Outputs:
///   Selection as for [`square_maxvol`]
pub fn square_maxvol_from(
    a: MatRef<f64>,
    start: &[usize],
    opts: &MaxvolOptions,
) -> Result<Selection> {
    let _block = crate::linalg::block();
    check_options(opts)?;
    check_shape(a, "square_maxvol_from")?;
    check_finite(a, "square_maxvol_from")?;
    let (n, r) = a.shape();
    if start.len() != r {
        return Err(Error::Invalid(format!(
            "square_maxvol_from: {} starting rows for a matrix with {r} columns",
            start.len()
        )));
    }
    let mut seen = vec![false; n];
    for &i in start {
        if i >= n {
            return Err(Error::Invalid(format!(
                "square_maxvol_from: starting row {i} out of range (n = {n})"
            )));
        }
        if std::mem::replace(&mut seen[i], true) {
            return Err(Error::Invalid(format!(
                "square_maxvol_from: starting row {i} appears twice"
            )));
        }
    }
    Ok(square_core(&Source::new(a, None), start.to_vec(), opts)?.0)
}

fn square_core(a: &Source, rows: Vec<usize>, opts: &MaxvolOptions) -> Result<(Selection, Dense)> {
    let mut b = Dense::zeros(a.n, a.r);
    let start = compute_b(a, &rows, &mut b)?;
    square_swaps(a, rows, b, start, opts)
}

/// The swap loop of square maxvol from `rows` and its B = A A\[rows\]⁻¹, with `start` its tile
/// maxima and max |B|.
///
/// ```text
/// (i, j, v) = argmax |B|
/// while v > 1 + δ:
///     hold back the swap of row i into position j        (u_t, w_t; bounds raised)
///     if BLOCK swaps are held back, or finding the argmax among them cost a pass over B:
///         apply them to B in one pass                    (new tile maxima, exact argmax)
///         every recompute_every swaps: recompute sample rows, and B if they drifted
///     else:
///         (i, j, v) = argmax |B_t| over the tiles whose bound reaches the best found
/// confirm v on fresh rows of B (or recompute B and go on)
/// ```
fn square_swaps(
    a: &Source,
    mut rows: Vec<usize>,
    mut b: Dense,
    start: Scan,
    opts: &MaxvolOptions,
) -> Result<(Selection, Dense)> {
    let (n, r) = (a.n, a.r);
    let nt = n.div_ceil(TILE);
    let max_iters = if opts.max_iters == 0 {
        100 * r
    } else {
        opts.max_iters
    };
    let limit = 1.0 + opts.delta;
    let mut selected = vec![false; n];
    for &q in &rows {
        selected[q] = true;
    }
    let mut held = Delayed::new(n, r);
    held.reset(start.tm);
    let (mut i, mut j, mut val) = start.at;
    let mut iterations = 0;
    let mut fresh = true; // B computed from scratch, no update since
    let mut since_check = 0; // swaps since the last drift check or recomputation
    let mut costly = false; // the last lazy argmax evaluated as much as a pass over B
    let converged = loop {
        if val <= limit {
            if held.t > 0 {
                (i, j, val) = held.flush(&mut b, &rows).at;
                continue;
            }
            if fresh {
                break true;
            }
            // Confirm on fresh rows of B (the updated one may carry drift): the rows that could
            // hold the maximum, or all of B when they show drift or exceed the limit.
            if let Some(v) = confirm_max(a, &rows, &b, val)? {
                if v <= limit {
                    val = v;
                    break true;
                }
            }
            let scan = compute_b(a, &rows, &mut b)?;
            held.reset(scan.tm);
            (i, j, val) = scan.at;
            fresh = true;
            since_check = 0;
            continue;
        }
        if iterations >= max_iters {
            break false;
        }
        // Swap row i into position j.
        held.push(&b, &rows, i, j);
        selected[rows[j]] = false;
        selected[i] = true;
        rows[j] = i;
        iterations += 1;
        since_check += 1;
        fresh = false;
        if held.t == BLOCK || costly {
            (i, j, val) = held.flush(&mut b, &rows).at;
            costly = false;
            if opts.recompute_every > 0 && since_check >= opts.recompute_every {
                // The current argmax row and rows at a fixed stride.
                let sample: Vec<usize> = std::iter::once(i)
                    .filter(|&q| !selected[q])
                    .chain(stride_sample(n, 8, &selected))
                    .collect();
                if sample_drift(a, &rows, &b, &sample)? > DRIFT_TOL {
                    let scan = compute_b(a, &rows, &mut b)?;
                    held.reset(scan.tm);
                    (i, j, val) = scan.at;
                    fresh = true;
                }
                since_check = 0;
            }
        } else {
            let (at, evaluated) = held.argmax(&b, &selected);
            (i, j, val) = at;
            // An eighth of B's tiles evaluated: the next swap flushes instead.
            costly = 8 * evaluated >= nt * r;
        }
    };
    if !converged && !fresh {
        // Stopped by max_iters: report the fresh coefficient (a converged one is confirmed).
        val = compute_b(a, &rows, &mut b)?.at.2;
    }
    Ok((
        Selection {
            rows,
            iterations,
            max_coefficient: val,
            converged,
        },
        b,
    ))
}

/// Rectangular maxvol: k rows of A (r ≤ k ≤ n) whose k × r submatrix has a large volume
/// √det(A\[I\]ᵀ A\[I\]) (Mikhalev & Oseledets 2018).
///
/// Starts from [`square_maxvol`], then adds rows greedily: the next row is the unselected row
/// with the largest row norm of B = A A\[I\]⁺, i.e. the largest ℓ_i = a_iᵀ (A\[I\]ᵀ A\[I\])⁻¹ a_i;
/// adding it multiplies det(A\[I\]ᵀ A\[I\]) by 1 + ℓ_i, the largest factor available. The state is
/// Z = A (A\[I\]ᵀ A\[I\])⁻¹ (n × r, row-major) with the rank-1 update Z ← Z − u z_pᵀ / (1 + ℓ_p),
/// where u = Z a_p and z_p = Z\[p, :\]ᵀ, and ℓ ← ℓ − u² / (1 + ℓ_p): one O(n r) sweep over Z per
/// row (each update is applied in the sweep that computes the next u). Z and ℓ are recomputed
/// from a QR of A\[I\] every opts.recompute_every additions and at the end.
///
/// Inputs:
///   a     n by r matrix, n >= r, finite, of full column rank
///   k     number of rows, r <= k <= n
///   opts  options (delta and max_iters apply to the square phase)
/// Outputs:
///   Selection with rows: k distinct indices in 0..n in selection order (the r square rows
///   first), max_coefficient = largest row 2-norm of A A\[rows\]⁺, converged = the square
///   phase's
pub fn rect_maxvol(a: MatRef<f64>, k: usize, opts: &MaxvolOptions) -> Result<Selection> {
    let _block = crate::linalg::block();
    check_options(opts)?;
    check_shape(a, "rect_maxvol")?;
    let (n, r) = a.shape();
    if k < r || k > n {
        return Err(Error::Invalid(format!(
            "rect_maxvol: asked for {k} rows of a {n} × {r} matrix; need {r} <= k <= {n}"
        )));
    }
    check_finite(a, "rect_maxvol")?;
    let start = lu_pivot_rows(a, "rect_maxvol")?;
    let source = Source::new(a, None);
    let square = square_core(&source, start, opts)?.0;
    rect_core(&source, square, k, opts)
}

/// Row-major dense n × r matrix (row i contiguous), for the row-wise updates of rect_maxvol.
struct RowMajor {
    n: usize,
    r: usize,
    data: Vec<f64>,
}

impl RowMajor {
    fn from_source(a: &Source) -> Result<Self> {
        let (n, r) = (a.n, a.r);
        let mut data = vec![0.0; n * r];
        for (i, row) in data.chunks_exact_mut(r.max(1)).enumerate() {
            a.row(i, row)?;
        }
        Ok(RowMajor { n, r, data })
    }
    fn row(&self, i: usize) -> &[f64] {
        &self.data[i * self.r..(i + 1) * self.r]
    }
    /// The transpose, r × n column-major: the layout faer's triangular solves prefer.
    fn transpose_mut(&mut self) -> MatMut<'_, f64> {
        MatMut::from_column_major_slice_mut(&mut self.data, self.r, self.n)
    }
    fn rows_per_task(&self) -> usize {
        (PAR_GRAIN / self.r.max(1)).max(1)
    }
}

/// ℓ_i = ‖a_iᵀ R⁻¹‖² into `l` and Z = A R⁻¹ R⁻ᵀ = A (A\[I\]ᵀ A\[I\])⁻¹ into `z`, where
/// A\[rows\] = Q R (thin QR), without forming the squared-condition Gram matrix.
fn compute_rect(a: &RowMajor, rows: &[usize], z: &mut RowMajor, l: &mut [f64]) -> Result<()> {
    let r = a.r;
    let sub = Mat::from_fn(rows.len(), r, |p, c| a.data[rows[p] * r + c]);
    let qr = sub.qr();
    let rf = qr.thin_R();
    for j in 0..r {
        let d = rf[(j, j)];
        if !(d.abs() > 0.0 && d.is_finite()) {
            return Err(Error::Numerical(format!(
                "rect_maxvol: the {} × {r} submatrix on the selected rows is rank deficient",
                rows.len()
            )));
        }
    }
    z.data.copy_from_slice(&a.data);
    // W = A R⁻¹, i.e. Rᵀ Wᵀ = Aᵀ.
    solve_lower_triangular_in_place(rf.transpose(), z.transpose_mut(), par());
    let rpt = z.rows_per_task();
    l.par_iter_mut()
        .zip(z.data.par_chunks(r))
        .with_min_len(rpt)
        .for_each(|(li, w)| *li = dot(w, w));
    // Z = W R⁻ᵀ, i.e. R Zᵀ = Wᵀ.
    solve_upper_triangular_in_place(rf, z.transpose_mut(), par());
    Ok(())
}

fn rect_core(a: &Source, square: Selection, k: usize, opts: &MaxvolOptions) -> Result<Selection> {
    let (n, r) = (a.n, a.r);
    let a = RowMajor::from_source(a)?;
    let mut rows = square.rows;
    let mut selected = vec![false; n];
    for &i in &rows {
        selected[i] = true;
    }
    let mut z = RowMajor {
        n,
        r,
        data: vec![0.0; n * r],
    };
    let mut l = vec![0.0; n];
    compute_rect(&a, &rows, &mut z, &mut l)?;
    let rpt = z.rows_per_task();
    // The update of step t, u_t z_pᵀ / (1 + ℓ_p), is applied lazily in the same pass over Z
    // that computes u_{t+1} = Z a_{p'}: one sweep over Z per added row.
    let mut u = vec![0.0; n];
    let mut u_next = vec![0.0; n];
    let mut pending: Option<Vec<f64>> = None; // z_p / (1 + ℓ_p), with u_t in `u`
    let mut since = 0;
    while rows.len() < k {
        // Next row: largest ℓ among the unselected ones (first on ties).
        let mut p = usize::MAX;
        let mut best = -1.0;
        for (i, &li) in l.iter().enumerate() {
            if !selected[i] && li > best {
                best = li;
                p = i;
            }
        }
        if p == usize::MAX {
            return Err(Error::Numerical(
                "rect_maxvol: the row norms of A A[I]⁺ are not finite".into(),
            ));
        }
        selected[p] = true;
        rows.push(p);
        if rows.len() == k {
            break;
        }
        since += 1;
        if opts.recompute_every > 0 && since >= opts.recompute_every {
            compute_rect(&a, &rows, &mut z, &mut l)?;
            pending = None;
            since = 0;
            continue;
        }
        // u_next = Z' a_p = A (A[I]ᵀ A[I])⁻¹ a_p, with Z' = Z − u g̃ᵀ (the pending update).
        let ap = a.row(p);
        let g = pending.as_deref();
        let u_ref = &u;
        z.data
            .par_chunks_mut(r * rpt)
            .zip(u_next.par_chunks_mut(rpt))
            .enumerate()
            .for_each(|(blk, (zb, ub))| {
                let s = blk * rpt;
                for (t, (zi, un)) in zb.chunks_exact_mut(r).zip(ub.iter_mut()).enumerate() {
                    if let Some(g) = g {
                        let f = u_ref[s + t];
                        if f != 0.0 {
                            for (x, y) in zi.iter_mut().zip(g) {
                                *x -= f * y;
                            }
                        }
                    }
                    *un = dot(zi, ap);
                }
            });
        std::mem::swap(&mut u, &mut u_next);
        let denom = 1.0 + u[p].max(0.0);
        pending = Some(z.row(p).iter().map(|x| x / denom).collect());
        l.par_iter_mut()
            .zip(u.par_iter())
            .with_min_len(rpt)
            .for_each(|(li, ui)| *li = (*li - ui * ui / denom).max(0.0));
    }
    // Fresh criterion for the report (only ℓ is needed).
    compute_rect(&a, &rows, &mut z, &mut l)?;
    let max_l = l.iter().fold(0.0f64, |m, &x| m.max(x));
    Ok(Selection {
        iterations: square.iterations + (k - r),
        rows,
        max_coefficient: max_l.sqrt(),
        converged: square.converged,
    })
}

/// The column norms of Φ, after checking that none is (numerically) zero.
fn column_norms(phi: MatRef<f64>) -> Result<Vec<f64>> {
    let (n, m) = phi.shape();
    let norms: Vec<f64> = (0..m).map(|c| col_norm(phi, c)).collect();
    let max_norm = norms.iter().fold(0.0f64, |a, &b| a.max(b));
    for (j, &nj) in norms.iter().enumerate() {
        if !above(nj, RANK_TOL * max_norm) {
            return Err(Error::Numerical(format!(
                "cage vertex {j} influences no mesh vertex: column {j} of the {n} × {m} \
                 coordinates Φ is zero (norm {nj:.3e}, largest column norm {max_norm:.3e}), so no \
                 handle can determine its position"
            )));
        }
    }
    Ok(norms)
}

/// Orthonormal basis Q (n × m) of Φ's column space, after checking that Φ has full column rank.
///
/// Columns are scaled to unit norm first (maxvol is invariant under it), so the rank test on the
/// R diagonal is relative to each column's own size.
fn orthonormal_basis(phi: MatRef<f64>, norms: &[f64]) -> Result<Mat<f64>> {
    let (n, m) = phi.shape();
    let scaled = Mat::from_fn(n, m, |i, c| phi[(i, c)] / norms[c]);
    let qr = scaled.qr();
    let rf = qr.thin_R();
    let rmax = (0..m).fold(0.0f64, |a, j| a.max(rf[(j, j)].abs()));
    for j in 0..m {
        let d = rf[(j, j)].abs();
        if !above(d, RANK_TOL * rmax) {
            return Err(Error::Numerical(dependent_column_message(
                rf,
                norms,
                j,
                d / rmax,
            )));
        }
    }
    Ok(qr.compute_thin_Q())
}

/// Message for a column j of Φ that is (numerically) a combination of columns 0..j.
fn dependent_column_message(rf: MatRef<f64>, norms: &[f64], j: usize, rel: f64) -> String {
    // Scaled column j ≈ Σ_l x_l scaled column l with R[..j, ..j] x = R[..j, j]; in Φ's own
    // scale the coefficient of column l is x_l ‖Φ_j‖ / ‖Φ_l‖.
    let mut x = rf.get(..j, j..j + 1).to_owned();
    solve_upper_triangular_in_place(rf.get(..j, ..j), x.as_mut(), Par::Seq);
    let mut terms: Vec<(usize, f64)> = (0..j)
        .map(|l| (l, x[(l, 0)] * norms[j] / norms[l]))
        .collect();
    terms.sort_by(|p, q| q.1.abs().total_cmp(&p.1.abs()).then(p.0.cmp(&q.0)));
    let biggest = terms.first().map_or(0.0, |t| t.1.abs());
    let significant: Vec<(usize, f64)> = terms
        .into_iter()
        .filter(|t| t.1.abs() > 1e-6 * biggest && t.1.is_finite())
        .collect();
    let shown: Vec<String> = significant
        .iter()
        .take(3)
        .map(|&(l, c)| format!("{c:.4} × column {l}"))
        .collect();
    let combo = if shown.is_empty() {
        String::new()
    } else {
        let more = if significant.len() > shown.len() {
            " + …"
        } else {
            ""
        };
        format!(" (column {j} ≈ {}{more})", shown.join(" + "))
    };
    format!(
        "cage vertex {j}'s influence is (numerically) a combination of other cage vertices' \
         influences{combo}: the coordinates Φ are rank deficient (relative residual {rel:.3e} \
         <= {RANK_TOL:.0e}), so no choice of handles determines the cage"
    )
}

/// Handle selection for CageR: m (square) or k (rectangular) rows of Φ with quasi-maximal volume.
///
/// Square maxvol (k None or Some(m)), then for k > m the greedy additions of [`rect_maxvol`], on
/// Φ with unit columns, started from one LU factorisation: its pivot rows and B = Pᵀ L L₁⁻¹ are
/// those of maxvol on an orthonormal basis Q = Φ R⁻¹ of Φ's column space (see the module
/// notes), at the cost of one LU instead of a QR, Q and a second LU. Only when the LU finds Φ
/// (nearly) rank deficient is the thin QR computed: it names the cage vertex at fault, or, if
/// the rank is full after all, maxvol runs on Q.
///
/// Inputs:
///   phi   n by m cage coordinates (row i: mesh vertex i; column j: cage vertex j), n >= m
///   k     number of handles, m <= k <= n; None means m
///   opts  options
/// Outputs:
///   Selection of k (or m) distinct mesh vertex indices; max_coefficient = max |Φ Φ\[rows\]⁻¹|
///   (square) or the largest row norm of Φ Φ\[rows\]⁺ (rectangular), both invariant under the
///   column scaling
///
/// Errors: Invalid for n < m, k out of range, a non-finite entry; Numerical naming the cage
/// vertex whose column is zero (influences no mesh vertex) or a combination of earlier columns.
pub fn select_handles(
    phi: MatRef<f64>,
    k: Option<usize>,
    opts: &MaxvolOptions,
) -> Result<Selection> {
    let _block = crate::linalg::block();
    check_options(opts)?;
    let (n, m) = phi.shape();
    if m == 0 {
        return Err(Error::Invalid(
            "select_handles: Φ has no columns (no cage vertices)".into(),
        ));
    }
    if n < m {
        return Err(Error::Invalid(format!(
            "select_handles: Φ is {n} × {m}: fewer mesh vertices ({n}) than cage vertices ({m}); \
             each cage vertex needs its own handle vertex"
        )));
    }
    let k = k.unwrap_or(m);
    if k < m {
        return Err(Error::Invalid(format!(
            "select_handles: asked for {k} handles, fewer than the {m} cage vertices \
             (the handles must determine every cage vertex)"
        )));
    }
    if k > n {
        return Err(Error::Invalid(format!(
            "select_handles: asked for {k} handles but the mesh has only {n} vertices"
        )));
    }
    check_finite(phi, "select_handles: Φ")?;
    // Φ with unit columns (maxvol is invariant under it). Its LU pivots are those of Q = Φ R⁻¹
    // (right multiplication by an upper triangular matrix keeps P and L: P Φ R⁻¹ = L (U R⁻¹)),
    // and so is B = Pᵀ L L₁⁻¹: the selection of maxvol on Q without computing Q.
    let norms = column_norms(phi)?;
    let scaled = Source::new(phi, Some(&norms));
    let q;
    let (source, square) = match square_from_lu(&scaled, opts) {
        Some(square) => (scaled, square?.0),
        None => {
            // (Nearly) rank deficient by the LU test: the QR names the column at fault, or
            // finds the rank full after all and runs maxvol on Q.
            q = orthonormal_basis(phi, &norms)?;
            let start = lu_pivot_rows(q.as_ref(), "select_handles")?;
            let source = Source::new(q.as_ref(), None);
            (source, square_core(&source, start, opts)?.0)
        }
    };
    if k == m {
        Ok(square)
    } else {
        rect_core(&source, square, k, opts)
    }
}

/// Log-volume of the submatrix A\[rows\]: log |det A\[rows\]| when square, and
/// log √det(A\[rows\]ᵀ A\[rows\]) (the sum of the logs of its singular values) when taller.
///
/// Inputs:
///   a     n by r matrix
///   rows  at least r indices in 0..n
/// Outputs:
///   the log-volume; -inf for a singular submatrix
///
/// Panics if rows has fewer than r entries or an index out of range.
pub fn volume_log(a: MatRef<f64>, rows: &[usize]) -> f64 {
    let _block = crate::linalg::block();
    let r = a.ncols();
    assert!(
        rows.len() >= r,
        "volume_log: {} rows for {r} columns",
        rows.len()
    );
    if r == 0 {
        return 0.0;
    }
    let sub = Mat::from_fn(rows.len(), r, |p, c| a[(rows[p], c)]);
    let qr = sub.qr();
    let rf = qr.thin_R();
    (0..r).map(|j| rf[(j, j)].abs().ln()).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The textbook swap loop: B = A A\[rows\]⁻¹ recomputed from scratch before every swap,
    /// no held-back updates, no bounds, no partial confirmation.
    fn plain_square(a: &Source, mut rows: Vec<usize>, opts: &MaxvolOptions) -> Selection {
        let mut b = Dense::zeros(a.n, a.r);
        let mut iterations = 0;
        loop {
            let (i, j, val) = compute_b(a, &rows, &mut b).unwrap().at;
            if val <= 1.0 + opts.delta {
                return Selection {
                    rows,
                    iterations,
                    max_coefficient: val,
                    converged: true,
                };
            }
            rows[j] = i;
            iterations += 1;
        }
    }

    /// maxvol on the orthonormal basis Q, formed, by the textbook loop: what `select_handles`
    /// computed before it took the pivots and B from Φ's own LU, and without relying on the
    /// rank-1 updates, their bounds or the partial confirmation.
    fn on_q(phi: MatRef<f64>, k: Option<usize>, opts: &MaxvolOptions) -> Selection {
        let q = orthonormal_basis(phi, &column_norms(phi).unwrap()).unwrap();
        let start = lu_pivot_rows(q.as_ref(), "test").unwrap();
        let dense = Source::new(q.as_ref(), None);
        let square = plain_square(&dense, start, opts);
        match k {
            Some(k) if k > phi.ncols() => rect_core(&dense, square, k, opts).unwrap(),
            _ => square,
        }
    }

    /// Same rows, swap count and convergence, and coefficients within `tol`.
    fn assert_equal(a: &Selection, b: &Selection, tol: f64, what: &str) {
        assert_eq!(a.rows, b.rows, "{what}: rows differ");
        assert_eq!(a.iterations, b.iterations, "{what}");
        assert_eq!(a.converged, b.converged, "{what}");
        let d = (a.max_coefficient - b.max_coefficient).abs();
        assert!(
            d < tol,
            "{what}: max coefficient {} vs {}",
            a.max_coefficient,
            b.max_coefficient
        );
    }

    fn assert_same(phi: MatRef<f64>, k: Option<usize>, what: &str) {
        let opts = MaxvolOptions::default();
        let (a, b) = (select_handles(phi, k, &opts).unwrap(), on_q(phi, k, &opts));
        assert_equal(&a, &b, 1e-9, what);
    }

    /// Φ-like rows (inverse-distance weights, rows summing to 1) of n random points around m
    /// random cage points, two of them 1e-3 apart so that Φ is ill-conditioned.
    fn phi_like(n: usize, m: usize) -> Mat<f64> {
        // A linear congruential generator (Knuth's MMIX constants), top 53 bits.
        let mut s: u64 = 1;
        let mut next = || {
            s = s
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let pts: Vec<[f64; 3]> = (0..n).map(|_| [next(), next(), next()]).collect();
        let mut cage: Vec<[f64; 3]> = (0..m)
            .map(|_| [1.6 * next() - 0.3, 1.6 * next() - 0.3, 1.6 * next() - 0.3])
            .collect();
        cage[m - 1] = [cage[0][0] + 1e-3, cage[0][1], cage[0][2]];
        Mat::from_fn(n, m, |i, j| {
            let d2: f64 = (0..3).map(|t| (pts[i][t] - cage[j][t]).powi(2)).sum();
            let w = |c: &[f64; 3]| {
                let e: f64 = (0..3).map(|t| (pts[i][t] - c[t]).powi(2)).sum();
                1.0 / (e + 1e-2).powi(2)
            };
            let total: f64 = cage.iter().map(w).sum();
            1.0 / (d2 + 1e-2).powi(2) / total
        })
    }

    #[test]
    fn held_back_updates_make_the_swaps_of_the_textbook_loop() {
        // From a poor start (evenly spaced rows), so that the swaps run over many blocks and drift
        // checks; the rows, the swap count and the coefficient must be the textbook loop's.
        for (n, m, delta) in [(3000, 80, 0.01), (3000, 80, 0.0), (5000, 150, 0.05)] {
            let phi = phi_like(n, m);
            let dense = Source::new(phi.as_ref(), None);
            let start: Vec<usize> = (0..m).map(|p| p * (n / m)).collect();
            for every in [0, 1, 50] {
                let opts = MaxvolOptions {
                    delta,
                    recompute_every: every,
                    ..MaxvolOptions::default()
                };
                let want = plain_square(&dense, start.clone(), &opts);
                assert!(
                    want.iterations > 3 * BLOCK,
                    "{n} × {m}: {}",
                    want.iterations
                );
                let got = square_maxvol_from(phi.as_ref(), &start, &opts).unwrap();
                let what = format!("{n} × {m}, δ = {delta}, recompute_every {every}");
                assert_equal(&got, &want, 1e-12, &what);
            }
        }
    }

    #[test]
    fn a_stopped_selection_reports_the_coefficient_of_unscaled_phi() {
        // Columns of very different sizes: B is computed from Φ itself and the column norms,
        // which must give max |Φ Φ[rows]⁻¹| of Φ as it is.
        let phi = phi_like(3000, 80);
        let phi = Mat::from_fn(3000, 80, |i, c| phi[(i, c)] * 10f64.powi(c as i32 % 7 - 3));
        let opts = MaxvolOptions {
            max_iters: 1,
            delta: 0.0,
            ..MaxvolOptions::default()
        };
        let s = select_handles(phi.as_ref(), None, &opts).unwrap();
        assert!(!s.converged && s.iterations == 1, "{s:?}");
        let sub = Mat::from_fn(80, 80, |p, c| phi[(s.rows[p], c)]);
        let b = &phi * sub.partial_piv_lu().inverse();
        let want = b
            .col_iter()
            .flat_map(|c| c.iter().map(|x| x.abs()).collect::<Vec<_>>())
            .fold(0.0f64, f64::max);
        assert!(
            (s.max_coefficient - want).abs() < 1e-9 * want,
            "{} vs {want}",
            s.max_coefficient
        );
    }

    #[test]
    fn the_lu_start_selects_what_maxvol_on_the_orthonormal_basis_selects() {
        for (n, m) in [(400, 20), (3000, 80)] {
            let phi = phi_like(n, m);
            assert_same(phi.as_ref(), None, &format!("{n} × {m}"));
            assert_same(phi.as_ref(), Some(2 * m), &format!("{n} × {m}, rect"));
        }
    }

    #[test]
    fn the_lu_start_selects_the_same_handles_on_the_shared_captures() {
        let data = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data");
        if !data.join("cages").exists() {
            eprintln!("skipping: {} not found", data.display());
            return;
        }
        for (seq, cage) in [
            ("crane", "crane_f0_nestedcage_500"),
            ("crane", "crane_f0_loose_98"),
            ("samba", "samba_f0_nestedcage_1000"),
        ] {
            let mesh =
                crate::io::read_mesh(&data.join(format!("sequences/{seq}/mesh_0000.obj.gz")))
                    .unwrap();
            let path = data.join(format!("cages/{cage}.obj"));
            let (c, _) =
                crate::cage::prepare_cage(crate::io::read_mesh(&path).unwrap(), cage).unwrap();
            let phi = crate::coords::mean_value_coordinates(&c.vertices, &c.faces, &mesh.vertices)
                .unwrap();
            assert_same(phi.as_ref(), None, cage);
            assert_same(phi.as_ref(), Some(c.vertices.len() + 50), cage);
        }
    }
}
