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
            if self.c.iopt_gate == 1 {
                self.movingGate();
            }
            if self.c.iopt_wavemaker == 1 {
                self.movingPaddle(0);
            }
            if self.c.iopt_RaichlenWedge == 1 {
                self.movingWedge();
            }
        }
        if self.opt.floating_bodies && self.c.itime > 0 {
            self.rigid_body_motion(i_midPoint);
        }
        Ok(())
    }

    /// Port of movingGate: the gate particles move with (VXgate, VZgate)
    /// from time tgate on, not above the initial top of the domain.
    pub fn movingGate(&mut self) {
        let c = &mut self.c;
        for i in c.ngate_ini.max(1) as usize..=c.ngate_end.max(0) as usize {
            if c.time >= c.tgate {
                c.xp[i] += X::w(c.VXgate * c.dt);
                c.zp[i] = fmin(c.zp[i] + X::w(c.VZgate * c.dt), X::w(c.zmax_ini));
                c.up[i] = c.VXgate;
                c.wp[i] = c.VZgate;
            }
        }
    }

    /// Port of movingPaddle: piston (1), piston-flap (2) or prescribed
    /// piston motion (3) of the wavemaker particles.
    pub fn movingPaddle(&mut self, _i_half_dt: i32) {
        let c = &mut self.c;
        let (ini, end) = (
            c.nwavemaker_ini.max(1) as usize,
            c.nwavemaker_end.max(0) as usize,
        );
        if c.i_paddleType == 1 {
            let iw = c.ind_wm as usize;
            if c.time > (c.twinitial[iw] + c.twinitial[iw + 1]) * 0.5 {
                c.ind_wm += 1;
                c.ind1_wm = c.ind_wm + 1;
            }
            let iw = c.ind_wm as usize;
            let iw1 = c.ind1_wm as usize;
            let pi = c.pi;
            let time = c.time;
            if c.Nfreq > 1 {
                for i in ini..=end {
                    let t_w = time - c.twinitial[iw];
                    let x = c.xp_ini[i]
                        + 0.5
                            * (c.A_wavemaker[iw]
                                * (1.0 - t_w.tanh())
                                * (2.0 * pi * t_w / c.Period[iw]).sin()
                                + c.A_wavemaker[iw1]
                                    * (1.0 + t_w.tanh())
                                    * (2.0 * pi * (time - c.twinitial[iw1]) / c.Period[iw1]).sin());
                    c.xp[i] = X::w(x);
                    c.up[i] = 0.5
                        * 2.0
                        * pi
                        * ((c.A_wavemaker[iw] / c.Period[iw])
                            * (1.0 - t_w.tanh())
                            * (2.0 * pi * t_w / c.Period[iw]).cos()
                            + (c.A_wavemaker[iw1] / c.Period[iw1])
                                * (1.0 + t_w.tanh())
                                * (2.0 * pi * (time - c.twinitial[iw1]) / c.Period[iw1]).cos());
                }
            } else {
                let wave_freq = 2.0 * pi / c.Period[1];
                for i in ini..=end {
                    c.xp[i] = X::w(c.xp_ini[i] + c.A_wavemaker[1] * (wave_freq * time).sin());
                    c.up[i] = wave_freq * c.A_wavemaker[1] * (wave_freq * time).cos();
                }
            }
        } else if c.i_paddleType == 2 {
            let t = c.time;
            let t_factor = 1.0f32;
            let wave_freq = 2.0 * c.pi / c.Period[1];
            for i in ini..=end {
                // zp is REAL(kind_XZ): the height factor is computed in X.
                let z_factor = (X::w(1.0)
                    + (c.zp[i] - X::w(c.paddle_SWL)) / X::w(c.paddle_SWL + c.flap_length))
                .r4();
                c.xp[i] = X::w(
                    c.X_PaddleCentre + z_factor * t_factor * 0.5 * c.stroke * (wave_freq * t).cos(),
                );
                c.up[i] = -wave_freq * z_factor * t_factor * 0.5 * c.stroke * (wave_freq * t).sin();
            }
        } else if c.i_paddleType == 3 && self.sampled_paddle.is_some() {
            // the sampled series: linear between samples, held at the last
            // position (at rest) after the last sample
            if let Some(sp) = self.sampled_paddle.as_mut() {
                let st = sp.series.at(c.time as f64);
                for ii in ini..=end {
                    c.xp[ii] = X::of_f64(st.x);
                    c.up[ii] = st.u as f32;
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
                        c.time,
                        st.x
                    );
                }
            }
        } else if c.i_paddleType == 3 {
            let t = c.time;
            for i in 2..=c.n_paddleData.max(0) as usize {
                if t > c.time_paddle[i - 1] && t <= c.time_paddle[i] {
                    let t_factor =
                        (t - c.time_paddle[i - 1]) / (c.time_paddle[i] - c.time_paddle[i - 1]);
                    for ii in ini..=end {
                        c.xp[ii] = X::w(
                            c.x_paddle[i - 1] + t_factor * (c.x_paddle[i] - c.x_paddle[i - 1]),
                        );
                        c.up[ii] =
                            c.u_paddle[i - 1] + t_factor * (c.u_paddle[i] - c.u_paddle[i - 1]);
                    }
                }
            }
        }
        if self.opt.bc == crate::solver::parameters::Boundary::Monaghan {
            self.updateNormals_2D(self.c.nbfp1, self.c.nb);
        }
    }

    /// Port of movingWedge: the Raichlen wedge slides down the slope
    /// following the measured positions (linear in time between them).
    pub fn movingWedge(&mut self) {
        let c = &mut self.c;
        let t = c.time;
        let nbf = c.nbf as usize;
        for i in 2..=c.i_RBend.max(0) as usize {
            if t > c.RBtime[i - 1] && t <= c.RBtime[i] {
                let t_factor = (t - c.RBtime[i - 1]) / (c.RBtime[i] - c.RBtime[i - 1]);
                for iip in c.nbfp1.max(1) as usize..=c.nb.max(0) as usize {
                    let xp_old = c.xp[iip].r4();
                    let zp_old = c.zp[iip].r4();
                    c.xp[iip] = X::w(
                        c.xp_Wedge_initial[iip - nbf]
                            - c.RBxpos[i - 1]
                            - t_factor * (c.RBxpos[i] - c.RBxpos[i - 1]),
                    );
                    c.zp[iip] = X::w(c.zp_Wedge_initial[iip - nbf])
                        - (X::w(c.xp_Wedge_initial[iip - nbf]) - c.xp[iip]) * X::w(c.bslope);
                    c.up[iip] = ((c.xp[iip] - X::w(xp_old)) / X::w(c.dt)).r4();
                    c.wp[iip] = ((c.zp[iip] - X::w(zp_old)) / X::w(c.dt)).r4();
                }
            }
        }
    }

    /// Port of updateNormals_2D: normals, tangents and spacings of boundary
    /// particles i_start..=i_stop from their neighbours.
    pub fn updateNormals_2D(&mut self, i_start: i32, i_stop: i32) {
        let c = &mut self.c;
        for i in i_start.max(1) as usize..=i_stop.max(0) as usize {
            let xp_i = c.xp[i].r4();
            let zp_i = c.zp[i].r4();
            let iminus1_neighbour = c.iBP_Pointer_Info[i][2] as usize;
            let iplus1_neighbour = c.iBP_Pointer_Info[i][3] as usize;
            let xp_BP_iminus1 = c.xp[iminus1_neighbour].r4();
            let zp_BP_iminus1 = c.zp[iminus1_neighbour].r4();
            let xp_BP_iplus1 = c.xp[iplus1_neighbour].r4();
            let zp_BP_iplus1 = c.zp[iplus1_neighbour].r4();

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

            if c.i_periodicOBs[0] == 1 && i as i32 > c.nbfm {
                let wrap = |mut drx_check: f32, xp_i_check: f32, xp_j_check: f32| -> f32 {
                    if drx_check > c.four_h {
                        let dxp_dble1 = (c.xmax_container_double - xp_i_check as f64) as f32;
                        let dxp_dble2 = (xp_j_check as f64 - c.xmin_container_double) as f32;
                        drx_check = -(dxp_dble1 + dxp_dble2);
                    }
                    if -drx_check > c.four_h {
                        let dxp_dble1 = (xp_i_check as f64 - c.xmin_container_double) as f32;
                        let dxp_dble2 = (c.xmax_container_double - xp_j_check as f64) as f32;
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
            c.xnb[i] = -dzn / rb.sqrt();
            c.znb[i] = dxn / rb.sqrt();
            c.xtb[i] = c.znb[i];
            c.ztb[i] = -c.xnb[i];
            c.deltaptb[i][0] = if rbn_back.abs() > 0.0 {
                rbn_back
            } else {
                c.h * 1.0e-3
            };
            c.deltaptb[i][1] = if rbn_forward.abs() > 0.0 {
                rbn_forward
            } else {
                c.h * 1.0e-3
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
        for k in 1..=c.num_FB as usize {
            c.bigU_old[k] = c.bigU[k];
            c.bigW_old[k] = c.bigW[k];
            c.Box_XC_old[k] = c.Box_XC[k];
            c.Box_ZC_old[k] = c.Box_ZC[k];
            c.bigOmegaY_old[k] = c.bigOmegaY[k];

            let i_start = if k == 1 {
                (c.nbfm + 1) as usize
            } else {
                (c.nb_FB[k - 1] + 1) as usize
            };
            let i_end = c.nb_FB[k].max(0) as usize;

            c.OmegaYdot[k] = 0.0;
            for i in i_start.max(1)..=i_end {
                c.BigUdot[k] += c.ax[i];
                c.BigWdot[k] += c.az[i];
                c.OmegaYdot[k] = (X::w(c.OmegaYdot[k])
                    + (c.zp_minus_R0[i] * X::w(c.ax[i]) - c.xp_minus_R0[i] * X::w(c.az[i])))
                .r4();
            }

            c.BodyForce_x = 0.0;
            c.BodyForce_z = 0.0;
            for i in i_start.max(1)..=i_end {
                if c.xp[i] < c.Box_XC[k] {
                    c.BodyForce_x += c.ax[i];
                }
                c.BodyForce_z += c.az[i];
                BodyForce_x_total += c.ax[i];
            }
            c.BodyForce_x += c.bigMass[k] * c.grx;
            c.BodyForce_z += c.bigMass[k] * c.grz;

            c.BigUdot[k] += c.bigMass[k] * c.grx;
            c.BigWdot[k] += c.bigMass[k] * c.grz;

            if c.nb_inFriction[k] > 0 {
                let n = c.nb_inFriction[k] as f32;
                c.X_nonFriction[k] = (c.BigUdot[k] - c.X_Friction[k]) / n;
                c.Z_nonFriction[k] = (c.BigWdot[k] - c.Z_Friction[k]) / n;
            } else {
                c.X_nonFriction[k] = c.BigUdot[k] + c.bigMass[k] * c.grx - c.X_Friction[k];
                c.Z_nonFriction[k] = c.BigWdot[k] + c.bigMass[k] * c.grz - c.Z_Friction[k];
            }

            c.BigUdot[k] /= c.bigMass[k];
            c.BigWdot[k] /= c.bigMass[k];
            c.OmegaYdot[k] /= c.bigInertiaYY[k];

            c.Box_XC[k] = c.Box_XC_old[k] + X::w(c.dt2 * c.bigU[k]);
            c.Box_ZC[k] = c.Box_ZC_old[k] + X::w(c.dt2 * c.bigW[k]);
            c.bigU[k] = c.bigU_old[k] + c.dt2 * c.BigUdot[k];
            c.bigW[k] = c.bigW_old[k] + c.dt2 * c.BigWdot[k];
            c.bigOmegaY[k] = c.bigOmegaY_old[k] + c.dt2 * c.OmegaYdot[k];

            if c.i_periodicOBs[0] == 1 {
                if c.Box_XC[k] > X::w(c.xmax_container) {
                    let dxp_dble1 = c.Box_XC[k].dble() - c.xmax_container_double;
                    c.Box_XC[k] = X::w((dxp_dble1 + c.xmin_container_double) as f32);
                } else if c.Box_XC[k] < X::w(c.xmin_container) {
                    let dxp_dble1 = c.xmin_container_double - c.Box_XC[k].dble();
                    c.Box_XC[k] = X::w((c.xmax_container_double - dxp_dble1) as f32);
                }
            }

            for i in i_start.max(1)..=i_end {
                c.xdot[i] = c.up[i];
                c.zdot[i] = c.wp[i];
                c.xp[i] += X::w(c.dt2 * c.xdot[i]);
                c.zp[i] += X::w(c.dt2 * c.zdot[i]);
                c.xp_minus_R0[i] = c.xp[i] - c.Box_XC[k];
                c.zp_minus_R0[i] = c.zp[i] - c.Box_ZC[k];
                if c.i_periodicOBs[0] == 1 {
                    if c.xp_minus_R0[i] > X::w(0.5 * c.vlx) {
                        let dxp_dble1 = c.xmax_container_double - c.xp[i].dble();
                        let dxp_dble2 = c.Box_XC[k].dble() - c.xmin_container_double;
                        c.xp_minus_R0[i] = X::w(-((dxp_dble1 + dxp_dble2) as f32));
                    }
                    if -c.xp_minus_R0[i] > X::w(0.5 * c.vlx) {
                        let dxp_dble1 = c.xp[i].dble() - c.xmin_container_double;
                        let dxp_dble2 = c.xmax_container_double - c.Box_XC[k].dble();
                        c.xp_minus_R0[i] = X::w((dxp_dble1 + dxp_dble2) as f32);
                    }
                }
                c.up[i] = (X::w(c.bigU[k]) + X::w(c.bigOmegaY[k]) * c.zp_minus_R0[i]).r4();
                c.wp[i] = (X::w(c.bigW[k]) - X::w(c.bigOmegaY[k]) * c.xp_minus_R0[i]).r4();
            }
        }
        let _ = BodyForce_x_total;
        if self.opt.bc == crate::solver::parameters::Boundary::Monaghan {
            self.updateNormals_2D(self.c.nbfm + 1, self.c.nb);
        }
    }
}
