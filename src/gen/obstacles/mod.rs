//! Obstacles: port of wall, obstacle, trapezoid.
//!
//! All three add fixed boundary particles after the box or beach walls.
//! `obstacle` records its block in the companion file `obstacle` (unit 55,
//! opened by box/beach); `trapezoid` stores its corners in COMMON, where
//! fill_part reads them to keep water out of the trapezoid.
//!
//! Types follow the original's implicit typing: `dx`, `dz`, the local
//! `XXmin..ZZmax` and the `x1, z1` positions are REAL(8); every other real
//! (`dy`, `dx1`, `hk`, `ZZinf`, `slope`, ...) is REAL(4), so each assignment
//! to one of them rounds, and every mixed operation widens exactly.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::error::{Error, Result};
use crate::fortran::intrinsics::{fmax, nint32, nint64};
use crate::fortran::{Item, Slot};

mod trapezoid;

/// The most lattice points one obstacle's loops may visit (about 20 s of
/// looping; an obstacle of 10 m by 1 m at dx = 1 mm is 1e7).
pub const OBSTACLE_VISITS_MAX: f64 = 4.0e9;

/// The (i-1, i+1) neighbours of outline particle `nn` of a repulsive
/// obstacle's face: the one before and the one after it, `forward` along
/// the face's particles or against them; a face's first particle is its own
/// neighbour on the open side, its last on the other (the first wins when a
/// face has one particle).
fn outline_link(nn: i32, first: bool, last: bool, forward: bool) -> (i32, i32) {
    match (forward, first, last) {
        (true, true, _) => (nn, nn + 1),
        (true, false, true) => (nn - 1, nn),
        (true, false, false) => (nn - 1, nn + 1),
        (false, true, _) => (nn + 1, nn),
        (false, false, true) => (nn, nn - 1),
        (false, false, false) => (nn + 1, nn - 1),
    }
}

/// An error about the value just read from the case file (where the
/// original printed a message and stopped).
pub(crate) fn bad_input(g: &Gen, msg: impl Into<String>) -> Error {
    Error::at(g.inp.name(), g.inp.line().max(1), msg)
}

/// The block obstacle reads (corners, spacing, slope) and the columns it
/// gives, shared by the steps that lay its particles.
struct ObstacleBox {
    XXmin: f64,
    XXmax: f64,
    YYmin: f32,
    YYmax: f32,
    ZZmin: f64,
    ZZmax: f64,
    /// The spacing divided by the density of points.
    dx1: f32,
    dy1: f32,
    dz1: f32,
    /// The slope of the sides in radians, and the x shift per row it gives.
    slope: f32,
    valtan_inv: f32,
    /// The rightmost x a staggered particle of the solid block may take.
    Xtop: f32,
    Nstepsx: i32,
    Nstepsy: i32,
    Nstepsz: i32,
    /// The first and last column, and the column where the beach's slope starts.
    N_ini: i32,
    N_end: i32,
    i0: i32,
}

impl ObstacleBox {
    /// x of a particle of column i, row k (k counted from the bottom L_ini),
    /// shifted along the slope; `half` for the staggered one.
    fn x_at(&self, i: i32, k: i32, L_ini: i32, half: bool) -> f64 {
        let ci = if half {
            (i - self.N_ini) as f32 - 0.5
        } else {
            (i - self.N_ini) as f32
        };
        self.XXmin
            + (ci * self.dx1) as f64
            + (((k - L_ini) as f32 * self.valtan_inv) * self.dx1) as f64
    }

    /// The bottom of column i, row j: ZZmin, or the bed under it if higher.
    fn bottom(&self, i: i32, j: i32, beta: f32, theta: f32) -> f32 {
        let hk = (((i - self.i0) as f32 * self.dx1) * beta.tan())
            + ((j as f32 * self.dy1) * theta.tan());
        fmax(self.ZZmin, hk as f64) as f32
    }
}

