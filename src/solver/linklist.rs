//! The cell linked lists: ini_divide_2D, divide_2D, keep_list_2D,
//! recover_list_2D. Cells are 2h squares numbered `ii = icell +
//! (kcell-1)*ncx`; kind 1 holds the boundary particles (fixed ones kept
//! from the start, moving ones re-added each step), kind 2 the fluid.

use super::common::{Cells, Clock, Kern, Particles};
use super::output::Io;
use super::real::Real;
use crate::error::{Error, Result};
use crate::fortran::intrinsics::int32;
use crate::fortran::listwrite::Item;

/// The cell (ii, icell, kcell) divide files particle k in; ii may lie
/// outside 1..=nct (divide's error).
#[inline(always)]
pub fn cell_of<X: Real>(c: &super::common::Common<X>, k: usize) -> (i32, i32, i32) {
    cell_of_parts(&c.part, &c.cells, &c.kern, k)
}

/// [`cell_of`] from the parts it reads.
#[inline(always)]
pub fn cell_of_parts<X: Real>(
    part: &Particles<X>,
    cells: &Cells,
    kern: &Kern,
    k: usize,
) -> (i32, i32, i32) {
    let dx = (part.xp[k] - X::w(cells.xmin)).r4();
    let dz = (part.zp[k] - X::w(cells.zmin)).r4();
    let mut icell = int32(dx * kern.one_over_2h) + 1;
    let kcell = int32(dz * kern.one_over_2h) + 1;
    if cells.i_periodicOBs[0] == 1 && icell > cells.ncx {
        icell = cells.ncx;
    }
    let ii = icell.wrapping_add((kcell.wrapping_sub(1)).wrapping_mul(cells.ncx));
    (ii, icell, kcell)
}

/// Port of ini_divide: empty every cell list of one kind.
pub fn ini_divide(cells: &mut Cells, kind_p: i32) {
    let nct = cells.nct as usize;
    cells.ensure_cells(nct);
    for l in cells.ibox[(kind_p - 1) as usize][1..=nct].iter_mut() {
        l.clear();
    }
}

/// Port of divide: file particles n_start..=n_end (those still in the
/// domain) into the cells of kind `kind_p`.
pub fn divide<X: Real>(
    cells: &mut Cells,
    part: &Particles<X>,
    kern: &Kern,
    clock: &Clock,
    io: &mut Io,
    n_start: i32,
    n_end: i32,
    kind_p: i32,
) -> Result<()> {
    let nct = cells.nct;
    cells.ensure_cells(nct as usize);
    let kp = (kind_p - 1) as usize;
    for k in n_start.max(1)..=n_end {
        let ku = k as usize;
        if cells.iflag[ku] != 0 {
            let (ii, icell, kcell) = cell_of_parts(part, cells, kern, ku);
            if ii < 1 || ii > nct {
                return divide_error(
                    cells, part, clock, io, ii, k, icell, kcell, kind_p, n_start, n_end,
                );
            }
            cells.ibox[kp][ii as usize].push(k as u32);
        }
    }
    Ok(())
}

fn divide_error<X: Real>(
    cells: &Cells,
    part: &Particles<X>,
    clock: &Clock,
    io: &mut Io,
    ii: i32,
    k: i32,
    icell: i32,
    kcell: i32,
    kind_p: i32,
    n_start: i32,
    n_end: i32,
) -> Result<()> {
    let ku = k as usize;
    let ncii = if ii >= 1 && (ii as usize) < cells.ibox[(kind_p - 1) as usize].len() {
        cells.nc(ii, kind_p)
    } else {
        0
    };
    // The original prints 'ii.lt.1' in both branches.
    let lines: Vec<Vec<Item>> = vec![
        vec![Item::S(" ")],
        vec![Item::S("ERROR in divide_2D.f")],
        vec![Item::S("ii.lt.1")],
        vec![Item::S("itime"), Item::I(clock.itime)],
        vec![Item::S("kind_p       "), Item::I(kind_p)],
        vec![Item::S("n_start,n_end "), Item::I(n_start), Item::I(n_end)],
        vec![Item::S("k"), Item::I(k)],
        vec![
            Item::S("xp(k), zp(k)"),
            part.xp[ku].item(),
            part.zp[ku].item(),
        ],
        vec![Item::S("icell, kcell "), Item::I(icell), Item::I(kcell)],
        vec![Item::S("Box ii "), Item::I(ii)],
        vec![Item::S("nc(ii,kind_p)"), Item::I(ncii)],
    ];
    for l in &lines {
        io.log(l)?;
    }
    for l in &lines {
        io.say(l);
    }
    Err(Error::file(
        "IPART",
        format!(
            "particle {} at (x, z) = ({:?}, {:?}) is outside the cell grid (cell {} of 1..{}, \
             icell {}, kcell {}) at step {}",
            k, part.xp[ku], part.zp[ku], ii, cells.nct, icell, kcell, clock.itime
        ),
    ))
}

/// Port of keep_list: remember how many (fixed boundary) particles each
/// kind-1 cell holds.
pub fn keep_list(cells: &mut Cells) {
    let nct = cells.nct as usize;
    cells.ensure_cells(nct);
    for ii in 1..=nct {
        cells.keep_nc[ii] = cells.ibox[0][ii].len() as i32;
    }
}

/// Port of recover_list: cut every kind-1 cell back to the fixed
/// boundary particles, so the moving ones can be filed again.
pub fn recover_list(cells: &mut Cells) {
    let nct = cells.nct as usize;
    cells.ensure_cells(nct);
    for ii in 1..=nct {
        let n = cells.keep_nc[ii] as usize;
        debug_assert!(n <= cells.ibox[0][ii].len());
        cells.ibox[0][ii].truncate(n);
    }
}
