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

use super::common::Common;
use super::parameters::{Boundary, KernelCorrection};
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
            k => Err(Error::file(
                "INDAT",
                format!("kernel correction {:?} is not ported yet", k),
            )),
        }
    }

    /// Port of ac_2D (`ac_main`): zero the accumulators, sweep all pairs,
    /// and hand the accelerations to the time stepping.
    pub fn ac_main(&mut self) -> Result<()> {
        let c = &mut self.c;
        for v in [
            &mut c.BigUdot,
            &mut c.BigWdot,
            &mut c.X_Friction,
            &mut c.Z_Friction,
        ] {
            v.iter_mut().for_each(|x| *x = 0.0);
        }
        c.nb_inFriction.iter_mut().for_each(|x| *x = 0);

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

            c.dudx_CSPHo[i] = c.dudx_CSPH[i];
            c.dudz_CSPHo[i] = c.dudz_CSPH[i];
            c.dwdx_CSPHo[i] = c.dwdx_CSPH[i];
            c.dwdz_CSPHo[i] = c.dwdz_CSPH[i];
            c.dTEdx_CSPHo[i] = c.dTEdx_CSPH[i];
            c.dTEdz_CSPHo[i] = c.dTEdz_CSPH[i];
            c.drhodx_CSPHo[i] = c.drhodx_CSPH[i];
            c.drhodz_CSPHo[i] = c.drhodz_CSPH[i];

            c.dudx_CSPH[i] = 0.0;
            c.dudz_CSPH[i] = 0.0;
            c.dwdx_CSPH[i] = 0.0;
            c.dwdz_CSPH[i] = 0.0;
            c.dTEdx_CSPH[i] = 0.0;
            c.dTEdz_CSPH[i] = 0.0;
            c.drhodx_CSPH[i] = 0.0;
            c.drhodz_CSPH[i] = 0.0;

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
            Boundary::Monaghan => Err(Error::file(
                "INDAT",
                "the repulsive-force boundary (iBC = 1) is not ported yet",
            )),
        };
        self.c.ibox = ibox;
        r?;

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
}
