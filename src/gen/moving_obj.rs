//! MovingObj: port of gate, wavemaker, RaichlenWedge_Particles, FloatingBodies_Particles, FloatingSquare_Particles, Antifer_Particles, Tetrapod_Particles.
//!
//! The moving boundaries: a gate and a wavemaker paddle (prescribed motion,
//! parameters in the files `gate` and `wavemaker`), the sliding wedge of the
//! Raichlen benchmark (`Tsunami_Landslide.txt`) and the floating bodies
//! (`Floating_Bodies.txt`). Their particles are boundary particles, so their
//! density and pressure are set later for all of them by p_boundaries or
//! correct_p_boundaries.
//!
//! Types follow the original's implicit typing: `dx`, `dz`, the local
//! `ZZmin/ZZmax`, `XX_extra`, `Xwall`, `dxW/dyW/dzW` and the `x1, z1` positions
//! are REAL(8); the body tables, `dy` and the other locals (`x`, `z`, `hk`,
//! `dx_Box`, `u1`, ...) are REAL(4).
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::common::NUM_FB_MAX;
use super::obstacles::bad_input;
use super::Gen;
use crate::error::Result;
use crate::fortran::edit::e64;
use crate::fortran::intrinsics::{int64, nint64, powc32};
use crate::fortran::{Item, Slot};

/// Declared length of the paddle file name (CHARACTER(LEN=40)) in both
/// programs; the solver reads it back with the same length.
const PADDLE_NAME_LEN: usize = 40;

/// The name as a CHARACTER(LEN=40) variable holds and prints it.
fn padded_name(s: &str) -> String {
    format!("{:<width$}", s, width = PADDLE_NAME_LEN)
}

/// The antifer's outline on the particle grid: the columns of its top and
/// bottom, its layers, and the inset of the top per unit of bottom length.
struct AntiferGrid {
    N_start_top: i32,
    N_finish_top: i32,
    N_start_bottom: i32,
    N_finish_bottom: i32,
    L_start: i32,
    L_finish: i32,
    XRatio: f32,
}

/// RaichlenWedge_Particles: the wedge's place on the slope.
#[derive(Debug, Clone, Copy)]
struct WedgePlace {
    h_SWL: f32,
    bslope: f32,
    x_beach_start: f32,
    shoreline_position: f32,
    block_top: f32,
    block_xstart_point: f32,
    block_xfinish_point: f32,
    block_ystart_point: f32,
    block_yfinish_point: f32,
    block_zstart_point: f32,
}

impl Gen {
    /// Port of gate (unit 77 'gate' is open).
    pub fn gate(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
    ) -> Result<()> {
        let _ = (beta, theta);
        let (Xwall, ZZmin, ZZmax) = self.read_gate()?;
        let YYmax = 0f32;
        let M_end = 0i32;
        let M_ini = 0i32;

        let L_end = nint64(ZZmax / dz);
        let L_ini = nint64(ZZmin / dz);

        self.say(&[
            Item::I(M_end),
            Item::I(M_ini),
            Item::I(L_end),
            Item::I(L_ini),
        ]);
        self.say(&[Item::S("Begining of gate at "), Item::I(*nn + 1)]);

        self.c.moving.ngate_ini = *nn + 1;

        for j in M_ini..=M_end {
            for k in L_ini..=L_end {
                self.place_at_rest(nn, Xwall, j as f32 * dy, k as f64 * dz);

                let yj = (j as f32 + 0.5) * dy;
                let zk = (k as f32 + 0.5) as f64 * dz;
                if yj <= YYmax && zk <= ZZmax {
                    self.place_at_rest(nn, Xwall + 0.5f32 as f64 * dx, yj, zk);
                }
            }
        }

        self.say(&[Item::S("End of gate at "), Item::I(*nn)]);

        self.c.moving.ngate_end = *nn;

        self.write_gate_file();
        Ok(())
    }

    /// gate: its x, its extent in z (Xwall, ZZmin, ZZmax), read; its
    /// velocity and start time, read into the state.
    fn read_gate(&mut self) -> Result<(f64, f64, f64)> {
        let mut Xwall = 0f64;
        self.say_str(" Gate position in X coordinates ??");
        self.say_str(" X Wall ??");
        self.read(
            &mut [Slot::R8(&mut Xwall)],
            "Gate position in X coordinates",
        )?;
        self.say(&[Item::R8(Xwall)]);

        let mut ZZmin = 0f64;
        let mut ZZmax = 0f64;
        self.say_str(" Start and end of the gate in Z ??");
        self.say_str(" ZZMin, ZZmax ??");
        self.read(
            &mut [Slot::R8(&mut ZZmin), Slot::R8(&mut ZZmax)],
            "gate ZZMin, ZZmax",
        )?;
        self.say(&[Item::R8(ZZmin), Item::R8(ZZmax)]);

        self.say_str(" GATE Velocity  ?? ");
        self.say_str(" Vx,Vz??");
        let (mut vx, mut vz) = (self.c.moving.VXgate, self.c.moving.VZgate);
        self.read(
            &mut [Slot::R4(&mut vx), Slot::R4(&mut vz)],
            "GATE Velocity Vx,Vz",
        )?;
        self.c.moving.VXgate = vx;
        self.c.moving.VZgate = vz;
        self.say(&[Item::R4(vx), Item::R4(vz)]);

        self.say_str(" Initial time to start gate movement??");
        self.say_str(" tgate ??");
        let mut tgate = self.c.moving.tgate;
        self.read(&mut [Slot::R4(&mut tgate)], "tgate")?;
        self.c.moving.tgate = tgate;
        self.say(&[Item::R4(tgate)]);

        Ok((Xwall, ZZmin, ZZmax))
    }

    /// gate: the `gate` file (its particles, velocity and start time).
    fn write_gate_file(&mut self) {
        self.wr(77, &[Item::I(self.c.moving.ngate_ini)]);
        self.wr(77, &[Item::I(self.c.moving.ngate_end)]);
        self.wr(
            77,
            &[
                Item::R4(self.c.moving.VXgate),
                Item::R4(self.c.moving.VZgate),
            ],
        );
        self.wr(77, &[Item::R4(self.c.moving.tgate)]);
    }

    /// Port of wavemaker (unit 66 'wavemaker' is open).
    ///
    /// Like the original, it closes unit 66 when done. A second wavemaker
    /// therefore writes to a fresh `fort.66` (what gfortran does for a write
    /// to a closed unit); the solver reads only the first one.
    pub fn wavemaker(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
    ) -> Result<()> {
        let _ = (beta, theta);
        let i_paddleType = self.read_paddle_type()?;
        let paddle_fileName = self.read_paddle_shape(i_paddleType)?;
        let (ZZmin, ZZmax, twavemaker) = self.read_wavemaker_extent()?;
        self.read_wave_components(i_paddleType)?;
        self.place_paddle_particles(nn, dx, dy, dz, ZZmin, ZZmax);
        self.write_wavemaker_file(twavemaker, &paddle_fileName);
        Ok(())
    }

    /// wavemaker, paddle type: piston, piston-flap or prescribed motion, and the paddle's centre.
    fn read_paddle_type(&mut self) -> Result<i32> {
        self.say(&[]);
        self.say_str("--- Generating Wavemaker ---");
        self.say(&[]);
        self.say_str(" Enter Paddle Type  ??");
        self.say_str(" 1: Piston ");
        self.say_str(" 2: Piston-Flap (see Schafer et al. 1996)");
        self.say_str(" 3: Piston with prescribed motion");
        let mut i_paddleType = self.c.moving.i_paddleType;
        self.read(&mut [Slot::I(&mut i_paddleType)], "Paddle Type")?;
        self.c.moving.i_paddleType = i_paddleType;
        self.say(&[Item::I(i_paddleType)]);
        if i_paddleType != 1 && i_paddleType != 2 && i_paddleType != 3 {
            self.say_str("Incorrect Paddle Type");
            return Err(bad_input(
                self,
                format!(
                    "paddle type must be 1 (piston), 2 (piston-flap) or 3 (prescribed motion), found {}",
                    i_paddleType
                ),
            ));
        }

        self.say_str(" Wavemaker Centre position in X coordinates ??");
        self.say_str(" (Generally X_PaddleCentre = 0.5*stroke)");
        let mut X_PaddleCentre = self.c.moving.X_PaddleCentre;
        self.read(&mut [Slot::R4(&mut X_PaddleCentre)], "X_PaddleCentre")?;
        self.c.moving.X_PaddleCentre = X_PaddleCentre;
        self.say(&[Item::R4(X_PaddleCentre)]);
        Ok(i_paddleType)
    }

