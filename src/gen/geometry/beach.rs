//! Port of beach: a flat bed followed by a slope, with its walls, wavemaker, Raichlen wedge,
//! floating bodies, water on both parts and a solitary wave.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::*;

impl Gen {
    /// beach: the flat bed's length (the slope takes the rest of the tank,
    /// vlx2) and the slope, read in degrees, checked; vlx1, vlx2 and the
    /// slope in radians.
    pub(super) fn read_flat_bed_and_slope(&mut self) -> Result<(f32, f32, f32)> {
        self.say_str(" Length of the flat bed before beach ?? ");
        let mut vlx1 = self.c.domain.vlx1;
        self.read(
            &mut [Slot::R4(&mut vlx1)],
            "Length of the flat bed before beach ??",
        )?;
        self.c.domain.vlx1 = vlx1;
        self.say(&[Item::R4(vlx1)]);
        self.c.domain.vlx2 = self.c.domain.vlx - self.c.domain.vlx1;
        let (v1, v2, v) = (self.c.domain.vlx1, self.c.domain.vlx2, self.c.domain.vlx);
        self.say(&[Item::S("vlx1 "), Item::R4(v1)]);
        self.say(&[Item::S("vlx2 "), Item::R4(v2)]);
        self.say(&[Item::S("vlx  "), Item::R4(v)]);

        self.say_str(" Slope (deg) of the inclined plane ( beta ) ?? ");
        let mut beta_deg = 0f32;
        self.read(
            &mut [Slot::R4(&mut beta_deg)],
            "Slope (deg) of the inclined plane ( beta ) ??",
        )?;
        self.say(&[Item::S("beta_deg "), Item::R4(beta_deg)]);
        check_slope(self, "the beach slope beta", beta_deg)?;
        let beta = beta_deg * self.c.phys.pi / 180.0f32;
        Ok((vlx1, v2, beta))
    }

    /// Port of beach: a flat bed of length vlx1 followed by a slope of
    /// `beta` degrees, with optional wavemaker, obstacles, gate, Raichlen
    /// wedge, floating bodies, water on both parts and a solitary wave.
    pub fn beach(
        &mut self,
        g: f32,
        expont: f32,
        dx: &mut f64,
        dy: &mut f32,
        dz: &mut f64,
    ) -> Result<()> {
        let (vlx, vlz) = self.tank_and_spacing("--- Generating 2-D Beach ---", dx, dy, dz)?;
        let (dx, dy) = (*dx, *dy);

        let (vlx1, v2, beta) = self.read_flat_bed_and_slope()?;

        let N = nint64(vlx as f64 / dx);
        let N1 = nint64(vlx1 as f64 / dx);
        let _N2 = nint64(v2 as f64 / dx);
        let M = 0;
        let L = nint64(vlz as f64 / *dz);

        self.read_periodicity()?;
        let per = self.c.domain.i_periodicOBs;
        if per[1] == 1 || per[3] == 1 {
            self.say(&[]);
            self.say_str("Periodic Boundaries in X & Z-Directions");
            self.say_str("Not yet activated in code");
            self.say(&[]);
            return Err(self.bad_line(format!(
                "periodic boundaries in X or Z ({} {} {}) are not available for a beach",
                per[1], per[2], per[3]
            )));
        }
        self.check_periodic_values(per)?;

        self.say(&[
            Item::S(" Dimension (pixels)"),
            Item::I(N),
            Item::I(M),
            Item::I(L),
        ]);
        let mut nn = 0;
        let iw = self.ask_i(" If wavemaker will be added, left wall is not needed", 0)?;
        self.c.moving.iopt_wavemaker = iw;
        self.beach_walls(&mut nn, iw, [N1, N, M, L], (dx, dy, *dz), beta);

        self.obstacles(&mut nn, dx, dy, *dz, beta, "inside the beach")?;
        self.c.moving.nbf = nn;
        self.say(&[Item::S("No of B. Fixed Particles"), Item::I(nn)]);

        self.open(66, "wavemaker");
        self.wr(66, &[Item::I(iw)]);
        // a copy: fill_part still needs iopt_wavemaker
        let mut iopt_wavemaker_temp = iw;
        while iopt_wavemaker_temp == 1 {
            self.say_str(" Just in Y direction");
            self.wavemaker(&mut nn, dx, dy, *dz, beta, 0.0)?;
            iopt_wavemaker_temp = self.ask_i(
                " Add another wavemaker For beach (1=y)",
                iopt_wavemaker_temp,
            )?;
        }
        self.close(66);

        self.gates(&mut nn, dx, dy, *dz, beta, 0.0, "inside the beach")?;
        self.beach_wedge(&mut nn, [N1, N, M], (dx, dy, *dz), beta)?;

        self.floating_bodies(&mut nn, N1, N, M, dx, dy, dz, beta)?;
        self.c.domain.nb = nn;
        self.say(&[Item::S("No of B. Particles"), Item::I(nn)]);

        let e = self.beach_water(&mut nn, g, expont, (dx, dy, *dz), beta)?;
        self.finish_pressures(nn, 1, &e, expont, g, (dx, dy, *dz));
        Ok(())
    }

