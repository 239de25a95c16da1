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
