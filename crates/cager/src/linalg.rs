//! The crate's dense (and sparse Cholesky) linear algebra in one place: thin SVD, singular
//! values, products, Φ·C, sparse solves, each restoring the AVX upper vector state once.
//!
//! Why the reset: faer's kernels leave the upper halves of the AVX registers dirty, and scalar
//! SSE code run afterwards (atan2, parsing, metrics) then pays a transition penalty (`simd`).
//!
//! Every function here, and every block run by [`dense`], ends with that reset; nested blocks
//! reset once, when the outermost one on the thread ends. Inside a [`dense`] block (the
//! precompute of [`crate::fit::CageFit`], maxvol) faer's operators are used directly.

use crate::{Error, Point, Result};
use faer::linalg::solvers::Svd;
use faer::sparse::linalg::solvers::{Llt, SymbolicLlt};
use faer::sparse::SparseColMatRef;
use faer::{Mat, MatMut, MatRef, Side};
use std::cell::Cell;
use std::sync::Arc;

thread_local! {
    /// How many [`dense`] blocks are open on this thread.
    static DEPTH: Cell<usize> = const { Cell::new(0) };
}

/// An open block of linear algebra (see [`block`]); closing it restores the vector state when
/// it is the outermost on this thread, also when it unwinds.
pub(crate) struct Block;

impl Drop for Block {
    fn drop(&mut self) {
        let depth = DEPTH.with(|d| {
            let v = d.get() - 1;
            d.set(v);
            v
        });
        if depth == 0 {
            crate::simd::clear_upper_vector_state();
        }
    }
}

/// Opens a block of linear algebra that lasts as long as the returned guard (for functions with
/// early returns: `let _block = linalg::block();`).
pub(crate) fn block() -> Block {
    DEPTH.with(|d| d.set(d.get() + 1));
    Block
}

/// Runs `f`, a block of linear algebra, and restores the vector state when the outermost block
/// on this thread ends.
pub(crate) fn dense<T>(f: impl FnOnce() -> T) -> T {
    let _block = block();
    f()
}

/// Thin SVD of `a` (#rows by #cols); `what` names the matrix in the error if it does not
/// converge.
pub(crate) fn thin_svd(a: MatRef<'_, f64>, what: &str) -> Result<Svd<f64>> {
    dense(|| {
        a.thin_svd()
            .map_err(|e| Error::Numerical(format!("SVD of {what} failed: {e:?}")))
    })
}

/// Rows per tile of [`tall_right_svd`]: with m columns a tile of max(4m, 2048) rows keeps the
/// stacked QR near 2.5 n m² flops while holding only (tile + m) × m entries.
fn tile_rows(m: usize) -> usize {
    (4 * m).max(2048)
}

/// Σ and V of the thin SVD A = U Σ Vᵀ of a tall `a` (#rows by m, #rows >= m) without forming U:
/// R of a QR of A by row tiles (R of the stacked [R; next tile], TSQR), then the SVD of R, so
/// that Σ and V carry the QR's backward error, not that of AᵀA. Needs m × m plus one tile.
///
/// Returns (σ, m, largest first; V, m by m).
pub(crate) fn tall_right_svd(a: MatRef<'_, f64>, what: &str) -> Result<(Vec<f64>, Mat<f64>)> {
    dense(|| {
        let (n, m) = a.shape();
        let tile = tile_rows(m);
        let mut r = Mat::<f64>::zeros(0, m);
        let mut start = 0;
        while start < n {
            let end = (start + tile).min(n);
            let k = r.nrows();
            let mut block = Mat::<f64>::zeros(k + end - start, m);
            block.as_mut().subrows_mut(0, k).copy_from(&r);
            block
                .as_mut()
                .subrows_mut(k, end - start)
                .copy_from(a.subrows(start, end - start));
            let qr = block.qr();
            r = qr.thin_R().to_owned();
            start = end;
        }
        right_svd(r.as_ref(), what)
    })
}

/// Σ (largest first) and V of the SVD of a square `r`.
fn right_svd(r: MatRef<'_, f64>, what: &str) -> Result<(Vec<f64>, Mat<f64>)> {
    let svd = r
        .thin_svd()
        .map_err(|e| Error::Numerical(format!("SVD of {what} failed: {e:?}")))?;
    let sigma = (0..svd.S().dim()).map(|i| svd.S()[i]).collect();
    Ok((sigma, svd.V().to_owned()))
}

