//! Port of trapezoid: a trapezoidal obstacle's corners read and its three faces' particles placed.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::*;

impl Gen {
    /// trapezoid: the next trapezoid's four corners (start, top start,
    /// top finish, finish), read and echoed; its number.
    pub(super) fn read_trapezoid_corners(&mut self) -> Result<usize> {
        self.c.domain.n_trapezoid += 1;
        let nt = self.c.domain.n_trapezoid.max(1) as usize;
        while self.c.domain.x_trapezoid.len() <= nt {
            self.c.domain.x_trapezoid.push([0.0; 5]);
        }
        while self.c.domain.z_trapezoid.len() <= nt {
            self.c.domain.z_trapezoid.push([0.0; 5]);
        }
        self.say(&[
            Item::S("Trapezoid Number = "),
            Item::I(self.c.domain.n_trapezoid),
        ]);

        let prompts = [
            " Enter (x,z)-start  of trapezoid",
            " Enter (x,z)-start  of trapezoid top",
            " Enter (x,z)-finish of trapezoid top",
            " Enter (x,z)-finish of trapezoid",
        ];
        for (c, prompt) in prompts.iter().enumerate() {
            let c = c + 1;
            self.say_str(prompt);
            let mut xt = self.c.domain.x_trapezoid[nt][c];
            let mut zt = self.c.domain.z_trapezoid[nt][c];
            self.read(&mut [Slot::R4(&mut xt), Slot::R4(&mut zt)], prompt)?;
            self.c.domain.x_trapezoid[nt][c] = xt;
            self.c.domain.z_trapezoid[nt][c] = zt;
            self.say(&[Item::R4(xt), Item::R4(zt)]);
        }
        Ok(nt)
    }

    /// trapezoid: one particle of a face, with its neighbour links
    /// (repulsive-force boundary) or its staggered twin (dynamic boundary);
    /// `ends` is the particle's index along the face and the face's first
    /// and last.
    pub(super) fn face_particle(
        &mut self,
        nn: &mut i32,
        ends: [i32; 3],
        at: (f64, f32, f64),
        d: (f64, f32, f64),
    ) {
        let [i, N_start, N_finish] = ends;
        let (x1, y1, z1) = at;
        let (dx, dy, dz) = d;
        self.place_at_rest(nn, x1, y1, z1);
        self.side_links(*nn, i, N_start, N_finish);
        if self.c.normals.iBC != 1 {
            let x2 = x1 + 0.5f32 as f64 * dx;
            let y2 = y1 + 0.5 * dy;
            let z2 = z1 + 0.5f32 as f64 * dz;
            self.place_at_rest(nn, x2, y2, z2);
        }
    }

    /// Port of trapezoid (unit 55 'obstacle' is open).
    ///
    /// The original keeps at most two trapezoids (its limit check compares the
    /// limit with itself, so a third one overwrote other COMMON data); here
    /// the corner tables grow, so any number of trapezoids is kept intact.
    pub fn trapezoid(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
        iopt_obst: i32,
    ) -> Result<()> {
        let _ = (beta, theta, iopt_obst);
        let nt = self.read_trapezoid_corners()?;
        let xt = self.c.domain.x_trapezoid[nt];
        let zt = self.c.domain.z_trapezoid[nt];
        // Positions of the last particle placed; the faces chain on from them.
        let mut x1 = 0f64;
        let mut z1 = 0f64;

        // Face 1: the up-slope.
        let y1 = 0f32;
        let N_start = nint64(xt[1] as f64 / dx);
        let N_finish = nint64(xt[2] as f64 / dx);
        let trapezoid_slope1 = (zt[2] - zt[1]) / (xt[2] - xt[1]);
        let ntemp = *nn;
        for i in N_start..=N_finish {
            x1 = i as f64 * dx;
            z1 = zt[1] as f64 + (x1 - xt[1] as f64) * trapezoid_slope1 as f64;
            self.face_particle(nn, [i, N_start, N_finish], (x1, y1, z1), (dx, dy, dz));
            if i == N_start {
                self.say(&[Item::S("Start of Trap, x1,z1 "), Item::R8(x1), Item::R8(z1)]);
            }
        }
        let z_lastPoint = z1 as f32;
        self.close_side(ntemp, *nn);

        // Face 2: the flat top, at the height the up-slope ended.
        let N_start = nint64(xt[2] as f64 / dx);
        let N_finish = nint64(xt[3] as f64 / dx);
        z1 = z_lastPoint as f64;
        let ntemp = *nn;
        for i in N_start..=N_finish {
            x1 = i as f64 * dx;
            self.face_particle(nn, [i, N_start, N_finish], (x1, y1, z1), (dx, dy, dz));
        }
        let x_TopFinish = x1 as f32;
        self.close_side(ntemp, *nn);

        // Face 3: the down-slope, starting from the end of the top.
        let N_start = nint64(xt[3] as f64 / dx);
        let N_finish = nint64(xt[4] as f64 / dx);
        let trapezoid_slope1 = (zt[4] - zt[3]) / (xt[4] - xt[3]);
        self.say(&[Item::S("x_TopFinish "), Item::R4(x_TopFinish)]);
        self.say(&[Item::S("N_start*dx "), Item::R8(N_start as f64 * dx)]);
        let ntemp = *nn;
        for i in N_start..=N_finish {
            x1 = i as f64 * dx;
            z1 = z_lastPoint as f64 + (x1 - x_TopFinish as f64) * trapezoid_slope1 as f64;
            self.face_particle(nn, [i, N_start, N_finish], (x1, y1, z1), (dx, dy, dz));
        }
        self.close_side(ntemp, *nn);
        self.say(&[Item::S("End of Trap, x1,z1 "), Item::R8(x1), Item::R8(z1)]);

        self.say(&[
            Item::S("End of trapezoid, n_trapezoid= "),
            Item::I(self.c.domain.n_trapezoid),
            Item::S(" at nn="),
            Item::I(*nn),
        ]);
        Ok(())
    }
}
