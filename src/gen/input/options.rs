//! The generator's numerical options (main_program's first sections): kernel and time stepping,
//! density filter, kernel correction, viscosity, vorticity, equation of state, sound speed, boundary
//! type and Riemann solver.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::*;

impl Gen {
    /// SPHYSICSgen_2D, kernel and time stepping: kernel, algorithm, Verlet correction interval.
    pub(super) fn read_kernel_and_stepping(&mut self, m: &mut MainLocals) -> Result<()> {
        self.say_str("Choose KERNEL");
        self.say_str("Gaussian        = 1");
        self.say_str("Quadratic       = 2");
        self.say_str("Cubic- Spline   = 3");
        self.say_str("Quintic Wendland= 5");
        self.c.phys.i_kernel = self.read_option(
            "Choose KERNEL",
            "kernel",
            &[1, 2, 3, 5],
            "1 Gaussian, 2 quadratic, 3 cubic spline or 5 quintic Wendland",
        )?;
        self.say(&[Item::I(self.c.phys.i_kernel)]);

        self.say_str("Choose ALGORITHM");
        self.say_str("Predictor- Corrector = 1");
        self.say_str("Verlet               = 2");
        self.say_str("Symplectic           = 3");
        self.say_str("Beeman               = 4");
        self.c.phys.i_algorithm = self.read_option(
            "Choose ALGORITHM",
            "time-stepping algorithm",
            &[1, 2, 3, 4],
            "1 predictor-corrector, 2 Verlet, 3 symplectic or 4 Beeman",
        )?;
        self.say(&[Item::I(self.c.phys.i_algorithm)]);

        let mut ndt_VerletPerform = 0;
        if self.c.phys.i_algorithm == 2 {
            self.say_str(" ndt_VerletPerform ? ");
            self.read(
                &mut [Slot::I(&mut ndt_VerletPerform)],
                "ndt_VerletPerform ?",
            )?;
            if ndt_VerletPerform == 0 {
                return Err(self.bad_option(
                    "ndt_VerletPerform",
                    0,
                    "a non-zero number of steps between Verlet corrections",
                ));
            }
            self.say(&[Item::I(ndt_VerletPerform)]);
        }
        m.ndt_VerletPerform = ndt_VerletPerform;
        Ok(())
    }

    /// SPHYSICSgen_2D, density filter: none, Shepard or MLS, and how often it runs.
    pub(super) fn read_density_filter(&mut self, m: &mut MainLocals) -> Result<()> {
        self.say_str(" Use Density filter (0=no, 1=Shepard, 2=MLS) ??");
        self.c.phys.i_DensityFilter = self.read_option(
            "Use Density filter (0=no, 1=Shepard, 2=MLS) ??",
            "density filter",
            &[0, 1, 2],
            "0 none, 1 Shepard or 2 MLS",
        )?;
        self.say(&[Item::I(self.c.phys.i_DensityFilter)]);
        let mut ndt_FilterPerform = 0;
        if self.c.phys.i_DensityFilter > 0 {
            self.say_str(" ndt_FilterPerform ? ");
            self.read(
                &mut [Slot::I(&mut ndt_FilterPerform)],
                "ndt_FilterPerform ?",
            )?;
            if ndt_FilterPerform == 0 {
                return Err(self.bad_option(
                    "ndt_FilterPerform",
                    0,
                    "a non-zero number of steps between density filter passes",
                ));
            }
            self.say(&[Item::I(ndt_FilterPerform)]);
        }
        m.ndt_FilterPerform = ndt_FilterPerform;
        Ok(())
    }

    /// SPHYSICSgen_2D, kernel correction: none, kernel or gradient kernel correction.
    pub(super) fn read_kernel_correction(&mut self) -> Result<()> {
        self.say_str(" Use kernel & gradient correction ??");
        self.say_str(
            " 0=no, 1= Kernel correction,                           2= Gradient kernel correction",
        );
        self.c.phys.i_kernelcorrection = self.read_option(
            "Use kernel & gradient correction ??",
            "kernel correction",
            &[0, 1, 2],
            "0 none, 1 kernel correction or 2 gradient kernel correction",
        )?;
        self.say(&[Item::I(self.c.phys.i_kernelcorrection)]);
        Ok(())
    }

