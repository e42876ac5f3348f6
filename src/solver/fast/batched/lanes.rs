//! The AVX2 steps of the batched walk ([`super::batched_range`] with
//! `AVX2`): packing, j's values in, the terms out and the sums added,
//! eight lanes at a time, with the same values and the same IEEE
//! operations as the portable steps of [`super`]. Each function is
//! compiled for AVX2 and is called only where the processor has it.

use super::{Batch, Offset, Open, Out, Piece, Row, Rows, Six, BATCH, FIELDS, OUT_I, OUT_J};
use std::arch::x86_64::*;

/// Rows to columns (and back): lane f of `r[i]` becomes lane i of the
/// result's f.
#[inline]
#[target_feature(enable = "avx2")]
pub(in crate::solver::fast) fn transpose(r: [__m256; 8]) -> [__m256; 8] {
    let t0 = _mm256_unpacklo_ps(r[0], r[1]);
    let t1 = _mm256_unpackhi_ps(r[0], r[1]);
    let t2 = _mm256_unpacklo_ps(r[2], r[3]);
    let t3 = _mm256_unpackhi_ps(r[2], r[3]);
    let t4 = _mm256_unpacklo_ps(r[4], r[5]);
    let t5 = _mm256_unpackhi_ps(r[4], r[5]);
    let t6 = _mm256_unpacklo_ps(r[6], r[7]);
    let t7 = _mm256_unpackhi_ps(r[6], r[7]);
    let u0 = _mm256_shuffle_ps::<0x44>(t0, t2);
    let u1 = _mm256_shuffle_ps::<0xEE>(t0, t2);
    let u2 = _mm256_shuffle_ps::<0x44>(t1, t3);
    let u3 = _mm256_shuffle_ps::<0xEE>(t1, t3);
    let u4 = _mm256_shuffle_ps::<0x44>(t4, t6);
    let u5 = _mm256_shuffle_ps::<0xEE>(t4, t6);
    let u6 = _mm256_shuffle_ps::<0x44>(t5, t7);
    let u7 = _mm256_shuffle_ps::<0xEE>(t5, t7);
    [
        _mm256_permute2f128_ps::<0x20>(u0, u4),
        _mm256_permute2f128_ps::<0x20>(u1, u5),
        _mm256_permute2f128_ps::<0x20>(u2, u6),
        _mm256_permute2f128_ps::<0x20>(u3, u7),
        _mm256_permute2f128_ps::<0x31>(u0, u4),
        _mm256_permute2f128_ps::<0x31>(u1, u5),
        _mm256_permute2f128_ps::<0x31>(u2, u6),
        _mm256_permute2f128_ps::<0x31>(u3, u7),
    ]
}

/// For each eight-bit mask, the lane numbers of its set bits in order,
/// one byte each from the lowest: the permutation that moves a
/// vector's chosen lanes to its front.
const FRONT: [u64; 256] = {
    let mut t = [0u64; 256];
    let mut m = 0;
    while m < 256 {
        let (mut v, mut k, mut i) = (0u64, 0, 0);
        while i < 8 {
            if m & (1 << i) != 0 {
                v |= (i as u64) << (8 * k);
                k += 1;
            }
            i += 1;
        }
        t[m] = v;
        m += 1;
    }
    t
};

/// For each eight-bit mask, its number of set bits (a table: AVX2
/// does not bring the popcnt instruction).
const COUNT: [u8; 256] = {
    let mut t = [0u8; 256];
    let mut m = 0;
    while m < 256 {
        t[m] = (m as u32).count_ones() as u8;
        m += 1;
    }
    t
};

/// [`super::fill_side`] eight lanes at a time from lane r.start, up to
/// seven lanes past r.end (the arrays have eight to spare).
#[inline]
#[target_feature(enable = "avx2")]
pub(super) fn fill_side(v: &mut [[f32; BATCH + 8]; FIELDS], r: std::ops::Range<usize>, s: &Row) {
    for (f, x) in v.iter_mut().zip(s.0) {
        let x = _mm256_set1_ps(x);
        for k in r.clone().step_by(8) {
            let d: &mut [f32; 8] = (&mut f[k..k + 8]).try_into().expect("eight lanes");
            // SAFETY: d is eight f32.
            unsafe { _mm256_storeu_ps(d.as_mut_ptr(), x) };
        }
    }
}

