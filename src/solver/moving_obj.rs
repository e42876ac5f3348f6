//! Moving objects: movingObjects_2D and the routines it calls
//! (movingGate_2D, movingPaddle_2D, movingWedge_2D, rigid_body_motion_2D),
//! plus updateNormals_2D for the repulsive-force boundary, and the sampled
//! piston of the AAU flume ([`SampledPaddle`]).

use super::common::{BoundaryNormals, Cells, Clock, Kern, Moving, Particles, Physics, RigidBodies};
use super::real::Real;
use super::Sph;
use crate::error::Result;
use crate::flume::series::PaddleSeries;
use crate::fortran::intrinsics::fmin;
use std::io::Write as _;

/// A piston driven by a sampled position series (paddle type 3 with a
/// `position-series` file, as `sphysics flume build` writes): an addition to
/// the original, which knows only the (time, x, u) table.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SampledPaddle {
    /// The positions and their central-difference velocities.
    pub series: PaddleSeries,
    /// Whether the run has said that the series has ended.
    pub told_end: bool,
}

impl SampledPaddle {
    pub fn new(series: PaddleSeries) -> Self {
        SampledPaddle {
            series,
            told_end: false,
        }
    }
}

/// movingPaddle, a piston (i_paddleType 1): one frequency, or with several
/// the two of the current interval blended by tanh around their change.
fn piston<X: Real>(
    part: &mut Particles<X>,
    moving: &mut Moving,
    time: f32,
    pi: f32,
    (ini, end): (usize, usize),
) {
    let iw = moving.ind_wm as usize;
    if time > (moving.twinitial[iw] + moving.twinitial[iw + 1]) * 0.5 {
        moving.ind_wm += 1;
        moving.ind1_wm = moving.ind_wm + 1;
    }
    let iw = moving.ind_wm as usize;
    let iw1 = moving.ind1_wm as usize;
    if moving.Nfreq > 1 {
        for i in ini..=end {
            let t_w = time - moving.twinitial[iw];
            let x = moving.xp_ini[i]
                + 0.5
                    * (moving.A_wavemaker[iw]
                        * (1.0 - t_w.tanh())
                        * (2.0 * pi * t_w / moving.Period[iw]).sin()
                        + moving.A_wavemaker[iw1]
                            * (1.0 + t_w.tanh())
                            * (2.0 * pi * (time - moving.twinitial[iw1]) / moving.Period[iw1])
                                .sin());
            part.xp[i] = X::w(x);
            part.up[i] = 0.5
                * 2.0
                * pi
                * ((moving.A_wavemaker[iw] / moving.Period[iw])
                    * (1.0 - t_w.tanh())
                    * (2.0 * pi * t_w / moving.Period[iw]).cos()
                    + (moving.A_wavemaker[iw1] / moving.Period[iw1])
                        * (1.0 + t_w.tanh())
                        * (2.0 * pi * (time - moving.twinitial[iw1]) / moving.Period[iw1]).cos());
        }
    } else {
        let wave_freq = 2.0 * pi / moving.Period[1];
        for i in ini..=end {
            part.xp[i] = X::w(moving.xp_ini[i] + moving.A_wavemaker[1] * (wave_freq * time).sin());
            part.up[i] = wave_freq * moving.A_wavemaker[1] * (wave_freq * time).cos();
        }
    }
}

/// movingPaddle, a piston-flap (i_paddleType 2): hinged below the still
/// water, its stroke growing with height.
fn piston_flap<X: Real>(
    part: &mut Particles<X>,
    moving: &Moving,
    time: f32,
    pi: f32,
    (ini, end): (usize, usize),
) {
    let t = time;
    let t_factor = 1.0f32;
    let wave_freq = 2.0 * pi / moving.Period[1];
    for i in ini..=end {
        // zp is REAL(kind_XZ): the height factor is computed in X.
        let z_factor = (X::w(1.0)
            + (part.zp[i] - X::w(moving.paddle_SWL))
                / X::w(moving.paddle_SWL + moving.flap_length))
        .r4();
        part.xp[i] = X::w(
            moving.X_PaddleCentre
                + z_factor * t_factor * 0.5 * moving.stroke * (wave_freq * t).cos(),
        );
        part.up[i] = -wave_freq * z_factor * t_factor * 0.5 * moving.stroke * (wave_freq * t).sin();
    }
}

