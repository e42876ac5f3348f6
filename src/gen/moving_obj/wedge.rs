//! The generator's Raichlen wedge (port of RaichlenWedge_Particles): the block sliding down the
//! beach, its faces' particles and its initial positions file.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::*;

/// RaichlenWedge_Particles: the wedge's place on the slope.
#[derive(Debug, Clone, Copy)]
pub(super) struct WedgePlace {
    h_SWL: f32,
    bslope: f32,
    x_beach_start: f32,
    shoreline_position: f32,
    block_top: f32,
    block_xstart_point: f32,
    block_xfinish_point: f32,
    block_ystart_point: f32,
    block_yfinish_point: f32,
    block_zstart_point: f32,
}

impl Gen {
    /// Port of RaichlenWedge_Particles (unit 88 'Tsunami_Landslide.txt' is open).
    ///
    /// Also writes `Benchmark_4_initialPositions.dat`, the initial wedge
    /// particle positions the solver compares the sliding motion with.
    pub fn RaichlenWedge_Particles(
        &mut self,
        nn: &mut i32,
        N1: i32,
        N: i32,
        M: i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
    ) -> Result<()> {
        let _ = N;
        let bigDelta = self.read_wedge_block()?;
        let w = self.place_wedge(bigDelta, beta, dx, dy, M);
        let spacing = self.wedge_spacing(dx, dy, dz)?;
        self.say_wedge(&w, N1, dx, spacing);
        let nn_initial = *nn;
        self.wedge_faces(nn, &w, spacing);
        self.say(&[Item::S("no. of Wedge particles: "), Item::I(*nn)]);

        self.wr(88, &[Item::R4(w.bslope)]);
        self.open(87, "Benchmark_4_initialPositions.dat");
        for i in (nn_initial + 1)..=*nn {
            let i = i as usize;
            let rec = format!(
                "{}{}",
                e64(self.c.part.xp[i], 18, 10),
                e64(self.c.part.zp[i], 18, 10)
            );
            self.wr_raw(87, &rec);
        }
        self.close(87);
        Ok(())
    }

    /// RaichlenWedge_Particles: the block's height above the still water,
    /// its specific weight (read, not used) and its size.
    pub(super) fn read_wedge_block(&mut self) -> Result<f32> {
        let mut bigDelta = 0f32;
        let mut specificWeight = 0f32;
        self.say_str("Enter block-top elevation above SWL");
        self.read(
            &mut [Slot::R4(&mut bigDelta)],
            "block-top elevation above SWL",
        )?;
        self.say(&[Item::R4(bigDelta)]);
        self.say_str("Enter specific Weight");
        self.read(
            &mut [Slot::R4(&mut specificWeight)],
            "wedge specific Weight",
        )?;
        self.say(&[Item::R4(specificWeight)]);
        self.say_str("Enter block_length, block_height, block_width");
        let (mut bl, mut bh, mut bw) = (
            self.c.moving.block_length,
            self.c.moving.block_height,
            self.c.moving.block_width,
        );
        self.read(
            &mut [Slot::R4(&mut bl), Slot::R4(&mut bh), Slot::R4(&mut bw)],
            "block_length, block_height, block_width",
        )?;
        self.c.moving.block_length = bl;
        self.c.moving.block_height = bh;
        self.c.moving.block_width = bw;
        self.say(&[Item::R4(bl), Item::R4(bh), Item::R4(bw)]);

        Ok(bigDelta)
    }

    /// RaichlenWedge_Particles: where the block sits on the slope (its
    /// top, start and end, sideways extent), kept in the state for the
    /// solver.
    pub(super) fn place_wedge(
        &mut self,
        bigDelta: f32,
        beta: f32,
        dx: f64,
        dy: f32,
        M: i32,
    ) -> WedgePlace {
        let (bl, bh, bw) = (
            self.c.moving.block_length,
            self.c.moving.block_height,
            self.c.moving.block_width,
        );
        let h_SWL = self.c.domain.h_SWL;
        let bslope = beta.tan();
        let x_beach_start = ((int64(self.c.domain.vlx1 as f64 / dx) + 1) as f64 * dx) as f32;
        let shoreline_position = x_beach_start + h_SWL / bslope;
        let block_top = h_SWL + bigDelta;
        let block_xstart_point = shoreline_position - ((bh - bigDelta) / bslope);
        let block_xfinish_point = block_xstart_point + bl;
        let block_ystart_point = (0.5 * M as f32) * dy - 0.5 * bw;
        let block_yfinish_point = (0.5 * M as f32) * dy + 0.5 * bw;
        let block_zstart_point = (block_xstart_point - x_beach_start) * bslope;
        self.c.moving.bslope = bslope;
        self.c.moving.x_beach_start = x_beach_start;
        self.c.moving.block_top = block_top;
        self.c.moving.block_xstart_point = block_xstart_point;
        self.c.moving.block_xfinish_point = block_xfinish_point;
        self.c.moving.block_ystart_point = block_ystart_point;
        self.c.moving.block_yfinish_point = block_yfinish_point;

        WedgePlace {
            h_SWL,
            bslope,
            x_beach_start,
            shoreline_position,
            block_top,
            block_xstart_point,
            block_xfinish_point,
            block_ystart_point,
            block_yfinish_point,
            block_zstart_point,
        }
    }