    /// wavemaker, paddle data by type: SWL and flap length, or the prescribed motion's file.
    fn read_paddle_shape(&mut self, i_paddleType: i32) -> Result<String> {
        if i_paddleType == 2 {
            self.say_str(" Info Needed for piston-flap paddle ");
            self.say_str(" Enter paddle Still Water Level (SWL)");
            let mut v = self.c.moving.paddle_SWL;
            self.read(&mut [Slot::R4(&mut v)], "paddle Still Water Level (SWL)")?;
            self.c.moving.paddle_SWL = v;
            self.say(&[Item::R4(v)]);
            self.say_str(" Enter piston-flap flap_length");
            self.say_str(" (distance under the bed of the pivot point");
            let mut v = self.c.moving.flap_length;
            self.read(&mut [Slot::R4(&mut v)], "piston-flap flap_length")?;
            self.c.moving.flap_length = v;
            self.say(&[Item::R4(v)]);
            return Ok(padded_name("noPaddleFileName"));
        }
        if i_paddleType != 3 {
            self.c.moving.paddle_SWL = 0.0;
            self.c.moving.flap_length = 0.0;
            return Ok(padded_name("noPaddleFileName"));
        }
        self.say(&[]);
        self.say_str(" Info Needed for piston-flap paddle ");
        self.say_str(" Enter filename of prescribed motion");
        self.say_str(" NOTE file format must be: time, x-position, u-velocity");
        let mut name = String::new();
        self.read(&mut [Slot::S(&mut name)], "filename of prescribed motion")?;
        if name.chars().count() > PADDLE_NAME_LEN {
            return Err(bad_input(
                self,
                format!(
                    "the paddle motion file name '{}' is longer than {} characters \
                     (the solver keeps only {}); rename the file",
                    name, PADDLE_NAME_LEN, PADDLE_NAME_LEN
                ),
            ));
        }
        let paddle_fileName = padded_name(&name);
        self.say(&[Item::S(" paddle_fileName = "), Item::S(&paddle_fileName)]);
        // The paddle particles start where the prescribed motion starts.
        let motion = self.read_paddle_motion(&name)?;
        self.c.moving.X_PaddleStart_3 = motion.x[0];
        self.say(&[]);
        self.say(&[
            Item::S("X_PaddleStart_3 = "),
            Item::R4(self.c.moving.X_PaddleStart_3),
        ]);
        self.say(&[]);
        self.say_str(" Enter paddle Still Water Level (SWL)");
        let mut v = self.c.moving.paddle_SWL;
        self.read(&mut [Slot::R4(&mut v)], "paddle Still Water Level (SWL)")?;
        self.c.moving.paddle_SWL = v;
        self.say(&[Item::R4(v)]);
        self.c.moving.flap_length = 0.0;
        Ok(paddle_fileName)
    }

    /// wavemaker, extent and start: ZZmin, ZZmax, twavemaker and the number of frequencies.
    fn read_wavemaker_extent(&mut self) -> Result<(f64, f64, f32)> {
        let mut ZZmin = 0f64;
        let mut ZZmax = 0f64;
        self.say_str(" Start and end of the wavemaker in Z ??");
        self.say_str(" ZZMin, ZZmax ??");
        self.read(
            &mut [Slot::R8(&mut ZZmin), Slot::R8(&mut ZZmax)],
            "wavemaker ZZMin, ZZmax",
        )?;
        self.say(&[Item::R8(ZZmin), Item::R8(ZZmax)]);

        self.say_str(" Initial time of wavemaker ??");
        self.say_str(" twavemaker ??");
        let mut twavemaker = 0f32;
        self.read(&mut [Slot::R4(&mut twavemaker)], "twavemaker")?;
        self.say(&[Item::R4(twavemaker)]);

        self.say_str(" Number of frequencies  ?? ");
        let mut Nfreq = self.c.moving.Nfreq;
        self.read(&mut [Slot::I(&mut Nfreq)], "Number of frequencies")?;
        self.c.moving.Nfreq = Nfreq;
        self.say(&[Item::I(Nfreq)]);

        // The original's tables hold 100 frequencies (and the solver uses one
        // more slot); these grow instead.
        let need = Nfreq.max(0) as usize + 2;
        for v in [
            &mut self.c.moving.Period,
            &mut self.c.moving.A_wavemaker,
            &mut self.c.moving.Phase,
            &mut self.c.moving.twinitial,
        ] {
            if v.len() < need {
                v.resize(need, 0.0);
            }
        }
        Ok((ZZmin, ZZmax, twavemaker))
    }

    /// wavemaker, frequencies: for each, the stroke or amplitude, period, phase and twinitial.
    fn read_wave_components(&mut self, i_paddleType: i32) -> Result<()> {
        for n in 1..=self.c.moving.Nfreq.max(0) as usize {
            if i_paddleType == 2 || i_paddleType == 3 {
                if i_paddleType == 2 {
                    self.say_str(" Wavemaker Stroke = 2*Amplitude   ?? ");
                } else {
                    self.say_str(" Enter ZERO Wavemaker Stroke = 2*Amplitude   ?? ");
                }
                let mut v = self.c.moving.stroke;
                self.read(&mut [Slot::R4(&mut v)], "Wavemaker Stroke")?;
                self.c.moving.stroke = v;
                self.say(&[Item::R4(v)]);
            } else {
                self.say_str(" Amplitude   ?? ");
                let mut v = self.c.moving.A_wavemaker[n];
                self.read(&mut [Slot::R4(&mut v)], "wavemaker Amplitude")?;
                self.c.moving.A_wavemaker[n] = v;
                self.say(&[Item::R4(v)]);
                self.c.moving.stroke = 2.0 * v;
            }

            self.say_str(" Period  ?? ");
            let mut v = self.c.moving.Period[n];
            self.read(&mut [Slot::R4(&mut v)], "wavemaker Period")?;
            self.c.moving.Period[n] = v;
            self.say(&[Item::R4(v)]);

            self.say_str(" Phase  ?? ");
            let mut v = self.c.moving.Phase[n];
            self.read(&mut [Slot::R4(&mut v)], "wavemaker Phase")?;
            self.c.moving.Phase[n] = v;
            self.say(&[Item::R4(v)]);

            self.say_str(" twinitial  ?? ");
            let mut v = self.c.moving.twinitial[n];
            self.read(&mut [Slot::R4(&mut v)], "wavemaker twinitial")?;
            self.c.moving.twinitial[n] = v;
            self.say(&[Item::R4(v)]);
        }
        Ok(())
    }

    /// wavemaker, particles: the paddle's rows from ZZmin to ZZmax, laid for the boundary type.
    fn place_paddle_particles(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        ZZmin: f64,
        ZZmax: f64,
    ) {
        let M_start = 0i32;
        let M_finish = 0i32;

        let L_end = nint64(ZZmax / dz);
        let L_ini = nint64(ZZmin / dz);
        let L_start = L_ini;
        let L_finish = L_end;

        self.say(&[
            Item::S("M_start, M_finish "),
            Item::I(M_start),
            Item::I(M_finish),
        ]);
        self.say(&[
            Item::S("L_start, L_finish "),
            Item::I(L_start),
            Item::I(L_finish),
        ]);
        self.say(&[Item::S("Start of wavemaker at "), Item::I(*nn + 1)]);

        self.c.moving.nwavemaker_ini = *nn + 1;

        let (m_rows, l_rows) = ((M_start, M_finish), (L_start, L_finish));
        if self.c.normals.iBC == 2 {
            self.paddle_two_layers(nn, dx, dy, dz, ZZmin, ZZmax, m_rows, l_rows);
        } else if self.c.normals.iBC == 1 {
            self.paddle_one_layer(nn, dy, dz, m_rows, l_rows);
        }

        self.say(&[Item::S("  End of wavemaker at "), Item::I(*nn)]);

        self.c.moving.nwavemaker_end = *nn;
    }

    /// wavemaker, initial x of the paddle particle at height k*dz: the flap
    /// leans about its pivot below the bed, the pistons stand upright.
    fn paddle_x(&self, k: i32, dz: f64) -> f64 {
        let c = &self.c;
        if c.moving.i_paddleType == 2 {
            c.moving.X_PaddleCentre as f64
                + 0.5f32 as f64
                    * (1.0f32 as f64
                        + (k as f64 * dz - c.moving.paddle_SWL as f64)
                            / (c.moving.flap_length + c.moving.paddle_SWL) as f64)
                    * c.moving.stroke as f64
        } else if c.moving.i_paddleType == 3 {
            c.moving.X_PaddleStart_3 as f64
        } else {
            c.moving.X_PaddleCentre as f64
        }
    }

    /// wavemaker, dynamic boundary (iBC 2): two staggered layers of paddle particles.
    fn paddle_two_layers(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        ZZmin: f64,
        ZZmax: f64,
        (M_start, M_finish): (i32, i32),
        (L_start, L_finish): (i32, i32),
    ) {
        let YYmax = 0f32;
        // The staggered particle of a row below ZZmin reuses the previous x;
        // before the first one is computed that x reads 0 in the reference
        // build.
        let mut XX_extra = 0f64;
        for j in M_start..=M_finish {
            for k in L_start..=L_finish {
                if k as f64 * dz > ZZmin {
                    XX_extra = self.paddle_x(k, dz);
                    self.place_at_rest(nn, XX_extra, j as f32 * dy, k as f64 * dz);
                }
                let yj = (j as f32 + 0.5) * dy;
                let zk = (k as f32 + 0.5) as f64 * dz;
                if yj <= YYmax && zk <= ZZmax {
                    self.place_at_rest(nn, XX_extra + 0.5f32 as f64 * dx, yj, zk);
                }
            }
        }
    }

    /// wavemaker, repulsive boundary (iBC 1): one layer, each particle linked to its neighbours.
    fn paddle_one_layer(
        &mut self,
        nn: &mut i32,
        dy: f32,
        dz: f64,
        (M_start, M_finish): (i32, i32),
        (L_start, L_finish): (i32, i32),
    ) {
        for k in L_start..=L_finish {
            for j in M_start..=M_finish {
                let XX_extra = self.paddle_x(k, dz);
                self.place_at_rest(nn, XX_extra, j as f32 * dy, k as f64 * dz);
                let (m, p) = if k == L_start {
                    (*nn + 1, *nn)
                } else if k == L_finish {
                    (*nn, *nn - 1)
                } else {
                    (*nn + 1, *nn - 1)
                };
                self.set_bp_neighbours(*nn, m, p);
            }
        }
    }