/// [`super::pack`] for f32 positions, eight candidates at a time: the
/// same differences, squares, sum and support test per lane, the
/// candidates inside the support moved to the front in order and
/// stored eight lanes at once (the lanes after them are overwritten
/// later or never read). The (x, z) of a candidate are one 8-byte
/// load (on AMD's processors cheaper than a gather). None, and nothing
/// packed, unless every candidate's place is in the array (the offsets
/// ascend: the last is checked) and the batch has room.
/// Whether place a's candidates `cs` can be packed from pair n on: every
/// candidate's place is in the `len` positions (the offsets ascend: the
/// last is checked) and the batch has room.
#[inline(always)]
fn fits<D: Offset>(len: usize, a: usize, cs: &[D], n: usize) -> bool {
    a < len && cs.last().is_none_or(|d| a + d.get() < len) && n + cs.len() <= BATCH
}

/// The candidates' offsets eight at a time, with the number of live lanes;
/// the last group's padding lanes are offset 0 (place a itself).
#[inline(always)]
fn eights<D: Offset>(cs: &[D]) -> impl Iterator<Item = ([u32; 8], usize)> + '_ {
    let (full, rest) = cs.split_at(cs.len() / 8 * 8);
    let tail = (!rest.is_empty()).then(|| {
        let o: [u32; 8] = std::array::from_fn(|i| rest.get(i).map_or(0, |d| d.get() as u32));
        (o, rest.len())
    });
    full.chunks_exact(8)
        .map(|g| (std::array::from_fn(|i| g[i].get() as u32), 8usize))
        .chain(tail)
}

#[inline]
#[target_feature(enable = "avx2")]
pub(super) fn pack<D: Offset>(
    bt: &mut Batch<f32>,
    xz: &[[f32; 2]],
    a: usize,
    cs: &[D],
    fourh2: f32,
    mut n: usize,
) -> Option<usize> {
    if !fits(xz.len(), a, cs, n) {
        return None;
    }
    let (xi, zi) = (_mm256_set1_ps(xz[a][0]), _mm256_set1_ps(xz[a][1]));
    let (lim, tiny) = (_mm256_set1_ps(fourh2), _mm256_set1_ps(1.0e-18));
    let va = _mm256_set1_epi32(a as i32);
    // Place a's (x, z) as one f64's bytes: the candidates' are at the
    // offsets from it.
    let base = xz[a..].as_ptr().cast::<f64>();
    for (o, live) in eights(cs) {
        // SAFETY: o is eight u32; a and every a + o[i] are places of
        // xz (checked above; the padding lanes are 0).
        let (vo, p, q) = unsafe {
            let at = |i: usize| base.add(o[i] as usize);
            let lo = |i: usize, j: usize| _mm_loadh_pd(_mm_load_sd(at(i)), at(j));
            (
                _mm256_loadu_si256(o.as_ptr().cast::<__m256i>()),
                _mm256_castpd_ps(_mm256_set_m128d(lo(4, 5), lo(0, 1))),
                _mm256_castpd_ps(_mm256_set_m128d(lo(6, 7), lo(2, 3))),
            )
        };
        // p holds candidates 0, 1 | 4, 5 and q 2, 3 | 6, 7 as (x, z):
        // the even lanes of the two in turn are x 0..8, the odd z.
        let drx = _mm256_sub_ps(xi, _mm256_shuffle_ps::<0x88>(p, q));
        let drz = _mm256_sub_ps(zi, _mm256_shuffle_ps::<0xDD>(p, q));
        let rr2 = _mm256_add_ps(_mm256_mul_ps(drx, drx), _mm256_mul_ps(drz, drz));
        let within = _mm256_and_ps(
            _mm256_cmp_ps::<_CMP_LT_OQ>(rr2, lim),
            _mm256_cmp_ps::<_CMP_GT_OQ>(rr2, tiny),
        );
        let mask = (_mm256_movemask_ps(within) as u32) & ((1u32 << live) - 1);
        let perm = _mm256_cvtepu8_epi32(_mm_cvtsi64_si128(FRONT[mask as usize] as i64));
        let put = |d: &mut [f32; BATCH + 8], v: __m256| {
            let s: &mut [f32; 8] = (&mut d[n..n + 8]).try_into().expect("eight lanes");
            // SAFETY: s is eight f32.
            unsafe { _mm256_storeu_ps(s.as_mut_ptr(), _mm256_permutevar8x32_ps(v, perm)) };
        };
        put(&mut bt.drx, drx);
        put(&mut bt.drz, drz);
        put(&mut bt.rr2, rr2);
        let s: &mut [u32; 8] = (&mut bt.b[n..n + 8]).try_into().expect("eight lanes");
        let vb = _mm256_add_epi32(va, vo);
        // SAFETY: s is eight u32.
        unsafe {
            _mm256_storeu_si256(
                s.as_mut_ptr().cast::<__m256i>(),
                _mm256_permutevar8x32_epi32(vb, perm),
            )
        };
        n += COUNT[mask as usize] as usize;
    }
    Some(n)
}

