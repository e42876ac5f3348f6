//! The generator's closing steps (main_program's last sections): INDAT written, the particles
//! checked, IPART, matlabin and RESTART written, the compiler and precision read, the summary printed.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::*;

impl Gen {
    /// SPHYSICSgen_2D, INDAT: spacings, h and 47 values, one a record, in getdata's order.
    pub(super) fn write_indat(&mut self, m: &mut MainLocals) {
        m.dy = 0.0;
        self.c.domain.dpx = m.dx as f32;
        self.c.domain.dpy = m.dy;
        self.c.domain.dpz = m.dz as f32;

        self.open(11, "INDAT");
        let c = &self.c;
        let head = [
            Item::I(c.phys.i_kernel),
            Item::I(c.phys.i_algorithm),
            Item::I(c.phys.i_DensityFilter),
            Item::I(c.phys.i_viscos),
            Item::I(c.normals.iBC),
            Item::I(c.domain.i_periodicOBs[1]),
            Item::I(c.domain.i_periodicOBs[2]),
            Item::I(c.domain.i_periodicOBs[3]),
            Item::I(c.phys.lattice),
            Item::I(c.phys.i_EoS),
            Item::R4(c.domain.h_SWL),
            Item::R4(c.phys.B),
            Item::R4(c.phys.gamma),
            Item::R4(m.coef),
            Item::R4(m.eps),
            Item::R4(c.phys.rho0),
            Item::R4(c.phys.viscos_val),
            Item::R4(m.visc_wall),
            Item::R4(c.domain.vlx),
            Item::R4(c.domain.vly),
            Item::R4(c.domain.vlz),
        ];
        for it in head {
            self.wr(11, &[it]);
        }
        let (dx, dz) = (m.dx, m.dz);
        self.wr_raw(11, &es64(dx, 13, 7));
        self.wr_raw(11, &es32(m.dy, 13, 7));
        self.wr_raw(11, &es64(dz, 13, 7));
        self.c.phys.h = (m.coefficient as f64 * (dx * dx + dz * dz).sqrt()) as f32;
        let c = &self.c;
        let tail = [
            Item::R4(c.phys.h),
            Item::I(c.domain.np),
            Item::I(c.domain.nb),
            Item::I(c.moving.nbf),
            Item::I(m.ivar_dt),
            Item::R4(c.clock.dt),
            Item::R4(c.clock.tmax),
            Item::R4(c.clock.out),
            Item::R4(c.clock.trec_ini),
            Item::R4(m.dtrec_det),
            Item::R4(m.t_sta_det),
            Item::R4(m.t_end_det),
            Item::I(c.clock.i_restartRun),
            Item::R4(c.clock.CFL_number),
            Item::R4(m.TE0),
            Item::I(c.phys.i_kernelcorrection),
            Item::I(c.phys.iRiemannSolver),
            Item::I(c.phys.iTVD),
            Item::R4(m.beta_lim),
            Item::I(m.i_vort),
            Item::I(m.ndt_VerletPerform),
            Item::I(m.ndt_FilterPerform),
            Item::I(m.ndt_DBCPerform),
        ];
        for it in tail {
            self.wr(11, &[it]);
        }
        self.close(11);
    }

    /// SPHYSICSgen_2D, after INDAT: domain bounds, position check, normals (repulsive force).
    pub(super) fn check_particles(&mut self, m: &MainLocals) -> Result<()> {
        self.c.domain.xb_min = 0.0;
        self.c.domain.xb_max = self.c.domain.vlx;
        self.c.domain.yb_min = 0.0;
        self.c.domain.yb_max = self.c.domain.vly;
        self.c.domain.zb_min = 0.0;
        self.c.domain.zb_max = self.c.domain.vlz;

        // A case without fluid writes files the solver runs to the end with
        // nothing moving (a fluid block outside the tank, a spacing larger
        // than the block, a negative depth).
        if self.c.domain.np <= self.c.domain.nb {
            let show = |v: f64| {
                if v != 0.0 && (v.abs() >= 1e6 || v.abs() < 1e-4) {
                    format!("{:e}", v)
                } else {
                    format!("{}", v)
                }
            };
            return Err(Error::file(
                self.inp.name(),
                format!(
                    "the case makes no fluid particle (np = nb = {}): check the fluid blocks' \
                     corners against the tank and the spacing dx = {}, dz = {}",
                    self.c.domain.nb,
                    show(m.dx),
                    show(m.dz)
                ),
            ));
        }

        self.position_check(m.dx, m.dz)?;

        if self.c.normals.iBC == 1 {
            self.normals_Calc_2D();
            self.normals_FileWrite_2D();
        }
        Ok(())
    }

    /// SPHYSICSgen_2D, IPART: each particle's position, velocity, density, pressure and mass.
    pub(super) fn write_ipart(&mut self) {
        self.say(&[]);
        self.say_str("Writing IPART file ...");
        self.say(&[]);

        self.open(13, "IPART");
        let np = self.c.domain.np.max(0) as usize;
        self.c.ensure_particle(np);
        let mut ipart = String::with_capacity(np * 113);
        for i in 1..=np {
            let c = &self.c;
            ipart.push_str(&e64(c.part.xp[i], 16, 8));
            ipart.push_str(&e64(c.part.zp[i], 16, 8));
            for v in [
                c.part.up[i],
                c.part.wp[i],
                c.part.rhop[i],
                c.part.p[i],
                c.part.pm[i],
            ] {
                ipart.push_str(&e32(v, 16, 8));
            }
            ipart.push('\n');
        }
        self.unit(13).extend_from_slice(ipart.as_bytes());
        self.close(13);
        self.say_str("IPART file written");
        self.say(&[]);
    }