    /// wavemaker, the wavemaker file: paddle type, particle range, geometry, start and waves.
    fn write_wavemaker_file(&mut self, twavemaker: f32, paddle_fileName: &str) {
        let X_PaddleStart = 0.5 * self.c.moving.stroke;
        if !self.is_open(66) {
            self.open(66, "fort.66");
        }
        self.wr(66, &[Item::I(self.c.moving.i_paddleType)]);
        self.wr(66, &[Item::I(self.c.moving.nwavemaker_ini)]);
        self.wr(66, &[Item::I(self.c.moving.nwavemaker_end)]);
        self.wr(66, &[Item::R4(self.c.moving.X_PaddleCentre)]);
        self.wr(66, &[Item::R4(X_PaddleStart)]);
        self.wr(66, &[Item::R4(self.c.moving.paddle_SWL)]);
        self.wr(66, &[Item::R4(self.c.moving.flap_length)]);
        self.wr(66, &[Item::R4(self.c.moving.stroke)]);
        self.wr(66, &[Item::R4(twavemaker)]);
        self.wr(66, &[Item::S(paddle_fileName)]);
        self.wr(66, &[Item::I(self.c.moving.Nfreq)]);

        for n in 1..=self.c.moving.Nfreq.max(0) as usize {
            self.wr(66, &[Item::R4(self.c.moving.A_wavemaker[n])]);
            self.wr(66, &[Item::R4(self.c.moving.Period[n])]);
            self.wr(66, &[Item::R4(self.c.moving.Phase[n])]);
            self.wr(66, &[Item::R4(self.c.moving.twinitial[n])]);
        }

        self.close(66);
    }

    /// Port of RaichlenWedge_Particles (unit 88 'Tsunami_Landslide.txt' is open).
    ///
    /// Also writes `Benchmark_4_initialPositions.dat`, the initial wedge
    /// particle positions the solver compares the sliding motion with.
    pub fn RaichlenWedge_Particles(
        &mut self,
        nn: &mut i32,
        N1: i32,
        N: i32,
        M: i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
    ) -> Result<()> {
        let _ = N;
        let bigDelta = self.read_wedge_block()?;
        let w = self.place_wedge(bigDelta, beta, dx, dy, M);
        let spacing = self.wedge_spacing(dx, dy, dz)?;
        self.say_wedge(&w, N1, dx, spacing);
        let nn_initial = *nn;
        self.wedge_faces(nn, &w, spacing);
        self.say(&[Item::S("no. of Wedge particles: "), Item::I(*nn)]);

        self.wr(88, &[Item::R4(w.bslope)]);
        self.open(87, "Benchmark_4_initialPositions.dat");
        for i in (nn_initial + 1)..=*nn {
            let i = i as usize;
            let rec = format!(
                "{}{}",
                e64(self.c.part.xp[i], 18, 10),
                e64(self.c.part.zp[i], 18, 10)
            );
            self.wr_raw(87, &rec);
        }
        self.close(87);
        Ok(())
    }

    /// RaichlenWedge_Particles: the block's height above the still water,
    /// its specific weight (read, not used) and its size.
    fn read_wedge_block(&mut self) -> Result<f32> {
        let mut bigDelta = 0f32;
        let mut specificWeight = 0f32;
        self.say_str("Enter block-top elevation above SWL");
        self.read(
            &mut [Slot::R4(&mut bigDelta)],
            "block-top elevation above SWL",
        )?;
        self.say(&[Item::R4(bigDelta)]);
        self.say_str("Enter specific Weight");
        self.read(
            &mut [Slot::R4(&mut specificWeight)],
            "wedge specific Weight",
        )?;
        self.say(&[Item::R4(specificWeight)]);
        self.say_str("Enter block_length, block_height, block_width");
        let (mut bl, mut bh, mut bw) = (
            self.c.moving.block_length,
            self.c.moving.block_height,
            self.c.moving.block_width,
        );
        self.read(
            &mut [Slot::R4(&mut bl), Slot::R4(&mut bh), Slot::R4(&mut bw)],
            "block_length, block_height, block_width",
        )?;
        self.c.moving.block_length = bl;
        self.c.moving.block_height = bh;
        self.c.moving.block_width = bw;
        self.say(&[Item::R4(bl), Item::R4(bh), Item::R4(bw)]);

        Ok(bigDelta)
    }

    /// RaichlenWedge_Particles: where the block sits on the slope (its
    /// top, start and end, sideways extent), kept in the state for the
    /// solver.
    fn place_wedge(&mut self, bigDelta: f32, beta: f32, dx: f64, dy: f32, M: i32) -> WedgePlace {
        let (bl, bh, bw) = (
            self.c.moving.block_length,
            self.c.moving.block_height,
            self.c.moving.block_width,
        );
        let h_SWL = self.c.domain.h_SWL;
        let bslope = beta.tan();
        let x_beach_start = ((int64(self.c.domain.vlx1 as f64 / dx) + 1) as f64 * dx) as f32;
        let shoreline_position = x_beach_start + h_SWL / bslope;
        let block_top = h_SWL + bigDelta;
        let block_xstart_point = shoreline_position - ((bh - bigDelta) / bslope);
        let block_xfinish_point = block_xstart_point + bl;
        let block_ystart_point = (0.5 * M as f32) * dy - 0.5 * bw;
        let block_yfinish_point = (0.5 * M as f32) * dy + 0.5 * bw;
        let block_zstart_point = (block_xstart_point - x_beach_start) * bslope;
        self.c.moving.bslope = bslope;
        self.c.moving.x_beach_start = x_beach_start;
        self.c.moving.block_top = block_top;
        self.c.moving.block_xstart_point = block_xstart_point;
        self.c.moving.block_xfinish_point = block_xfinish_point;
        self.c.moving.block_ystart_point = block_ystart_point;
        self.c.moving.block_yfinish_point = block_yfinish_point;

        WedgePlace {
            h_SWL,
            bslope,
            x_beach_start,
            shoreline_position,
            block_top,
            block_xstart_point,
            block_xfinish_point,
            block_ystart_point,
            block_yfinish_point,
            block_zstart_point,
        }
    }

    /// RaichlenWedge_Particles: the block's particle spacing (dxW, dyW,
    /// dzW): read for a repulsive-force boundary, the fluid's otherwise.
    fn wedge_spacing(&mut self, dx: f64, dy: f32, dz: f64) -> Result<(f64, f64, f64)> {
        let iBC = self.c.normals.iBC;
        let mut dxW = 0f64;
        let mut dzW = 0f64;
        // With the repulsive boundary dyW is never set; it only multiplies
        // j = 0 for a y coordinate the 2-D generator discards, so 0 serves.
        let dyW: f64;
        if iBC == 1 {
            self.say_str("Enter block discretisation size");
            self.read(
                &mut [Slot::R8(&mut dxW), Slot::R8(&mut dzW)],
                "block discretisation size dxW, dzW",
            )?;
            self.say(&[Item::R8(dxW), Item::R8(dzW)]);
            dyW = 0.0;
        } else {
            dxW = dx;
            dyW = dy as f64;
            dzW = dz;
        }
        Ok((dxW, dyW, dzW))
    }

    /// RaichlenWedge_Particles: the wedge's place and spacing, printed.
    fn say_wedge(&mut self, w: &WedgePlace, N1: i32, dx: f64, spacing: (f64, f64, f64)) {
        let WedgePlace {
            h_SWL,
            bslope,
            x_beach_start,
            shoreline_position,
            block_top,
            block_xstart_point,
            block_xfinish_point,
            block_ystart_point,
            block_yfinish_point,
            block_zstart_point,
        } = *w;
        let (dxW, _, dzW) = spacing;
        self.say(&[]);
        self.say_str("-- Generating Sliding Wedge --");
        self.say(&[Item::S("N1 "), Item::I(N1)]);
        self.say(&[Item::S("N1*dx "), Item::R8(N1 as f64 * dx)]);
        self.say(&[Item::S("x_beach_start "), Item::R4(x_beach_start)]);
        self.say(&[Item::S("bslope "), Item::R4(bslope)]);
        self.say(&[Item::S("h_SWL  "), Item::R4(h_SWL)]);
        self.say(&[Item::S("shoreline_position"), Item::R4(shoreline_position)]);
        self.say(&[Item::S("block_top"), Item::R4(block_top)]);
        self.say(&[Item::S("block_xstart_point "), Item::R4(block_xstart_point)]);
        self.say(&[
            Item::S("block_xfinish_point"),
            Item::R4(block_xfinish_point),
        ]);
        self.say(&[Item::S("block_ystart_point"), Item::R4(block_ystart_point)]);
        self.say(&[
            Item::S("block_yfinish_point"),
            Item::R4(block_yfinish_point),
        ]);
        self.say(&[Item::S("block_zstart_point"), Item::R4(block_zstart_point)]);
        self.say(&[Item::S("dxW"), Item::R8(dxW)]);
        self.say(&[Item::S("dzW"), Item::R8(dzW)]);
        self.say(&[]);
    }

