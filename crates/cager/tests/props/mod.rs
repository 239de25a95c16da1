//! Properties of cage coordinates measured by the coordinate tests (kept apart from `common`,
//! which the CLI tests share and which does not depend on faer).

use crate::common::{diagonal, vnorm, vsub};
use cager::Point;

/// (max |Σ_j Φ_ij − 1|, min Φ_ij, max |Φ_i · CV − x_i| / diag(CV)) over the rows of Φ
/// (#P by #CV) of the points `pts` w.r.t. cage vertices `cv`.
pub fn phi_properties(phi: &faer::Mat<f64>, cv: &[Point], pts: &[Point]) -> (f64, f64, f64) {
    let diag = diagonal(cv);
    let (mut pou, mut min, mut lp) = (0.0f64, f64::INFINITY, 0.0f64);
    for (i, x) in pts.iter().enumerate() {
        let mut s = 0.0;
        let mut y = [0.0; 3];
        for (j, p) in cv.iter().enumerate() {
            let w = phi[(i, j)];
            s += w;
            min = min.min(w);
            for k in 0..3 {
                y[k] += w * p[k];
            }
        }
        pou = pou.max((s - 1.0).abs());
        lp = lp.max(vnorm(vsub(y, *x)) / diag);
    }
    (pou, min, lp)
}
