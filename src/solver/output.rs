//! Output units of SPHYSICS_2D and the frame writer `poute`.
//!
//! Units: 80 = sph.out (log), `*` = the screen, 19 = DT (appended per
//! frame), 50 = ENERGY, 54 = MovingBodyHistory.out (opened, never written
//! except by the i_vort quirk below), 23/33/53 = PART_nnnn / EPART /
//! DETPART_nnnn, 24 = VORT_nnnn, nf+2 = Floating_Bodies.RESTART.

use super::common::{Common, Moving, Physics, RigidBodies, Viscous};
use super::real::Real;
use crate::error::{Error, Result};
use crate::fortran::edit;
use crate::fortran::listwrite::{self, Item};
use std::collections::BTreeMap;
use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// A file opened for writing, with its name for error messages.
pub struct Unit {
    name: String,
    w: BufWriter<File>,
}

impl Unit {
    fn create(dir: &Path, name: &str) -> Result<Unit> {
        let p = dir.join(name);
        let f = File::create(&p).map_err(|e| Error::io(&p, e))?;
        Ok(Unit {
            name: name.to_string(),
            w: BufWriter::with_capacity(1 << 16, f),
        })
    }

    pub(crate) fn append(dir: &Path, name: &str) -> Result<Unit> {
        let p = dir.join(name);
        let f = OpenOptions::new()
            .create(true)
            .append(true)
            .open(&p)
            .map_err(|e| Error::io(&p, e))?;
        Ok(Unit {
            name: name.to_string(),
            w: BufWriter::with_capacity(1 << 16, f),
        })
    }

    /// One record (the newline is added).
    pub fn rec(&mut self, s: &str) -> Result<()> {
        self.w
            .write_all(s.as_bytes())
            .and_then(|_| self.w.write_all(b"\n"))
            .map_err(|e| Error::file(&self.name, e.to_string()))
    }

    /// Raw bytes (several records already terminated).
    pub fn raw(&mut self, s: &[u8]) -> Result<()> {
        self.w
            .write_all(s)
            .map_err(|e| Error::file(&self.name, e.to_string()))
    }

    /// Flush and close.
    pub fn close(mut self) -> Result<()> {
        self.w
            .flush()
            .map_err(|e| Error::file(&self.name, e.to_string()))
    }
}

/// The open units of a run.
pub struct Io {
    /// Case folder.
    pub dir: PathBuf,
    /// Screen (`write(*,*)`, `print*`).
    pub scr: Box<dyn Write + Send>,
    /// Unit 80, sph.out.
    pub sph: Option<Unit>,
    /// Unit 19, DT (kept open in append mode between frames).
    pub dt: Option<Unit>,
    /// Unit 50, ENERGY.
    pub energy: Option<Unit>,
    /// Other units opened by number (VORT_nnnn on 24, MovingBodyHistory.out
    /// on 54, and `fort.N` for a unit written without an OPEN).
    pub units: BTreeMap<i32, Unit>,
}

impl Io {
    /// Units for a run in `dir`, screen output to `scr`.
    pub fn new(dir: impl Into<PathBuf>, scr: Box<dyn Write + Send>) -> Self {
        Io {
            dir: dir.into(),
            scr,
            sph: None,
            dt: None,
            energy: None,
            units: BTreeMap::new(),
        }
    }

    /// `open(80,file='sph.out')`.
    pub fn open_sph(&mut self) -> Result<()> {
        self.sph = Some(Unit::create(&self.dir, "sph.out")?);
        Ok(())
    }

    /// `open(n,file=name)` of a numbered unit, a new file.
    pub fn open_unit(&mut self, n: i32, name: &str) -> Result<()> {
        let u = Unit::create(&self.dir, name)?;
        if let Some(old) = self.units.insert(n, u) {
            old.close()?;
        }
        Ok(())
    }

    /// Whether unit `n` is connected.
    pub fn has_unit(&self, n: i32) -> bool {
        self.units.contains_key(&n)
    }

    /// `open(n,file=name)` of a file that is kept as it is if it exists.
    pub fn open_unit_keep(&mut self, n: i32, name: &str) -> Result<()> {
        let u = Unit::append(&self.dir, name)?;
        if let Some(old) = self.units.insert(n, u) {
            old.close()?;
        }
        Ok(())
    }