/// For a mask of four f64 lanes, the f32 lanes (two per f64) that move
/// the set ones to the front in order (the rest: lane 0's).
const FRONT_PD: [[u32; 8]; 16] = {
    let mut t = [[0u32; 8]; 16];
    let mut m = 0;
    while m < 16 {
        let (mut k, mut i) = (0, 0);
        while i < 4 {
            if m & (1 << i) != 0 {
                t[m][2 * k] = 2 * i as u32;
                t[m][2 * k + 1] = 2 * i as u32 + 1;
                k += 1;
            }
            i += 1;
        }
        m += 1;
    }
    t
};

/// [`pack`] for f64 positions: eight candidates at a time, their
/// distance vectors and squares in f64 as four lanes twice, r^2 rounded
/// to f32 and tested as eight; the candidates inside moved to the front
/// four at a time. The same values as [`super::pack`] and the same
/// conditions for None.
#[inline]
#[target_feature(enable = "avx2")]
pub(super) fn pack64<D: Offset>(
    bt: &mut Batch<f64>,
    xz: &[[f64; 2]],
    a: usize,
    cs: &[D],
    fourh2: f32,
    mut n: usize,
) -> Option<usize> {
    if !fits(xz.len(), a, cs, n) {
        return None;
    }
    let (xi, zi) = (_mm256_set1_pd(xz[a][0]), _mm256_set1_pd(xz[a][1]));
    let (lim, tiny) = (_mm256_set1_ps(fourh2), _mm256_set1_ps(1.0e-18));
    let va = _mm256_set1_epi32(a as i32);
    let base = xz[a..].as_ptr().cast::<f64>();
    for (o, live) in eights(cs) {
        // Candidates h..h + 4: (x, z) each one 16-byte load, then x and z
        // as four lanes each.
        let half = |h: usize| {
            // SAFETY: a and every a + o[i] are places of xz (checked
            // above; the padding lanes are 0).
            let at = |i: usize| unsafe { _mm_loadu_pd(base.add(2 * o[h + i] as usize)) };
            let p = _mm256_set_m128d(at(2), at(0));
            let q = _mm256_set_m128d(at(3), at(1));
            let drx = _mm256_sub_pd(xi, _mm256_unpacklo_pd(p, q));
            let drz = _mm256_sub_pd(zi, _mm256_unpackhi_pd(p, q));
            let rr2 = _mm256_add_pd(_mm256_mul_pd(drx, drx), _mm256_mul_pd(drz, drz));
            (drx, drz, _mm256_cvtpd_ps(rr2))
        };
        let (x0, z0, r0) = half(0);
        let (x1, z1, r1) = half(4);
        let rr2 = _mm256_set_m128(r1, r0);
        let within = _mm256_and_ps(
            _mm256_cmp_ps::<_CMP_LT_OQ>(rr2, lim),
            _mm256_cmp_ps::<_CMP_GT_OQ>(rr2, tiny),
        );
        let mask = (_mm256_movemask_ps(within) as u32) & ((1u32 << live) - 1);
        let perm = _mm256_cvtepu8_epi32(_mm_cvtsi64_si128(FRONT[mask as usize] as i64));
        let s: &mut [f32; 8] = (&mut bt.rr2[n..n + 8]).try_into().expect("eight lanes");
        // SAFETY: s is eight f32.
        unsafe { _mm256_storeu_ps(s.as_mut_ptr(), _mm256_permutevar8x32_ps(rr2, perm)) };
        let s: &mut [u32; 8] = (&mut bt.b[n..n + 8]).try_into().expect("eight lanes");
        // SAFETY (both): o and s are eight u32.
        let vb = _mm256_add_epi32(va, unsafe {
            _mm256_loadu_si256(o.as_ptr().cast::<__m256i>())
        });
        unsafe {
            _mm256_storeu_si256(
                s.as_mut_ptr().cast::<__m256i>(),
                _mm256_permutevar8x32_epi32(vb, perm),
            )
        };
        // The distance vectors four lanes at a time: the first four's
        // inside at n, the last four's after them.
        let (m0, m1) = ((mask & 15) as usize, (mask >> 4) as usize);
        let put = |d: &mut [f64; BATCH + 8], at: usize, v: __m256d, m: usize| {
            // SAFETY: a row of FRONT_PD is eight u32.
            let p = unsafe { _mm256_loadu_si256(FRONT_PD[m].as_ptr().cast::<__m256i>()) };
            let moved = _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(v), p));
            let s: &mut [f64; 4] = (&mut d[at..at + 4]).try_into().expect("four lanes");
            // SAFETY: s is four f64.
            unsafe { _mm256_storeu_pd(s.as_mut_ptr(), moved) };
        };
        let n1 = n + COUNT[m0] as usize;
        put(&mut bt.drx, n, x0, m0);
        put(&mut bt.drz, n, z0, m0);
        put(&mut bt.drx, n1, x1, m1);
        put(&mut bt.drz, n1, z1, m1);
        n += COUNT[mask as usize] as usize;
    }
    Some(n)
}

