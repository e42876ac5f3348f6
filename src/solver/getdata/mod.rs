//! Port of getdata_2D: INDAT, the initial particles (IPART or the restart
//! frame), NORMALS.init, the moving-object files, the kernel constants and
//! the cell grid.

use super::common::{Cells, Clock, Filters, Kern, Moving, Particles, Physics};
use super::output::Io;
use super::parameters::Options;
use super::real::Real;
use super::Sph;
use crate::error::{Error, Result};
use crate::fortran::intrinsics::{int32, nint32, powc32};
use crate::fortran::listread::{fixed_fields, parse_int, parse_real};
use crate::fortran::listwrite::Item;
use crate::fortran::{ListReader, Slot};
use crate::inputs::File;

mod floating_bodies;
mod grid;
mod kernel;
mod moving_objects;
mod particles;

/// An input file of the case folder, for list-directed reading.
fn open_input(io: &Io, name: &str) -> Result<ListReader> {
    let p = io.dir.join(name);
    let bytes = std::fs::read(&p)
        .map_err(|e| Error::file(name, format!("cannot open input file: {}", e)))?;
    Ok(ListReader::new(name, &String::from_utf8_lossy(&bytes)))
}

impl<X: Real> Sph<X> {
    /// Port of getdata.
    pub fn getdata(&mut self) -> Result<()> {
        let mut r = open_input(&self.io, "INDAT")?;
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
            rd!(I c.phys.i_kernel, "i_kernel");
            rd!(I c.phys.i_algorithm, "i_algorithm");
            rd!(I c.phys.i_DensityFilter, "i_densityFilter");
            rd!(I c.phys.i_viscos, "i_viscos");
            rd!(I c.phys.iBC, "iBC");
            rd!(I c.cells.i_periodicOBs[0], "i_periodicOBs(1)");
            rd!(I c.cells.i_periodicOBs[1], "i_periodicOBs(2)");
            rd!(I c.cells.i_periodicOBs[2], "i_periodicOBs(3)");
            rd!(I c.cells.lattice, "lattice");
            rd!(I c.phys.i_EoS, "i_EoS");
            rd!(R c.phys.h_SWL, "h_SWL");
            rd!(R c.phys.B, "B");
            rd!(R c.phys.gamma, "gamma");
            rd!(R coef, "coef");
            rd!(R c.phys.eps, "eps");
            rd!(R c.phys.rho0, "rho0");
            rd!(R c.phys.viscos_val, "viscos_val");
            rd!(R c.phys.visc_wall, "visc_wall");
            rd!(R c.cells.vlx, "vlx");
            let mut vly = 0f32;
            rd!(R vly, "vly");
            rd!(R c.cells.vlz, "vlz");
            let (mut dx0, mut dy0, mut dz0) = (0f32, 0f32, 0f32);
            rd!(R dx0, "dx0");
            rd!(R dy0, "dy0");
            rd!(R dz0, "dz0");
            rd!(R c.kern.h, "h");
            rd!(I c.phys.np, "np");
            rd!(I c.phys.nb, "nb");
            rd!(I c.moving.nbf, "nbf");
            rd!(I c.clock.ivar_dt, "ivar_dt");
            rd!(R c.clock.dt, "dt");
            rd!(R c.clock.tmax, "tmax");
            rd!(R c.clock.out, "out");
            rd!(R c.clock.trec_ini, "trec_ini");
            rd!(R c.clock.dtrec_det, "dtrec_det");
            rd!(R c.clock.t_sta_det, "t_sta_det");
            rd!(R c.clock.t_end_det, "t_end_det");
            rd!(I c.clock.i_restartRun, "i_restartRun");
            rd!(R c.clock.CFL_number, "CFL_number");
            rd!(R c.phys.TE0, "TE0");
            rd!(I c.phys.i_kernelcorrection, "i_kernelcorrection");
            rd!(I c.cons.iRiemannSolver, "iRiemannSolver");
            rd!(I c.cons.iTVD, "iTVD");
            rd!(R c.cons.beta_lim, "beta_lim");
            rd!(I c.visc.i_vort, "i_vort");
            rd!(I c.march.ndt_VerletPerform, "ndt_VerletPerform");
            rd!(I c.filter.ndt_FilterPerform, "ndt_FilterPerform");
            rd!(I c.clock.ndt_DBCPerform, "ndt_DBCPerform");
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
        let c = &mut self.c;
        kernel::kernel_constants(&mut c.kern, &mut c.filter, &mut c.phys, &mut self.io)?;
        self.domain_and_cell_grid(dx0)
    }

