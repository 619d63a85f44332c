//! Independent work items spread over threads in contiguous runs. Each item's result is
//! computed alone and written to its own slot; the caller then sums the slots in item order, as
//! a serial loop would. So the answers are the same bit for bit whatever the number of threads
//! (`parallel_tests`), and two models in two threads stay independent: nothing is shared but the
//! read-only inputs.

use std::num::NonZeroUsize;
use std::sync::{Mutex, PoisonError};

/// The threads that `requested` asks for: 0 means as many as this process may run at once.
pub fn resolve(requested: usize) -> usize {
    if requested > 0 {
        requested
    } else {
        std::thread::available_parallelism().map_or(1, NonZeroUsize::get)
    }
}

/// Calls `f(i, &mut slots[i])` for every slot, over at most `threads` scoped threads when there
/// are at least `min_per_thread` slots for each (fewer: on this thread alone, since a thread
/// costs tens of microseconds to start). The slots go in contiguous runs, a few per thread,
/// which the threads take from a shared list as they finish the last (an uneven run or a
/// busy core does not hold up the others). A thread the system refuses to start is done
/// without: its share falls to the others, this thread included.
pub fn for_each_slot<R: Send>(threads: usize, min_per_thread: usize, slots: &mut [R], f: impl Fn(usize, &mut R) + Sync) {
    let n = slots.len();
    let threads = threads.min(n / min_per_thread.max(1)).max(1);
    if threads == 1 {
        for (i, slot) in slots.iter_mut().enumerate() {
            f(i, slot);
        }
        return;
    }
    let chunk = n.div_ceil(RUNS_PER_THREAD * threads);
    let runs = Mutex::new(slots.chunks_mut(chunk).enumerate().collect::<Vec<_>>());
    let work = || loop {
        // A poisoned list still holds runs that are whole: a panic in `f` is re-raised by the scope.
        let next = runs.lock().unwrap_or_else(PoisonError::into_inner).pop();
        let Some((c, run)) = next else { break };
        for (k, slot) in run.iter_mut().enumerate() {
            f(c * chunk + k, slot);
        }
    };
    std::thread::scope(|scope| {
        for _ in 1..threads {
            if std::thread::Builder::new().spawn_scoped(scope, &work).is_err() {
                break;
            }
        }
        work();
    });
}

/// Runs each thread takes on average from the shared list: enough for an uneven share to even
/// out, few enough that taking one (a lock) is nothing beside its work.
const RUNS_PER_THREAD: usize = 4;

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
