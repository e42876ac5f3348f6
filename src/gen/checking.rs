//! Checking: port of position_check, divide_dr_check, ac_dr_check, celij, self and periodicityCheck.
//!
//! The generator sorts every particle into a grid of 2h cells (the
//! /posCheck/ COMMON) and compares each pair of nearby particles; pairs that
//! sit closer than a tenth of the spacing are reported on the screen. The
//! original had fixed limits on the number of cells and particles per cell;
//! here the cell tables grow as needed, so those limits (and their errors)
//! are gone.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::error::{Error, Result};
use crate::fortran::intrinsics::int32;
use crate::fortran::Item;

impl Gen {
    /// Port of position_check.
    pub fn position_check(&mut self, dx: f64, dz: f64) -> Result<()> {
        // REAL(4) thresholds from a REAL(4) literal times the double spacing.
        let dx_thresh = ((0.10f32 as f64) * dx) as f32;
        let dz_thresh = ((0.10f32 as f64) * dz) as f32;

        let h = self.c.phys.h;
        self.c.check.one_over_2h = 1.0f32 / (2.0f32 * h);

        self.c.check.xGC_min = 0.0f32 - 4.0f32 * h;
        let xGC_max = self.c.domain.vlx;
        self.c.check.zGC_min = 0.0f32 - 4.0f32 * h;
        let zGC_max = self.c.domain.vlz;

        // (wrapping: a tiny h sends the conversion out of range, refused below)
        self.c.check.ncx =
            int32((xGC_max - self.c.check.xGC_min) * self.c.check.one_over_2h).wrapping_add(1);
        self.c.check.ncz =
            int32((zGC_max - self.c.check.zGC_min) * self.c.check.one_over_2h).wrapping_add(1);

        self.c.check.nsheet = self.c.check.ncx.wrapping_mul(self.c.check.ncz);
        let nct = self.c.check.nsheet;
        let (ncx, ncz) = (self.c.check.ncx, self.c.check.ncz);
        let cells = ncx as i64 * ncz as i64;
        if ncx >= 1 && ncz >= 1 {
            // a grid the cell offsets below cannot address, or that memory
            // cannot hold: h far too small for the tank (an h coefficient of
            // 1e-30 makes ncx overflow)
            let bytes = cells as u64 * crate::solver::limits::BYTES_PER_CELL;
            let over = crate::solver::limits::limit()
                .ok()
                .flatten()
                .filter(|&(lim, _)| bytes > lim);
            if cells > (i32::MAX / 2) as i64 || over.is_some() {
                return Err(Error::file(
                    self.inp.name(),
                    format!(
                        "the particle check's grid of 2h cells would have {} cells (ncx = {}, \
                         ncz = {}; vlx = {}, vlz = {}, h = {}), more than {}: h is too small \
                         for the tank",
                        cells,
                        ncx,
                        ncz,
                        self.c.domain.vlx,
                        self.c.domain.vlz,
                        h,
                        match over {
                            Some((lim, whose)) => format!(
                                "{} of memory allows ({})",
                                crate::solver::limits::human(lim),
                                whose
                            ),
                            None => "the cell offsets can address".to_string(),
                        }
                    ),
                ));
            }
        }
        if nct < 1 || ncx < 1 || ncz < 1 {
            return Err(Error::file(
                self.inp.name(),
                format!(
                    "the tank leaves the particle check no cells (ncx = {}, ncz = {}; vlx = {}, vlz = {}, h = {})",
                    self.c.check.ncx, self.c.check.ncz, self.c.domain.vlx, self.c.domain.vlz, h
                ),
            ));
        }
        // `nc = 0` clears the whole table; it grows later if a particle
        // falls outside the grid.
        let ncells = nct as usize + 1;
        self.c.check.nc.clear();
        self.c.check.nc.resize(ncells, 0);
        self.c.check.ibox.clear();
        self.c.check.ibox.resize(ncells, Vec::new());

        let (ncx, nsheet) = (self.c.check.ncx, self.c.check.nsheet);
        self.c.check.ncall1 = -ncx + 1;
        self.c.check.ncall2 = ncx + 1;
        self.c.check.ncall3 = -nsheet + 1;
        self.c.check.ncall4 = nsheet + 1;
        self.c.check.ncall5 = nsheet + ncx;
        self.c.check.ncall6 = -nsheet + ncx + 1;
        self.c.check.ncall7 = self.c.check.ncall5 + 1;
        self.c.check.ncall8 = nsheet - ncx;
        self.c.check.ncall9 = -nsheet - ncx + 1;
        self.c.check.ncall10 = self.c.check.ncall8 + 1;

        self.say(&[]);
        self.say_str("-- Checking particles initial Positions --");
        self.say(&[Item::S("dx, dz "), Item::R8(dx), Item::R8(dz)]);
        self.say(&[Item::S("dx_thresh "), Item::R4(dx_thresh)]);
        self.say(&[Item::S("dz_thresh "), Item::R4(dz_thresh)]);
        self.say(&[
            Item::S("ncx, ncz "),
            Item::I(self.c.check.ncx),
            Item::I(self.c.check.ncz),
        ]);

        let np = self.c.domain.np;
        self.divide_dr_check(1, np)?;
        self.ac_dr_check(dx_thresh, dz_thresh);

        self.say_str("--> Particle Positions Okay");
        self.say(&[]);
        Ok(())
    }

