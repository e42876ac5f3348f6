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

/// fill_part's lattice: the first and last columns, the rows across, and
/// the block's corners as given, before they were snapped to the lattice.
#[derive(Debug, Clone, Copy)]
struct Lattice {
    N_ini: i32,
    N_end: i32,
    Nstepsy: i32,
    XXmin_initial: f64,
    XXmax_initial: f32,
    ZZmax_initial: f32,
}

/// fill_part: one column of the lattice (its index, the bed's height at
/// its foot) and the spacing and pressure constants every particle uses.
#[derive(Debug, Clone, Copy)]
struct Column {
    i: i32,
    ZZinf: f32,
    d: (f64, f32, f64),
    expont: f32,
    g: f32,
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

    /// Port of fill_part: fill a rectangular region with a lattice of water
    /// particles (SC, or BCC with the staggered second set), skipping the
    /// places taken by the wavemaker, the Raichlen wedge, trapezoid
    /// obstacles and floating bodies, and staying clear of the bed.
    pub fn fill_part(
        &mut self,
        nn: &mut i32,
        e: &mut Extent,
        g: f32,
        dx: f64,
        dy: f32,
        dz: f64,
        expont: f32,
        beta: f32,
        theta: f32,
    ) -> Result<()> {
        self.read_fill_box(e, dx, dz)?;

        let N_end = nint64(e.XXmax / dx);
        let N_ini = nint64(e.XXmin / dx);
        let Nstepsx = nint64((e.XXmax - e.XXmin) / dx) + 1;
        let Nstepsy = 1;
        let Nstepsz = nint64((e.ZZmax - e.ZZmin) / dz) + 1;

        // the box as given, before it is snapped to the lattice
        let XXmin_initial: f64 = e.XXmin;
        let XXmax_initial = e.XXmax as f32;
        let ZZmin_initial = e.ZZmin as f32;
        let ZZmax_initial = e.ZZmax as f32;
        self.say(&[]);
        self.say(&[Item::S("XXmin_initial "), Item::R8(XXmin_initial)]);
        self.say(&[Item::S("XXmax_initial "), Item::R4(XXmax_initial)]);
        self.say(&[Item::S("ZZmin_initial "), Item::R4(ZZmin_initial)]);
        self.say(&[Item::S("ZZmax_initial "), Item::R4(ZZmax_initial)]);
        self.say(&[]);

        self.say_last_body_box();

        self.snap_fill_box(e, [N_ini, N_end], XXmin_initial, dx, dz);

        // (The original then sets the last row ten above the first on a
        // slope; the lattice below works out its own rows.)
        self.say_snapped_box(e, beta, [Nstepsx, Nstepsy, Nstepsz]);

        let lattice = Lattice {
            N_ini,
            N_end,
            Nstepsy,
            XXmin_initial,
            XXmax_initial,
            ZZmax_initial,
        };
        self.fill_lattice(
            nn,
            e,
            &lattice,
            [dx, dy as f64, dz],
            expont,
            g,
            [beta, theta],
        )
    }

    /// fill_part's first section: the block's corners read from the case
    /// file, checked to lie in the tank and to give a particle count the
    /// run can hold.
    fn read_fill_box(&mut self, e: &mut Extent, dx: f64, dz: f64) -> Result<()> {
        self.say_str(" Cube containing particles");
        self.say_str(" XMin, Xmax ??");
        self.read(
            &mut [Slot::R8(&mut e.XXmin), Slot::R8(&mut e.XXmax)],
            "Cube containing particles: XMin, Xmax",
        )?;
        self.say(&[Item::R8(e.XXmin), Item::R8(e.XXmax)]);
        e.YYmax = 0.0;
        e.YYmin = 0.0;
        self.say_str(" ZMin, Zmax ??");
        self.read(
            &mut [Slot::R8(&mut e.ZZmin), Slot::R8(&mut e.ZZmax)],
            "Cube containing particles: ZMin, Zmax",
        )?;
        self.say(&[Item::R8(e.ZZmin), Item::R8(e.ZZmax)]);
        self.check_block_in_tank(e, dx, dz)?;

        let per_point = if self.c.phys.lattice == 2 { 2.0 } else { 1.0 };
        let count = ((e.XXmax - e.XXmin) / dx + 1.0).max(0.0)
            * ((e.ZZmax - e.ZZmin) / dz + 1.0).max(0.0)
            * per_point;
        self.check_count(
            &format!(
                "the fluid block x {} to {}, z {} to {} with dx = {}, dz = {}",
                e.XXmin, e.XXmax, e.ZZmin, e.ZZmax, dx, dz
            ),
            count,
        )?;
        Ok(())
    }

