//! Waveflume_AAU: the AAU wave flume (seed, Appendix B.4) and the paddle
//! motion series that a wavemaker with prescribed motion uses.
//!
//! The flume is a [`Gen`] geometry like box or beach: [`Gen::flume_geometry`]
//! builds it from a [`FlumeGeometry`] (the numbers of a flume description,
//! see `crate::flume`) with the seed's four routines
//! [`Gen::Boundaries_bottom_flume`], [`Gen::Boundaries_right_flume`],
//! [`Gen::Fill_part_flume`] and [`FlumeGeometry::Cutaway`], and the
//! generator's own wavemaker, obstacle, gate and floating-body routines for
//! the companion files. Everything else (INDAT, IPART, NORMALS.init, ...) is
//! written by the generator's main program, exactly as for the other
//! geometries.
//!
//! ## Paddle motion files
//!
//! The file holds one row per time: time, paddle x-position, paddle
//! u-velocity, separated as in any list-directed input (blanks, tabs or a
//! comma). The generator needs only the first position (where the paddle
//! particles start); the solver later replays the whole series. Reading and
//! checking every row here means a damaged file is reported when the case is
//! generated, with the file name and line, instead of part-way through a run.
//! Blank lines are skipped; there is no limit on the number of rows.
//!
//! A file that starts with the position-series header line (see
//! `crate::flume::series`) holds positions only; it is read by that module
//! and its velocities come from the central difference of the positions.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::fluid_particles::Extent;
use super::Gen;
use crate::error::{Error, Result};
use crate::flume::series;
use crate::fortran::{Item, ListReader, Slot};

/// A prescribed paddle motion: parallel series, one entry per row.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PaddleMotion {
    /// Time of each row.
    pub time: Vec<f32>,
    /// Paddle x-position.
    pub x: Vec<f32>,
    /// Paddle u-velocity.
    pub u: Vec<f32>,
}

impl PaddleMotion {
    /// Number of rows.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// True when the file had no rows.
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }
}

/// Parse the rows of a paddle motion file read through `reader`.
///
/// Every non-blank record must start with three numbers (time, x, u); text
/// after them is ignored, as a list-directed READ ignores the rest of a
/// record. A record with fewer numbers or a non-numeric value is an error
/// naming the file and the line; so is a file without any row.
pub fn parse_paddle_motion(reader: &mut ListReader) -> Result<PaddleMotion> {
    let name = reader.name().to_string();
    let mut m = PaddleMotion::default();
    while let Some(rec) = reader.next_record().map(str::to_string) {
        if rec.trim().is_empty() {
            continue;
        }
        let line = reader.line();
        let (mut t, mut x, mut u) = (0f32, 0f32, 0f32);
        let mut row = ListReader::new(name.clone(), &rec);
        row.read(
            &mut [Slot::R4(&mut t), Slot::R4(&mut x), Slot::R4(&mut u)],
            "paddle motion row (time, x-position, u-velocity)",
        )
        .map_err(|e| {
            if e.message.starts_with("unexpected end of file") {
                Error::at(
                    &name,
                    line,
                    "a paddle motion row needs three values: time, x-position, u-velocity",
                )
            } else {
                Error::at(&name, line, e.message)
            }
        })?;
        m.time.push(t);
        m.x.push(x);
        m.u.push(u);
    }
    if m.is_empty() {
        return Err(Error::file(
            &name,
            "the paddle motion file has no rows (expected: time, x-position, u-velocity)",
        ));
    }
    Ok(m)
}

impl Gen {
    /// Read the prescribed paddle motion file `name` of the case folder
    /// (unit 61 in the original wavemaker).
    pub fn read_paddle_motion(&self, name: &str) -> Result<PaddleMotion> {
        if let Ok(bytes) = std::fs::read(self.path(name)) {
            let text = String::from_utf8_lossy(&bytes);
            if series::has_header(&text) {
                // A position-only series: the solver reads it the same way.
                let s = series::parse_series(name, &text, None)?;
                return Ok(PaddleMotion {
                    time: s.time.iter().map(|&v| v as f32).collect(),
                    x: s.x.iter().map(|&v| v as f32).collect(),
                    u: s.u.iter().map(|&v| v as f32).collect(),
                });
            }
        }
        let mut r = self.open_input(name).map_err(|e| {
            Error::file(
                name,
                format!(
                    "cannot read the prescribed paddle motion file: {}",
                    e.message
                ),
            )
        })?;
        parse_paddle_motion(&mut r)
    }
}

