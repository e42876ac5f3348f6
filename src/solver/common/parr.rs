//! [`PArr`], the per-particle array every part of the state holds its
//! particle values in, and its storage.

use std::ops::{Deref, DerefMut, Index, IndexMut};
use std::ptr::NonNull;

/// A per-particle array of fixed length (np + 1, slot 0 unused).
///
/// Indexing is branch-free: the storage is rounded up to a power of two and
/// an index is masked into it, so an access can never leave the allocation
/// (the hot pair loops index some 50 arrays per pair, and the bounds checks
/// of `Vec` cost more than a tenth of the run time). An index beyond the
/// logical length is a port bug: debug builds (and the tests) catch it with
/// an assertion. `Deref` gives the logical slice, so iteration and `len()`
/// work as on a `Vec`.
#[derive(Debug)]
pub struct PArr<T> {
    data: Store<T>,
    len: usize,
    mask: usize,
}

impl<T: Copy + bytemuck::Zeroable> PArr<T> {
    /// `n` zero values.
    pub fn zeroed(n: usize) -> Self {
        let cap = n.max(1).next_power_of_two();
        PArr {
            data: Store::zeroed(cap),
            len: n,
            mask: cap - 1,
        }
    }
}

impl<T: Copy + bytemuck::Zeroable> Clone for PArr<T> {
    fn clone(&self) -> Self {
        PArr {
            data: self.data.clone(),
            len: self.len,
            mask: self.mask,
        }
    }
}

impl<T: Copy + bytemuck::Zeroable> Default for PArr<T> {
    fn default() -> Self {
        Self::zeroed(0)
    }
}

/// Arrays from this size on get a mapping of their own ([`Store`]).
const MAP_BYTES: usize = 64 * 1024;

/// A PArr's values: `cap` zeroed values that it owns. From [`MAP_BYTES`]
/// on (on Linux) in an anonymous mapping of their own, whose pages take
/// memory only once written: of the solver's hundred and fifty-odd
/// particle arrays a run writes some forty, and from the C allocator's
/// heap each unwritten one still cost about three resident pages (its
/// header and what calloc cleared around it), some 0.6 MB at 75,000
/// particles. Smaller ones, and where a mapping fails, in a boxed slice.
struct Store<T> {
    ptr: NonNull<T>,
    cap: usize,
    /// Whether `ptr` is a mapping of `map_len(cap)` bytes (else a leaked
    /// `Box<[T]>` of `cap` values).
    mapped: bool,
}

// SAFETY: a Store owns its values as a Box<[T]> would.
unsafe impl<T: Send> Send for Store<T> {}
// SAFETY: as above; shared access gives only shared references.
unsafe impl<T: Sync> Sync for Store<T> {}

/// The bytes of the mapping of `cap` values of T, whole pages.
fn map_len<T>(cap: usize) -> usize {
    (cap * std::mem::size_of::<T>()).next_multiple_of(4096)
}

impl<T: Copy + bytemuck::Zeroable> Store<T> {
    fn zeroed(cap: usize) -> Self {
        #[cfg(target_os = "linux")]
        if cap * std::mem::size_of::<T>() >= MAP_BYTES && std::mem::align_of::<T>() <= 4096 {
            // SAFETY: a fresh private anonymous mapping (no file, no fixed
            // address); checked for failure below.
            let p = unsafe {
                libc::mmap(
                    std::ptr::null_mut(),
                    map_len::<T>(cap),
                    libc::PROT_READ | libc::PROT_WRITE,
                    libc::MAP_PRIVATE | libc::MAP_ANONYMOUS,
                    -1,
                    0,
                )
            };
            if p != libc::MAP_FAILED {
                if let Some(ptr) = NonNull::new(p.cast::<T>()) {
                    // The mapping reads as zero bytes, a valid T of value
                    // zero (Zeroable), and is page-aligned.
                    return Store {
                        ptr,
                        cap,
                        mapped: true,
                    };
                }
            }
        }
        let b: Box<[T]> = vec![T::zeroed(); cap].into_boxed_slice();
        Store {
            // SAFETY: Box::into_raw is never null.
            ptr: unsafe { NonNull::new_unchecked(Box::into_raw(b).cast::<T>()) },
            cap,
            mapped: false,
        }
    }
}

impl<T> Drop for Store<T> {
    fn drop(&mut self) {
        if self.mapped {
            #[cfg(target_os = "linux")]
            // SAFETY: the mapping made in `zeroed`, unmapped once.
            unsafe {
                libc::munmap(self.ptr.as_ptr().cast(), map_len::<T>(self.cap));
            }
        } else {
            // SAFETY: the Box leaked in `zeroed`, of `cap` values.
            unsafe {
                drop(Box::from_raw(std::ptr::slice_from_raw_parts_mut(
                    self.ptr.as_ptr(),
                    self.cap,
                )));
            }
        }
    }
}

impl<T> Deref for Store<T> {
    type Target = [T];
    #[inline(always)]
    fn deref(&self) -> &[T] {
        // SAFETY: `cap` initialised values owned by self.
        unsafe { std::slice::from_raw_parts(self.ptr.as_ptr(), self.cap) }
    }
}

impl<T> DerefMut for Store<T> {
    #[inline(always)]
    fn deref_mut(&mut self) -> &mut [T] {
        // SAFETY: as in `deref`, borrowed mutably through self.
        unsafe { std::slice::from_raw_parts_mut(self.ptr.as_ptr(), self.cap) }
    }
}

impl<T: Copy + bytemuck::Zeroable> Clone for Store<T> {
    fn clone(&self) -> Self {
        let mut s = Store::zeroed(self.cap);
        s.copy_from_slice(self);
        s
    }
}

impl<T: std::fmt::Debug> std::fmt::Debug for Store<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        (**self).fmt(f)
    }
}

impl<T> Index<usize> for PArr<T> {
    type Output = T;
    #[inline(always)]
    fn index(&self, i: usize) -> &T {
        debug_assert!(i < self.len, "particle index {} out of 0..{}", i, self.len);
        // SAFETY: data.len() == mask + 1 (a power of two, set in `zeroed`
        // and never changed), so `i & mask` is always in bounds.
        unsafe { self.data.get_unchecked(i & self.mask) }
    }
}

impl<T> IndexMut<usize> for PArr<T> {
    #[inline(always)]
    fn index_mut(&mut self, i: usize) -> &mut T {
        debug_assert!(i < self.len, "particle index {} out of 0..{}", i, self.len);
        // SAFETY: as in `index`.
        unsafe { self.data.get_unchecked_mut(i & self.mask) }
    }
}

impl<T> Deref for PArr<T> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        &self.data[..self.len]
    }
}

/// Saved as its logical values (slot 0 .. len), read back into a fresh
/// masked array of that length.
impl<T: serde::Serialize> serde::Serialize for PArr<T> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        self.data[..self.len].serialize(s)
    }
}

impl<'de, T: Copy + bytemuck::Zeroable + serde::Deserialize<'de>> serde::Deserialize<'de>
    for PArr<T>
{
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let v = Vec::<T>::deserialize(d)?;
        let mut a = PArr::zeroed(v.len());
        a.data[..v.len()].copy_from_slice(&v);
        Ok(a)
    }
}

impl<T> DerefMut for PArr<T> {
    fn deref_mut(&mut self) -> &mut [T] {
        &mut self.data[..self.len]
    }
}
