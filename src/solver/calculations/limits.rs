//! Port of check_limits_2D: fluid particles that left the box frozen (or wrapped round when
//! periodic in X), and the cell grid grown upwards with the highest particle.

use super::*;
use crate::solver::common::Marching;

/// check_limits_2D: particle i, out of the box in X, brought in through
/// the other side (periodic in X), the distance out taken in double
/// precision.
pub(super) fn wrap_x<X: Real>(part: &mut Particles<X>, cells: &Cells, i: usize) {
    if part.xp[i] > X::w(cells.xmax_container) {
        let dxp_dble = part.xp[i].dble() - cells.xmax_container_double;
        part.xp[i] = X::w((dxp_dble + cells.xmin_container_double) as f32);
    } else if part.xp[i] < X::w(cells.xmin_container) {
        let dxp_dble = cells.xmin_container_double - part.xp[i].dble();
        part.xp[i] = X::w((cells.xmax_container_double - dxp_dble) as f32);
    }
}

/// check_limits_2D: fluid particle i, lost from the box, flagged off and
/// parked at the trash point at rest.
pub(super) fn freeze_at_trash<X: Real>(
    part: &mut Particles<X>,
    cells: &mut Cells,
    march: &mut Marching,
    i: usize,
) {
    cells.iflag[i] = 0;
    part.xp[i] = X::w(cells.xtrash);
    part.zp[i] = X::w(cells.ztrash);
    part.up[i] = 0.0;
    part.wp[i] = 0.0;
    march.um1[i] = 0.0;
    part.uo[i] = 0.0;
    march.wm1[i] = 0.0;
    part.wo[i] = 0.0;
}

/// check_limits_2D, periodic in X: the moving boundary particles raise zmax
/// too, and wrap round like the fluid.
pub(super) fn periodic_boundary_wrap<X: Real>(
    part: &mut Particles<X>,
    cells: &mut Cells,
    moving: &Moving,
    phys: &Physics,
) {
    for i in moving.nbf as usize + 1..=phys.nb as usize {
        if part.zp[i] > X::w(cells.zmax) {
            cells.zmax = part.zp[i].r4();
        }
        if part.xp[i] > X::w(cells.xmax_container) || part.xp[i] < X::w(cells.xmin_container) {
            wrap_x(part, cells, i);
        }
    }
}

/// check_limits_2D: the cell grid grown upwards in whole cells to cover
/// the highest particle (the new cells empty), or back to its first height.
pub(super) fn grow_grid_upwards<X: Real>(c: &mut Common<X>) -> Result<()> {
    let differ = c.cells.zmax - c.cells.zcontrol;
    if differ > 0.0 {
        let nn = int32(differ * c.kern.one_over_2h) + 1;
        c.cells.zmax = c.cells.zcontrol + c.kern.two_h * (nn as f32);
        c.cells.ncz = int32((c.cells.zmax - c.cells.zmin) * c.kern.one_over_2h) + 1;
        c.cells.nct = c.cells.ncx.wrapping_mul(c.cells.ncz);
        if c.cells.ncz >= 1 && c.cells.nct >= 1 {
            let nct = c.cells.nct as usize;
            grid_fits(c, nct)?;
            c.ensure_cells(nct);
            for i in (c.cells.nct_ini + 1) as usize..=nct {
                c.cells.ibox[0][i].clear();
            }
        }
    } else {
        c.cells.zmax = c.cells.zcontrol;
        c.cells.nct = c.cells.nct_ini;
        c.cells.ncz = c.cells.ncz_ini;
    }
    Ok(())
}

/// Before the cell grid grows to `nct` cells during the run (a particle
/// thrown up raises zmax; the original stops at its fixed nct_max, this port
/// grows the grid): an error, instead of an allocation that aborts the
/// process, where the grid would need more memory than the process may use
/// (see [`crate::solver::limits`]). It names the height reached and the step, and
/// what usually throws particles up. Checked only when the grid grows past
/// what it holds, so a run that does not grow it pays nothing.
pub(super) fn grid_fits<X: Real>(c: &Common<X>, nct: usize) -> Result<()> {
    if c.cells.ibox[0].len() > nct {
        return Ok(());
    }
    let bytes = (nct as u64).saturating_mul(crate::solver::limits::BYTES_PER_CELL);
    crate::solver::limits::check(
        "sph.out",
        None,
        bytes,
        &format!(
            "at step {} (time {:e}) a particle at z = {:e} m grows the cell grid to {} cells, which",
            c.clock.itime, c.clock.time, c.cells.zmax, nct
        ),
    )
    .map_err(|mut e| {
        e.message.push_str(
            ": the run has gone unstable (check the XSPH eps, the time step or CFL number, \
             and h in INDAT)",
        );
        e
    })
}