/// A straight boundary piece of the flume: its name in Figure B.3 and its
/// two ends (x, z).
pub type FlumePiece = (&'static str, (f64, f64), (f64, f64));

/// The numbers that fix the flume's shape and water, in case coordinates
/// (x along the flume from the left end behind the paddle, z up from the
/// bed), metres. `crate::flume` fills it from a flume description.
#[derive(Debug, Clone, PartialEq)]
pub struct FlumeGeometry {
    /// Particle spacing along x and z.
    pub dx: f64,
    pub dz: f64,
    /// x of the paddle at the start of the run.
    pub x_paddle: f64,
    /// x of the wall face (the structure's seaward face).
    pub x_wall: f64,
    /// Still-water level.
    pub depth: f64,
    /// Length of the pebble toe along the bed, ending at the wall.
    pub toe_length: f64,
    /// Height of the toe's crest above the bed.
    pub toe_height: f64,
    /// Length of the toe's flat crest in front of the wall.
    pub toe_crest: f64,
    /// z of the platform's underside.
    pub platform_z: f64,
    /// How far the platform reaches out from the wall toward the paddle.
    pub platform_length: f64,
    /// Thickness of the platform and of the wall.
    pub thickness: f64,
    /// Top of the paddle (and of the domain).
    pub paddle_top: f64,
    /// With the dynamic boundary (iBC = 2): the rows of boundary particles
    /// behind each fixed piece, half a spacing apart (1: the original's
    /// two staggered rows; see `flume::geometry` for the flume's choice).
    pub rows_behind: u32,
}

impl FlumeGeometry {
    /// Right end of the domain: the back of the wall, where the platform's
    /// top ends.
    pub fn x_end(&self) -> f64 {
        self.x_wall + self.thickness
    }

    /// x where the toe's slope starts on the bed.
    pub fn x_toe(&self) -> f64 {
        self.x_wall - self.toe_length
    }

    /// x where the toe's slope reaches its crest.
    pub fn x_crest(&self) -> f64 {
        self.x_wall - self.toe_crest.min(self.toe_length)
    }

    /// x of the platform's seaward edge.
    pub fn x_tip(&self) -> f64 {
        self.x_wall - self.platform_length
    }

    /// Height of the bed (flat bottom or toe) at x.
    pub fn bed(&self, x: f64) -> f64 {
        let (x0, x1) = (self.x_toe(), self.x_crest());
        if x <= x0 || self.toe_height <= 0.0 {
            0.0
        } else if x < x1 {
            self.toe_height * (x - x0) / (x1 - x0)
        } else {
            self.toe_height
        }
    }

    /// Port of Cutaway (seed, Appendix B.4): whether a water particle at
    /// (x, z) is kept. The seed leaves out the water that cannot affect the
    /// result to save particles: nothing behind (or on) the paddle, nothing
    /// behind the wall; here also nothing closer than half a spacing to the
    /// bed, the toe or the platform, where a particle would sit on a
    /// boundary particle, and nothing above the still-water level.
    pub fn Cutaway(&self, x: f64, z: f64) -> bool {
        let (hx, hz) = (0.5 * self.dx, 0.5 * self.dz);
        let under_platform = x >= self.x_tip() - hx;
        x > self.x_paddle + hx
            && x < self.x_wall - hx
            && z > self.bed(x) + hz
            && z <= self.depth + 1e-6 * self.dz
            && !(under_platform && z >= self.platform_z - hz)
    }

    /// The water lattice's rows: how many, and their spacing. The bottom
    /// row is one spacing `dz` above the bed's boundary particles, where the
    /// repulsive-force bed holds it at rest (measured: it settles 0.6 mm
    /// higher at dz = 0.02, depth 0.40); the rows above it are spaced so that
    /// the top row's cell ends at `depth`: n rows with (n - 1/2) spacings
    /// from the bottom row to the surface. The spacing differs from dz by at
    /// most dz / (2n - 1) (2.6 % for 20 rows); it equals dz when depth / dz
    /// is a whole number plus one half.
    pub fn water_rows(&self) -> (i64, f64) {
        let above = self.depth - self.dz;
        // round half up, with a tolerance so that depth / dz a whole number
        // (the common case, a tie) always takes the closer-spaced lattice
        let n = ((above / self.dz + 1.0 + 1e-9).floor() as i64).max(1);
        let s = above / (n as f64 - 0.5);
        // water shallower than a spacing: the one row (if Cutaway keeps it)
        // keeps the square cell
        (n, if s > 0.0 { s } else { self.dz })
    }

    /// The corners of the eight fixed boundary pieces of Figure B.3, in the
    /// order the boundary chain runs (water always on its left, so the
    /// normals of normals_Calc_2D point into the water): the bed behind the
    /// paddle (vlxp), the bed to the toe (vlx1), the toe's slope (vlx2) and
    /// crest (vlx3), the wall, the platform's underside (vlx4), its edge
    /// (vlx5) and its top (vlx6).
    pub fn pieces(&self) -> [FlumePiece; 8] {
        let zt = self.platform_z + self.thickness;
        [
            ("vlxp", (0.0, 0.0), (self.x_paddle, 0.0)),
            ("vlx1", (self.x_paddle, 0.0), (self.x_toe(), 0.0)),
            (
                "vlx2",
                (self.x_toe(), 0.0),
                (self.x_crest(), self.toe_height),
            ),
            (
                "vlx3",
                (self.x_crest(), self.toe_height),
                (self.x_wall, self.toe_height),
            ),
            (
                "wall",
                (self.x_wall, self.toe_height),
                (self.x_wall, self.platform_z),
            ),
            (
                "vlx4",
                (self.x_wall, self.platform_z),
                (self.x_tip(), self.platform_z),
            ),
            ("vlx5", (self.x_tip(), self.platform_z), (self.x_tip(), zt)),
            ("vlx6", (self.x_tip(), zt), (self.x_end(), zt)),
        ]
    }
}

/// The platform's slab, for the rows behind its three pieces (underside,
/// edge, top): they stay above the underside, so that the water under the
/// platform meets its underside where the description puts it (the top's
/// rows, as deep as the kernel's reach, ran through a slab thinner than
/// that and down under it), and each place gets one particle.
#[derive(Clone, Copy)]
struct Platform {
    underside: f64,
    top: f64,
    /// The first particle of the underside.
    first: usize,
}

impl Gen {
    /// One straight boundary piece from `a` to `b`, about one spacing
    /// between particles; its end point is left to the next piece (or
    /// written when `last`), so corners get one particle.
    fn flume_piece(
        &mut self,
        nn: &mut i32,
        (name, a, b): (&str, (f64, f64), (f64, f64)),
        last: bool,
        rows_behind: u32,
        platform: Option<Platform>,
    ) {
        let (lx, lz) = (b.0 - a.0, b.1 - a.1);
        let n = ((lx.abs() / self.c.domain.dpx as f64).round() as i64)
            .max((lz.abs() / self.c.domain.dpz as f64).round() as i64);
        self.say(&[
            Item::S(&format!("Flume piece {:<4} starts at ", name)),
            Item::I(*nn + 1),
        ]);
        if n == 0 {
            return;
        }
        let stop = if last { n } else { n - 1 };
        for k in 0..=stop {
            let f = k as f64 / n as f64;
            self.place_at_rest(nn, a.0 + f * lx, 0.0, a.1 + f * lz);
        }
        if self.c.normals.iBC == 2 {
            // The dynamic boundary's rows behind the piece, on the side
            // away from the water (the water is on the chain's left, so
            // behind is its right), half a spacing apart and staggered as
            // the box's two walls are (every other row half a spacing
            // along), as many as [`FlumeGeometry::rows_behind`] says.
            let len = lx.hypot(lz);
            let (ox, oz) = (
                0.5 * self.c.domain.dpx as f64 * lz / len,
                -0.5 * self.c.domain.dpz as f64 * lx / len,
            );
            for l in 1..=rows_behind {
                // odd rows staggered, even rows over the piece's own
                let (half, count) = if l % 2 == 1 {
                    (0.5, n)
                } else {
                    (0.0, stop + 1)
                };
                for k in 0..count {
                    let f = (k as f64 + half) / n as f64;
                    let (x, z) = (a.0 + f * lx + ox * l as f64, a.1 + f * lz + oz * l as f64);
                    if platform.is_some_and(|pl| !self.inside_platform(pl, *nn, x, z)) {
                        continue;
                    }
                    self.place_at_rest(nn, x, 0.0, z);
                }
            }
        }
    }

    /// Whether a row point behind one of the platform's pieces at (x, z)
    /// is kept: above the underside and off the top face (the faces have
    /// their own particles), and not where a row of another of its pieces
    /// already put a particle (closer than a quarter spacing).
    fn inside_platform(&self, pl: Platform, nn: i32, x: f64, z: f64) -> bool {
        let dz = self.c.domain.dpz as f64;
        let tol = 1e-6 * dz;
        if z <= pl.underside + tol || (z - pl.top).abs() <= tol {
            return false;
        }
        let close = 0.25 * self.c.domain.dpx as f64;
        let p = &self.c.part;
        !(pl.first..=nn.max(0) as usize).any(|k| (p.xp[k] - x).hypot(p.zp[k] - z) < close)
    }

    /// Port of Boundaries_bottom_flume (seed, Appendix B.4): the bed of the
    /// flume, pieces vlxp, vlx1, vlx2 and vlx3 (behind the paddle, along
    /// the flume, up the toe's slope and along its crest to the wall).
    pub fn Boundaries_bottom_flume(&mut self, nn: &mut i32, geo: &FlumeGeometry) {
        for piece in geo.pieces().into_iter().take(4) {
            self.flume_piece(nn, piece, false, geo.rows_behind, None);
        }
    }

    /// Port of Boundaries_right_flume (seed, Appendix B.4): the structure
    /// at the right end, pieces wall, vlx4, vlx5 and vlx6 (the vertical wall
    /// up to the platform, the platform's underside out from the wall, its
    /// seaward edge and its top back over the wall, where the domain ends so
    /// that water going over the wall leaves the computation).
    ///
    /// With a platform, the rows behind its underside, edge and top stay
    /// inside it and above its underside, one particle to a place
    /// ([`Platform`]): the slab (0.02 m by default) is thinner than the rows
    /// behind a piece, and the top's rows ran down under the underside
    /// into the air gap over the water (to z = 0.41 m at dx = 0.02 under
    /// an underside at 0.45 m), where the waves' impact from beneath is
    /// measured. The underside's rows still run up past the top.
    ///
    /// Without a platform (`platform_length` 0: a plain wall) the top is
    /// only the wall's cap, one thickness wide, and it takes no rows behind
    /// it: they would run down through the wall's own rows onto its face
    /// (at dx = 0.02 exactly onto its three top particles, doubling them;
    /// at dx = 0.04 between them), and the rows behind the wall and the
    /// edge already fill the cap from below. The thesis's structure (a
    /// platform) is built as before.
    ///
    /// A wall standing on the bed itself (no toe) gets its foot filled: the
    /// bed's rows run under the water up to the wall's face and the wall's
    /// rows behind it down to the bed, which leaves the square behind both
    /// (behind the wall, under the bed) empty, a gap in the boundary within
    /// the kernel's reach of the water in the corner. The fill is the rows'
    /// own lattice (half a spacing, staggered) continued into that square.
    /// (Measured, the standing wave of scripts/standing_wave.sh at
    /// dx = 0.02: the pressure amplitude 0.05 m above the bed 2.5 % higher
    /// with it, the others within 1 %, the readings at rest the same.) The
    /// thesis's structure (a toe) is built as before.
    pub fn Boundaries_right_flume(&mut self, nn: &mut i32, geo: &FlumeGeometry) {
        if self.c.normals.iBC == 2 && geo.toe_length == 0.0 && geo.toe_height == 0.0 {
            let (hx, hz) = (
                0.5 * self.c.domain.dpx as f64,
                0.5 * self.c.domain.dpz as f64,
            );
            let r = geo.rows_behind as i64;
            for a in 0..=r {
                for b in 1..=r {
                    if (a + b) % 2 == 0 {
                        self.place_at_rest(nn, geo.x_wall + a as f64 * hx, 0.0, -(b as f64) * hz);
                    }
                }
            }
        }
        let mut platform = None;
        for (k, piece) in geo.pieces().into_iter().enumerate().skip(4) {
            let rows = if k == 7 && geo.platform_length == 0.0 {
                0
            } else {
                geo.rows_behind
            };
            if k == 5 && geo.platform_length > 0.0 {
                platform = Some(Platform {
                    underside: geo.platform_z,
                    top: geo.platform_z + geo.thickness,
                    first: (*nn + 1).max(0) as usize,
                });
            }
            self.flume_piece(nn, piece, k == 7, rows, platform);
        }
    }

    /// Port of Fill_part_flume (seed, Appendix B.4): water particles on a
    /// rectangular lattice from the paddle to the wall, with hydrostatic
    /// density; [`FlumeGeometry::Cutaway`] decides which lattice points are
    /// water. Returns the water box for correct_p_boundaries.
    ///
    /// The rows are placed so that the water's free surface, not its top
    /// row, is at the still-water level (see [`FlumeGeometry::water_rows`]):
    /// each particle stands for a cell one row spacing high, so the volume
    /// reaches half a spacing above the top row, and a lattice whose top row
    /// sat at `depth` filled to depth + dz/2 (every gauge read +dz/2 at rest).
    pub fn Fill_part_flume(
        &mut self,
        nn: &mut i32,
        geo: &FlumeGeometry,
        g: f32,
        expont: f32,
    ) -> Extent {
        let dx = geo.dx;
        let (nk, dzw) = geo.water_rows();
        let first = *nn + 1;
        let ni = ((geo.x_wall - geo.x_paddle) / dx).ceil() as i64;
        for i in 1..=ni {
            let x = geo.x_paddle + i as f64 * dx;
            for k in 0..nk {
                let z = geo.dz + k as f64 * dzw;
                if geo.Cutaway(x, z) {
                    self.place_at_rest(nn, x, 0.0, z);
                    // mass rho dx dzw: the particle's volume is its cell
                    self.pressure(*nn, geo.depth, dx, 0.0, dzw, expont, g);
                }
            }
        }
        self.say(&[
            Item::S("Flume water particles "),
            Item::I(first),
            Item::I(*nn),
        ]);
        // The dynamic boundary's rows behind the bed and the wall, and its
        // paddle (half a spacing back), lie outside the water's own box:
        // left there at rho0 they would start softer than the hydrostatic
        // water they hold. The box reaches half a spacing past the last
        // row (a spacing past the paddle). The repulsive-force walls'
        // densities play no part, and the seed's box stays as it was.
        let reach = if self.c.normals.iBC == 2 {
            0.5 * (geo.rows_behind.max(1) + 1) as f64
        } else {
            0.0
        };
        Extent {
            XXmin: geo.x_paddle - reach * dx,
            XXmax: geo.x_wall + reach * dx,
            YYmin: 0.0,
            YYmax: 0.0,
            ZZmin: -0.5 * geo.dz - reach * geo.dz,
            ZZmax: geo.depth,
        }
    }

    /// The flume as a geometry of the generator, in place of box or beach:
    /// the fixed boundary from the seed's routines, linked into one chain
    /// for the repulsive-force normals; then, read from the case text as box
    /// reads them, the obstacle answer, the wavemaker (the piston paddle),
    /// the gate and floating-body answers; then the water.
    pub fn flume_geometry(
        &mut self,
        geo: &FlumeGeometry,
        g: f32,
        expont: f32,
        dx: &mut f64,
        dy: &mut f32,
        dz: &mut f64,
    ) -> Result<()> {
        self.c.phys.pi = 4.0f32 * 1.0f32.atan();
        self.say(&[]);
        self.say_str("--- Generating the AAU wave flume ---");
        self.say(&[]);
        if !(geo.dx > 0.0 && geo.dz > 0.0) {
            return Err(self.bad_line(format!(
                "flume spacing dx, dz must be positive, found {} {}",
                geo.dx, geo.dz
            )));
        }
        *dx = geo.dx;
        *dy = 0.0;
        *dz = geo.dz;
        self.c.domain.dpx = geo.dx as f32;
        self.c.domain.dpz = geo.dz as f32;
        self.c.domain.vlx = geo.x_end() as f32;
        self.c.domain.vly = 0.0;
        self.c.domain.vlz = geo.paddle_top as f32;
        self.c.domain.i_periodicOBs = [0; 4];
        let N = (geo.x_end() / geo.dx).round() as i32;

        let mut nn = 0;
        self.Boundaries_bottom_flume(&mut nn, geo);
        self.Boundaries_right_flume(&mut nn, geo);
        // one chain: each particle's neighbours are the ones before and
        // after it; the two ends mirror themselves
        for k in 1..=nn {
            let m = if k == 1 { k } else { k - 1 };
            let p = if k == nn { k } else { k + 1 };
            self.set_bp_neighbours(k, m, p);
        }
        self.obstacles(&mut nn, *dx, *dy, *dz, 0.0, "inside the flume")?;
        self.c.moving.nbf = nn;
        self.say(&[Item::S("No of B. Fixed Particles"), Item::I(nn)]);

        self.open(66, "wavemaker");
        self.say_str(" Add wavemaker inside the flume (1=y)");
        let mut iw = 0;
        self.read(
            &mut [Slot::I(&mut iw)],
            "Add wavemaker inside the flume (1=y)",
        )?;
        self.c.moving.iopt_wavemaker = iw;
        self.wr(66, &[Item::I(iw)]);
        while self.c.moving.iopt_wavemaker == 1 {
            self.wavemaker(&mut nn, *dx, *dy, *dz, 0.0, 0.0)?;
            let mut iw = 0;
            self.read(
                &mut [Slot::I(&mut iw)],
                "Add another wavemaker inside the flume (1=y)",
            )?;
            self.c.moving.iopt_wavemaker = iw;
        }
        self.close(66);
        self.gates(&mut nn, *dx, *dy, *dz, 0.0, 0.0, "inside the flume")?;
        self.open(88, "Tsunami_Landslide.txt");
        self.c.moving.iopt_RaichlenWedge = 0;
        self.wr(88, &[Item::I(0)]);
        self.close(88);
        self.floating_bodies(&mut nn, 0, N, 0, *dx, *dy, dz, 0.0)?;
        self.c.domain.nb = nn;
        self.say(&[Item::S("No of B. Particles"), Item::I(nn)]);

        let e = self.Fill_part_flume(&mut nn, geo, g, expont);
        self.c.domain.np = nn;
        self.say(&[Item::S("No of Particles"), Item::I(nn)]);
        self.correct_p_boundaries(
            expont, g, e.XXmin, e.XXmax, e.YYmin, e.YYmax, e.ZZmin, e.ZZmax, *dx, *dy, *dz,
        );
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<PaddleMotion> {
        parse_paddle_motion(&mut ListReader::new("paddle.dat", text))
    }

    #[test]
    fn rows_tabs_commas_and_blank_lines() {
        let m =
            parse("0.00\t0.1293650\t-0.030650\r\n\n0.05, 0.1279, -0.02673  trailing\n").unwrap();
        assert_eq!(m.len(), 2);
        assert_eq!(m.x[0], "0.1293650".parse::<f32>().unwrap());
        assert_eq!(m.time[1], 0.05f32);
        assert_eq!(m.u[1], "-0.02673".parse::<f32>().unwrap());
    }

    #[test]
    fn many_rows_no_limit() {
        let mut s = String::new();
        for i in 0..30000 {
            s.push_str(&format!("{} {} 0\n", i as f32 * 0.05, i));
        }
        let m = parse(&s).unwrap();
        assert_eq!(m.len(), 30000);
        assert_eq!(m.x[29999], 29999.0);
    }

    #[test]
    fn non_numeric_row_names_file_and_line() {
        let e = parse("0 0.1 0\n0.05 abc 0\n").unwrap_err();
        assert_eq!(e.file, "paddle.dat");
        assert_eq!(e.line, Some(2));
        assert!(e.message.contains("abc"), "{}", e.message);
    }

    #[test]
    fn short_row_names_file_and_line() {
        let e = parse("0 0.1 0\n\n0.05 0.2\n").unwrap_err();
        assert_eq!(e.line, Some(3));
        assert!(e.message.contains("three values"), "{}", e.message);
    }

    #[test]
    fn empty_file_is_an_error() {
        let e = parse("\n  \n").unwrap_err();
        assert_eq!(e.file, "paddle.dat");
        assert!(e.message.contains("no rows"));
    }
}
