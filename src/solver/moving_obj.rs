//! Moving objects: movingObjects_2D and the routines it calls
//! (movingGate_2D, movingPaddle_2D, movingWedge_2D, rigid_body_motion_2D),
//! plus updateNormals_2D for the repulsive-force boundary, and the sampled
//! piston of the AAU flume ([`SampledPaddle`]).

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

impl<X: Real> Sph<X> {
    /// Port of movingObjects: the prescribed motions at the end of a step
    /// (i_midPoint > 0), the floating bodies at both half steps.
    pub fn movingObjects(&mut self, i_midPoint: i32) -> Result<()> {
        if i_midPoint > 0 {
            if self.c.moving.iopt_gate == 1 {
                self.movingGate();
            }
            if self.c.moving.iopt_wavemaker == 1 {
                self.movingPaddle(0);
            }
            if self.c.moving.iopt_RaichlenWedge == 1 {
                self.movingWedge();
            }
        }
        if self.opt.floating_bodies && self.c.clock.itime > 0 {
            self.rigid_body_motion(i_midPoint);
        }
        Ok(())
    }

    /// Port of movingGate: the gate particles move with (VXgate, VZgate)
    /// from time tgate on, not above the initial top of the domain.
    pub fn movingGate(&mut self) {
        let c = &mut self.c;
        for i in c.moving.ngate_ini.max(1) as usize..=c.moving.ngate_end.max(0) as usize {
            if c.clock.time >= c.clock.tgate {
                c.part.xp[i] += X::w(c.moving.VXgate * c.clock.dt);
                c.part.zp[i] = fmin(
                    c.part.zp[i] + X::w(c.moving.VZgate * c.clock.dt),
                    X::w(c.cells.zmax_ini),
                );
                c.part.up[i] = c.moving.VXgate;
                c.part.wp[i] = c.moving.VZgate;
            }
        }
    }

