//! Port of SPHYSICSgen_2D, the case generator of SPHysics 2D v2.2.000.
//!
//! `sphysicsgen2d < case.txt` reads the answers to the original's prompts
//! from stdin, prints the prompts and echoes on stdout, and writes INDAT,
//! IPART, matlabin and the companion files into the current folder.
//!
//! Modules mirror the documented F95 structure of the generator:
//! [`input`] (the main program), [`geometry`] (box, beach),
//! [`boundary_particles`], [`fluid_particles`], [`obstacles`], [`moving_obj`],
//! [`calculations`], [`normals`], [`checking`], [`waveflume_aau`].
//! Every routine is a method of [`Gen`], which owns the COMMON state
//! ([`common::Common`]), the case-file reader and the output units.
//!
//! Output files are collected in memory and written only when the whole
//! generation succeeded, so a bad case file never leaves a partial IPART.

pub mod boundary_particles;
pub mod calculations;
pub mod checking;
pub mod common;
pub mod fluid_particles;
pub mod geometry;
pub mod input;
pub mod moving_obj;
pub mod normals;
pub mod obstacles;
pub mod parameters;
pub mod waveflume_aau;

use crate::error::{Error, Result};
use crate::fortran::{listwrite, Item, ListReader, Slot};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The generator: state, input, screen and files.
pub struct Gen {
    /// COMMON blocks.
    pub c: common::Common,
    /// The case file (stdin in the original).
    pub inp: ListReader,
    /// Screen output (prompts and echoes).
    pub out: Box<dyn Write>,
    /// Folder the files are written to and read from.
    pub dir: PathBuf,
    /// The AAU wave flume to build in place of the box geometry (set by
    /// `crate::flume`; `None` for a case file).
    pub flume: Option<waveflume_aau::FlumeGeometry>,
    /// The case-file line, name and value of the floor or beach slope, for
    /// the message when the geometry it makes leaves the checking grid.
    pub slope_read: Option<(usize, &'static str, f32)>,
    /// The case-file values read so far, checked against the table of
    /// input values ([`crate::inputs`]) as they are read.
    pub seen: crate::inputs::Seen,
    open_units: BTreeMap<i32, (String, Vec<u8>)>,
    finished: Vec<(String, Vec<u8>)>,
}

impl Gen {
    /// A generator reading `case_text` (named `case_name` in messages), with
    /// screen output to `out`, working in `dir`.
    pub fn new(
        case_name: &str,
        case_text: &str,
        out: Box<dyn Write>,
        dir: impl Into<PathBuf>,
    ) -> Self {
        Gen {
            c: common::Common::new(),
            inp: ListReader::new(case_name, case_text),
            out,
            dir: dir.into(),
            flume: None,
            slope_read: None,
            seen: Default::default(),
            open_units: BTreeMap::new(),
            finished: Vec::new(),
        }
    }

    /// `write(*,*)` / `print*` of a list.
    pub fn say(&mut self, items: &[Item]) {
        let rec = listwrite::record(items);
        let _ = writeln!(self.out, "{}", rec);
    }

    /// `write(*,*) 'text'`.
    pub fn say_str(&mut self, s: &str) {
        self.say(&[Item::S(s)]);
    }

    /// A formatted screen line (e.g. `write(*,145)`).
    pub fn say_raw(&mut self, s: &str) {
        let _ = writeln!(self.out, "{}", s);
    }

    /// `read(*,*)` of a list from the case file; `what` names the prompt.
    pub fn read(&mut self, slots: &mut [Slot], what: &str) -> Result<()> {
        self.inp.read(slots, what)?;
        let line = self.inp.line().max(1);
        self.seen
            .record_slots(crate::inputs::File::CaseFile, what, slots, line)
            .map_err(|m| self.bad_line(m))
    }

    /// The generator's usual exchange for a whole number: the prompt on the
    /// screen, the answer read from the case file (`v` stays where the
    /// record leaves it null, as in a list-directed read) and echoed.
    pub fn ask_i(&mut self, prompt: &str, mut v: i32) -> Result<i32> {
        self.say_str(prompt);
        self.read(&mut [Slot::I(&mut v)], prompt.trim())?;
        self.say(&[Item::I(v)]);
        Ok(v)
    }

    /// `open(unit, file=name)`: a new, empty file.
    pub fn open(&mut self, unit: i32, name: &str) {
        if let Some((n, buf)) = self.open_units.remove(&unit) {
            self.finished.push((n, buf));
        }
        self.open_units.insert(unit, (name.to_string(), Vec::new()));
    }

