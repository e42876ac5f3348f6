//! The pairs of a sweep in the original's order: the cell grid cut into segments, each segment's
//! cell pairs visited as ac_2D does, and the pairs within the kernel's reach listed.

use super::*;

/// A segment of the sweep: its pairs do not depend on any other segment's,
/// and the segments in order give the whole sweep.
#[derive(Clone, Copy, Debug)]
pub(super) enum Seg {
    /// celij of the cells of rows lz0..=lz1 with their E, N, NW, NE
    /// neighbours.
    Rows { kind_p1: i32, lz0: i32, lz1: i32 },
    /// self of cells j0..=j1.
    Cells { kind_p1: i32, j0: i32, j1: i32 },
    /// The periodic columns.
    Periodic { kind_p1: i32 },
}

/// The segments of a sweep, in order, about `per` pairs' worth of cells
/// each (rows for celij, cells for self).
pub(super) fn segments<X: Real>(c: &Common<X>, chunks: i32) -> Vec<Seg> {
    let mut segs = Vec::new();
    let rows_per = ((c.cells.ncz + chunks - 1) / chunks).max(1);
    let cells_per = ((c.cells.nct + chunks - 1) / chunks).max(1);
    for kind_p1 in 1..=2 {
        let mut lz = 1;
        while lz <= c.cells.ncz {
            let lz1 = (lz + rows_per - 1).min(c.cells.ncz);
            segs.push(Seg::Rows {
                kind_p1,
                lz0: lz,
                lz1,
            });
            lz = lz1 + 1;
        }
        let mut j = 1;
        while j <= c.cells.nct {
            let j1 = (j + cells_per - 1).min(c.cells.nct);
            segs.push(Seg::Cells { kind_p1, j0: j, j1 });
            j = j1 + 1;
        }
        if c.cells.i_periodicOBs[0] == 1 {
            segs.push(Seg::Periodic { kind_p1 });
        }
    }
    segs
}

#[inline(always)]
pub(super) fn nc(ibox: &Ibox, ii: i32, kind: i32) -> usize {
    ibox[(kind - 1) as usize][ii as usize].len()
}

/// One `celij` call (cell j1's particles of kind kind_p1 with those of the
/// neighbour cell j2) or `self` call (j2 == j1, `same`) of the sweep.
#[derive(Clone, Copy, Debug)]
pub(super) struct CellPair {
    pub(super) j1: i32,
    pub(super) j2: i32,
    kind_p1: i32,
    lx2: i32,
    same: bool,
}

/// The cell pairs of segment `seg`, in the original's order.
#[inline(always)]
pub(super) fn visit<X: Real>(c: &Common<X>, seg: Seg, f: &mut impl FnMut(CellPair)) {
    let ibox = &c.cells.ibox;
    let ncx = c.cells.ncx;
    let ncz = c.cells.ncz;
    let mut cp = |j1: i32, j2: i32, kind_p1: i32, lx2: i32, same: bool| {
        f(CellPair {
            j1,
            j2,
            kind_p1,
            lx2,
            same,
        })
    };
    match seg {
        Seg::Rows { kind_p1, lz0, lz1 } => {
            for lz in lz0..=lz1 {
                for lx in 1..=ncx {
                    let j1 = lx + (lz - 1) * ncx;
                    if nc(ibox, j1, kind_p1) == 0 {
                        continue;
                    }
                    let lx2 = lx + 1;
                    if lx2 <= ncx {
                        cp(j1, j1 + 1, kind_p1, lx2, false); // East
                    }
                    if lz < ncz {
                        cp(j1, j1 + ncx, kind_p1, lx2, false); // North
                        if lx2 > 2 {
                            cp(j1, j1 + ncx - 1, kind_p1, lx2, false); // North-West
                        }
                        if lx2 <= ncx {
                            cp(j1, j1 + ncx + 1, kind_p1, lx2, false); // North-East
                        }
                    }
                }
            }
        }
        Seg::Cells { kind_p1, j0, j1 } => {
            for j in j0..=j1 {
                if nc(ibox, j, kind_p1) > 0 {
                    cp(j, j, kind_p1, 0, true);
                }
            }
        }
        Seg::Periodic { kind_p1 } => {
            // Right column: East and North-East through the boundary.
            let lx = ncx;
            let lx2 = lx + 1;
            for lz in 1..=ncz - 1 {
                let j1 = lx + (lz - 1) * ncx;
                cp(j1, j1 + c.clock.ncall11, kind_p1, lx2, false);
                cp(j1, j1 + c.clock.ncall13, kind_p1, lx2, false);
            }
            // Top right corner: East only.
            let j1 = lx + (ncz - 1) * ncx;
            cp(j1, j1 + c.clock.ncall11, kind_p1, lx2, false);
            // Left column: North-West through the boundary.
            let lx = 1;
            let lx2 = lx + 1;
            for lz in 1..=ncz - 1 {
                let j1 = lx + (lz - 1) * ncx;
                cp(j1, j1 + c.clock.ncall12, kind_p1, lx2, false);
            }
        }
    }
}

