//! Normals: port of normals_Calc_2D and normals_FileWrite_2D (repulsive-force boundaries).
//!
//! Each boundary particle's normal comes from the chord between its two
//! neighbours along the wall. The neighbours are the previous and next
//! particle in storage order unless the boundary routines prescribed others
//! in `iBP_Pointer_Info(i, 3..4)`; at the ends of a wall the missing
//! neighbour is mirrored through the particle.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::fortran::edit::{e32, i as iw};

impl Gen {
    /// Port of normals_Calc_2D.
    pub fn normals_Calc_2D(&mut self) {
        let nb = self.c.domain.nb;
        let nbf = self.c.moving.nbf;
        if nb > 0 {
            self.c.ensure_boundary(nb as usize);
        }
        let c = &mut self.c;
        for i in 1..=nb {
            let iu = i as usize;
            // The working copies are REAL(4) locals.
            let xp_i = c.part.xp[iu] as f32;
            let zp_i = c.part.zp[iu] as f32;
            let (i_minus1, i_plus1);
            if c.normals.iBP_Pointer_Info[iu][3] == 0 && c.normals.iBP_Pointer_Info[iu][4] == 0 {
                if i == 1 {
                    i_plus1 = i + 1;
                    i_minus1 = i;
                } else if i == nbf {
                    i_plus1 = i;
                    i_minus1 = i - 1;
                } else if i == nbf + 1 {
                    i_plus1 = i + 1;
                    i_minus1 = i;
                } else if i == nb {
                    i_plus1 = i;
                    i_minus1 = i - 1;
                } else {
                    i_plus1 = i + 1;
                    i_minus1 = i - 1;
                }
            } else {
                i_minus1 = c.normals.iBP_Pointer_Info[iu][3];
                i_plus1 = c.normals.iBP_Pointer_Info[iu][4];
            }

            // Neighbour indices come from the generator itself; an index
            // past the particles reads as 0 like the unused slot 0.
            let xpk = |k: i32| c.part.xp.get(k.max(0) as usize).copied().unwrap_or(0.0);
            let zpk = |k: i32| c.part.zp.get(k.max(0) as usize).copied().unwrap_or(0.0);
            let (xp_previous, zp_previous, xp_next, zp_next): (f32, f32, f32, f32);
            if i == i_minus1 {
                xp_previous = (xpk(i) - (xpk(i_plus1) - xpk(i))) as f32;
                zp_previous = (zpk(i) - (zpk(i_plus1) - zpk(i))) as f32;
                xp_next = xpk(i_plus1) as f32;
                zp_next = zpk(i_plus1) as f32;
            } else if i == i_plus1 {
                xp_previous = xpk(i_minus1) as f32;
                zp_previous = zpk(i_minus1) as f32;
                xp_next = (xpk(i) + (xpk(i) - xpk(i_minus1))) as f32;
                zp_next = (zpk(i) + (zpk(i) - zpk(i_minus1))) as f32;
            } else {
                xp_previous = xpk(i_minus1) as f32;
                zp_previous = zpk(i_minus1) as f32;
                xp_next = xpk(i_plus1) as f32;
                zp_next = zpk(i_plus1) as f32;
            }

            c.normals.iBP_Pointer_Info[iu][3] = i_minus1;
            c.normals.iBP_Pointer_Info[iu][4] = i_plus1;
            c.normals.BP_xz_Data[iu][1] = c.part.xp[iu] as f32;
            c.normals.BP_xz_Data[iu][2] = c.part.zp[iu] as f32;

            let dxn_forward = xp_next - xp_i;
            let dzn_forward = zp_next - zp_i;
            let dxn_back = xp_i - xp_previous;
            let dzn_back = zp_i - zp_previous;

            // (The original also forms the lengths of both chords, unused.)
            let dzn = dzn_forward + dzn_back;
            let dxn = dxn_forward + dxn_back;
            let rb = dxn * dxn + dzn * dzn;
            c.normals.xnb[iu] = -(dzn / rb.sqrt());
            c.normals.znb[iu] = dxn / rb.sqrt();
        }

        self.say(&[]);
        self.say_str("NORMALS calculated");
        self.say(&[]);
    }

    /// Port of normals_FileWrite_2D (writes NORMALS.init).
    pub fn normals_FileWrite_2D(&mut self) {
        let nb = self.c.domain.nb;
        if nb > 0 {
            self.c.ensure_boundary(nb as usize);
        }
        self.open(21, "NORMALS.init");
        for i in 1..=nb {
            let iu = i as usize;
            // Rank fields of the parallel version: the particle itself and rank 0.
            self.c.normals.iBP_Pointer_Info[iu][1] = i;
            self.c.normals.iBP_Pointer_Info[iu][2] = 0;
            let line = normals_record(
                self.c.normals.xnb[iu],
                self.c.normals.znb[iu],
                &self.c.normals.iBP_Pointer_Info[iu],
                &self.c.normals.BP_xz_Data[iu],
            );
            self.wr_raw(21, &line);
        }
        self.close(21);

        self.say(&[]);
        self.say_str("NORMALS.init file written");
        self.say(&[]);
    }
}

/// One record of format `(2(e16.8,' '),4(i6,' '),4(e16.8,' '))` with eight
/// items: the format stops at the ninth descriptor, after the blank that
/// follows the eighth item.
fn normals_record(xnb: f32, znb: f32, info: &[i32; 5], xz: &[f32; 3]) -> String {
    let mut s = String::with_capacity(120);
    for v in [xnb, znb] {
        s.push_str(&e32(v, 16, 8));
        s.push(' ');
    }
    for &k in &info[1..=4] {
        s.push_str(&iw(k, 6));
        s.push(' ');
    }
    for &v in &xz[1..=2] {
        s.push_str(&e32(v, 16, 8));
        s.push(' ');
    }
    s
}