impl Gen {
    /// The next particle (`nn` counts it), at rest at (x1, y1, z1).
    pub(crate) fn place_at_rest(&mut self, nn: &mut i32, x1: f64, y1: f32, z1: f64) {
        *nn += 1;
        self.pos_veloc(*nn, x1, y1, z1, 0.0, 0.0, 0.0);
    }

    /// Store the two neighbours (i-1, i+1) of boundary particle `nn` that the
    /// repulsive-force boundary uses to build its normals
    /// (`iBP_Pointer_Info(nn,3)` and `(nn,4)`).
    pub(crate) fn set_bp_neighbours(&mut self, nn: i32, i_minus1: i32, i_plus1: i32) {
        let n = nn.max(0) as usize;
        self.c.ensure_boundary(n);
        self.c.normals.iBP_Pointer_Info[n][3] = i_minus1;
        self.c.normals.iBP_Pointer_Info[n][4] = i_plus1;
    }

    /// Neighbour links of the particle just placed on a side running from
    /// index `first` to `last` (repulsive boundary only).
    pub(crate) fn side_links(&mut self, nn: i32, idx: i32, first: i32, last: i32) {
        if self.c.normals.iBC == 1 {
            let (m, p) = if idx == first {
                (nn, nn + 1)
            } else if idx == last {
                (nn - 1, nn)
            } else {
                (nn - 1, nn + 1)
            };
            self.set_bp_neighbours(nn, m, p);
        }
    }

    /// The corner particles of a side point at themselves on the open side.
    pub(crate) fn close_side(&mut self, ntemp: i32, nn: i32) {
        if self.c.normals.iBC == 1 {
            self.set_bp_neighbours(ntemp + 1, ntemp + 1, ntemp + 2);
            self.set_bp_neighbours(nn, nn - 1, nn);
        }
    }

    /// Port of wall.
    pub fn wall(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
    ) -> Result<()> {
        let mut Xwall = 0f64;
        let mut Zwall = 0f64;
        self.say_str(" Wall position in X coordinates ??");
        self.say_str(" X Wall ??");
        self.read(&mut [Slot::R8(&mut Xwall)], "X Wall")?;

        self.say_str(" Wall height ??");
        self.say_str(" Zwall ??");
        self.read(&mut [Slot::R8(&mut Zwall)], "Zwall")?;

        let YYmax = 0f32;
        let M_ini = 0i32;
        let M_end = 0i32;

        let L_end = nint64(Zwall / dz);
        // L_ini is printed before it is first set; the reference build shows 0.
        let mut L_ini = 0i32;

        self.say(&[
            Item::I(M_end),
            Item::I(M_ini),
            Item::I(L_end),
            Item::I(L_ini),
        ]);
        self.say(&[Item::S("Begining of wall at "), Item::I(*nn + 1)]);

        for j in M_ini..=M_end {
            let hk = (Xwall * beta.tan() as f64 + (((j as f32) * dy) * theta.tan()) as f64) as f32;
            L_ini = nint64(hk as f64 / dz);
            for k in L_ini..=L_end {
                self.place_at_rest(nn, Xwall, j as f32 * dy, k as f64 * dz);

                let yj = (j as f32 + 0.5) * dy;
                let zk = (k as f32 + 0.5) as f64 * dz;
                if yj <= YYmax && zk <= Zwall {
                    self.place_at_rest(nn, Xwall + 0.5f32 as f64 * dx, yj, zk);
                }
            }
        }

        self.say(&[Item::S("End of wall at "), Item::I(*nn)]);
        Ok(())
    }

