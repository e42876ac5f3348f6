//! Geometry: port of box, beach and external_geometry.
//!
//! `dx`, `dz` are DOUBLE PRECISION dummies of the main program; they are
//! `&mut` here because box and beach read them (and a floating square body
//! may change `dz`), which flows back to INDAT.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::fluid_particles::Extent;
use super::Gen;
use crate::error::{Error, Result};
use crate::fortran::intrinsics::{fmax, fmin, nint64};
use crate::fortran::{Item, Slot};

/// A slope in degrees must be finite and less than 90 in size (its tangent
/// places the bed particles).
fn check_slope(g: &mut Gen, what: &'static str, deg: f32) -> Result<()> {
    g.require(what, deg, deg.abs() < 90.0, "between -90 and 90 degrees")?;
    g.slope_read = Some((g.inp.line().max(1), what, deg));
    Ok(())
}

impl Gen {
    /// Port of box: a rectangular tank with walls, obstacles, moving objects
    /// and fluid.
    pub fn box_(
        &mut self,
        g: f32,
        expont: f32,
        dx: &mut f64,
        dy: &mut f32,
        dz: &mut f64,
    ) -> Result<()> {
        let (vlx, vlz) = self.tank_and_spacing("--- Generating 2-D Box ---", dx, dy, dz)?;
        self.c.domain.vly = 0.0;
        let (dx, dy, dz) = (*dx, *dy, dz);

        let beta = self.read_floor_inclination()?;
        let theta: f32 = 0.0;

        let N = nint64(vlx as f64 / dx);
        let M = 0;
        let L = nint64(vlz as f64 / *dz);
        // N1 is never set in box; only the Raichlen wedge (never built in a
        // box) would print it.
        let N1 = 0;

        self.say(&[
            Item::S(" Dimension (pixels)"),
            Item::I(N),
            Item::I(M),
            Item::I(L),
        ]);
        self.read_periodicity()?;
        let per = self.c.domain.i_periodicOBs;
        self.check_periodic_values(per)?;

        let mut nn = 0;
        if per[1] != 1 {
            self.boundaries_left(&mut nn, 0, N1, M, L, dx, dy, *dz, beta, theta);
            self.boundaries_right(&mut nn, 0, N, M, L, dx, dy, *dz, beta, theta);
        }
        if per[3] != 1 {
            self.boundaries_bottom(&mut nn, 0, N, M, L, dx, dy, *dz, beta, theta);
        }
        self.box_walls(&mut nn, dx, dy, *dz, beta, theta)?;
        self.obstacles(&mut nn, dx, dy, *dz, beta, "inside the box")?;
        self.c.moving.nbf = nn;
        self.say(&[Item::S("No of B. Fixed Particles"), Item::I(nn)]);
        self.box_wavemakers(&mut nn, dx, dy, *dz, beta, theta)?;
        self.gates(&mut nn, dx, dy, *dz, beta, theta, "inside the box")?;

        self.open(88, "Tsunami_Landslide.txt");
        self.c.moving.iopt_RaichlenWedge = 0;
        self.wr(88, &[Item::I(0)]);
        self.close(88);

        self.floating_bodies(&mut nn, N1, N, M, dx, dy, dz, beta)?;
        self.c.domain.nb = nn;
        self.say(&[Item::S("No of B. Particles"), Item::I(nn)]);

        let mut i_correct_pb = 0;
        let mut e = Extent::default();
        let dz = *dz;
        self.fluid_particles(
            &mut nn,
            N,
            M,
            L,
            dx,
            dy,
            dz,
            expont,
            g,
            &mut i_correct_pb,
            &mut e,
            beta,
            theta,
        )?;
        self.finish_pressures(nn, i_correct_pb, &e, expont, g, (dx, dy, dz));
        self.say_str("End");
        Ok(())
    }

