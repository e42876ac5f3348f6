//! Port of getdata_2D: INDAT, the initial particles (IPART or the restart
//! frame), NORMALS.init, the moving-object files, the kernel constants and
//! the cell grid.

use super::parameters::Options;
use super::real::Real;
use super::Sph;
use crate::error::{Error, Result};
use crate::fortran::intrinsics::{int32, nint32, powc32};
use crate::fortran::listread::{fixed_fields, parse_int, parse_real};
use crate::fortran::listwrite::Item;
use crate::fortran::{ListReader, Slot};
use crate::inputs::File;

impl<X: Real> Sph<X> {
    fn open_input(&self, name: &str) -> Result<ListReader> {
        let p = self.io.dir.join(name);
        let bytes = std::fs::read(&p)
            .map_err(|e| Error::file(name, format!("cannot open input file: {}", e)))?;
        Ok(ListReader::new(name, &String::from_utf8_lossy(&bytes)))
    }

    /// Port of getdata.
    pub fn getdata(&mut self) -> Result<()> {
        let mut r = self.open_input("INDAT")?;
        {
            let c = &mut self.c;
            #[rustfmt::skip]
            macro_rules! rd {
                (I $v:expr, $what:expr) => {{
                    r.read(&mut [Slot::I(&mut $v)], $what)?;
                    self.indat_lines.push(($what, r.line()));
                    self.indat_seen
                        .record(File::Indat, $what, 0, $v as f64, r.line())
                        .map_err(|m| Error::at("INDAT", r.line(), m))?;
                }};
                (R $v:expr, $what:expr) => {{
                    r.read(&mut [Slot::R4(&mut $v)], $what)?;
                    self.indat_reals.push(($what, r.line(), $v));
                    self.indat_seen
                        .record(File::Indat, $what, 0, $v as f64, r.line())
                        .map_err(|m| Error::at("INDAT", r.line(), m))?;
                }};
            }
            self.indat_reals.clear();
            self.indat_lines.clear();
            self.indat_seen.clear();
            let mut coef = 0f32;
            rd!(I c.i_kernel, "i_kernel");
            rd!(I c.i_algorithm, "i_algorithm");
            rd!(I c.i_DensityFilter, "i_densityFilter");
            rd!(I c.i_viscos, "i_viscos");
            rd!(I c.iBC, "iBC");
            rd!(I c.i_periodicOBs[0], "i_periodicOBs(1)");
            rd!(I c.i_periodicOBs[1], "i_periodicOBs(2)");
            rd!(I c.i_periodicOBs[2], "i_periodicOBs(3)");
            rd!(I c.lattice, "lattice");
            rd!(I c.i_EoS, "i_EoS");
            rd!(R c.h_SWL, "h_SWL");
            rd!(R c.B, "B");
            rd!(R c.gamma, "gamma");
            rd!(R coef, "coef");
            rd!(R c.eps, "eps");
            rd!(R c.rho0, "rho0");
            rd!(R c.viscos_val, "viscos_val");
            rd!(R c.visc_wall, "visc_wall");
            rd!(R c.vlx, "vlx");
            let mut vly = 0f32;
            rd!(R vly, "vly");
            rd!(R c.vlz, "vlz");
            let (mut dx0, mut dy0, mut dz0) = (0f32, 0f32, 0f32);
            rd!(R dx0, "dx0");
            rd!(R dy0, "dy0");
            rd!(R dz0, "dz0");
            rd!(R c.h, "h");
            rd!(I c.np, "np");
            rd!(I c.nb, "nb");
            rd!(I c.nbf, "nbf");
            rd!(I c.ivar_dt, "ivar_dt");
            rd!(R c.dt, "dt");
            rd!(R c.tmax, "tmax");
            rd!(R c.out, "out");
            rd!(R c.trec_ini, "trec_ini");
            rd!(R c.dtrec_det, "dtrec_det");
            rd!(R c.t_sta_det, "t_sta_det");
            rd!(R c.t_end_det, "t_end_det");
            rd!(I c.i_restartRun, "i_restartRun");
            rd!(R c.CFL_number, "CFL_number");
            rd!(R c.TE0, "TE0");
            rd!(I c.i_kernelcorrection, "i_kernelcorrection");
            rd!(I c.iRiemannSolver, "iRiemannSolver");
            rd!(I c.iTVD, "iTVD");
            rd!(R c.beta_lim, "beta_lim");
            rd!(I c.i_vort, "i_vort");
            rd!(I c.ndt_VerletPerform, "ndt_VerletPerform");
            rd!(I c.ndt_FilterPerform, "ndt_FilterPerform");
            rd!(I c.ndt_DBCPerform, "ndt_DBCPerform");
            self.getdata_rest(coef, dx0, dy0, dz0)?;
        }
        Ok(())
    }

    /// getdata after the INDAT records: checks what the original would divide by or
    /// index out of range, selects the routines, reads the rest of the case files
    /// and sets up the constants and the cell grid, section by section.
    fn getdata_rest(&mut self, coef: f32, dx0: f32, dy0: f32, dz0: f32) -> Result<()> {
        self.check_indat_and_select_routines()?;
        self.log_indat_parameters(dx0, dy0, dz0)?;
        self.derived_constants(coef)?;
        self.read_initial_image()?;
        self.sub_particle_scale_constants(dx0, dz0);
        self.kernel_constants()?;
        self.domain_and_cell_grid(dx0)
    }

    /// The particle counts and periods of INDAT that the original trusts, the routine
    /// selection (kernel, stepping, boundary, ...) and the particle arrays.
    fn check_indat_and_select_routines(&mut self) -> Result<()> {
        self.check_indat_values()?;
        if self.c.np < 1 || self.c.nb < 0 || self.c.nb > self.c.np || self.c.nbf > self.c.nb {
            return Err(Error::file(
                "INDAT",
                format!(
                    "inconsistent particle counts np = {}, nb = {}, nbf = {} (need 0 <= nbf <= nb <= np, np >= 1)",
                    self.c.np, self.c.nb, self.c.nbf
                ),
            ));
        }
        self.opt = Options::select(
            self.c.i_kernel,
            self.c.i_algorithm,
            self.c.iBC,
            0,
            self.c.i_DensityFilter,
            self.c.i_viscos,
            self.c.i_EoS,
            self.c.i_kernelcorrection,
            self.c.iRiemannSolver,
        )?;
        if self.switches.monaghan_ang_mom {
            if self.c.iBC != 1 {
                return Err(Error::file(
                    "INDAT",
                    format!(
                        "the angular-momentum correction of monaghanBC needs the repulsive-force \
                         boundary, but iBC = {}",
                        self.c.iBC
                    ),
                ));
            }
            self.opt.monaghan_ang_mom = true;
        }
        let np_line = self
            .indat_lines
            .iter()
            .find(|(w, _)| *w == "np")
            .map(|&(_, l)| l);
        super::limits::check(
            "INDAT",
            np_line,
            (self.c.np as u64).saturating_mul(super::limits::BYTES_PER_PARTICLE),
            &format!("np = {} particles", self.c.np),
        )?;
        self.c.alloc(self.c.np as usize);
        Ok(())
    }

    /// The one INDAT check the table of input values ([`crate::inputs`],
    /// applied as each record is read) cannot make: the Tait sound speed
    /// sqrt(gamma*B/rho0) must be a positive number even where B, gamma and
    /// rho0 each are (their product can overflow single precision).
    fn check_indat_values(&self) -> Result<()> {
        let c = &self.c;
        let find = |what: &str| {
            self.indat_reals
                .iter()
                .find(|(w, _, _)| *w == what)
                .map(|&(_, l, v)| (l, v))
                .unwrap_or((0, f32::NAN))
        };
        let bad = |what: &str, why: &str| {
            let (line, v) = find(what);
            Err(Error::at(
                "INDAT",
                line,
                format!(
                    "{} = {} {}",
                    what,
                    crate::fortran::listread::excerpt(&v.to_string()),
                    why
                ),
            ))
        };
        if c.i_EoS == 1 {
            let cs2 = c.gamma * c.B / c.rho0;
            if !(cs2.is_finite() && cs2 > 0.0) {
                return bad(
                    "B",
                    &format!(
                        "gives the sound speed sqrt(gamma*B/rho0) = sqrt({}): B and gamma must \
                         be positive (check the sound speed coefficient in the case file)",
                        cs2
                    ),
                );
            }
        }
        Ok(())
    }

