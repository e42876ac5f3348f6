//! BoundaryParticles: port of boundaries_left, boundaries_right, boundaries_bottom.
//!
//! Dalrymple boundaries (iBC = 2) get two staggered layers of fixed fluid
//! particles; repulsive boundaries (iBC = 1) one layer, each particle
//! recording its two neighbours along the wall for the normals.
//!
//! Mixed precision as in the original: `hk` is REAL(4) in the lateral walls
//! and DOUBLE PRECISION in the bottom; `(i-N0)*dx*tan(beta)` is computed in
//! f64 (dx is double) and `j*dy*tan(theta)` in f32.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::fortran::intrinsics::{int64, nint64};
use crate::fortran::Item;

/// `(i-N0)*dx*tan(beta) + j*dy*tan(theta)` in double precision.
fn height(i: i32, N0: i32, dx: f64, beta: f32, j: i32, dy: f32, theta: f32) -> f64 {
    ((i - N0) as f64 * dx) * beta.tan() as f64 + ((j as f32 * dy) * theta.tan()) as f64
}

impl Gen {
    /// Port of boundaries_left: the wall x = x1 (column `N0`).
    pub fn boundaries_left(
        &mut self,
        nn: &mut i32,
        N0: i32,
        N: i32,
        M: i32,
        L: i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
    ) {
        let _ = N;
        self.say(&[Item::S("Left  wall (x = x1) starts at "), Item::I(*nn + 1)]);
        let L_finish = L;
        if self.c.normals.iBC == 2 {
            // inner layer
            let i = N0;
            for j in 0..=M {
                let hk = height(i, N0, dx, beta, j, dy, theta) as f32;
                let Lini = nint64(hk as f64 / dz);
                for k in Lini..=L {
                    self.place_at_rest(nn, i as f64 * dx, j as f32 * dy, k as f64 * dz);
                }
            }
            // outer layer, half a cell outside and below
            for j in 0..=M {
                let i = N0;
                let hk = height(i, N0, dx, beta, j, dy, theta) as f32;
                let Lini = nint64(hk as f64 / dz);
                for k in Lini..=L {
                    self.place_at_rest(
                        nn,
                        (i as f32 - 0.5) as f64 * dx,
                        j as f32 * dy,
                        (k as f32 - 0.5) as f64 * dz,
                    );
                }
            }
        } else if self.c.normals.iBC == 1 {
            let (M_start, M_finish) = (0, M);
            let N_start = 0;
            let i = N_start;
            for j in M_start..=M_finish {
                let hk = height(i, N_start, dx, beta, j, dy, theta) as f32;
                let L_start = nint64(hk as f64 / dz);
                for k in L_start..=L_finish {
                    self.place_at_rest(nn, i as f64 * dx, j as f32 * dy, k as f64 * dz);
                    // the left wall runs downwards: its i-1 neighbour is above
                    let (i_minus1, i_plus1) = if k == L_start {
                        (*nn + 1, *nn)
                    } else if k == L_finish {
                        (*nn, *nn - 1)
                    } else {
                        (*nn + 1, *nn - 1)
                    };
                    self.set_bp_neighbours(*nn, i_minus1, i_plus1);
                }
            }
        }
    }