/// BᵀB (#cols by #cols) of a tall `b` (#rows by #cols): one product of the lower triangle
/// (half the flops of the full one), mirrored.
pub(crate) fn gram(b: MatRef<'_, f64>) -> Mat<f64> {
    dense(|| {
        let r = b.ncols();
        let mut g = Mat::<f64>::zeros(r, r);
        faer::linalg::matmul::triangular::matmul(
            g.as_mut(),
            faer::linalg::matmul::triangular::BlockStructure::TriangularLower,
            faer::Accum::Replace,
            b.transpose(),
            faer::linalg::matmul::triangular::BlockStructure::Rectangular,
            b,
            faer::linalg::matmul::triangular::BlockStructure::Rectangular,
            1.0,
            faer::get_global_parallelism(),
        );
        for j in 0..r {
            for i in 0..j {
                g[(i, j)] = g[(j, i)];
            }
        }
        g
    })
}

/// Σ and V of the thin SVD A = U Σ Vᵀ of a tall A = B A_H given only `gram` = BᵀB (m by m)
/// and `top` = A_H (m by m): with L Lᵀ = BᵀB, AᵀA = RᵀR for the m × m R = Lᵀ A_H, whose SVD
/// has A's Σ and V. When B is well conditioned (maxvol's B: its rows include the identity and
/// |B| ≤ 1 + δ) this is as accurate as a QR of A, at the cost of one n m² product for BᵀB.
///
/// Returns (σ, m, largest first; V, m by m).
pub(crate) fn right_svd_through(
    gram: MatRef<'_, f64>,
    top: MatRef<'_, f64>,
    what: &str,
) -> Result<(Vec<f64>, Mat<f64>)> {
    dense(|| {
        let llt = gram.llt(faer::Side::Lower).map_err(|e| {
            Error::Numerical(format!(
                "Cholesky factorisation of the Gram matrix of {what} failed: {e:?}"
            ))
        })?;
        let r = llt.L().transpose() * top;
        right_svd(r.as_ref(), what)
    })
}

/// Singular values of `a`, largest first.
pub fn singular_values(a: MatRef<'_, f64>) -> Result<Vec<f64>> {
    dense(|| {
        a.singular_values()
            .map_err(|e| Error::Numerical(format!("singular values did not converge: {e:?}")))
    })
}

/// Rows `rows` of `a`, in that order (#rows by a's #cols).
pub fn gather_rows(a: MatRef<'_, f64>, rows: &[usize]) -> Mat<f64> {
    Mat::from_fn(rows.len(), a.ncols(), |i, j| a[(rows[i], j)])
}

/// The product A B (A #r by #k, B #k by #c).
pub(crate) fn product(a: &Mat<f64>, b: &Mat<f64>) -> Mat<f64> {
    dense(|| a * b)
}

/// G (Φᵀ M): the compact factor's data term (G m by m, Φ n by m, M n by #c); Φᵀ M first, the
/// one pass over Φ, so the cost is that of K M with K = G Φᵀ.
pub(crate) fn gram_apply(g: &Mat<f64>, phi: &HeldPhi, m: &Mat<f64>) -> Mat<f64> {
    let pm = phi.transpose_times(m);
    dense(|| g * pm)
}

/// Cage → mesh: the positions Φ C.
///
/// * `phi`   n by m coordinates
/// * `cage`  m by 3 cage positions
///
/// Returns n by 3 mesh positions.
pub fn apply_cage(phi: MatRef<'_, f64>, cage: &[Point]) -> Vec<Point> {
    let c = Mat::<f64>::from_fn(cage.len(), 3, |i, j| cage[i][j]);
    let x = dense(|| phi * &c);
    (0..phi.nrows())
        .map(|i| [x[(i, 0)], x[(i, 1)], x[(i, 2)]])
        .collect()
}

/// Meshes Φ C_k of several cages in one product.
///
/// * `phi`    n by m coordinates
/// * `cages`  B cages, m by 3 each
///
/// Returns B meshes, n by 3 each.
pub fn reconstruct_block(phi: &Mat<f64>, cages: &[Vec<Point>]) -> Vec<Vec<Point>> {
    reconstruct_through(phi.as_ref(), cages)
}

/// [`reconstruct_block`] on a view.
fn reconstruct_through(phi: MatRef<'_, f64>, cages: &[Vec<Point>]) -> Vec<Vec<Point>> {
    if cages.len() == 1 {
        return vec![apply_cage(phi, &cages[0])];
    }
    let m = phi.ncols();
    let c = Mat::<f64>::from_fn(m, 3 * cages.len(), |i, j| cages[j / 3][i][j % 3]);
    let x = dense(|| phi * &c);
    (0..cages.len())
        .map(|f| {
            (0..phi.nrows())
                .map(|i| [x[(i, 3 * f)], x[(i, 3 * f + 1)], x[(i, 3 * f + 2)]])
                .collect()
        })
        .collect()
}

