//! The generator's antifer block (port of Antifer_Particles): a symmetric trapezoidal floating
//! body snapped to whole grid steps, its mass, inertia and outline.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::*;

/// The antifer's outline on the particle grid: the columns of its top and
/// bottom, its layers, and the inset of the top per unit of bottom length.
pub(super) struct AntiferGrid {
    N_start_top: i32,
    N_finish_top: i32,
    N_start_bottom: i32,
    N_finish_bottom: i32,
    L_start: i32,
    L_finish: i32,
    XRatio: f32,
}

impl Gen {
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
    pub(super) fn read_antifer_size(&mut self, nb: usize) -> Result<(f32, f32)> {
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
    pub(super) fn say_cyl_box(&mut self, nb: usize) {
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
    pub(super) fn snap_antifer_to_grid(
        &mut self,
        nb: usize,
        dx: f64,
        dz_v: f64,
    ) -> Result<AntiferGrid> {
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
    pub(super) fn antifer_mass_and_inertia(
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
    pub(super) fn report_antifer(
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
    pub(super) fn antifer_outline(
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
}