    /// The buffer of an open unit (panics if the unit is not open: that is
    /// a port bug, not bad input).
    pub fn unit(&mut self, unit: i32) -> &mut Vec<u8> {
        &mut self
            .open_units
            .get_mut(&unit)
            .unwrap_or_else(|| panic!("unit {} not open", unit))
            .1
    }

    /// `write(unit,*)` of a list.
    pub fn wr(&mut self, unit: i32, items: &[Item]) {
        let rec = listwrite::record(items);
        let b = self.unit(unit);
        b.extend_from_slice(rec.as_bytes());
        b.push(b'\n');
    }

    /// A formatted record on a unit (the caller formats it).
    pub fn wr_raw(&mut self, unit: i32, s: &str) {
        let b = self.unit(unit);
        b.extend_from_slice(s.as_bytes());
        b.push(b'\n');
    }

    /// Whether `unit` is open (a routine that closes a unit it did not open
    /// needs this to reproduce what gfortran does on the next write).
    pub fn is_open(&self, unit: i32) -> bool {
        self.open_units.contains_key(&unit)
    }

    /// `close(unit)`.
    pub fn close(&mut self, unit: i32) {
        if let Some(f) = self.open_units.remove(&unit) {
            self.finished.push(f);
        }
    }

    /// Path of a file in the case folder.
    pub fn path(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    /// Open an input file of the case folder for list-directed reading.
    pub fn open_input(&self, name: &str) -> Result<ListReader> {
        let p = self.path(name);
        let bytes = std::fs::read(&p)
            .map_err(|e| Error::file(name, format!("cannot open input file: {}", e)))?;
        Ok(ListReader::new(name, &String::from_utf8_lossy(&bytes)))
    }

    /// Write every file produced (closing units still open) into the folder,
    /// all or nothing: every file is first written and synced under a
    /// temporary name; only when all of them are complete are they renamed
    /// into place, so a full disk or a read-only folder leaves the folder as
    /// it was (the temporary files removed) and the error names the file.
    pub fn commit(&mut self) -> Result<()> {
        let units: Vec<i32> = self.open_units.keys().copied().collect();
        for u in units {
            self.close(u);
        }
        let files = std::mem::take(&mut self.finished);
        let mut staged: Vec<(PathBuf, PathBuf)> = Vec::new();
        for (name, buf) in &files {
            let path = self.dir.join(name);
            let tmp = temp_name(&path);
            if let Err(e) = write_synced(&tmp, buf) {
                let _ = std::fs::remove_file(&tmp);
                for (t, _) in &staged {
                    let _ = std::fs::remove_file(t);
                }
                return Err(Error::file(
                    path.display().to_string(),
                    format!("cannot write ({} bytes): {}", buf.len(), e),
                ));
            }
            staged.push((tmp, path));
        }
        for (tmp, path) in &staged {
            std::fs::rename(tmp, path).map_err(|e| Error::io(path, e))?;
        }
        Ok(())
    }

    /// Names and contents of the files produced so far (closed units).
    pub fn files(&self) -> impl Iterator<Item = (&str, &[u8])> {
        self.finished
            .iter()
            .map(|(n, b)| (n.as_str(), b.as_slice()))
    }
}

/// The hidden temporary name beside `path` that a file is staged under.
fn temp_name(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{}.sphysics-tmp", name))
}

fn write_synced(path: &Path, data: &[u8]) -> std::io::Result<()> {
    let mut f = std::fs::File::create(path)?;
    f.write_all(data)?;
    f.sync_data()
}

/// Write `data` to `path` through a temporary file and a rename; the error
/// names the file.
pub fn write_atomic(path: &Path, data: &[u8]) -> Result<()> {
    let tmp = temp_name(path);
    if let Err(e) = write_synced(&tmp, data) {
        let _ = std::fs::remove_file(&tmp);
        return Err(Error::file(
            path.display().to_string(),
            format!("cannot write ({} bytes): {}", data.len(), e),
        ));
    }
    std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e))
}

/// Run the whole generator on `case_text` in `dir`; on success the files
/// are written, on error nothing is.
pub fn run(case_name: &str, case_text: &str, out: Box<dyn Write>, dir: &Path) -> Result<()> {
    if case_text.trim().is_empty() {
        return Err(Error::file(case_name, "the case file is empty"));
    }
    let mut g = Gen::new(case_name, case_text, out, dir);
    g.main_program()?;
    g.commit()
}