/// movingPaddle, a prescribed piston (i_paddleType 3) from the paddle
/// table: linear between its records.
fn paddle_table<X: Real>(
    part: &mut Particles<X>,
    moving: &Moving,
    time: f32,
    (ini, end): (usize, usize),
) {
    let t = time;
    for i in 2..=moving.n_paddleData.max(0) as usize {
        if t > moving.time_paddle[i - 1] && t <= moving.time_paddle[i] {
            let t_factor = (t - moving.time_paddle[i - 1])
                / (moving.time_paddle[i] - moving.time_paddle[i - 1]);
            for ii in ini..=end {
                part.xp[ii] = X::w(
                    moving.x_paddle[i - 1]
                        + t_factor * (moving.x_paddle[i] - moving.x_paddle[i - 1]),
                );
                part.up[ii] = moving.u_paddle[i - 1]
                    + t_factor * (moving.u_paddle[i] - moving.u_paddle[i - 1]);
            }
        }
    }
}

/// rigid_body_motion_2D for body k: the sums of its particles'
/// accelerations (linear and about its centre), its body forces and the
/// parts not taken by friction, then the accelerations per unit mass and
/// inertia. The x force of its particles, for the unused total.
fn body_forces<X: Real>(
    rigid: &mut RigidBodies<X>,
    part: &Particles<X>,
    phys: &Physics,
    k: usize,
    (first, i_end): (usize, usize),
) -> f32 {
    let mut BodyForce_x_total = 0f32;
    rigid.OmegaYdot[k] = 0.0;
    for i in first..=i_end {
        rigid.BigUdot[k] += part.ax[i];
        rigid.BigWdot[k] += part.az[i];
        rigid.OmegaYdot[k] = (X::w(rigid.OmegaYdot[k])
            + (rigid.zp_minus_R0[i] * X::w(part.ax[i]) - rigid.xp_minus_R0[i] * X::w(part.az[i])))
        .r4();
    }

    rigid.BodyForce_x = 0.0;
    rigid.BodyForce_z = 0.0;
    for i in first..=i_end {
        if part.xp[i] < rigid.Box_XC[k] {
            rigid.BodyForce_x += part.ax[i];
        }
        rigid.BodyForce_z += part.az[i];
        BodyForce_x_total += part.ax[i];
    }
    rigid.BodyForce_x += rigid.bigMass[k] * phys.grx;
    rigid.BodyForce_z += rigid.bigMass[k] * phys.grz;

    rigid.BigUdot[k] += rigid.bigMass[k] * phys.grx;
    rigid.BigWdot[k] += rigid.bigMass[k] * phys.grz;

    if rigid.nb_inFriction[k] > 0 {
        let n = rigid.nb_inFriction[k] as f32;
        rigid.X_nonFriction[k] = (rigid.BigUdot[k] - rigid.X_Friction[k]) / n;
        rigid.Z_nonFriction[k] = (rigid.BigWdot[k] - rigid.Z_Friction[k]) / n;
    } else {
        rigid.X_nonFriction[k] =
            rigid.BigUdot[k] + rigid.bigMass[k] * phys.grx - rigid.X_Friction[k];
        rigid.Z_nonFriction[k] =
            rigid.BigWdot[k] + rigid.bigMass[k] * phys.grz - rigid.Z_Friction[k];
    }

    rigid.BigUdot[k] /= rigid.bigMass[k];
    rigid.BigWdot[k] /= rigid.bigMass[k];
    rigid.OmegaYdot[k] /= rigid.bigInertiaYY[k];

    BodyForce_x_total
}

