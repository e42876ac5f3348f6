//! The cell linked lists: ini_divide_2D, divide_2D, keep_list_2D,
//! recover_list_2D. Cells are 2h squares numbered `ii = icell +
//! (kcell-1)*ncx`; kind 1 holds the boundary particles (fixed ones kept
//! from the start, moving ones re-added each step), kind 2 the fluid.

use super::real::Real;
use super::Sph;
use crate::error::{Error, Result};
use crate::fortran::intrinsics::int32;
use crate::fortran::listwrite::Item;

/// The cell (ii, icell, kcell) divide files particle k in; ii may lie
/// outside 1..=nct (divide's error).
#[inline(always)]
pub fn cell_of<X: Real>(c: &super::common::Common<X>, k: usize) -> (i32, i32, i32) {
    let dx = (c.part.xp[k] - X::w(c.cells.xmin)).r4();
    let dz = (c.part.zp[k] - X::w(c.cells.zmin)).r4();
    let mut icell = int32(dx * c.kern.one_over_2h) + 1;
    let kcell = int32(dz * c.kern.one_over_2h) + 1;
    if c.cells.i_periodicOBs[0] == 1 && icell > c.cells.ncx {
        icell = c.cells.ncx;
    }
    let ii = icell.wrapping_add((kcell.wrapping_sub(1)).wrapping_mul(c.cells.ncx));
    (ii, icell, kcell)
}

impl<X: Real> Sph<X> {
    /// Port of ini_divide: empty every cell list of one kind.
    pub fn ini_divide(&mut self, kind_p: i32) {
        let nct = self.c.cells.nct as usize;
        self.c.ensure_cells(nct);
        for l in self.c.cells.ibox[(kind_p - 1) as usize][1..=nct].iter_mut() {
            l.clear();
        }
    }

    /// Port of divide: file particles n_start..=n_end (those still in the
    /// domain) into the cells of kind `kind_p`.
    pub fn divide(&mut self, n_start: i32, n_end: i32, kind_p: i32) -> Result<()> {
        let nct = self.c.cells.nct;
        self.c.ensure_cells(nct as usize);
        let c = &mut self.c;
        let kp = (kind_p - 1) as usize;
        for k in n_start.max(1)..=n_end {
            let ku = k as usize;
            if c.cells.iflag[ku] != 0 {
                let (ii, icell, kcell) = cell_of(c, ku);
                if ii < 1 || ii > nct {
                    return self.divide_error(ii, k, icell, kcell, kind_p, n_start, n_end);
                }
                c.cells.ibox[kp][ii as usize].push(k as u32);
            }
        }
        Ok(())
    }

    fn divide_error(
        &mut self,
        ii: i32,
        k: i32,
        icell: i32,
        kcell: i32,
        kind_p: i32,
        n_start: i32,
        n_end: i32,
    ) -> Result<()> {
        let c = &self.c;
        let ku = k as usize;
        let ncii = if ii >= 1 && (ii as usize) < c.cells.ibox[(kind_p - 1) as usize].len() {
            c.nc(ii, kind_p)
        } else {
            0
        };
        // The original prints 'ii.lt.1' in both branches.
        let lines: Vec<Vec<Item>> = vec![
            vec![Item::S(" ")],
            vec![Item::S("ERROR in divide_2D.f")],
            vec![Item::S("ii.lt.1")],
            vec![Item::S("itime"), Item::I(c.clock.itime)],
            vec![Item::S("kind_p       "), Item::I(kind_p)],
            vec![Item::S("n_start,n_end "), Item::I(n_start), Item::I(n_end)],
            vec![Item::S("k"), Item::I(k)],
            vec![
                Item::S("xp(k), zp(k)"),
                c.part.xp[ku].item(),
                c.part.zp[ku].item(),
            ],
            vec![Item::S("icell, kcell "), Item::I(icell), Item::I(kcell)],
            vec![Item::S("Box ii "), Item::I(ii)],
            vec![Item::S("nc(ii,kind_p)"), Item::I(ncii)],
        ];
        for l in &lines {
            self.io.log(l)?;
        }
        for l in &lines {
            self.io.say(l);
        }
        let c = &self.c;
        Err(Error::file(
            "IPART",
            format!(
                "particle {} at (x, z) = ({:?}, {:?}) is outside the cell grid (cell {} of 1..{}, \
                 icell {}, kcell {}) at step {}",
                k, c.part.xp[ku], c.part.zp[ku], ii, c.cells.nct, icell, kcell, c.clock.itime
            ),
        ))
    }

    /// Port of keep_list: remember how many (fixed boundary) particles each
    /// kind-1 cell holds.
    pub fn keep_list(&mut self) {
        let nct = self.c.cells.nct as usize;
        self.c.ensure_cells(nct);
        for ii in 1..=nct {
            self.c.cells.keep_nc[ii] = self.c.cells.ibox[0][ii].len() as i32;
        }
    }

    /// Port of recover_list: cut every kind-1 cell back to the fixed
    /// boundary particles, so the moving ones can be filed again.
    pub fn recover_list(&mut self) {
        let nct = self.c.cells.nct as usize;
        self.c.ensure_cells(nct);
        let c = &mut self.c;
        for ii in 1..=nct {
            let n = c.cells.keep_nc[ii] as usize;
            debug_assert!(n <= c.cells.ibox[0][ii].len());
            c.cells.ibox[0][ii].truncate(n);
        }
    }
}