    /// SPHYSICSgen_2D, constants: gravity, pi and no periodic boundaries.
    pub(super) fn set_constants(&mut self, m: &mut MainLocals) {
        m.g = 9.81;
        self.c.phys.pi = 4.0f32 * 1.0f32.atan();
        self.c.domain.i_periodicOBs = [0; 4];
    }

    /// SPHYSICSgen_2D, viscosity: its kind and its value (alpha or the laminar nu).
    pub(super) fn read_viscosity(&mut self) -> Result<()> {
        self.say_str("Kind of viscosity  ??");
        self.say_str(" (1) Artificial (2) Laminar (3) Laminar +SPS");
        self.c.phys.i_viscos = self.read_option(
            "Kind of viscosity  ??",
            "viscosity treatment",
            &[1, 2, 3],
            "1 artificial, 2 laminar or 3 laminar + SPS",
        )?;
        self.say(&[Item::I(self.c.phys.i_viscos)]);
        let mut viscos_val = self.c.phys.viscos_val;
        if self.c.phys.i_viscos == 1 {
            self.say_str("Alpha  ??");
            self.read(&mut [Slot::R4(&mut viscos_val)], "Alpha  ??")?;
        } else {
            self.say_str("Laminar Viscosity Nu  ??");
            self.read(&mut [Slot::R4(&mut viscos_val)], "Laminar Viscosity Nu  ??")?;
        }
        self.c.phys.viscos_val = viscos_val;
        self.say(&[Item::R4(viscos_val)]);
        Ok(())
    }

    /// SPHYSICSgen_2D, vorticity: whether the solver prints it.
    pub(super) fn read_vorticity(&mut self, m: &mut MainLocals) -> Result<()> {
        self.say_str("vorticity printing ? (1=yes)");
        let mut i_vort = 0;
        self.read(&mut [Slot::I(&mut i_vort)], "vorticity printing ? (1=yes)")?;
        self.say(&[Item::I(i_vort)]);
        m.i_vort = i_vort;
        Ok(())
    }

    /// SPHYSICSgen_2D, equation of state: its choice and the maximum depth h_SWL.
    pub(super) fn read_eos_and_depth(&mut self) -> Result<()> {
        self.say(&[]);
        self.say_str(" Choose Equation of State (EoS)");
        self.say_str(" 1: Weakly Compressible Fluid (Taits equation)");
        self.say_str(" 2: Ideal Gas Equation");
        self.say_str(" 3: Weakly Compressible Fluid (Morris equation)");
        self.say_str(" 4: Incompressible Fluid (Poissons equation)");
        let mut i_EoS = 0;
        self.read(&mut [Slot::I(&mut i_EoS)], "Choose Equation of State (EoS)")?;
        self.c.phys.i_EoS = i_EoS;
        self.say(&[Item::S("i_EoS"), Item::I(i_EoS)]);
        if i_EoS > 3 {
            self.say_str("It is not avaliable yet");
        }
        if !(1..=3).contains(&i_EoS) {
            return Err(self.bad_option(
                "equation of state",
                i_EoS,
                "1 Tait, 2 ideal gas or 3 Morris; 4 (Poisson) is not available",
            ));
        }

        self.say_str(" Maximum Depth in the simulation, h_SWL");
        let mut h_SWL = self.c.domain.h_SWL;
        self.read(
            &mut [Slot::R4(&mut h_SWL)],
            "Maximum Depth in the simulation, h_SWL",
        )?;
        self.c.domain.h_SWL = h_SWL;
        self.say(&[Item::R4(h_SWL)]);
        Ok(())
    }