    /// The periodicity and the main INDAT parameters echoed to sph.out and the screen.
    fn log_indat_parameters(&mut self, dx0: f32, dy0: f32, dz0: f32) -> Result<()> {
        let io = &mut self.io;
        let c = &mut self.c;
        io.log(&[Item::S(" ")])?;
        io.log(&[Item::S("Periodicity ")])?;
        io.log(&[Item::S("i_periodicOBs")])?;
        io.log(&[Item::S("X-Direction: "), Item::I(c.i_periodicOBs[0])])?;
        io.log(&[Item::S("Y-Direction: "), Item::I(c.i_periodicOBs[1])])?;
        io.log(&[Item::S("Z-Direction: "), Item::I(c.i_periodicOBs[2])])?;
        io.log(&[Item::S(" ")])?;
        io.say(&[]);
        io.say(&[Item::S("Periodicity ")]);
        io.say(&[Item::S("i_periodicOBs")]);
        io.say(&[Item::S("X-Direction: "), Item::I(c.i_periodicOBs[0])]);
        io.say(&[Item::S("Y-Direction: "), Item::I(c.i_periodicOBs[1])]);
        io.say(&[Item::S("Z-Direction: "), Item::I(c.i_periodicOBs[2])]);
        io.say(&[]);

        // (npar and nb_max limits of the original: arrays are sized to fit.)
        let l1 = [
            Item::S("np, nb, nbf, ivar_dt, dt "),
            Item::I(c.np),
            Item::I(c.nb),
            Item::I(c.nbf),
            Item::I(c.ivar_dt),
            Item::R4(c.dt),
        ];
        let l2 = [Item::S("h = "), Item::R4(c.h)];
        let l3 = [
            Item::S("(dx0,dy0,dz0)="),
            Item::R4(dx0),
            Item::R4(dy0),
            Item::R4(dz0),
        ];
        let l4 = [
            Item::R4(c.B),
            Item::R4(c.viscos_val),
            Item::R4(c.gamma),
            Item::R4(c.rho0),
        ];
        let l5 = [Item::S("Still Water Depth h_SWL = "), Item::R4(c.h_SWL)];
        let l6 = [Item::S("CFL_number = "), Item::R4(c.CFL_number)];
        let l7 = [Item::S("Using TVD, beta_lim =  "), Item::R4(c.beta_lim)];
        for l in [&l1[..], &l2, &l3, &l4, &l5, &l6] {
            io.log(l)?;
        }
        if c.iTVD == 1 {
            io.log(&l7)?;
        }
        for l in [&l1[..], &l2, &l3, &l4, &l5, &l6] {
            io.say(l);
        }
        if c.iTVD == 1 {
            io.say(&l7);
        }
        Ok(())
    }

    /// Constants derived from INDAT: sound speed, step counters, lattice mass
    /// factor, repulsive-force coefficients, filter period; TEp zeroed.
    fn derived_constants(&mut self, coef: f32) -> Result<()> {
        let io = &mut self.io;
        let c = &mut self.c;
        c.nbfp1 = c.nbf + 1;
        c.nbp1 = c.nb + 1;

        if c.i_EoS == 1 {
            c.cs0 = (c.gamma * c.B / c.rho0).sqrt();
            io.both(&[Item::S("cs0=sqrt(gamma*B/rho0)= "), Item::R4(c.cs0)])?;
            c.i_gamma = nint32(c.gamma);
            io.both(&[
                Item::S("Integer gamma, i_gamma = nint(gamma) = "),
                Item::I(c.i_gamma),
            ])?;
        }

        if c.i_algorithm == 2 {
            c.nstep_verlet = 0;
        }

        if c.iBC == 2 {
            c.nstep_DBC = 0;
            io.both(&[Item::S("ndt_DBCPerform "), Item::I(c.ndt_DBCPerform)])?;
        } else {
            c.nstep_DBC = -1;
        }

        if c.lattice == 1 {
            c.vnorm_mass = 1.0;
        } else if c.lattice == 2 {
            c.vnorm_mass = 0.5;
        }
        io.both(&[Item::S("lattice    "), Item::I(c.lattice)])?;
        io.both(&[Item::S("vnorm_mass "), Item::R4(c.vnorm_mass)])?;
        if c.iBC == 1 {
            let beta_coef2 = powc32(coef / 10.0, 2);
            let beta_coef = coef / 10.0;
            c.one_over_beta_coef2 = 1.0 / beta_coef2;
            c.one_over_beta_coef = 1.0 / beta_coef;
        } else {
            c.one_over_beta_coef2 = 0.0;
            c.one_over_beta_coef = 0.0;
        }

        if c.i_DensityFilter > 0 {
            io.both(&[
                Item::S("Initialising ndt_FilterPerform "),
                Item::I(c.ndt_FilterPerform),
            ])?;
        }

        for i in 1..=c.np as usize {
            c.TEp[i] = 0.0;
        }
        Ok(())
    }

    /// The initial image (IPART, or the last frame on a restart), NORMALS.init
    /// and the moving-object files.
    fn read_initial_image(&mut self) -> Result<()> {
        // Initial image: a new run reads IPART, a restart the last frame.
        let (name_ini, MovingObjectsFile) = self.restart_choice()?;
        let normals_ini = "NORMALS.init";
        let io = &mut self.io;
        let c = &self.c;
        let l1 = [Item::S("i_restartRun "), Item::I(c.i_restartRun)];
        let n40 = format!("{:<40}", name_ini);
        let m40 = format!("{:<40}", normals_ini);
        let l2 = [Item::S("Reading in "), Item::S(&n40), Item::S(&m40)];
        let l3 = [Item::S("Using dt "), Item::R4(c.dt)];
        io.log(&l1)?;
        io.log(&l2)?;
        io.log(&l3)?;
        io.say(&[Item::S(" ")]);
        io.say(&l1);
        io.say(&l2);
        io.say(&l3);

        self.read_particles(&name_ini)?;

        if self.c.iBC == 1 {
            self.read_normals(normals_ini)?;
        } else {
            self.c.nstart = 1;
        }
        self.c.nstart_minus1 = self.c.nstart - 1;

        self.read_moving_objects(&MovingObjectsFile)?;
        let io = &mut self.io;
        let c = &self.c;
        io.both(&[
            Item::S(" All "),
            Item::I(c.np),
            Item::S(" initial points read successfully"),
        ])?;
        Ok(())
    }

    /// Sub-particle-scale (SPS) constants from the particle spacing.
    fn sub_particle_scale_constants(&mut self, dx0: f32, dz0: f32) {
        let c = &mut self.c;
        // Sub-particle-scale constants.
        c.dp = (dx0 * dx0 + dz0 * dz0).sqrt() / 2.0;
        c.Smag = powc32(0.12 * c.dp, 2);
        c.twoThirds = 2.0 / 3.0;
        c.blin_const = c.twoThirds * 0.0066 * c.dp * c.dp;
    }

