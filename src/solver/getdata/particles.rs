//! getdata's particles: the restart choice (RESTART), the particle records of IPART or a frame,
//! and the repulsive-force walls' normals.

use super::*;
use crate::solver::calculations::Eos;
use crate::solver::common::{Conservative, Marching};
use crate::solver::parameters::EquationOfState;

/// One record of IPART (or of a restart frame), format 7e16.8: x and z at
/// the positions' precision, then u, w, rho, p and mass, each checked
/// against the table of input values ([`crate::inputs`]).
pub(super) fn particle_record<X: Real>(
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
pub(super) fn restart_fields(line: &str) -> ([f64; 4], bool) {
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

/// The restart logic of getdata: which particle file and which
/// floating-body file to read.
pub(super) fn restart_choice(clock: &mut Clock, io: &mut Io) -> Result<(String, String)> {
    let fresh = |clock: &mut Clock| {
        clock.itime = 0;
        clock.ngrab = 0;
        clock.grab_P = 0.0;
        clock.grab_E = 0.0;
        ("IPART".to_string(), "Floating_Bodies.txt".to_string())
    };
    let r = if clock.i_restartRun >= 1 {
        read_restart_record(clock, io)?;
        if clock.itime > 0 {
            let supp = crate::fortran::edit::im(clock.ngrab, 4, 4);
            let name = format!("PART_{}", supp);
            io.say(&[Item::S(&format!("{:<40}", name))]);
            (name, "Floating_Bodies.RESTART".to_string())
        } else {
            let r = fresh(clock);
            io.say(&[Item::S(&format!("{:<40}", r.0))]);
            r
        }
    } else {
        let r = fresh(clock);
        io.say(&[Item::S(&format!("{:<40}", r.0))]);
        r
    };
    Ok(r)
}

/// restart_choice, the record: RESTART's first line read as the
/// original's (i8,e16.8,i8,e16.8) into itime, time, ngrab and dt, each
/// checked against the table of input values.
pub(super) fn read_restart_record(clock: &mut Clock, io: &Io) -> Result<()> {
    let line = restart_line(io, clock)?;
    let (vals, ok) = restart_fields(&line);
    // Exact: each value came from an i32 or an f32.
    clock.itime = vals[0] as i32;
    clock.time = vals[1] as f32;
    clock.ngrab = vals[2] as i32;
    clock.dt = vals[3] as f32;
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
                clock.i_restartRun
            ),
        ));
    }
    // A time or dt that is no finite number (NaN, Infinity, or a
    // number out of range) would run on into DT and ENERGY as NaN,
    // or end the run at once without a word.
    for (what, v, cols) in [
        ("itime", clock.itime as f64, "1-8"),
        ("time", clock.time as f64, "9-24"),
        ("ngrab", clock.ngrab as f64, "25-32"),
        ("dt", clock.dt as f64, "33-48"),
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
                    clock.i_restartRun
                ),
            )
        })?;
    }
    Ok(())
}

/// RESTART's first line (the restart record), or why there is none.
pub(super) fn restart_line(io: &Io, clock: &Clock) -> Result<String> {
    let p = io.dir.join("RESTART");
    let text = std::fs::read(&p).map_err(|e| {
        Error::file(
            "RESTART",
            format!(
                "i_restartRun = {} but RESTART cannot be read: {}",
                clock.i_restartRun, e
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

impl<X: Real> Sph<X> {
    /// The particle loop of getdata: `(7e16.8)` records, the equation of
    /// state, and the per-algorithm initial copies.
    pub(super) fn read_particles(&mut self, name: &str) -> Result<()> {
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
        let eos = self.opt.eos;
        for i in 1..=np {
            let (pos, rest) = particle_record::<X>(name, i, np, lines[i - 1], &columns)?;
            let c = &mut self.c;
            let (part, march, cells) = (&mut c.part, &mut c.march, &mut c.cells);
            let (filter, cons, phys) = (&mut c.filter, &mut c.cons, &c.phys);
            set_particle(part, march, cells, filter, cons, phys, eos, i, &pos, &rest);
        }
        Ok(())
    }

    /// NORMALS.init of the repulsive-force boundary (iBC = 1).
    pub(super) fn read_normals(&mut self, name: &str) -> Result<()> {
        let mut r = open_input(&self.io, name)?;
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
        let nb = c.phys.nb;
        crate::solver::moving_obj::updateNormals_2D(
            &mut c.bp, &c.part, &c.cells, &c.moving, &c.kern, 1, nb,
        );
        c.bp.two_alpha_h = 2.0 * 1.3;
        c.bp.rNum_h = 3.0 * c.kern.h;
        c.bp.one_over_rNum_h = 1.0 / c.bp.rNum_h;
        c.bp.one_over_r_ij_dot_n = 1.3 / c.kern.h;
        Ok(())
    }
}

/// Particle i's state from its IPART record, and what each time-stepping
/// scheme starts from.
pub(super) fn set_particle<X: Real>(
    part: &mut Particles<X>,
    march: &mut Marching,
    cells: &mut Cells,
    filter: &mut Filters,
    cons: &mut Conservative,
    phys: &Physics,
    eos: EquationOfState,
    i: usize,
    pos: &[X],
    rest: &[f32],
) {
    part.xp[i] = pos[0];
    part.zp[i] = pos[1];
    part.up[i] = rest[0];
    part.wp[i] = rest[1];
    part.rhop[i] = rest[2];
    part.p[i] = rest[3];
    part.pm[i] = rest[4];
    let (pp, cs) = Eos::from_phys(phys, eos).eval(part.rhop[i], part.TEp[i]);
    part.p[i] = pp;
    part.cs[i] = cs;

    if phys.i_algorithm == 2 {
        part.xo[i] = part.xp[i];
        part.zo[i] = part.zp[i];
        part.rhoo[i] = part.rhop[i];
        part.uo[i] = part.up[i];
        part.wo[i] = part.wp[i];
        part.pr[i] = part.p[i] / (part.rhop[i] * part.rhop[i]);
        part.TEo[i] = part.TEp[i];
    } else if phys.i_algorithm == 4 {
        part.udot[i] = 0.0;
        part.wdot[i] = 0.0;
        march.udoto[i] = 0.0;
        march.wdoto[i] = 0.0;
        march.udotm1[i] = 0.0;
        march.wdotm1[i] = 0.0;
        part.rdot[i] = 0.0;
        march.rdoto[i] = 0.0;
        march.rdotm1[i] = 0.0;
    }

    cells.iflag[i] = 1;
    filter.pVol[i] = part.pm[i] / part.rhop[i];

    if cons.iRiemannSolver == 1 {
        cons.Volrho[i] = part.pm[i];
        cons.Volrhou[i] = filter.pVol[i] * part.rhop[i] * part.up[i];
        cons.Volrhow[i] = filter.pVol[i] * part.rhop[i] * part.wp[i];
        cons.TotalE[i] = part.rhop[i]
            * (part.TEp[i] + 0.5 * (part.up[i] * part.up[i] + part.wp[i] * part.wp[i]));
        cons.VolTotalE[i] = filter.pVol[i] * cons.TotalE[i];
    }
}
