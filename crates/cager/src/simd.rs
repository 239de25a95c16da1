//! Keeping scalar code fast after faer's vector kernels.
//!
//! faer's kernels leave the upper halves of the AVX registers dirty; on the Xeons measured
//! here, plain SSE code that runs afterwards (libm's atan2, float parsing, our metrics) then
//! pays the AVX–SSE transition penalty: the winding-number test of the rest mesh took 0.5 s
//! instead of 0.06 s after one SVD. `vzeroupper` on every thread after the dense linear algebra
//! removes it.

/// Clears the upper vector-register state on this thread and, when called outside rayon's
/// pool, on every rayon worker.
///
/// Inside a rayon task only this thread is cleared: a broadcast from a worker waits for every
/// other worker, which steal more tasks meanwhile and broadcast again from within them, so the
/// stack grew with the frame count (a 3000-frame reconstruction overflowed it). Each task that
/// runs vector kernels calls this itself, which covers the workers it ran on.
pub fn clear_upper_vector_state() {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx") {
            // SAFETY: the CPU supports AVX (checked above), which is all vzeroupper needs.
            let clear = || unsafe { std::arch::x86_64::_mm256_zeroupper() };
            clear();
            if rayon::current_thread_index().is_none() {
                rayon::broadcast(|_| clear());
            }
        }
    }
}
