//! fill_part: a block of water on the lattice, snapped to it, clear of the bed, the moving
//! objects, the trapezoids and the floating bodies, each particle with its hydrostatic pressure.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::*;
use crate::gen::common::RigidBodies;

/// fill_part's lattice: the first and last columns, the rows across, and
/// the block's corners as given, before they were snapped to the lattice.
#[derive(Debug, Clone, Copy)]
pub(super) struct Lattice {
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
pub(super) struct Column {
    i: i32,
    ZZinf: f32,
    d: (f64, f32, f64),
    expont: f32,
    g: f32,
}

impl Gen {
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
    pub(super) fn read_fill_box(&mut self, e: &mut Extent, dx: f64, dz: f64) -> Result<()> {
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
    pub(super) fn snap_fill_box(
        &mut self,
        e: &mut Extent,
        n: [i32; 2],
        XXmin_initial: f64,
        dx: f64,
        dz: f64,
    ) {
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
    pub(super) fn say_last_body_box(&mut self) {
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
    pub(super) fn say_snapped_box(&mut self, e: &Extent, beta: f32, n: [i32; 3]) {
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
    pub(super) fn fill_lattice(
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
    pub(super) fn fill_column(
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
    pub(super) fn water_particle(
        &mut self,
        nn: &mut i32,
        x1: f64,
        z1: f64,
        ZZmax: f64,
        col: &Column,
    ) {
        let (dx, dy, dz) = col.d;
        self.place_at_rest(nn, x1, 0.0, z1);
        self.pressure(*nn, ZZmax, dx, dy, dz, col.expont, col.g);
    }

    /// fill_part: 1 where a water particle at (x1, z1) is clear of the
    /// moving objects, the trapezoids and the floating bodies, each checked
    /// only while the ones before leave it clear.
    pub(super) fn outside_every_object(
        &mut self,
        x1: f64,
        z1: f64,
        dx: f64,
        dz: f64,
    ) -> Result<i32> {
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
    pub(super) fn outside_moving_objects(&self, x1: f64, z1: f64, dx: f64, dz: f64) -> i32 {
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
    pub(super) fn outside_trapezoids(&self, x1: f64, z1: f64, dz: f64) -> i32 {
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
    pub(super) fn outside_floating_bodies(
        &self,
        x1: f64,
        z1: f64,
        dx: f64,
        dz: f64,
    ) -> Result<i32> {
        let c = &self.c;
        let mut i_num_FB = 0;
        let mut i_outsideObject = 1;
        while i_num_FB < c.rigid.num_FB && i_outsideObject == 1 {
            i_num_FB += 1;
            let b = i_num_FB as usize;
            if c.rigid.iopt_FloatingObject_type[b] == 1 {
                i_outsideObject = outside_square(&c.rigid, b, (x1, z1), (dx, dz));
            } else if c.rigid.iopt_FloatingObject_type[b] == 2 {
                i_outsideObject = outside_antifer(&c.rigid, b, (x1, z1), (dx, dz));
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
}

/// fill_part: 1 where (x1, z1) is clear of square body b (in its frame,
/// rotated about its centre of gravity), else 0.
fn outside_square(
    rigid: &RigidBodies,
    b: usize,
    (x1, z1): (f64, f64),
    (dx, dz): (f64, f64),
) -> i32 {
    let clearance_factor: f32 = 0.99;
    let ang = rigid.body_Angle[b];
    let dx_newParticle = (x1 - rigid.Box_XC[b] as f64) as f32;
    let dz_newParticle = (z1 - rigid.Box_ZC[b] as f64) as f32;
    let x1_Tr = dx_newParticle * ang.cos() + dz_newParticle * ang.sin();
    let z1_Tr = -dx_newParticle * ang.sin() + dz_newParticle * ang.cos();
    let xtmin = (-(0.5 * rigid.XcylinderDimension[b]) as f64 - clearance_factor as f64 * dx) as f32;
    let xtmax = ((0.5 * rigid.XcylinderDimension[b]) as f64 + clearance_factor as f64 * dx) as f32;
    let ztmin = (-(0.5 * rigid.ZcylinderDimension[b]) as f64 - clearance_factor as f64 * dz) as f32;
    let ztmax = ((0.5 * rigid.ZcylinderDimension[b]) as f64 + clearance_factor as f64 * dz) as f32;
    if x1_Tr > xtmin && x1_Tr < xtmax && z1_Tr > ztmin && z1_Tr < ztmax {
        0
    } else {
        1
    }
}

/// fill_part: 1 where (x1, z1) is clear of Antifer block b (in its frame,
/// rotated about its bottom left-hand corner), else 0.
fn outside_antifer(
    rigid: &RigidBodies,
    b: usize,
    (x1, z1): (f64, f64),
    (dx, dz): (f64, f64),
) -> i32 {
    let clearance_factor: f32 = 0.99;
    let ang = rigid.body_Angle[b];
    let dx_newParticle = (x1 - rigid.x_cyl_min[b] as f64) as f32;
    let dz_newParticle = (z1 - rigid.z_cyl_min[b] as f64) as f32;
    let x1_Tr = dx_newParticle * ang.cos() + dz_newParticle * ang.sin();
    let z1_Tr = -dx_newParticle * ang.sin() + dz_newParticle * ang.cos();
    let xtmin = (-(clearance_factor as f64 * dx)) as f32;
    let xtmax = (rigid.antiferBottom[b] as f64 + clearance_factor as f64 * dx) as f32;
    let ratio_temp = rigid.Antifer_HeightRatio[b] / rigid.Antifer_XRatio[b];
    let b_temp = rigid.antiferBottom[b];
    let (ztmaxo, xtmin2, xtmax2);
    if x1_Tr < 0.5 * b_temp {
        ztmaxo = fmin(ratio_temp * x1_Tr, rigid.antiferHeight[b]);
        xtmin2 = x1_Tr - (z1_Tr - ztmaxo) / ratio_temp;
        xtmax2 = xtmax;
    } else {
        let z = fmin(-(ratio_temp * (x1_Tr - b_temp)), rigid.antiferHeight[b]);
        xtmin2 = xtmin;
        xtmax2 = x1_Tr + (z1_Tr - z) / ratio_temp;
        ztmaxo = if z < 0.0 { 0.0 } else { z };
    }
    let ztmin = (-(clearance_factor as f64 * dz)) as f32;
    let ztmax = (ztmaxo as f64 + clearance_factor as f64 * dz) as f32;
    if x1_Tr > xtmin && x1_Tr < xtmax {
        if z1_Tr > ztmin && z1_Tr < ztmax {
            0
        } else if (z1_Tr as f64) < rigid.antiferHeight[b] as f64 + 0.5f32 as f64 * dz {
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
    }
}