    /// Port of divide_dr_check.
    pub fn divide_dr_check(&mut self, n_start: i32, n_end: i32) -> Result<()> {
        for k in n_start..=n_end {
            let ku = k as usize;
            // Offsets from the grid origin are REAL(4) variables.
            let dxp = (self.c.part.xp[ku] - self.c.check.xGC_min as f64) as f32;
            let dzp = (self.c.part.zp[ku] - self.c.check.zGC_min as f64) as f32;

            let icell = int32(dxp * self.c.check.one_over_2h) + 1;
            let kcell = int32(dzp * self.c.check.one_over_2h) + 1;

            let ii = icell.wrapping_add((kcell.wrapping_sub(1)).wrapping_mul(self.c.check.ncx));

            if ii < 1 {
                self.say(&[]);
                self.say_str("ERROR in divide_2D.f");
                self.say_str("ii.lt.1");
                self.say(&[Item::S("n_start,n_end "), Item::I(n_start), Item::I(n_end)]);
                self.say(&[Item::S("k"), Item::I(k)]);
                let (x, z) = (self.c.part.xp[ku], self.c.part.zp[ku]);
                self.say(&[Item::S("xp(k) , zp(k)  "), Item::R8(x), Item::R8(z)]);
                let (a, b) = (self.c.domain.xb_min, self.c.domain.zb_min);
                self.say(&[Item::S("xb_min, zb_min "), Item::R4(a), Item::R4(b)]);
                self.say(&[Item::S("dxp, dzp "), Item::R4(dxp), Item::R4(dzp)]);
                let o = self.c.check.one_over_2h;
                self.say(&[Item::S("one_over_2h  "), Item::R4(o)]);
                self.say(&[Item::S("icell, kcell "), Item::I(icell), Item::I(kcell)]);
                self.say(&[Item::S("Box ii "), Item::I(ii)]);
                // The original stops here too. A floor or beach that
                // descends from x = 0 is the usual cause: name its line.
                if let Some((line, what, deg)) = self.slope_read.filter(|s| s.2 < 0.0) {
                    return Err(Error::at(
                        self.inp.name(),
                        line,
                        format!(
                            "{} = {} takes the bottom below the tank: particle {} lands at \
                             (x, z) = ({}, {}), under the lowest level the particle check covers \
                             (z = {}); a slope that descends from x = 0 does not fit the tank \
                             (the original stops here too)",
                            what, deg, k, x as f32, z as f32, self.c.check.zGC_min
                        ),
                    ));
                }
                return Err(Error::file(
                    self.inp.name(),
                    format!(
                        "the generated particle {} at (x, z) = ({}, {}) lies below or left of the \
                         tank (the particle check covers x >= {}, z >= {}); the original stops here too",
                        k, x as f32, z as f32, self.c.check.xGC_min, self.c.check.zGC_min
                    ),
                ));
            }

            let iiu = ii as usize;
            if iiu >= self.c.check.nc.len() {
                // A particle beyond vlx/vlz: the original stored it past
                // the grid, where no check ever looks.
                self.c.check.nc.resize(iiu + 1, 0);
                self.c.check.ibox.resize(iiu + 1, Vec::new());
            }
            self.c.check.nc[iiu] += 1;
            let n = self.c.check.nc[iiu] as usize;
            let cell = &mut self.c.check.ibox[iiu];
            if cell.len() <= n {
                cell.resize(n + 1, 0);
            }
            cell[n] = k;
        }
        Ok(())
    }

