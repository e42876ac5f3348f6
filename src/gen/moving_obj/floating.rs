//! The generator's floating bodies (port of FloatingBodies_Particles and FloatingSquare_Particles):
//! each body's inputs, mass and outline, and its record of `Floating_Bodies.txt`.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::*;

impl Gen {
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
    pub(super) fn new_floating_body(&mut self, kind: i32) -> Result<usize> {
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
    pub(super) fn floating_body_inputs(&mut self, nb: usize) -> Result<(f32, f32, f32, f32)> {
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
    pub(super) fn floating_body_particle(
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
    pub(super) fn write_floating_body(&mut self, nb: usize) {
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
    pub(super) fn square_mass_and_centre(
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
    pub(super) fn say_square_body(&mut self, nb: usize, size: (f32, f32), shift: (f32, f32)) {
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
    pub(super) fn square_extent(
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
    pub(super) fn square_outline(
        &mut self,
        nn: &mut i32,
        nb: usize,
        n: [i32; 4],
        start: (f32, f32),
        d: (f64, f32, f64),
    ) {
        let [N_start, N_finish, L_start, L_finish] = n;
        let (dx, _, dz_v) = d;
        let mut at = start;
        // Left side upwards, top rightwards, right side downwards, bottom
        // leftwards; between sides the corner is stepped back over.
        self.outline_side(nn, nb, (L_start, L_finish), false, dz_v, &mut at, d);
        at.0 = (at.0 as f64 - dx) as f32;
        self.outline_side(nn, nb, (N_start, N_finish), true, dx, &mut at, d);
        at.1 = (at.1 as f64 + dz_v) as f32;
        self.outline_side(nn, nb, (L_start, L_finish), false, -dz_v, &mut at, d);
        at.0 = (at.0 as f64 + dx) as f32;
        self.outline_side(nn, nb, (N_start, N_finish), true, -dx, &mut at, d);
    }

    /// square_outline: one side, `step` added to x (`along_x`) or to z
    /// before each particle, the side's particles linked along it.
    fn outline_side(
        &mut self,
        nn: &mut i32,
        nb: usize,
        (first, last): (i32, i32),
        along_x: bool,
        step: f64,
        at: &mut (f32, f32),
        (dx, dy, dz_v): (f64, f32, f64),
    ) {
        let (xc, zc) = (self.c.rigid.Box_XC[nb], self.c.rigid.Box_ZC[nb]);
        let ntemp = *nn;
        for idx in first..=last {
            let v = if along_x { &mut at.0 } else { &mut at.1 };
            *v = (*v as f64 + step) as f32;
            self.floating_body_particle(nn, nb, at.0, at.1, xc, zc, dx, dy, dz_v);
            self.side_links(*nn, idx, first, last);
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