    /// Port of obstacle (rectangular obstacle; unit 55 'obstacle' is open).
    pub fn obstacle(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
        iopt_obst: i32,
    ) -> Result<()> {
        let iopt_kind = self.read_obstacle_kind()?;
        let ob = self.read_obstacle_box(dx, dy, dz)?;
        self.say(&[
            Item::S("Npnts x/y/z"),
            Item::I(ob.Nstepsx),
            Item::I(ob.Nstepsy),
            Item::I(ob.Nstepsz),
        ]);
        self.say(&[Item::S("Beginning of obstacle at "), Item::I(*nn + 1)]);
        self.check_obstacle_visits(&ob)?;

        // ZZinf is written to the obstacle file after the particles; it keeps
        // the last bottom computed (0 if no column was generated).
        let mut ZZinf = 0f32;
        if self.c.normals.iBC == 2 {
            ZZinf = self.obstacle_two_layers(nn, &ob, iopt_kind, beta, theta)?;
        } else if self.c.normals.iBC == 1 {
            let L_ini;
            (ZZinf, L_ini) = self.obstacle_sides(nn, &ob, beta, theta);
            self.obstacle_bottom_top(nn, &ob, L_ini);
        }

        self.say(&[Item::S("End of obstacle at "), Item::I(*nn)]);

        self.wr(55, &[Item::I(iopt_obst)]);
        self.wr(55, &[Item::R8(ob.XXmin)]);
        self.wr(55, &[Item::R8(ob.XXmax)]);
        self.wr(55, &[Item::R4(ob.YYmin)]);
        self.wr(55, &[Item::R4(ob.YYmax)]);
        self.wr(55, &[Item::R4(ZZinf)]);
        self.wr(55, &[Item::R8(ob.ZZmax)]);
        self.wr(55, &[Item::R4(ob.slope)]);
        Ok(())
    }

    /// obstacle, kind: solid or with solid walls (solid refused with the repulsive force).
    fn read_obstacle_kind(&mut self) -> Result<i32> {
        self.say_str(" Which kind of obstacle");
        self.say_str(" (1) Solid ");
        self.say_str(" (2) With Solid Walls");
        let mut iopt_kind = 0i32;
        self.read(&mut [Slot::I(&mut iopt_kind)], "Which kind of obstacle")?;
        self.say(&[Item::I(iopt_kind)]);

        if self.c.normals.iBC == 1 && iopt_kind == 1 {
            self.say(&[]);
            self.say_str("Invalid Option with Monaghan BC");
            return Err(bad_input(
                self,
                "obstacle kind 1 (solid) is not valid with the repulsive-force boundary (iBC = 1)",
            ));
        }
        Ok(iopt_kind)
    }

    /// The loops of an obstacle visit every lattice point of its box (twice
    /// for a solid one), whether or not it becomes a particle: a fine
    /// spacing over a large box is minutes of looping at a flat memory,
    /// which the particle-count check does not see.
    fn check_obstacle_visits(&self, ob: &ObstacleBox) -> Result<()> {
        let visits = (ob.Nstepsx.max(0) as f64) * (ob.Nstepsz.max(0) as f64);
        if visits > OBSTACLE_VISITS_MAX {
            return Err(bad_input(
                self,
                format!(
                    "the obstacle's box ({} to {} by {} to {}) holds {visits:.3e} lattice points \
                     at the spacing dx/ndens = {:e}, more than the generator visits in reasonable \
                     time ({OBSTACLE_VISITS_MAX:.0e}): a coarser dx or a smaller obstacle",
                    ob.XXmin, ob.XXmax, ob.ZZmin, ob.ZZmax, ob.dx1
                ),
            ));
        }
        Ok(())
    }