    /// RaichlenWedge_Particles: the block's particle spacing (dxW, dyW,
    /// dzW): read for a repulsive-force boundary, the fluid's otherwise.
    pub(super) fn wedge_spacing(&mut self, dx: f64, dy: f32, dz: f64) -> Result<(f64, f64, f64)> {
        let iBC = self.c.normals.iBC;
        let mut dxW = 0f64;
        let mut dzW = 0f64;
        // With the repulsive boundary dyW is never set; it only multiplies
        // j = 0 for a y coordinate the 2-D generator discards, so 0 serves.
        let dyW: f64;
        if iBC == 1 {
            self.say_str("Enter block discretisation size");
            self.read(
                &mut [Slot::R8(&mut dxW), Slot::R8(&mut dzW)],
                "block discretisation size dxW, dzW",
            )?;
            self.say(&[Item::R8(dxW), Item::R8(dzW)]);
            dyW = 0.0;
        } else {
            dxW = dx;
            dyW = dy as f64;
            dzW = dz;
        }
        Ok((dxW, dyW, dzW))
    }

    /// RaichlenWedge_Particles: the wedge's place and spacing, printed.
    pub(super) fn say_wedge(&mut self, w: &WedgePlace, N1: i32, dx: f64, spacing: (f64, f64, f64)) {
        let WedgePlace {
            h_SWL,
            bslope,
            x_beach_start,
            shoreline_position,
            block_top,
            block_xstart_point,
            block_xfinish_point,
            block_ystart_point,
            block_yfinish_point,
            block_zstart_point,
        } = *w;
        let (dxW, _, dzW) = spacing;
        self.say(&[]);
        self.say_str("-- Generating Sliding Wedge --");
        self.say(&[Item::S("N1 "), Item::I(N1)]);
        self.say(&[Item::S("N1*dx "), Item::R8(N1 as f64 * dx)]);
        self.say(&[Item::S("x_beach_start "), Item::R4(x_beach_start)]);
        self.say(&[Item::S("bslope "), Item::R4(bslope)]);
        self.say(&[Item::S("h_SWL  "), Item::R4(h_SWL)]);
        self.say(&[Item::S("shoreline_position"), Item::R4(shoreline_position)]);
        self.say(&[Item::S("block_top"), Item::R4(block_top)]);
        self.say(&[Item::S("block_xstart_point "), Item::R4(block_xstart_point)]);
        self.say(&[
            Item::S("block_xfinish_point"),
            Item::R4(block_xfinish_point),
        ]);
        self.say(&[Item::S("block_ystart_point"), Item::R4(block_ystart_point)]);
        self.say(&[
            Item::S("block_yfinish_point"),
            Item::R4(block_yfinish_point),
        ]);
        self.say(&[Item::S("block_zstart_point"), Item::R4(block_zstart_point)]);
        self.say(&[Item::S("dxW"), Item::R8(dxW)]);
        self.say(&[Item::S("dzW"), Item::R8(dzW)]);
        self.say(&[]);
    }

    /// RaichlenWedge_Particles: the particles of the block's seaward face
    /// (face 3) and top (face 4); with the repulsive-force boundary each
    /// linked to its neighbours, with the dynamic one each with a second,
    /// staggered particle.
    pub(super) fn wedge_faces(&mut self, nn: &mut i32, w: &WedgePlace, spacing: (f64, f64, f64)) {
        let (dxW, dyW, dzW) = spacing;
        let iBC = self.c.normals.iBC;
        let WedgePlace {
            block_top,
            block_xstart_point,
            block_xfinish_point,
            block_zstart_point,
            ..
        } = *w;
        // Face 3: the seaward face, a column at the first grid x past the
        // block's start, from the slope up to the block top.
        let x1 = (int64(block_xstart_point as f64 / dxW) + 1) as f32 as f64 * dxW;
        let M_start = 0i32;
        let M_finish = 0i32;
        let L_start = int64(block_zstart_point as f64 / dzW) + 1;
        let L_finish = int64(block_top as f64 / dzW) + 1;
        // The loop index survives the loop (Fortran DO semantics) and face 4
        // compares it, not its own index, with the end columns.
        let mut k = L_start;
        for j in M_start..=M_finish {
            k = L_start;
            while k <= L_finish {
                *nn += 1;
                let y1 = (j as f64 * dyW) as f32;
                let z1 = k as f64 * dzW;
                self.pos_veloc(*nn, x1, y1, z1, 0.0, 0.0, 0.0);
                self.side_links(*nn, k, L_start, L_finish);
                if iBC != 1 {
                    let x2 = x1 + 0.5f32 as f64 * dxW;
                    let y2 = (y1 as f64 + 0.5f32 as f64 * dyW) as f32;
                    let z2 = z1 + 0.5f32 as f64 * dzW;
                    self.place_at_rest(nn, x2, y2, z2);
                }
                k += 1;
            }
        }

        // Face 4: the top, z = SWL + bigDelta rounded up to the grid.
        let z1 = (int64(block_top as f64 / dzW) + 1) as f64 * dzW;
        let N_start = int64(block_xstart_point as f64 / dxW) + 1;
        let N_finish = int64(block_xfinish_point as f64 / dxW) + 1;
        for i in N_start..=N_finish {
            for j in M_start..=M_finish {
                *nn += 1;
                let x1 = i as f64 * dxW;
                let y1 = (j as f64 * dyW) as f32;
                self.pos_veloc(*nn, x1, y1, z1, 0.0, 0.0, 0.0);
                self.side_links(*nn, k, N_start, N_finish);
                if iBC != 1 {
                    let x2 = x1 + 0.5f32 as f64 * dxW;
                    let y2 = (y1 as f64 + 0.5f32 as f64 * dyW) as f32;
                    let z2 = z1 + 0.5f32 as f64 * dzW;
                    self.place_at_rest(nn, x2, y2, z2);
                }
            }
        }
    }
}