    /// Port of boundaries_right: the wall x = x2 (column `N`), starting on
    /// the bed height at that column.
    pub fn boundaries_right(
        &mut self,
        nn: &mut i32,
        N0: i32,
        N: i32,
        M: i32,
        L: i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
    ) {
        self.say(&[Item::S("Right wall (x = x2) starts at "), Item::I(*nn + 1)]);
        let L_finish = L;
        let (M_start, M_finish) = (0, M);
        if self.c.normals.iBC == 2 {
            for j in M_start..=M_finish {
                let i = N;
                let hk = height(i, N0, dx, beta, j, dy, theta) as f32;
                let Lini = nint64(hk as f64 / dz);
                for k in Lini..=L {
                    self.place_at_rest(nn, i as f64 * dx, j as f32 * dy, k as f64 * dz);
                }
            }
            for j in M_start..=M_finish {
                let i = N;
                let hk = height(i, N0, dx, beta, j, dy, theta) as f32;
                let Lini = nint64(hk as f64 / dz);
                for k in Lini..=L {
                    self.place_at_rest(
                        nn,
                        (i as f32 + 0.5) as f64 * dx,
                        j as f32 * dy,
                        (k as f32 - 0.5) as f64 * dz,
                    );
                }
            }
        } else if self.c.normals.iBC == 1 {
            let N_start = N0;
            let N_finish = N;
            let i = N_finish;
            for j in M_start..=M_finish {
                let hk = height(i, N_start, dx, beta, j, dy, theta) as f32;
                let L_start = nint64(hk as f64 / dz);
                for k in L_start..=L_finish {
                    self.place_at_rest(nn, i as f64 * dx, j as f32 * dy, k as f64 * dz);
                    let (i_minus1, i_plus1) = if k == L_start {
                        (*nn, *nn + 1)
                    } else if k == L_finish {
                        (*nn - 1, *nn)
                    } else {
                        (*nn - 1, *nn + 1)
                    };
                    self.set_bp_neighbours(*nn, i_minus1, i_plus1);
                }
            }
        }
    }

    /// Port of boundaries_bottom: the bed from column `N0` to `N`, flat or
    /// inclined at `beta`.
    pub fn boundaries_bottom(
        &mut self,
        nn: &mut i32,
        N0: i32,
        N: i32,
        M: i32,
        L: i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
    ) {
        let _ = L;
        if beta > 0.0 {
            self.say(&[
                Item::S("Inclined Plane boundary starts at "),
                Item::I(*nn + 1),
            ]);
        } else {
            self.say(&[
                Item::S("Bottom boundary starts at         "),
                Item::I(*nn + 1),
            ]);
        }
        let (M_start, M_finish) = (0, M);
        if self.c.normals.iBC == 2 {
            let N_start = N0;
            let mut N_finish = N - 1;
            if self.c.domain.i_periodicOBs[1] == 1 {
                N_finish += 1;
            }
            // inner layer; the corner columns belong to the walls
            for i in N_start + 1..=N_finish {
                for j in M_start..=M_finish {
                    let hk = height(i, N0, dx, beta, j, dy, theta);
                    self.place_at_rest(nn, i as f64 * dx, j as f32 * dy, hk);
                }
            }
            if self.c.domain.i_periodicOBs[1] == 1 {
                N_finish -= 1;
            }
            // outer layer
            for i in N_start..=N_finish {
                for j in 0..=M {
                    let hk = height(i, N0, dx, beta, j, dy, theta);
                    self.place_at_rest(
                        nn,
                        (i as f32 + 0.5) as f64 * dx,
                        j as f32 * dy,
                        hk - 0.5f32 as f64 * dz,
                    );
                }
            }
        } else if self.c.normals.iBC == 1 {
            let (N_start, N_finish) = if self.c.domain.i_geometry == 2 {
                if beta > 0.0 {
                    (int64(self.c.domain.vlx1 as f64 / dx) + 1, N)
                } else {
                    (0, int64(self.c.domain.vlx1 as f64 / dx))
                }
            } else {
                (0, N)
            };
            for i in N_start..=N_finish {
                for j in M_start..=M_finish {
                    let hk = height(i, N_start, dx, beta, j, dy, theta);
                    self.place_at_rest(nn, i as f64 * dx, j as f32 * dy, hk);
                    let (i_minus1, i_plus1) = if i == N_start {
                        (*nn, *nn + 1)
                    } else if i == N_finish {
                        (*nn - 1, *nn)
                    } else {
                        (*nn - 1, *nn + 1)
                    };
                    self.set_bp_neighbours(*nn, i_minus1, i_plus1);
                }
            }
        }
    }
}