/// rigid_body_motion_2D for body k: its centre, velocity and rotation one
/// half step on (the centre wrapped round when periodic in X).
fn advance_body<X: Real>(rigid: &mut RigidBodies<X>, cells: &Cells, dt2: f32, k: usize) {
    rigid.Box_XC[k] = rigid.Box_XC_old[k] + X::w(dt2 * rigid.bigU[k]);
    rigid.Box_ZC[k] = rigid.Box_ZC_old[k] + X::w(dt2 * rigid.bigW[k]);
    rigid.bigU[k] = rigid.bigU_old[k] + dt2 * rigid.BigUdot[k];
    rigid.bigW[k] = rigid.bigW_old[k] + dt2 * rigid.BigWdot[k];
    rigid.bigOmegaY[k] = rigid.bigOmegaY_old[k] + dt2 * rigid.OmegaYdot[k];

    if cells.i_periodicOBs[0] == 1 {
        if rigid.Box_XC[k] > X::w(cells.xmax_container) {
            let dxp_dble1 = rigid.Box_XC[k].dble() - cells.xmax_container_double;
            rigid.Box_XC[k] = X::w((dxp_dble1 + cells.xmin_container_double) as f32);
        } else if rigid.Box_XC[k] < X::w(cells.xmin_container) {
            let dxp_dble1 = cells.xmin_container_double - rigid.Box_XC[k].dble();
            rigid.Box_XC[k] = X::w((cells.xmax_container_double - dxp_dble1) as f32);
        }
    }
}

/// rigid_body_motion_2D for body k: its particles moved one half step and
/// given the body's rigid motion about its new centre.
fn move_body_particles<X: Real>(
    part: &mut Particles<X>,
    rigid: &mut RigidBodies<X>,
    cells: &Cells,
    dt2: f32,
    k: usize,
    (first, i_end): (usize, usize),
) {
    for i in first..=i_end {
        part.xdot[i] = part.up[i];
        part.zdot[i] = part.wp[i];
        part.xp[i] += X::w(dt2 * part.xdot[i]);
        part.zp[i] += X::w(dt2 * part.zdot[i]);
        rigid.xp_minus_R0[i] = part.xp[i] - rigid.Box_XC[k];
        rigid.zp_minus_R0[i] = part.zp[i] - rigid.Box_ZC[k];
        if cells.i_periodicOBs[0] == 1 {
            if rigid.xp_minus_R0[i] > X::w(0.5 * cells.vlx) {
                let dxp_dble1 = cells.xmax_container_double - part.xp[i].dble();
                let dxp_dble2 = rigid.Box_XC[k].dble() - cells.xmin_container_double;
                rigid.xp_minus_R0[i] = X::w(-((dxp_dble1 + dxp_dble2) as f32));
            }
            if -rigid.xp_minus_R0[i] > X::w(0.5 * cells.vlx) {
                let dxp_dble1 = part.xp[i].dble() - cells.xmin_container_double;
                let dxp_dble2 = cells.xmax_container_double - rigid.Box_XC[k].dble();
                rigid.xp_minus_R0[i] = X::w((dxp_dble1 + dxp_dble2) as f32);
            }
        }
        part.up[i] = (X::w(rigid.bigU[k]) + X::w(rigid.bigOmegaY[k]) * rigid.zp_minus_R0[i]).r4();
        part.wp[i] = (X::w(rigid.bigW[k]) - X::w(rigid.bigOmegaY[k]) * rigid.xp_minus_R0[i]).r4();
    }
}

/// Port of movingGate: the gate particles move with (VXgate, VZgate)
/// from time tgate on, not above the initial top of the domain.
pub fn movingGate<X: Real>(part: &mut Particles<X>, moving: &Moving, clock: &Clock, cells: &Cells) {
    for i in moving.ngate_ini.max(1) as usize..=moving.ngate_end.max(0) as usize {
        if clock.time >= clock.tgate {
            part.xp[i] += X::w(moving.VXgate * clock.dt);
            part.zp[i] = fmin(
                part.zp[i] + X::w(moving.VZgate * clock.dt),
                X::w(cells.zmax_ini),
            );
            part.up[i] = moving.VXgate;
            part.wp[i] = moving.VZgate;
        }
    }
}