    /// fill_part: the block snapped to the lattice (its left side kept
    /// where the box is off the lattice), the top no higher than the still
    /// water, and with the repulsive-force boundary the bottom half a step
    /// lower.
    fn snap_fill_box(&mut self, e: &mut Extent, n: [i32; 2], XXmin_initial: f64, dx: f64, dz: f64) {
        let [N_ini, N_end] = n;
        e.XXmin = N_ini as f64 * dx;
        e.XXmax = N_end as f64 * dx;
        // undo the rounding of nint above for boxes off the lattice
        let vnorm_mass = self.c.phys.vnorm_mass;
        if e.XXmin > XXmin_initial + (vnorm_mass * 0.5) as f64 * dx
            || e.XXmin < XXmin_initial + ((0.99 * vnorm_mass) * 0.5) as f64 * dx
        {
            e.XXmin = XXmin_initial;
        }

        e.YYmin = 0.0;
        e.YYmax = 0.0;

        let L_end = nint64(e.ZZmax / dz);
        e.ZZmax = L_end as f64 * dz;
        let mut L_ini = nint64(e.ZZmin / dz);
        e.ZZmin = L_ini as f64 * dz;
        if e.ZZmax > self.c.domain.h_SWL as f64 {
            e.ZZmax = self.c.domain.h_SWL as f64;
        }
        if self.c.normals.iBC == 1 {
            L_ini -= 1;
            e.ZZmin = (L_ini as f32 + 0.5) as f64 * dz;
        }
    }

    /// fill_part: the corners of the last floating body, printed when there
    /// are floating bodies.
    fn say_last_body_box(&mut self) {
        let c = &self.c;
        if c.rigid.num_FB > 0 {
            let k = c.rigid.num_FB as usize;
            let lines = [
                ("x_cyl_min(num_FB) ", c.rigid.x_cyl_min[k]),
                ("z_cyl_min(num_FB) ", c.rigid.z_cyl_min[k]),
                ("x_cyl_max(num_FB) ", c.rigid.x_cyl_max[k]),
                ("z_cyl_max(num_FB) ", c.rigid.z_cyl_max[k]),
            ];
            let num_FB = c.rigid.num_FB;
            self.say(&[Item::S("num_FB "), Item::I(num_FB)]);
            for (s, v) in lines {
                self.say(&[Item::S(s), Item::R4(v)]);
            }
        }
    }

    /// fill_part: the block snapped to the lattice, the obstacle and
    /// wavemaker choices and the lattice's point counts, printed.
    fn say_snapped_box(&mut self, e: &Extent, beta: f32, n: [i32; 3]) {
        let [Nstepsx, Nstepsy, Nstepsz] = n;
        self.say(&[
            Item::S("Recalculated max and min X "),
            Item::R8(e.XXmax),
            Item::R8(e.XXmin),
        ]);
        self.say(&[
            Item::S("Recalculated max and min Y "),
            Item::R4(e.YYmax),
            Item::R4(e.YYmin),
        ]);
        self.say(&[
            Item::S("Recalculated max and min Z "),
            Item::R8(e.ZZmax),
            Item::R8(e.ZZmin),
        ]);
        self.say(&[]);
        let (shape, ntrap) = (self.c.domain.i_obstacleShape, self.c.domain.n_trapezoid);
        self.say(&[Item::S("i_obstacleShape "), Item::I(shape)]);
        if shape > 1 {
            self.say(&[Item::S("n_trapezoid "), Item::I(ntrap)]);
        }
        let (iw, ipt) = (self.c.moving.iopt_wavemaker, self.c.moving.i_paddleType);
        self.say(&[Item::S("iopt_wavemaker  "), Item::I(iw)]);
        self.say(&[Item::S("i_paddleType    "), Item::I(ipt)]);
        self.say(&[Item::S("beta"), Item::R4(beta)]);
        self.say(&[]);
        self.say(&[
            Item::S(" Npnts x/y/z "),
            Item::I(Nstepsx),
            Item::I(Nstepsy),
            Item::I(Nstepsz),
        ]);
    }