    /// pi, the multiples of h and the constants of the chosen kernel.
    fn kernel_constants(&mut self) -> Result<()> {
        let io = &mut self.io;
        let c = &mut self.c;
        // pi = 4.d0*datan(1.d0), stored in a REAL(4).
        c.pi = (4.0f64 * 1.0f64.atan()) as f32;
        c.twopi = 2.0 * c.pi;

        io.log(&[Item::S(" ")])?;
        io.log(&[Item::S(" -- Kernel Information --")])?;
        io.log(&[Item::S("Kernel Choice = "), Item::I(c.i_kernel)])?;
        io.log(&[Item::S(" ")])?;

        c.two_h = 2.0 * c.h;
        c.four_h = 4.0 * c.h;
        c.six_h = 6.0 * c.h;
        c.h_over_100 = 0.01 * c.h;
        c.h_over_1000 = 0.001 * c.h;

        c.h2 = c.h * c.h;
        c.fourh2 = 4.0 * c.h2;

        let pi = c.pi;
        match c.i_kernel {
            1 => {
                let gauss = 1.0f32;
                let gauss2 = gauss * gauss;
                c.a1 = 1.0 / pi;
                c.a2 = c.a1 / (c.h * c.h);
                c.aa = c.a1 / (c.h * c.h * c.h);
                c.adh = c.a2;
                c.f1 = -2.0 * c.aa / gauss2;
                io.log(&[Item::S("Gaussian kernel")])?;
                io.log(&[Item::R4(c.a2), Item::R4(c.f1)])?;
                let deltap2 = 0.5f32;
                let Wdeltap = c.a2 * (-deltap2 / gauss2).exp();
                c.od_Wdeltap = 1.0 / Wdeltap;
                io.log(&[Item::R4(c.od_Wdeltap)])?;
            }
            2 => {
                c.a1 = 10.0 / (pi * 7.0);
                c.a2 = c.a1 / c.h2;
                c.aa = c.a1 / (c.h2 * c.h);
                c.b1 = 21.0 * c.a2 / 20.0;
                c.e1 = 21.0 * c.aa / 20.0;
                c.adh = c.b1;
                io.log(&[Item::S("Quadratic Kernel"), Item::R4(c.aa)])?;
                io.log(&[Item::S("b1,e1 "), Item::R4(c.b1), Item::R4(c.e1)])?;
            }
            3 => {
                c.a1 = 10.0 / (pi * 7.0);
                c.a2 = c.a1 / c.h2;
                c.aa = c.a1 / (c.h2 * c.h);
                c.adh = c.a2;
                c.a24 = 0.25 * c.a2;
                c.c1 = -3.0 * c.aa;
                c.d1 = 9.0 * c.aa / 4.0;
                c.c2 = -3.0 * c.aa / 4.0;
                io.log(&[Item::S("cubic spline"), Item::R4(c.aa), Item::R4(c.a24)])?;
                io.log(&[Item::R4(c.c1), Item::R4(c.a2), Item::R4(c.d1)])?;
                let deltap = 1.0f32 / 1.5;
                let Wdeltap =
                    c.a2 * (1.0 - 1.5 * deltap * deltap + 0.75 * deltap * deltap * deltap);
                c.od_Wdeltap = 1.0 / Wdeltap;
                io.log(&[Item::R4(c.od_Wdeltap)])?;
            }
            5 => {
                c.Awen = 0.557 / c.h2;
                c.Bwen = -2.7852 / (c.h2 * c.h);
                c.adh = c.Awen;
                io.log(&[Item::S("Wendland kernel")])?;
                io.log(&[Item::R4(c.Awen), Item::R4(c.Bwen)])?;
                let deltap = 0.5f32;
                // (1-deltap*0.5)**4.0 is a real exponent: powf.
                let Wdeltap = c.Awen
                    * crate::fortran::intrinsics::powr32(1.0 - deltap * 0.5, 4.0)
                    * (2.0 * deltap + 1.0);
                c.od_Wdeltap = 1.0 / Wdeltap;
                io.log(&[Item::R4(c.od_Wdeltap)])?;
            }
            _ => unreachable!("kernel validated by Options::select"),
        }

        c.eta = 0.1 * c.h;
        c.eta2 = c.eta * c.eta;
        Ok(())
    }

    /// Domain limits from the particles and the cell grid over them.
    fn domain_and_cell_grid(&mut self, dx0: f32) -> Result<()> {
        self.container_limits(dx0)?;
        self.fluid_limits()?;
        self.cell_counts()?;
        self.cell_grid()
    }

    /// domain_and_cell_grid, the container: the limits of the boundary particles (and the periodic container's).
    fn container_limits(&mut self, dx0: f32) -> Result<()> {
        let io = &mut self.io;
        let c = &mut self.c;
        // Domain limits from the boundary particles.
        c.xmin = c.xp[1].r4();
        c.xmax = c.xp[1].r4();
        c.zmin = c.zp[1].r4();
        c.zmax = c.zp[1].r4();
        for i in 2..=c.nb as usize {
            if c.xp[i] > X::w(c.xmax) {
                c.xmax = c.xp[i].r4();
            }
            if c.xp[i] < X::w(c.xmin) {
                c.xmin = c.xp[i].r4();
            }
            if c.zp[i] > X::w(c.zmax) {
                c.zmax = c.zp[i].r4();
            }
            if c.zp[i] < X::w(c.zmin) {
                c.zmin = c.zp[i].r4();
            }
        }

        c.xmax_container = c.xmax;
        c.xmin_container = c.xmin;
        c.zmin_container = c.zmin;

        if c.i_periodicOBs[0] == 1 {
            c.xmax_container = c.xmax + c.vnorm_mass * dx0;
        }
        c.xmax_container_double = c.xmax_container as f64;
        c.xmin_container_double = c.xmin_container as f64;

        let l1 = [
            Item::S("xmin_container, xmax_container = "),
            Item::R4(c.xmin_container),
            Item::R4(c.xmax_container),
        ];
        let l2 = [Item::S("zmin_container = "), Item::R4(c.zmin)];
        io.log(&[Item::S(" ")])?;
        io.log(&l1)?;
        io.log(&l2)?;
        io.log(&[Item::S(" ")])?;
        io.say(&[Item::S(" ")]);
        io.say(&l1);
        io.say(&l2);
        io.say(&[Item::S(" ")]);
        Ok(())
    }

    /// domain_and_cell_grid, the domain: widened to the fluid particles, by 0.1 h, and for a piston-flap paddle's stroke; 1/h and 1/2h.
    fn fluid_limits(&mut self) -> Result<()> {
        let io = &mut self.io;
        let c = &mut self.c;
        for i in c.nbp1 as usize..=c.np as usize {
            if c.xp[i] > X::w(c.xmax) {
                c.xmax = c.xp[i].r4();
            }
            if c.xp[i] < X::w(c.xmin) {
                c.xmin = c.xp[i].r4();
            }
            if c.zp[i] > X::w(c.zmax) {
                c.zmax = c.zp[i].r4();
            }
            if c.zp[i] < X::w(c.zmin) {
                c.zmin = c.zp[i].r4();
            }
        }

        if c.i_periodicOBs[0] != 1 {
            c.xmax += 0.1 * c.h;
        }
        c.xmin -= 0.1 * c.h;
        c.zmax += 0.1 * c.h;
        c.zmin -= 0.1 * c.h;

        if c.iopt_wavemaker == 1 && c.i_paddleType == 2 {
            io.say(&[Item::S("Correcting xmin for paddle ")]);
            io.say(&[Item::S("Current xmin   = "), Item::R4(c.xmin)]);
            io.say(&[Item::S("X_PaddleCentre = "), Item::R4(c.X_PaddleCentre)]);
            io.say(&[Item::S("stroke         = "), Item::R4(c.stroke)]);
            io.say(&[]);
            let xmin_check = c.X_PaddleCentre - 1.5 * c.stroke;
            if xmin_check < c.xmin {
                c.xmin = xmin_check;
            }
        }

        c.zmax_ini = c.zmax;
        c.xtrash = 2.0 * c.xmax;
        c.ztrash = 0.0;

        c.one_over_h = 1.0 / c.h;
        c.one_over_2h = 1.0 / (2.0 * c.h);
        Ok(())
    }

    /// domain_and_cell_grid, the cell counts (corrected for X-periodicity), after refusing a particle too far away to count cells for.
    fn cell_counts(&mut self) -> Result<()> {
        let io = &mut self.io;
        let c = &mut self.c;
        // A particle far away (x = 1e30) makes the cell counts overflow an
        // integer before any estimate can be made: refuse it here, naming it.
        let span_x = (c.xmax as f64 - c.xmin as f64) * c.one_over_2h as f64;
        let span_z = (c.zmax as f64 - c.zmin as f64) * c.one_over_2h as f64;
        let fits = |s: f64| s.is_finite() && s < 1e9;
        if !(fits(span_x) && fits(span_z)) {
            let (axis, far) = if fits(span_z) {
                ("x", &c.xp)
            } else {
                ("z", &c.zp)
            };
            let i = (1..=c.np as usize)
                .max_by(|&a, &b| far[a].dble().abs().total_cmp(&far[b].dble().abs()))
                .unwrap_or(1);
            return Err(Error::at(
                "IPART",
                i,
                format!(
                    "{} = {:e} (particle {}) makes the cell grid more than 1e9 cells of 2h = {:e} \
                     wide: more than the solver can index or hold in memory",
                    axis,
                    far[i].r4(),
                    i,
                    2.0 * c.h
                ),
            ));
        }
        c.ncx = int32((c.xmax - c.xmin) * c.one_over_2h) + 1;
        c.ncz = int32((c.zmax - c.zmin) * c.one_over_2h) + 1;

        c.zcontrol = c.zmin + ((c.ncz * 2) as f32) * c.h;
        io.log(&[
            Item::S("zcontrol "),
            Item::R4(c.zcontrol),
            Item::R4(c.zmax_ini),
        ])?;

        if c.i_periodicOBs[0] == 1 {
            let ncx_min = int32((c.xmax_container - c.xmin) * c.one_over_2h);
            if c.ncx > ncx_min {
                c.ncx = ncx_min;
            }
            io.log(&[Item::S("Corrected ncx for X-Periodicity")])?;
            io.say(&[Item::S("Corrected ncx for X-Periodicity")]);
            io.say(&[Item::S("ncx, ncx_min"), Item::I(c.ncx), Item::I(ncx_min)]);
            io.say(&[
                Item::S("xmin, xmax_container"),
                Item::R4(c.xmin),
                Item::R4(c.xmax_container),
            ]);
            io.say(&[
                Item::S("xmin_container_double, xmax_container_double "),
                Item::R8(c.xmin_container_double),
                Item::R8(c.xmax_container_double),
            ]);
        }
        Ok(())
    }

