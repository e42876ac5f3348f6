//! The particle interactions: ac_NONE_2D / ac_2D (`ac`, `ac_main`), the
//! cell sweep they share with the density filters (ac_MLS_2D,
//! ac_Shepard_2D), and the pair routines of each boundary condition
//! ([`dalrymple`], [`dalrymple_fb`]).
//!
//! The sweep replays the original's order exactly: for kind_p1 = 1, 2 the
//! cells row by row with the East, North, North-West, North-East
//! neighbours, then every cell with itself, then the periodic columns.
//! Inside a pair routine the i/j updates keep the original's order too.
#![allow(non_snake_case)]

pub mod dalrymple;
pub mod dalrymple_fb;
pub mod monaghan;
pub mod monaghan_bc;
pub mod riemann;

use super::common::Common;
use super::parameters::{Boundary, KernelCorrection, Riemann};
use super::real::Real;
use super::Sph;
use crate::error::{Error, Result};

/// The cell lists, `ibox[kind-1][cell]` (see [`Common::ibox`]).
pub type Ibox = [Vec<Vec<u32>>; 2];

/// The pair routines a sweep calls (celij / self of one variant).
pub trait CellPairs<X: Real> {
    /// `call celij(j1,j2,kind_p1,ini_kind_p2,lx2)`: particles of cell j1
    /// with those of the neighbour cell j2.
    fn celij(
        &mut self,
        c: &mut Common<X>,
        ibox: &Ibox,
        j1: i32,
        j2: i32,
        kind_p1: i32,
        ini_kind_p2: i32,
        lx2: i32,
    );
    /// `call self(j1,kind_p1,ini_kind_p2)`: the pairs inside cell j1.
    fn self_(&mut self, c: &mut Common<X>, ibox: &Ibox, j1: i32, kind_p1: i32, ini_kind_p2: i32);
}

#[inline(always)]
fn nc(ibox: &Ibox, ii: i32, kind: i32) -> usize {
    ibox[(kind - 1) as usize][ii as usize].len()
}

/// What the repulsive-force pair routines (plain and Riemann) compute
/// first for a pair within 2h: the velocity difference, the kernel and its
/// corrected gradients, the mean density and sound speed, and the
/// viscosity arguments; `visc_dt` is updated on the way.
pub struct PairStart<X: Real> {
    pub dux: f32,
    pub duz: f32,
    pub Wab: f32,
    pub g: super::calc_viscosity::Grad,
    pub one_over_rhobar: f32,
    pub visc: super::calc_viscosity::ViscArgs<X>,
}

/// See [`PairStart`].
#[inline(always)]
pub fn pair_start<X: Real, K: super::kernels::Kernel>(
    c: &mut Common<X>,
    corr: KernelCorrection,
    i: usize,
    j: usize,
    drx: X,
    drz: X,
    rr2: f32,
) -> PairStart<X> {
    let dux = c.up[i] - c.up[j];
    let duz = c.wp[i] - c.wp[j];

    let (Wab, frx, frz) = K::kernel(c, drx, drz, rr2);
    let g = super::kernel_correction::kernel_correction(c, corr, i, j, Wab, frx, frz);

    let robar = 0.5 * (c.rhop[i] + c.rhop[j]);
    let one_over_rhobar = 2.0 / (c.rhop[i] + c.rhop[j]);
    let cbar = 0.5 * (c.cs[i] + c.cs[j]);

    let dot = (drx * X::w(dux) + drz * X::w(duz)).r4();
    c.visc_dt = crate::fortran::intrinsics::fmax(dot / (rr2 + c.eta2), c.visc_dt);
    PairStart {
        dux,
        duz,
        Wab,
        g,
        one_over_rhobar,
        visc: super::calc_viscosity::ViscArgs {
            dot,
            drx,
            drz,
            dux,
            duz,
            rr2,
            cbar,
            robar,
            one_over_rhobar,
        },
    }
}

