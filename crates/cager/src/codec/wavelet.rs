//! Reversible integer CDF 5/3 lifting wavelet (the JPEG 2000 lossless transform) along time.
//!
//! Smooth trajectories concentrate in the few coarse coefficients; the detail coefficients of a
//! quantised cage trajectory are mostly 0 and ±1, which the entropy coder then packs tightly.
//! Integer lifting is exactly invertible, so the temporal transform adds no error of its own.

/// Number of decomposition levels used for a signal of `len` samples: halve until at most 2
/// samples are left, at most 10 times.
pub fn levels_for(len: usize) -> u32 {
    let mut levels = 0;
    let mut n = len;
    while n > 2 && levels < 10 {
        n = n.div_ceil(2);
        levels += 1;
    }
    levels
}

/// One forward lifting step on `x` (length N ≥ 2), in place into the Mallat layout:
/// `x[..ceil(N/2)]` the low band, `x[ceil(N/2)..]` the high band. `tmp` is scratch space.
fn forward_step(x: &mut [i64], tmp: &mut Vec<i64>) {
    let n = x.len();
    let ns = n.div_ceil(2);
    let nd = n / 2;
    // Symmetric extension: x[N] = x[N − 2].
    let even = |x: &[i64], i: usize| if 2 * i < n { x[2 * i] } else { x[2 * i - 2] };
    tmp.clear();
    tmp.resize(n, 0);
    for i in 0..nd {
        tmp[ns + i] = x[2 * i + 1] - (even(x, i) + even(x, i + 1)).div_euclid(2);
    }
    for i in 0..ns {
        let dl = tmp[ns + i.saturating_sub(1).min(nd - 1)];
        let dr = tmp[ns + i.min(nd - 1)];
        tmp[i] = x[2 * i] + (dl + dr + 2).div_euclid(4);
    }
    x.copy_from_slice(tmp);
}

/// Inverse of [`forward_step`].
fn inverse_step(x: &mut [i64], tmp: &mut Vec<i64>) {
    let n = x.len();
    let ns = n.div_ceil(2);
    let nd = n / 2;
    tmp.clear();
    tmp.resize(n, 0);
    for i in 0..ns {
        let dl = x[ns + i.saturating_sub(1).min(nd - 1)];
        let dr = x[ns + i.min(nd - 1)];
        tmp[2 * i] = x[i] - (dl + dr + 2).div_euclid(4);
    }
    for i in 0..nd {
        let a = tmp[2 * i];
        let b = if 2 * i + 2 < n {
            tmp[2 * i + 2]
        } else {
            tmp[2 * i]
        };
        tmp[2 * i + 1] = x[ns + i] + (a + b).div_euclid(2);
    }
    x.copy_from_slice(tmp);
}

/// Forward transform of `x` (length N) with `levels` levels, in place.
///
/// Output layout: `[s_L, d_L, d_{L−1}, …, d_1]` where `d_l` is the detail band of level `l`
/// (coarsest first). Levels beyond what N allows are ignored (a band of length < 2 stops).
pub fn forward(x: &mut [i64], levels: u32) {
    let mut tmp = Vec::with_capacity(x.len());
    let mut len = x.len();
    for _ in 0..levels {
        if len < 2 {
            break;
        }
        forward_step(&mut x[..len], &mut tmp);
        len = len.div_ceil(2);
    }
}

/// Inverse of [`forward`] with the same `levels`: restores `x` exactly.
pub fn inverse(x: &mut [i64], levels: u32) {
    let mut lens = Vec::new();
    let mut len = x.len();
    for _ in 0..levels {
        if len < 2 {
            break;
        }
        lens.push(len);
        len = len.div_ceil(2);
    }
    let mut tmp = Vec::with_capacity(x.len());
    for &l in lens.iter().rev() {
        inverse_step(&mut x[..l], &mut tmp);
    }
}