    /// obstacle, box: the density of points, the corners, the slope and the columns they give.
    fn read_obstacle_box(&mut self, dx: f64, dy: f32, dz: f64) -> Result<ObstacleBox> {
        self.say_str(" Density of points");
        let mut ndens = 0i32;
        self.read(&mut [Slot::I(&mut ndens)], "Density of points")?;
        self.say(&[Item::I(ndens)]);
        if ndens < 1 {
            return Err(bad_input(
                self,
                format!(
                    "density of points (ndens) must be at least 1, found {}",
                    ndens
                ),
            ));
        }
        let dx1 = (dx / ndens as f64) as f32;
        let dy1 = dy / ndens as f32;
        let dz1 = (dz / ndens as f64) as f32;

        let mut XXmin = 0f64;
        let mut XXmax = 0f64;
        let mut ZZmin = 0f64;
        let mut ZZmax = 0f64;
        self.say_str(" Cube containing particles");
        self.say_str(" XMin, Xmax ??");
        self.read(
            &mut [Slot::R8(&mut XXmin), Slot::R8(&mut XXmax)],
            "obstacle XMin, Xmax",
        )?;
        self.say(&[Item::R8(XXmin), Item::R8(XXmax)]);

        self.say_str(" ZMin, Zmax ??");
        self.read(
            &mut [Slot::R8(&mut ZZmin), Slot::R8(&mut ZZmax)],
            "obstacle ZMin, Zmax",
        )?;
        self.say(&[Item::R8(ZZmin), Item::R8(ZZmax)]);

        self.say_str(" slope in X direction??");
        let mut slope = 0f32;
        self.read(&mut [Slot::R4(&mut slope)], "obstacle slope in X direction")?;
        self.say(&[Item::R4(slope)]);
        let pi = self.c.phys.pi;
        slope = slope * pi / 180.0;

        let valtan_inv: f32;
        let Xtop: f32;
        if slope == pi / 2.0 {
            valtan_inv = 0.0;
            Xtop = (1.01f32 as f64 * XXmax) as f32;
        } else {
            valtan_inv = 1.0 / slope.tan();
            let kmax = nint64(ZZmax / dz1 as f64);
            Xtop = (1.01f32 as f64 * (XXmax + ((kmax as f32 * dx1) * valtan_inv) as f64)) as f32;
        }

        Ok(ObstacleBox {
            XXmin,
            XXmax,
            YYmin: 0.0,
            YYmax: 0.0,
            ZZmin,
            ZZmax,
            dx1,
            dy1,
            dz1,
            slope,
            valtan_inv,
            Xtop,
            Nstepsx: nint64((XXmax - XXmin) / dx1 as f64) + 1,
            Nstepsy: 1,
            Nstepsz: nint64((ZZmax - ZZmin) / dz1 as f64) + 1,
            N_ini: nint64(XXmin / dx1 as f64),
            N_end: nint64(XXmax / dx1 as f64),
            i0: nint32(self.c.domain.vlx1 / dx1),
        })
    }

    /// obstacle, dynamic boundary (iBC 2): the whole block (kind 1) or its outline (kind 2), staggered.
    fn obstacle_two_layers(
        &mut self,
        nn: &mut i32,
        ob: &ObstacleBox,
        iopt_kind: i32,
        beta: f32,
        theta: f32,
    ) -> Result<f32> {
        let (dy1, dz1, YYmin, YYmax, ZZmax) = (ob.dy1, ob.dz1, ob.YYmin, ob.YYmax, ob.ZZmax);
        let (N_ini, N_end) = (ob.N_ini, ob.N_end);
        let mut ZZinf = 0f32;
        for i in N_ini..=N_end {
            for j in 1..=ob.Nstepsy {
                ZZinf = ob.bottom(i, j, beta, theta);

                let L_ini = nint32(ZZinf / dz1);
                let L_end = nint64(ZZmax / dz1 as f64);

                for k in L_ini..=L_end {
                    if iopt_kind == 1 {
                        let x1 = ob.x_at(i, k, L_ini, false);
                        let y1 = YYmin + (j - 1) as f32 * dy1;
                        let z1 = (ZZinf + (k - L_ini) as f32 * dz1) as f64;
                        self.place_at_rest(nn, x1, y1, z1);

                        let x1 = ob.x_at(i, k, L_ini, true);
                        let y1 = YYmin + (j as f32 - 0.5) * dy1;
                        let z1 = (ZZinf + ((k - L_ini) as f32 - 0.5) * dz1) as f64;
                        // The 1.01 factors absorb round-off at the top and right.
                        if x1 <= ob.Xtop as f64
                            && y1 <= 1.01 * YYmax
                            && z1 <= 1.01f32 as f64 * ZZmax
                        {
                            self.place_at_rest(nn, x1, y1, z1);
                        }
                    } else if iopt_kind == 2 {
                        if i == N_ini || i == N_end || k == L_ini || k == L_end {
                            let x1 = ob.x_at(i, k, L_ini, false);
                            let y1 = YYmin + (j - 1) as f32 * dy1;
                            let z1 = (ZZinf + (k - L_ini) as f32 * dz1) as f64;
                            self.place_at_rest(nn, x1, y1, z1);

                            let x1 = ob.x_at(i, k, L_ini, true);
                            let y1 = YYmin + (j as f32 - 0.5) * dy1;
                            let z1 = (ZZinf + ((k - L_ini) as f32 - 0.5) * dz1) as f64;
                            self.place_at_rest(nn, x1, y1, z1);
                        }
                    } else {
                        self.say_str(" Not a valid option");
                        return Err(bad_input(
                            self,
                            format!(
                                "obstacle kind must be 1 (solid) or 2 (with solid walls), found {}",
                                iopt_kind
                            ),
                        ));
                    }
                }
            }
        }
        Ok(ZZinf)
    }