/// The pairs of cell pair `cp` inside the kernel support, in the original
/// order, as `f(w, pair)`: `w` orders the pairs within the cell pair
/// (kind_p2, then the places of i and j in their cell lists, which hold
/// fewer than 2^31 particles).
///
/// celij: every particle of cell j1 (kind kind_p1) with every particle of
/// cell j2 of the kinds kind_p2_start..=2. self: the pairs inside cell j1,
/// each once (for equal kinds the partner starts past i's place in the
/// list; kind_p1 > kind_p2 gives nothing, as the original starts that loop
/// past nplink_max).
#[inline(always)]
pub(super) fn pairs_of<X: Real>(
    c: &Common<X>,
    kinds: Kinds,
    cp: CellPair,
    f: &mut impl FnMut(u64, Pair<X>),
) {
    let ibox = &c.cells.ibox;
    let kind_p1 = cp.kind_p1;
    for kind_p2 in kinds.kind_p2_start(kind_p1)..=2 {
        let l1 = &ibox[(kind_p1 - 1) as usize][cp.j1 as usize];
        let l2 = &ibox[(kind_p2 - 1) as usize][cp.j2 as usize];
        let wk = (kind_p2 as u64) << 62;
        if cp.same {
            if kind_p1 > kind_p2 {
                continue;
            }
            let mut jj_start = 0usize;
            for (a, &iu) in l1.iter().enumerate() {
                if kind_p1 == kind_p2 {
                    jj_start += 1;
                }
                let i = iu as usize;
                let (xi, zi) = (c.part.xp[i], c.part.zp[i]);
                let jj0 = jj_start.min(l2.len());
                for (b, &ju) in l2[jj0..].iter().enumerate() {
                    let j = ju as usize;
                    let drx = xi - c.part.xp[j];
                    let drz = zi - c.part.zp[j];
                    let w = wk | (a as u64) << 31 | (jj0 + b) as u64;
                    within(c, (w, iu, ju), drx, drz, false, f);
                }
            }
        } else {
            if l2.is_empty() {
                continue;
            }
            for (a, &iu) in l1.iter().enumerate() {
                let i = iu as usize;
                let (xi, zi) = (c.part.xp[i], c.part.zp[i]);
                for (b, &ju) in l2.iter().enumerate() {
                    let j = ju as usize;
                    let mut drx = xi - c.part.xp[j];
                    let drz = zi - c.part.zp[j];
                    periodicityCorrection(c, i, j, &mut drx, cp.lx2);
                    let w = wk | (a as u64) << 31 | b as u64;
                    within(c, (w, iu, ju), drx, drz, true, f);
                }
            }
        }
    }
}

/// The support test of every celij and self routine: r^2 in REAL(4)
/// below (2h)^2 and not a particle with itself; a pair inside is passed on
/// with its key `w`.
#[inline(always)]
pub(super) fn within<X: Real>(
    c: &Common<X>,
    (w, i, j): (u64, u32, u32),
    drx: X,
    drz: X,
    celij: bool,
    f: &mut impl FnMut(u64, Pair<X>),
) {
    let (rr2, inside) = support(c, drx, drz);
    if inside {
        f(
            w,
            Pair {
                i,
                j,
                drx,
                drz,
                rr2,
                celij,
            },
        );
    }
}

/// The pairs of one segment, appended to `out` in the original order.
pub(super) fn enumerate<X: Real>(c: &Common<X>, kinds: Kinds, seg: Seg, out: &mut Vec<Pair<X>>) {
    visit(c, seg, &mut |cp| {
        pairs_of(c, kinds, cp, &mut |_, pr| out.push(pr))
    });
}
