//! Time marching: the `step` routine of the chosen scheme
//! (step_predictor_corrector_2D here; the other schemes are selected here
//! too).

use super::calculations::{self, Eos};
use super::common::{Common, Particles};
use super::linklist;
use super::parameters::TimeStepping;
use super::real::Real;
use super::sweep::Par;
use super::Sph;
use crate::error::Result;
use crate::fortran::intrinsics::{fmin, int32};
use crate::fortran::listwrite::Item;
use std::ops::Range;

impl<X: Real> Sph<X> {
    /// `call step`.
    pub fn step(&mut self) -> Result<()> {
        if self.opt.conservative {
            // Options::select admits only these two schemes here.
            return match self.opt.stepping {
                TimeStepping::Symplectic => self.step_symplectic_Conservative(),
                _ => self.step_predictor_corrector_Conservative(),
            };
        }
        match self.opt.stepping {
            TimeStepping::PredictorCorrector => self.step_predictor_corrector(),
            TimeStepping::Symplectic => self.step_symplectic(),
            TimeStepping::Verlet => self.step_verlet(),
            TimeStepping::Beeman => self.step_beeman(),
        }
    }

    /// The original's neighbour lists for the current positions: the
    /// limits check, then every particle filed into its cell (the block
    /// every step routine starts its half steps with, through
    /// [`Sph::lists`], which fast mode may answer without filing).
    pub fn rebuild_lists(&mut self) -> Result<()> {
        calculations::check_limits_2D(&mut self.c, &mut self.io)?;
        self.file_lists()
    }

    /// The cell lists filed (ini_divide and divide; the moving objects'
    /// boundary particles again where they move).
    pub(crate) fn file_lists(&mut self) -> Result<()> {
        let (c, io) = (&mut self.c, &mut self.io);
        linklist::ini_divide(&mut c.cells, 2);
        let (nbp1, np) = (c.phys.nbp1, c.phys.np);
        linklist::divide(&mut c.cells, &c.part, &c.kern, &c.clock, io, nbp1, np, 2)?;
        if c.moving.iopt_movingObject == 1 {
            linklist::recover_list(&mut c.cells);
            let (nbfp1, nb) = (c.moving.nbfp1, c.phys.nb);
            linklist::divide(&mut c.cells, &c.part, &c.kern, &c.clock, io, nbfp1, nb, 1)?;
        }
        Ok(())
    }

    /// Lists, pair sweep and `correct`: the rates at the current state (the
    /// block each half step of every scheme starts with).
    pub fn rates(&mut self) -> Result<()> {
        self.lists()?;
        self.interact()?;
        self.correct();
        Ok(())
    }

    /// The start of the predictor-corrector and symplectic steps (plain and
    /// conservative): dt2, the banner, the rates, and the first time-step
    /// estimate ddt_p.
    pub fn predictor_rates(&mut self) -> Result<()> {
        self.c.clock.dt2 = 0.5 * self.c.clock.dt;
        self.step_banner()?;
        self.rates()?;
        if self.c.clock.ivar_dt == 1 {
            self.variable_time_step();
            self.ddt_p = self.c.clock.dt_new;
        }
        Ok(())
    }

    /// The second time-step estimate ddt_c and the dt of the next step,
    /// the smaller of the two.
    pub fn corrector_dt(&mut self) {
        if self.c.clock.ivar_dt == 1 {
            self.variable_time_step();
            self.ddt_c = self.c.clock.dt_new;
            self.c.clock.dt = fmin(self.ddt_p, self.ddt_c);
        }
    }

    /// The "In step" line printed when time/1000 is a whole number (in
    /// practice at time 0).
    pub fn step_banner(&mut self) -> Result<()> {
        let t = self.c.clock.time * 1.0 / 1000.0;
        if t == int32(t) as f32 {
            let (time, itime) = (self.c.clock.time, self.c.clock.itime);
            self.io.both(&[
                Item::S("In step:   time = "),
                Item::R4(time),
                Item::S(" itime = "),
                Item::I(itime),
            ])?;
        }
        Ok(())
    }

