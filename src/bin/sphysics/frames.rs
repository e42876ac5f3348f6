//! Reading a run folder for `sphysics vtu` and `sphysics plot`: the particle
//! counts from INDAT, the frames (IPART as frame 0, PART_nnnn), their times
//! from sph.out, and the particle columns of a frame file.
//!
//! A frame file (IPART, PART_nnnn, EPART) is one `(7e16.8)` record per
//! particle, np records, no header: x, z, u, w, rho, p, mass; particles
//! 1..=nb are boundary particles, nb+1..=np fluid (nb and np from INDAT).

use sphysics::fortran::listread::fixed_fields;
use sphysics::fortran::{ListReader, Slot};
use std::path::{Path, PathBuf};

/// What `sphysics vtu`/`plot` need from INDAT.
#[derive(Debug, Clone, Copy)]
pub struct Indat {
    pub np: usize,
    pub nb: usize,
    pub out: f32,
    /// Particle spacing in x (m).
    pub dx0: f32,
}

/// Read INDAT's records up to `out` in getdata's order.
pub fn read_indat(dir: &Path) -> Result<Indat, String> {
    let p = dir.join("INDAT");
    let text = std::fs::read(&p).map_err(|e| {
        format!(
            "{}: {} (not a case folder: no INDAT)",
            p.display(),
            e.kind()
        )
    })?;
    let mut r = ListReader::new("INDAT", &String::from_utf8_lossy(&text));
    let mut i = 0i32;
    let mut x = 0f32;
    let err = |e: sphysics::Error| e.to_string();
    // i_kernel .. i_EoS: 10 integers; h_SWL .. h: 15 reals.
    for _ in 0..10 {
        r.read(&mut [Slot::I(&mut i)], "an integer option")
            .map_err(err)?;
    }
    let mut dx0 = 0f32;
    for k in 0..15 {
        r.read(&mut [Slot::R4(&mut x)], "a real parameter")
            .map_err(err)?;
        if k == 11 {
            dx0 = x;
        }
    }
    let (mut np, mut nb, mut nbf, mut ivar) = (0i32, 0i32, 0i32, 0i32);
    let (mut dt, mut tmax, mut out) = (0f32, 0f32, 0f32);
    r.read(&mut [Slot::I(&mut np)], "np").map_err(err)?;
    r.read(&mut [Slot::I(&mut nb)], "nb").map_err(err)?;
    r.read(&mut [Slot::I(&mut nbf)], "nbf").map_err(err)?;
    r.read(&mut [Slot::I(&mut ivar)], "ivar_dt").map_err(err)?;
    r.read(&mut [Slot::R4(&mut dt)], "dt").map_err(err)?;
    r.read(&mut [Slot::R4(&mut tmax)], "tmax").map_err(err)?;
    let _ = tmax;
    r.read(&mut [Slot::R4(&mut out)], "out").map_err(err)?;
    if np < 1 || nb < 0 || nb > np {
        return Err(format!(
            "INDAT: inconsistent particle counts np = {np}, nb = {nb}"
        ));
    }
    Ok(Indat {
        np: np as usize,
        nb: nb as usize,
        out,
        dx0,
    })
}

/// One frame file of the run folder.
#[derive(Debug, Clone)]
pub struct Frame {
    /// 0 for IPART, n for PART_nnnn.
    pub index: usize,
    pub name: String,
    pub path: PathBuf,
    /// Simulated time (s).
    pub time: f64,
}

/// The frames of a run folder, in order: IPART (time 0, if present), then
/// every PART_nnnn. Times from sph.out (the `time, dt` line after each
/// `PART_nnnn` line), else frame index × out.
pub fn list_frames(dir: &Path, indat: &Indat) -> Result<Vec<Frame>, String> {
    let times = sph_out_times(dir);
    let mut v = Vec::new();
    if dir.join("IPART").is_file() {
        v.push(Frame {
            index: 0,
            name: "IPART".into(),
            path: dir.join("IPART"),
            time: 0.0,
        });
    }
    let rd = std::fs::read_dir(dir).map_err(|e| format!("{}: {}", dir.display(), e))?;
    let mut parts: Vec<(usize, String)> = rd
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let n = e.file_name().to_string_lossy().into_owned();
            let k = n.strip_prefix("PART_")?.parse::<usize>().ok()?;
            Some((k, n))
        })
        .collect();
    parts.sort();
    for (k, n) in parts {
        let time = times
            .iter()
            .find(|(name, _)| *name == n)
            .map(|(_, t)| *t)
            .unwrap_or(k as f64 * f64::from(indat.out));
        v.push(Frame {
            index: k,
            path: dir.join(&n),
            name: n,
            time,
        });
    }
    Ok(v)
}

/// (PART_nnnn, time) pairs from sph.out.
fn sph_out_times(dir: &Path) -> Vec<(String, f64)> {
    let Ok(text) = std::fs::read_to_string(dir.join("sph.out")) else {
        return Vec::new();
    };
    let mut v = Vec::new();
    let mut pending: Option<String> = None;
    for line in text.lines() {
        let t = line.trim();
        if t.starts_with("PART_") && !t.contains(' ') {
            pending = Some(t.to_string());
        } else if let Some(rest) = t.strip_prefix("time, dt") {
            if let Some(name) = pending.take() {
                if let Some(time) = rest
                    .split_whitespace()
                    .next()
                    .and_then(|s| s.parse::<f64>().ok())
                {
                    v.push((name, time));
                }
            }
        }
    }
    v
}

/// The particle columns of a frame file.
#[derive(Debug, Default, Clone)]
pub struct Particles {
    pub x: Vec<f64>,
    pub z: Vec<f64>,
    pub u: Vec<f32>,
    pub w: Vec<f32>,
    pub rho: Vec<f32>,
    pub p: Vec<f32>,
    pub mass: Vec<f32>,
}

impl Particles {
    pub fn len(&self) -> usize {
        self.x.len()
    }
}

/// Read the np `(7e16.8)` records of a frame file.
pub fn read_particles(path: &Path, np: usize) -> Result<Particles, String> {
    let name = path.display().to_string();
    let text = std::fs::read(path).map_err(|e| format!("{name}: {e}"))?;
    let text = String::from_utf8_lossy(&text);
    let mut ps = Particles::default();
    for (i, line) in text.lines().take(np).enumerate() {
        let line = line.trim_end_matches('\r');
        let pos: Vec<f64> = fixed_fields(line, 16, 2)
            .map_err(|f| format!("{name}, line {}: '{f}' is not a number", i + 1))?;
        let rest_line: String = line.chars().skip(32).collect();
        let r: Vec<f32> = fixed_fields(&rest_line, 16, 5)
            .map_err(|f| format!("{name}, line {}: '{f}' is not a number", i + 1))?;
        ps.x.push(pos[0]);
        ps.z.push(pos[1]);
        ps.u.push(r[0]);
        ps.w.push(r[1]);
        ps.rho.push(r[2]);
        ps.p.push(r[3]);
        ps.mass.push(r[4]);
    }
    if ps.len() < np {
        return Err(format!(
            "{name}: {} particle records, but INDAT says np = {np}",
            ps.len()
        ));
    }
    Ok(ps)
}