    /// domain_and_cell_grid, the grid: its size against the memory limit, then its constants and cells.
    fn cell_grid(&mut self) -> Result<()> {
        let io = &mut self.io;
        let c = &mut self.c;
        // Before the grid is made (and before ncx*ncz, which can overflow):
        // one far-away particle makes it arbitrarily large.
        let cells = (c.ncx.max(0) as u64) * (c.ncz.max(0) as u64);
        let cells_bytes = cells.saturating_mul(super::limits::BYTES_PER_CELL);
        let too_many = cells > i32::MAX as u64;
        if too_many || super::limits::check("", None, cells_bytes, "").is_err() {
            let ext = |f: &dyn Fn(usize) -> f64, max: bool| {
                (1..=c.np as usize)
                    .max_by(|&a, &b| {
                        let o = f(a).total_cmp(&f(b));
                        if max {
                            o
                        } else {
                            o.reverse()
                        }
                    })
                    .unwrap_or(1)
            };
            let ix = ext(&|i| c.xp[i].dble(), true);
            let jx = ext(&|i| c.xp[i].dble(), false);
            let iz = ext(&|i| c.zp[i].dble(), true);
            let jz = ext(&|i| c.zp[i].dble(), false);
            // The axis with more cells, and its extreme farther from 0.
            let (ext_i, axis, v) = if c.ncx >= c.ncz {
                let i = if c.xp[ix].dble().abs() >= c.xp[jx].dble().abs() {
                    ix
                } else {
                    jx
                };
                (i, "x", c.xp[i].dble())
            } else {
                let i = if c.zp[iz].dble().abs() >= c.zp[jz].dble().abs() {
                    iz
                } else {
                    jz
                };
                (i, "z", c.zp[i].dble())
            };
            let what = format!(
                "{} = {:e} (particle {}) makes the cell grid {} x {} cells of 2h = {:e}, which",
                axis,
                v,
                ext_i,
                c.ncx,
                c.ncz,
                2.0 * c.h
            );
            if too_many {
                return Err(Error::at(
                    "IPART",
                    ext_i,
                    format!(
                        "{} would need about {} and is more cells than the solver can index",
                        what,
                        super::limits::human(cells_bytes)
                    ),
                ));
            }
            return super::limits::check("IPART", Some(ext_i), cells_bytes, &what);
        }
        c.nct = c.ncx * c.ncz;
        if c.ncx < 1 || c.ncz < 1 {
            return Err(Error::file(
                "IPART",
                format!(
                    "the particles span no cell (ncx = {}, ncz = {}): check the positions and h",
                    c.ncx, c.ncz
                ),
            ));
        }
        c.ncz_ini = c.ncz;
        c.nct_ini = c.nct;

        io.log(&[Item::S("xmin, xmax = "), Item::R4(c.xmin), Item::R4(c.xmax)])?;
        io.log(&[Item::S("zmin, zmax = "), Item::R4(c.zmin), Item::R4(c.zmax)])?;
        io.log(&[Item::S("ncx/z    = "), Item::I(c.ncx), Item::I(c.ncz)])?;
        io.log(&[Item::S("nct= "), Item::I(c.nct)])?;

        c.ncall11 = 1 - c.ncx;
        c.ncall12 = c.ncx - 1 + c.ncx;
        c.ncall13 = c.ncx + 1 - c.ncx;

        let nct = c.nct as usize;
        c.ensure_cells(nct);
        Ok(())
    }

    /// The restart logic of getdata: which particle file and which
    /// floating-body file to read.
    fn restart_choice(&mut self) -> Result<(String, String)> {
        let fresh = |c: &mut super::Common<X>| {
            c.itime = 0;
            c.ngrab = 0;
            c.grab_P = 0.0;
            c.grab_E = 0.0;
            ("IPART".to_string(), "Floating_Bodies.txt".to_string())
        };
        let r = if self.c.i_restartRun >= 1 {
            self.read_restart_record()?;
            if self.c.itime > 0 {
                let supp = crate::fortran::edit::im(self.c.ngrab, 4, 4);
                let name = format!("PART_{}", supp);
                self.io.say(&[Item::S(&format!("{:<40}", name))]);
                (name, "Floating_Bodies.RESTART".to_string())
            } else {
                let r = fresh(&mut self.c);
                self.io.say(&[Item::S(&format!("{:<40}", r.0))]);
                r
            }
        } else {
            let r = fresh(&mut self.c);
            self.io.say(&[Item::S(&format!("{:<40}", r.0))]);
            r
        };
        Ok(r)
    }

    /// restart_choice, the record: RESTART's first line read as the
    /// original's (i8,e16.8,i8,e16.8) into itime, time, ngrab and dt, each
    /// checked against the table of input values.
    fn read_restart_record(&mut self) -> Result<()> {
        let line = self.restart_line()?;
        let (vals, ok) = restart_fields(&line);
        // Exact: each value came from an i32 or an f32.
        self.c.itime = vals[0] as i32;
        self.c.time = vals[1] as f32;
        self.c.ngrab = vals[2] as i32;
        self.c.dt = vals[3] as f32;
        // The original's READ takes the err= branch on a field that is
        // no number and starts afresh from IPART without a word; a
        // restart the user asked for then silently is not one.
        if !ok {
            return Err(Error::at(
                "RESTART",
                1,
                format!(
                    "'{}' is not a restart record (itime, time, ngrab, dt in format \
                     i8,e16.8,i8,e16.8), and i_restartRun = {} reads it",
                    crate::fortran::listread::excerpt(line.trim()),
                    self.c.i_restartRun
                ),
            ));
        }
        // A time or dt that is no finite number (NaN, Infinity, or a
        // number out of range) would run on into DT and ENERGY as NaN,
        // or end the run at once without a word.
        let c = &self.c;
        for (what, v, cols) in [
            ("itime", c.itime as f64, "1-8"),
            ("time", c.time as f64, "9-24"),
            ("ngrab", c.ngrab as f64, "25-32"),
            ("dt", c.dt as f64, "33-48"),
        ] {
            crate::inputs::check_one(File::Restart, what, v).map_err(|m| {
                Error::at(
                    "RESTART",
                    1,
                    format!(
                        "{} (columns {} of the restart record '{}'), and i_restartRun = {} \
                         reads it",
                        m,
                        cols,
                        crate::fortran::listread::excerpt(line.trim()),
                        c.i_restartRun
                    ),
                )
            })?;
        }
        Ok(())
    }

    /// RESTART's first line (the restart record), or why there is none.
    fn restart_line(&self) -> Result<String> {
        let p = self.io.dir.join("RESTART");
        let text = std::fs::read(&p).map_err(|e| {
            Error::file(
                "RESTART",
                format!(
                    "i_restartRun = {} but RESTART cannot be read: {}",
                    self.c.i_restartRun, e
                ),
            )
        })?;
        let text = String::from_utf8_lossy(&text);
        match text.split('\n').next() {
            Some(l) if !text.is_empty() => Ok(l.trim_end_matches('\r').to_string()),
            _ => Err(Error::at(
                "RESTART",
                1,
                "the file is empty (the original stops at end of file here)",
            )),
        }
    }