    /// fill_part's lattice: the water particles of every column i and row
    /// k of the snapped block that lie clear of the bed, the moving
    /// objects, the trapezoids and the floating bodies (two per cell on the
    /// BCC lattice), each with its hydrostatic pressure.
    #[allow(clippy::too_many_arguments)]
    fn fill_lattice(
        &mut self,
        nn: &mut i32,
        e: &Extent,
        lat: &Lattice,
        d: [f64; 3],
        expont: f32,
        g: f32,
        angles: [f32; 2],
    ) -> Result<()> {
        let [dx, dy, dz] = d;
        let dy = dy as f32;
        let [beta, theta] = angles;
        let (tb, tt) = (beta.tan(), theta.tan());
        let N_ini = lat.N_ini;
        // ZZmin_BC1 is only assigned hk at i = N_ini, where hk is 0, and only
        // when 0 < ZZmin. For ZZmin <= 0 the original reads a stack slot it
        // never wrote: in the reference build that slot holds 0 in most runs,
        // but not all (a few runs of the same case gave a tiny negative
        // value, or crashed), so 0 is the only defined reading of it.
        let mut ZZmin_BC1: f32 = 0.0;
        for i in N_ini..=lat.N_end {
            for j in 1..=lat.Nstepsy {
                let hk =
                    (((i - N_ini) as f64 * dx) * tb as f64 + ((j as f32 * dy) * tt) as f64) as f32;
                if i == N_ini && (hk as f64) < e.ZZmin {
                    ZZmin_BC1 = hk;
                }
                // MIN keeps the lattice continuous from the first column
                // min(ZZmin_BC1, hk) compiles to minss with hk first
                let ZZinf = fmin(hk, ZZmin_BC1);
                // the bed's height under x1 in this column
                let bed = |x1: f64| {
                    ((x1 - N_ini as f64 * dx) * tb as f64 + ((j as f32 * dy) * tt) as f64) as f32
                };
                let column = Column {
                    i,
                    ZZinf,
                    d: (dx, dy, dz),
                    expont,
                    g,
                };
                self.fill_column(nn, e, lat, &column, bed)?;
            }
        }
        Ok(())
    }

    /// fill_part: the rows of one lattice column, from the bed (ZZinf) to
    /// the top of the block; `bed` gives the bed's height under a point.
    fn fill_column(
        &mut self,
        nn: &mut i32,
        e: &Extent,
        lat: &Lattice,
        col: &Column,
        bed: impl Fn(f64) -> f32,
    ) -> Result<()> {
        let Column {
            i,
            ZZinf,
            d: (dx, _, dz),
            ..
        } = *col;
        let N_ini = lat.N_ini;
        // above the bed by a quarter cell, below the surface, inside the box
        // as given (the 1.001 and 0.999 absorb round-off)
        let ZZmax = e.ZZmax;
        let clear = |x1: f64, z1: f64, hk2: f32| {
            z1 > (1.001f32 * hk2) as f64 + 0.25f32 as f64 * dz
                && z1 < 1.001f32 as f64 * ZZmax
                && x1 > 0.999f32 as f64 * lat.XXmin_initial
                && x1 < (0.999f32 * lat.XXmax_initial) as f64 + 0.5f32 as f64 * dx
        };
        let L_ini = int64(ZZinf as f64 / dz);
        let mut L_end = int64(e.ZZmax / dz);
        if (L_end as f64 * dz) < lat.ZZmax_initial as f64 {
            L_end += 1;
        }
        for k in L_ini..=L_end {
            let x1: f64 = e.XXmin + (i - N_ini) as f64 * dx;
            let z1: f64 = ZZinf as f64 + (k - L_ini) as f64 * dz;
            if self.outside_every_object(x1, z1, dx, dz)? != 1 {
                continue;
            }
            if clear(x1, z1, bed(x1)) {
                self.water_particle(nn, x1, z1, e.ZZmax, col);
            }
            if self.c.phys.lattice == 2 {
                // BCC: the second particle at the cell centre
                let x1 = e.XXmin + ((i - N_ini) as f32 + 0.5) as f64 * dx;
                let hk2 = bed(x1);
                let z1 = ZZinf as f64 + ((k - L_ini) as f32 + 0.5) as f64 * dz;
                if x1 <= 1.001f32 as f64 * e.XXmax && z1 <= 1.001f32 as f64 * e.ZZmax {
                    // Dalrymple boundaries take every BCC point,
                    // repulsive ones only those clear of the bed
                    if self.c.normals.iBC == 2 || (self.c.normals.iBC == 1 && clear(x1, z1, hk2)) {
                        self.water_particle(nn, x1, z1, e.ZZmax, col);
                    }
                }
            }
        }
        Ok(())
    }

    /// fill_part: one water particle at rest at (x1, z1), with the
    /// hydrostatic pressure under a surface at ZZmax.
    fn water_particle(&mut self, nn: &mut i32, x1: f64, z1: f64, ZZmax: f64, col: &Column) {
        let (dx, dy, dz) = col.d;
        self.place_at_rest(nn, x1, 0.0, z1);
        self.pressure(*nn, ZZmax, dx, dy, dz, col.expont, col.g);
    }

