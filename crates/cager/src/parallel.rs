//! Parallel loops with deterministic results.

/// Runs `f` on every index of `range` in parallel and returns the results in order, or the error
/// of the *lowest* failing index: a parallel `collect::<Result<_>>()` returns whichever error a
/// thread met first, so the same bad input could name different frames from run to run.
pub fn par_map_in_order<T, E, F>(
    range: std::ops::Range<usize>,
    f: F,
) -> std::result::Result<Vec<T>, E>
where
    T: Send,
    E: Send,
    F: Fn(usize) -> std::result::Result<T, E> + Sync + Send,
{
    use rayon::prelude::*;
    let all: Vec<std::result::Result<T, E>> = range.into_par_iter().map(f).collect();
    all.into_iter().collect()
}

/// The number of parts faer's dense kernels (products, QR, SVD) split their work into, fixed so
/// that their floating-point results do not depend on the number of threads: faer's default
/// splits by rayon's current thread count, which made `.cgz` bytes differ between 1 and 3
/// threads. The parts still run on every thread of the pool.
pub const LINEAR_ALGEBRA_PARTS: usize = 16;

/// Sets faer's global parallelism to [`LINEAR_ALGEBRA_PARTS`] (once per process). Every entry
/// point whose output must be reproducible (fitting, compressing, decoding) calls it.
pub fn fix_linear_algebra_parallelism() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| faer::set_global_parallelism(faer::Par::rayon(LINEAR_ALGEBRA_PARTS)));
}

#[cfg(test)]
mod tests {
    use super::par_map_in_order;

    #[test]
    fn par_map_in_order_reports_the_first_failing_index() {
        for _ in 0..20 {
            let r: std::result::Result<Vec<usize>, usize> =
                par_map_in_order(0..1000, |k| if k % 97 == 13 { Err(k) } else { Ok(2 * k) });
            assert_eq!(r, Err(13));
        }
        let ok: std::result::Result<Vec<usize>, ()> = par_map_in_order(0..50, |k| Ok(k + 1));
        assert_eq!(ok.unwrap(), (1..51).collect::<Vec<_>>());
    }
}