    /// The particle loop of getdata: `(7e16.8)` records, the equation of
    /// state, and the per-algorithm initial copies.
    fn read_particles(&mut self, name: &str) -> Result<()> {
        let p = self.io.dir.join(name);
        let bytes = std::fs::read(&p)
            .map_err(|e| Error::file(name, format!("cannot open particle file: {}", e)))?;
        let text = String::from_utf8_lossy(&bytes);
        let mut lines: Vec<&str> = text.split('\n').collect();
        if text.ends_with('\n') {
            lines.pop();
        }
        let np = self.c.np as usize;
        if lines.len() < np {
            return Err(Error::at(
                name,
                lines.len() + 1,
                format!(
                    "end of file after {} particle records, but INDAT says np = {}",
                    lines.len(),
                    np
                ),
            ));
        }
        // IPART is written by the generator with exactly np records: more
        // (non-blank) records mean INDAT and IPART come from different
        // cases, and the original would silently drop particles.
        if name == "IPART" {
            let extra = lines[np..].iter().filter(|l| !l.trim().is_empty()).count();
            if extra > 0 {
                return Err(Error::at(
                    name,
                    np + 1,
                    format!(
                        "{} particle records, but INDAT says np = {}: INDAT and IPART do not \
                         belong to the same case (generate them again together)",
                        np + extra,
                        np
                    ),
                ));
            }
        }
        // The table's rules for the seven columns, looked up once.
        let columns: Vec<Vec<&crate::inputs::Input>> = ["x", "z", "u", "w", "rho", "p", "mass"]
            .iter()
            .map(|k| crate::inputs::entries(File::Ipart, k, 0).collect())
            .collect();
        for i in 1..=np {
            let (pos, rest) = particle_record::<X>(name, i, np, lines[i - 1], &columns)?;
            self.set_particle(i, &pos, &rest);
        }
        Ok(())
    }

    /// Particle i's state from its IPART record, and what each time-stepping
    /// scheme starts from.
    fn set_particle(&mut self, i: usize, pos: &[X], rest: &[f32]) {
        let c = &mut self.c;
        c.xp[i] = pos[0];
        c.zp[i] = pos[1];
        c.up[i] = rest[0];
        c.wp[i] = rest[1];
        c.rhop[i] = rest[2];
        c.p[i] = rest[3];
        c.pm[i] = rest[4];
        let (pp, cs) = self.equation_of_state(self.c.rhop[i], self.c.TEp[i]);
        let c = &mut self.c;
        c.p[i] = pp;
        c.cs[i] = cs;

        if c.i_algorithm == 2 {
            c.xo[i] = c.xp[i];
            c.zo[i] = c.zp[i];
            c.rhoo[i] = c.rhop[i];
            c.uo[i] = c.up[i];
            c.wo[i] = c.wp[i];
            c.pr[i] = c.p[i] / (c.rhop[i] * c.rhop[i]);
            c.TEo[i] = c.TEp[i];
        } else if c.i_algorithm == 4 {
            c.udot[i] = 0.0;
            c.wdot[i] = 0.0;
            c.udoto[i] = 0.0;
            c.wdoto[i] = 0.0;
            c.udotm1[i] = 0.0;
            c.wdotm1[i] = 0.0;
            c.rdot[i] = 0.0;
            c.rdoto[i] = 0.0;
            c.rdotm1[i] = 0.0;
        }

        c.iflag[i] = 1;
        c.pVol[i] = c.pm[i] / c.rhop[i];

        if c.iRiemannSolver == 1 {
            c.Volrho[i] = c.pm[i];
            c.Volrhou[i] = c.pVol[i] * c.rhop[i] * c.up[i];
            c.Volrhow[i] = c.pVol[i] * c.rhop[i] * c.wp[i];
            c.TotalE[i] = c.rhop[i] * (c.TEp[i] + 0.5 * (c.up[i] * c.up[i] + c.wp[i] * c.wp[i]));
            c.VolTotalE[i] = c.pVol[i] * c.TotalE[i];
        }
    }

    /// NORMALS.init of the repulsive-force boundary (iBC = 1).
    fn read_normals(&mut self, name: &str) -> Result<()> {
        let mut r = self.open_input(name)?;
        for i in 1..=self.c.nb as usize {
            let c = &mut self.c;
            let [a, b, cc, d] = &mut c.iBP_Pointer_Info[i];
            let [e, f] = &mut c.BP_xz_Data[i];
            r.read(
                &mut [
                    Slot::R4(&mut c.xnb[i]),
                    Slot::R4(&mut c.znb[i]),
                    Slot::I(a),
                    Slot::I(b),
                    Slot::I(cc),
                    Slot::I(d),
                    Slot::R4(e),
                    Slot::R4(f),
                ],
                "boundary normal record",
            )?;
            for k in [2usize, 3] {
                let n = c.iBP_Pointer_Info[i][k];
                if n < 1 || n > c.np {
                    return Err(Error::at(
                        name,
                        r.line(),
                        format!(
                            "neighbour index {} of boundary particle {} is not a particle number",
                            n, i
                        ),
                    ));
                }
            }
        }
        let c = &mut self.c;
        c.nstart = c.nbp1;
        self.updateNormals_2D(1, self.c.nb);
        let c = &mut self.c;
        c.two_alpha_h = 2.0 * 1.3;
        c.rNum_h = 3.0 * c.h;
        c.one_over_rNum_h = 1.0 / c.rNum_h;
        c.one_over_r_ij_dot_n = 1.3 / c.h;
        Ok(())
    }

    /// gate, wavemaker, Tsunami_Landslide.txt and the floating-body file,
    /// in the original's order, each value checked against the table of
    /// input values as it is read.
    fn read_moving_objects(&mut self, MovingObjectsFile: &str) -> Result<()> {
        self.read_gate_file()?;
        self.read_wavemaker_file()?;
        self.read_wedge_files()?;
        self.read_floating_bodies_file(MovingObjectsFile)
    }

    /// read_moving_objects, the gate file: whether a gate moves, its particles, velocity and start.
    fn read_gate_file(&mut self) -> Result<()> {
        let mut r = crate::inputs::Reader::new(self.open_input("gate")?, File::Gate);
        let c = &mut self.c;
        r.read(&mut [Slot::I(&mut c.iopt_gate)], "iopt_gate")?;
        if c.iopt_gate == 1 {
            r.read(&mut [Slot::I(&mut c.ngate_ini)], "ngate_ini")?;
            r.read(&mut [Slot::I(&mut c.ngate_end)], "ngate_end")?;
            r.read(
                &mut [Slot::R4(&mut c.VXgate), Slot::R4(&mut c.VZgate)],
                "VXgate,VZgate",
            )?;
            r.read(&mut [Slot::R4(&mut c.tgate)], "tgate")?;
            check_range(
                "gate",
                r.line(),
                "ngate_ini..ngate_end",
                c.ngate_ini,
                c.ngate_end,
                c.np,
            )?;
        } else {
            c.ngate_ini = 1;
            c.ngate_end = 0;
        }
        Ok(())
    }