    /// RaichlenWedge_Particles: the particles of the block's seaward face
    /// (face 3) and top (face 4); with the repulsive-force boundary each
    /// linked to its neighbours, with the dynamic one each with a second,
    /// staggered particle.
    fn wedge_faces(&mut self, nn: &mut i32, w: &WedgePlace, spacing: (f64, f64, f64)) {
        let (dxW, dyW, dzW) = spacing;
        let iBC = self.c.normals.iBC;
        let WedgePlace {
            block_top,
            block_xstart_point,
            block_xfinish_point,
            block_zstart_point,
            ..
        } = *w;
        // Face 3: the seaward face, a column at the first grid x past the
        // block's start, from the slope up to the block top.
        let x1 = (int64(block_xstart_point as f64 / dxW) + 1) as f32 as f64 * dxW;
        let M_start = 0i32;
        let M_finish = 0i32;
        let L_start = int64(block_zstart_point as f64 / dzW) + 1;
        let L_finish = int64(block_top as f64 / dzW) + 1;
        // The loop index survives the loop (Fortran DO semantics) and face 4
        // compares it, not its own index, with the end columns.
        let mut k = L_start;
        for j in M_start..=M_finish {
            k = L_start;
            while k <= L_finish {
                *nn += 1;
                let y1 = (j as f64 * dyW) as f32;
                let z1 = k as f64 * dzW;
                self.pos_veloc(*nn, x1, y1, z1, 0.0, 0.0, 0.0);
                self.side_links(*nn, k, L_start, L_finish);
                if iBC != 1 {
                    let x2 = x1 + 0.5f32 as f64 * dxW;
                    let y2 = (y1 as f64 + 0.5f32 as f64 * dyW) as f32;
                    let z2 = z1 + 0.5f32 as f64 * dzW;
                    self.place_at_rest(nn, x2, y2, z2);
                }
                k += 1;
            }
        }

        // Face 4: the top, z = SWL + bigDelta rounded up to the grid.
        let z1 = (int64(block_top as f64 / dzW) + 1) as f64 * dzW;
        let N_start = int64(block_xstart_point as f64 / dxW) + 1;
        let N_finish = int64(block_xfinish_point as f64 / dxW) + 1;
        for i in N_start..=N_finish {
            for j in M_start..=M_finish {
                *nn += 1;
                let x1 = i as f64 * dxW;
                let y1 = (j as f64 * dyW) as f32;
                self.pos_veloc(*nn, x1, y1, z1, 0.0, 0.0, 0.0);
                self.side_links(*nn, k, N_start, N_finish);
                if iBC != 1 {
                    let x2 = x1 + 0.5f32 as f64 * dxW;
                    let y2 = (y1 as f64 + 0.5f32 as f64 * dyW) as f32;
                    let z2 = z1 + 0.5f32 as f64 * dzW;
                    self.place_at_rest(nn, x2, y2, z2);
                }
            }
        }
    }

    /// Port of FloatingBodies_Particles (unit 88 'Floating_Bodies.txt' is open).
    /// `dz` is passed by reference in the original and some body types change it.
    pub fn FloatingBodies_Particles(
        &mut self,
        nn: &mut i32,
        N1: i32,
        N: i32,
        M: i32,
        dx: f64,
        dy: f32,
        dz: &mut f64,
        beta: f32,
    ) -> Result<()> {
        self.say(&[]);
        self.say_str(" Which type of Floating Object");
        self.say_str(" (1) Square ");
        self.say_str(" (2) Antifer");
        self.say_str(" (3) Tetrapod (In 2-D a Tripod)");
        let mut iopt_FloatingObject_temp = 0i32;
        self.read(
            &mut [Slot::I(&mut iopt_FloatingObject_temp)],
            "type of Floating Object",
        )?;
        self.say(&[Item::I(iopt_FloatingObject_temp)]);

        if iopt_FloatingObject_temp == 1 {
            self.FloatingSquare_Particles(nn, N1, N, M, dx, dy, dz, beta)
        } else if iopt_FloatingObject_temp == 2 {
            self.Antifer_Particles(nn, N1, N, M, dx, dy, dz, beta)
        } else if iopt_FloatingObject_temp == 4 {
            self.say(&[]);
            self.say_str("ERROR: Invalid Option");
            self.say_str("You will need to write your own subroutine ");
            self.say_str("for a new shape");
            Err(bad_input(
                self,
                "floating object type 4 (another shape) has no generator routine",
            ))
        } else {
            // Type 3 (tetrapod) lands here too: the original never calls
            // Tetrapod_Particles.
            self.say(&[]);
            self.say_str("Invalid Option ");
            self.say_str("Not yet coded");
            Err(bad_input(
                self,
                format!(
                    "floating object type must be 1 (square) or 2 (antifer), found {}",
                    iopt_FloatingObject_temp
                ),
            ))
        }
    }

    /// Start a new floating body: count it and check the table size.
    fn new_floating_body(&mut self, kind: i32) -> Result<usize> {
        self.c.rigid.num_FB += 1;
        if self.c.rigid.num_FB as usize > NUM_FB_MAX {
            self.say_str("Number of floating Bodies exceeds max value");
            self.say_str("num_FB.gt.num_FB_max");
            return Err(bad_input(
                self,
                format!(
                    "too many floating bodies: at most {} are supported",
                    NUM_FB_MAX
                ),
            ));
        }
        let nb = self.c.rigid.num_FB as usize;
        self.c.rigid.iopt_FloatingObject_type[nb] = kind;
        Ok(nb)
    }

    /// The inputs both body types share after their dimensions: specific
    /// weight, bottom-left corner, centre-of-gravity shift, initial velocity,
    /// angle (converted to radians) and rate, friction coefficient.
    /// Returns (x_BottomLeft, z_BottomLeft, xdiff_CofG, zdiff_CofG).
    fn floating_body_inputs(&mut self, nb: usize) -> Result<(f32, f32, f32, f32)> {
        self.say(&[]);
        self.say_str("Enter specific Weight");
        let mut v = self.c.rigid.FB_SpecificWeight[nb];
        self.read(&mut [Slot::R4(&mut v)], "floating body specific Weight")?;
        self.c.rigid.FB_SpecificWeight[nb] = v;
        self.say(&[Item::R4(v)]);
        self.say(&[]);
        self.say_str("Enter x,z of Bottom Left Corner");
        let (mut x_BottomLeft, mut z_BottomLeft) = (0f32, 0f32);
        self.read(
            &mut [Slot::R4(&mut x_BottomLeft), Slot::R4(&mut z_BottomLeft)],
            "x,z of Bottom Left Corner",
        )?;
        self.say(&[Item::R4(x_BottomLeft), Item::R4(z_BottomLeft)]);
        self.say(&[]);
        self.say_str("Enter (x,z) shift of Centre of Gravity ");
        self.say_str("for use in Parallel Axis Theorem ");
        let (mut xdiff_CofG, mut zdiff_CofG) = (0f32, 0f32);
        self.read(
            &mut [Slot::R4(&mut xdiff_CofG), Slot::R4(&mut zdiff_CofG)],
            "(x,z) shift of Centre of Gravity",
        )?;
        self.say(&[Item::R4(xdiff_CofG), Item::R4(zdiff_CofG)]);
        self.say(&[]);
        self.say_str("Enter initial U,W velocity of Object");
        let (mut u, mut w) = (self.c.rigid.bigU[nb], self.c.rigid.bigW[nb]);
        self.read(
            &mut [Slot::R4(&mut u), Slot::R4(&mut w)],
            "initial U,W velocity of Object",
        )?;
        self.c.rigid.bigU[nb] = u;
        self.c.rigid.bigW[nb] = w;
        self.say(&[Item::R4(u), Item::R4(w)]);
        self.say(&[]);
        self.say_str("Enter initial Body Angle (deg) and Rotation Rate (Omega)");
        let (mut a, mut om) = (self.c.rigid.body_Angle[nb], self.c.rigid.bigOmega[nb]);
        self.read(
            &mut [Slot::R4(&mut a), Slot::R4(&mut om)],
            "initial Body Angle (deg) and Rotation Rate (Omega)",
        )?;
        self.c.rigid.bigOmega[nb] = om;
        self.say(&[Item::R4(a), Item::R4(om)]);
        if a > 180.0 {
            a -= 360.0;
        }
        self.c.rigid.body_Angle[nb] = a * self.c.phys.pi / 180.0;

        self.say(&[]);
        self.say_str("Enter coefficient of Friction");
        let mut v = self.c.rigid.friction_coeff[nb];
        self.read(&mut [Slot::R4(&mut v)], "coefficient of Friction")?;
        self.c.rigid.friction_coeff[nb] = v;
        self.say(&[Item::R4(v)]);

        self.say(&[]);
        Ok((x_BottomLeft, z_BottomLeft, xdiff_CofG, zdiff_CofG))
    }

