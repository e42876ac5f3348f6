//! The dynamic boundary's density mirrored from ghost nodes (NUMERICS'
//! `wall_pressure = "mirrored"`): the modified dynamic boundary (mDBC) of
//! English et al. (2022), Comp. Part. Mech. 9, 1-15, as DualSPHysics runs
//! it with its first slip mode (the wall's particles keep their own
//! velocity).
//!
//! Each fixed boundary particle b has a ghost node g in the water, its
//! mirror image across the wall's face (the face half a spacing in front of
//! the first row of boundary particles; the folder's `GHOSTS` gives
//! x_g - x_b). Before every particle interaction the density at g and its
//! gradient are taken from the water within the kernel's reach of g by the
//! first-order corrected interpolation of Liu & Liu (2006): with
//! r = x_g - x_j, V_j = m_j / ρ_j and ∇W the kernel's gradient at g,
//!
//! | Σ V W      Σ V r_x W      Σ V r_z W     | | ρ_g      |   | Σ m W      |
//! | Σ V ∂xW    Σ V r_x ∂xW    Σ V r_z ∂xW   | | -∂xρ_g   | = | Σ m ∂xW    |
//! | Σ V ∂zW    Σ V r_x ∂zW    Σ V r_z ∂zW   | | -∂zρ_g   |   | Σ m ∂zW    |
//!
//! and ρ_b = ρ_g + ∇ρ_g · (x_b - x_g). Where the matrix is near singular
//! (|det| < 10^-3, a ghost with few water particles around it) the
//! Shepard mean Σ m W / Σ V W is taken instead, and a ghost without water
//! gives ρ0. The density is kept at ρ0 or above, as the dynamic boundary's
//! continuity update keeps it (a wall does not pull the water), and the
//! pressure and sound speed follow from the equation of state. The paddle
//! (the moving boundary particles) keeps the continuity equation: its
//! particles have no ghosts.
//!
//! The water is filed into square cells of the kernel's reach 2h, in
//! particle order within a cell, so each ghost's sums run in one order
//! whatever the number of workers: the result is the same at any thread
//! count.

use crate::error::{Error, Result};
use crate::solver::calculations::Eos;
use crate::solver::common::Common;
use crate::solver::kernels::Kernel;
use crate::solver::numerics::{Ghosts, GHOSTS_FILE};
use crate::solver::parameters::EquationOfState;
use crate::solver::real::Real;
use crate::solver::sweep::Par;

/// Below this |det| of the correction matrix the Shepard mean is taken
/// (DualSPHysics' limit for the first-order form).
const DET_LIMIT: f64 = 1.0e-3;

/// The least Σ V W at a ghost for its density to be taken (MIRROR_MIN
/// while this is tried).
static MIN_SUPPORT_CELL: std::sync::OnceLock<f64> = std::sync::OnceLock::new();
#[allow(non_snake_case)]
fn MIN_SUPPORT_get() -> f64 {
    *MIN_SUPPORT_CELL.get_or_init(|| {
        std::env::var("MIRROR_MIN").ok().and_then(|v| v.parse().ok()).unwrap_or(0.0)
    })
}

fn hyd_mode() -> bool {
    static C: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *C.get_or_init(|| std::env::var("MIRROR_HYD").is_ok())
}

/// Boundary particles per worker task.
const CHUNK: usize = 256;

/// The water filed by cells of side `s` from (x0, z0): `first[c]..first[c +
/// 1]` of `k` are cell c's particles, ascending.
struct Cells {
    x0: f64,
    z0: f64,
    s: f64,
    nx: usize,
    nz: usize,
    first: Vec<u32>,
    k: Vec<u32>,
}