/// The lanes 0..n rounded up to eight (at most BATCH).
#[inline(always)]
fn groups(n: usize) -> impl Iterator<Item = usize> {
    (0..n.div_ceil(8)).map(|g| g * 8)
}

/// j's values of the first `n` pairs into `bt.sj`, from the rows of
/// the places `bt.b`; the lanes after n up to a multiple of eight get
/// the first pair's (their terms are not added).
#[inline]
#[target_feature(enable = "avx2")]
pub(super) fn rows_in<X>(bt: &mut Batch<X>, rows: &[Row], n: usize) {
    if n == 0 {
        return;
    }
    let b0 = bt.b[0];
    for k in n..n.div_ceil(8) * 8 {
        bt.b[k] = b0;
    }
    for k0 in groups(n) {
        let r: [__m256; 8] = std::array::from_fn(|i| {
            let row = &rows[bt.b[k0 + i] as usize];
            // SAFETY: a Row is eight f32, aligned to 32 bytes.
            unsafe { _mm256_load_ps(row.0.as_ptr()) }
        });
        let f = transpose(r);
        for (s, x) in bt.sj.iter_mut().zip(f) {
            let d: &mut [f32; 8] = (&mut s[k0..k0 + 8]).try_into().expect("eight lanes");
            // SAFETY: d is eight f32.
            unsafe { _mm256_storeu_ps(d.as_mut_ptr(), x) };
        }
    }
}

/// `bt.out`'s first `n` pairs (rounded up to eight) as rows: `ri` i's
/// seven fields, `rj` j's six.
#[inline]
#[target_feature(enable = "avx2")]
pub(super) fn rows_out<X>(bt: &mut Batch<X>, n: usize) {
    for k0 in groups(n) {
        let col = |f: usize| -> __m256 {
            let s: &[f32; 8] = (&bt.out[f][k0..k0 + 8]).try_into().expect("eight lanes");
            // SAFETY: s is eight f32.
            unsafe { _mm256_loadu_ps(s.as_ptr()) }
        };
        let zero = _mm256_setzero_ps();
        let i = transpose(std::array::from_fn(
            |f| if f < OUT_I { col(f) } else { zero },
        ));
        let j = transpose(std::array::from_fn(|f| {
            if f < OUT_J {
                col(OUT_I + f)
            } else {
                zero
            }
        }));
        for (e, (x, y)) in i.into_iter().zip(j).enumerate() {
            // SAFETY: Rows are eight f32, aligned to 32 bytes.
            unsafe {
                _mm256_store_ps(bt.ri[k0 + e].0.as_mut_ptr(), x);
                _mm256_store_ps(bt.rj[k0 + e].0.as_mut_ptr(), y);
            }
        }
    }
}

