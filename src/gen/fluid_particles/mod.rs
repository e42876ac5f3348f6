//! FluidParticles: port of fluid_particles, set, fill_part, drop, wave.
//!
//! The water box `XXmin..XXmax`, `ZZmin..ZZmax` is DOUBLE PRECISION in the
//! original (the precision include declares it in every routine) while
//! `YYmin`, `YYmax` and most locals are REAL(4); [`Extent`] carries the six
//! dummy arguments these routines pass back to the geometry routine, which
//! hands them on to correct_p_boundaries.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::error::{Error, Result};
use crate::fortran::intrinsics::{fmin, int64, nint64, powc32};
use crate::fortran::{Item, Slot};

mod fill;

/// The water box of the last filled region (the dummies `XXmin, XXmax,
/// YYmin, YYmax, ZZmin, ZZmax` of the original).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Extent {
    pub XXmin: f64,
    pub XXmax: f64,
    pub YYmin: f32,
    pub YYmax: f32,
    pub ZZmin: f64,
    pub ZZmax: f64,
}

impl Gen {
    /// Port of fluid_particles: choose how the fluid is placed. Sets
    /// `i_correct_pb` (1 when the boundary pressures are to be made
    /// hydrostatic from the water box in `e`).
    pub fn fluid_particles(
        &mut self,
        nn: &mut i32,
        N: i32,
        M: i32,
        L: i32,
        dx: f64,
        dy: f32,
        dz: f64,
        expont: f32,
        g: f32,
        i_correct_pb: &mut i32,
        e: &mut Extent,
        beta: f32,
        theta: f32,
    ) -> Result<()> {
        let _ = (N, M, L);
        self.say_str("Initial conditions");
        self.say_str("1) Set of particles without grid");
        self.say_str("2) Fill a square shaped region ");
        self.say_str("3) Round shaped drop  ");
        self.say_str("  Which Initial condition ??");
        let mut initial = 0;
        self.read(&mut [Slot::I(&mut initial)], "Which Initial condition")?;
        self.say(&[Item::I(initial)]);
        if initial == 1 {
            *i_correct_pb = 0;
            self.set(nn, g, expont, e.ZZmin, e.ZZmax, dx, dy, dz)?;
        } else if initial == 2 {
            self.say_str(" Correct pressure at boundaries ?? (1=y)");
            self.read(
                &mut [Slot::I(i_correct_pb)],
                "Correct pressure at boundaries ?? (1=y)",
            )?;
            self.say(&[Item::I(*i_correct_pb)]);
            let mut iopt_fill_part = 1;
            while iopt_fill_part == 1 {
                self.fill_part(nn, e, g, dx, dy, dz, expont, beta, theta)?;
                self.say(&[Item::S("Last Particle"), Item::I(*nn)]);
                self.say_str(" Fill a new region ?? (1=y)");
                self.read(
                    &mut [Slot::I(&mut iopt_fill_part)],
                    "Fill a new region ?? (1=y)",
                )?;
                self.say(&[Item::I(iopt_fill_part)]);
            }
        } else if initial == 3 {
            *i_correct_pb = 0;
            self.drop(nn, g, dx, dy, dz, expont)?;
        } else {
            self.say(&[Item::I(initial), Item::S(" is not a valid I. Condition")]);
            return Err(self.bad_option(
                "Initial conditions",
                initial,
                "1 (set of particles), 2 (fill a region) or 3 (drop)",
            ));
        }
        Ok(())
    }

    /// Port of set: particles placed one by one, each hydrostatic below its
    /// own height (so it gets rest density).
    pub fn set(
        &mut self,
        nn: &mut i32,
        g: f32,
        expont: f32,
        ZZmin: f64,
        ZZmax: f64,
        dx: f64,
        dy: f32,
        dz: f64,
    ) -> Result<()> {
        let _ = (ZZmin, ZZmax);
        self.say_str(" Number of particles ??");
        let mut number = 0;
        self.read(&mut [Slot::I(&mut number)], "Number of particles ??")?;
        self.say(&[Item::I(number)]);
        for _num in 1..=number {
            *nn += 1;
            let n = *nn as usize;
            self.c.ensure_particle(n);
            self.say_str("Position X,Z");
            let (mut x, mut z) = (self.c.part.xp[n], self.c.part.zp[n]);
            self.read(&mut [Slot::R8(&mut x), Slot::R8(&mut z)], "Position X,Z")?;
            self.c.part.xp[n] = x;
            self.c.part.zp[n] = z;
            self.say(&[Item::R8(x), Item::R8(z)]);
            self.say_str("Velocity X,Z");
            let (mut u, mut w) = (self.c.part.up[n], self.c.part.wp[n]);
            self.read(&mut [Slot::R4(&mut u), Slot::R4(&mut w)], "Velocity X,Z")?;
            self.c.part.up[n] = u;
            self.c.part.wp[n] = w;
            self.say(&[Item::R4(u), Item::R4(w)]);
            let zz = self.c.part.zp[n];
            self.pressure(*nn, zz, dx, dy, dz, expont, g);
        }
        Ok(())
    }