    /// `close(n)` (no-op for a unit that is not open).
    pub fn close_unit(&mut self, n: i32) -> Result<()> {
        match self.units.remove(&n) {
            Some(u) => u.close(),
            None => Ok(()),
        }
    }

    /// A record on a numbered unit; a unit never opened gets `fort.N`, as
    /// gfortran does.
    pub fn unit_rec(&mut self, n: i32, s: &str) -> Result<()> {
        if !self.units.contains_key(&n) {
            let u = Unit::create(&self.dir, &format!("fort.{}", n))?;
            self.units.insert(n, u);
        }
        self.units.get_mut(&n).expect("just opened").rec(s)
    }

    /// `write(80,*) list`.
    pub fn log(&mut self, items: &[Item]) -> Result<()> {
        let rec = listwrite::record(items);
        match self.sph.as_mut() {
            Some(u) => u.rec(&rec),
            None => Ok(()),
        }
    }

    /// `write(*,*) list` / `print*, list`.
    pub fn say(&mut self, items: &[Item]) {
        let rec = listwrite::record(items);
        let _ = writeln!(self.scr, "{}", rec);
    }

    /// The same list to sph.out and to the screen (the original writes most
    /// messages twice).
    pub fn both(&mut self, items: &[Item]) -> Result<()> {
        self.log(items)?;
        self.say(items);
        Ok(())
    }

    /// Flush everything (at the end, or before reporting an error).
    pub fn flush_all(&mut self) -> Result<()> {
        let _ = self.scr.flush();
        for u in [self.sph.take(), self.dt.take(), self.energy.take()]
            .into_iter()
            .flatten()
        {
            u.close()?;
        }
        for (_, u) in std::mem::take(&mut self.units) {
            u.close()?;
        }
        Ok(())
    }

    /// Flush sph.out, DT, ENERGY and the screen (at each frame record), so
    /// that a running case can be followed and a killed one (even SIGKILL)
    /// keeps its logs up to its last frame; the bytes are unchanged.
    pub fn flush_live(&mut self) -> Result<()> {
        let _ = self.scr.flush();
        for u in [self.sph.as_mut(), self.dt.as_mut(), self.energy.as_mut()]
            .into_iter()
            .flatten()
        {
            u.w.flush()
                .map_err(|e| Error::file(&u.name, e.to_string()))?;
        }
        Ok(())
    }

    /// Every open log and numbered unit, flushed, with its file name and
    /// length in bytes: what an exact checkpoint records (see
    /// [`super::checkpoint`]). The logs are tagged -1 (sph.out), -2 (DT)
    /// and -3 (ENERGY), the other units by their number.
    pub fn open_files(&mut self) -> Result<Vec<(i32, String, u64)>> {
        let dir = self.dir.clone();
        let mut v = Vec::new();
        let mut note = |n: i32, u: &mut Unit| -> Result<()> {
            u.w.flush()
                .map_err(|e| Error::file(&u.name, e.to_string()))?;
            let p = dir.join(&u.name);
            let len = std::fs::metadata(&p).map_err(|e| Error::io(&p, e))?.len();
            v.push((n, u.name.clone(), len));
            Ok(())
        };
        for (n, u) in [
            (-1, self.sph.as_mut()),
            (-2, self.dt.as_mut()),
            (-3, self.energy.as_mut()),
        ] {
            if let Some(u) = u {
                note(n, u)?;
            }
        }
        for (n, u) in self.units.iter_mut() {
            note(*n, u)?;
        }
        Ok(v)
    }

    /// Reopen the files of a checkpoint (see [`Io::open_files`]) for
    /// appending, each cut back to the length it had then (a run resumed
    /// after going on past the checkpoint rewrites what followed it).
    pub fn reopen_files(&mut self, files: &[(i32, String, u64)]) -> Result<()> {
        for (n, name, len) in files {
            let p = self.dir.join(name);
            let f = OpenOptions::new()
                .write(true)
                .open(&p)
                .map_err(|e| Error::io(&p, e))?;
            let now = f.metadata().map_err(|e| Error::io(&p, e))?.len();
            if now < *len {
                return Err(Error::file(
                    name,
                    format!(
                        "the file holds {} bytes, fewer than the {} it had when the checkpoint \
                         was written: it was changed since, so the run cannot resume from it",
                        now, len
                    ),
                ));
            }
            f.set_len(*len).map_err(|e| Error::io(&p, e))?;
            drop(f);
            let u = Unit::append(&self.dir, name)?;
            match n {
                -1 => self.sph = Some(u),
                -2 => self.dt = Some(u),
                -3 => self.energy = Some(u),
                n => {
                    self.units.insert(*n, u);
                }
            }
        }
        Ok(())
    }