/// The XSPH sums of a fluid pair: i's with pm(j), j's with `pmi` (pm(i),
/// except where a routine of the original weighs it otherwise).
#[inline(always)]
pub fn xsph_pair<X: Real>(c: &mut Common<X>, i: usize, j: usize, s: &PairStart<X>, pmi: f32) {
    let pmj_Wab_over_rhobar = c.pm[j] * s.Wab * s.one_over_rhobar;
    c.ux[i] -= s.dux * pmj_Wab_over_rhobar;
    c.wx[i] -= s.duz * pmj_Wab_over_rhobar;
    let pmi_Wab_over_rhobar = pmi * s.Wab * s.one_over_rhobar;
    c.ux[j] += s.dux * pmi_Wab_over_rhobar;
    c.wx[j] += s.duz * pmi_Wab_over_rhobar;
}

/// The floating-body sums the pair routines accumulate, zeroed at the
/// start of each ac sweep.
fn clear_body_sums<X: Real>(c: &mut Common<X>) {
    for v in [
        &mut c.BigUdot,
        &mut c.BigWdot,
        &mut c.X_Friction,
        &mut c.Z_Friction,
    ] {
        v.iter_mut().for_each(|x| *x = 0.0);
    }
    c.nb_inFriction.iter_mut().for_each(|x| *x = 0);
}

/// Keep particle i's CSPH gradients of the last sweep (the `_CSPHo` arrays
/// the MUSCL reconstruction reads) and clear them for the next one;
/// `conservative`: also those of momentum and total energy.
#[inline(always)]
fn save_and_clear_gradients<X: Real>(c: &mut Common<X>, i: usize, conservative: bool) {
    macro_rules! keep_clear {
        ($($now:ident => $old:ident),* $(,)?) => {
            $( c.$old[i] = c.$now[i]; )*
            $( c.$now[i] = 0.0; )*
        };
    }
    keep_clear!(
        dudx_CSPH => dudx_CSPHo,
        dudz_CSPH => dudz_CSPHo,
        dwdx_CSPH => dwdx_CSPHo,
        dwdz_CSPH => dwdz_CSPHo,
        dTEdx_CSPH => dTEdx_CSPHo,
        dTEdz_CSPH => dTEdz_CSPHo,
        drhodx_CSPH => drhodx_CSPHo,
        drhodz_CSPH => drhodz_CSPHo,
    );
    if conservative {
        keep_clear!(
            drhoudx_CSPH => drhoudx_CSPHo,
            drhoudz_CSPH => drhoudz_CSPHo,
            drhowdx_CSPH => drhowdx_CSPHo,
            drhowdz_CSPH => drhowdz_CSPHo,
            dTotalEdx_CSPH => dTotalEdx_CSPHo,
            dTotalEdz_CSPH => dTotalEdz_CSPHo,
        );
    }
}

/// The pair loop of a celij routine: every particle of cell j1 (kind
/// kind_p1) with every particle of cell j2 of the kinds kind_p2_start..2,
/// the distance corrected through a periodic boundary, `pair(c, i, j, drx,
/// drz, rr2)` for the pairs inside the kernel support (2h).
#[inline(always)]
pub fn celij_loop<X: Real>(
    c: &mut Common<X>,
    ibox: &Ibox,
    j1: i32,
    j2: i32,
    kind_p1: i32,
    kind_p2_start: i32,
    lx2: i32,
    mut pair: impl FnMut(&mut Common<X>, usize, usize, X, X, f32),
) {
    for kind_p2 in kind_p2_start..=2 {
        let l2 = &ibox[(kind_p2 - 1) as usize][j2 as usize];
        if l2.is_empty() {
            continue;
        }
        let l1 = &ibox[(kind_p1 - 1) as usize][j1 as usize];
        for &iu in l1.iter() {
            let i = iu as usize;
            let (xi, zi) = (c.xp[i], c.zp[i]);
            for &ju in l2.iter() {
                let j = ju as usize;
                let mut drx = xi - c.xp[j];
                let drz = zi - c.zp[j];
                super::calculations::periodicityCorrection(c, i, j, &mut drx, lx2);
                let rr2 = (drx * drx + drz * drz).r4();
                if rr2 < c.fourh2 && rr2 > 1.0e-18 {
                    pair(c, i, j, drx, drz, rr2);
                }
            }
        }
    }
}