    /// fill_part: 1 where a water particle at (x1, z1) is clear of the
    /// moving objects, the trapezoids and the floating bodies, each checked
    /// only while the ones before leave it clear.
    fn outside_every_object(&mut self, x1: f64, z1: f64, dx: f64, dz: f64) -> Result<i32> {
        let mut i_createParticle = self.outside_moving_objects(x1, z1, dx, dz);
        if self.c.domain.i_obstacleShape > 1 && i_createParticle == 1 {
            i_createParticle = self.outside_trapezoids(x1, z1, dz);
        }
        if self.c.rigid.num_FB > 0 && i_createParticle == 1 {
            i_createParticle = self.outside_floating_bodies(x1, z1, dx, dz)?;
        }
        Ok(i_createParticle)
    }

    /// fill_part: 1 where a water particle at (x1, z1) is clear of the
    /// wavemaker paddle or the Raichlen wedge, else 0.
    fn outside_moving_objects(&self, x1: f64, z1: f64, dx: f64, dz: f64) -> i32 {
        let c = &self.c;
        if c.moving.iopt_wavemaker == 1 {
            let XX_extra: f32 = if c.moving.i_paddleType == 2 {
                (c.moving.X_PaddleCentre as f64
                    + (0.5f32 as f64
                        * (1.0f32 as f64
                            + (z1 - c.moving.paddle_SWL as f64)
                                / (c.moving.flap_length + c.moving.paddle_SWL) as f64))
                        * c.moving.stroke as f64) as f32
            } else if c.moving.i_paddleType == 3 {
                c.moving.X_PaddleStart_3
            } else {
                c.moving.X_PaddleCentre
            };
            if x1 > XX_extra as f64 + 0.5f32 as f64 * dx {
                1
            } else {
                0
            }
        } else if c.moving.iopt_RaichlenWedge == 1 {
            if x1 >= c.moving.block_xstart_point as f64 - 0.25f32 as f64 * dx
                && x1 <= c.moving.block_xfinish_point as f64 + 0.25f32 as f64 * dx
                && z1 <= c.moving.block_top as f64 + 0.5f32 as f64 * dz
            {
                0
            } else {
                1
            }
        } else {
            1
        }
    }

    /// fill_part: 1 where (x1, z1) is clear of every trapezoid obstacle
    /// (with a clearance above its faces), else 0.
    fn outside_trapezoids(&self, x1: f64, z1: f64, dz: f64) -> i32 {
        let c = &self.c;
        let z_clearanceFactor: f32 = 0.75;
        let mut i_createParticle = 1;
        let mut i_trapezoid = 0;
        while i_trapezoid < c.domain.n_trapezoid {
            i_trapezoid += 1;
            let xt = &c.domain.x_trapezoid[i_trapezoid as usize];
            let zt = &c.domain.z_trapezoid[i_trapezoid as usize];
            if x1 >= xt[4] as f64 {
                i_createParticle = 1;
            } else if x1 >= xt[3] as f64 {
                let trapezoid_slope1 = (zt[4] - zt[3]) / (xt[4] - xt[3]);
                let z_trap_temp =
                    (zt[3] as f64 + (x1 - xt[3] as f64) * trapezoid_slope1 as f64) as f32;
                if z1 < z_trap_temp as f64 + (z_clearanceFactor + 0.5) as f64 * dz {
                    i_createParticle = 0;
                    i_trapezoid = c.domain.n_trapezoid + 1;
                } else {
                    i_createParticle = 1;
                }
            } else if x1 >= xt[2] as f64 {
                let z_trap_temp = ((int64(zt[2] as f64 / dz) + 1) as f64 * dz) as f32;
                if z1 < z_trap_temp as f64 + z_clearanceFactor as f64 * dz {
                    i_createParticle = 0;
                    i_trapezoid = c.domain.n_trapezoid + 1;
                } else {
                    i_createParticle = 1;
                }
            } else if x1 >= xt[1] as f64 {
                let trapezoid_slope1 = (zt[2] - zt[1]) / (xt[2] - xt[1]);
                let z_trap_temp =
                    (zt[1] as f64 + (x1 - xt[1] as f64) * trapezoid_slope1 as f64) as f32;
                if z1 < z_trap_temp as f64 + z_clearanceFactor as f64 * dz {
                    i_createParticle = 0;
                    i_trapezoid = c.domain.n_trapezoid + 1;
                } else {
                    i_createParticle = 1;
                }
            } else {
                i_createParticle = 1;
            }
        }
        i_createParticle
    }

