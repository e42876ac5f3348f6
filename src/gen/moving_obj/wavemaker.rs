//! The generator's wavemaker (port of wavemaker): the paddle's type, shape, extent and waves read
//! from the case file, its particles placed, and the `wavemaker` file written.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::*;

impl Gen {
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
    pub(super) fn read_paddle_type(&mut self) -> Result<i32> {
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
    pub(super) fn read_paddle_shape(&mut self, i_paddleType: i32) -> Result<String> {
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
    pub(super) fn read_wavemaker_extent(&mut self) -> Result<(f64, f64, f32)> {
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
    pub(super) fn read_wave_components(&mut self, i_paddleType: i32) -> Result<()> {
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
    pub(super) fn place_paddle_particles(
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
    pub(super) fn paddle_x(&self, k: i32, dz: f64) -> f64 {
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
    pub(super) fn paddle_two_layers(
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
    pub(super) fn paddle_one_layer(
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
    pub(super) fn write_wavemaker_file(&mut self, twavemaker: f32, paddle_fileName: &str) {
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
}