    /// obstacle, repulsive boundary (iBC 1), faces 1 and 2: the left and right sides, bottom to top.
    fn obstacle_sides(
        &mut self,
        nn: &mut i32,
        ob: &ObstacleBox,
        beta: f32,
        theta: f32,
    ) -> (f32, i32) {
        let (dy1, dz1, ZZmax) = (ob.dy1, ob.dz1, ob.ZZmax);
        let (M_ini, M_end) = (0i32, 0i32);
        let mut ZZinf = 0f32;
        let mut L_ini = 0i32;

        // Face 1: the left side, x = N_ini*dx1, each particle linked to its
        // neighbours along the outline.
        let i = ob.N_ini;
        for j in M_ini..=M_end {
            ZZinf = ob.bottom(i, j, beta, theta);
            L_ini = nint32(ZZinf / dz1);
            let L_end = nint64(ZZmax / dz1 as f64);
            for k in L_ini..=L_end {
                *nn += 1;
                let x1 = ob.x_at(i, k, L_ini, false);
                let y1 = j as f32 * dy1;
                let z1 = (k as f32 * dz1) as f64;
                self.pos_veloc(*nn, x1, y1, z1, 0.0, 0.0, 0.0);
                let (m, p) = outline_link(*nn, k == L_ini, k == L_end, true);
                self.set_bp_neighbours(*nn, m, p);
            }
        }

        // Face 2: the right side, x = N_end*dx1, linked the other way round.
        let i = ob.N_end;
        for j in M_ini..=M_end {
            ZZinf = ob.bottom(i, j, beta, theta);
            L_ini = nint32(ZZinf / dz1);
            let L_end = nint64(ZZmax / dz1 as f64);
            for k in L_ini..=L_end {
                *nn += 1;
                let x1 = ob.x_at(i, k, L_ini, false);
                let y1 = j as f32 * dy1;
                let z1 = (k as f32 * dz1) as f64;
                self.pos_veloc(*nn, x1, y1, z1, 0.0, 0.0, 0.0);
                let (m, p) = outline_link(*nn, k == L_ini, k == L_end, false);
                self.set_bp_neighbours(*nn, m, p);
            }
        }
        (ZZinf, L_ini)
    }