    /// Port of step_predictor_corrector_2D.
    pub fn step_predictor_corrector(&mut self) -> Result<()> {
        // Predictor.
        self.predictor_rates()?;

        let dbc = self.opt.bc == crate::solver::parameters::Boundary::Dalrymple;
        let c = &mut self.c;
        super::marching::save_old(c, false, !self.par.fast);

        let eos = Eos::of(c, self.opt.eos);
        let fluid = c.phys.nbp1 as usize..c.phys.np as usize + 1;
        half_density(c, fluid.clone(), false, &eos, &self.par);

        // iDBC is set only for the dynamic boundary. With any other
        // boundary the original passes on a local it never assigns; in the
        // reference build that slot holds 0, so 0 reproduces its outputs.
        let mut iDBC = 0;
        if dbc {
            c.clock.nstep_DBC += 1;
            iDBC = 0;
            if c.clock.nstep_DBC % c.clock.ndt_DBCPerform == 0 {
                half_density(c, 1..c.phys.nb as usize + 1, true, &eos, &self.par);
                iDBC = 1;
                c.clock.nstep_DBC = 0;
            }
        }

        half_motion(&mut c.part, c.clock.dt2, fluid.clone(), &self.par);

        self.movingObjects(0)?;

        // Corrector.
        self.rates()?;

        self.corrector_dt();

        let c = &mut self.c;
        let walls = 1..c.phys.nb as usize + 1;
        let par = &self.par;
        half_density_only(
            &mut c.part,
            (c.clock.dt2, c.phys.rho0),
            fluid.clone(),
            false,
            par,
        );
        if iDBC == 1 {
            half_density_only(
                &mut c.part,
                (c.clock.dt2, c.phys.rho0),
                walls.clone(),
                true,
                par,
            );
        }
        half_motion(&mut c.part, c.clock.dt2, fluid.clone(), par);

        extrapolate_density(c, fluid.clone(), false, &eos, par);
        if iDBC == 1 {
            extrapolate_density(c, walls, true, &eos, par);
        }
        extrapolate_motion(&mut c.part, fluid, par);

        self.movingObjects(1)?;
        Ok(())
    }
}

// The particle loops of the time stepping, each over a range of particles
// with the arrays taken as slices first: indexed through Common, every
// element reloaded each array's address (the compiler cannot tell the
// arrays from the struct holding them), and the loops ran unvectorised.
// Each element gets the original's operations in its order.

/// `rho`, or rho0 where `clamp` (the dynamic boundary's walls) and `rho`
/// is below it.
#[inline(always)]
pub fn floor(rho: f32, clamp: bool, rho0: f32) -> f32 {
    if clamp && rho < rho0 {
        rho0
    } else {
        rho
    }
}

/// The end of every density update: the new density `rho` ([`floor`]ed
/// when `clamp`), then pVol = pm / rhop and the equation of state at the
/// thermal energy `te`: (rhop, pVol, p, cs).
#[inline(always)]
pub fn settle(
    rho: f32,
    clamp: bool,
    rho0: f32,
    pm: f32,
    te: f32,
    eos: &Eos,
) -> (f32, f32, f32, f32) {
    let rho = floor(rho, clamp, rho0);
    let (p, cs) = eos.eval(rho, te);
    (rho, pm / rho, p, cs)
}

/// The arrays of every density update as slices: those it writes
/// (rhop, pVol, TEp, p, cs) and those it reads.
pub struct Density<'a> {
    pub rhop: &'a mut [f32],
    pub pVol: &'a mut [f32],
    pub TEp: &'a mut [f32],
    pub p: &'a mut [f32],
    pub cs: &'a mut [f32],
    pub rhoo: &'a [f32],
    pub rdot: &'a [f32],
    pub pm: &'a [f32],
    pub TEo: &'a [f32],
    pub TEdot: &'a [f32],
}

impl<'a> Density<'a> {
    pub fn of<X: Real>(c: &'a mut Common<X>) -> Self {
        Density {
            rhop: &mut c.part.rhop,
            pVol: &mut c.filter.pVol,
            TEp: &mut c.part.TEp,
            p: &mut c.part.p,
            cs: &mut c.part.cs,
            rhoo: &c.part.rhoo,
            rdot: &c.part.rdot,
            pm: &c.part.pm,
            TEo: &c.part.TEo,
            TEdot: &c.part.TEdot,
        }
    }
}

/// `rhop = rhoo + dt2 rdot` (at least rho0 when `clamp`: the dynamic
/// boundary's walls), `pVol = pm / rhop`, `TEp = TEo + dt2 TEdot`, then
/// the equation of state: the predictor of the predictor-corrector and the
/// first half of the symplectic step.
pub fn half_density<X: Real>(
    c: &mut Common<X>,
    r: Range<usize>,
    clamp: bool,
    eos: &Eos,
    par: &Par,
) {
    let (dt2, rho0) = (c.clock.dt2, c.phys.rho0);
    let Density {
        rhop,
        pVol,
        TEp,
        p,
        cs,
        rhoo,
        rdot,
        pm,
        TEo,
        TEdot,
    } = Density::of(c);
    crate::par_slices!(par, r, mut [rhop, pVol, TEp, p, cs], [rhoo, rdot, pm, TEo, TEdot], {
        for i in 0..rhop.len() {
            TEp[i] = TEo[i] + dt2 * TEdot[i];
            (rhop[i], pVol[i], p[i], cs[i]) =
                settle(rhoo[i] + dt2 * rdot[i], clamp, rho0, pm[i], TEp[i], eos);
        }
    });
}

