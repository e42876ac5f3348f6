//! The AVX2 step of the repulsive-force walk that bringing j's values into
//! the batch needs: eight pairs' [`Row`]s (twelve fields each) turned into
//! eight lanes of each field by transposes, instead of 96 scalar stores.
//! Only data moves, so the values are those of the portable loop.

use super::{Batch, Row, BATCH, FIELDS};
use crate::solver::fast::batched::lanes::transpose;
use std::arch::x86_64::*;

/// j's values of the first `n` pairs into `bt.sj`, from the rows of the
/// places `bt.b`; the lanes after n up to a multiple of eight get the
/// first pair's (no loop reads them).
#[inline]
#[target_feature(enable = "avx2")]
pub(super) fn rows_in<X>(bt: &mut Batch<X>, rows: &[Row], n: usize) {
    const { assert!(FIELDS == 12 && BATCH.is_multiple_of(8)) };
    if n == 0 {
        return;
    }
    let b0 = bt.b[0];
    for k in n..n.div_ceil(8) * 8 {
        bt.b[k] = b0;
    }
    for k0 in (0..n.div_ceil(8)).map(|g| g * 8) {
        let row = |i: usize| &rows[bt.b[k0 + i] as usize].0;
        // Fields 0 to 7: one 8 x 8 transpose.
        let lo = transpose(std::array::from_fn(|i| {
            // SAFETY: a Row is twelve f32; eight are read from its start.
            unsafe { _mm256_loadu_ps(row(i).as_ptr()) }
        }));
        // Fields 8 to 11: rows i and i + 4 in the two halves of one
        // register, then a 4 x 4 transpose within each half.
        let hi: [__m128; 8] = std::array::from_fn(|i| {
            // SAFETY: fields 8..12 of a Row, 16-byte aligned (Row is
            // aligned to 16 bytes and they start 32 bytes in).
            unsafe { _mm_load_ps(row(i).as_ptr().add(8)) }
        });
        let m: [__m256; 4] = std::array::from_fn(|i| _mm256_set_m128(hi[i + 4], hi[i]));
        let t0 = _mm256_unpacklo_ps(m[0], m[1]);
        let t1 = _mm256_unpackhi_ps(m[0], m[1]);
        let t2 = _mm256_unpacklo_ps(m[2], m[3]);
        let t3 = _mm256_unpackhi_ps(m[2], m[3]);
        let f = [
            _mm256_shuffle_ps::<0x44>(t0, t2),
            _mm256_shuffle_ps::<0xEE>(t0, t2),
            _mm256_shuffle_ps::<0x44>(t1, t3),
            _mm256_shuffle_ps::<0xEE>(t1, t3),
        ];
        for (s, x) in bt.sj.iter_mut().zip(lo.into_iter().chain(f)) {
            let d: &mut [f32; 8] = (&mut s[k0..k0 + 8]).try_into().expect("eight lanes");
            // SAFETY: d is eight f32.
            unsafe { _mm256_storeu_ps(d.as_mut_ptr(), x) };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The transposed values are the rows' fields, lane by lane, for
    /// full and short groups of pairs.
    #[test]
    fn rows_in_gives_the_rows_fields() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            eprintln!("no AVX2 on this processor: rows_in is not tested here");
            return;
        }
        let rows: Vec<Row> = (0..50)
            .map(|p| Row(std::array::from_fn(|f| (100 * p + f) as f32)))
            .collect();
        let mut bt = Batch::<f64>::new();
        for n in [1usize, 7, 8, 13, 40, BATCH] {
            for k in 0..n {
                bt.b[k] = ((k * 37 + n) % 50) as u32;
            }
            // SAFETY: AVX2 checked above.
            unsafe { rows_in(&mut bt, &rows, n) };
            for k in 0..n {
                let want = &rows[bt.b[k] as usize].0;
                for f in 0..FIELDS {
                    assert_eq!(bt.sj[f][k], want[f], "n {} pair {} field {}", n, k, f);
                }
            }
        }
    }
}
