//! The C allocator's settings for a long run (new, no Fortran
//! counterpart).
//!
//! glibc's malloc serves a block from 128 KiB up in a mapping of its own
//! and gives it back to the system when it is freed, but after the first
//! such free it raises that size to the freed block's (up to 32 MiB), so
//! later blocks of the solver's sizes (a sweep's per-worker sums, the
//! Verlet list, the place-ordered values) come from the worker threads'
//! heaps, whose freed memory stays resident and is not shared between
//! threads. A fast-mode run's resident size then crept up step after step:
//! golden case 1 at 268,302 particles, 2 threads, 126 steps, peaked at 448
//! bytes a particle; with the size held at 1 MiB, 387 (at 128 KiB, 385,
//! but every sweep's per-worker sums of a 75k run then came in fresh
//! mappings, page by page, and the run was slower).

/// Holds the mapping size at 1 MiB, which stops glibc's adjustment, so
/// freed blocks from 1 MiB up go back to the system. Elsewhere (no glibc)
/// nothing is changed. The allocator's choices move no value.
pub fn return_large_frees() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        extern "C" {
            fn mallopt(param: i32, value: i32) -> i32;
        }
        /// glibc's M_MMAP_THRESHOLD (malloc.h).
        const M_MMAP_THRESHOLD: i32 = -3;
        // SAFETY: mallopt only sets an allocator parameter; it is called
        // before the solver starts its threads.
        unsafe {
            mallopt(M_MMAP_THRESHOLD, 1 << 20);
        }
    }
}

/// Runs `f` (the allocation of the particle arrays) with glibc's top pad
/// at 0, then puts the pad back at glibc's default, 128 KiB.
///
/// glibc grows its heap by each request plus the pad, and calloc clears
/// the part of a new block that lay in the old top, the pad it mapped at
/// the last growth, written or not: each of a run of zeroed arrays got
/// some 140 KiB of pages made resident that the run may never touch. The
/// seed's flume at dx = 0.01 (74,788 particles) in fast mode, one thread,
/// peaked at 45.6 MB, 38.3 MB with the pad at 0 (`MALLOC_TOP_PAD_=0`); at
/// two threads it peaked at 38.5 MB either way. With the pad at 0 the heap
/// grows by exactly each array and calloc clears nothing it need not.
/// Afterwards the default pad again, so that the blocks every step frees
/// and takes again at the heap's top do not each cost a call to the
/// system. Elsewhere (no glibc) `f` just runs. The allocator's choices
/// move no value.
pub fn untouched_zeros<R>(f: impl FnOnce() -> R) -> R {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        extern "C" {
            fn mallopt(param: i32, value: i32) -> i32;
        }
        /// glibc's M_TOP_PAD (malloc.h) and its default (DEFAULT_TOP_PAD).
        const M_TOP_PAD: i32 = -2;
        const DEFAULT_TOP_PAD: i32 = 128 * 1024;
        // SAFETY: mallopt only sets an allocator parameter (under the
        // allocator's lock).
        unsafe {
            mallopt(M_TOP_PAD, 0);
        }
        let r = f();
        // SAFETY: as above.
        unsafe {
            mallopt(M_TOP_PAD, DEFAULT_TOP_PAD);
        }
        r
    }
    #[cfg(not(all(target_os = "linux", target_env = "gnu")))]
    f()
}

/// Sets every value of `v` to +0.0, writing only those that are not +0.0
/// already (compared by their bits, so a -0.0 is written too: the result
/// is the same as writing them all). A page of a fresh (calloc'ed) array
/// that is only read stays unmapped and costs no memory; writing zeros
/// over it would make it resident. For arrays the original clears but a
/// run never uses (the Shepard sums in an MLS run).
pub fn zero_f32(v: &mut [f32]) {
    for x in v {
        if x.to_bits() != 0 {
            *x = 0.0;
        }
    }
}

/// [`zero_f32`] for integers.
pub fn zero_i32(v: &mut [i32]) {
    for x in v {
        if *x != 0 {
            *x = 0;
        }
    }
}
