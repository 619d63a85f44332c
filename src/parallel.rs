//! Independent work items spread over threads in fixed contiguous chunks. Each item's result is
//! computed alone and written to its own slot; the caller then sums the slots in item order, as
//! a serial loop would. So the answers are the same bit for bit whatever the number of threads
//! (`parallel_tests`), and two models in two threads stay independent: nothing is shared but the
//! read-only inputs.

use std::num::NonZeroUsize;

/// The threads that `requested` asks for: 0 means as many as this process may run at once.
pub fn resolve(requested: usize) -> usize {
    if requested > 0 {
        requested
    } else {
        std::thread::available_parallelism().map_or(1, NonZeroUsize::get)
    }
}

/// Calls `f(i, &mut slots[i])` for every slot, over at most `threads` scoped threads, each with
/// a contiguous run of at least `min_per_thread` slots (fewer slots than two runs: on this
/// thread alone, since a thread costs tens of microseconds to start).
pub fn for_each_slot<R: Send>(threads: usize, min_per_thread: usize, slots: &mut [R], f: impl Fn(usize, &mut R) + Sync) {
    let n = slots.len();
    let threads = threads.min(n / min_per_thread.max(1)).max(1);
    if threads == 1 {
        for (i, slot) in slots.iter_mut().enumerate() {
            f(i, slot);
        }
        return;
    }
    let chunk = n.div_ceil(threads);
    let f = &f;
    std::thread::scope(|scope| {
        let mut chunks = slots.chunks_mut(chunk).enumerate();
        // This thread takes the first run itself.
        let first = chunks.next();
        for (c, run) in chunks {
            scope.spawn(move || {
                for (k, slot) in run.iter_mut().enumerate() {
                    f(c * chunk + k, slot);
                }
            });
        }
        if let Some((_, run)) = first {
            for (k, slot) in run.iter_mut().enumerate() {
                f(k, slot);
            }
        }
    });
}

#[cfg(test)]
mod parallel_tests {
    use super::*;

    #[test]
    fn every_slot_is_visited_once_with_its_own_index_for_any_thread_count() {
        for threads in [1, 2, 3, 7] {
            for n in [0, 1, 5, 64, 1001] {
                let mut slots = vec![(usize::MAX, 0u32); n];
                for_each_slot(threads, 4, &mut slots, |i, s| {
                    s.0 = i;
                    s.1 += 1;
                });
                assert!(slots.iter().enumerate().all(|(i, s)| s.0 == i && s.1 == 1), "threads {threads}, n {n}");
            }
        }
    }

    #[test]
    fn zero_threads_means_the_machines_parallelism() {
        assert!(resolve(0) >= 1);
        assert_eq!(resolve(3), 3);
    }
}