    /// fill_part: 1 where (x1, z1) is clear of every floating body (square
    /// boxes and Antifer blocks, in the body's rotated frame), else 0.
    fn outside_floating_bodies(&self, x1: f64, z1: f64, dx: f64, dz: f64) -> Result<i32> {
        let c = &self.c;
        let mut i_num_FB = 0;
        let mut i_outsideObject = 1;
        while i_num_FB < c.rigid.num_FB && i_outsideObject == 1 {
            i_num_FB += 1;
            let b = i_num_FB as usize;
            let clearance_factor: f32 = 0.99;
            let ang = c.rigid.body_Angle[b];
            if c.rigid.iopt_FloatingObject_type[b] == 1 {
                // square cylinder, rotated about its centre of gravity
                let dx_newParticle = (x1 - c.rigid.Box_XC[b] as f64) as f32;
                let dz_newParticle = (z1 - c.rigid.Box_ZC[b] as f64) as f32;
                let x1_Tr = dx_newParticle * ang.cos() + dz_newParticle * ang.sin();
                let z1_Tr = -dx_newParticle * ang.sin() + dz_newParticle * ang.cos();
                let xtmin = (-(0.5 * c.rigid.XcylinderDimension[b]) as f64
                    - clearance_factor as f64 * dx) as f32;
                let xtmax = ((0.5 * c.rigid.XcylinderDimension[b]) as f64
                    + clearance_factor as f64 * dx) as f32;
                let ztmin = (-(0.5 * c.rigid.ZcylinderDimension[b]) as f64
                    - clearance_factor as f64 * dz) as f32;
                let ztmax = ((0.5 * c.rigid.ZcylinderDimension[b]) as f64
                    + clearance_factor as f64 * dz) as f32;
                i_outsideObject =
                    if x1_Tr > xtmin && x1_Tr < xtmax && z1_Tr > ztmin && z1_Tr < ztmax {
                        0
                    } else {
                        1
                    };
            } else if c.rigid.iopt_FloatingObject_type[b] == 2 {
                // Antifer block, rotated about its bottom left-hand corner
                let dx_newParticle = (x1 - c.rigid.x_cyl_min[b] as f64) as f32;
                let dz_newParticle = (z1 - c.rigid.z_cyl_min[b] as f64) as f32;
                let x1_Tr = dx_newParticle * ang.cos() + dz_newParticle * ang.sin();
                let z1_Tr = -dx_newParticle * ang.sin() + dz_newParticle * ang.cos();
                let xtmin = (-(clearance_factor as f64 * dx)) as f32;
                let xtmax = (c.rigid.antiferBottom[b] as f64 + clearance_factor as f64 * dx) as f32;
                let ratio_temp = c.rigid.Antifer_HeightRatio[b] / c.rigid.Antifer_XRatio[b];
                let b_temp = c.rigid.antiferBottom[b];
                let (ztmaxo, xtmin2, xtmax2);
                if x1_Tr < 0.5 * b_temp {
                    ztmaxo = fmin(ratio_temp * x1_Tr, c.rigid.antiferHeight[b]);
                    xtmin2 = x1_Tr - (z1_Tr - ztmaxo) / ratio_temp;
                    xtmax2 = xtmax;
                } else {
                    let z = fmin(-(ratio_temp * (x1_Tr - b_temp)), c.rigid.antiferHeight[b]);
                    xtmin2 = xtmin;
                    xtmax2 = x1_Tr + (z1_Tr - z) / ratio_temp;
                    ztmaxo = if z < 0.0 { 0.0 } else { z };
                }
                let ztmin = (-(clearance_factor as f64 * dz)) as f32;
                let ztmax = (ztmaxo as f64 + clearance_factor as f64 * dz) as f32;
                i_outsideObject = if x1_Tr > xtmin && x1_Tr < xtmax {
                    if z1_Tr > ztmin && z1_Tr < ztmax {
                        0
                    } else if (z1_Tr as f64) < c.rigid.antiferHeight[b] as f64 + 0.5f32 as f64 * dz
                    {
                        if x1_Tr > xtmin2 && x1_Tr < xtmax2 {
                            0
                        } else {
                            1
                        }
                    } else {
                        1
                    }
                } else {
                    1
                };
            } else {
                return Err(Error::file(
                    self.inp.name(),
                    format!(
                        "invalid floating object type {} of body {} (fill_part handles 1 = square, 2 = Antifer)",
                        c.rigid.iopt_FloatingObject_type[b], i_num_FB
                    ),
                ));
            }
        }
        Ok(if i_outsideObject == 1 { 1 } else { 0 })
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