/// An n by m column-major matrix in one plain buffer (column stride n): what square maxvol can
/// turn into its B in place (a faer `Mat` pads its columns and cannot hand its buffer over).
pub struct ColMajor {
    data: Vec<f64>,
    nrows: usize,
    ncols: usize,
}

impl std::fmt::Debug for ColMajor {
    /// The shape only (the entries can be gigabytes).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "ColMajor({} by {})", self.nrows, self.ncols)
    }
}

impl ColMajor {
    /// `data` holds column j at `data[j * nrows..(j + 1) * nrows]`; errors unless its length is
    /// nrows · ncols.
    pub fn from_vec(data: Vec<f64>, nrows: usize, ncols: usize) -> Result<Self> {
        if nrows.checked_mul(ncols) != Some(data.len()) {
            return Err(Error::Invalid(format!(
                "a {nrows} by {ncols} matrix needs {} entries, the buffer has {}",
                nrows.saturating_mul(ncols),
                data.len()
            )));
        }
        Ok(ColMajor { data, nrows, ncols })
    }

    pub fn nrows(&self) -> usize {
        self.nrows
    }

    pub fn ncols(&self) -> usize {
        self.ncols
    }

    pub fn as_ref(&self) -> MatRef<'_, f64> {
        MatRef::from_column_major_slice(&self.data, self.nrows, self.ncols)
    }

    pub fn as_mut(&mut self) -> MatMut<'_, f64> {
        MatMut::from_column_major_slice_mut(&mut self.data, self.nrows, self.ncols)
    }

    pub(crate) fn into_vec(self) -> Vec<f64> {
        self.data
    }
}

/// Φ (n by m) as a fit holds it: the matrix itself, or factored as Φ = B Φ\[H\] by square maxvol
/// (B n by m with max |B| ≤ 1 + δ and unit rows at H, Φ\[H\] m by m), which needs no n by m
/// buffer besides B. Products through the factors agree with Φ's to rounding (B is well
/// conditioned and Φ\[H\] is the best-conditioned m rows).
#[derive(Clone)]
pub enum HeldPhi {
    Dense(Arc<Mat<f64>>),
    Factored(Arc<FactoredPhi>),
}

/// Φ = B Φ\[H\]: see [`HeldPhi::Factored`].
pub struct FactoredPhi {
    /// B, n by m.
    pub b: ColMajor,
    /// Φ\[H\], m by m: the rows of Φ at maxvol's handles H, in B's column order.
    pub top: Mat<f64>,
}

impl HeldPhi {
    /// n, the mesh vertices.
    pub fn nrows(&self) -> usize {
        match self {
            HeldPhi::Dense(phi) => phi.nrows(),
            HeldPhi::Factored(f) => f.b.nrows(),
        }
    }

    /// m, the cage vertices.
    pub fn ncols(&self) -> usize {
        match self {
            HeldPhi::Dense(phi) => phi.ncols(),
            HeldPhi::Factored(f) => f.top.ncols(),
        }
    }

    /// The matrix itself, when it is held whole.
    pub fn dense(&self) -> Option<&Mat<f64>> {
        match self {
            HeldPhi::Dense(phi) => Some(phi),
            HeldPhi::Factored(_) => None,
        }
    }

    /// Meshes Φ C_k of several cages (B cages, m by 3 each; returns B meshes, n by 3 each):
    /// [`reconstruct_block`], or B (Φ\[H\] C_k) through the factors.
    pub fn reconstruct_block(&self, cages: &[Vec<Point>]) -> Vec<Vec<Point>> {
        match self {
            HeldPhi::Dense(phi) => reconstruct_block(phi, cages),
            HeldPhi::Factored(f) => {
                let moved: Vec<Vec<Point>> = cages
                    .iter()
                    .map(|c| apply_cage(f.top.as_ref(), c))
                    .collect();
                reconstruct_through(f.b.as_ref(), &moved)
            }
        }
    }

    /// Φᵀ M (m by #c) for M n by #c: one pass over Φ, or Φ\[H\]ᵀ (Bᵀ M).
    pub(crate) fn transpose_times(&self, m: &Mat<f64>) -> Mat<f64> {
        dense(|| match self {
            HeldPhi::Dense(phi) => phi.transpose() * m,
            HeldPhi::Factored(f) => f.top.transpose() * (f.b.as_ref().transpose() * m),
        })
    }
}

/// A held Φ (n by m) that turns cages into meshes, Φ C_k: the CPU's f64 product
/// ([`reconstruct_block`] on a `Mat<f64>`), or a backend's own copy (e.g. f32 on a GPU).
pub trait CageProduct: Send + Sync {
    /// Where the products run, for messages (e.g. the GPU adapter's name).
    fn name(&self) -> String;