impl Cells {
    fn of<X: Real>(xp: &[X], zp: &[X], water: std::ops::Range<usize>, s: f64) -> Cells {
        let (mut x0, mut z0, mut x1, mut z1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
        for k in water.clone() {
            let (x, z) = (xp[k].dble(), zp[k].dble());
            x0 = x0.min(x);
            z0 = z0.min(z);
            x1 = x1.max(x);
            z1 = z1.max(z);
        }
        if water.is_empty() {
            (x0, z0, x1, z1) = (0.0, 0.0, 0.0, 0.0);
        }
        let nx = ((x1 - x0) / s) as usize + 1;
        let nz = ((z1 - z0) / s) as usize + 1;
        let cell = |k: usize| {
            let ix = (((xp[k].dble() - x0) / s) as usize).min(nx - 1);
            let iz = (((zp[k].dble() - z0) / s) as usize).min(nz - 1);
            iz * nx + ix
        };
        let mut first = vec![0u32; nx * nz + 1];
        for k in water.clone() {
            first[cell(k) + 1] += 1;
        }
        for i in 0..nx * nz {
            first[i + 1] += first[i];
        }
        let mut at = first.clone();
        let mut ks = vec![0u32; water.len()];
        for k in water {
            let c = cell(k);
            ks[at[c] as usize] = k as u32;
            at[c] += 1;
        }
        Cells {
            x0,
            z0,
            s,
            nx,
            nz,
            first,
            k: ks,
        }
    }

    /// The water particles of the cells around (x, z), cell row by cell
    /// row.
    fn near(&self, x: f64, z: f64, mut f: impl FnMut(usize)) {
        let fx = ((x - self.x0) / self.s).floor();
        let fz = ((z - self.z0) / self.s).floor();
        let (ix, iz) = (fx as i64, fz as i64);
        for jz in (iz - 1).max(0)..(iz + 2).min(self.nz as i64) {
            let row = jz as usize * self.nx;
            let (a, b) = ((ix - 1).max(0), (ix + 2).min(self.nx as i64));
            if a >= b {
                continue;
            }
            let (lo, hi) = (
                self.first[row + a as usize] as usize,
                self.first[row + b as usize] as usize,
            );
            for &k in &self.k[lo..hi] {
                f(k as usize);
            }
        }
    }
}

/// Boundary particle b's density from its ghost at x_b + `to` (see the
/// module doc); None without water within reach.
fn ghost_density<X: Real, K: Kernel>(
    c: &Common<X>,
    cells: &Cells,
    b: usize,
    to: [f64; 2],
) -> Option<f64> {
    let (gx, gz) = (c.part.xp[b].dble() + to[0], c.part.zp[b].dble() + to[1]);
    let mut a = [[0.0f64; 3]; 3];
    let mut rhs = [0.0f64; 3];
    let mut xbar = [0.0f64; 2];
    cells.near(gx, gz, |j| {
        let (drx, drz) = (gx - c.part.xp[j].dble(), gz - c.part.zp[j].dble());
        let rr2 = (drx * drx + drz * drz) as f32;
        if !(rr2 < c.kern.fourh2 && rr2 > 1.0e-18) {
            return;
        }
        let (w, fac) = K::w_fac(c, rr2);
        let (w, fac) = (w as f64, fac as f64);
        let (frx, frz) = (fac * drx, fac * drz);
        let m = c.part.pm[j] as f64;
        let v = m / c.part.rhop[j] as f64;
        rhs[0] += m * w;
        xbar[0] += v * w * c.part.xp[j].dble();
        xbar[1] += v * w * c.part.zp[j].dble();
        rhs[1] += m * frx;
        rhs[2] += m * frz;
        for (row, d) in a.iter_mut().zip([w, frx, frz]) {
            row[0] += v * d;
            row[1] += v * drx * d;
            row[2] += v * drz * d;
        }
    });
    if a[0][0] < MIN_SUPPORT_get() || a[0][0] <= 0.0 {
        return None;
    }
    if hyd_mode() {
        // the Shepard mean at the water's own weighted place, carried to
        // the boundary particle along the hydrostatic gradient
        let sw = a[0][0];
        let rho = rhs[0] / sw;
        let zbar = xbar[1] / sw;
        let rho0 = c.phys.rho0 as f64;
        let g = c.phys.grz as f64;
        let c2 = (c.phys.cs0 as f64).powi(2) * (rho / rho0).powf(c.phys.gamma as f64 - 1.0);
        let zb = c.part.zp[b].dble();
        return Some(rho + rho * g / c2 * (zb - zbar));
    }
    let det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
        - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    if det.abs() < DET_LIMIT {
        return Some(rhs[0] / a[0][0]);
    }
    // Cramer's rule for the three unknowns (ρ_g, -∂xρ, -∂zρ).
    let solve = |col: usize| {
        let mut m = a;
        for (row, r) in m.iter_mut().zip(rhs) {
            row[col] = r;
        }
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let rho_g = solve(0) / det;
    let (grx, grz) = (-solve(1) / det, -solve(2) / det);
    // x_b - x_g = -to
    Some(rho_g - grx * to[0] - grz * to[1])
}

/// Sets every fixed boundary particle's density, pressure and sound speed
/// from its ghost node (see the module doc).
pub(super) fn apply<X: Real, K: Kernel>(
    c: &mut Common<X>,
    ghosts: &Ghosts,
    par: &Par,
    eos: EquationOfState,
) -> Result<()> {
    let nb = c.phys.nb.max(0) as usize;
    let np = c.phys.np.max(0) as usize;
    let nbf = (c.moving.nbf.max(0) as usize).min(nb);
    if ghosts.to.len() != nbf {
        return Err(Error::file(
            GHOSTS_FILE,
            format!(
                "{} ghost nodes for {} fixed boundary particles: the file is not this case's \
                 (build the case again)",
                ghosts.to.len(),
                nbf
            ),
        ));
    }
    let s = (c.kern.fourh2 as f64).sqrt();
    let cells = Cells::of(&c.part.xp, &c.part.zp, nb + 1..np + 1, s);
    let cc: &Common<X> = c;
    let run = |t: usize| {
        let lo = 1 + t * CHUNK;
        let hi = (lo + CHUNK).min(nbf + 1);
        (lo..hi)
            .map(|b| ghost_density::<X, K>(cc, &cells, b, ghosts.to[b - 1]))
            .collect::<Vec<_>>()
    };
    let tasks = nbf.div_ceil(CHUNK);
    let found = par.map(tasks, run);
    let e = Eos::of(c, eos);
    let rho0 = c.phys.rho0;
    let keep = std::env::var("MIRROR_KEEP").is_ok();
    for (b, rho) in (1..).zip(found.into_iter().flatten()) {
        if rho.is_none() && keep {
            continue;
        }
        let rho = rho.map_or(rho0, |r| (r as f32).max(rho0));
        let (p, cs) = e.eval(rho, c.part.TEp[b]);
        c.part.rhop[b] = rho;
        c.part.p[b] = p;
        c.part.cs[b] = cs;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The cells give every water particle within reach of a point, each
    /// once, in ascending order within a cell.
    #[test]
    fn cells_find_every_particle_within_reach() {
        let pts: Vec<(f64, f64)> = (0..200)
            .map(|i| ((i * 37 % 101) as f64 * 0.013, (i * 53 % 89) as f64 * 0.011))
            .collect();
        let xp: Vec<f64> = std::iter::once(0.0).chain(pts.iter().map(|p| p.0)).collect();
        let zp: Vec<f64> = std::iter::once(0.0).chain(pts.iter().map(|p| p.1)).collect();
        let s = 0.05;
        let cells = Cells::of(&xp, &zp, 1..201, s);
        for &(x, z) in &[(0.3, 0.4), (0.0, 0.0), (1.3, 0.97), (-0.04, 0.5)] {
            let mut got = Vec::new();
            cells.near(x, z, |k| got.push(k));
            let mut sorted = got.clone();
            sorted.sort();
            sorted.dedup();
            assert_eq!(sorted.len(), got.len(), "a particle found twice");
            for (k, p) in pts.iter().enumerate() {
                let d = ((p.0 - x).powi(2) + (p.1 - z).powi(2)).sqrt();
                if d < s {
                    assert!(got.contains(&(k + 1)), "particle {} at {} m missed", k + 1, d);
                }
            }
        }
    }
}
