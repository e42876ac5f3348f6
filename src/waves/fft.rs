//! A small discrete Fourier transform for the reflection analysis: an
//! iterative radix-2 FFT, and Bluestein's chirp-z form of it for any other
//! length, so a gauge record is transformed at its own length (its bins are
//! then k·rate/N, as the analysis assumes) without zero padding.
//!
//! Convention: X[m] = Σ_n x[n] e^{−2πi mn/N}, no scaling.

use std::f64::consts::PI;

/// A complex number (re, im), just what the transform needs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct C {
    pub re: f64,
    pub im: f64,
}

impl C {
    pub const fn new(re: f64, im: f64) -> C {
        C { re, im }
    }
    /// e^{iθ}
    pub fn cis(theta: f64) -> C {
        C::new(theta.cos(), theta.sin())
    }
    pub fn conj(self) -> C {
        C::new(self.re, -self.im)
    }
    pub fn norm_sqr(self) -> f64 {
        self.re * self.re + self.im * self.im
    }
    pub fn abs(self) -> f64 {
        self.re.hypot(self.im)
    }
    pub fn scale(self, s: f64) -> C {
        C::new(self.re * s, self.im * s)
    }
}

impl std::ops::Add for C {
    type Output = C;
    fn add(self, o: C) -> C {
        C::new(self.re + o.re, self.im + o.im)
    }
}
impl std::ops::Sub for C {
    type Output = C;
    fn sub(self, o: C) -> C {
        C::new(self.re - o.re, self.im - o.im)
    }
}
impl std::ops::Mul for C {
    type Output = C;
    fn mul(self, o: C) -> C {
        C::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
}
impl std::ops::Div for C {
    type Output = C;
    fn div(self, o: C) -> C {
        let d = o.norm_sqr();
        C::new(
            (self.re * o.re + self.im * o.im) / d,
            (self.im * o.re - self.re * o.im) / d,
        )
    }
}

/// In-place radix-2 transform; `a.len()` must be a power of two. `sign` is
/// −1 for the forward transform, +1 for the (unscaled) inverse.
fn radix2(a: &mut [C], sign: f64) {
    let n = a.len();
    debug_assert!(n.is_power_of_two());
    // bit-reversal permutation
    let mut j = 0usize;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            a.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let w = C::cis(sign * 2.0 * PI / len as f64);
        for start in (0..n).step_by(len) {
            let mut wk = C::new(1.0, 0.0);
            for t in 0..len / 2 {
                let u = a[start + t];
                let v = a[start + t + len / 2] * wk;
                a[start + t] = u + v;
                a[start + t + len / 2] = u - v;
                wk = wk * w;
            }
        }
        len <<= 1;
    }
}

/// The forward DFT of a real series, all N bins.
pub fn dft_real(x: &[f64]) -> Vec<C> {
    let n = x.len();
    if n == 0 {
        return Vec::new();
    }
    if n.is_power_of_two() {
        let mut a: Vec<C> = x.iter().map(|&v| C::new(v, 0.0)).collect();
        radix2(&mut a, -1.0);
        return a;
    }
    // Bluestein: mn = (m² + n² − (m−n)²)/2 turns the DFT into a convolution
    // with the chirp e^{iπ n²/N}, done by power-of-two FFTs. The chirp's
    // angle uses n² mod 2N so it stays exact for long records.
    let chirp: Vec<C> = (0..n)
        .map(|k| {
            let q = ((k as u128 * k as u128) % (2 * n as u128)) as f64;
            C::cis(PI * q / n as f64)
        })
        .collect();
    let m = (2 * n - 1).next_power_of_two();
    let mut a = vec![C::default(); m];
    for k in 0..n {
        a[k] = chirp[k].conj().scale(x[k]);
    }
    let mut b = vec![C::default(); m];
    b[0] = chirp[0];
    for k in 1..n {
        b[k] = chirp[k];
        b[m - k] = chirp[k];
    }
    radix2(&mut a, -1.0);
    radix2(&mut b, -1.0);
    for k in 0..m {
        a[k] = a[k] * b[k];
    }
    radix2(&mut a, 1.0);
    let inv = 1.0 / m as f64;
    (0..n)
        .map(|k| (a[k] * chirp[k].conj()).scale(inv))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn naive(x: &[f64]) -> Vec<C> {
        let n = x.len();
        (0..n)
            .map(|m| {
                x.iter().enumerate().fold(C::default(), |s, (k, &v)| {
                    s + C::cis(-2.0 * PI * ((m * k) % n) as f64 / n as f64).scale(v)
                })
            })
            .collect()
    }

    #[test]
    fn matches_the_definition() {
        for n in [1usize, 2, 8, 12, 97, 100, 256] {
            let x: Vec<f64> = (0..n).map(|i| ((i * 7919) % 101) as f64 - 50.0).collect();
            let a = dft_real(&x);
            let b = naive(&x);
            for (p, q) in a.iter().zip(&b) {
                assert!(
                    (*p - *q).abs() < 1e-9 * n as f64,
                    "n = {}: {:?} {:?}",
                    n,
                    p,
                    q
                );
            }
        }
    }
}
