//! Whether the loops run on the rayon pool (`rayon` feature, on by default).
//!
//! On a pool of more than one thread the per-particle and per-pair loops run in parallel; on
//! one thread (`RAYON_NUM_THREADS=1`, a one-thread `ThreadPool::install`), or without the
//! feature, they run inline, without the cost of handing work to the pool. Both paths compute
//! every quantity the same way and sum in the same order, so results do not depend on the
//! thread count.

/// True when the current rayon pool has more than one thread.
#[inline]
pub(crate) fn parallel() -> bool {
    rayon::current_num_threads() > 1
}