/// A [`Six`] (six f32 in a row) as lanes 0..6, the others zero (a
/// macro, not a function: a vector returned from a function stayed on
/// the stack, and the sums' chain went through memory).
macro_rules! load_six {
    ($s:expr) => {{
        let p = ($s as *const Six).cast::<f32>();
        // SAFETY: Six is six f32 (repr C): 0..4 then 4..6.
        unsafe {
            let lo = _mm_loadu_ps(p);
            let hi = _mm_castpd_ps(_mm_load_sd(p.add(4).cast::<f64>()));
            _mm256_set_m128(hi, lo)
        }
    }};
}

/// Lanes 0..6 of `x` into the [`Six`] `s`.
macro_rules! store_six {
    ($s:expr, $x:expr) => {{
        let p = ($s as *mut Six).cast::<f32>();
        let x = $x;
        // SAFETY: as in load_six.
        unsafe {
            _mm_storeu_ps(p, _mm256_castps256_ps128(x));
            _mm_store_sd(
                p.add(4).cast::<f64>(),
                _mm_castps_pd(_mm256_extractf128_ps::<1>(x)),
            );
        }
    }};
}

/// [`super::add_pieces`] on the rows: i's six sums one vector, j's
/// two, the visc_dt term on lane 6 (`_mm256_max_ps(a, b)` is `a > b ?
/// a : b`, [`super::fmax`]). Not generic and never inlined: inside the
/// range's function the place's sums lived on the stack, and their chain
/// of additions went through memory.
#[inline(never)]
#[target_feature(enable = "avx2")]
pub(super) fn add_pieces(
    bt: Rows,
    pieces: &[Piece],
    own: &mut [Six],
    out: &Out,
    lo: usize,
    hi: usize,
    st: &mut Open,
) {
    let w = out.window;
    let mut si = load_six!(&st.si);
    let mut vd = _mm256_set1_ps(st.vd);
    for &(a, k0, k1, done) in pieces {
        if !st.open {
            si = if a >= lo {
                load_six!(&own[w.slot(a, lo, hi)])
            } else {
                _mm256_setzero_ps()
            };
        }
        st.open = !done;
        for k in k0..k1 {
            // SAFETY: Rows are eight f32, aligned to 32 bytes.
            let ri = unsafe { _mm256_load_ps(bt.ri[k].0.as_ptr()) };
            si = _mm256_add_ps(si, ri);
            vd = _mm256_max_ps(ri, vd);
            let b = bt.b[k] as usize;
            let sj = &mut own[w.slot(b, lo, hi)];
            let p = (sj as *mut Six).cast::<f32>();
            let q = bt.rj[k].0.as_ptr();
            // SAFETY: Six is six f32 (repr C), a Row eight.
            unsafe {
                _mm_storeu_ps(p, _mm_add_ps(_mm_loadu_ps(p), _mm_load_ps(q)));
                let h = _mm_add_ps(
                    _mm_castpd_ps(_mm_load_sd(p.add(4).cast::<f64>())),
                    _mm_castpd_ps(_mm_load_sd(q.add(4).cast::<f64>())),
                );
                _mm_store_sd(p.add(4).cast::<f64>(), _mm_castps_pd(h));
            }
        }
        if done && a >= lo {
            // The place is done: its sums go out, its slot is cleared for
            // the place a ring's length later (see super::Window).
            let mut s = Six::default();
            store_six!(&mut s, si);
            own[w.slot(a, lo, hi)] = Six::default();
            // SAFETY: a is one of this range's places (lo..hi).
            unsafe { out.put(a, &s) };
        }
    }
    store_six!(&mut st.si, si);
    let mut v = [0f32; 8];
    // SAFETY: v is eight f32.
    unsafe { _mm256_storeu_ps(v.as_mut_ptr(), vd) };
    st.vd = v[6];
}

#[cfg(test)]
mod tests;
