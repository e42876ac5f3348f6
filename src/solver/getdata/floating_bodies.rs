//! getdata's floating bodies: each body's record of the floating-body file, checked and printed.

use super::*;
use crate::solver::common::RigidBodies;

/// read_floating_bodies_file: body i_num_FB's particles (from i_ini to its
/// last) pointed at it with their offsets from its centre, its force sums
/// cleared and its friction's speed scale set; the next body's first
/// particle.
fn attach_body<X: Real>(
    rigid: &mut RigidBodies<X>,
    part: &Particles<X>,
    phys: &Physics,
    i_num_FB: i32,
    i_ini: i32,
) -> i32 {
    let k = i_num_FB as usize;
    for i in i_ini.max(1) as usize..=rigid.nb_FB[k].max(0) as usize {
        rigid.i_FB_Pointer_Info[i] = i_num_FB;
        rigid.xp_minus_R0[i] = part.xp[i] - rigid.Box_XC[k];
        rigid.zp_minus_R0[i] = part.zp[i] - rigid.Box_ZC[k];
    }
    rigid.BodyForce_x = 0.0;
    rigid.BodyForce_z = 0.0;
    for v in rigid.X_nonFriction.iter_mut() {
        *v = 0.0;
    }
    for v in rigid.Z_nonFriction.iter_mut() {
        *v = 0.0;
    }
    rigid.u_parallel_max = phys.cs0 * 1.0e-4;
    rigid.one_over_u_parallel_max = 1.0 / rigid.u_parallel_max;
    rigid.nb_FB[k] + 1
}

impl<X: Real> Sph<X> {
    /// read_moving_objects, the floating-body file: each body's mass, inertia, size, motion and particles; then the moving-objects summary.
    #[allow(non_snake_case)]
    pub(super) fn read_floating_bodies_file(&mut self, MovingObjectsFile: &str) -> Result<()> {
        let mut r = crate::inputs::Reader::new(
            open_input(&self.io, MovingObjectsFile)?,
            File::FloatingBodies,
        );
        let c = &mut self.c;
        r.read(
            &mut [Slot::I(&mut c.rigid.iopt_FloatingBodies)],
            "iopt_FloatingBodies",
        )?;
        // Cleared without writing the zeros that are there already: a case
        // without floating bodies never reads the array again.
        crate::memory::zero_i32(&mut c.rigid.i_FB_Pointer_Info);
        if c.rigid.iopt_FloatingBodies == 1 {
            r.read(&mut [Slot::I(&mut c.moving.nbfm)], "nbfm")?;
            self.io.say(&[]);
            self.io
                .say(&[Item::S("-- Opening Floating Body Input Files --")]);
            let mut i_ini = self.c.moving.nbfm + 1;
            let mut num_FB_counter = 0;
            loop {
                let mut i_num_FB = 0i32;
                if !read_or_end(&mut r.r, &mut [Slot::I(&mut i_num_FB)], "i_num_FB")? {
                    // END=76: no more bodies.
                    self.io.say(&[]);
                    break;
                }
                let line = r.line();
                if i_num_FB > crate::solver::common::NUM_FB_MAX || i_num_FB < 1 {
                    self.io
                        .say(&[Item::S("Number of floating Bodies exceeds max value")]);
                    return Err(Error::at(
                        MovingObjectsFile,
                        line,
                        format!(
                            "floating body number {} is outside 1..{} (num_FB_max of the original)",
                            i_num_FB,
                            crate::solver::common::NUM_FB_MAX
                        ),
                    ));
                }
                let k = i_num_FB as usize;
                self.read_floating_body(&mut r, k, MovingObjectsFile)?;
                self.say_floating_body(i_num_FB, k);
                let c = &mut self.c;
                i_ini = attach_body(&mut c.rigid, &c.part, &c.phys, i_num_FB, i_ini);
                num_FB_counter += 1;
                self.io.say(&[]);
            }
            let c = &mut self.c;
            c.rigid.num_FB = num_FB_counter;
            let io = &mut self.io;
            io.say(&[
                Item::S("Number of Floating Bodies, num_FB "),
                Item::I(c.rigid.num_FB),
            ]);
            io.say(&[
                Item::S("nbfm, nstart "),
                Item::I(c.moving.nbfm),
                Item::I(c.bp.nstart),
            ]);
            io.say(&[Item::S("--- Floating Body info loaded ---")]);
            io.say(&[]);
        }
        self.opt.floating_bodies = self.c.rigid.iopt_FloatingBodies == 1;

        moving_objects::moving_objects_summary(&mut self.io, &mut self.c.moving, &self.c.rigid)
    }