    /// The table of input values' "inside the tank" for a fluid block
    /// ([`crate::inputs`]): a block reaching more than half a spacing past
    /// the tank's walls, floor or top (0..LX, 0..LZ) puts particles into or
    /// beyond the walls, which the original only reports as close pairs on
    /// the screen.
    fn check_block_in_tank(&self, e: &Extent, dx: f64, dz: f64) -> Result<()> {
        let (vlx, vlz) = (self.c.domain.vlx as f64, self.c.domain.vlz as f64);
        let out = [
            ("XMin", e.XXmin, e.XXmin < -0.5 * dx),
            ("XMax", e.XXmax, e.XXmax > vlx + 0.5 * dx),
            ("ZMin", e.ZZmin, e.ZZmin < -0.5 * dz),
            ("ZMax", e.ZZmax, e.ZZmax > vlz + 0.5 * dz),
        ];
        match out.iter().find(|o| o.2) {
            Some((what, v, _)) => Err(self.bad_line(format!(
                "the fluid block's {} = {}: the block must lie inside the tank, x 0 to {}, \
                 z 0 to {} (the box dimension LX, LZ)",
                what, v, vlx, vlz
            ))),
            None => Ok(()),
        }
    }

    /// Port of drop: a round drop of water moving at a given velocity.
    pub fn drop(
        &mut self,
        nn: &mut i32,
        g: f32,
        dx: f64,
        dy: f32,
        dz: f64,
        expont: f32,
    ) -> Result<()> {
        let [Xcen, Zcen, Radius, u, w] = self.read_drop()?;
        let (uveloc, wveloc) = (u as f32, w as f32);
        let vveloc: f32 = 0.0;

        let XXmin = Xcen - Radius;
        let XXmax = Xcen + Radius;
        let mut ZZmin = Zcen - Radius;
        let mut ZZmax = Zcen + Radius;
        let N_end = nint64(XXmax / dx);
        let N_ini = nint64(XXmin / dx);
        let (M_ini, M_end) = (0, 0);
        let L_end = nint64(ZZmax / dz);
        ZZmax = L_end as f64 * dz;
        let L_ini = nint64(ZZmin / dz);
        ZZmin = L_ini as f64 * dz;
        self.say(&[
            Item::S("Recalculated max and min Z "),
            Item::R8(ZZmax),
            Item::R8(ZZmin),
        ]);

        for i in N_ini..=N_end {
            for j in M_ini..=M_end {
                for k in L_ini..=L_end {
                    let mut Xdif = ((i as f32 + 0.5) as f64 * dx - Xcen) as f32;
                    Xdif *= Xdif;
                    let Ydif: f32 = 0.0;
                    let mut Zdif = ((k as f32 + 0.5) as f64 * dz - Zcen) as f32;
                    Zdif *= Zdif;
                    if ((Xdif + Ydif + Zdif).sqrt().abs() as f64) <= Radius {
                        *nn += 1;
                        self.pos_veloc(
                            *nn,
                            (i as f32 + 0.5) as f64 * dx,
                            (j as f32 + 0.5) * dy,
                            (k as f32 + 0.5) as f64 * dz,
                            uveloc,
                            vveloc,
                            wveloc,
                        );
                        self.pressure(*nn, ZZmax, dx, dy, dz, expont, g);
                        if self.c.phys.lattice == 2 {
                            *nn += 1;
                            self.pos_veloc(
                                *nn,
                                (i + 1) as f64 * dx,
                                (j + 1) as f32 * dy,
                                (k + 1) as f64 * dz,
                                uveloc,
                                vveloc,
                                wveloc,
                            );
                            self.pressure(*nn, ZZmax, dx, dy, dz, expont, g);
                        }
                    }
                }
            }
        }
        Ok(())
    }