    /// box: the floor's inclination, read in degrees, checked, and
    /// returned in radians.
    fn read_floor_inclination(&mut self) -> Result<f32> {
        self.say_str(" Inclination of floor in X ( beta ) ?? ");
        let mut beta_deg = 0f32;
        self.read(
            &mut [Slot::R4(&mut beta_deg)],
            "Inclination of floor in X ( beta ) ??",
        )?;
        self.say(&[Item::R4(beta_deg)]);
        check_slope(self, "the floor inclination beta", beta_deg)?;
        let beta = beta_deg * self.c.phys.pi / 180.0;
        Ok(beta)
    }

    /// beach: the flat bed's length (the slope takes the rest of the tank,
    /// vlx2) and the slope, read in degrees, checked; vlx1, vlx2 and the
    /// slope in radians.
    fn read_flat_bed_and_slope(&mut self) -> Result<(f32, f32, f32)> {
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

    /// box: the tank's size and the particle spacing, read and echoed after
    /// the routine's title (box and beach start alike).
    fn tank_and_spacing(
        &mut self,
        title: &str,
        dx: &mut f64,
        dy: &mut f32,
        dz: &mut f64,
    ) -> Result<(f32, f32)> {
        self.c.phys.pi = 4.0f32 * 1.0f32.atan();
        self.say(&[]);
        self.say_str(title);
        self.say(&[]);

        self.say_str(" Box dimension LX,LZ?");
        let (mut vlx, mut vlz) = (self.c.domain.vlx, self.c.domain.vlz);
        self.read(
            &mut [Slot::R4(&mut vlx), Slot::R4(&mut vlz)],
            "Box dimension LX,LZ?",
        )?;
        self.c.domain.vlx = vlx;
        self.c.domain.vlz = vlz;
        self.say(&[Item::R4(vlx), Item::R4(vlz)]);

        self.say_str(" Spacing dx,dz?");
        self.read(&mut [Slot::R8(dx), Slot::R8(dz)], "Spacing dx,dz?")?;
        self.say(&[Item::R8(*dx), Item::R8(*dz)]);
        *dy = 0.0;
        self.check_spacing(*dx, *dz)?;
        Ok((vlx, vlz))
    }

    /// Each periodicity answer is 0 or 1 (box and beach).
    fn check_periodic_values(&mut self, per: [i32; 4]) -> Result<()> {
        if [per[1], per[2], per[3]].iter().any(|&v| v != 0 && v != 1) {
            self.say(&[]);
            self.say_str("Not a valid Periodic Boundaries Option");
            self.say(&[]);
            return Err(self.bad_line(format!(
                "not a valid periodic boundaries option: {} {} {} (each must be 0 or 1)",
                per[1], per[2], per[3]
            )));
        }
        Ok(())
    }

    /// box: the walls inside the tank, one after another while the case
    /// file asks for another.
    #[allow(clippy::too_many_arguments)]
    fn box_walls(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
    ) -> Result<()> {
        let mut iopt_addwall = self.ask_i(" Add wall inside the box (1=y)", 0)?;
        while iopt_addwall == 1 {
            self.wall(nn, dx, dy, dz, beta, theta)?;
            iopt_addwall = self.ask_i(" Add another wall inside the box (1=y)", iopt_addwall)?;
        }
        Ok(())
    }

    /// box: the wavemakers, one after another while the case file asks for
    /// another; the first answer goes to the `wavemaker` file.
    #[allow(clippy::too_many_arguments)]
    fn box_wavemakers(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
    ) -> Result<()> {
        self.open(66, "wavemaker");
        let iw = self.ask_i(" Add wavemaker inside the box (1=y)", 0)?;
        self.c.moving.iopt_wavemaker = iw;
        self.wr(66, &[Item::I(iw)]);
        while self.c.moving.iopt_wavemaker == 1 {
            self.say_str(" Just in Y direction");
            self.wavemaker(nn, dx, dy, dz, beta, theta)?;
            let iw = self.c.moving.iopt_wavemaker;
            self.c.moving.iopt_wavemaker =
                self.ask_i(" Add another wavemaker inside the box (1=y)", iw)?;
        }
        self.close(66);
        Ok(())
    }

    /// box and beach end alike: the particle count, then the boundary
    /// particles' pressures (from the water's depth where `i_correct_pb`
    /// is 1).
    fn finish_pressures(
        &mut self,
        nn: i32,
        i_correct_pb: i32,
        e: &Extent,
        expont: f32,
        g: f32,
        d: (f64, f32, f64),
    ) {
        let (dx, dy, dz) = d;
        self.c.domain.np = nn;
        self.say(&[Item::S("No of Particles"), Item::I(nn)]);
        if i_correct_pb == 1 {
            self.correct_p_boundaries(
                expont, g, e.XXmin, e.XXmax, e.YYmin, e.YYmax, e.ZZmin, e.ZZmax, dx, dy, dz,
            );
        } else {
            self.p_boundaries(dx, dy, dz);
        }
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
    fn beach_walls(&mut self, nn: &mut i32, iw: i32, n: [i32; 4], d: (f64, f32, f64), beta: f32) {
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
    fn beach_wedge(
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
    fn beach_water(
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

    /// Port of external_geometry: particles read from INI_POS_VEL in the
    /// case folder (`np nb nbf`, `dx dz`, `lattice`, then `x z u w` for each
    /// particle, boundary particles first).
    pub fn external_geometry(&mut self, dx: &mut f64, dy: &mut f32, dz: &mut f64) -> Result<()> {
        let _ = dy;
        let i_correct_pb = 1;
        // expont and g are never set in the original routine: they are two
        // stack slots the reference build never writes, and they read as 0
        // there (with any INI_POS_VEL tried, every boundary particle gets
        // exactly rho0 and p = 0), so 0 it is here.
        let expont: f32 = 0.0;
        let g: f32 = 0.0;
        let name = "INI_POS_VEL";
        let (mut f, np, nb) = self.read_external_header(name, dx, dz)?;
        self.read_external_particles(&mut f, np, (*dx, *dz), (expont, g))?;

        // extent of the boundary
        let mut XXmax: f64 = -1.0e10f32 as f64;
        let mut ZZmax: f64 = -1.0e10f32 as f64;
        let mut XXmin: f64 = 1.0e10f32 as f64;
        let mut ZZmin: f64 = 1.0e10f32 as f64;
        for im in 1..=nb as usize {
            XXmax = fmax(XXmax, self.c.part.xp[im]);
            XXmin = fmin(XXmin, self.c.part.xp[im]);
            ZZmax = fmax(ZZmax, self.c.part.zp[im]);
            ZZmin = fmin(ZZmin, self.c.part.zp[im]);
        }
        if i_correct_pb == 1 {
            self.correct_p_boundaries(
                expont, g, XXmin, XXmax, 0.0, 0.0, ZZmin, ZZmax, *dx, 0.0, *dz,
            );
        } else {
            self.p_boundaries(*dx, *dy, *dz);
        }
        Ok(())
    }

    /// external_geometry: INI_POS_VEL's first records (the counts np, nb,
    /// nbf, the spacing and the lattice), checked and kept; the file open
    /// at the first particle, np and nb.
    fn read_external_header(
        &mut self,
        name: &str,
        dx: &mut f64,
        dz: &mut f64,
    ) -> Result<(crate::fortran::ListReader, i32, i32)> {
        if !self.path(name).exists() {
            return Err(Error::file(
                name,
                format!(
                    "geometry 3 (externally fixed geometry) reads the particles from {} in the case folder ({}), which does not exist",
                    name,
                    self.path(name).display()
                ),
            ));
        }
        let mut f = self.open_input(name)?;
        let (mut np, mut nb, mut nbf) = (0, 0, 0);
        f.read(
            &mut [Slot::I(&mut np), Slot::I(&mut nb), Slot::I(&mut nbf)],
            "np, nb, nbf",
        )?;
        f.read(&mut [Slot::R8(dx), Slot::R8(dz)], "dx, dz")?;
        let mut lattice = 0;
        f.read(&mut [Slot::I(&mut lattice)], "lattice (1 = SC, 2 = BCC)")?;
        if np < 0 || nb < 0 || nbf < 0 || nb > np || nbf > nb {
            return Err(Error::at(
                name,
                1,
                format!(
                    "particle counts np = {}, nb = {}, nbf = {} must satisfy 0 <= nbf <= nb <= np",
                    np, nb, nbf
                ),
            ));
        }
        if lattice != 1 && lattice != 2 {
            return Err(Error::at(
                name,
                f.line(),
                format!(
                    "lattice = {} is not a valid option (expected 1 SC or 2 BCC)",
                    lattice
                ),
            ));
        }
        self.c.domain.np = np;
        self.c.domain.nb = nb;
        self.c.moving.nbf = nbf;
        self.c.phys.lattice = lattice;
        self.c.phys.vnorm_mass = if lattice == 1 { 1.0 } else { 0.5 };
        Ok((f, np, nb))
    }

    /// external_geometry: each particle's x z u w from INI_POS_VEL, and its
    /// hydrostatic pressure.
    fn read_external_particles(
        &mut self,
        f: &mut crate::fortran::ListReader,
        np: i32,
        d: (f64, f64),
        eg: (f32, f32),
    ) -> Result<()> {
        let (dx, dz) = d;
        let (expont, g) = eg;
        for n in 1..=np {
            let k = n as usize;
            // grown as the records come, so a wrong count ends in a clear
            // end-of-file error rather than a huge allocation
            self.c.ensure_particle(k);
            let (mut x, mut z) = (self.c.part.xp[k], self.c.part.zp[k]);
            let (mut u, mut w) = (self.c.part.up[k], self.c.part.wp[k]);
            f.read(
                &mut [
                    Slot::R8(&mut x),
                    Slot::R8(&mut z),
                    Slot::R4(&mut u),
                    Slot::R4(&mut w),
                ],
                &format!("x z u w of particle {}", n),
            )?;
            self.c.part.xp[k] = x;
            self.c.part.zp[k] = z;
            self.c.part.up[k] = u;
            self.c.part.wp[k] = w;
            self.pressure(n, z, dx, 0.0, dz, expont, g);
        }
        Ok(())
    }

    /// The periodicity prompt and read shared by box and beach.
    fn read_periodicity(&mut self) -> Result<()> {
        self.say(&[]);
        self.say_str(" Enter Periodicity Information:");
        self.say_str(" Add Periodic Lateral boundaries");
        self.say_str(" in X, Y, & Z-Directions ? (1=yes)");
        let mut p = self.c.domain.i_periodicOBs;
        {
            let [_, a, b, c] = &mut p;
            self.read(
                &mut [Slot::I(a), Slot::I(b), Slot::I(c)],
                "Periodic Lateral boundaries in X, Y, & Z-Directions ? (1=yes)",
            )?;
        }
        self.c.domain.i_periodicOBs = p;
        self.say(&[]);
        self.say_str("i_periodicOBs");
        self.say(&[Item::S("X-Direction: "), Item::I(p[1])]);
        self.say(&[Item::S("Y-Direction: "), Item::I(p[2])]);
        self.say(&[Item::S("Z-Direction: "), Item::I(p[3])]);
        Ok(())
    }

    /// dx and dz must be positive: every lattice count divides by them.
    fn check_spacing(&self, dx: f64, dz: f64) -> Result<()> {
        if dx.is_nan() || dz.is_nan() || dx <= 0.0 || dz <= 0.0 {
            return Err(self.bad_line(format!(
                "spacing dx, dz must be positive, found {} {}",
                dx, dz
            )));
        }
        // The walls: two layers along the bottom and both sides, at most
        // (a generous count; the fluid blocks are checked as they are read).
        let (vlx, vlz) = (self.c.domain.vlx as f64, self.c.domain.vlz as f64);
        let walls = 4.0 * (vlx.abs() / dx + 2.0 * vlz.abs() / dz) + 16.0;
        self.check_count(
            &format!(
                "the spacing dx = {}, dz = {} in a tank of {} x {} m",
                dx, dz, vlx, vlz
            ),
            walls,
        )
    }

    /// The obstacle loop of box and beach (unit 55 'obstacle').
    pub(crate) fn obstacles(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        inside: &str,
    ) -> Result<()> {
        self.open(55, "obstacle");
        let prompt = format!(" Add obstacle {} (1=y)", inside);
        self.say_str(&prompt);
        let mut iopt_obst = 0;
        self.read(&mut [Slot::I(&mut iopt_obst)], prompt.trim())?;
        self.say(&[Item::I(iopt_obst)]);
        self.wr(55, &[Item::I(iopt_obst)]);
        self.c.domain.n_trapezoid = 0;
        while iopt_obst == 1 {
            self.c.domain.i_obstacleShape = 0;
            self.say_str("Choose rectangular (1) or trapezoid (2) ");
            let mut shape = 0;
            self.read(
                &mut [Slot::I(&mut shape)],
                "Choose rectangular (1) or trapezoid (2)",
            )?;
            self.c.domain.i_obstacleShape = shape;
            self.say(&[Item::S("i_obstacleShape "), Item::I(shape)]);
            if shape == 1 {
                self.obstacle(nn, dx, dy, dz, beta, 0.0, iopt_obst)?;
            } else if shape == 2 {
                self.trapezoid(nn, dx, dy, dz, beta, 0.0, iopt_obst)?;
            } else {
                self.say_str("Invalid option");
                return Err(self.bad_option(
                    "obstacle shape",
                    shape,
                    "1 (rectangular) or 2 (trapezoid)",
                ));
            }
            // the original asks "inside the beach" in both geometries
            self.say_str(" Add another obstacle inside the beach (1=y)");
            self.read(
                &mut [Slot::I(&mut iopt_obst)],
                "Add another obstacle inside the beach (1=y)",
            )?;
            self.say(&[Item::I(iopt_obst)]);
        }
        self.close(55);
        Ok(())
    }

    /// The gate loop of box and beach (unit 77 'gate').
    pub(crate) fn gates(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
        inside: &str,
    ) -> Result<()> {
        self.open(77, "gate");
        let prompt = format!(" Add gate {} (1=y)", inside);
        self.say_str(&prompt);
        let mut ig = 0;
        self.read(&mut [Slot::I(&mut ig)], prompt.trim())?;
        self.c.moving.iopt_gate = ig;
        self.say(&[Item::I(ig)]);
        self.wr(77, &[Item::I(ig)]);
        while self.c.moving.iopt_gate == 1 {
            self.say_str(" Just in Y direction");
            self.gate(nn, dx, dy, dz, beta, theta)?;
            let prompt = format!(" Add another gate {} (1=y)", inside);
            self.say_str(&prompt);
            let mut ig = self.c.moving.iopt_gate;
            self.read(&mut [Slot::I(&mut ig)], prompt.trim())?;
            self.c.moving.iopt_gate = ig;
            self.say(&[Item::I(ig)]);
        }
        self.close(77);
        Ok(())
    }

    /// The floating-body loop of box and beach (unit 88
    /// 'Floating_Bodies.txt'); `dz` may be changed by a body.
    pub(crate) fn floating_bodies(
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
        self.c.rigid.num_FB = 0;
        self.open(88, "Floating_Bodies.txt");
        self.say_str(" Add Floating Bodies (1=yes) ?");
        let mut ifb = 0;
        self.read(&mut [Slot::I(&mut ifb)], "Add Floating Bodies (1=yes) ?")?;
        self.c.rigid.iopt_FloatingBodies = ifb;
        self.say(&[Item::I(ifb)]);
        self.wr(88, &[Item::I(ifb)]);
        self.c.moving.nbfm = *nn;
        self.say(&[Item::S("nbfm "), Item::I(*nn)]);
        self.wr(88, &[Item::I(*nn)]);
        while self.c.rigid.iopt_FloatingBodies == 1 {
            self.FloatingBodies_Particles(nn, N1, N, M, dx, dy, dz, beta)?;
            self.say_str(" Add another Floating Body (1=yes)");
            let mut ifb = self.c.rigid.iopt_FloatingBodies;
            self.read(
                &mut [Slot::I(&mut ifb)],
                "Add another Floating Body (1=yes)",
            )?;
            self.c.rigid.iopt_FloatingBodies = ifb;
            self.say(&[Item::I(ifb)]);
        }
        self.close(88);
        Ok(())
    }
}