    /// read_floating_bodies_file, one body's record k: its mass, inertia,
    /// size, density, specific weight, friction, centre, motion and last
    /// particle.
    #[allow(non_snake_case)]
    pub(super) fn read_floating_body(
        &mut self,
        r: &mut crate::inputs::Reader,
        k: usize,
        MovingObjectsFile: &str,
    ) -> Result<()> {
        let c = &mut self.c;
        r.read(&mut [Slot::R4(&mut c.rigid.bigMass[k])], "bigMass")?;
        r.read(
            &mut [Slot::R4(&mut c.rigid.bigInertiaYY[k])],
            "bigInertiaYY",
        )?;
        r.read(
            &mut [
                Slot::R4(&mut c.rigid.XcylinderDimension[k]),
                Slot::R4(&mut c.rigid.ZcylinderDimension[k]),
            ],
            "XcylinderDimension,ZcylinderDimension",
        )?;
        r.read(
            &mut [Slot::R4(&mut c.rigid.cylinderDensity[k])],
            "cylinderDensity",
        )?;
        r.read(
            &mut [Slot::R4(&mut c.rigid.FB_SpecificWeight[k])],
            "FB_SpecificWeight",
        )?;
        r.read(
            &mut [Slot::R4(&mut c.rigid.friction_coeff[k])],
            "friction_coeff",
        )?;
        read_pair_x(
            &mut r.r,
            &mut c.rigid.Box_XC[k],
            &mut c.rigid.Box_ZC[k],
            "Box_XC,Box_ZC",
        )?;
        r.read(
            &mut [
                Slot::R4(&mut c.rigid.bigU[k]),
                Slot::R4(&mut c.rigid.bigW[k]),
                Slot::R4(&mut c.rigid.bigOmegaY[k]),
            ],
            "bigU,bigW,bigOmegaY",
        )?;
        r.read(&mut [Slot::I(&mut c.rigid.nb_FB[k])], "nb_FB")?;
        if c.rigid.nb_FB[k] > c.phys.np {
            return Err(Error::at(
                MovingObjectsFile,
                r.line(),
                format!("nb_FB = {} is beyond np = {}", c.rigid.nb_FB[k], c.phys.np),
            ));
        }
        Ok(())
    }

    /// read_floating_bodies_file, body `i_num_FB` (record k) on the screen.
    #[allow(non_snake_case)]
    pub(super) fn say_floating_body(&mut self, i_num_FB: i32, k: usize) {
        let c = &self.c;
        let io = &mut self.io;
        io.say(&[Item::S("i_num_FB     "), Item::I(i_num_FB)]);
        for (label, v) in [
            ("bigMass      ", c.rigid.bigMass[k]),
            ("bigInertiaYY ", c.rigid.bigInertiaYY[k]),
            ("XcylinderDimension ", c.rigid.XcylinderDimension[k]),
            ("ZcylinderDimension ", c.rigid.ZcylinderDimension[k]),
            ("cylinderDensity    ", c.rigid.cylinderDensity[k]),
            ("SpecificWeight     ", c.rigid.FB_SpecificWeight[k]),
            ("friction_coeff     ", c.rigid.friction_coeff[k]),
        ] {
            io.say(&[Item::S(label), Item::R4(v)]);
        }
        io.say(&[Item::S("Initial Conditions:")]);
        io.say(&[
            Item::S("Box_XC, Box_ZC    "),
            c.rigid.Box_XC[k].item(),
            c.rigid.Box_ZC[k].item(),
        ]);
        io.say(&[
            Item::S("bigU, bigW  "),
            Item::R4(c.rigid.bigU[k]),
            Item::R4(c.rigid.bigW[k]),
        ]);
        io.say(&[Item::S("OmegaY  "), Item::R4(c.rigid.bigOmegaY[k])]);
        io.say(&[Item::S("nb_FB        "), Item::I(c.rigid.nb_FB[k])]);
    }
}