/// movingPaddle, a sampled paddle series: linear between samples, held
/// at the last position (at rest) after the last sample, which is said
/// once on stderr. The series gives the first paddle particle's x; the
/// others keep their start's offset from it (`xp_ini`), so the dynamic
/// boundary's staggered layer half a spacing in front stays there (the
/// original's table, [`paddle_table`], puts every particle at the table's
/// x, and that layer jumped back onto the other at the first step,
/// leaving the water a gap to fall into). A single layer's offsets are 0,
/// and its positions the series' own.
fn sampled_paddle_moves<X: Real>(
    sampled_paddle: &mut Option<SampledPaddle>,
    part: &mut Particles<X>,
    moving: &Moving,
    clock: &Clock,
    (ini, end): (usize, usize),
) {
    if let Some(sp) = sampled_paddle.as_mut() {
        let st = sp.series.at(clock.time as f64);
        for ii in ini..=end {
            let offset = moving.xp_ini[ii] - moving.xp_ini[ini];
            part.xp[ii] = X::of_f64(st.x + offset as f64);
            part.up[ii] = st.u as f32;
        }
        if st.past_end && !sp.told_end {
            sp.told_end = true;
            let n = sp.series.len();
            // A closed or full stderr must not stop the run.
            let _ = writeln!(
                std::io::stderr(),
                "sphysics2d: the paddle series ended at t = {} s ({} samples); \
                 from t = {} s the paddle holds its last position x = {} m",
                sp.series.time[n - 1],
                n,
                clock.time,
                st.x
            );
        }
    }
}

/// Port of movingWedge: the Raichlen wedge slides down the slope
/// following the measured positions (linear in time between them).
pub fn movingWedge<X: Real>(
    part: &mut Particles<X>,
    moving: &Moving,
    clock: &Clock,
    phys: &Physics,
) {
    let t = clock.time;
    let nbf = moving.nbf as usize;
    for i in 2..=moving.i_RBend.max(0) as usize {
        if t > moving.RBtime[i - 1] && t <= moving.RBtime[i] {
            let t_factor = (t - moving.RBtime[i - 1]) / (moving.RBtime[i] - moving.RBtime[i - 1]);
            for iip in moving.nbfp1.max(1) as usize..=phys.nb.max(0) as usize {
                let xp_old = part.xp[iip].r4();
                let zp_old = part.zp[iip].r4();
                part.xp[iip] = X::w(
                    moving.xp_Wedge_initial[iip - nbf]
                        - moving.RBxpos[i - 1]
                        - t_factor * (moving.RBxpos[i] - moving.RBxpos[i - 1]),
                );
                part.zp[iip] = X::w(moving.zp_Wedge_initial[iip - nbf])
                    - (X::w(moving.xp_Wedge_initial[iip - nbf]) - part.xp[iip])
                        * X::w(moving.bslope);
                part.up[iip] = ((part.xp[iip] - X::w(xp_old)) / X::w(clock.dt)).r4();
                part.wp[iip] = ((part.zp[iip] - X::w(zp_old)) / X::w(clock.dt)).r4();
            }
        }
    }
}