    /// Port of ac_dr_check.
    pub fn ac_dr_check(&mut self, dx_thresh: f32, dz_thresh: f32) {
        let ncx = self.c.check.ncx;
        let ncz = self.c.check.ncz;
        let nsheet = self.c.check.nsheet;
        let ncall1 = self.c.check.ncall1;
        let ncall2 = self.c.check.ncall2;
        let perx = self.c.domain.i_periodicOBs[1] == 1;
        let perz = self.c.domain.i_periodicOBs[3] == 1;

        let ncx_start = 1;
        let ncx_finish = ncx;
        let ncz_start = 1;
        let ncz_finish = ncz;

        for lz in ncz_start..=ncz_finish {
            for lx in ncx_start..=ncx_finish {
                let j1 = lx + (lz - 1) * ncx;
                if self.c.check.nc[j1 as usize] > 0 {
                    let lx2 = lx + 1;
                    let lz2 = lz + 1;

                    // East
                    if lx2 <= ncx {
                        self.celij(j1, j1 + 1, dx_thresh, dz_thresh);
                    }
                    // North, then North-East
                    if lz2 <= ncz {
                        self.celij(j1, j1 + ncx, dx_thresh, dz_thresh);
                        if lx2 <= ncx {
                            self.celij(j1, j1 + ncall2, dx_thresh, dz_thresh);
                        }
                    }
                    // South-East
                    if lx2 <= ncx && lz2 > 2 {
                        self.celij(j1, j1 + ncall1, dx_thresh, dz_thresh);
                    }

                    // Periodic in X: the last column also sees the first.
                    if perx && lx == ncx {
                        self.celij(j1, j1 + 1 - ncx, dx_thresh, dz_thresh);
                        if lz2 <= ncz {
                            self.celij(j1, j1 + ncall2 - ncx, dx_thresh, dz_thresh);
                        }
                        if lz2 > 2 {
                            self.celij(j1, j1 + ncall1 - ncx, dx_thresh, dz_thresh);
                        }
                        if perz {
                            if lz == ncz {
                                self.celij(j1, j1 + ncall2 - ncx - nsheet, dx_thresh, dz_thresh);
                            } else if lz == 1 {
                                self.celij(j1, j1 + ncall1 - ncx + nsheet, dx_thresh, dz_thresh);
                            }
                        }
                    }
                    // Periodic in Z: the top row also sees the bottom row.
                    if perz {
                        if lz == ncz {
                            self.celij(j1, j1 + ncx - nsheet, dx_thresh, dz_thresh);
                            if lx2 <= ncx {
                                self.celij(j1, j1 + ncall2 - nsheet, dx_thresh, dz_thresh);
                            }
                        }
                        if lz2 == 2 && lx2 <= ncx {
                            self.celij(j1, j1 + ncall1 + nsheet, dx_thresh, dz_thresh);
                        }
                    }
                }
            }
        }

        // Pairs inside one cell, column by column.
        for j1x in ncx_start..=ncx_finish {
            for j1z in ncz_start..=ncz_finish {
                let j1 = j1x + (j1z - 1) * ncx;
                if self.c.check.nc[j1 as usize] > 0 {
                    self.self_(j1, dx_thresh, dz_thresh);
                }
            }
        }
    }