/// The pair loop of a self routine: the pairs inside cell j1, each once
/// (for equal kinds the partner index starts past i's place in the list;
/// kind_p1 > kind_p2 does nothing, as the original starts that loop past
/// nplink_max).
#[inline(always)]
pub fn self_loop<X: Real>(
    c: &mut Common<X>,
    ibox: &Ibox,
    j1: i32,
    kind_p1: i32,
    kind_p2_start: i32,
    mut pair: impl FnMut(&mut Common<X>, usize, usize, X, X, f32),
) {
    for kind_p2 in kind_p2_start..=2 {
        if kind_p1 > kind_p2 {
            continue;
        }
        let l1 = &ibox[(kind_p1 - 1) as usize][j1 as usize];
        let l2 = &ibox[(kind_p2 - 1) as usize][j1 as usize];
        let mut jj_start = 0usize;
        for &iu in l1.iter() {
            if kind_p1 == kind_p2 {
                jj_start += 1;
            }
            let i = iu as usize;
            let (xi, zi) = (c.xp[i], c.zp[i]);
            for &ju in &l2[jj_start.min(l2.len())..] {
                let j = ju as usize;
                let drx = xi - c.xp[j];
                let drz = zi - c.zp[j];
                let rr2 = (drx * drx + drz * drz).r4();
                if rr2 < c.fourh2 && rr2 > 1.0e-18 {
                    pair(c, i, j, drx, drz, rr2);
                }
            }
        }
    }
}

/// The cell sweep of ac_2D, ac_MLS_2D and ac_Shepard_2D.
pub fn cell_sweep<X: Real, P: CellPairs<X>>(c: &mut Common<X>, ibox: &Ibox, p: &mut P) {
    let ncx = c.ncx;
    let ncz = c.ncz;
    let nct = c.nct;
    for kind_p1 in 1..=2 {
        let ini_kind_p2 = kind_p1 % 2 + 1;
        for lz in 1..=ncz {
            for lx in 1..=ncx {
                let j1 = lx + (lz - 1) * ncx;
                if nc(ibox, j1, kind_p1) > 0 {
                    let mut lx2 = lx + 1;
                    if lx2 <= ncx {
                        p.celij(c, ibox, j1, j1 + 1, kind_p1, ini_kind_p2, lx2);
                        // East
                    }
                    let lz2 = lz + 1;
                    if lz2 <= ncz {
                        p.celij(c, ibox, j1, j1 + ncx, kind_p1, ini_kind_p2, lx2); // North
                        lx2 = lx + 1;
                        if lx2 > 2 {
                            p.celij(c, ibox, j1, j1 + ncx - 1, kind_p1, ini_kind_p2, lx2);
                            // North-West
                        }
                        lx2 = lx + 1;
                        if lx2 <= ncx {
                            p.celij(c, ibox, j1, j1 + ncx + 1, kind_p1, ini_kind_p2, lx2);
                            // North-East
                        }
                    }
                }
            }
        }

        for j1 in 1..=nct {
            if nc(ibox, j1, kind_p1) > 0 {
                p.self_(c, ibox, j1, kind_p1, ini_kind_p2);
            }
        }

        if c.i_periodicOBs[0] == 1 {
            // Right column: East and North-East through the boundary.
            let mut lx = ncx;
            let mut lx2 = lx + 1;
            for lz in 1..=ncz - 1 {
                let j1 = lx + (lz - 1) * ncx;
                p.celij(c, ibox, j1, j1 + c.ncall11, kind_p1, ini_kind_p2, lx2);
                p.celij(c, ibox, j1, j1 + c.ncall13, kind_p1, ini_kind_p2, lx2);
            }
            // Top right corner: East only.
            let lz = ncz;
            let j1 = lx + (lz - 1) * ncx;
            p.celij(c, ibox, j1, j1 + c.ncall11, kind_p1, ini_kind_p2, lx2);
            // Left column: North-West through the boundary.
            lx = 1;
            lx2 = lx + 1;
            for lz in 1..=ncz - 1 {
                let j1 = lx + (lz - 1) * ncx;
                p.celij(c, ibox, j1, j1 + c.ncall12, kind_p1, ini_kind_p2, lx2);
            }
        }
    }
}