/// Boundary particle i's position and the points before and after it
/// along its chain, (xp_previous, zp_previous, xp_next, zp_next): its two
/// neighbours, or at an end of the chain (i its own neighbour) the other
/// neighbour mirrored through i.
#[inline]
fn chain_neighbours<X: Real>(
    bp: &BoundaryNormals,
    part: &Particles<X>,
    i: usize,
) -> (f32, f32, [f32; 4]) {
    let xp_i = part.xp[i].r4();
    let zp_i = part.zp[i].r4();
    let iminus1_neighbour = bp.iBP_Pointer_Info[i][2] as usize;
    let iplus1_neighbour = bp.iBP_Pointer_Info[i][3] as usize;
    let xp_BP_iminus1 = part.xp[iminus1_neighbour].r4();
    let zp_BP_iminus1 = part.zp[iminus1_neighbour].r4();
    let xp_BP_iplus1 = part.xp[iplus1_neighbour].r4();
    let zp_BP_iplus1 = part.zp[iplus1_neighbour].r4();

    let (xp_previous, zp_previous, xp_next, zp_next);
    if i == iminus1_neighbour {
        xp_previous = xp_i - (xp_BP_iplus1 - xp_i);
        zp_previous = zp_i - (zp_BP_iplus1 - zp_i);
        xp_next = xp_BP_iplus1;
        zp_next = zp_BP_iplus1;
    } else if i == iplus1_neighbour {
        xp_previous = xp_BP_iminus1;
        zp_previous = zp_BP_iminus1;
        xp_next = xp_i + (xp_i - xp_BP_iminus1);
        zp_next = zp_i + (zp_i - zp_BP_iminus1);
    } else {
        xp_previous = xp_BP_iminus1;
        zp_previous = zp_BP_iminus1;
        xp_next = xp_BP_iplus1;
        zp_next = zp_BP_iplus1;
    }
    (xp_i, zp_i, [xp_previous, zp_previous, xp_next, zp_next])
}

/// Port of updateNormals_2D: normals, tangents and spacings of boundary
/// particles i_start..=i_stop from their neighbours.
pub fn updateNormals_2D<X: Real>(
    bp: &mut BoundaryNormals,
    part: &Particles<X>,
    cells: &Cells,
    moving: &Moving,
    kern: &Kern,
    i_start: i32,
    i_stop: i32,
) {
    for i in i_start.max(1) as usize..=i_stop.max(0) as usize {
        let (xp_i, zp_i, [xp_previous, zp_previous, xp_next, zp_next]) =
            chain_neighbours(bp, part, i);

        let mut dxn_forward = xp_next - xp_i;
        let dzn_forward = zp_next - zp_i;
        let mut dxn_back = xp_i - xp_previous;
        let dzn_back = zp_i - zp_previous;

        if cells.i_periodicOBs[0] == 1 && i as i32 > moving.nbfm {
            let wrap = |mut drx_check: f32, xp_i_check: f32, xp_j_check: f32| -> f32 {
                if drx_check > kern.four_h {
                    let dxp_dble1 = (cells.xmax_container_double - xp_i_check as f64) as f32;
                    let dxp_dble2 = (xp_j_check as f64 - cells.xmin_container_double) as f32;
                    drx_check = -(dxp_dble1 + dxp_dble2);
                }
                if -drx_check > kern.four_h {
                    let dxp_dble1 = (xp_i_check as f64 - cells.xmin_container_double) as f32;
                    let dxp_dble2 = (cells.xmax_container_double - xp_j_check as f64) as f32;
                    drx_check = dxp_dble1 + dxp_dble2;
                }
                drx_check
            };
            dxn_forward = wrap(dxn_forward, xp_next, xp_i);
            dxn_back = wrap(dxn_back, xp_i, xp_previous);
        }

        let rbn_back = (dxn_back * dxn_back + dzn_back * dzn_back).sqrt();
        let rbn_forward = (dxn_forward * dxn_forward + dzn_forward * dzn_forward).sqrt();
        let dzn = dzn_forward + dzn_back;
        let dxn = dxn_forward + dxn_back;
        let rb = dxn * dxn + dzn * dzn;
        bp.xnb[i] = -dzn / rb.sqrt();
        bp.znb[i] = dxn / rb.sqrt();
        bp.xtb[i] = bp.znb[i];
        bp.ztb[i] = -bp.xnb[i];
        bp.deltaptb[i][0] = if rbn_back.abs() > 0.0 {
            rbn_back
        } else {
            kern.h * 1.0e-3
        };
        bp.deltaptb[i][1] = if rbn_forward.abs() > 0.0 {
            rbn_forward
        } else {
            kern.h * 1.0e-3
        };
    }
}