    /// Number of mesh vertices n (Φ's rows).
    fn vertex_count(&self) -> usize;

    /// Meshes Φ C_k of several cages.
    ///
    /// * `cages`  B cages, m by 3 each
    ///
    /// Returns B meshes, n by 3 each; errors when a cage has other than m vertices or the
    /// backend fails.
    fn reconstruct(&self, cages: &[Vec<Point>]) -> Result<Vec<Vec<Point>>>;
}

impl CageProduct for Mat<f64> {
    fn name(&self) -> String {
        "CPU".into()
    }

    fn vertex_count(&self) -> usize {
        self.nrows()
    }

    fn reconstruct(&self, cages: &[Vec<Point>]) -> Result<Vec<Vec<Point>>> {
        let m = self.ncols();
        if let Some((k, c)) = cages.iter().enumerate().find(|(_, c)| c.len() != m) {
            return Err(Error::Invalid(format!(
                "cage {k} has {} vertices, Φ has {m} columns",
                c.len()
            )));
        }
        Ok(reconstruct_block(self, cages))
    }
}

/// Sparse Cholesky factor of the symmetric positive definite `a` (its lower triangle is read);
/// `what` names the matrix in the error.
pub(crate) fn sparse_cholesky(
    a: SparseColMatRef<'_, usize, f64>,
    what: &str,
) -> Result<Llt<usize, f64>> {
    dense(|| {
        a.sp_cholesky(Side::Lower)
            .map_err(|e| Error::Numerical(format!("cannot factor {what}: {e:?}")))
    })
}

/// Solves L Lᵀ X = B in place (`rhs` B #n by #k, overwritten by X).
pub(crate) fn cholesky_solve_in_place(llt: &Llt<usize, f64>, rhs: MatMut<'_, f64>) {
    use faer::linalg::solvers::Solve;
    dense(|| llt.solve_in_place(rhs))
}

/// Factors `a` (lower triangle read) with its symbolic analysis and solves A x = b (#n); `what`
/// names the matrix in the error.
pub(crate) fn sparse_solve(
    symbolic: SymbolicLlt<usize>,
    a: SparseColMatRef<'_, usize, f64>,
    b: &[f64],
    what: &str,
) -> Result<Vec<f64>> {
    dense(|| {
        use faer::linalg::solvers::Solve;
        let llt = Llt::try_new_with_symbolic(symbolic, a, Side::Lower)
            .map_err(|e| Error::Numerical(format!("cannot factor {what}: {e:?}")))?;
        let mut x = Mat::<f64>::from_fn(b.len(), 1, |i, _| b[i]);
        llt.solve_in_place(x.as_mut());
        Ok((0..b.len()).map(|i| x[(i, 0)]).collect())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn depth() -> usize {
        DEPTH.with(Cell::get)
    }

    #[test]
    fn blocks_nest_and_close_also_on_unwind() {
        assert_eq!(depth(), 0);
        let inner = dense(|| {
            let d = dense(depth);
            (depth(), d)
        });
        assert_eq!(inner, (1, 2));
        assert_eq!(depth(), 0);
        let caught = std::panic::catch_unwind(|| dense(|| panic!("inside a block")));
        assert!(caught.is_err());
        assert_eq!(depth(), 0, "an unwinding block still closes");
    }

    #[test]
    fn phi_c_of_a_block_is_phi_c_of_each_cage() {
        let (n, m) = (7, 4);
        let phi = Mat::<f64>::from_fn(n, m, |i, j| ((i * m + j) as f64 * 0.37).sin());
        let cages: Vec<Vec<Point>> = (0..3)
            .map(|f| {
                (0..m)
                    .map(|i| [i as f64 + f as f64, (i * f) as f64 * 0.5, 1.0 - i as f64])
                    .collect()
            })
            .collect();
        let block = reconstruct_block(&phi, &cages);
        assert_eq!(block.len(), 3);
        for (mesh, cage) in block.iter().zip(&cages) {
            let one = apply_cage(phi.as_ref(), cage);
            assert_eq!(mesh.len(), n);
            for (i, (a, b)) in mesh.iter().zip(&one).enumerate() {
                // By hand: row i of Φ times the cage.
                let want: Point =
                    std::array::from_fn(|c| (0..m).map(|j| phi[(i, j)] * cage[j][c]).sum());
                for c in 0..3 {
                    assert!((a[c] - b[c]).abs() < 1e-12 && (a[c] - want[c]).abs() < 1e-12);
                }
            }
        }
    }
}
