//! getdata's particles: the restart choice (RESTART), the particle records of IPART or a frame,
//! and the repulsive-force walls' normals.

use super::*;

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

impl<X: Real> Sph<X> {
    /// The restart logic of getdata: which particle file and which
    /// floating-body file to read.
    pub(super) fn restart_choice(&mut self) -> Result<(String, String)> {
        let fresh = |c: &mut crate::solver::Common<X>| {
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
    pub(super) fn read_restart_record(&mut self) -> Result<()> {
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
    pub(super) fn restart_line(&self) -> Result<String> {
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
        for i in 1..=np {
            let (pos, rest) = particle_record::<X>(name, i, np, lines[i - 1], &columns)?;
            self.set_particle(i, &pos, &rest);
        }
        Ok(())
    }

    /// Particle i's state from its IPART record, and what each time-stepping
    /// scheme starts from.
    pub(super) fn set_particle(&mut self, i: usize, pos: &[X], rest: &[f32]) {
        let c = &mut self.c;
        c.part.xp[i] = pos[0];
        c.part.zp[i] = pos[1];
        c.part.up[i] = rest[0];
        c.part.wp[i] = rest[1];
        c.part.rhop[i] = rest[2];
        c.part.p[i] = rest[3];
        c.part.pm[i] = rest[4];
        let (pp, cs) = crate::solver::calculations::equation_of_state(
            &self.c,
            self.opt.eos,
            self.c.part.rhop[i],
            self.c.part.TEp[i],
        );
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
    pub(super) fn read_normals(&mut self, name: &str) -> Result<()> {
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