    /// SPHYSICSgen_2D, matlabin (counts and sizes) and RESTART (step 0 with checkpointing).
    pub(super) fn write_matlabin_and_restart(&mut self) {
        self.open(18, "matlabin");
        let c = &self.c;
        let m = [
            Item::I(c.domain.np),
            Item::R4(c.domain.vlx),
            Item::R4(c.domain.vly),
            Item::R4(c.domain.vlz),
            Item::R4(c.clock.out),
            Item::I(c.domain.nb),
            Item::I(c.moving.nbf),
        ];
        for it in m {
            self.wr(18, &[it]);
        }
        self.close(18);

        // a new run with checkpointing starts from step 0
        if self.c.clock.i_restartRun == 2 {
            self.open(44, "RESTART");
            let rec = format!(
                "{}{}{}{}",
                ifmt(0, 8),
                e32(0.0, 16, 8),
                ifmt(0, 8),
                e32(self.c.clock.dt, 16, 8)
            );
            self.wr_raw(44, &rec);
            self.close(44);
        }
    }

    /// SPHYSICSgen_2D, compiler and precision: compiler choice, routine check, precisionWrite.
    pub(super) fn read_compiler_and_precision(&mut self) -> Result<()> {
        self.say_str("Which compiler is desired? ");
        self.say_str("Linux: 1 = gfortran, 2 = ifort");
        self.say_str("Windows: 3 = ifort, 4 = Silverfrost FTN95");
        let mut i_compile_opt = 0;
        self.read(
            &mut [Slot::I(&mut i_compile_opt)],
            "Which compiler is desired?",
        )?;
        self.say(&[Item::I(i_compile_opt)]);
        self.check_routine_choice()?;

        self.precisionWrite(i_compile_opt)
    }

    /// SPHYSICSgen_2D, closing: the particle counts and the generation-time line.
    pub(super) fn print_summary(&mut self) {
        let c = &self.c;
        let (nbf, nbfm, nb, np) = (c.moving.nbf, c.moving.nbfm, c.domain.nb, c.domain.np);
        self.say(&[Item::S("nbf  "), Item::I(nbf)]);
        self.say(&[Item::S("nbfm "), Item::I(nbfm)]);
        self.say(&[Item::S("nb   "), Item::I(nb)]);
        self.say(&[Item::S("np   "), Item::I(np)]);
        // the generation time is not measured: it could never match
        let line = format!(
            "{:<15} {}{:<14} {}{:<8}",
            "Generated np = ",
            ifmt(np, 9),
            " particles in ",
            f32_(0.0, 5, 2),
            " seconds"
        );
        self.say_raw(&line);
    }

    /// The option combinations for which the original's routine selection
    /// (tocompile_*) stops: the conservative (Vila) formulation has no SPS,
    /// Verlet or Beeman variant.
    pub(super) fn check_routine_choice(&mut self) -> Result<()> {
        if self.c.phys.i_ConservativeFormulation != 1 {
            return Ok(());
        }
        let what = if self.c.phys.i_viscos == 3 {
            "the laminar + SPS viscosity"
        } else if self.c.phys.i_algorithm == 2 {
            "the Verlet algorithm"
        } else if self.c.phys.i_algorithm == 4 {
            "the Beeman algorithm"
        } else {
            return Ok(());
        };
        self.say(&[]);
        self.say_str("Not a valid Option : ");
        self.say_str(&format!("{} in Conservative formulation", what));
        Err(Error::file(
            self.inp.name(),
            format!(
                "the conservative Riemann solver (Riemann solver 1) is not available with {}",
                what
            ),
        ))
    }

    /// Port of precisionWrite: the precision of the positions for the
    /// solver, written as the record of [`PRECISION_FILE`] in the case
    /// folder instead of the original's include file.
    pub fn precisionWrite(&mut self, i_compile_opt: i32) -> Result<()> {
        let _ = i_compile_opt;
        self.say(&[]);
        self.say_str("Enter Desired Precision of XYZ variables");
        self.say_str("1 = Single Precision ");
        self.say_str("2 = Double Precision ");
        let mut i_Precision = 0;
        self.read(
            &mut [Slot::I(&mut i_Precision)],
            "Enter Desired Precision of XYZ variables",
        )?;
        self.say(&[Item::I(i_Precision)]);
        let kind_XZ = if i_Precision == 1 {
            self.say(&[Item::S("Single Precision kind number is "), Item::I(4)]);
            4
        } else if i_Precision == 2 {
            self.say(&[Item::S("Double Precision kind number is "), Item::I(8)]);
            8
        } else {
            self.say_str("Invalid Choice for XYZ Precision");
            return Err(self.bad_option(
                "precision of XYZ variables",
                i_Precision,
                "1 single or 2 double",
            ));
        };
        self.say_str(&format!(
            "Writing {} (kind_XZ = {})",
            PRECISION_FILE, kind_XZ
        ));
        self.open(19, PRECISION_FILE);
        self.wr_raw(19, &precision_record(kind_XZ));
        self.close(19);
        self.say(&[]);
        Ok(())
    }
}