/// Pair-routine selection for `ac_main`, with the kernel and viscosity as
/// type parameters so the hot loops are compiled per choice.
struct AcPairs<K, V, const FB: bool>(std::marker::PhantomData<(K, V)>);

impl<X: Real, K: super::kernels::Kernel, V: super::calc_viscosity::Viscosity, const FB: bool>
    CellPairs<X> for AcPairs<K, V, FB>
{
    #[inline(always)]
    fn celij(
        &mut self,
        c: &mut Common<X>,
        ibox: &Ibox,
        j1: i32,
        j2: i32,
        kind_p1: i32,
        ini_kind_p2: i32,
        lx2: i32,
    ) {
        if FB {
            dalrymple_fb::celij_BC_Dalrymple_FloatingBodies::<X, K, V>(
                c,
                ibox,
                j1,
                j2,
                kind_p1,
                ini_kind_p2,
                lx2,
            )
        } else {
            dalrymple::celij_BC_Dalrymple::<X, K, V>(c, ibox, j1, j2, kind_p1, ini_kind_p2, lx2)
        }
    }
    #[inline(always)]
    fn self_(&mut self, c: &mut Common<X>, ibox: &Ibox, j1: i32, kind_p1: i32, ini_kind_p2: i32) {
        if FB {
            dalrymple_fb::self_BC_Dalrymple_FloatingBodies::<X, K, V>(
                c,
                ibox,
                j1,
                kind_p1,
                ini_kind_p2,
            )
        } else {
            dalrymple::self_BC_Dalrymple::<X, K, V>(c, ibox, j1, kind_p1, ini_kind_p2)
        }
    }
}

impl<X: Real> Sph<X> {
    /// Port of ac_NONE_2D (`ac` without kernel correction); the corrected
    /// variants (ac_KC, ac_KGC) are selected here too.
    pub fn ac(&mut self) -> Result<()> {
        match self.opt.correction {
            KernelCorrection::None => self.ac_main(),
            KernelCorrection::Kc => self.ac_KC(),
            KernelCorrection::Kgc => self.ac_KGC(),
        }
    }

    /// Port of ac_2D (`ac_main`): zero the accumulators, sweep all pairs,
    /// and hand the accelerations to the time stepping.
    pub fn ac_main(&mut self) -> Result<()> {
        if self.opt.conservative {
            return self.ac_main_Conservative();
        }
        let c = &mut self.c;
        clear_body_sums(c);

        for i in (c.nbfm + 1).max(1) as usize..=c.nb as usize {
            c.pr[i] = c.p[i] / (c.rhop[i] * c.rhop[i]);
            c.one_over_rhop[i] = 1.0 / c.rhop[i];
            c.ax[i] = 0.0;
            c.az[i] = 0.0;
            c.ar[i] = 0.0;
            c.ux[i] = 0.0;
            c.wx[i] = 0.0;
            c.aTE[i] = 0.0;
        }
        let clear_vort = c.ipoute == 1 && c.i_vort == 1;
        for i in c.nstart.max(1) as usize..=c.np as usize {
            c.pr[i] = c.p[i] / (c.rhop[i] * c.rhop[i]);
            c.one_over_rhop[i] = 1.0 / c.rhop[i];
            c.ax[i] = 0.0;
            c.az[i] = 0.0;
            c.ar[i] = 0.0;
            c.ux[i] = 0.0;
            c.wx[i] = 0.0;
            c.aTE[i] = 0.0;
            c.sum_wab[i] = 0.0;
            c.rhop_sum[i] = 0.0;

            save_and_clear_gradients(c, i, false);

            if clear_vort {
                c.curl3y_a[i] = 0.0;
                c.curl3y_b[i] = 0.0;
            }
        }

        let ibox = std::mem::take(&mut self.c.ibox);
        let fb = self.opt.floating_bodies;
        let r = match self.opt.bc {
            Boundary::Dalrymple => {
                crate::with_kernel!(self.opt.kernel, K => crate::with_viscosity!(self.opt.viscosity, V => {
                    if fb {
                        cell_sweep(&mut self.c, &ibox, &mut AcPairs::<K, V, true>(Default::default()));
                    } else {
                        cell_sweep(&mut self.c, &ibox, &mut AcPairs::<K, V, false>(Default::default()));
                    }
                }));
                Ok(())
            }
            Boundary::Monaghan => {
                if self.opt.riemann == Riemann::None {
                    monaghan::sweep_monaghan(&mut self.c, &ibox, &self.opt);
                } else {
                    riemann::sweep_riemann(&mut self.c, &ibox, &self.opt);
                }
                Ok(())
            }
        };
        self.c.ibox = ibox;
        r?;
        self.after_riemann_sweep()?;

        let c = &mut self.c;
        for i in c.nstart.max(1) as usize..=c.np as usize {
            c.udot[i] = c.ax[i];
            c.wdot[i] = c.az[i];
            c.rdot[i] = c.ar[i];
            c.xcor[i] = c.eps * c.ux[i];
            c.zcor[i] = c.eps * c.wx[i];
            c.TEdot[i] = c.aTE[i];
        }
        Ok(())
    }