    /// Open DT for appending (poute's `open(19,...,POSITION='append')`).
    pub fn dt_unit(&mut self) -> Result<&mut Unit> {
        if self.dt.is_none() {
            self.dt = Some(Unit::append(&self.dir, "DT")?);
        }
        Ok(self.dt.as_mut().expect("just opened"))
    }

    /// Start DT afresh (new run): `open(19,file='DT')` + header record.
    pub fn dt_new(&mut self) -> Result<&mut Unit> {
        if let Some(u) = self.dt.take() {
            u.close()?;
        }
        self.dt = Some(Unit::create(&self.dir, "DT")?);
        Ok(self.dt.as_mut().expect("just opened"))
    }

    /// `open(50,file='ENERGY')`.
    pub fn open_energy(&mut self) -> Result<()> {
        self.energy = Some(Unit::create(&self.dir, "ENERGY")?);
        Ok(())
    }

    /// Write a whole file at once (PART_nnnn, RESTART, ...), atomically:
    /// the bytes go to a hidden temporary name in the same folder, are
    /// synced and only then renamed over `name`, so a full disk or a kill
    /// leaves the previous complete file (or none), never a cut one.
    pub fn write_file(&self, name: &str, data: &[u8]) -> Result<()> {
        write_atomic(&self.dir, name, data)
    }

    /// [`Io::write_file`] for a file written piece by piece: `fill` gets
    /// the temporary file (buffered) and writes the contents, so a large
    /// frame never sits whole in memory.
    pub fn write_file_with(
        &self,
        name: &str,
        fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
    ) -> Result<()> {
        write_atomic_with(&self.dir, name, fill)
    }
}

/// Write `data` to `dir/name` through a temporary file and a rename (see
/// [`Io::write_file`]); errors name the file and what failed.
pub fn write_atomic(dir: &Path, name: &str, data: &[u8]) -> Result<()> {
    write_atomic_with(dir, name, |w| w.write_all(data))
}

/// [`write_atomic`] with the contents written by `fill` (see
/// [`Io::write_file_with`]).
pub fn write_atomic_with(
    dir: &Path,
    name: &str,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<()> {
    let p = dir.join(name);
    let tmp = dir.join(format!(".{}.partial", name));
    let r = (|| -> std::io::Result<()> {
        let mut w = BufWriter::with_capacity(1 << 16, File::create(&tmp)?);
        fill(&mut w)?;
        w.flush()?;
        let f = w.into_inner().map_err(|e| e.into_error())?;
        f.sync_data()?;
        drop(f);
        std::fs::rename(&tmp, &p)
    })();
    r.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::file(p.display().to_string(), format!("cannot write: {}", e))
    })
}

/// Append one `(7e16.8)` record of a particle to `buf`.
#[inline]
fn push_e168<X: Real>(buf: &mut String, x: X, z: X, rest: [f32; 5]) {
    buf.push_str(&x.e(16, 8));
    buf.push_str(&z.e(16, 8));
    for v in rest {
        buf.push_str(&edit::e32(v, 16, 8));
    }
    buf.push('\n');
}

/// poute: the vorticity frame's lines (0 for each boundary particle, then
/// each fluid particle's curl), without the last newline.
fn vorticity_lines(phys: &Physics, visc: &Viscous) -> String {
    let mut v = String::new();
    for _ in 1..=phys.nb {
        let vorty_temp = 0.0f32;
        v.push_str(&edit::e32(vorty_temp, 16, 8));
        v.push('\n');
    }
    for i in phys.nbp1 as usize..=phys.np as usize {
        let vorty_temp = visc.curl3y_a[i] - visc.curl3y_b[i];
        v.push_str(&edit::e32(vorty_temp, 16, 8));
        v.push('\n');
    }
    v.trim_end_matches('\n').to_string()
}

