//! Port of external_geometry: the particles of INI_POS_VEL in the case folder.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::*;

impl Gen {
    /// Port of external_geometry: particles read from INI_POS_VEL in the
    /// case folder (`np nb nbf`, `dx dz`, `lattice`, then `x z u w` for each
    /// particle, boundary particles first).
    pub fn external_geometry(&mut self, dx: &mut f64, dy: &mut f32, dz: &mut f64) -> Result<()> {
        let _ = dy;
        let i_correct_pb = 1;
        // expont and g are never set in the original routine: they are two
        // stack slots the reference build never writes, and they read as 0
        // there (with any INI_POS_VEL tried, every boundary particle gets
        // exactly rho0 and p = 0), so 0 it is here.
        let expont: f32 = 0.0;
        let g: f32 = 0.0;
        let name = "INI_POS_VEL";
        let (mut f, np, nb) = self.read_external_header(name, dx, dz)?;
        self.read_external_particles(&mut f, np, (*dx, *dz), (expont, g))?;

        // extent of the boundary
        let mut XXmax: f64 = -1.0e10f32 as f64;
        let mut ZZmax: f64 = -1.0e10f32 as f64;
        let mut XXmin: f64 = 1.0e10f32 as f64;
        let mut ZZmin: f64 = 1.0e10f32 as f64;
        for im in 1..=nb as usize {
            XXmax = fmax(XXmax, self.c.part.xp[im]);
            XXmin = fmin(XXmin, self.c.part.xp[im]);
            ZZmax = fmax(ZZmax, self.c.part.zp[im]);
            ZZmin = fmin(ZZmin, self.c.part.zp[im]);
        }
        if i_correct_pb == 1 {
            self.correct_p_boundaries(
                expont, g, XXmin, XXmax, 0.0, 0.0, ZZmin, ZZmax, *dx, 0.0, *dz,
            );
        } else {
            self.p_boundaries(*dx, *dy, *dz);
        }
        Ok(())
    }

    /// external_geometry: INI_POS_VEL's first records (the counts np, nb,
    /// nbf, the spacing and the lattice), checked and kept; the file open
    /// at the first particle, np and nb.
    pub(super) fn read_external_header(
        &mut self,
        name: &str,
        dx: &mut f64,
        dz: &mut f64,
    ) -> Result<(crate::fortran::ListReader, i32, i32)> {
        if !self.path(name).exists() {
            return Err(Error::file(
                name,
                format!(
                    "geometry 3 (externally fixed geometry) reads the particles from {} in the case folder ({}), which does not exist",
                    name,
                    self.path(name).display()
                ),
            ));
        }
        let mut f = self.open_input(name)?;
        let (mut np, mut nb, mut nbf) = (0, 0, 0);
        f.read(
            &mut [Slot::I(&mut np), Slot::I(&mut nb), Slot::I(&mut nbf)],
            "np, nb, nbf",
        )?;
        f.read(&mut [Slot::R8(dx), Slot::R8(dz)], "dx, dz")?;
        let mut lattice = 0;
        f.read(&mut [Slot::I(&mut lattice)], "lattice (1 = SC, 2 = BCC)")?;
        if np < 0 || nb < 0 || nbf < 0 || nb > np || nbf > nb {
            return Err(Error::at(
                name,
                1,
                format!(
                    "particle counts np = {}, nb = {}, nbf = {} must satisfy 0 <= nbf <= nb <= np",
                    np, nb, nbf
                ),
            ));
        }
        if lattice != 1 && lattice != 2 {
            return Err(Error::at(
                name,
                f.line(),
                format!(
                    "lattice = {} is not a valid option (expected 1 SC or 2 BCC)",
                    lattice
                ),
            ));
        }
        self.c.domain.np = np;
        self.c.domain.nb = nb;
        self.c.moving.nbf = nbf;
        self.c.phys.lattice = lattice;
        self.c.phys.vnorm_mass = if lattice == 1 { 1.0 } else { 0.5 };
        Ok((f, np, nb))
    }

    /// external_geometry: each particle's x z u w from INI_POS_VEL, and its
    /// hydrostatic pressure.
    pub(super) fn read_external_particles(
        &mut self,
        f: &mut crate::fortran::ListReader,
        np: i32,
        d: (f64, f64),
        eg: (f32, f32),
    ) -> Result<()> {
        let (dx, dz) = d;
        let (expont, g) = eg;
        for n in 1..=np {
            let k = n as usize;
            // grown as the records come, so a wrong count ends in a clear
            // end-of-file error rather than a huge allocation
            self.c.ensure_particle(k);
            let (mut x, mut z) = (self.c.part.xp[k], self.c.part.zp[k]);
            let (mut u, mut w) = (self.c.part.up[k], self.c.part.wp[k]);
            f.read(
                &mut [
                    Slot::R8(&mut x),
                    Slot::R8(&mut z),
                    Slot::R4(&mut u),
                    Slot::R4(&mut w),
                ],
                &format!("x z u w of particle {}", n),
            )?;
            self.c.part.xp[k] = x;
            self.c.part.zp[k] = z;
            self.c.part.up[k] = u;
            self.c.part.wp[k] = w;
            self.pressure(n, z, dx, 0.0, dz, expont, g);
        }
        Ok(())
    }
}