    /// SPHYSICSgen_2D, sound speed: B and the sound speed, or the ideal gas's initial TE.
    pub(super) fn read_sound_speed(&mut self, m: &mut MainLocals) -> Result<()> {
        let h_SWL = self.c.domain.h_SWL;
        if self.c.phys.i_EoS == 1 || self.c.phys.i_EoS == 3 {
            self.say_str(" Coefficient of Speed of sound ( 10 , 40 ) ??");
            let mut coef = 0f32;
            self.read(
                &mut [Slot::R4(&mut coef)],
                "Coefficient of Speed of sound ( 10 , 40 ) ??",
            )?;
            self.say(&[Item::R4(coef)]);
            m.coef = coef;
            let coef2 = coef * coef;
            self.c.phys.rho0 = 1000.0;
            self.c.phys.gamma = 7.0;
            m.expont = 1.0 / self.c.phys.gamma;
            m.TE0 = 0.0;
            // B from the depth and the sound-speed coefficient
            self.c.phys.B = coef2 * self.c.phys.rho0 * m.g * self.c.domain.h_SWL / 7.0;
            let Co = powr32((self.c.phys.B * 7.0) / self.c.phys.rho0, 0.5);
            let B = self.c.phys.B;
            // Each value finite on its own can still overflow B in single
            // precision (coef = 1e30, or h_SWL = 1e35 with coef 10): every
            // pressure would then be Infinity.
            if !(B.is_finite() && Co.is_finite()) {
                return Err(self.bad_line(format!(
                    "the sound-speed coefficient {} with the maximum depth h_SWL = {} \
                     makes B = coef^2 rho0 g h_SWL / 7 = {} (beyond single precision): \
                     it must be a few tens (typically 10 to 40)",
                    coef, h_SWL, B
                )));
            }
            self.say(&[Item::S(" B=coef2*rho0*g*(h_SWL)/7.0 ="), Item::R4(B)]);
            self.say(&[
                Item::S(" Co="),
                Item::R4(coef),
                Item::S("*V="),
                Item::R4(Co),
            ]);
        } else {
            self.say_str(" B and coefficient of speed of sound are not used ");
            m.coef = 0.0;
            self.c.phys.rho0 = 1.0;
            self.c.phys.gamma = 1.4;
            m.expont = 1.0 / self.c.phys.gamma;
            self.say_str(" Set an intial value for TE ");
            let mut TE0 = 0f32;
            self.read(&mut [Slot::R4(&mut TE0)], "Set an intial value for TE")?;
            m.TE0 = TE0;
            self.say(&[Item::R4(TE0)]);
        }
        Ok(())
    }

    /// SPHYSICSgen_2D, boundary type: repulsive force (wall viscosity) or dynamic (DBC interval).
    pub(super) fn read_boundary_type(&mut self, m: &mut MainLocals) -> Result<()> {
        self.say_str("Choose Boundary Type");
        self.say_str("Monaghan & Kos (1999) = 1");
        self.say_str("Dalrymple & Knio (2001) = 2");
        self.c.normals.iBC = self.read_option(
            "Choose Boundary Type",
            "boundary type",
            &[1, 2],
            "1 repulsive force (Monaghan & Kos) or 2 dynamic (Dalrymple & Knio)",
        )?;
        self.say(&[Item::I(self.c.normals.iBC)]);
        if self.c.normals.iBC == 1 {
            self.say_str(" Enter wall viscosity value for Monaghan & Kos (1999) ");
            let mut v = 0f32;
            self.read(
                &mut [Slot::R4(&mut v)],
                "Enter wall viscosity value for Monaghan & Kos (1999)",
            )?;
            m.visc_wall = v;
            self.say(&[Item::S(" visc_wall = "), Item::R4(m.visc_wall)]);
            return Ok(());
        }
        m.visc_wall = 0.0;
        self.say_str(" Use Hughes & Graham (2009) correction ?  ");
        self.say_str(" ndt_DBCPerform ? (1 means no correction) ");
        let mut ndt_DBCPerform = 0;
        self.read(
            &mut [Slot::I(&mut ndt_DBCPerform)],
            "ndt_DBCPerform ? (1 means no correction)",
        )?;
        if ndt_DBCPerform == 0 {
            ndt_DBCPerform = 1;
        }
        m.ndt_DBCPerform = ndt_DBCPerform;
        self.say(&[Item::I(ndt_DBCPerform)]);
        if self.c.phys.i_algorithm == 2 && ndt_DBCPerform != 1 {
            self.say_str(
                "Hughes & Graham (2009) correction is not          going to work for Verlet algorithm",
            );
            return Err(self.bad_line(format!(
                "ndt_DBCPerform = {}: the Hughes & Graham correction does not work with the Verlet algorithm (use 1)",
                ndt_DBCPerform
            )));
        } else if self.c.phys.i_algorithm == 2 {
            self.say_str(
                "Hughes & Graham (2009) correction is not          avaliable for Verlet algorithm",
            );
        }
        Ok(())
    }