    /// read_moving_objects, the wavemaker file: the paddle's type, particles and motion (and the prescribed motion's table).
    fn read_wavemaker_file(&mut self) -> Result<()> {
        let mut r = crate::inputs::Reader::new(self.open_input("wavemaker")?, File::Wavemaker);
        let c = &mut self.c;
        r.read(&mut [Slot::I(&mut c.iopt_wavemaker)], "iopt_wavemaker")?;
        if c.iopt_wavemaker == 1 {
            let mut X_PaddleStart = 0f32;
            r.read(&mut [Slot::I(&mut c.i_paddleType)], "i_paddleType")?;
            r.read(&mut [Slot::I(&mut c.nwavemaker_ini)], "nwavemaker_ini")?;
            r.read(&mut [Slot::I(&mut c.nwavemaker_end)], "nwavemaker_end")?;
            r.read(&mut [Slot::R4(&mut c.X_PaddleCentre)], "X_PaddleCentre")?;
            r.read(&mut [Slot::R4(&mut X_PaddleStart)], "X_PaddleStart")?;
            r.read(&mut [Slot::R4(&mut c.paddle_SWL)], "paddle_SWL")?;
            r.read(&mut [Slot::R4(&mut c.flap_length)], "flap_length")?;
            r.read(&mut [Slot::R4(&mut c.stroke)], "stroke")?;
            r.read(&mut [Slot::R4(&mut c.twavemaker)], "twavemaker")?;
            let mut paddle_fileName = String::new();
            r.read(&mut [Slot::S(&mut paddle_fileName)], "paddle_fileName")?;
            let paddle_line = r.line();
            // character(LEN=40): longer names are cut, as in the original.
            let paddle_fileName: String = paddle_fileName.chars().take(40).collect();
            r.read(&mut [Slot::I(&mut c.Nfreq)], "Nfreq")?;
            check_range(
                "wavemaker",
                r.line(),
                "nwavemaker_ini..nwavemaker_end",
                c.nwavemaker_ini,
                c.nwavemaker_end,
                c.np,
            )?;
            let nf = c.Nfreq.max(0) as usize;
            // Index 0 is unused (the Fortran arrays start at 1); the tables
            // grow as the records are read, so a wrong, huge Nfreq ends as a
            // short-file error, not as an attempt to reserve the memory.
            for v in [
                &mut c.A_wavemaker,
                &mut c.Period,
                &mut c.phase,
                &mut c.twinitial,
            ] {
                v.clear();
                v.push(0.0);
            }
            for _ in 1..=nf {
                let (mut a, mut per, mut ph, mut tw) = (0f32, 0f32, 0f32, 0f32);
                r.read(&mut [Slot::R4(&mut a)], "A_wavemaker")?;
                r.read(&mut [Slot::R4(&mut per)], "Period")?;
                r.read(&mut [Slot::R4(&mut ph)], "phase")?;
                r.read(&mut [Slot::R4(&mut tw)], "twinitial")?;
                c.A_wavemaker.push(a);
                c.Period.push(per);
                c.phase.push(ph);
                c.twinitial.push(tw);
            }
            for v in [
                &mut c.A_wavemaker,
                &mut c.Period,
                &mut c.phase,
                &mut c.twinitial,
            ] {
                v.push(0.0);
            }
            for i in 1..=c.nb as usize {
                c.xp_ini[i] = c.xp[i].r4();
            }
            c.A_wavemaker[nf + 1] = c.A_wavemaker[nf];
            c.Period[nf + 1] = c.Period[nf];
            c.phase[nf + 1] = 0.0;
            c.twinitial[nf + 1] = 100.0 * c.tmax;
            c.ind_wm = 0;
            c.ind1_wm = 1;

            if c.i_paddleType == 3 {
                self.read_paddle_file(&paddle_fileName, paddle_line)?;
            }
        } else {
            c.nwavemaker_ini = 1;
            c.nwavemaker_end = 0;
        }
        Ok(())
    }

    /// read_moving_objects, Tsunami_Landslide.txt: whether the Raichlen wedge slides, its slope, and its measured motion.
    fn read_wedge_files(&mut self) -> Result<()> {
        let mut r =
            crate::inputs::Reader::new(self.open_input("Tsunami_Landslide.txt")?, File::Wedge);
        let c = &mut self.c;
        r.read(
            &mut [Slot::I(&mut c.iopt_RaichlenWedge)],
            "iopt_RaichlenWedge",
        )?;
        if c.iopt_RaichlenWedge == 1 {
            r.read(&mut [Slot::R4(&mut c.bslope)], "bslope")?;
            let io = &mut self.io;
            io.log(&[Item::S(" ")])?;
            io.log(&[Item::S("-- Opening Raichlen Wedge Input Files --")])?;
            io.log(&[Item::S(" ")])?;
            io.say(&[Item::S(" ")]);
            io.say(&[Item::S("-- Opening Raichlen Wedge Input Files --")]);
            io.say(&[Item::S(" ")]);
            self.read_wedge_file()?;
            let c = &mut self.c;
            for i in c.nbf as usize + 1..=c.nb as usize {
                c.xp_Wedge_initial[i - c.nbf as usize] = c.xp[i].r4();
                c.zp_Wedge_initial[i - c.nbf as usize] = c.zp[i].r4();
            }
            let io = &mut self.io;
            io.log(&[Item::S("Wedge info loaded")])?;
            io.log(&[Item::S(" ")])?;
            io.say(&[Item::S("Wedge info loaded")]);
            io.say(&[Item::S(" ")]);
        }
        Ok(())
    }

    /// read_moving_objects, the floating-body file: each body's mass, inertia, size, motion and particles; then the moving-objects summary.
    #[allow(non_snake_case)]
    fn read_floating_bodies_file(&mut self, MovingObjectsFile: &str) -> Result<()> {
        let mut r =
            crate::inputs::Reader::new(self.open_input(MovingObjectsFile)?, File::FloatingBodies);
        let c = &mut self.c;
        r.read(
            &mut [Slot::I(&mut c.iopt_FloatingBodies)],
            "iopt_FloatingBodies",
        )?;
        for v in c.i_FB_Pointer_Info.iter_mut() {
            *v = 0;
        }
        if c.iopt_FloatingBodies == 1 {
            r.read(&mut [Slot::I(&mut c.nbfm)], "nbfm")?;
            self.io.say(&[]);
            self.io
                .say(&[Item::S("-- Opening Floating Body Input Files --")]);
            let mut i_ini = self.c.nbfm + 1;
            let mut num_FB_counter = 0;
            loop {
                let mut i_num_FB = 0i32;
                if !read_or_end(&mut r.r, &mut [Slot::I(&mut i_num_FB)], "i_num_FB")? {
                    // END=76: no more bodies.
                    self.io.say(&[]);
                    break;
                }
                let line = r.line();
                if i_num_FB > super::common::NUM_FB_MAX || i_num_FB < 1 {
                    self.io
                        .say(&[Item::S("Number of floating Bodies exceeds max value")]);
                    return Err(Error::at(
                        MovingObjectsFile,
                        line,
                        format!(
                            "floating body number {} is outside 1..{} (num_FB_max of the original)",
                            i_num_FB,
                            super::common::NUM_FB_MAX
                        ),
                    ));
                }
                let k = i_num_FB as usize;
                self.read_floating_body(&mut r, k, MovingObjectsFile)?;
                self.say_floating_body(i_num_FB, k);
                let c = &mut self.c;
                for i in i_ini.max(1) as usize..=c.nb_FB[k].max(0) as usize {
                    c.i_FB_Pointer_Info[i] = i_num_FB;
                    c.xp_minus_R0[i] = c.xp[i] - c.Box_XC[k];
                    c.zp_minus_R0[i] = c.zp[i] - c.Box_ZC[k];
                }
                c.BodyForce_x = 0.0;
                c.BodyForce_z = 0.0;
                for v in c.X_nonFriction.iter_mut() {
                    *v = 0.0;
                }
                for v in c.Z_nonFriction.iter_mut() {
                    *v = 0.0;
                }
                i_ini = c.nb_FB[k] + 1;
                num_FB_counter += 1;
                c.u_parallel_max = c.cs0 * 1.0e-4;
                c.one_over_u_parallel_max = 1.0 / c.u_parallel_max;
                self.io.say(&[]);
            }
            let c = &mut self.c;
            c.num_FB = num_FB_counter;
            let io = &mut self.io;
            io.say(&[
                Item::S("Number of Floating Bodies, num_FB "),
                Item::I(c.num_FB),
            ]);
            io.say(&[Item::S("nbfm, nstart "), Item::I(c.nbfm), Item::I(c.nstart)]);
            io.say(&[Item::S("--- Floating Body info loaded ---")]);
            io.say(&[]);
        }
        self.opt.floating_bodies = self.c.iopt_FloatingBodies == 1;

        self.moving_objects_summary()
    }