    /// One particle of a floating body outline: the grid point (x, z) rotated
    /// by the body angle about (xc, zc), moving with the body's translation
    /// and rotation. The velocity always refers to the centre of gravity.
    fn floating_body_particle(
        &mut self,
        nn: &mut i32,
        nb: usize,
        x: f32,
        z: f32,
        xc: f32,
        zc: f32,
        dx: f64,
        dy: f32,
        dz: f64,
    ) {
        let angle = self.c.rigid.body_Angle[nb];
        let (Box_XC, Box_ZC) = (self.c.rigid.Box_XC[nb], self.c.rigid.Box_ZC[nb]);
        let (bigU, bigW, bigOmega) = (
            self.c.rigid.bigU[nb],
            self.c.rigid.bigW[nb],
            self.c.rigid.bigOmega[nb],
        );
        *nn += 1;
        let dx_Box = x - xc;
        let dz_Box = z - zc;
        let xp_temp = dx_Box * angle.cos() - dz_Box * angle.sin();
        let zp_temp = dx_Box * angle.sin() + dz_Box * angle.cos();
        let x1 = (xc + xp_temp) as f64;
        let z1 = (zc + zp_temp) as f64;
        let u1 = (bigU as f64 - bigOmega as f64 * (z1 - Box_ZC as f64)) as f32;
        let w1 = (bigW as f64 + bigOmega as f64 * (x1 - Box_XC as f64)) as f32;
        let y1 = 0f32;
        let v1 = 0f32;
        self.pos_veloc(*nn, x1, y1, z1, u1, v1, w1);
        // The original passes its own never-set ZZmax, expont and g here; the
        // density and pressure it computes are overwritten for every boundary
        // particle by p_boundaries / correct_p_boundaries, so zeros serve.
        self.pressure(*nn, 0.0, dx, dy, dz, 0.0, 0.0);
    }

    /// The record of one body in `Floating_Bodies.txt`.
    fn write_floating_body(&mut self, nb: usize) {
        self.wr(88, &[Item::I(self.c.rigid.num_FB)]);
        self.wr(88, &[Item::R4(self.c.rigid.bigMass[nb])]);
        self.wr(88, &[Item::R4(self.c.rigid.bigInertiaYY[nb])]);
        self.wr(
            88,
            &[
                Item::R4(self.c.rigid.XcylinderDimension[nb]),
                Item::R4(self.c.rigid.ZcylinderDimension[nb]),
            ],
        );
        self.wr(88, &[Item::R4(self.c.rigid.cylinderDensity[nb])]);
        self.wr(88, &[Item::R4(self.c.rigid.FB_SpecificWeight[nb])]);
        self.wr(88, &[Item::R4(self.c.rigid.friction_coeff[nb])]);
        self.wr(
            88,
            &[
                Item::R4(self.c.rigid.Box_XC[nb]),
                Item::R4(self.c.rigid.Box_ZC[nb]),
            ],
        );
        self.wr(
            88,
            &[
                Item::R4(self.c.rigid.bigU[nb]),
                Item::R4(self.c.rigid.bigW[nb]),
                Item::R4(self.c.rigid.bigOmega[nb]),
            ],
        );
        self.wr(88, &[Item::I(self.c.rigid.nb_FB[nb])]);
    }

    /// Port of FloatingSquare_Particles: a rectangular floating body, one
    /// layer of particles round its outline.
    pub fn FloatingSquare_Particles(
        &mut self,
        nn: &mut i32,
        N1: i32,
        N: i32,
        M: i32,
        dx: f64,
        dy: f32,
        dz: &mut f64,
        beta: f32,
    ) -> Result<()> {
        let _ = (N1, N, M, beta);
        let dz_v = *dz;
        let nb = self.new_floating_body(1)?;
        self.say_str("Enter square cylinder X & Z Dimensions");
        let (mut X, mut Z) = (
            self.c.rigid.XcylinderDimension[nb],
            self.c.rigid.ZcylinderDimension[nb],
        );
        self.read(
            &mut [Slot::R4(&mut X), Slot::R4(&mut Z)],
            "square cylinder X & Z Dimensions",
        )?;
        self.c.rigid.XcylinderDimension[nb] = X;
        self.c.rigid.ZcylinderDimension[nb] = Z;
        self.say(&[Item::R4(X), Item::R4(Z)]);
        let (x_BottomLeft, z_BottomLeft, xdiff_CofG, zdiff_CofG) = self.floating_body_inputs(nb)?;

        self.square_mass_and_centre(
            nb,
            (X, Z),
            (x_BottomLeft, z_BottomLeft),
            (xdiff_CofG, zdiff_CofG),
        );
        self.say_square_body(nb, (X, Z), (xdiff_CofG, zdiff_CofG));
        let (n, start) = self.square_extent(nb, (X, Z), (x_BottomLeft, z_BottomLeft), dx, dz_v);
        self.square_outline(nn, nb, n, start, (dx, dy, dz_v));
        self.c.rigid.nb_FB[nb] = *nn;
        self.say(&[Item::S("Object number: "), Item::I(self.c.rigid.num_FB)]);
        self.say(&[
            Item::S("no. of Object particles: nb_FB"),
            Item::I(self.c.rigid.nb_FB[nb]),
        ]);

        self.write_floating_body(nb);
        Ok(())
    }

    /// FloatingSquare_Particles: the body's density, mass, moment of
    /// inertia (about its shifted centre of gravity) and centre.
    fn square_mass_and_centre(
        &mut self,
        nb: usize,
        size: (f32, f32),
        corner: (f32, f32),
        shift: (f32, f32),
    ) {
        let (X, Z) = size;
        let (x_BottomLeft, z_BottomLeft) = corner;
        let (xdiff_CofG, zdiff_CofG) = shift;
        let c = &mut self.c;
        c.rigid.cylinderDensity[nb] = c.phys.rho0 * c.rigid.FB_SpecificWeight[nb];
        c.rigid.bigMass[nb] = c.rigid.cylinderDensity[nb] * (X * Z);
        c.rigid.bigInertiaYY[nb] = c.rigid.bigMass[nb] * (powc32(X, 2) + powc32(Z, 2)) / 12.0;
        c.rigid.Box_XC[nb] = x_BottomLeft + 0.5 * X;
        c.rigid.Box_ZC[nb] = z_BottomLeft + 0.5 * Z;
        c.rigid.Box_XC[nb] += xdiff_CofG;
        c.rigid.Box_ZC[nb] += zdiff_CofG;
        // Parallel axis theorem for the shifted centre of gravity.
        c.rigid.bigInertiaYY[nb] +=
            c.rigid.bigMass[nb] * (powc32(xdiff_CofG, 2) + powc32(zdiff_CofG, 2));
    }

    /// FloatingSquare_Particles: the body's initial conditions, printed.
    fn say_square_body(&mut self, nb: usize, size: (f32, f32), shift: (f32, f32)) {
        let (X, Z) = size;
        let (xdiff_CofG, zdiff_CofG) = shift;
        self.say(&[]);
        self.say_str("-- Generating Floating Body --");
        self.say(&[
            Item::S("Floating Body Number : "),
            Item::I(self.c.rigid.num_FB),
        ]);
        self.say_str("Initial Conditions:");
        let c = self.c.body_report(nb);
        self.say(&[Item::S("XcylinderDimension   "), Item::R4(X)]);
        self.say(&[Item::S("ZcylinderDimension   "), Item::R4(Z)]);
        self.say(&[Item::S("cylinderDensity      "), Item::R4(c.density)]);
        self.say(&[Item::S("bigMass              "), Item::R4(c.mass)]);
        self.say(&[Item::S("bigInertiaYY         "), Item::R4(c.inertia)]);
        self.say(&[Item::S("xdiff_CofG           "), Item::R4(xdiff_CofG)]);
        self.say(&[Item::S("zdiff_CofG           "), Item::R4(zdiff_CofG)]);
        self.say(&[
            Item::S("Box_XC, Box_ZC       "),
            Item::R4(c.xc),
            Item::R4(c.zc),
        ]);
        self.say(&[
            Item::S("bigU, bigW           "),
            Item::R4(c.u),
            Item::R4(c.w),
        ]);
        self.say(&[
            Item::S("body_Angle, bigOmega "),
            Item::R4(c.angle),
            Item::R4(c.omega),
        ]);
    }

    /// FloatingSquare_Particles: the body's box and the grid steps it
    /// spans, printed; the steps (N_start, N_finish, L_start, L_finish) and
    /// the first particle's place, one step below the box's corner.
    fn square_extent(
        &mut self,
        nb: usize,
        size: (f32, f32),
        corner: (f32, f32),
        dx: f64,
        dz_v: f64,
    ) -> ([i32; 4], (f32, f32)) {
        let (X, Z) = size;
        let (x_BottomLeft, z_BottomLeft) = corner;
        self.c.rigid.x_cyl_min[nb] = x_BottomLeft;
        self.c.rigid.x_cyl_max[nb] = x_BottomLeft + X;
        self.c.rigid.z_cyl_min[nb] = z_BottomLeft;
        self.c.rigid.z_cyl_max[nb] = z_BottomLeft + Z;
        let (x_cyl_min, z_cyl_min) = (self.c.rigid.x_cyl_min[nb], self.c.rigid.z_cyl_min[nb]);
        self.say(&[
            Item::S("x_cyl_min, x_cyl_max    "),
            Item::R4(x_cyl_min),
            Item::R4(self.c.rigid.x_cyl_max[nb]),
        ]);
        self.say(&[
            Item::S("z_cyl_min, z_cyl_max    "),
            Item::R4(z_cyl_min),
            Item::R4(self.c.rigid.z_cyl_max[nb]),
        ]);

        let N_start = nint64(x_cyl_min as f64 / dx) + 1;
        let N_finish = nint64((x_cyl_min + X) as f64 / dx) + 1;
        let L_start = nint64(z_cyl_min as f64 / dz_v) + 1;
        let L_finish = nint64((z_cyl_min + Z) as f64 / dz_v) + 1;
        self.say(&[
            Item::S("N_start, N_finish       "),
            Item::I(N_start),
            Item::I(N_finish),
        ]);
        self.say(&[
            Item::S("L_start, L_finish       "),
            Item::I(L_start),
            Item::I(L_finish),
        ]);

        let x = ((N_start - 1) as f64 * dx) as f32;
        let mut z = ((L_start - 1) as f64 * dz_v) as f32;

        if z < z_cyl_min {
            self.say(&[]);
            self.say_str("Adjusting z_min of object");
            z = z_cyl_min;
            self.say(&[]);
        }

        z = (z as f64 - dz_v) as f32;

        self.say(&[Item::S("Initial x,z "), Item::R4(x), Item::R4(z)]);

        ([N_start, N_finish, L_start, L_finish], (x, z))
    }

