//! Port of getdata_2D: INDAT, the initial particles (IPART or the restart
//! frame), NORMALS.init, the moving-object files, the kernel constants and
//! the cell grid.

use super::common::{Cells, Kern, Moving, Particles, Physics};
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

/// domain_and_cell_grid's stop for a grid too large for the memory limit
/// or for the solver's indices, naming the particle that stretches it (the
/// extreme, farther from 0, of the axis with more cells).
fn grid_too_large<X: Real>(
    part: &Particles<X>,
    cells: &Cells,
    phys: &Physics,
    kern: &Kern,
    cells_bytes: u64,
) -> Result<()> {
    let ext = |f: &dyn Fn(usize) -> f64, max: bool| {
        (1..=phys.np as usize)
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
    let ix = ext(&|i| part.xp[i].dble(), true);
    let jx = ext(&|i| part.xp[i].dble(), false);
    let iz = ext(&|i| part.zp[i].dble(), true);
    let jz = ext(&|i| part.zp[i].dble(), false);
    // The axis with more cells, and its extreme farther from 0.
    let (ext_i, axis, v) = if cells.ncx >= cells.ncz {
        let i = if part.xp[ix].dble().abs() >= part.xp[jx].dble().abs() {
            ix
        } else {
            jx
        };
        (i, "x", part.xp[i].dble())
    } else {
        let i = if part.zp[iz].dble().abs() >= part.zp[jz].dble().abs() {
            iz
        } else {
            jz
        };
        (i, "z", part.zp[i].dble())
    };
    let what = format!(
        "{} = {:e} (particle {}) makes the cell grid {} x {} cells of 2h = {:e}, which",
        axis,
        v,
        ext_i,
        cells.ncx,
        cells.ncz,
        2.0 * kern.h
    );
    if cells.ncx.max(0) as u64 * cells.ncz.max(0) as u64 > i32::MAX as u64 {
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
    super::limits::check("IPART", Some(ext_i), cells_bytes, &what)
}

/// getdata's constants of the Gaussian kernel (kernel_gaussian_2D), the
/// filter's kernel value at 0 (`adh`) and, where the original logs it, 1/W(dx).
fn gaussian_constants(kern: &mut Kern, adh: &mut f32, pi: f32, io: &mut Io) -> Result<()> {
    let gauss = 1.0f32;
    let gauss2 = gauss * gauss;
    kern.a1 = 1.0 / pi;
    kern.a2 = kern.a1 / (kern.h * kern.h);
    kern.aa = kern.a1 / (kern.h * kern.h * kern.h);
    *adh = kern.a2;
    kern.f1 = -2.0 * kern.aa / gauss2;
    io.log(&[Item::S("Gaussian kernel")])?;
    io.log(&[Item::R4(kern.a2), Item::R4(kern.f1)])?;
    let deltap2 = 0.5f32;
    let Wdeltap = kern.a2 * (-deltap2 / gauss2).exp();
    kern.od_Wdeltap = 1.0 / Wdeltap;
    io.log(&[Item::R4(kern.od_Wdeltap)])?;
    Ok(())
}

/// getdata's constants of the quadratic kernel, the filter's kernel value at 0
/// (`adh`) and, where the original logs it, 1/W(dx).
fn quadratic_constants(kern: &mut Kern, adh: &mut f32, pi: f32, io: &mut Io) -> Result<()> {
    kern.a1 = 10.0 / (pi * 7.0);
    kern.a2 = kern.a1 / kern.h2;
    kern.aa = kern.a1 / (kern.h2 * kern.h);
    kern.b1 = 21.0 * kern.a2 / 20.0;
    kern.e1 = 21.0 * kern.aa / 20.0;
    *adh = kern.b1;
    io.log(&[Item::S("Quadratic Kernel"), Item::R4(kern.aa)])?;
    io.log(&[Item::S("b1,e1 "), Item::R4(kern.b1), Item::R4(kern.e1)])?;
    Ok(())
}

/// getdata's constants of the cubic spline, the filter's kernel value at 0
/// (`adh`) and, where the original logs it, 1/W(dx).
fn cubic_constants(kern: &mut Kern, adh: &mut f32, pi: f32, io: &mut Io) -> Result<()> {
    kern.a1 = 10.0 / (pi * 7.0);
    kern.a2 = kern.a1 / kern.h2;
    kern.aa = kern.a1 / (kern.h2 * kern.h);
    *adh = kern.a2;
    kern.a24 = 0.25 * kern.a2;
    kern.c1 = -3.0 * kern.aa;
    kern.d1 = 9.0 * kern.aa / 4.0;
    kern.c2 = -3.0 * kern.aa / 4.0;
    io.log(&[
        Item::S("cubic spline"),
        Item::R4(kern.aa),
        Item::R4(kern.a24),
    ])?;
    io.log(&[Item::R4(kern.c1), Item::R4(kern.a2), Item::R4(kern.d1)])?;
    let deltap = 1.0f32 / 1.5;
    let Wdeltap = kern.a2 * (1.0 - 1.5 * deltap * deltap + 0.75 * deltap * deltap * deltap);
    kern.od_Wdeltap = 1.0 / Wdeltap;
    io.log(&[Item::R4(kern.od_Wdeltap)])?;
    Ok(())
}

/// getdata's constants of the Wendland kernel, the filter's kernel value at 0
/// (`adh`) and, where the original logs it, 1/W(dx).
fn wendland_constants(kern: &mut Kern, adh: &mut f32, io: &mut Io) -> Result<()> {
    kern.Awen = 0.557 / kern.h2;
    kern.Bwen = -2.7852 / (kern.h2 * kern.h);
    *adh = kern.Awen;
    io.log(&[Item::S("Wendland kernel")])?;
    io.log(&[Item::R4(kern.Awen), Item::R4(kern.Bwen)])?;
    let deltap = 0.5f32;
    // (1-deltap*0.5)**4.0 is a real exponent: powf.
    let Wdeltap = kern.Awen
        * crate::fortran::intrinsics::powr32(1.0 - deltap * 0.5, 4.0)
        * (2.0 * deltap + 1.0);
    kern.od_Wdeltap = 1.0 / Wdeltap;
    io.log(&[Item::R4(kern.od_Wdeltap)])?;
    Ok(())
}

/// The wavemaker file's Nfreq wave components (amplitude, period, phase,
/// start time), read into 1-based tables.
fn read_wave_components(
    r: &mut crate::inputs::Reader,
    moving: &mut Moving,
    nf: usize,
) -> Result<()> {
    // Index 0 is unused (the Fortran arrays start at 1); the tables
    // grow as the records are read, so a wrong, huge Nfreq ends as a
    // short-file error, not as an attempt to reserve the memory.
    for v in [
        &mut moving.A_wavemaker,
        &mut moving.Period,
        &mut moving.phase,
        &mut moving.twinitial,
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
        moving.A_wavemaker.push(a);
        moving.Period.push(per);
        moving.phase.push(ph);
        moving.twinitial.push(tw);
    }
    Ok(())
}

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
        self.kernel_constants()?;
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
        let (name_ini, MovingObjectsFile) = self.restart_choice()?;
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

    /// pi, the multiples of h and the constants of the chosen kernel.
    fn kernel_constants(&mut self) -> Result<()> {
        let io = &mut self.io;
        let c = &mut self.c;
        // pi = 4.d0*datan(1.d0), stored in a REAL(4).
        c.kern.pi = (4.0f64 * 1.0f64.atan()) as f32;
        c.kern.twopi = 2.0 * c.kern.pi;

        io.log(&[Item::S(" ")])?;
        io.log(&[Item::S(" -- Kernel Information --")])?;
        io.log(&[Item::S("Kernel Choice = "), Item::I(c.phys.i_kernel)])?;
        io.log(&[Item::S(" ")])?;

        c.kern.two_h = 2.0 * c.kern.h;
        c.kern.four_h = 4.0 * c.kern.h;
        c.kern.six_h = 6.0 * c.kern.h;
        c.kern.h_over_100 = 0.01 * c.kern.h;
        c.kern.h_over_1000 = 0.001 * c.kern.h;

        c.kern.h2 = c.kern.h * c.kern.h;
        c.kern.fourh2 = 4.0 * c.kern.h2;

        let (pi, adh) = (c.kern.pi, &mut c.filter.adh);
        match c.phys.i_kernel {
            1 => gaussian_constants(&mut c.kern, adh, pi, io)?,
            2 => quadratic_constants(&mut c.kern, adh, pi, io)?,
            3 => cubic_constants(&mut c.kern, adh, pi, io)?,
            5 => wendland_constants(&mut c.kern, adh, io)?,
            _ => unreachable!("kernel validated by Options::select"),
        }

        c.phys.eta = 0.1 * c.kern.h;
        c.phys.eta2 = c.phys.eta * c.phys.eta;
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
        c.cells.xmin = c.part.xp[1].r4();
        c.cells.xmax = c.part.xp[1].r4();
        c.cells.zmin = c.part.zp[1].r4();
        c.cells.zmax = c.part.zp[1].r4();
        for i in 2..=c.phys.nb as usize {
            if c.part.xp[i] > X::w(c.cells.xmax) {
                c.cells.xmax = c.part.xp[i].r4();
            }
            if c.part.xp[i] < X::w(c.cells.xmin) {
                c.cells.xmin = c.part.xp[i].r4();
            }
            if c.part.zp[i] > X::w(c.cells.zmax) {
                c.cells.zmax = c.part.zp[i].r4();
            }
            if c.part.zp[i] < X::w(c.cells.zmin) {
                c.cells.zmin = c.part.zp[i].r4();
            }
        }

        c.cells.xmax_container = c.cells.xmax;
        c.cells.xmin_container = c.cells.xmin;
        c.cells.zmin_container = c.cells.zmin;

        if c.cells.i_periodicOBs[0] == 1 {
            c.cells.xmax_container = c.cells.xmax + c.cells.vnorm_mass * dx0;
        }
        c.cells.xmax_container_double = c.cells.xmax_container as f64;
        c.cells.xmin_container_double = c.cells.xmin_container as f64;

        let l1 = [
            Item::S("xmin_container, xmax_container = "),
            Item::R4(c.cells.xmin_container),
            Item::R4(c.cells.xmax_container),
        ];
        let l2 = [Item::S("zmin_container = "), Item::R4(c.cells.zmin)];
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
        for i in c.phys.nbp1 as usize..=c.phys.np as usize {
            if c.part.xp[i] > X::w(c.cells.xmax) {
                c.cells.xmax = c.part.xp[i].r4();
            }
            if c.part.xp[i] < X::w(c.cells.xmin) {
                c.cells.xmin = c.part.xp[i].r4();
            }
            if c.part.zp[i] > X::w(c.cells.zmax) {
                c.cells.zmax = c.part.zp[i].r4();
            }
            if c.part.zp[i] < X::w(c.cells.zmin) {
                c.cells.zmin = c.part.zp[i].r4();
            }
        }

        if c.cells.i_periodicOBs[0] != 1 {
            c.cells.xmax += 0.1 * c.kern.h;
        }
        c.cells.xmin -= 0.1 * c.kern.h;
        c.cells.zmax += 0.1 * c.kern.h;
        c.cells.zmin -= 0.1 * c.kern.h;

        if c.moving.iopt_wavemaker == 1 && c.moving.i_paddleType == 2 {
            io.say(&[Item::S("Correcting xmin for paddle ")]);
            io.say(&[Item::S("Current xmin   = "), Item::R4(c.cells.xmin)]);
            io.say(&[
                Item::S("X_PaddleCentre = "),
                Item::R4(c.moving.X_PaddleCentre),
            ]);
            io.say(&[Item::S("stroke         = "), Item::R4(c.moving.stroke)]);
            io.say(&[]);
            let xmin_check = c.moving.X_PaddleCentre - 1.5 * c.moving.stroke;
            if xmin_check < c.cells.xmin {
                c.cells.xmin = xmin_check;
            }
        }

        c.cells.zmax_ini = c.cells.zmax;
        c.cells.xtrash = 2.0 * c.cells.xmax;
        c.cells.ztrash = 0.0;

        c.kern.one_over_h = 1.0 / c.kern.h;
        c.kern.one_over_2h = 1.0 / (2.0 * c.kern.h);
        Ok(())
    }

    /// domain_and_cell_grid, the cell counts (corrected for X-periodicity), after refusing a particle too far away to count cells for.
    fn cell_counts(&mut self) -> Result<()> {
        let io = &mut self.io;
        let c = &mut self.c;
        // A particle far away (x = 1e30) makes the cell counts overflow an
        // integer before any estimate can be made: refuse it here, naming it.
        let span_x = (c.cells.xmax as f64 - c.cells.xmin as f64) * c.kern.one_over_2h as f64;
        let span_z = (c.cells.zmax as f64 - c.cells.zmin as f64) * c.kern.one_over_2h as f64;
        let fits = |s: f64| s.is_finite() && s < 1e9;
        if !(fits(span_x) && fits(span_z)) {
            let (axis, far) = if fits(span_z) {
                ("x", &c.part.xp)
            } else {
                ("z", &c.part.zp)
            };
            let i = (1..=c.phys.np as usize)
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
                    2.0 * c.kern.h
                ),
            ));
        }
        c.cells.ncx = int32((c.cells.xmax - c.cells.xmin) * c.kern.one_over_2h) + 1;
        c.cells.ncz = int32((c.cells.zmax - c.cells.zmin) * c.kern.one_over_2h) + 1;

        c.cells.zcontrol = c.cells.zmin + ((c.cells.ncz * 2) as f32) * c.kern.h;
        io.log(&[
            Item::S("zcontrol "),
            Item::R4(c.cells.zcontrol),
            Item::R4(c.cells.zmax_ini),
        ])?;

        if c.cells.i_periodicOBs[0] == 1 {
            let ncx_min = int32((c.cells.xmax_container - c.cells.xmin) * c.kern.one_over_2h);
            if c.cells.ncx > ncx_min {
                c.cells.ncx = ncx_min;
            }
            io.log(&[Item::S("Corrected ncx for X-Periodicity")])?;
            io.say(&[Item::S("Corrected ncx for X-Periodicity")]);
            io.say(&[
                Item::S("ncx, ncx_min"),
                Item::I(c.cells.ncx),
                Item::I(ncx_min),
            ]);
            io.say(&[
                Item::S("xmin, xmax_container"),
                Item::R4(c.cells.xmin),
                Item::R4(c.cells.xmax_container),
            ]);
            io.say(&[
                Item::S("xmin_container_double, xmax_container_double "),
                Item::R8(c.cells.xmin_container_double),
                Item::R8(c.cells.xmax_container_double),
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
        let cells = (c.cells.ncx.max(0) as u64) * (c.cells.ncz.max(0) as u64);
        let cells_bytes = cells.saturating_mul(super::limits::BYTES_PER_CELL);
        let too_many = cells > i32::MAX as u64;
        if too_many || super::limits::check("", None, cells_bytes, "").is_err() {
            return grid_too_large(&c.part, &c.cells, &c.phys, &c.kern, cells_bytes);
        }
        c.cells.nct = c.cells.ncx * c.cells.ncz;
        if c.cells.ncx < 1 || c.cells.ncz < 1 {
            return Err(Error::file(
                "IPART",
                format!(
                    "the particles span no cell (ncx = {}, ncz = {}): check the positions and h",
                    c.cells.ncx, c.cells.ncz
                ),
            ));
        }
        c.cells.ncz_ini = c.cells.ncz;
        c.cells.nct_ini = c.cells.nct;

        io.log(&[
            Item::S("xmin, xmax = "),
            Item::R4(c.cells.xmin),
            Item::R4(c.cells.xmax),
        ])?;
        io.log(&[
            Item::S("zmin, zmax = "),
            Item::R4(c.cells.zmin),
            Item::R4(c.cells.zmax),
        ])?;
        io.log(&[
            Item::S("ncx/z    = "),
            Item::I(c.cells.ncx),
            Item::I(c.cells.ncz),
        ])?;
        io.log(&[Item::S("nct= "), Item::I(c.cells.nct)])?;

        c.clock.ncall11 = 1 - c.cells.ncx;
        c.clock.ncall12 = c.cells.ncx - 1 + c.cells.ncx;
        c.clock.ncall13 = c.cells.ncx + 1 - c.cells.ncx;

        let nct = c.cells.nct as usize;
        c.ensure_cells(nct);
        Ok(())
    }

    /// The restart logic of getdata: which particle file and which
    /// floating-body file to read.
    fn restart_choice(&mut self) -> Result<(String, String)> {
        let fresh = |c: &mut super::Common<X>| {
            c.clock.itime = 0;
            c.clock.ngrab = 0;
            c.clock.grab_P = 0.0;
            c.clock.grab_E = 0.0;
            ("IPART".to_string(), "Floating_Bodies.txt".to_string())
        };
        let r = if self.c.clock.i_restartRun >= 1 {
            self.read_restart_record()?;
            if self.c.clock.itime > 0 {
                let supp = crate::fortran::edit::im(self.c.clock.ngrab, 4, 4);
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
        self.c.clock.itime = vals[0] as i32;
        self.c.clock.time = vals[1] as f32;
        self.c.clock.ngrab = vals[2] as i32;
        self.c.clock.dt = vals[3] as f32;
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
                    self.c.clock.i_restartRun
                ),
            ));
        }
        // A time or dt that is no finite number (NaN, Infinity, or a
        // number out of range) would run on into DT and ENERGY as NaN,
        // or end the run at once without a word.
        let c = &self.c;
        for (what, v, cols) in [
            ("itime", c.clock.itime as f64, "1-8"),
            ("time", c.clock.time as f64, "9-24"),
            ("ngrab", c.clock.ngrab as f64, "25-32"),
            ("dt", c.clock.dt as f64, "33-48"),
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
                        c.clock.i_restartRun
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
                    self.c.clock.i_restartRun, e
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
        let np = self.c.phys.np as usize;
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
        c.part.xp[i] = pos[0];
        c.part.zp[i] = pos[1];
        c.part.up[i] = rest[0];
        c.part.wp[i] = rest[1];
        c.part.rhop[i] = rest[2];
        c.part.p[i] = rest[3];
        c.part.pm[i] = rest[4];
        let (pp, cs) = self.equation_of_state(self.c.part.rhop[i], self.c.part.TEp[i]);
        let c = &mut self.c;
        c.part.p[i] = pp;
        c.part.cs[i] = cs;

        if c.phys.i_algorithm == 2 {
            c.part.xo[i] = c.part.xp[i];
            c.part.zo[i] = c.part.zp[i];
            c.part.rhoo[i] = c.part.rhop[i];
            c.part.uo[i] = c.part.up[i];
            c.part.wo[i] = c.part.wp[i];
            c.part.pr[i] = c.part.p[i] / (c.part.rhop[i] * c.part.rhop[i]);
            c.part.TEo[i] = c.part.TEp[i];
        } else if c.phys.i_algorithm == 4 {
            c.part.udot[i] = 0.0;
            c.part.wdot[i] = 0.0;
            c.march.udoto[i] = 0.0;
            c.march.wdoto[i] = 0.0;
            c.march.udotm1[i] = 0.0;
            c.march.wdotm1[i] = 0.0;
            c.part.rdot[i] = 0.0;
            c.march.rdoto[i] = 0.0;
            c.march.rdotm1[i] = 0.0;
        }

        c.cells.iflag[i] = 1;
        c.filter.pVol[i] = c.part.pm[i] / c.part.rhop[i];

        if c.cons.iRiemannSolver == 1 {
            c.cons.Volrho[i] = c.part.pm[i];
            c.cons.Volrhou[i] = c.filter.pVol[i] * c.part.rhop[i] * c.part.up[i];
            c.cons.Volrhow[i] = c.filter.pVol[i] * c.part.rhop[i] * c.part.wp[i];
            c.cons.TotalE[i] = c.part.rhop[i]
                * (c.part.TEp[i]
                    + 0.5 * (c.part.up[i] * c.part.up[i] + c.part.wp[i] * c.part.wp[i]));
            c.cons.VolTotalE[i] = c.filter.pVol[i] * c.cons.TotalE[i];
        }
    }

    /// NORMALS.init of the repulsive-force boundary (iBC = 1).
    fn read_normals(&mut self, name: &str) -> Result<()> {
        let mut r = self.open_input(name)?;
        for i in 1..=self.c.phys.nb as usize {
            let c = &mut self.c;
            let [a, b, cc, d] = &mut c.bp.iBP_Pointer_Info[i];
            let [e, f] = &mut c.bp.BP_xz_Data[i];
            r.read(
                &mut [
                    Slot::R4(&mut c.bp.xnb[i]),
                    Slot::R4(&mut c.bp.znb[i]),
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
                let n = c.bp.iBP_Pointer_Info[i][k];
                if n < 1 || n > c.phys.np {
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
        c.bp.nstart = c.phys.nbp1;
        self.updateNormals_2D(1, self.c.phys.nb);
        let c = &mut self.c;
        c.bp.two_alpha_h = 2.0 * 1.3;
        c.bp.rNum_h = 3.0 * c.kern.h;
        c.bp.one_over_rNum_h = 1.0 / c.bp.rNum_h;
        c.bp.one_over_r_ij_dot_n = 1.3 / c.kern.h;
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
        r.read(&mut [Slot::I(&mut c.moving.iopt_gate)], "iopt_gate")?;
        if c.moving.iopt_gate == 1 {
            r.read(&mut [Slot::I(&mut c.moving.ngate_ini)], "ngate_ini")?;
            r.read(&mut [Slot::I(&mut c.moving.ngate_end)], "ngate_end")?;
            r.read(
                &mut [
                    Slot::R4(&mut c.moving.VXgate),
                    Slot::R4(&mut c.moving.VZgate),
                ],
                "VXgate,VZgate",
            )?;
            r.read(&mut [Slot::R4(&mut c.clock.tgate)], "tgate")?;
            check_range(
                "gate",
                r.line(),
                "ngate_ini..ngate_end",
                c.moving.ngate_ini,
                c.moving.ngate_end,
                c.phys.np,
            )?;
        } else {
            c.moving.ngate_ini = 1;
            c.moving.ngate_end = 0;
        }
        Ok(())
    }

    /// read_moving_objects, the wavemaker file: the paddle's type, particles and motion (and the prescribed motion's table).
    fn read_wavemaker_file(&mut self) -> Result<()> {
        let mut r = crate::inputs::Reader::new(self.open_input("wavemaker")?, File::Wavemaker);
        let c = &mut self.c;
        r.read(
            &mut [Slot::I(&mut c.moving.iopt_wavemaker)],
            "iopt_wavemaker",
        )?;
        if c.moving.iopt_wavemaker == 1 {
            let mut X_PaddleStart = 0f32;
            r.read(&mut [Slot::I(&mut c.moving.i_paddleType)], "i_paddleType")?;
            r.read(
                &mut [Slot::I(&mut c.moving.nwavemaker_ini)],
                "nwavemaker_ini",
            )?;
            r.read(
                &mut [Slot::I(&mut c.moving.nwavemaker_end)],
                "nwavemaker_end",
            )?;
            r.read(
                &mut [Slot::R4(&mut c.moving.X_PaddleCentre)],
                "X_PaddleCentre",
            )?;
            r.read(&mut [Slot::R4(&mut X_PaddleStart)], "X_PaddleStart")?;
            r.read(&mut [Slot::R4(&mut c.moving.paddle_SWL)], "paddle_SWL")?;
            r.read(&mut [Slot::R4(&mut c.moving.flap_length)], "flap_length")?;
            r.read(&mut [Slot::R4(&mut c.moving.stroke)], "stroke")?;
            r.read(&mut [Slot::R4(&mut c.clock.twavemaker)], "twavemaker")?;
            let mut paddle_fileName = String::new();
            r.read(&mut [Slot::S(&mut paddle_fileName)], "paddle_fileName")?;
            let paddle_line = r.line();
            // character(LEN=40): longer names are cut, as in the original.
            let paddle_fileName: String = paddle_fileName.chars().take(40).collect();
            r.read(&mut [Slot::I(&mut c.moving.Nfreq)], "Nfreq")?;
            check_range(
                "wavemaker",
                r.line(),
                "nwavemaker_ini..nwavemaker_end",
                c.moving.nwavemaker_ini,
                c.moving.nwavemaker_end,
                c.phys.np,
            )?;
            let nf = c.moving.Nfreq.max(0) as usize;
            read_wave_components(&mut r, &mut c.moving, nf)?;
            for v in [
                &mut c.moving.A_wavemaker,
                &mut c.moving.Period,
                &mut c.moving.phase,
                &mut c.moving.twinitial,
            ] {
                v.push(0.0);
            }
            for i in 1..=c.phys.nb as usize {
                c.moving.xp_ini[i] = c.part.xp[i].r4();
            }
            c.moving.A_wavemaker[nf + 1] = c.moving.A_wavemaker[nf];
            c.moving.Period[nf + 1] = c.moving.Period[nf];
            c.moving.phase[nf + 1] = 0.0;
            c.moving.twinitial[nf + 1] = 100.0 * c.clock.tmax;
            c.moving.ind_wm = 0;
            c.moving.ind1_wm = 1;

            if c.moving.i_paddleType == 3 {
                self.read_paddle_file(&paddle_fileName, paddle_line)?;
            }
        } else {
            c.moving.nwavemaker_ini = 1;
            c.moving.nwavemaker_end = 0;
        }
        Ok(())
    }

    /// read_moving_objects, Tsunami_Landslide.txt: whether the Raichlen wedge slides, its slope, and its measured motion.
    fn read_wedge_files(&mut self) -> Result<()> {
        let mut r =
            crate::inputs::Reader::new(self.open_input("Tsunami_Landslide.txt")?, File::Wedge);
        let c = &mut self.c;
        r.read(
            &mut [Slot::I(&mut c.moving.iopt_RaichlenWedge)],
            "iopt_RaichlenWedge",
        )?;
        if c.moving.iopt_RaichlenWedge == 1 {
            r.read(&mut [Slot::R4(&mut c.moving.bslope)], "bslope")?;
            let io = &mut self.io;
            io.log(&[Item::S(" ")])?;
            io.log(&[Item::S("-- Opening Raichlen Wedge Input Files --")])?;
            io.log(&[Item::S(" ")])?;
            io.say(&[Item::S(" ")]);
            io.say(&[Item::S("-- Opening Raichlen Wedge Input Files --")]);
            io.say(&[Item::S(" ")]);
            self.read_wedge_file()?;
            let c = &mut self.c;
            for i in c.moving.nbf as usize + 1..=c.phys.nb as usize {
                c.moving.xp_Wedge_initial[i - c.moving.nbf as usize] = c.part.xp[i].r4();
                c.moving.zp_Wedge_initial[i - c.moving.nbf as usize] = c.part.zp[i].r4();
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
            &mut [Slot::I(&mut c.rigid.iopt_FloatingBodies)],
            "iopt_FloatingBodies",
        )?;
        for v in c.rigid.i_FB_Pointer_Info.iter_mut() {
            *v = 0;
        }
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
                for i in i_ini.max(1) as usize..=c.rigid.nb_FB[k].max(0) as usize {
                    c.rigid.i_FB_Pointer_Info[i] = i_num_FB;
                    c.rigid.xp_minus_R0[i] = c.part.xp[i] - c.rigid.Box_XC[k];
                    c.rigid.zp_minus_R0[i] = c.part.zp[i] - c.rigid.Box_ZC[k];
                }
                c.rigid.BodyForce_x = 0.0;
                c.rigid.BodyForce_z = 0.0;
                for v in c.rigid.X_nonFriction.iter_mut() {
                    *v = 0.0;
                }
                for v in c.rigid.Z_nonFriction.iter_mut() {
                    *v = 0.0;
                }
                i_ini = c.rigid.nb_FB[k] + 1;
                num_FB_counter += 1;
                c.rigid.u_parallel_max = c.phys.cs0 * 1.0e-4;
                c.rigid.one_over_u_parallel_max = 1.0 / c.rigid.u_parallel_max;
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
    fn say_floating_body(&mut self, i_num_FB: i32, k: usize) {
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

    /// read_moving_objects, the end: whether anything moves
    /// (iopt_movingObject), logged.
    fn moving_objects_summary(&mut self) -> Result<()> {
        let c = &mut self.c;
        c.moving.iopt_movingObject = if c.moving.iopt_gate == 1
            || c.moving.iopt_wavemaker == 1
            || c.moving.iopt_RaichlenWedge == 1
            || c.rigid.iopt_FloatingBodies == 1
        {
            1
        } else {
            0
        };
        let l = [
            Item::S("Moving Objects:iopt_movingObject "),
            Item::I(c.moving.iopt_movingObject),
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
        c.moving.time_paddle = vec![0.0];
        c.moving.x_paddle = vec![0.0];
        c.moving.u_paddle = vec![0.0];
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
            c.moving.time_paddle.push(t);
            c.moving.x_paddle.push(x);
            c.moving.u_paddle.push(u);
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
        let records = c.moving.time_paddle.len() - 2;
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
        c.moving.n_paddleData = i32::try_from(records).map_err(|_| {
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
        for v in [
            &mut c.moving.time_paddle,
            &mut c.moving.x_paddle,
            &mut c.moving.u_paddle,
        ] {
            if v.len() < 12 {
                v.resize(12, 0.0);
            }
        }
        let io = &mut self.io;
        io.say(&[]);
        io.say(&[Item::S("Sample print-out of prescribed paddle motion")]);
        io.say(&[Item::S("  n_paddleData = "), Item::I(c.moving.n_paddleData)]);
        io.say(&[Item::S(
            "  i,  time_paddle(i),    x_paddle(i),   u_paddle(i)",
        )]);
        for i in 1..=10usize {
            io.say(&[
                Item::I(i as i32),
                Item::R4(c.moving.time_paddle[i]),
                Item::R4(c.moving.x_paddle[i]),
                Item::R4(c.moving.u_paddle[i]),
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
            &mut [Slot::I(&mut c.moving.i_RBend)],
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
        let i_RBend = c.moving.i_RBend;
        self.io.both(&[
            Item::S("Number of time measurements, i_RBend "),
            Item::I(i_RBend),
        ])?;
        let c = &mut self.c;
        // Index 0 is unused: the Fortran arrays start at 1.
        c.moving.RBtime = vec![0.0];
        c.moving.RBxpos = vec![0.0];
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
            c.moving.RBtime.push(t);
            // conversion from cm to m
            c.moving.RBxpos.push(x * 0.01);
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