    /// What the Riemann pair routines leave for the caller: the unit-146
    /// debugging records, and the stop when the solver found no wave
    /// pattern for a pair.
    fn after_riemann_sweep(&mut self) -> Result<()> {
        if !self.c.fort146.is_empty() {
            let recs = std::mem::take(&mut self.c.fort146);
            // gfortran opens an unconnected unit as fort.<n> on first use,
            // from the start of the file.
            if !self.io.has_unit(146) {
                self.io.open_unit(146, "fort.146")?;
            }
            for r in recs {
                self.io.unit_rec(146, &r)?;
            }
        }
        if let Some((itime, i, j)) = self.c.riemann_problem.take() {
            self.io.say(&[]);
            self.io.say(&[crate::fortran::listwrite::Item::S(
                "Problem in Riemann Solver",
            )]);
            return Err(Error::file(
                "sphysics2d",
                format!(
                "Problem in Riemann Solver at itime {}: no HLLC wave pattern for particles {} and {} \
                 (NaN in the pair state); the original stops here too",
                    itime, i, j
                ),
            ));
        }
        Ok(())
    }

    /// Port of ac_main of ac_Conservative_2D: zero the accumulators of the
    /// conservative variables (aVol and the momentum/energy gradients too),
    /// sweep all pairs with the conservative Riemann routines, and the XSPH
    /// correction. The rates stay in ax, az, ar, aVol, aTE for
    /// correct_Conservative.
    pub fn ac_main_Conservative(&mut self) -> Result<()> {
        let c = &mut self.c;
        clear_body_sums(c);

        for i in (c.nbfm + 1).max(1) as usize..=c.nb as usize {
            c.ax[i] = 0.0;
            c.az[i] = 0.0;
            c.ar[i] = 0.0;
            c.aVol[i] = 0.0;
            c.aTE[i] = 0.0;
        }
        let clear_vort = c.ipoute == 1 && c.i_vort == 1;
        for i in c.nstart.max(1) as usize..=c.np as usize {
            c.ax[i] = 0.0;
            c.az[i] = 0.0;
            c.ar[i] = 0.0;
            c.aVol[i] = 0.0;
            c.aTE[i] = 0.0;
            c.ux[i] = 0.0;
            c.wx[i] = 0.0;
            c.sum_wab[i] = 0.0;
            c.rhop_sum[i] = 0.0;

            save_and_clear_gradients(c, i, true);

            if clear_vort {
                c.curl3y_a[i] = 0.0;
                c.curl3y_b[i] = 0.0;
            }
        }

        // getdata refuses the dynamic boundary with this formulation, so
        // the sweep is always the repulsive-force Riemann one.
        let ibox = std::mem::take(&mut self.c.ibox);
        riemann::sweep_riemann(&mut self.c, &ibox, &self.opt);
        self.c.ibox = ibox;
        self.after_riemann_sweep()?;

        let c = &mut self.c;
        for i in c.nstart.max(1) as usize..=c.np as usize {
            // The original computes 1/sum_wab here but leaves the XSPH
            // term unnormalised.
            c.xcor[i] = c.eps * c.ux[i];
            c.zcor[i] = c.eps * c.wx[i];
        }
        Ok(())
    }
}