    /// FloatingSquare_Particles: one layer of particles round the outline,
    /// side by side (left upwards, top rightwards, right downwards, bottom
    /// leftwards), each side linked to its neighbours.
    fn square_outline(
        &mut self,
        nn: &mut i32,
        nb: usize,
        n: [i32; 4],
        start: (f32, f32),
        d: (f64, f32, f64),
    ) {
        let [N_start, N_finish, L_start, L_finish] = n;
        let (mut x, mut z) = start;
        let (dx, dy, dz_v) = d;
        let (xc, zc) = (self.c.rigid.Box_XC[nb], self.c.rigid.Box_ZC[nb]);

        // Side 1: the left side, upwards.
        let ntemp = *nn;
        for k in L_start..=L_finish {
            z = (z as f64 + dz_v) as f32;
            self.floating_body_particle(nn, nb, x, z, xc, zc, dx, dy, dz_v);
            self.side_links(*nn, k, L_start, L_finish);
        }
        self.close_side(ntemp, *nn);

        // Side 2: the top, rightwards.
        x = (x as f64 - dx) as f32;
        let ntemp = *nn;
        for i in N_start..=N_finish {
            x = (x as f64 + dx) as f32;
            self.floating_body_particle(nn, nb, x, z, xc, zc, dx, dy, dz_v);
            self.side_links(*nn, i, N_start, N_finish);
        }
        self.close_side(ntemp, *nn);

        // Side 3: the right side, downwards.
        z = (z as f64 + dz_v) as f32;
        let ntemp = *nn;
        for k in L_start..=L_finish {
            z = (z as f64 - dz_v) as f32;
            self.floating_body_particle(nn, nb, x, z, xc, zc, dx, dy, dz_v);
            self.side_links(*nn, k, L_start, L_finish);
        }
        self.close_side(ntemp, *nn);

        // Side 4: the bottom, leftwards.
        x = (x as f64 + dx) as f32;
        let ntemp = *nn;
        for i in N_start..=N_finish {
            x = (x as f64 - dx) as f32;
            self.floating_body_particle(nn, nb, x, z, xc, zc, dx, dy, dz_v);
            self.side_links(*nn, i, N_start, N_finish);
        }
        self.close_side(ntemp, *nn);
    }

    /// Port of Antifer_Particles: a symmetric trapezoidal (antifer) floating
    /// body, snapped to whole grid steps, one layer round its outline.
    pub fn Antifer_Particles(
        &mut self,
        nn: &mut i32,
        N1: i32,
        N: i32,
        M: i32,
        dx: f64,
        dy: f32,
        dz: &mut f64,
        beta: f32,
    ) -> Result<()> {
        let _ = (N1, N, M, beta);
        let dz_v = *dz;
        let nb = self.new_floating_body(2)?;
        let (xdiff_CofG, zdiff_CofG) = self.read_antifer_size(nb)?;
        let grid = self.snap_antifer_to_grid(nb, dx, dz_v)?;
        let CoG_temp = self.antifer_mass_and_inertia(nb, xdiff_CofG, zdiff_CofG);
        self.report_antifer(nb, (xdiff_CofG, zdiff_CofG), CoG_temp);
        self.antifer_outline(nn, nb, &grid, dx, dy, dz_v);

        self.c.rigid.nb_FB[nb] = *nn;
        self.say(&[Item::S("Object number: "), Item::I(self.c.rigid.num_FB)]);
        self.say(&[
            Item::S("no. of Object particles: nb_FB"),
            Item::I(self.c.rigid.nb_FB[nb]),
        ]);

        self.write_floating_body(nb);
        Ok(())
    }

    /// Antifer_Particles, dimensions: bottom, top and height, then the body's common inputs.
    fn read_antifer_size(&mut self, nb: usize) -> Result<(f32, f32)> {
        self.say_str("Enter square Antifer Dimensions");
        self.say_str("Lengths: Bottom, Top, Height");
        let (mut bot, mut top, mut hei) = (
            self.c.rigid.antiferBottom[nb],
            self.c.rigid.antiferTop[nb],
            self.c.rigid.antiferHeight[nb],
        );
        self.read(
            &mut [Slot::R4(&mut bot), Slot::R4(&mut top), Slot::R4(&mut hei)],
            "Antifer Lengths: Bottom, Top, Height",
        )?;
        self.say(&[Item::R4(bot), Item::R4(top), Item::R4(hei)]);
        {
            let c = &mut self.c;
            c.rigid.antiferBottom[nb] = bot;
            c.rigid.antiferTop[nb] = top;
            c.rigid.antiferHeight[nb] = hei;
            c.rigid.Antifer_HeightRatio[nb] = hei / bot;
            c.rigid.Antifer_XRatio[nb] = 0.5 * (1.0 - top / bot);
            c.rigid.XcylinderDimension[nb] = bot;
            c.rigid.ZcylinderDimension[nb] = hei;
        }
        self.say(&[Item::R4(bot), Item::R4(hei)]);
        let (x_BottomLeft, z_BottomLeft, xdiff_CofG, zdiff_CofG) = self.floating_body_inputs(nb)?;

        self.c.rigid.x_cyl_min[nb] = x_BottomLeft;
        self.c.rigid.x_cyl_max[nb] = x_BottomLeft + bot;
        self.c.rigid.z_cyl_min[nb] = z_BottomLeft;
        self.c.rigid.z_cyl_max[nb] = z_BottomLeft + hei;
        self.say_cyl_box(nb);
        Ok((xdiff_CofG, zdiff_CofG))
    }

    /// Antifer_Particles: print the body's bounding box.
    fn say_cyl_box(&mut self, nb: usize) {
        self.say(&[
            Item::S("x_cyl_min, x_cyl_max    "),
            Item::R4(self.c.rigid.x_cyl_min[nb]),
            Item::R4(self.c.rigid.x_cyl_max[nb]),
        ]);
        self.say(&[
            Item::S("z_cyl_min, z_cyl_max    "),
            Item::R4(self.c.rigid.z_cyl_min[nb]),
            Item::R4(self.c.rigid.z_cyl_max[nb]),
        ]);
    }

    /// Antifer_Particles, grid: the columns and layers of the outline, and the sizes snapped to them.
    fn snap_antifer_to_grid(&mut self, nb: usize, dx: f64, dz_v: f64) -> Result<AntiferGrid> {
        let bot = self.c.rigid.antiferBottom[nb];
        let hei = self.c.rigid.antiferHeight[nb];
        let x_cyl_min = self.c.rigid.x_cyl_min[nb];
        let z_cyl_min = self.c.rigid.z_cyl_min[nb];
        let XRatio = self.c.rigid.Antifer_XRatio[nb];
        let Xdim = self.c.rigid.XcylinderDimension[nb];
        let g = AntiferGrid {
            N_start_top: nint64((x_cyl_min + XRatio * bot) as f64 / dx),
            N_finish_top: nint64(((x_cyl_min + Xdim) - XRatio * bot) as f64 / dx),
            N_start_bottom: nint64(x_cyl_min as f64 / dx),
            N_finish_bottom: nint64((x_cyl_min + bot) as f64 / dx),
            L_start: nint64(z_cyl_min as f64 / dz_v),
            L_finish: nint64((z_cyl_min + hei) as f64 / dz_v),
            XRatio,
        };

        self.say(&[
            Item::S("N_start_top, N_finish_top        "),
            Item::I(g.N_start_top),
            Item::I(g.N_finish_top),
        ]);
        self.say(&[
            Item::S("N_start_bottom, N_finish_bottom  "),
            Item::I(g.N_start_bottom),
            Item::I(g.N_finish_bottom),
        ]);
        self.say(&[
            Item::S("L_start, L_finish       "),
            Item::I(g.L_start),
            Item::I(g.L_finish),
        ]);
        if g.L_finish == g.L_start {
            return Err(bad_input(
                self,
                format!(
                    "the antifer height {} is less than one particle layer (dz = {}): \
                     its sides cannot be generated",
                    hei, dz_v
                ),
            ));
        }

        self.say(&[]);
        self.say_str("Correcting antifer sizes to be integer dx & dz");
        {
            let c = &mut self.c;
            c.rigid.antiferBottom[nb] = ((g.N_finish_bottom - g.N_start_bottom) as f64 * dx) as f32;
            c.rigid.antiferTop[nb] = ((g.N_finish_top - g.N_start_top) as f64 * dx) as f32;
            c.rigid.antiferHeight[nb] = ((g.L_finish - g.L_start) as f64 * dz_v) as f32;
            c.rigid.x_cyl_min[nb] = (g.N_start_bottom as f64 * dx) as f32;
            c.rigid.x_cyl_max[nb] = (g.N_finish_bottom as f64 * dx) as f32;
            c.rigid.z_cyl_min[nb] = (g.L_start as f64 * dz_v) as f32;
            c.rigid.z_cyl_max[nb] = (g.L_finish as f64 * dz_v) as f32;
        }
        self.say_cyl_box(nb);
        self.say(&[]);
        Ok(g)
    }

