//! The room in a best-first queue, bounded in bytes.
//!
//! `BinaryHeap::push` doubles the heap's storage when it is full: a queue allowed 4 million
//! boxes could ask for 8 million at once (and hold both blocks while it copies), and an
//! allocation that fails aborts the process. [`make_room`] grows the storage in steps of half
//! its size, never past the bound, and reports a failed allocation, so that a search stops
//! there (incomplete) with what it has instead.

use std::collections::BinaryHeap;

/// The most bytes a search's queue may take ([`max_len`] items of its kind).
pub const QUEUE_BYTES: usize = 256 << 20;

/// How many items of type `T` fit in [`QUEUE_BYTES`].
pub const fn max_len<T>() -> usize {
    QUEUE_BYTES / std::mem::size_of::<T>()
}

/// Makes room in `heap` for `more` pushes: `false` when that would pass `max` items (the
/// search's [`max_len`]) or the memory cannot be had (the caller stops, with the queue as it
/// is).
pub fn make_room<T: Ord>(heap: &mut BinaryHeap<T>, more: usize, max: usize) -> bool {
    let need = heap.len() + more;
    if need > max {
        return false;
    }
    if need <= heap.capacity() {
        return true;
    }
    let target = (heap.capacity() + heap.capacity() / 2)
        .max(need)
        .max(1024)
        .min(max);
    heap.try_reserve_exact(target - heap.len()).is_ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_storage_grows_by_halves_and_stops_at_the_bound() {
        assert_eq!(max_len::<[u64; 4]>(), 8 << 20);
        let mut heap: BinaryHeap<u64> = BinaryHeap::new();
        let max = 100_000;
        let mut capacities = Vec::new();
        while make_room(&mut heap, 64, max) {
            for i in 0..64 {
                heap.push(i);
            }
            if capacities.last() != Some(&heap.capacity()) {
                capacities.push(heap.capacity());
            }
        }
        assert_eq!(heap.len(), max / 64 * 64);
        assert!(heap.capacity() <= max, "{}", heap.capacity());
        for w in capacities.windows(2) {
            assert!(w[1] <= w[0] + w[0] / 2 + 64, "{capacities:?}");
        }
    }
}