    /// read_floating_bodies_file, one body's record k: its mass, inertia,
    /// size, density, specific weight, friction, centre, motion and last
    /// particle.
    #[allow(non_snake_case)]
    fn read_floating_body(
        &mut self,
        r: &mut crate::inputs::Reader,
        k: usize,
        MovingObjectsFile: &str,
    ) -> Result<()> {
        let c = &mut self.c;
        r.read(&mut [Slot::R4(&mut c.bigMass[k])], "bigMass")?;
        r.read(&mut [Slot::R4(&mut c.bigInertiaYY[k])], "bigInertiaYY")?;
        r.read(
            &mut [
                Slot::R4(&mut c.XcylinderDimension[k]),
                Slot::R4(&mut c.ZcylinderDimension[k]),
            ],
            "XcylinderDimension,ZcylinderDimension",
        )?;
        r.read(
            &mut [Slot::R4(&mut c.cylinderDensity[k])],
            "cylinderDensity",
        )?;
        r.read(
            &mut [Slot::R4(&mut c.FB_SpecificWeight[k])],
            "FB_SpecificWeight",
        )?;
        r.read(&mut [Slot::R4(&mut c.friction_coeff[k])], "friction_coeff")?;
        read_pair_x(
            &mut r.r,
            &mut c.Box_XC[k],
            &mut c.Box_ZC[k],
            "Box_XC,Box_ZC",
        )?;
        r.read(
            &mut [
                Slot::R4(&mut c.bigU[k]),
                Slot::R4(&mut c.bigW[k]),
                Slot::R4(&mut c.bigOmegaY[k]),
            ],
            "bigU,bigW,bigOmegaY",
        )?;
        r.read(&mut [Slot::I(&mut c.nb_FB[k])], "nb_FB")?;
        if c.nb_FB[k] > c.np {
            return Err(Error::at(
                MovingObjectsFile,
                r.line(),
                format!("nb_FB = {} is beyond np = {}", c.nb_FB[k], c.np),
            ));
        }
        Ok(())
    }

    /// read_floating_bodies_file, body `i_num_FB` (record k) on the screen.
    #[allow(non_snake_case)]
    fn say_floating_body(&mut self, i_num_FB: i32, k: usize) {
        let c = &self.c;
        let io = &mut self.io;
        io.say(&[Item::S("i_num_FB     "), Item::I(i_num_FB)]);
        for (label, v) in [
            ("bigMass      ", c.bigMass[k]),
            ("bigInertiaYY ", c.bigInertiaYY[k]),
            ("XcylinderDimension ", c.XcylinderDimension[k]),
            ("ZcylinderDimension ", c.ZcylinderDimension[k]),
            ("cylinderDensity    ", c.cylinderDensity[k]),
            ("SpecificWeight     ", c.FB_SpecificWeight[k]),
            ("friction_coeff     ", c.friction_coeff[k]),
        ] {
            io.say(&[Item::S(label), Item::R4(v)]);
        }
        io.say(&[Item::S("Initial Conditions:")]);
        io.say(&[
            Item::S("Box_XC, Box_ZC    "),
            c.Box_XC[k].item(),
            c.Box_ZC[k].item(),
        ]);
        io.say(&[
            Item::S("bigU, bigW  "),
            Item::R4(c.bigU[k]),
            Item::R4(c.bigW[k]),
        ]);
        io.say(&[Item::S("OmegaY  "), Item::R4(c.bigOmegaY[k])]);
        io.say(&[Item::S("nb_FB        "), Item::I(c.nb_FB[k])]);
    }

    /// read_moving_objects, the end: whether anything moves
    /// (iopt_movingObject), logged.
    fn moving_objects_summary(&mut self) -> Result<()> {
        let c = &mut self.c;
        c.iopt_movingObject = if c.iopt_gate == 1
            || c.iopt_wavemaker == 1
            || c.iopt_RaichlenWedge == 1
            || c.iopt_FloatingBodies == 1
        {
            1
        } else {
            0
        };
        let l = [
            Item::S("Moving Objects:iopt_movingObject "),
            Item::I(c.iopt_movingObject),
        ];
        self.io.log(&[Item::S(" ")])?;
        self.io.log(&l)?;
        self.io.log(&[Item::S(" ")])?;
        self.io.say(&[Item::S(" ")]);
        self.io.say(&l);
        self.io.say(&[Item::S(" ")]);
        Ok(())
    }

    /// The prescribed paddle motion file (i_paddleType = 3), unit 67 of the
    /// original: one READ of (time, x, u) per record until end of file.
    ///
    /// As in the original, each READ is list-directed (a record with too few
    /// values continues on the next one, text after the third value is
    /// ignored) and the end of file may fall inside a READ: the values read
    /// before it stay in the slot after the last record, where the sample
    /// print below shows them, but are not counted in n_paddleData.
    ///
    /// Deliberate differences: the original stops once the file has more than
    /// 20000 records (its arrays hold 20001); here the series grows with the
    /// file, so any length works and shorter files give the same run. A
    /// missing file is an error naming it; the original's OPEN would create
    /// an empty file and run with a paddle that never moves.
    fn read_paddle_file(&mut self, paddle_fileName: &str, wavemaker_line: usize) -> Result<()> {
        self.io.say(&[]);
        self.io.say(&[
            Item::S("Opening prescribed paddle file = "),
            Item::S(&format!("{:<40}", paddle_fileName)),
        ]);
        // gfortran drops the trailing blanks of a file name.
        let name = paddle_fileName.trim_end();
        if self.read_sampled_series(name)? {
            return Ok(());
        }
        let mut r = self.open_input(name).map_err(|e| {
            Error::file(
                name,
                format!(
                    "{} (the prescribed paddle motion file that wavemaker names on line {} \
                     for i_paddleType = 3)",
                    e.message, wavemaker_line
                ),
            )
        })?;
        let c = &mut self.c;
        let mut seen = crate::inputs::Seen::default();
        // Index 0 is unused: the Fortran arrays start at 1.
        c.time_paddle = vec![0.0];
        c.x_paddle = vec![0.0];
        c.u_paddle = vec![0.0];
        loop {
            let (mut t, mut x, mut u) = (0f32, 0f32, 0f32);
            const ROW: &str = "time_paddle,x_paddle,u_paddle (prescribed paddle motion)";
            let more = read_or_end(
                &mut r,
                &mut [Slot::R4(&mut t), Slot::R4(&mut x), Slot::R4(&mut u)],
                ROW,
            )?;
            if more {
                let line = r.line();
                let slots = [Slot::R4(&mut t), Slot::R4(&mut x), Slot::R4(&mut u)];
                seen.record_slots(File::PaddleTable, ROW, &slots, line)
                    .map_err(|m| Error::at(name, line, m))?;
            }
            // At the end of file this is the partly read (or untouched, 0)
            // slot after the data, as in the original's arrays.
            c.time_paddle.push(t);
            c.x_paddle.push(x);
            c.u_paddle.push(u);
            if !more {
                break;
            }
        }
        if let Some((line, m)) = seen.warnings.first() {
            use std::io::Write;
            let _ = writeln!(
                std::io::stderr(),
                "sphysics2d: warning: {}:{}: {}{}",
                name,
                line,
                m,
                match seen.warnings.len() {
                    1 => String::new(),
                    n => format!(" ({} rows like it)", n),
                }
            );
        }
        let records = c.time_paddle.len() - 2;
        if records == 0 {
            // The original runs on with a paddle that never moves.
            return Err(Error::file(
                name,
                format!(
                    "the file holds no complete (time, x, u) record: the paddle would never \
                     move (the prescribed paddle motion file that wavemaker names on line {} \
                     for i_paddleType = 3)",
                    wavemaker_line
                ),
            ));
        }
        c.n_paddleData = i32::try_from(records).map_err(|_| {
            Error::file(
                name,
                format!(
                    "{} records of prescribed paddle motion are more than an INTEGER(4) counts",
                    records
                ),
            )
        })?;
        self.say_paddle_sample();
        Ok(())
    }

    /// read_paddle_file, a position-only series (what `sphysics flume
    /// build` writes, marked by its header line): read as the sampled
    /// paddle, the original's tables left unused. False for any other file.
    fn read_sampled_series(&mut self, name: &str) -> Result<bool> {
        // A position-only series (what `sphysics flume build` writes) is
        // marked by its header line; the original's tables stay unused.
        if let Ok(bytes) = std::fs::read(self.io.dir.join(name)) {
            let text = String::from_utf8_lossy(&bytes);
            if crate::flume::series::has_header(&text) {
                let s = crate::flume::series::parse_series(name, &text, None)?;
                self.io.say(&[]);
                self.io.say(&[Item::S("Sampled paddle position series")]);
                self.io
                    .say(&[Item::S("  samples = "), Item::I(s.len() as i32)]);
                self.sampled_paddle = Some(super::moving_obj::SampledPaddle::new(s));
                return Ok(true);
            }
        }
        Ok(false)
    }