    /// Antifer_Particles, mass: density, mass, inertia and the centre of gravity (x, z from the corner).
    fn antifer_mass_and_inertia(
        &mut self,
        nb: usize,
        xdiff_CofG: f32,
        zdiff_CofG: f32,
    ) -> (f32, f32) {
        let c = &mut self.c;
        c.rigid.cylinderDensity[nb] = c.phys.rho0 * c.rigid.FB_SpecificWeight[nb];
        c.rigid.bigMass[nb] = ((c.rigid.cylinderDensity[nb] * 0.5) * c.rigid.antiferHeight[nb])
            * (c.rigid.antiferBottom[nb] + c.rigid.antiferTop[nb]);
        let a_temp = c.rigid.antiferTop[nb];
        let b_temp = c.rigid.antiferBottom[nb];
        let h_temp = c.rigid.antiferHeight[nb];
        let a2_temp = powc32(a_temp, 2);
        let b2_temp = powc32(b_temp, 2);
        let h2_temp = powc32(h_temp, 2);
        let ab_temp = a_temp * b_temp;
        // Moment of inertia of a symmetric trapezoid about its centroid.
        let sum = 16.0 * h2_temp * ab_temp
            + 4.0 * h2_temp * b2_temp
            + 4.0 * h2_temp * a2_temp
            + 3.0 * a2_temp * a2_temp
            + 6.0 * a2_temp * b2_temp
            + 6.0 * ab_temp * a_temp
            + 6.0 * ab_temp * b_temp
            + 3.0 * b2_temp * b2_temp;
        c.rigid.bigInertiaYY[nb] = c.rigid.cylinderDensity[nb] * sum / (144.0 * (a_temp + b_temp));
        c.rigid.Antifer_CoG_Z_ratio[nb] = (2.0 * c.rigid.antiferTop[nb]
            + c.rigid.antiferBottom[nb])
            / (3.0 * (c.rigid.antiferBottom[nb] + c.rigid.antiferTop[nb]));
        let x_CoG_temp = 0.5 * c.rigid.antiferBottom[nb];
        let z_CoG_temp = c.rigid.antiferHeight[nb] * c.rigid.Antifer_CoG_Z_ratio[nb];
        let ang = c.rigid.body_Angle[nb];
        c.rigid.Box_XC[nb] =
            c.rigid.x_cyl_min[nb] + x_CoG_temp * ang.cos() - z_CoG_temp * ang.sin();
        c.rigid.Box_ZC[nb] =
            c.rigid.z_cyl_min[nb] + x_CoG_temp * ang.sin() + z_CoG_temp * ang.cos();
        c.rigid.Box_XC[nb] += xdiff_CofG;
        c.rigid.Box_ZC[nb] += zdiff_CofG;
        // Parallel axis theorem for the shifted centre of gravity.
        c.rigid.bigInertiaYY[nb] +=
            c.rigid.bigMass[nb] * (powc32(xdiff_CofG, 2) + powc32(zdiff_CofG, 2));
        (x_CoG_temp, z_CoG_temp)
    }

    /// Antifer_Particles, report: the body's sizes, mass, inertia and initial motion.
    fn report_antifer(
        &mut self,
        nb: usize,
        (xdiff_CofG, zdiff_CofG): (f32, f32),
        (x_CoG_temp, z_CoG_temp): (f32, f32),
    ) {
        self.say(&[]);
        self.say_str("-- Generating Antifer --");
        self.say(&[
            Item::S("Floating Body Number : "),
            Item::I(self.c.rigid.num_FB),
        ]);
        self.say_str("Initial Conditions:");
        self.say(&[
            Item::S("antiferBottom  "),
            Item::R4(self.c.rigid.antiferBottom[nb]),
        ]);
        self.say(&[
            Item::S("antiferTop     "),
            Item::R4(self.c.rigid.antiferTop[nb]),
        ]);
        self.say(&[
            Item::S("antiferHeight  "),
            Item::R4(self.c.rigid.antiferHeight[nb]),
        ]);
        let c = self.c.body_report(nb);
        self.say(&[Item::S("cylinderDensity         "), Item::R4(c.density)]);
        self.say(&[Item::S("bigMass                 "), Item::R4(c.mass)]);
        self.say(&[Item::S("bigInertiaYY            "), Item::R4(c.inertia)]);
        self.say(&[Item::S("xdiff_CofG              "), Item::R4(xdiff_CofG)]);
        self.say(&[Item::S("zdiff_CofG              "), Item::R4(zdiff_CofG)]);
        self.say(&[
            Item::S("Box_XC, Box_ZC          "),
            Item::R4(c.xc),
            Item::R4(c.zc),
        ]);
        self.say(&[
            Item::S("bigU, bigW              "),
            Item::R4(c.u),
            Item::R4(c.w),
        ]);
        self.say(&[
            Item::S("body_Angle, bigOmega    "),
            Item::R4(c.angle),
            Item::R4(c.omega),
        ]);
        self.say(&[
            Item::S("x_CoG_temp, z_CoG_temp "),
            Item::R4(x_CoG_temp),
            Item::R4(z_CoG_temp),
        ]);
    }

    /// Antifer_Particles, particles: the four sides of the outline, each closed on itself.
    fn antifer_outline(
        &mut self,
        nn: &mut i32,
        nb: usize,
        g: &AntiferGrid,
        dx: f64,
        dy: f32,
        dz_v: f64,
    ) {
        let (L_start, L_finish) = (g.L_start, g.L_finish);
        let x_cyl_min = self.c.rigid.x_cyl_min[nb];
        let z_cyl_min = self.c.rigid.z_cyl_min[nb];
        let bot = self.c.rigid.antiferBottom[nb];
        // Horizontal step of a sloping side per layer.
        let step = || g.XRatio * bot / (L_finish - L_start) as f32;

        let mut x = (g.N_start_bottom as f64 * dx - step() as f64) as f32;
        let mut z = ((L_start - 1) as f64 * dz_v) as f32;

        self.say(&[Item::S("Initial x,z "), Item::R4(x), Item::R4(z)]);

        // Points rotate about the bottom-left corner.
        let (xo, zo) = (x_cyl_min, z_cyl_min);

        // Side 1: the left slope, upwards.
        let ntemp = *nn;
        for k in L_start..=L_finish {
            x += step();
            z = (z as f64 + dz_v) as f32;
            self.floating_body_particle(nn, nb, x, z, xo, zo, dx, dy, dz_v);
            self.side_links(*nn, k, L_start, L_finish);
        }
        self.close_side(ntemp, *nn);

        // Side 2: the top, rightwards.
        x = (x as f64 - dx) as f32;
        let ntemp = *nn;
        for i in g.N_start_top..=g.N_finish_top {
            x = (x as f64 + dx) as f32;
            self.floating_body_particle(nn, nb, x, z, xo, zo, dx, dy, dz_v);
            self.side_links(*nn, i, g.N_start_top, g.N_finish_top);
        }
        self.close_side(ntemp, *nn);

        // Side 3: the right slope, downwards.
        x -= step();
        z = (z as f64 + dz_v) as f32;
        let ntemp = *nn;
        for k in (L_start..=L_finish).rev() {
            x += step();
            z = (z as f64 - dz_v) as f32;
            self.floating_body_particle(nn, nb, x, z, xo, zo, dx, dy, dz_v);
            self.side_links(*nn, k, L_start, L_finish);
        }
        self.close_side(ntemp, *nn);

        // Side 4: the bottom, leftwards, leaving out the corner side 1 placed.
        x = (x as f64 + dx) as f32;
        let ntemp = *nn;
        for i in (g.N_start_bottom..=g.N_finish_bottom).rev() {
            x = (x as f64 - dx) as f32;
            if x > x_cyl_min {
                self.floating_body_particle(nn, nb, x, z, xo, zo, dx, dy, dz_v);
                self.side_links(*nn, i, g.N_start_bottom, g.N_finish_bottom);
            }
        }
        self.close_side(ntemp, *nn);
    }

    /// Port of Tetrapod_Particles: not implemented in the original either.
    pub fn Tetrapod_Particles(
        &mut self,
        nn: &mut i32,
        N1: i32,
        N: i32,
        M: i32,
        dx: f64,
        dy: f32,
        dz: &mut f64,
        beta: f32,
    ) -> Result<()> {
        let _ = (nn, N1, N, M, dx, dy, dz, beta);
        self.say(&[]);
        self.say_str("Invalid Option ");
        self.say_str(" Not yet coded");
        Err(bad_input(
            self,
            "tetrapod floating bodies are not implemented (nor in the original)",
        ))
    }
}

/// The per-body values the screen report prints.
struct BodyReport {
    density: f32,
    mass: f32,
    inertia: f32,
    xc: f32,
    zc: f32,
    u: f32,
    w: f32,
    angle: f32,
    omega: f32,
}