/// Port of check_limits_2D: fluid particles that left the box are
/// frozen at (xtrash, ztrash) (or wrapped round in X when periodic), and
/// the cell grid grows upwards with the highest particle.
pub fn check_limits_2D<X: Real>(c: &mut Common<X>, io: &mut Io) -> Result<()> {
    c.cells.zmax = 0.0;
    let ncases = fluid_out_of_limits(&mut c.part, &mut c.cells, &mut c.march, &c.phys, io)?;
    if c.cells.i_periodicOBs[0] == 1 {
        periodic_boundary_wrap(&mut c.part, &mut c.cells, &c.moving, &c.phys);
    }
    grow_grid_upwards(c)?;
    if ncases != 0 {
        let t = c.clock.time;
        io.both(&[
            Item::S("Number "),
            Item::I(ncases),
            Item::S(" time"),
            Item::R4(t),
        ])?;
    }
    if ncases >= 100 {
        return Err(Error::file(
            "sph.out",
            format!(
                "{} particles left the domain in one step at time {} (the original stops here)",
                ncases, c.clock.time
            ),
        ));
    }
    if c.cells.ncz < 1 {
        return grid_collapsed(&c.cells, &c.clock, io);
    }
    Ok(())
}

/// check_limits_2D over the fluid particles: the highest one sets zmax;
/// one out of the box wraps round in X (periodic in X, above the
/// bottom) or is reported and frozen at the trash point. The number
/// frozen.
pub(super) fn fluid_out_of_limits<X: Real>(
    part: &mut Particles<X>,
    cells: &mut Cells,
    march: &mut Marching,
    phys: &Physics,
    io: &mut Io,
) -> Result<i32> {
    let mut ncases = 0i32;
    for i in phys.nbp1 as usize..=phys.np as usize {
        if part.zp[i] > X::w(cells.zmax) {
            cells.zmax = part.zp[i].r4();
        }
        if cells.iflag[i] == 1
            && (part.xp[i] > X::w(cells.xmax_container)
                || part.xp[i] < X::w(cells.xmin_container)
                || part.zp[i] < X::w(cells.zmin_container))
        {
            if cells.i_periodicOBs[0] == 1
                && i as i32 > phys.nb
                && part.zp[i] > X::w(cells.zmin_container)
            {
                wrap_x(part, cells, i);
            } else {
                let l = [
                    Item::S("Particle out of limits: "),
                    Item::I(i as i32),
                    Item::S("  last X position: "),
                    part.xp[i].item(),
                    Item::S("  last Z-position: "),
                    part.zp[i].item(),
                ];
                io.both(&l)?;
                ncases += 1;
                freeze_at_trash(part, cells, march, i);
            }
        }
    }
    Ok(ncases)
}

/// check_limits_2D's stop when the cell grid has no row left.
pub(super) fn grid_collapsed(cells: &Cells, clock: &Clock, io: &mut Io) -> Result<()> {
    let lines: Vec<Vec<Item>> = vec![
        vec![Item::S(" ")],
        vec![Item::S("ERROR in check_limits_2D.f")],
        vec![Item::S("nct.gt.nct_max.or.ncz.lt.1")],
        vec![
            Item::S("ncx/z    = "),
            Item::I(cells.ncx),
            Item::I(cells.ncz),
        ],
        vec![Item::S("nct= "), Item::I(cells.nct)],
        vec![Item::S("itime  "), Item::I(clock.itime)],
    ];
    for l in &lines {
        io.log(l)?;
    }
    for l in &lines {
        io.say(l);
    }
    Err(Error::file(
        "sph.out",
        format!(
            "the cell grid collapsed (ncz = {}) at step {}",
            cells.ncz, clock.itime
        ),
    ))
}
