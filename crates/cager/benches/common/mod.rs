//! Helpers shared by the benches.

use std::time::Instant;

/// The fastest of `runs` runs: its time and its result (so stage times match the total).
pub fn best_of<T>(runs: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut best: Option<(f64, T)> = None;
    for _ in 0..runs {
        let t = Instant::now();
        let r = f();
        let dt = t.elapsed().as_secs_f64();
        if best.as_ref().is_none_or(|(b, _)| dt < *b) {
            best = Some((dt, r));
        }
    }
    best.expect("at least one run")
}
