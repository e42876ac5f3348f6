//! The discrete Fourier transform of the reflection analysis, by rustfft:
//! any length is transformed as it is (mixed radix, Rader or Bluestein
//! inside the crate), so a gauge record keeps its own length and its bins
//! are k·rate/N, as the analysis assumes, without zero padding.
//!
//! Convention: X[m] = Σ_n x[n] e^{−2πi mn/N}, no scaling (rustfft's
//! forward transform).

/// The complex numbers of the analysis (num-complex, as rustfft uses).
pub use rustfft::num_complex::Complex64 as C;

/// The forward DFT of a real series, all N bins.
pub fn dft_real(x: &[f64]) -> Vec<C> {
    let mut a: Vec<C> = x.iter().map(|&v| C::new(v, 0.0)).collect();
    if !a.is_empty() {
        rustfft::FftPlanner::new()
            .plan_fft_forward(a.len())
            .process(&mut a);
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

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
        // Powers of two, composites, primes (Rader or Bluestein), and the
        // lengths of gauge records (a whole number of seconds at 1000 Hz,
        // plus the sample at t = 0).
        for n in [0usize, 1, 2, 8, 12, 97, 100, 256, 1001, 2003] {
            let x: Vec<f64> = (0..n).map(|i| ((i * 7919) % 101) as f64 - 50.0).collect();
            let a = dft_real(&x);
            let b = naive(&x);
            assert_eq!(a.len(), n);
            for (p, q) in a.iter().zip(&b) {
                assert!(
                    (*p - *q).norm() < 1e-9 * n as f64,
                    "n = {}: {:?} {:?}",
                    n,
                    p,
                    q
                );
            }
        }
    }
}