    /// Port of movingPaddle: piston (1), piston-flap (2) or prescribed
    /// piston motion (3) of the wavemaker particles.
    pub fn movingPaddle(&mut self, _i_half_dt: i32) {
        let c = &mut self.c;
        let (ini, end) = (
            c.moving.nwavemaker_ini.max(1) as usize,
            c.moving.nwavemaker_end.max(0) as usize,
        );
        if c.moving.i_paddleType == 1 {
            let iw = c.moving.ind_wm as usize;
            if c.clock.time > (c.moving.twinitial[iw] + c.moving.twinitial[iw + 1]) * 0.5 {
                c.moving.ind_wm += 1;
                c.moving.ind1_wm = c.moving.ind_wm + 1;
            }
            let iw = c.moving.ind_wm as usize;
            let iw1 = c.moving.ind1_wm as usize;
            let pi = c.kern.pi;
            let time = c.clock.time;
            if c.moving.Nfreq > 1 {
                for i in ini..=end {
                    let t_w = time - c.moving.twinitial[iw];
                    let x = c.moving.xp_ini[i]
                        + 0.5
                            * (c.moving.A_wavemaker[iw]
                                * (1.0 - t_w.tanh())
                                * (2.0 * pi * t_w / c.moving.Period[iw]).sin()
                                + c.moving.A_wavemaker[iw1]
                                    * (1.0 + t_w.tanh())
                                    * (2.0 * pi * (time - c.moving.twinitial[iw1])
                                        / c.moving.Period[iw1])
                                        .sin());
                    c.part.xp[i] = X::w(x);
                    c.part.up[i] = 0.5
                        * 2.0
                        * pi
                        * ((c.moving.A_wavemaker[iw] / c.moving.Period[iw])
                            * (1.0 - t_w.tanh())
                            * (2.0 * pi * t_w / c.moving.Period[iw]).cos()
                            + (c.moving.A_wavemaker[iw1] / c.moving.Period[iw1])
                                * (1.0 + t_w.tanh())
                                * (2.0 * pi * (time - c.moving.twinitial[iw1])
                                    / c.moving.Period[iw1])
                                    .cos());
                }
            } else {
                let wave_freq = 2.0 * pi / c.moving.Period[1];
                for i in ini..=end {
                    c.part.xp[i] = X::w(
                        c.moving.xp_ini[i] + c.moving.A_wavemaker[1] * (wave_freq * time).sin(),
                    );
                    c.part.up[i] = wave_freq * c.moving.A_wavemaker[1] * (wave_freq * time).cos();
                }
            }
        } else if c.moving.i_paddleType == 2 {
            let t = c.clock.time;
            let t_factor = 1.0f32;
            let wave_freq = 2.0 * c.kern.pi / c.moving.Period[1];
            for i in ini..=end {
                // zp is REAL(kind_XZ): the height factor is computed in X.
                let z_factor = (X::w(1.0)
                    + (c.part.zp[i] - X::w(c.moving.paddle_SWL))
                        / X::w(c.moving.paddle_SWL + c.moving.flap_length))
                .r4();
                c.part.xp[i] = X::w(
                    c.moving.X_PaddleCentre
                        + z_factor * t_factor * 0.5 * c.moving.stroke * (wave_freq * t).cos(),
                );
                c.part.up[i] = -wave_freq
                    * z_factor
                    * t_factor
                    * 0.5
                    * c.moving.stroke
                    * (wave_freq * t).sin();
            }
        } else if c.moving.i_paddleType == 3 && self.sampled_paddle.is_some() {
            // the sampled series: linear between samples, held at the last
            // position (at rest) after the last sample
            if let Some(sp) = self.sampled_paddle.as_mut() {
                let st = sp.series.at(c.clock.time as f64);
                for ii in ini..=end {
                    c.part.xp[ii] = X::of_f64(st.x);
                    c.part.up[ii] = st.u as f32;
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
                        c.clock.time,
                        st.x
                    );
                }
            }
        } else if c.moving.i_paddleType == 3 {
            let t = c.clock.time;
            for i in 2..=c.moving.n_paddleData.max(0) as usize {
                if t > c.moving.time_paddle[i - 1] && t <= c.moving.time_paddle[i] {
                    let t_factor = (t - c.moving.time_paddle[i - 1])
                        / (c.moving.time_paddle[i] - c.moving.time_paddle[i - 1]);
                    for ii in ini..=end {
                        c.part.xp[ii] = X::w(
                            c.moving.x_paddle[i - 1]
                                + t_factor * (c.moving.x_paddle[i] - c.moving.x_paddle[i - 1]),
                        );
                        c.part.up[ii] = c.moving.u_paddle[i - 1]
                            + t_factor * (c.moving.u_paddle[i] - c.moving.u_paddle[i - 1]);
                    }
                }
            }
        }
        if self.opt.bc == crate::solver::parameters::Boundary::Monaghan {
            self.updateNormals_2D(self.c.moving.nbfp1, self.c.phys.nb);
        }
    }

    /// Port of movingWedge: the Raichlen wedge slides down the slope
    /// following the measured positions (linear in time between them).
    pub fn movingWedge(&mut self) {
        let c = &mut self.c;
        let t = c.clock.time;
        let nbf = c.moving.nbf as usize;
        for i in 2..=c.moving.i_RBend.max(0) as usize {
            if t > c.moving.RBtime[i - 1] && t <= c.moving.RBtime[i] {
                let t_factor =
                    (t - c.moving.RBtime[i - 1]) / (c.moving.RBtime[i] - c.moving.RBtime[i - 1]);
                for iip in c.moving.nbfp1.max(1) as usize..=c.phys.nb.max(0) as usize {
                    let xp_old = c.part.xp[iip].r4();
                    let zp_old = c.part.zp[iip].r4();
                    c.part.xp[iip] = X::w(
                        c.moving.xp_Wedge_initial[iip - nbf]
                            - c.moving.RBxpos[i - 1]
                            - t_factor * (c.moving.RBxpos[i] - c.moving.RBxpos[i - 1]),
                    );
                    c.part.zp[iip] = X::w(c.moving.zp_Wedge_initial[iip - nbf])
                        - (X::w(c.moving.xp_Wedge_initial[iip - nbf]) - c.part.xp[iip])
                            * X::w(c.moving.bslope);
                    c.part.up[iip] = ((c.part.xp[iip] - X::w(xp_old)) / X::w(c.clock.dt)).r4();
                    c.part.wp[iip] = ((c.part.zp[iip] - X::w(zp_old)) / X::w(c.clock.dt)).r4();
                }
            }
        }
    }

    /// Port of updateNormals_2D: normals, tangents and spacings of boundary
    /// particles i_start..=i_stop from their neighbours.
    pub fn updateNormals_2D(&mut self, i_start: i32, i_stop: i32) {
        let c = &mut self.c;
        for i in i_start.max(1) as usize..=i_stop.max(0) as usize {
            let xp_i = c.part.xp[i].r4();
            let zp_i = c.part.zp[i].r4();
            let iminus1_neighbour = c.bp.iBP_Pointer_Info[i][2] as usize;
            let iplus1_neighbour = c.bp.iBP_Pointer_Info[i][3] as usize;
            let xp_BP_iminus1 = c.part.xp[iminus1_neighbour].r4();
            let zp_BP_iminus1 = c.part.zp[iminus1_neighbour].r4();
            let xp_BP_iplus1 = c.part.xp[iplus1_neighbour].r4();
            let zp_BP_iplus1 = c.part.zp[iplus1_neighbour].r4();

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

            let mut dxn_forward = xp_next - xp_i;
            let dzn_forward = zp_next - zp_i;
            let mut dxn_back = xp_i - xp_previous;
            let dzn_back = zp_i - zp_previous;

            if c.cells.i_periodicOBs[0] == 1 && i as i32 > c.moving.nbfm {
                let wrap = |mut drx_check: f32, xp_i_check: f32, xp_j_check: f32| -> f32 {
                    if drx_check > c.kern.four_h {
                        let dxp_dble1 = (c.cells.xmax_container_double - xp_i_check as f64) as f32;
                        let dxp_dble2 = (xp_j_check as f64 - c.cells.xmin_container_double) as f32;
                        drx_check = -(dxp_dble1 + dxp_dble2);
                    }
                    if -drx_check > c.kern.four_h {
                        let dxp_dble1 = (xp_i_check as f64 - c.cells.xmin_container_double) as f32;
                        let dxp_dble2 = (c.cells.xmax_container_double - xp_j_check as f64) as f32;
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
            c.bp.xnb[i] = -dzn / rb.sqrt();
            c.bp.znb[i] = dxn / rb.sqrt();
            c.bp.xtb[i] = c.bp.znb[i];
            c.bp.ztb[i] = -c.bp.xnb[i];
            c.bp.deltaptb[i][0] = if rbn_back.abs() > 0.0 {
                rbn_back
            } else {
                c.kern.h * 1.0e-3
            };
            c.bp.deltaptb[i][1] = if rbn_forward.abs() > 0.0 {
                rbn_forward
            } else {
                c.kern.h * 1.0e-3
            };
        }
    }

    /// Port of rigid_body_motion_2D: the floating bodies move as rigid
    /// bodies under the summed forces of their particles (half step dt2).
    /// Also the port of rigid_body_motion_Conservative_2D, which computes the
    /// same and differs only in diagnostic prints gated on itime >= 10^9.
    pub fn rigid_body_motion(&mut self, _i_midPoint: i32) {
        let c = &mut self.c;
        let mut BodyForce_x_total = 0f32;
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

            c.rigid.OmegaYdot[k] = 0.0;
            for i in i_start.max(1)..=i_end {
                c.rigid.BigUdot[k] += c.part.ax[i];
                c.rigid.BigWdot[k] += c.part.az[i];
                c.rigid.OmegaYdot[k] = (X::w(c.rigid.OmegaYdot[k])
                    + (c.rigid.zp_minus_R0[i] * X::w(c.part.ax[i])
                        - c.rigid.xp_minus_R0[i] * X::w(c.part.az[i])))
                .r4();
            }

            c.rigid.BodyForce_x = 0.0;
            c.rigid.BodyForce_z = 0.0;
            for i in i_start.max(1)..=i_end {
                if c.part.xp[i] < c.rigid.Box_XC[k] {
                    c.rigid.BodyForce_x += c.part.ax[i];
                }
                c.rigid.BodyForce_z += c.part.az[i];
                BodyForce_x_total += c.part.ax[i];
            }
            c.rigid.BodyForce_x += c.rigid.bigMass[k] * c.phys.grx;
            c.rigid.BodyForce_z += c.rigid.bigMass[k] * c.phys.grz;

            c.rigid.BigUdot[k] += c.rigid.bigMass[k] * c.phys.grx;
            c.rigid.BigWdot[k] += c.rigid.bigMass[k] * c.phys.grz;

            if c.rigid.nb_inFriction[k] > 0 {
                let n = c.rigid.nb_inFriction[k] as f32;
                c.rigid.X_nonFriction[k] = (c.rigid.BigUdot[k] - c.rigid.X_Friction[k]) / n;
                c.rigid.Z_nonFriction[k] = (c.rigid.BigWdot[k] - c.rigid.Z_Friction[k]) / n;
            } else {
                c.rigid.X_nonFriction[k] =
                    c.rigid.BigUdot[k] + c.rigid.bigMass[k] * c.phys.grx - c.rigid.X_Friction[k];
                c.rigid.Z_nonFriction[k] =
                    c.rigid.BigWdot[k] + c.rigid.bigMass[k] * c.phys.grz - c.rigid.Z_Friction[k];
            }

            c.rigid.BigUdot[k] /= c.rigid.bigMass[k];
            c.rigid.BigWdot[k] /= c.rigid.bigMass[k];
            c.rigid.OmegaYdot[k] /= c.rigid.bigInertiaYY[k];

            c.rigid.Box_XC[k] = c.rigid.Box_XC_old[k] + X::w(c.clock.dt2 * c.rigid.bigU[k]);
            c.rigid.Box_ZC[k] = c.rigid.Box_ZC_old[k] + X::w(c.clock.dt2 * c.rigid.bigW[k]);
            c.rigid.bigU[k] = c.rigid.bigU_old[k] + c.clock.dt2 * c.rigid.BigUdot[k];
            c.rigid.bigW[k] = c.rigid.bigW_old[k] + c.clock.dt2 * c.rigid.BigWdot[k];
            c.rigid.bigOmegaY[k] = c.rigid.bigOmegaY_old[k] + c.clock.dt2 * c.rigid.OmegaYdot[k];

            if c.cells.i_periodicOBs[0] == 1 {
                if c.rigid.Box_XC[k] > X::w(c.cells.xmax_container) {
                    let dxp_dble1 = c.rigid.Box_XC[k].dble() - c.cells.xmax_container_double;
                    c.rigid.Box_XC[k] = X::w((dxp_dble1 + c.cells.xmin_container_double) as f32);
                } else if c.rigid.Box_XC[k] < X::w(c.cells.xmin_container) {
                    let dxp_dble1 = c.cells.xmin_container_double - c.rigid.Box_XC[k].dble();
                    c.rigid.Box_XC[k] = X::w((c.cells.xmax_container_double - dxp_dble1) as f32);
                }
            }

            for i in i_start.max(1)..=i_end {
                c.part.xdot[i] = c.part.up[i];
                c.part.zdot[i] = c.part.wp[i];
                c.part.xp[i] += X::w(c.clock.dt2 * c.part.xdot[i]);
                c.part.zp[i] += X::w(c.clock.dt2 * c.part.zdot[i]);
                c.rigid.xp_minus_R0[i] = c.part.xp[i] - c.rigid.Box_XC[k];
                c.rigid.zp_minus_R0[i] = c.part.zp[i] - c.rigid.Box_ZC[k];
                if c.cells.i_periodicOBs[0] == 1 {
                    if c.rigid.xp_minus_R0[i] > X::w(0.5 * c.cells.vlx) {
                        let dxp_dble1 = c.cells.xmax_container_double - c.part.xp[i].dble();
                        let dxp_dble2 = c.rigid.Box_XC[k].dble() - c.cells.xmin_container_double;
                        c.rigid.xp_minus_R0[i] = X::w(-((dxp_dble1 + dxp_dble2) as f32));
                    }
                    if -c.rigid.xp_minus_R0[i] > X::w(0.5 * c.cells.vlx) {
                        let dxp_dble1 = c.part.xp[i].dble() - c.cells.xmin_container_double;
                        let dxp_dble2 = c.cells.xmax_container_double - c.rigid.Box_XC[k].dble();
                        c.rigid.xp_minus_R0[i] = X::w((dxp_dble1 + dxp_dble2) as f32);
                    }
                }
                c.part.up[i] = (X::w(c.rigid.bigU[k])
                    + X::w(c.rigid.bigOmegaY[k]) * c.rigid.zp_minus_R0[i])
                    .r4();
                c.part.wp[i] = (X::w(c.rigid.bigW[k])
                    - X::w(c.rigid.bigOmegaY[k]) * c.rigid.xp_minus_R0[i])
                    .r4();
            }
        }
        let _ = BodyForce_x_total;
        if self.opt.bc == crate::solver::parameters::Boundary::Monaghan {
            self.updateNormals_2D(self.c.moving.nbfm + 1, self.c.phys.nb);
        }
    }
}
