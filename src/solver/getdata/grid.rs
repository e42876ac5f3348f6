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
        let (c, io) = (&mut self.c, &mut self.io);
        container_limits(&mut c.cells, &c.part, &c.phys, io, dx0)?;
        fluid_limits(&mut c.cells, &mut c.kern, &c.part, &c.phys, &c.moving, io)?;
        cell_counts(&mut c.cells, &c.part, &c.phys, &c.kern, io)?;
        cell_grid(&mut c.cells, &mut c.clock, &c.part, &c.phys, &c.kern, io)
    }
}

/// domain_and_cell_grid, the container: the limits of the boundary particles (and the periodic container's).
pub(super) fn container_limits<X: Real>(
    cells: &mut Cells,
    part: &Particles<X>,
    phys: &Physics,
    io: &mut Io,
    dx0: f32,
) -> Result<()> {
    // Domain limits from the boundary particles.
    cells.xmin = part.xp[1].r4();
    cells.xmax = part.xp[1].r4();
    cells.zmin = part.zp[1].r4();
    cells.zmax = part.zp[1].r4();
    for i in 2..=phys.nb as usize {
        if part.xp[i] > X::w(cells.xmax) {
            cells.xmax = part.xp[i].r4();
        }
        if part.xp[i] < X::w(cells.xmin) {
            cells.xmin = part.xp[i].r4();
        }
        if part.zp[i] > X::w(cells.zmax) {
            cells.zmax = part.zp[i].r4();
        }
        if part.zp[i] < X::w(cells.zmin) {
            cells.zmin = part.zp[i].r4();
        }
    }

    cells.xmax_container = cells.xmax;
    cells.xmin_container = cells.xmin;
    cells.zmin_container = cells.zmin;

    if cells.i_periodicOBs[0] == 1 {
        cells.xmax_container = cells.xmax + cells.vnorm_mass * dx0;
    }
    cells.xmax_container_double = cells.xmax_container as f64;
    cells.xmin_container_double = cells.xmin_container as f64;

    let l1 = [
        Item::S("xmin_container, xmax_container = "),
        Item::R4(cells.xmin_container),
        Item::R4(cells.xmax_container),
    ];
    let l2 = [Item::S("zmin_container = "), Item::R4(cells.zmin)];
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
pub(super) fn fluid_limits<X: Real>(
    cells: &mut Cells,
    kern: &mut Kern,
    part: &Particles<X>,
    phys: &Physics,
    moving: &Moving,
    io: &mut Io,
) -> Result<()> {
    for i in phys.nbp1 as usize..=phys.np as usize {
        if part.xp[i] > X::w(cells.xmax) {
            cells.xmax = part.xp[i].r4();
        }
        if part.xp[i] < X::w(cells.xmin) {
            cells.xmin = part.xp[i].r4();
        }
        if part.zp[i] > X::w(cells.zmax) {
            cells.zmax = part.zp[i].r4();
        }
        if part.zp[i] < X::w(cells.zmin) {
            cells.zmin = part.zp[i].r4();
        }
    }

    if cells.i_periodicOBs[0] != 1 {
        cells.xmax += 0.1 * kern.h;
    }
    cells.xmin -= 0.1 * kern.h;
    cells.zmax += 0.1 * kern.h;
    cells.zmin -= 0.1 * kern.h;

    if moving.iopt_wavemaker == 1 && moving.i_paddleType == 2 {
        io.say(&[Item::S("Correcting xmin for paddle ")]);
        io.say(&[Item::S("Current xmin   = "), Item::R4(cells.xmin)]);
        io.say(&[
            Item::S("X_PaddleCentre = "),
            Item::R4(moving.X_PaddleCentre),
        ]);
        io.say(&[Item::S("stroke         = "), Item::R4(moving.stroke)]);
        io.say(&[]);
        let xmin_check = moving.X_PaddleCentre - 1.5 * moving.stroke;
        if xmin_check < cells.xmin {
            cells.xmin = xmin_check;
        }
    }

    cells.zmax_ini = cells.zmax;
    cells.xtrash = 2.0 * cells.xmax;
    cells.ztrash = 0.0;

    kern.one_over_h = 1.0 / kern.h;
    kern.one_over_2h = 1.0 / (2.0 * kern.h);
    Ok(())
}

/// domain_and_cell_grid, the cell counts (corrected for X-periodicity), after refusing a particle too far away to count cells for.
pub(super) fn cell_counts<X: Real>(
    cells: &mut Cells,
    part: &Particles<X>,
    phys: &Physics,
    kern: &Kern,
    io: &mut Io,
) -> Result<()> {
    // A particle far away (x = 1e30) makes the cell counts overflow an
    // integer before any estimate can be made: refuse it here, naming it.
    let span_x = (cells.xmax as f64 - cells.xmin as f64) * kern.one_over_2h as f64;
    let span_z = (cells.zmax as f64 - cells.zmin as f64) * kern.one_over_2h as f64;
    let fits = |s: f64| s.is_finite() && s < 1e9;
    if !(fits(span_x) && fits(span_z)) {
        let (axis, far) = if fits(span_z) {
            ("x", &part.xp)
        } else {
            ("z", &part.zp)
        };
        let i = (1..=phys.np as usize)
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
                2.0 * kern.h
            ),
        ));
    }
    cells.ncx = int32((cells.xmax - cells.xmin) * kern.one_over_2h) + 1;
    cells.ncz = int32((cells.zmax - cells.zmin) * kern.one_over_2h) + 1;

    cells.zcontrol = cells.zmin + ((cells.ncz * 2) as f32) * kern.h;
    io.log(&[
        Item::S("zcontrol "),
        Item::R4(cells.zcontrol),
        Item::R4(cells.zmax_ini),
    ])?;

    if cells.i_periodicOBs[0] == 1 {
        let ncx_min = int32((cells.xmax_container - cells.xmin) * kern.one_over_2h);
        if cells.ncx > ncx_min {
            cells.ncx = ncx_min;
        }
        io.log(&[Item::S("Corrected ncx for X-Periodicity")])?;
        io.say(&[Item::S("Corrected ncx for X-Periodicity")]);
        io.say(&[
            Item::S("ncx, ncx_min"),
            Item::I(cells.ncx),
            Item::I(ncx_min),
        ]);
        io.say(&[
            Item::S("xmin, xmax_container"),
            Item::R4(cells.xmin),
            Item::R4(cells.xmax_container),
        ]);
        io.say(&[
            Item::S("xmin_container_double, xmax_container_double "),
            Item::R8(cells.xmin_container_double),
            Item::R8(cells.xmax_container_double),
        ]);
    }
    Ok(())
}