    /// The particle counts and periods of INDAT that the original trusts, the routine
    /// selection (kernel, stepping, boundary, ...) and the particle arrays.
    fn check_indat_and_select_routines(&mut self) -> Result<()> {
        self.check_indat_values()?;
        if self.c.phys.np < 1
            || self.c.phys.nb < 0
            || self.c.phys.nb > self.c.phys.np
            || self.c.moving.nbf > self.c.phys.nb
        {
            return Err(Error::file(
                "INDAT",
                format!(
                    "inconsistent particle counts np = {}, nb = {}, nbf = {} (need 0 <= nbf <= nb <= np, np >= 1)",
                    self.c.phys.np, self.c.phys.nb, self.c.moving.nbf
                ),
            ));
        }
        self.opt = Options::select(
            self.c.phys.i_kernel,
            self.c.phys.i_algorithm,
            self.c.phys.iBC,
            0,
            self.c.phys.i_DensityFilter,
            self.c.phys.i_viscos,
            self.c.phys.i_EoS,
            self.c.phys.i_kernelcorrection,
            self.c.cons.iRiemannSolver,
        )?;
        if self.switches.monaghan_ang_mom {
            if self.c.phys.iBC != 1 {
                return Err(Error::file(
                    "INDAT",
                    format!(
                        "the angular-momentum correction of monaghanBC needs the repulsive-force \
                         boundary, but iBC = {}",
                        self.c.phys.iBC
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
            (self.c.phys.np as u64).saturating_mul(super::limits::BYTES_PER_PARTICLE),
            &format!("np = {} particles", self.c.phys.np),
        )?;
        self.c.alloc(self.c.phys.np as usize);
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
        if c.phys.i_EoS == 1 {
            let cs2 = c.phys.gamma * c.phys.B / c.phys.rho0;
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
        io.log(&[Item::S("X-Direction: "), Item::I(c.cells.i_periodicOBs[0])])?;
        io.log(&[Item::S("Y-Direction: "), Item::I(c.cells.i_periodicOBs[1])])?;
        io.log(&[Item::S("Z-Direction: "), Item::I(c.cells.i_periodicOBs[2])])?;
        io.log(&[Item::S(" ")])?;
        io.say(&[]);
        io.say(&[Item::S("Periodicity ")]);
        io.say(&[Item::S("i_periodicOBs")]);
        io.say(&[Item::S("X-Direction: "), Item::I(c.cells.i_periodicOBs[0])]);
        io.say(&[Item::S("Y-Direction: "), Item::I(c.cells.i_periodicOBs[1])]);
        io.say(&[Item::S("Z-Direction: "), Item::I(c.cells.i_periodicOBs[2])]);
        io.say(&[]);

        // (npar and nb_max limits of the original: arrays are sized to fit.)
        let l1 = [
            Item::S("np, nb, nbf, ivar_dt, dt "),
            Item::I(c.phys.np),
            Item::I(c.phys.nb),
            Item::I(c.moving.nbf),
            Item::I(c.clock.ivar_dt),
            Item::R4(c.clock.dt),
        ];
        let l2 = [Item::S("h = "), Item::R4(c.kern.h)];
        let l3 = [
            Item::S("(dx0,dy0,dz0)="),
            Item::R4(dx0),
            Item::R4(dy0),
            Item::R4(dz0),
        ];
        let l4 = [
            Item::R4(c.phys.B),
            Item::R4(c.phys.viscos_val),
            Item::R4(c.phys.gamma),
            Item::R4(c.phys.rho0),
        ];
        let l5 = [
            Item::S("Still Water Depth h_SWL = "),
            Item::R4(c.phys.h_SWL),
        ];
        let l6 = [Item::S("CFL_number = "), Item::R4(c.clock.CFL_number)];
        let l7 = [
            Item::S("Using TVD, beta_lim =  "),
            Item::R4(c.cons.beta_lim),
        ];
        for l in [&l1[..], &l2, &l3, &l4, &l5, &l6] {
            io.log(l)?;
        }
        if c.cons.iTVD == 1 {
            io.log(&l7)?;
        }
        for l in [&l1[..], &l2, &l3, &l4, &l5, &l6] {
            io.say(l);
        }
        if c.cons.iTVD == 1 {
            io.say(&l7);
        }
        Ok(())
    }

    /// Constants derived from INDAT: sound speed, step counters, lattice mass
    /// factor, repulsive-force coefficients, filter period; TEp zeroed.
    fn derived_constants(&mut self, coef: f32) -> Result<()> {
        let io = &mut self.io;
        let c = &mut self.c;
        c.moving.nbfp1 = c.moving.nbf + 1;
        c.phys.nbp1 = c.phys.nb + 1;

        if c.phys.i_EoS == 1 {
            c.phys.cs0 = (c.phys.gamma * c.phys.B / c.phys.rho0).sqrt();
            io.both(&[Item::S("cs0=sqrt(gamma*B/rho0)= "), Item::R4(c.phys.cs0)])?;
            c.phys.i_gamma = nint32(c.phys.gamma);
            io.both(&[
                Item::S("Integer gamma, i_gamma = nint(gamma) = "),
                Item::I(c.phys.i_gamma),
            ])?;
        }

        if c.phys.i_algorithm == 2 {
            c.march.nstep_verlet = 0;
        }

        if c.phys.iBC == 2 {
            c.clock.nstep_DBC = 0;
            io.both(&[Item::S("ndt_DBCPerform "), Item::I(c.clock.ndt_DBCPerform)])?;
        } else {
            c.clock.nstep_DBC = -1;
        }

        if c.cells.lattice == 1 {
            c.cells.vnorm_mass = 1.0;
        } else if c.cells.lattice == 2 {
            c.cells.vnorm_mass = 0.5;
        }
        io.both(&[Item::S("lattice    "), Item::I(c.cells.lattice)])?;
        io.both(&[Item::S("vnorm_mass "), Item::R4(c.cells.vnorm_mass)])?;
        if c.phys.iBC == 1 {
            let beta_coef2 = powc32(coef / 10.0, 2);
            let beta_coef = coef / 10.0;
            c.phys.one_over_beta_coef2 = 1.0 / beta_coef2;
            c.phys.one_over_beta_coef = 1.0 / beta_coef;
        } else {
            c.phys.one_over_beta_coef2 = 0.0;
            c.phys.one_over_beta_coef = 0.0;
        }

        if c.phys.i_DensityFilter > 0 {
            io.both(&[
                Item::S("Initialising ndt_FilterPerform "),
                Item::I(c.filter.ndt_FilterPerform),
            ])?;
        }

        for i in 1..=c.phys.np as usize {
            c.part.TEp[i] = 0.0;
        }
        Ok(())
    }

    /// The initial image (IPART, or the last frame on a restart), NORMALS.init
    /// and the moving-object files.
    fn read_initial_image(&mut self) -> Result<()> {
        // Initial image: a new run reads IPART, a restart the last frame.
        let (name_ini, MovingObjectsFile) =
            particles::restart_choice(&mut self.c.clock, &mut self.io)?;
        let normals_ini = "NORMALS.init";
        let io = &mut self.io;
        let c = &self.c;
        let l1 = [Item::S("i_restartRun "), Item::I(c.clock.i_restartRun)];
        let n40 = format!("{:<40}", name_ini);
        let m40 = format!("{:<40}", normals_ini);
        let l2 = [Item::S("Reading in "), Item::S(&n40), Item::S(&m40)];
        let l3 = [Item::S("Using dt "), Item::R4(c.clock.dt)];
        io.log(&l1)?;
        io.log(&l2)?;
        io.log(&l3)?;
        io.say(&[Item::S(" ")]);
        io.say(&l1);
        io.say(&l2);
        io.say(&l3);

        self.read_particles(&name_ini)?;

        if self.c.phys.iBC == 1 {
            self.read_normals(normals_ini)?;
        } else {
            self.c.bp.nstart = 1;
        }
        self.c.bp.nstart_minus1 = self.c.bp.nstart - 1;

        self.read_moving_objects(&MovingObjectsFile)?;
        let io = &mut self.io;
        let c = &self.c;
        io.both(&[
            Item::S(" All "),
            Item::I(c.phys.np),
            Item::S(" initial points read successfully"),
        ])?;
        Ok(())
    }

    /// Sub-particle-scale (SPS) constants from the particle spacing.
    fn sub_particle_scale_constants(&mut self, dx0: f32, dz0: f32) {
        let c = &mut self.c;
        // Sub-particle-scale constants.
        c.visc.dp = (dx0 * dx0 + dz0 * dz0).sqrt() / 2.0;
        c.visc.Smag = powc32(0.12 * c.visc.dp, 2);
        c.visc.twoThirds = 2.0 / 3.0;
        c.visc.blin_const = c.visc.twoThirds * 0.0066 * c.visc.dp * c.visc.dp;
    }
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