    /// read_paddle_file, the sample print: the first ten (time, x, u)
    /// entries on the screen.
    fn say_paddle_sample(&mut self) {
        let c = &mut self.c;
        // The sample print reads entries 1..10 whether or not they exist;
        // the original's arrays are zero there.
        for v in [&mut c.time_paddle, &mut c.x_paddle, &mut c.u_paddle] {
            if v.len() < 12 {
                v.resize(12, 0.0);
            }
        }
        let io = &mut self.io;
        io.say(&[]);
        io.say(&[Item::S("Sample print-out of prescribed paddle motion")]);
        io.say(&[Item::S("  n_paddleData = "), Item::I(c.n_paddleData)]);
        io.say(&[Item::S(
            "  i,  time_paddle(i),    x_paddle(i),   u_paddle(i)",
        )]);
        for i in 1..=10usize {
            io.say(&[
                Item::I(i as i32),
                Item::R4(c.time_paddle[i]),
                Item::R4(c.x_paddle[i]),
                Item::R4(c.u_paddle[i]),
            ]);
        }
        io.say(&[]);
    }

    /// The sliding wedge's measured motion, Benchmark_4_run30.txt (unit 78
    /// of the original, a fixed name): i_RBend on the first READ, then one
    /// READ of (time, x in cm) per measurement; x is stored in m.
    ///
    /// The original's tables hold 1000 measurements and a longer file
    /// overwrites the memory after them; here they grow with i_RBend, so any
    /// count works (for counts up to 1000 the run is the same). They grow as
    /// the records are read, so a wrong, huge count is reported as a short
    /// file instead of exhausting memory. An empty, missing or short file is
    /// an error naming the file (the original stops with a bare end-of-file
    /// error, after creating the file when it is missing).
    fn read_wedge_file(&mut self) -> Result<()> {
        const NAME: &str = "Benchmark_4_run30.txt";
        let why = "the sliding wedge's motion, read because Tsunami_Landslide.txt has \
                   iopt_RaichlenWedge = 1";
        let mut r78 = self
            .open_input(NAME)
            .map_err(|e| Error::file(NAME, format!("{} ({})", e.message, why)))?;
        let c = &mut self.c;
        let mut seen = crate::inputs::Seen::default();
        crate::inputs::read(
            &mut r78,
            &mut seen,
            File::Wedge,
            &mut [Slot::I(&mut c.i_RBend)],
            "i_RBend",
        )
        .map_err(|e| {
            if is_eof(&e) {
                Error::file(
                    NAME,
                    format!(
                        "the file is empty: its first value must be i_RBend, the number of \
                             time measurements that follow ({})",
                        why
                    ),
                )
            } else {
                e
            }
        })?;
        let i_RBend = c.i_RBend;
        self.io.both(&[
            Item::S("Number of time measurements, i_RBend "),
            Item::I(i_RBend),
        ])?;
        let c = &mut self.c;
        // Index 0 is unused: the Fortran arrays start at 1.
        c.RBtime = vec![0.0];
        c.RBxpos = vec![0.0];
        for i in 1..=i_RBend.max(0) {
            let (mut t, mut x) = (0f32, 0f32);
            crate::inputs::read(
                &mut r78,
                &mut seen,
                File::Wedge,
                &mut [Slot::R4(&mut t), Slot::R4(&mut x)],
                "RBtime,RBxpos (time, wedge position in cm)",
            )
            .map_err(|e| {
                if is_eof(&e) {
                    Error::at(
                        NAME,
                        e.line.unwrap_or(0),
                        format!(
                            "unexpected end of file: i_RBend = {} on the first line announces {} \
                             time measurements, but the file ends after {}",
                            i_RBend,
                            i_RBend,
                            i - 1
                        ),
                    )
                } else {
                    e
                }
            })?;
            c.RBtime.push(t);
            // conversion from cm to m
            c.RBxpos.push(x * 0.01);
        }
        Ok(())
    }
}

/// One record of IPART (or of a restart frame), format 7e16.8: x and z at
/// the positions' precision, then u, w, rho, p and mass, each checked
/// against the table of input values ([`crate::inputs`]).
fn particle_record<X: Real>(
    name: &str,
    i: usize,
    np: usize,
    record: &str,
    columns: &[Vec<&crate::inputs::Input>],
) -> Result<(Vec<X>, Vec<f32>)> {
    let no_earlier = crate::inputs::Seen::default();
    let line = record.trim_end_matches('\r');
    let line = line.strip_prefix('\u{feff}').unwrap_or(line);
    // A blank record would read as a particle at (0, 0) with zero
    // density and mass, which divides by zero at once.
    if line.trim().is_empty() {
        return Err(Error::at(
            name,
            i,
            format!("blank particle record (particle {} of np = {})", i, np),
        ));
    }
    let not_a_number = |f: String| {
        Error::at(
            name,
            i,
            format!(
                "'{}' is not a number (format 7e16.8)",
                crate::fortran::listread::excerpt(&f)
            ),
        )
    };
    let pos: Vec<X> = fixed_fields::<X>(line, 16, 2).map_err(not_a_number)?;
    let rest_line: String = line.chars().skip(32).collect();
    let rest: Vec<f32> = fixed_fields::<f32>(&rest_line, 16, 5).map_err(not_a_number)?;
    // The table of input values: NaN, infinity, a density or mass that
    // is not positive (a 6-column record reads its mass as 0) make the
    // first step divide by zero or spread NaN through every neighbour.
    let values = pos
        .iter()
        .map(|v| v.dble())
        .chain(rest.iter().map(|&v| v as f64));
    for (rules, v) in columns.iter().zip(values) {
        for e in rules {
            e.check(v, &no_earlier)
                .map_err(|m| Error::at(name, i, format!("particle {}: {}", i, m)))?;
        }
    }
    Ok((pos, rest))
}

/// The restart record's four fields, format (i8,e16.8,i8,e16.8): itime,
/// time, ngrab, dt (a blank field reads as 0), and whether every field was
/// a number (the original's READ takes its err= branch at the first that
/// is not, the earlier ones kept).
fn restart_fields(line: &str) -> ([f64; 4], bool) {
    let field = |a: usize, b: usize| -> String {
        line.chars()
            .skip(a)
            .take(b - a)
            .filter(|c| *c != ' ')
            .collect()
    };
    let mut vals = [0f64; 4];
    let columns = [
        (0, 8, true),
        (8, 24, false),
        (24, 32, true),
        (32, 48, false),
    ];
    for (k, (lo, hi, int)) in columns.into_iter().enumerate() {
        let f = field(lo, hi);
        let v = if f.is_empty() {
            Some(0.0)
        } else if int {
            parse_int(&f).map(|v| v as f64)
        } else {
            parse_real::<f32>(&f).map(|v| v as f64)
        };
        match v {
            Some(v) => vals[k] = v,
            None => return (vals, false),
        }
    }
    (vals, true)
}

/// A READ with `END=`: false at end of file (only blank records left).
fn read_or_end(r: &mut ListReader, slots: &mut [Slot], what: &str) -> Result<bool> {
    match r.read(slots, what) {
        Ok(()) => Ok(true),
        Err(e) if r.remaining() == 0 && is_eof(&e) => Ok(false),
        Err(e) => Err(e),
    }
}

/// The list reader's end-of-file error (the READ ran out of records).
fn is_eof(e: &Error) -> bool {
    e.message.starts_with("unexpected end of file")
}

/// Two REAL(kind_XZ) values of one list-directed READ.
fn read_pair_x<X: Real>(r: &mut ListReader, a: &mut X, b: &mut X, what: &str) -> Result<()> {
    if X::KIND == 8 {
        let (mut x, mut z) = (0f64, 0f64);
        r.read(&mut [Slot::R8(&mut x), Slot::R8(&mut z)], what)?;
        *a = X::of_f64(x);
        *b = X::of_f64(z);
    } else {
        let (mut x, mut z) = (0f32, 0f32);
        r.read(&mut [Slot::R4(&mut x), Slot::R4(&mut z)], what)?;
        *a = X::w(x);
        *b = X::w(z);
    }
    Ok(())
}

/// A particle index range read from a moving-object file must lie in 1..np
/// (an empty range is fine).
fn check_range(file: &str, line: usize, what: &str, a: i32, b: i32, np: i32) -> Result<()> {
    if a <= b && (a < 1 || b > np) {
        return Err(Error::at(
            file,
            line,
            format!(
                "{} = {}..{} is not within the particles 1..{}",
                what, a, b, np
            ),
        ));
    }
    Ok(())
}