/// poute: Floating_Bodies.RESTART, each body's mass, size, density,
/// friction, centre, velocities and last particle.
fn floating_bodies_restart<X: Real>(rigid: &RigidBodies<X>, moving: &Moving) -> String {
    let mut fb = String::new();
    let mut put = |items: &[Item]| {
        fb.push_str(&listwrite::record(items));
        fb.push('\n');
    };
    put(&[Item::I(rigid.iopt_FloatingBodies)]);
    put(&[Item::I(moving.nbfm)]);
    for k in 1..=rigid.num_FB as usize {
        put(&[Item::I(k as i32)]);
        put(&[Item::R4(rigid.bigMass[k])]);
        put(&[Item::R4(rigid.bigInertiaYY[k])]);
        put(&[
            Item::R4(rigid.XcylinderDimension[k]),
            Item::R4(rigid.ZcylinderDimension[k]),
        ]);
        put(&[Item::R4(rigid.cylinderDensity[k])]);
        put(&[Item::R4(rigid.FB_SpecificWeight[k])]);
        put(&[Item::R4(rigid.friction_coeff[k])]);
        put(&[rigid.Box_XC[k].item(), rigid.Box_ZC[k].item()]);
        put(&[
            Item::R4(rigid.bigU[k]),
            Item::R4(rigid.bigW[k]),
            Item::R4(rigid.bigOmegaY[k]),
        ]);
        put(&[Item::I(rigid.nb_FB[k])]);
    }
    fb
}

/// Port of poute_2D and poute_Conservative_2D: the frame on unit `nf` (file `name`), a DT line,
/// the vorticity (i_vort = 1) on unit nf+1, Floating_Bodies.RESTART and
/// the sph.out / screen lines.
pub fn poute<X: Real>(
    c: &Common<X>,
    conservative: bool,
    io: &mut Io,
    nf: i32,
    name: &str,
) -> Result<()> {
    // poute_Conservative_2D writes the mass of the conservative
    // variables (Volrho) in the last column, poute_2D pm.
    let m = if conservative {
        &c.cons.Volrho
    } else {
        &c.part.pm
    };
    // Formatted and written a block of particles at a time: the whole
    // frame (113 bytes a particle) was the largest allocation of a run.
    const BLOCK: usize = 4096;
    io.write_file_with(name, |w| {
        let mut buf = String::with_capacity(BLOCK * 113);
        let np = c.phys.np.max(0) as usize;
        for lo in (1..=np).step_by(BLOCK) {
            buf.clear();
            for i in lo..=(lo + BLOCK - 1).min(np) {
                push_e168(
                    &mut buf,
                    c.part.xp[i],
                    c.part.zp[i],
                    [
                        c.part.up[i],
                        c.part.wp[i],
                        c.part.rhop[i],
                        c.part.p[i],
                        m[i],
                    ],
                );
            }
            w.write_all(buf.as_bytes())?;
        }
        Ok(())
    })?;

    let rec = listwrite::record(&[
        Item::R4(c.clock.time),
        Item::R4(c.clock.dt_1),
        Item::R4(c.clock.dt_2),
        Item::R4(c.clock.dt_new),
    ]);
    io.dt_unit()?.rec(&rec)?;

    if c.visc.i_vort == 1 {
        let v = vorticity_lines(&c.phys, &c.visc);
        for line in v.split('\n') {
            io.unit_rec(nf + 1, line)?;
        }
    }

    let fb = floating_bodies_restart(&c.rigid, &c.moving);
    io.write_file("Floating_Bodies.RESTART", fb.as_bytes())?;

    let (itime, time, dt) = (c.clock.itime, c.clock.time, c.clock.dt);
    io.both(&[Item::S("In poute_2D, itime = "), Item::I(itime)])?;
    io.both(&[
        Item::S("time, dt  "),
        Item::R4(time),
        Item::R4(dt),
        Item::S("  ok"),
    ])?;
    // Live output: sph.out and the screen reach their file or terminal
    // at every frame (the same bytes, only sooner), so `tail -f` works.
    io.flush_live()
}