    /// drop: its centre, radius and velocity, read and echoed (the velocity
    /// is single precision, held exactly here).
    fn read_drop(&mut self) -> Result<[f64; 5]> {
        let (mut Xcen, mut Zcen, mut Radius) = (0f64, 0f64, 0f64);
        self.say_str(" Center of the drop: Xcen, Zcen ??");
        self.read(
            &mut [Slot::R8(&mut Xcen), Slot::R8(&mut Zcen)],
            "Center of the drop: Xcen, Zcen",
        )?;
        self.say(&[Item::R8(Xcen), Item::R8(Zcen)]);
        self.say_str(" Radius");
        self.read(&mut [Slot::R8(&mut Radius)], "Radius")?;
        self.say(&[Item::R8(Radius)]);
        self.say_str(" Velocity in X, Z");
        let (mut uveloc, mut wveloc) = (0f32, 0f32);
        self.read(
            &mut [Slot::R4(&mut uveloc), Slot::R4(&mut wveloc)],
            "Velocity in X, Z",
        )?;
        self.say(&[Item::R4(uveloc), Item::R4(wveloc)]);
        Ok([Xcen, Zcen, Radius, uveloc as f64, wveloc as f64])
    }

    /// Port of wave: a solitary wave of amplitude A on depth D, centred at
    /// x0, with the shallow-water particle velocity.
    pub fn wave(
        &mut self,
        nn: &mut i32,
        e: &mut Extent,
        g: f32,
        dx: f64,
        dy: f32,
        dz: f64,
        expont: f32,
    ) -> Result<()> {
        self.say_str(" Cube containing particles");
        self.say_str(" XMin, Xmax ??");
        self.read(
            &mut [Slot::R8(&mut e.XXmin), Slot::R8(&mut e.XXmax)],
            "solitary wave: XMin, Xmax",
        )?;
        self.say(&[Item::R8(e.XXmin), Item::R8(e.XXmax)]);
        e.YYmin = 0.0;
        e.YYmax = 0.0;
        // the original reads YMin, YMax here without a prompt
        self.read(
            &mut [Slot::R4(&mut e.YYmin), Slot::R4(&mut e.YYmax)],
            "solitary wave: YMin, YMax",
        )?;
        self.say(&[Item::R4(e.YYmin), Item::R4(e.YYmax)]);
        self.say_str(" ZZMin ?? ");
        self.read(&mut [Slot::R8(&mut e.ZZmin)], "solitary wave: ZZMin")?;
        self.say(&[Item::R8(e.ZZmin)]);
        self.say_str(" depth ??");
        let mut D = self.c.domain.D;
        self.read(&mut [Slot::R4(&mut D)], "solitary wave: depth")?;
        self.c.domain.D = D;
        self.say(&[Item::R4(D)]);
        self.say_str(" amplitude ??");
        let mut A = 0f32;
        self.read(&mut [Slot::R4(&mut A)], "solitary wave: amplitude")?;
        self.say(&[Item::R4(A)]);
        let vlong = (0.75 * powc32(D, 3) / A).sqrt();
        self.say_str(" x0 ??");
        let mut x0 = 0f32;
        self.read(&mut [Slot::R4(&mut x0)], "solitary wave: x0")?;
        self.say(&[Item::R4(x0)]);

        // Nstepsy is computed from (YYmax-YYmin)/dy in the original and then
        // overwritten with 1.
        let Nstepsy = 1;
        let N_end = nint64(e.XXmax / dx);
        let N_ini = nint64(e.XXmin / dx);
        for _j in 1..=Nstepsy {
            for i in N_ini..=N_end {
                let x = (i as f64 * dx) as f32;
                let alt = A / (((x - x0) / vlong).cosh() * ((x - x0) / vlong).cosh());
                let vx = alt * (9.81f32 / D).sqrt();
                let hh = (D + alt) as f64;
                let L_ini = nint64(e.ZZmin / dz);
                // h is still 0 here (set after the geometry): one layer
                let L_end = nint64(self.c.phys.h as f64 / dz);
                for k in L_ini..=L_end {
                    let x1 = e.XXmin + (i - N_ini) as f64 * dx;
                    // y1 = YYmin+(j-1)*dy is overwritten with 0 at once
                    let y1: f32 = 0.0;
                    let z1 = e.ZZmin + (k - L_ini) as f64 * dz;
                    *nn += 1;
                    self.pos_veloc(*nn, x1, y1, z1, vx, 0.0, 0.0);
                    self.pressure(*nn, hh, dx, dy, dz, expont, g);

                    let x1 = e.XXmin + ((i - N_ini) as f32 + 0.5) as f64 * dx;
                    let z1 = e.ZZmin + ((k - L_ini) as f32 + 0.5) as f64 * dz;
                    if x1 <= 1.01f32 as f64 * e.XXmax && z1 <= 1.01f32 as f64 * e.ZZmax {
                        *nn += 1;
                        self.pos_veloc(*nn, x1, y1, z1, vx, 0.0, 0.0);
                        self.pressure(*nn, hh, dx, dy, dz, expont, g);
                    }
                }
            }
        }
        Ok(())
    }
}