    /// Port of celij.
    pub fn celij(&mut self, j1: i32, j2: i32, dx_thresh: f32, dz_thresh: f32) {
        let n1 = self.c.check.nc[j1 as usize] as usize;
        let n2 = self.c.check.nc[j2 as usize] as usize;
        for ii in 1..=n1 {
            let i = self.c.check.ibox[j1 as usize][ii];
            for jj in 1..=n2 {
                let j = self.c.check.ibox[j2 as usize][jj];
                self.dr_check_pair(i, j, dx_thresh, dz_thresh);
            }
        }
    }

    /// Port of self (named `self_` because `self` is a Rust keyword).
    pub fn self_(&mut self, j1: i32, dx_thresh: f32, dz_thresh: f32) {
        let n1 = self.c.check.nc[j1 as usize] as usize;
        let mut jj_start = 1;
        for ii in 1..=n1 {
            let i = self.c.check.ibox[j1 as usize][ii];
            jj_start += 1;
            for jj in jj_start..=n1 {
                let j = self.c.check.ibox[j1 as usize][jj];
                self.dr_check_pair(i, j, dx_thresh, dz_thresh);
            }
        }
    }

    /// The pair test shared by celij and self (the original repeats it in
    /// both): warn when both separations are under the thresholds.
    fn dr_check_pair(&mut self, i: i32, j: i32, dx_thresh: f32, dz_thresh: f32) {
        let (iu, ju) = (i as usize, j as usize);
        // drx, drz are REAL(4) variables.
        let drx = (self.c.part.xp[iu] - self.c.part.xp[ju]) as f32;
        let drz = (self.c.part.zp[iu] - self.c.part.zp[ju]) as f32;
        let delta_x = drx.abs();
        let delta_z = drz.abs();
        if delta_x < dx_thresh && delta_z < dz_thresh {
            let (xi, zi, zj) = (self.c.part.xp[iu], self.c.part.zp[iu], self.c.part.zp[ju]);
            self.say(&[]);
            self.say_str("WARNING: The following Particles are closer");
            self.say(&[
                Item::S("than dx_thresh or dz_thresh"),
                Item::I(i),
                Item::I(j),
            ]);
            self.say(&[Item::S("xp(i), zp(i) "), Item::R8(xi), Item::R8(zi)]);
            // The original labels this line xp(j) but prints xp(i).
            self.say(&[Item::S("xp(j), zp(j) "), Item::R8(xi), Item::R8(zj)]);
            if delta_x < 0.1f32 * dx_thresh && delta_z < 0.1f32 * dz_thresh {
                let nb = self.c.domain.nb;
                let iBC = self.c.normals.iBC;
                if (iBC == 1 && (i > nb || j > nb)) || iBC == 2 {
                    self.say_str("Particles are too close and will cause code");
                    self.say_str("code to crash");
                    // The original's stop here is commented out: carry on.
                }
            }
        }
    }

