//! [`PArr`], the per-particle array every part of the state holds its
//! particle values in.

use std::ops::{Deref, DerefMut, Index, IndexMut};

/// A per-particle array of fixed length (np + 1, slot 0 unused).
///
/// Indexing is branch-free: the storage is rounded up to a power of two and
/// an index is masked into it, so an access can never leave the allocation
/// (the hot pair loops index some 50 arrays per pair, and the bounds checks
/// of `Vec` cost more than a tenth of the run time). An index beyond the
/// logical length is a port bug: debug builds (and the tests) catch it with
/// an assertion. `Deref` gives the logical slice, so iteration and `len()`
/// work as on a `Vec`.
#[derive(Clone, Debug)]
pub struct PArr<T> {
    data: Box<[T]>,
    len: usize,
    mask: usize,
}

impl<T: Copy + Default> PArr<T> {
    /// `n` zero (default) values.
    pub fn zeroed(n: usize) -> Self {
        let cap = n.max(1).next_power_of_two();
        PArr {
            data: vec![T::default(); cap].into_boxed_slice(),
            len: n,
            mask: cap - 1,
        }
    }
}

impl<T: Copy + Default> Default for PArr<T> {
    fn default() -> Self {
        Self::zeroed(0)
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

impl<'de, T: Copy + Default + serde::Deserialize<'de>> serde::Deserialize<'de> for PArr<T> {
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