    /// SPHYSICSgen_2D, Riemann solver: its choice, what it rules out, TVD, its Courant check.
    pub(super) fn read_riemann_solver(&mut self, m: &mut MainLocals) -> Result<()> {
        self.say_str(" Choose Riemann Solver");
        self.say_str(" 0: None ");
        self.say_str(" 1: Conservative (Vila 1999)");
        self.say_str(" 2: Non-Conservative (Parshikov et al. 2000)");
        self.c.phys.iRiemannSolver = self.read_option(
            "Choose Riemann Solver",
            "Riemann solver",
            &[0, 1, 2],
            "0 none, 1 conservative (Vila) or 2 non-conservative (Parshikov)",
        )?;
        let iR = self.c.phys.iRiemannSolver;
        self.say(&[Item::S("iRiemannSolver "), Item::I(iR)]);
        self.c.phys.i_ConservativeFormulation = if iR == 1 { 1 } else { 0 };
        if iR == 0 {
            self.c.phys.iTVD = 0;
            m.beta_lim = 0.0;
            return Ok(());
        }
        if self.c.phys.i_viscos == 1 {
            self.say_str("Cannot have Riemann Solver and Artificial Viscosity");
            return Err(self.bad_line(format!(
                "Riemann solver {} cannot be used with artificial viscosity (viscosity treatment 1)",
                iR
            )));
        }
        if self.c.phys.i_DensityFilter > 0 {
            self.say(&[]);
            self.say_str("It is not advised to have a density filter");
            self.say_str("AND a Riemann Solver simultaneously");
            self.say_str("DISABLING density filter ");
            self.c.phys.i_DensityFilter = 0;
            self.say(&[Item::S("i_densityFilter ="), Item::I(0)]);
        }
        self.say_str(" Use TVD, slope limiter (beta_lim)?");
        let mut iTVD = 0;
        self.read(
            &mut [Slot::I(&mut iTVD), Slot::R4(&mut m.beta_lim)],
            "Use TVD, slope limiter (beta_lim)?",
        )?;
        self.c.phys.iTVD = iTVD;
        self.say(&[
            Item::S("iTVD, beta_lim "),
            Item::I(iTVD),
            Item::R4(m.beta_lim),
        ]);
        let (Cmax, dtmax_Riemann) = self.courant_dtmax(m);
        self.say(&[]);
        self.say_str("--- Riemann Courant Stability Check ---");
        self.say(&[
            Item::S("Courant No. Cr = "),
            Item::R4(self.c.clock.CFL_number),
        ]);
        self.say(&[Item::S("B    =           "), Item::R4(self.c.phys.B)]);
        self.say(&[Item::S("Cmax =           "), Item::R4(Cmax)]);
        self.say(&[Item::S("dtmax_Riemann:   "), Item::R4(dtmax_Riemann)]);
        if dtmax_Riemann < self.c.clock.dt {
            self.say_str("dt is TOO big!!!!");
            self.say(&[Item::S("suggest: "), Item::R4(dtmax_Riemann)]);
        }
        Ok(())
    }
}