impl<X: Real> Sph<X> {
    /// Port of movingObjects: the prescribed motions at the end of a step
    /// (i_midPoint > 0), the floating bodies at both half steps.
    pub fn movingObjects(&mut self, i_midPoint: i32) -> Result<()> {
        if i_midPoint > 0 {
            if self.c.moving.iopt_gate == 1 {
                let c = &mut self.c;
                movingGate(&mut c.part, &c.moving, &c.clock, &c.cells);
            }
            if self.c.moving.iopt_wavemaker == 1 {
                self.movingPaddle(0);
            }
            if self.c.moving.iopt_RaichlenWedge == 1 {
                let c = &mut self.c;
                movingWedge(&mut c.part, &c.moving, &c.clock, &c.phys);
            }
        }
        if self.opt.floating_bodies && self.c.clock.itime > 0 {
            self.rigid_body_motion(i_midPoint);
        }
        Ok(())
    }

    /// Port of movingPaddle: piston (1), piston-flap (2) or prescribed
    /// piston motion (3) of the wavemaker particles.
    pub fn movingPaddle(&mut self, _i_half_dt: i32) {
        let c = &mut self.c;
        let range = (
            c.moving.nwavemaker_ini.max(1) as usize,
            c.moving.nwavemaker_end.max(0) as usize,
        );
        let (time, pi) = (c.clock.time, c.kern.pi);
        match c.moving.i_paddleType {
            1 => piston(&mut c.part, &mut c.moving, time, pi, range),
            2 => piston_flap(&mut c.part, &c.moving, time, pi, range),
            3 if self.sampled_paddle.is_some() => sampled_paddle_moves(
                &mut self.sampled_paddle,
                &mut c.part,
                &c.moving,
                &c.clock,
                range,
            ),
            3 => paddle_table(&mut c.part, &c.moving, time, range),
            _ => {}
        }
        if self.opt.bc == crate::solver::parameters::Boundary::Monaghan {
            let c = &mut self.c;
            let (nbfp1, nb) = (c.moving.nbfp1, c.phys.nb);
            updateNormals_2D(&mut c.bp, &c.part, &c.cells, &c.moving, &c.kern, nbfp1, nb);
        }
    }

    /// Port of rigid_body_motion_2D: the floating bodies move as rigid
    /// bodies under the summed forces of their particles (half step dt2).
    /// Also the port of rigid_body_motion_Conservative_2D, which computes the
    /// same and differs only in diagnostic prints gated on itime >= 10^9.
    pub fn rigid_body_motion(&mut self, _i_midPoint: i32) {
        let c = &mut self.c;
        let mut BodyForce_x_total = 0f32;
        let dt2 = c.clock.dt2;
        for k in 1..=c.rigid.num_FB as usize {
            c.rigid.bigU_old[k] = c.rigid.bigU[k];
            c.rigid.bigW_old[k] = c.rigid.bigW[k];
            c.rigid.Box_XC_old[k] = c.rigid.Box_XC[k];
            c.rigid.Box_ZC_old[k] = c.rigid.Box_ZC[k];
            c.rigid.bigOmegaY_old[k] = c.rigid.bigOmegaY[k];

            let i_start = if k == 1 {
                (c.moving.nbfm + 1) as usize
            } else {
                (c.rigid.nb_FB[k - 1] + 1) as usize
            };
            let i_end = c.rigid.nb_FB[k].max(0) as usize;
            let range = (i_start.max(1), i_end);
            BodyForce_x_total += body_forces(&mut c.rigid, &c.part, &c.phys, k, range);
            advance_body(&mut c.rigid, &c.cells, dt2, k);
            move_body_particles(&mut c.part, &mut c.rigid, &c.cells, dt2, k, range);
        }
        let _ = BodyForce_x_total;
        if self.opt.bc == crate::solver::parameters::Boundary::Monaghan {
            let c = &mut self.c;
            let (nbfm, nb) = (c.moving.nbfm, c.phys.nb);
            updateNormals_2D(
                &mut c.bp,
                &c.part,
                &c.cells,
                &c.moving,
                &c.kern,
                nbfm + 1,
                nb,
            );
        }
    }
}
