//! What a probe reads from the particles: the fluid near it, the free surface over a gauge, the
//! fluid fraction and the pressure at a transducer's face points (Wendland-weighted).

use super::*;

/// Wendland C2 kernel in 2D, support 2h (its normalisation cancels in the
/// Shepard ratio but matters for the gauge's fluid fraction).
#[inline]
pub(super) fn wendland(r2: f64, h: f64) -> f64 {
    let q = r2.sqrt() / h;
    if q >= 2.0 {
        return 0.0;
    }
    let a = 1.0 - 0.5 * q;
    let a2 = a * a;
    7.0 / (4.0 * std::f64::consts::PI * h * h) * a2 * a2 * (2.0 * q + 1.0)
}

/// A fluid particle near a probe: position, volume, pressure.
#[derive(Clone, Copy)]
pub(super) struct Near {
    x: f64,
    z: f64,
    v: f64,
    p: f64,
}

pub(super) fn fluid_near<X: Real>(
    c: &Common<X>,
    keep: impl Fn(f64, f64) -> bool,
    out: &mut Vec<Near>,
) {
    out.clear();
    let (nb, np) = (c.phys.nb.max(0) as usize, c.phys.np.max(0) as usize);
    for j in nb + 1..=np {
        let (x, z) = (c.part.xp[j].dble(), c.part.zp[j].dble());
        if keep(x, z) {
            let rho = c.part.rhop[j] as f64;
            if rho > 0.0 {
                out.push(Near {
                    x,
                    z,
                    v: c.part.pm[j] as f64 / rho,
                    p: c.part.p[j] as f64,
                });
            }
        }
    }
}

#[inline]
pub(super) fn dist2(q: &Near, x: f64, z: f64) -> f64 {
    let (dx, dz) = (q.x - x, q.z - z);
    dx * dx + dz * dz
}

/// The free-surface z at column `x` (see the module doc), NaN when dry.
pub(super) fn surface_at(near: &[Near], x: f64, h: f64) -> f64 {
    let frac = |z: f64| -> f64 { near.iter().map(|q| q.v * wendland(dist2(q, x, z), h)).sum() };
    let top = match near.iter().map(|q| q.z).reduce(f64::max) {
        Some(t) => t,
        None => return f64::NAN,
    };
    let bottom = near.iter().map(|q| q.z).fold(f64::MAX, f64::min) - 2.0 * h;
    let step = h / 4.0;
    let mut hi = top + 2.0 * h; // fraction 0 here
    loop {
        let lo = hi - step;
        if lo < bottom {
            return f64::NAN;
        }
        if frac(lo) >= 0.5 {
            // bisect in [lo, hi]: frac(lo) >= 0.5 > frac(hi)
            let (mut a, mut b) = (lo, hi);
            // 12 halvings: h/16384, under 2 micrometres for h = 0.026 m
            for _ in 0..12 {
                let m = 0.5 * (a + b);
                if frac(m) >= 0.5 {
                    a = m;
                } else {
                    b = m;
                }
            }
            return 0.5 * (a + b);
        }
        hi = lo;
    }
}

/// The fluid fraction Σ V_j W at (x, z).
pub(super) fn fraction_at(near: &[Near], x: f64, z: f64, h: f64) -> f64 {
    near.iter().map(|q| q.v * wendland(dist2(q, x, z), h)).sum()
}

/// The pressure at the face point (fx, fz) from the sample point (x, z):
/// the Shepard mean there, moved to the face's height with the hydrostatic
/// gradient, `rho_g` (ρ0 |g|) times the drop from the kernel-weighted mean
/// height of the particles summed to the face. The Shepard mean is the
/// pressure at that mean height (exactly so for a linear field); near a
/// free surface the support holds only the water below the point, and
/// the plain mean read high (+30 % at 15 mm under the surface). None with no
/// fluid in reach.
pub(super) fn pressure_at(
    near: &[Near],
    (x, z): (f64, f64),
    fz: f64,
    h: f64,
    rho_g: f64,
) -> Option<f64> {
    let (mut num, mut zm, mut den) = (0.0, 0.0, 0.0);
    for q in near {
        let w = q.v * wendland(dist2(q, x, z), h);
        num += q.p * w;
        zm += q.z * w;
        den += w;
    }
    (den > 0.0).then(|| num / den + rho_g * (zm / den - fz))
}

/// The fluid fraction a full lattice of spacing `s` gives at a face point
/// of `t`: fluid from one spacing off the face on (where the walls hold the
/// first fluid row), rows parallel to the face, one row through the point.
pub(super) fn full_fraction(t: &Transducer, s: f64, h: f64) -> f64 {
    let [nx, nz] = t.normal;
    let (tx, tz) = (-nz, nx);
    let reach = (2.0 * h / s).ceil() as i64 + 1;
    let mut f = 0.0;
    for a in 1..=reach {
        for b in -reach..=reach {
            let (dn, dt) = (a as f64 * s, b as f64 * s);
            let (rx, rz) = (dn * nx + dt * tx, dn * nz + dt * tz);
            f += s * s * wendland(rx * rx + rz * rz, h);
        }
    }
    f
}

/// Points spread evenly across a transducer's face (along the surface
/// tangent), moved `off` along the normal.
pub(super) fn face_points(t: &Transducer, off: f64) -> Vec<(f64, f64)> {
    let [nx, nz] = t.normal;
    let (tx, tz) = (-nz, nx);
    let (cx, cz) = (t.x + off * nx, t.z + off * nz);
    if t.diameter == 0.0 {
        return vec![(cx, cz)];
    }
    (0..FACE_POINTS)
        .map(|m| {
            let s = t.diameter * (m as f64 / (FACE_POINTS - 1) as f64 - 0.5);
            (cx + s * tx, cz + s * tz)
        })
        .collect()
}