/// [`half_density`] without pVol and the equation of state (the
/// corrector's first pass).
pub fn half_density_only<X: Real>(
    part: &mut Particles<X>,
    (dt2, rho0): (f32, f32),
    r: Range<usize>,
    clamp: bool,
    par: &Par,
) {
    let (rhop, TEp) = (&mut *part.rhop, &mut *part.TEp);
    let (rhoo, rdot, TEo, TEdot) = (&*part.rhoo, &*part.rdot, &*part.TEo, &*part.TEdot);
    crate::par_slices!(par, r, mut [rhop, TEp], [rhoo, rdot, TEo, TEdot], {
        for i in 0..rhop.len() {
            rhop[i] = floor(rhoo[i] + dt2 * rdot[i], clamp, rho0);
            TEp[i] = TEo[i] + dt2 * TEdot[i];
        }
    });
}

/// `xp = xo + dt2 xdot` (and z), `up = uo + dt2 udot` (and w).
pub fn half_motion<X: Real>(part: &mut Particles<X>, dt2: f32, r: Range<usize>, par: &Par) {
    let (xp, zp, up, wp) = (&mut *part.xp, &mut *part.zp, &mut *part.up, &mut *part.wp);
    let (xo, zo, xdot, zdot) = (&*part.xo, &*part.zo, &*part.xdot, &*part.zdot);
    let (uo, wo, udot, wdot) = (&*part.uo, &*part.wo, &*part.udot, &*part.wdot);
    crate::par_slices!(par, r, mut [xp, zp, up, wp], [xo, zo, xdot, zdot, uo, wo, udot, wdot], {
        for i in 0..xp.len() {
            xp[i] = xo[i] + X::w(dt2 * xdot[i]);
            zp[i] = zo[i] + X::w(dt2 * zdot[i]);
            up[i] = uo[i] + dt2 * udot[i];
            wp[i] = wo[i] + dt2 * wdot[i];
        }
    });
}

/// The corrector's end: `rhop = 2 rhop - rhoo` (at least rho0 when
/// `clamp`), `pVol`, `TEp = 2 TEp - TEo`, the equation of state.
fn extrapolate_density<X: Real>(
    c: &mut Common<X>,
    r: Range<usize>,
    clamp: bool,
    eos: &Eos,
    par: &Par,
) {
    let rho0 = c.phys.rho0;
    let Density {
        rhop,
        pVol,
        TEp,
        p,
        cs,
        rhoo,
        pm,
        TEo,
        ..
    } = Density::of(c);
    crate::par_slices!(par, r, mut [rhop, pVol, TEp, p, cs], [rhoo, pm, TEo], {
        for i in 0..rhop.len() {
            TEp[i] = 2.0 * TEp[i] - TEo[i];
            (rhop[i], pVol[i], p[i], cs[i]) =
                settle(2.0 * rhop[i] - rhoo[i], clamp, rho0, pm[i], TEp[i], eos);
        }
    });
}

/// The corrector's end: `xp = 2 xp - xo` (and z, u, w).
fn extrapolate_motion<X: Real>(part: &mut Particles<X>, r: Range<usize>, par: &Par) {
    let (xp, zp, up, wp) = (&mut *part.xp, &mut *part.zp, &mut *part.up, &mut *part.wp);
    let (xo, zo, uo, wo) = (&*part.xo, &*part.zo, &*part.uo, &*part.wo);
    crate::par_slices!(par, r, mut [xp, zp, up, wp], [xo, zo, uo, wo], {
        for i in 0..xp.len() {
            xp[i] = X::w(2.0) * xp[i] - xo[i];
            zp[i] = X::w(2.0) * zp[i] - zo[i];
            up[i] = 2.0 * up[i] - uo[i];
            wp[i] = 2.0 * wp[i] - wo[i];
        }
    });
}

/// The start-of-step copies of the predictor-corrector and symplectic
/// schemes (xo = xp, ..., for particles nstart..np; `conservative`: the
/// volume-weighted conserved variables too), array by array (a single loop
/// over all the arrays at once was several times slower).
///
/// `keep_po`: whether p is kept in po. Nothing reads po (the original
/// keeps it and never reads it back), so fast mode leaves it out and its
/// array is never written (4 bytes a particle); the faithful mode keeps it.
pub fn save_old<X: Real>(c: &mut Common<X>, conservative: bool, keep_po: bool) {
    let (lo, hi) = (c.bp.nstart.max(1) as usize, c.phys.np as usize);
    if hi < lo {
        return;
    }
    let r = lo..hi + 1;
    macro_rules! keep {
        ($($gn:ident . $now:ident => $go:ident . $old:ident),+) => {
            $( (*c.$go.$old)[r.clone()].copy_from_slice(&(*c.$gn.$now)[r.clone()]); )+
        };
    }
    keep!(part.xp => part.xo, part.zp => part.zo, part.up => part.uo, part.wp => part.wo);
    if keep_po {
        keep!(part.p => part.po);
    }
    keep!(part.rhop => part.rhoo, part.TEp => part.TEo);
    if conservative {
        keep!(filter.pVol => cons.Volo, cons.Volrho => cons.Volrhoo, cons.Volrhou => cons.Volrhouo, cons.Volrhow => cons.Volrhowo, cons.VolTotalE => cons.VolTotalEo);
    }
}
