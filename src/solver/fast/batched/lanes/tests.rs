//! The AVX2 steps against the portable ones on made-up inputs (where
//! the processor has AVX2; elsewhere they are never called and the
//! tests say so). The runs' bytes are compared in tests/fast_mode.rs.
use super::super::{fill_side as fill_portable, pack as pack_portable};
use super::*;
use crate::solver::common::Common;

fn avx2() -> bool {
    let yes = std::arch::is_x86_feature_detected!("avx2");
    if !yes {
        eprintln!("no AVX2 on this processor: the AVX2 steps are not tested here");
    }
    yes
}

/// A small deterministic generator (xorshift), values in [0, 1).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
}

#[test]
fn transpose_moves_lane_f_of_row_i_to_lane_i_of_f() {
    if !avx2() {
        return;
    }
    let rows: [[f32; 8]; 8] = std::array::from_fn(|i| std::array::from_fn(|f| (10 * i + f) as f32));
    // SAFETY: AVX2 checked above; each row is eight f32.
    let out = unsafe { transpose(std::array::from_fn(|i| _mm256_loadu_ps(rows[i].as_ptr()))) };
    for (f, v) in out.iter().enumerate() {
        let mut got = [0f32; 8];
        // SAFETY: as above.
        unsafe { _mm256_storeu_ps(got.as_mut_ptr(), *v) };
        let want: [f32; 8] = std::array::from_fn(|i| rows[i][f]);
        assert_eq!(got, want, "field {}", f);
    }
}

#[test]
fn tables_list_and_count_the_set_lanes() {
    for m in 0..256usize {
        let lanes: Vec<u64> = (0..8).filter(|i| m & (1 << i) != 0).collect();
        for (k, l) in lanes.iter().enumerate() {
            assert_eq!((FRONT[m] >> (8 * k)) & 0xff, *l, "mask {:#x} lane {}", m, k);
        }
        assert_eq!(COUNT[m] as usize, lanes.len(), "mask {:#x}", m);
    }
}

/// Packing: the same pairs, distance vectors and squared distances as
/// the portable loop, for candidate lists of 0 to 40 places (full and
/// short groups), some candidates at the support radius's edge, some
/// on top of the place (rr2 = 0, out), one from a later batch start.
#[test]
fn pack_gives_the_portable_pairs() {
    if !avx2() {
        return;
    }
    let mut c = Common::<f32>::new();
    c.kern.fourh2 = 0.04;
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let n = 400;
    let mut xz: Vec<[f32; 2]> = (0..n).map(|_| [rng.next(), rng.next()]).collect();
    // Exactly on the place (rr2 = 0) and exactly 0.2 away along x
    // (rr2 = 0.04 = fourh2: out, the test being strict).
    xz[11] = xz[10];
    xz[13] = [xz[10][0] + 0.2, xz[10][1]];
    let mut a_bt = Batch::<f32>::new();
    let mut p_bt = Batch::<f32>::new();
    for (a, len, n0) in [
        (10usize, 12usize, 0usize),
        (10, 40, 5),
        (3, 0, 0),
        (50, 7, 100),
        (200, 23, 64),
    ] {
        let cs: Vec<u16> = (1..=len as u16).collect();
        // SAFETY: AVX2 checked above.
        let got = unsafe { pack(&mut a_bt, &xz, a, &cs, c.kern.fourh2, n0) }.expect("in range");
        let want = pack_portable(&c, &xz, a, &cs, &mut p_bt, n0);
        assert_eq!(got, want, "place {} ({} candidates): pairs", a, len);
        assert_eq!(a_bt.b[n0..got], p_bt.b[n0..want], "place {}: j places", a);
        for k in n0..got {
            assert_eq!(a_bt.drx[k].to_bits(), p_bt.drx[k].to_bits(), "drx {}", k);
            assert_eq!(a_bt.drz[k].to_bits(), p_bt.drz[k].to_bits(), "drz {}", k);
            assert_eq!(a_bt.rr2[k].to_bits(), p_bt.rr2[k].to_bits(), "rr2 {}", k);
        }
    }
    // A candidate past the positions, or no room: nothing packed.
    // SAFETY: AVX2 checked above.
    unsafe {
        assert_eq!(
            pack(&mut a_bt, &xz, n - 2, &[1u16, 2], c.kern.fourh2, 0),
            None
        );
        assert_eq!(
            pack(&mut a_bt, &xz, 0, &[1u16, 2], c.kern.fourh2, BATCH - 1),
            None
        );
    }
}