    /// obstacle, repulsive boundary (iBC 1), faces 3 and 4: the bottom and the top, left to right.
    fn obstacle_bottom_top(&mut self, nn: &mut i32, ob: &ObstacleBox, L_ini: i32) {
        let (dy1, dz1) = (ob.dy1, ob.dz1);
        let (M_ini, M_end) = (0i32, 0i32);
        let (N_ini, N_end) = (ob.N_ini, ob.N_end);
        // Face 3: the bottom, z = ZZmin. The slope shift uses the L_ini left
        // over from face 2, as in the original.
        let k = nint64(ob.ZZmin / dz1 as f64);
        for i in N_ini..=N_end {
            for j in M_ini..=M_end {
                *nn += 1;
                let x1 = ob.x_at(i, k, L_ini, false);
                let y1 = j as f32 * dy1;
                let z1 = (k as f32 * dz1) as f64;
                self.pos_veloc(*nn, x1, y1, z1, 0.0, 0.0, 0.0);
                let (m, p) = outline_link(*nn, i == N_ini, i == N_end, false);
                self.set_bp_neighbours(*nn, m, p);
            }
        }

        // Face 4: the top, z = ZZmax, linked the other way round.
        let k = nint64(ob.ZZmax / dz1 as f64);
        for i in N_ini..=N_end {
            for j in M_ini..=M_end {
                *nn += 1;
                let x1 = ob.x_at(i, k, L_ini, false);
                let y1 = j as f32 * dy1;
                let z1 = (k as f32 * dz1) as f64;
                self.pos_veloc(*nn, x1, y1, z1, 0.0, 0.0, 0.0);
                let (m, p) = outline_link(*nn, i == N_ini, i == N_end, true);
                self.set_bp_neighbours(*nn, m, p);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gen(input: &str, iBC: i32) -> Gen {
        let mut g = Gen::new("case.txt", input, Box::new(std::io::sink()), ".");
        g.c.phys.pi = 4.0 * 1f32.atan();
        g.c.normals.iBC = iBC;
        g
    }

    #[test]
    fn wall_two_layers() {
        let mut g = gen("0.5\n0.02\n", 2);
        let mut nn = 0;
        g.wall(&mut nn, 0.01, 0.0, 0.01, 0.0, 0.0).unwrap();
        // k = 0..=2 and the two staggered particles below the top.
        assert_eq!(nn, 5);
        assert_eq!(g.c.part.xp[2], 0.5 + 0.5f32 as f64 * 0.01);
        assert_eq!(g.c.part.zp[2], 0.5f32 as f64 * 0.01);
    }

    #[test]
    fn solid_obstacle_needs_dalrymple() {
        let mut g = gen("1\n", 1);
        g.open(55, "obstacle");
        let mut nn = 0;
        let e = g
            .obstacle(&mut nn, 0.01, 0.0, 0.01, 0.0, 0.0, 1)
            .unwrap_err();
        assert_eq!(e.line, Some(1));
    }

    #[test]
    fn zero_density_of_points_is_an_error() {
        let mut g = gen("2\n0\n", 2);
        g.open(55, "obstacle");
        let mut nn = 0;
        let e = g
            .obstacle(&mut nn, 0.01, 0.0, 0.01, 0.0, 0.0, 1)
            .unwrap_err();
        assert_eq!(e.line, Some(2));
        assert!(e.message.contains("ndens"), "{e}");
    }

    #[test]
    fn repulsive_obstacle_faces_are_linked() {
        let mut g = gen("2\n1\n0.1,0.13\n0.0,0.02\n90\n", 1);
        g.open(55, "obstacle");
        let mut nn = 0;
        g.obstacle(&mut nn, 0.01, 0.0, 0.01, 0.0, 0.0, 1).unwrap();
        // Two sides of three, bottom and top of four.
        assert_eq!(nn, 14);
        assert_eq!(g.c.normals.iBP_Pointer_Info[1][3..], [1, 2]);
        assert_eq!(g.c.normals.iBP_Pointer_Info[4][3..], [5, 4]);
        assert_eq!(g.c.normals.iBP_Pointer_Info[14][3..], [13, 14]);
    }

    #[test]
    fn three_trapezoids_are_kept() {
        let one = "1.0,0.0\n1.1,0.1\n1.2,0.1\n1.3,0.0\n";
        let mut g = gen(&format!("{one}{one}{one}"), 2);
        let mut nn = 0;
        for _ in 0..3 {
            g.trapezoid(&mut nn, 0.05, 0.0, 0.05, 0.0, 0.0, 1).unwrap();
        }
        assert_eq!(g.c.domain.n_trapezoid, 3);
        assert_eq!(g.c.domain.x_trapezoid[3][4], 1.3);
        assert_eq!(g.c.domain.x_trapezoid[1][1], 1.0);
        // Each face: 3 grid points, each with its staggered twin.
        assert_eq!(nn, 3 * 3 * 3 * 2);
    }
}