impl super::common::Common {
    fn body_report(&self, nb: usize) -> BodyReport {
        BodyReport {
            density: self.rigid.cylinderDensity[nb],
            mass: self.rigid.bigMass[nb],
            inertia: self.rigid.bigInertiaYY[nb],
            xc: self.rigid.Box_XC[nb],
            zc: self.rigid.Box_ZC[nb],
            u: self.rigid.bigU[nb],
            w: self.rigid.bigW[nb],
            angle: self.rigid.body_Angle[nb],
            omega: self.rigid.bigOmega[nb],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    /// A fresh folder for a test's input files.
    fn temp_dir(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!(
            "sphysics-moving-obj-{}-{}",
            tag,
            std::process::id()
        ));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    /// A generator reading `input` with the state box/beach leave behind.
    fn gen(input: &str, dir: &std::path::Path, iBC: i32) -> Gen {
        let mut g = Gen::new("case.txt", input, Box::new(std::io::sink()), dir);
        g.c.phys.pi = 4.0 * 1f32.atan();
        g.c.normals.iBC = iBC;
        g.c.phys.rho0 = 1000.0;
        g
    }

    fn file(g: &Gen, name: &str) -> String {
        let (_, b) = g.files().filter(|(n, _)| *n == name).last().unwrap();
        String::from_utf8(b.to_vec()).unwrap()
    }

    const PADDLE_INPUT: &str = "3  paddle type\n0.0  centre\npaddle.dat  file\n0.5  SWL\n\
        0.0,0.1  ZZmin ZZmax\n0.0  twavemaker\n1  Nfreq\n0.0  stroke\n0\n0\n0\n";

    #[test]
    fn prescribed_paddle_starts_at_first_row() {
        let d = temp_dir("paddle");
        std::fs::write(
            d.join("paddle.dat"),
            "0.00\t0.125\t-0.03\n0.05\t0.1279\t-0.02\n",
        )
        .unwrap();
        let mut g = gen(PADDLE_INPUT, &d, 1);
        g.open(66, "wavemaker");
        let mut nn = 10;
        g.wavemaker(&mut nn, 0.02, 0.0, 0.02, 0.0, 0.0).unwrap();
        // L = 0..=5: one repulsive layer of six particles at x = 0.125.
        assert_eq!(nn, 16);
        assert_eq!(g.c.moving.X_PaddleStart_3, 0.125);
        for k in 11..=16 {
            assert_eq!(g.c.part.xp[k], 0.125f32 as f64);
            assert_eq!(g.c.part.zp[k], (k - 11) as f64 * 0.02);
        }
        assert_eq!(g.c.normals.iBP_Pointer_Info[11][3..], [12, 11]);
        assert_eq!(g.c.normals.iBP_Pointer_Info[16][3..], [16, 15]);
        let w = file(&g, "wavemaker");
        let lines: Vec<&str> = w.lines().collect();
        assert_eq!(lines[0], "           3");
        assert_eq!(lines[1], "          11");
        assert_eq!(lines[2], "          16");
        assert_eq!(lines[9], format!(" {:<40}", "paddle.dat"));
        assert!(!g.is_open(66), "the wavemaker closes its unit");
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn missing_paddle_file_is_named() {
        let d = temp_dir("nofile");
        let mut g = gen(PADDLE_INPUT, &d, 1);
        g.open(66, "wavemaker");
        let mut nn = 0;
        let e = g.wavemaker(&mut nn, 0.02, 0.0, 0.02, 0.0, 0.0).unwrap_err();
        assert_eq!(e.file, "paddle.dat");
        assert!(e.message.contains("prescribed paddle motion"), "{}", e);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn non_numeric_paddle_row_names_file_and_line() {
        let d = temp_dir("badrow");
        std::fs::write(d.join("paddle.dat"), "\n0 0.1 0\n0.05 0.2 x1\n").unwrap();
        let mut g = gen(PADDLE_INPUT, &d, 1);
        g.open(66, "wavemaker");
        let mut nn = 0;
        let e = g.wavemaker(&mut nn, 0.02, 0.0, 0.02, 0.0, 0.0).unwrap_err();
        assert_eq!((e.file.as_str(), e.line), ("paddle.dat", Some(3)));
        assert!(e.message.contains("x1"), "{}", e);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn bad_paddle_type_is_an_error() {
        let d = std::env::temp_dir();
        let mut g = gen("4  paddle type\n", &d, 1);
        g.open(66, "wavemaker");
        let mut nn = 0;
        let e = g.wavemaker(&mut nn, 0.02, 0.0, 0.02, 0.0, 0.0).unwrap_err();
        assert_eq!((e.file.as_str(), e.line), ("case.txt", Some(1)));
        assert!(e.message.contains("paddle type = 4"), "{}", e);
    }

    #[test]
    fn second_wavemaker_goes_to_fort_66() {
        let d = std::env::temp_dir();
        let one = "1\n0.1\n0.0,0.04\n0.0\n1\n0.05\n1.4\n0\n0\n";
        let mut g = gen(&format!("{one}{one}"), &d, 1);
        g.open(66, "wavemaker");
        let mut nn = 0;
        g.wavemaker(&mut nn, 0.02, 0.0, 0.02, 0.0, 0.0).unwrap();
        g.wavemaker(&mut nn, 0.02, 0.0, 0.02, 0.0, 0.0).unwrap();
        assert_eq!(nn, 6);
        assert!(file(&g, "wavemaker").starts_with("           1\n           1\n           3\n"));
        assert!(file(&g, "fort.66").starts_with("           1\n           4\n           6\n"));
    }

    #[test]
    fn more_than_100_frequencies() {
        let d = std::env::temp_dir();
        let mut s = String::from("1\n0.1\n0.0,0.02\n0.0\n150\n");
        for n in 0..150 {
            s.push_str(&format!("{}\n1.0\n0\n0\n", n as f32 * 0.001));
        }
        let mut g = gen(&s, &d, 2);
        g.open(66, "wavemaker");
        let mut nn = 0;
        g.wavemaker(&mut nn, 0.02, 0.0, 0.02, 0.0, 0.0).unwrap();
        assert_eq!(g.c.moving.A_wavemaker[150], 149.0f32 * 0.001);
        assert_eq!(file(&g, "wavemaker").lines().count(), 11 + 4 * 150);
    }

    #[test]
    fn dalrymple_paddle_first_staggered_x_is_zero_based() {
        // Below ZZmin no paddle particle is placed, but the staggered one is,
        // at the x the reference build reads for the not yet set XX_extra (0).
        let d = std::env::temp_dir();
        let mut g = gen("1\n0.1\n0.0,0.04\n0.0\n1\n0.05\n1.4\n0\n0\n", &d, 2);
        g.open(66, "wavemaker");
        let mut nn = 0;
        g.wavemaker(&mut nn, 0.02, 0.0, 0.02, 0.0, 0.0).unwrap();
        assert_eq!(nn, 4);
        assert_eq!(g.c.part.xp[1], 0.5f32 as f64 * 0.02);
        assert_eq!(g.c.part.xp[2], 0.1f32 as f64);
        assert_eq!(g.c.part.xp[3], 0.1f32 as f64 + 0.5f32 as f64 * 0.02);
    }

    #[test]
    fn gate_record() {
        let d = std::env::temp_dir();
        let mut g = gen("0.388\n0.,0.02\n0.,1.5\n0\n", &d, 2);
        g.open(77, "gate");
        let mut nn = 100;
        g.gate(&mut nn, 0.005, 0.0, 0.005, 0.0, 0.0).unwrap();
        g.close(77);
        // k = 0..=4 plus four staggered particles below ZZmax.
        assert_eq!(nn, 109);
        assert_eq!(
            file(&g, "gate"),
            "         101\n         109\n   0.00000000       1.50000000    \n   0.00000000    \n"
        );
    }

    #[test]
    fn floating_square_record_and_outline() {
        let d = temp_dir("square");
        let input = "1\n0.06,0.06\n1.0\n2.38,0.16\n0.0,0.0\n0.0,0.0\n0.0,0.0\n0.20\n";
        let mut g = gen(input, &d, 1);
        g.open(88, "Floating_Bodies.txt");
        let mut nn = 518;
        let mut dz = 0.01;
        g.FloatingBodies_Particles(&mut nn, 200, 475, 0, 0.01, 0.0, &mut dz, 0.0)
            .unwrap();
        g.close(88);
        // Four sides of seven points each.
        assert_eq!(nn, 546);
        assert_eq!(dz, 0.01, "the original never changes dz here");
        let f = file(&g, "Floating_Bodies.txt");
        let want = "           1\n   3.59999990    \n   2.15999992E-03\n   \
            5.99999987E-02   5.99999987E-02\n   1000.00000    \n   1.00000000    \n  \
            0.200000003    \n   2.41000009      0.189999998    \n   0.00000000       \
            0.00000000       0.00000000    \n         546\n";
        assert_eq!(f, want);
    }

    #[test]
    fn unsupported_floating_types_are_errors() {
        let d = std::env::temp_dir();
        for t in [0, 3, 4, 7] {
            let mut g = gen(&format!("{t}\n"), &d, 1);
            g.open(88, "Floating_Bodies.txt");
            let mut nn = 0;
            let mut dz = 0.01;
            let e = g
                .FloatingBodies_Particles(&mut nn, 0, 0, 0, 0.01, 0.0, &mut dz, 0.0)
                .unwrap_err();
            assert_eq!(e.line, Some(1), "type {t}: {e}");
        }
    }
}