    /// beach: the left wall (not with a wavemaker), the right wall from the
    /// slope's foot, the flat bed and the slope.
    pub(super) fn beach_walls(
        &mut self,
        nn: &mut i32,
        iw: i32,
        n: [i32; 4],
        d: (f64, f32, f64),
        beta: f32,
    ) {
        let [N1, N, M, L] = n;
        let (dx, dy, dz) = d;
        let per = self.c.domain.i_periodicOBs;
        if per[1] != 1 && iw != 1 {
            self.boundaries_left(nn, 0, N1, M, L, dx, dy, dz, 0.0, 0.0);
        }
        if per[1] != 1 {
            self.boundaries_right(nn, N1, N, M, L, dx, dy, dz, beta, 0.0);
        }
        if per[3] != 1 {
            self.boundaries_bottom(nn, 0, N1, M, L, dx, dy, dz, 0.0, 0.0);
            if beta > 0.0 {
                self.boundaries_bottom(nn, N1, N, M, L, dx, dy, dz, beta, 0.0);
            }
        }
    }

    /// beach: the Raichlen wedge sliding down the slope, if the case file
    /// asks for one (never with a wavemaker); the answer goes to
    /// Tsunami_Landslide.txt.
    pub(super) fn beach_wedge(
        &mut self,
        nn: &mut i32,
        n: [i32; 3],
        d: (f64, f32, f64),
        beta: f32,
    ) -> Result<()> {
        let [N1, N, M] = n;
        let (dx, dy, dz) = d;
        self.open(88, "Tsunami_Landslide.txt");
        let irw = self.ask_i(" Add slidingWedge ?", 0)?;
        self.c.moving.iopt_RaichlenWedge = irw;
        self.wr(88, &[Item::I(irw)]);
        if irw == 1 && self.c.moving.iopt_wavemaker == 1 {
            self.say_str("Cannot have Raichlen Wedge and wavemaker");
            self.say_str(" at the same time");
            return Err(self.bad_line(
                "cannot have a Raichlen wedge and a wavemaker at the same time".to_string(),
            ));
        }
        if irw == 1 {
            self.RaichlenWedge_Particles(nn, N1, N, M, dx, dy, dz, beta)?;
        }
        self.close(88);
        Ok(())
    }

    /// beach: water on the flat part, on the slope and a solitary wave, each
    /// if the case file asks for it; the water box of the last one filled
    /// (with none filled the original hands uninitialised locals on).
    pub(super) fn beach_water(
        &mut self,
        nn: &mut i32,
        g: f32,
        expont: f32,
        d: (f64, f32, f64),
        beta: f32,
    ) -> Result<Extent> {
        let (dx, dy, dz) = d;
        let mut e = Extent::default();
        if self.ask_i(" Add water in the flat region ?? (1=y)", 0)? == 1 {
            self.fill_part(nn, &mut e, g, dx, dy, dz, expont, 0.0, 0.0)?;
        }
        if self.ask_i(" Add water in the inclined region ?? (1=y)", 0)? == 1 {
            self.fill_part(nn, &mut e, g, dx, dy, dz, expont, beta, 0.0)?;
        }
        if self.ask_i(" Add a solitary wave ?? (1=y)", 0)? == 1 {
            self.wave(nn, &mut e, g, dx, dy, dz, expont)?;
        }
        Ok(e)
    }
}
