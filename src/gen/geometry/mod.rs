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

mod beach;
mod external;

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
