//! getdata's domain and cell grid: the container, the fluid's limits, the cells over them and
//! their size against the memory limit (domain_and_cell_grid's steps).

use super::*;

/// domain_and_cell_grid's stop for a grid too large for the memory limit
/// or for the solver's indices, naming the particle that stretches it (the
/// extreme, farther from 0, of the axis with more cells).
pub(super) fn grid_too_large<X: Real>(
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
                crate::solver::limits::human(cells_bytes)
            ),
        ));
    }
    crate::solver::limits::check("IPART", Some(ext_i), cells_bytes, &what)
}

impl<X: Real> Sph<X> {
    /// Domain limits from the particles and the cell grid over them.
    pub(super) fn domain_and_cell_grid(&mut self, dx0: f32) -> Result<()> {
        self.container_limits(dx0)?;
        self.fluid_limits()?;
        self.cell_counts()?;
        self.cell_grid()
    }

    /// domain_and_cell_grid, the container: the limits of the boundary particles (and the periodic container's).
    pub(super) fn container_limits(&mut self, dx0: f32) -> Result<()> {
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
    pub(super) fn fluid_limits(&mut self) -> Result<()> {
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
    pub(super) fn cell_counts(&mut self) -> Result<()> {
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
    pub(super) fn cell_grid(&mut self) -> Result<()> {
        let io = &mut self.io;
        let c = &mut self.c;
        // Before the grid is made (and before ncx*ncz, which can overflow):
        // one far-away particle makes it arbitrarily large.
        let cells = (c.cells.ncx.max(0) as u64) * (c.cells.ncz.max(0) as u64);
        let cells_bytes = cells.saturating_mul(crate::solver::limits::BYTES_PER_CELL);
        let too_many = cells > i32::MAX as u64;
        if too_many || crate::solver::limits::check("", None, cells_bytes, "").is_err() {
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
}