/// domain_and_cell_grid, the grid: its size against the memory limit, then its constants and cells.
pub(super) fn cell_grid<X: Real>(
    cells: &mut Cells,
    clock: &mut Clock,
    part: &Particles<X>,
    phys: &Physics,
    kern: &Kern,
    io: &mut Io,
) -> Result<()> {
    // Before the grid is made (and before ncx*ncz, which can overflow):
    // one far-away particle makes it arbitrarily large.
    let n_cells = (cells.ncx.max(0) as u64) * (cells.ncz.max(0) as u64);
    let cells_bytes = n_cells.saturating_mul(crate::solver::limits::BYTES_PER_CELL);
    let too_many = n_cells > i32::MAX as u64;
    if too_many || crate::solver::limits::check("", None, cells_bytes, "").is_err() {
        return grid_too_large(part, cells, phys, kern, cells_bytes);
    }
    cells.nct = cells.ncx * cells.ncz;
    if cells.ncx < 1 || cells.ncz < 1 {
        return Err(Error::file(
            "IPART",
            format!(
                "the particles span no cell (ncx = {}, ncz = {}): check the positions and h",
                cells.ncx, cells.ncz
            ),
        ));
    }
    cells.ncz_ini = cells.ncz;
    cells.nct_ini = cells.nct;

    io.log(&[
        Item::S("xmin, xmax = "),
        Item::R4(cells.xmin),
        Item::R4(cells.xmax),
    ])?;
    io.log(&[
        Item::S("zmin, zmax = "),
        Item::R4(cells.zmin),
        Item::R4(cells.zmax),
    ])?;
    io.log(&[
        Item::S("ncx/z    = "),
        Item::I(cells.ncx),
        Item::I(cells.ncz),
    ])?;
    io.log(&[Item::S("nct= "), Item::I(cells.nct)])?;

    clock.ncall11 = 1 - cells.ncx;
    clock.ncall12 = cells.ncx - 1 + cells.ncx;
    clock.ncall13 = cells.ncx + 1 - cells.ncx;

    let nct = cells.nct as usize;
    cells.ensure_cells(nct);
    Ok(())
}