    /// Port of periodicityCheck: wraps the separations across periodic
    /// boundaries. All arguments are REAL(4); the three separations are
    /// changed in place as the Fortran dummies are. (The generator itself
    /// never calls it.)
    pub fn periodicityCheck(
        &mut self,
        drxp: &mut f32,
        dryp: &mut f32,
        drzp: &mut f32,
        xp_i: f32,
        xp_other: f32,
        yp_i: f32,
        yp_other: f32,
        zp_i: f32,
        zp_other: f32,
    ) {
        let h = self.c.phys.h;
        let c = &self.c;
        if c.domain.i_periodicOBs[1] == 1 {
            if *drxp > 6.0f32 * h {
                let dxpb1 = ((c.domain.xb_max + c.domain.dpx) as f64) - (xp_other as f64);
                let dxpb2 = (xp_i as f64) - (c.domain.xb_min as f64);
                *drxp = -((dxpb1 + dxpb2) as f32);
            } else if *drxp < -6.0f32 * h {
                let dxpb1 = ((c.domain.xb_max + c.domain.dpx) as f64) - (xp_i as f64);
                let dxpb2 = (xp_other as f64) - (c.domain.xb_min as f64);
                *drxp = (dxpb1 + dxpb2) as f32;
            }
        }
        if c.domain.i_periodicOBs[2] == 1 {
            if *dryp > 6.0f32 * h {
                let dypb1 = ((c.domain.yb_max + c.domain.dpy) as f64) - (yp_other as f64);
                let dypb2 = (yp_i as f64) - (c.domain.yb_min as f64);
                *dryp = -((dypb1 + dypb2) as f32);
            } else if *dryp < -6.0f32 * h {
                let dypb1 = ((c.domain.yb_max + c.domain.dpy) as f64) - (yp_i as f64);
                let dypb2 = (yp_other as f64) - (c.domain.yb_min as f64);
                *dryp = (dypb1 + dypb2) as f32;
            }
        }
        if c.domain.i_periodicOBs[3] == 1 {
            if *drzp > 6.0f32 * h {
                let dzpb1 = ((c.domain.zb_max + c.domain.dpz) as f64) - (zp_other as f64);
                let dzpb2 = (zp_i as f64) - (c.domain.zb_min as f64);
                *drzp = -((dzpb1 + dzpb2) as f32);
            } else if *drzp < -6.0f32 * h {
                let dzpb1 = ((c.domain.zb_max + c.domain.dpz) as f64) - (zp_i as f64);
                let dzpb2 = (zp_other as f64) - (c.domain.zb_min as f64);
                *drzp = (dzpb1 + dzpb2) as f32;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;
    use std::io::Write;
    use std::rc::Rc;

    #[derive(Clone, Default)]
    struct Buf(Rc<RefCell<Vec<u8>>>);
    impl Write for Buf {
        fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
            self.0.borrow_mut().extend_from_slice(b);
            Ok(b.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    fn gen_with(points: &[(f64, f64)], nb: i32, iBC: i32) -> (Gen, Buf) {
        let buf = Buf::default();
        let mut g = Gen::new("case", "", Box::new(buf.clone()), ".");
        g.c.phys.h = 0.92 * (2.0f32 * 0.03 * 0.03).sqrt();
        g.c.domain.vlx = 1.0;
        g.c.domain.vlz = 1.0;
        g.c.domain.np = points.len() as i32;
        g.c.domain.nb = nb;
        g.c.normals.iBC = iBC;
        g.c.ensure_particle(points.len());
        for (k, &(x, z)) in points.iter().enumerate() {
            g.c.part.xp[k + 1] = x;
            g.c.part.zp[k + 1] = z;
        }
        (g, buf)
    }

    fn text(b: &Buf) -> String {
        String::from_utf8(b.0.borrow().clone()).unwrap()
    }

    #[test]
    fn coincident_pair_is_reported_once() {
        // 1 and 3 coincide; 2 is far; 4 is close but not too close to 1.
        let pts = [(0.5, 0.5), (0.8, 0.2), (0.5, 0.5), (0.501, 0.5)];
        let (mut g, buf) = gen_with(&pts, 3, 1);
        g.position_check(0.03, 0.03).unwrap();
        let out = text(&buf);
        assert_eq!(out.matches("WARNING").count(), 3, "{}", out);
        // (1,3) are both boundary particles under iBC 1: no crash warning;
        // 4 is a fluid particle but 1 mm away is not "too close".
        assert!(!out.contains("too close"), "{}", out);
        assert!(out.contains(" than dx_thresh or dz_thresh           1           3\n"));
        assert!(out.contains("\n dx_thresh    3.00000003E-03\n"));
        assert!(out.ends_with(" --> Particle Positions Okay\n\n"));
    }

    #[test]
    fn too_close_with_dalrymple_boundary() {
        let pts = [(0.5, 0.5), (0.5, 0.5)];
        let (mut g, buf) = gen_with(&pts, 2, 2);
        g.position_check(0.03, 0.03).unwrap();
        let out = text(&buf);
        assert!(out.contains(" Particles are too close and will cause code\n code to crash\n"));
    }

    #[test]
    fn particle_left_of_grid_is_an_error() {
        let pts = [(0.5, 0.5), (-1.0, -1.0)];
        let (mut g, _buf) = gen_with(&pts, 0, 2);
        let e = g.position_check(0.03, 0.03).unwrap_err();
        assert!(e.message.contains("particle 2"), "{}", e);
    }
}