/// [`pack64`]: the portable loop's pairs and bits for f64 positions,
/// the same candidate lists as above (the differences' low bits set
/// apart from f32's by an offset of the positions).
#[test]
fn pack64_gives_the_portable_pairs() {
    if !avx2() {
        return;
    }
    let mut c = Common::<f64>::new();
    c.kern.fourh2 = 0.04;
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let n = 400;
    let mut xz: Vec<[f64; 2]> = (0..n)
        .map(|_| {
            [
                rng.next() as f64 + 7.1e-9,
                rng.next() as f64 * 0.3 + 1.0 / 3.0,
            ]
        })
        .collect();
    xz[11] = xz[10];
    xz[13] = [xz[10][0] + 0.2, xz[10][1]];
    let mut a_bt = Batch::<f64>::new();
    let mut p_bt = Batch::<f64>::new();
    let mut tested = 0;
    for (a, len, n0) in [
        (10usize, 12usize, 0usize),
        (10, 40, 5),
        (3, 0, 0),
        (50, 7, 100),
        (200, 23, 64),
        (300, 97, 31),
    ] {
        let cs: Vec<u16> = (1..=len as u16).collect();
        // SAFETY: AVX2 checked above.
        let got = unsafe { pack64(&mut a_bt, &xz, a, &cs, c.kern.fourh2, n0) }.expect("in range");
        let want = pack_portable(&c, &xz, a, &cs, &mut p_bt, n0);
        tested += want - n0;
        assert_eq!(got, want, "place {} ({} candidates): pairs", a, len);
        assert_eq!(a_bt.b[n0..got], p_bt.b[n0..want], "place {}: j places", a);
        for k in n0..got {
            assert_eq!(a_bt.drx[k].to_bits(), p_bt.drx[k].to_bits(), "drx {}", k);
            assert_eq!(a_bt.drz[k].to_bits(), p_bt.drz[k].to_bits(), "drz {}", k);
            assert_eq!(a_bt.rr2[k].to_bits(), p_bt.rr2[k].to_bits(), "rr2 {}", k);
        }
    }
    // 53 of the 179 candidates are in reach, across full and short
    // groups: the comparison is not vacuous.
    assert!(tested > 40, "only {} pairs compared", tested);
    // SAFETY: AVX2 checked above.
    unsafe {
        assert_eq!(
            pack64(&mut a_bt, &xz, n - 2, &[1u16, 2], c.kern.fourh2, 0),
            None
        );
        assert_eq!(
            pack64(&mut a_bt, &xz, 0, &[1u16, 2], c.kern.fourh2, BATCH - 1),
            None
        );
    }
}

/// Filling i's values: the lanes of the piece hold the row's fields,
/// whatever the piece's start and length.
#[test]
fn fill_side_fills_the_piece() {
    if !avx2() {
        return;
    }
    let row = Row([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]);
    for (lo, hi) in [(0usize, 0usize), (0, 1), (3, 12), (120, 128)] {
        let mut v = [[0f32; BATCH + 8]; FIELDS];
        let mut w = [[0f32; BATCH + 8]; FIELDS];
        // SAFETY: AVX2 checked above.
        unsafe { fill_side(&mut v, lo..hi, &row) };
        fill_portable(&mut w, lo..hi, &row);
        for f in 0..FIELDS {
            assert_eq!(
                v[f][lo..hi],
                w[f][lo..hi],
                "field {} lanes {}..{}",
                f,
                lo,
                hi
            );
            assert!(v[f][..lo].iter().all(|x| *x == 0.0), "before the piece");
        }
    }
}
