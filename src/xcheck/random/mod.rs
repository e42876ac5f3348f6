//! Random valid case files over the original's option space, each
//! cross-checked for a few steps (`sphysics xcheck --random N --seed S`).
//!
//! A random case is a recombination: the geometry of one of the project's own
//! example cases (`golden/*/case.txt`: boxes and beaches, inner walls,
//! obstacles, gates, piston and flap paddles, a paddle table, a sliding
//! wedge, floating bodies, periodic x, solitary waves) with every numerical
//! option drawn at random: start option, kernel, time stepping (with its
//! Verlet interval), density filter (with its interval), kernel correction,
//! viscosity model and value, vorticity output, equation of state (Tait or
//! Morris), sound-speed coefficient, wall treatment (with its wall viscosity
//! or correction interval), lattice, particle spacing, fixed or variable
//! time step, CFL number, smoothing-length coefficient, Riemann solver, TVD
//! limiter and position precision. Our generator then decides validity: a
//! draw it refuses, or one with more than [`MAX_PARTICLES`] particles, is
//! drawn again (the same seed always gives the same case).
//!
//! Left out on purpose, as documented deviations with a regression case each
//! (`golden/`): the ideal-gas equation of state (the original generator
//! leaves B = 0 and writes NaN densities, which our solver refuses:
//! `idealgas_set`), the conservative Riemann solver with dynamic boundaries
//! (the original links routines that do not fit together; ours refuses it:
//! `piston_beach`), and restarts (they need a run to restart from). Beeman
//! stepping is drawn rarely: the original never advances with it
//! (`beeman_*`), which the harness reports as the original failing.

use super::{xcheck, Config, Verdict};
use crate::{Error, Result};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

mod draw;

use draw::draw_once;

/// Largest random case (particles), so that a check takes seconds.
pub const MAX_PARTICLES: i32 = 4000;

/// A base case: its name, case file and the extra inputs it reads.
struct Base {
    name: &'static str,
    case: &'static str,
    extra: &'static [(&'static str, &'static [u8])],
}

macro_rules! base {
    ($name:literal) => {
        Base {
            name: $name,
            case: include_str!(concat!("../../../golden/", $name, "/case.txt")),
            extra: &[],
        }
    };
    ($name:literal, $file:literal) => {
        Base {
            name: $name,
            case: include_str!(concat!("../../../golden/", $name, "/case.txt")),
            extra: &[(
                $file,
                include_bytes!(concat!("../../../golden/", $name, "/", $file)),
            )],
        }
    };
}

const BASES: &[Base] = &[
    base!("dambreak"),
    base!("drop_periodic"),
    base!("floating_antifer"),
    base!("gauss_pc_dbc"),
    base!("gauss_verlet"),
    base!("monaghan_wall_obstacle"),
    base!("morris_gauss_dbc"),
    base!("paddle_file_rf", "paddle_table.dat"),
    base!("piston_beach"),
    base!("quadratic_gate"),
    base!("quadratic_pc_dbc"),
    base!("riemann_nc_pc_sps_floating"),
    base!("riemann_nc_periodic_dbc"),
    base!("riemann_nc_symplectic_tvd"),
    base!("riemann_nc_verlet_kc"),
    base!("riemann_vila_pc_gauss"),
    base!("riemann_vila_pc_kc"),
    base!("riemann_vila_pc_tvd_floating"),
    base!("riemann_vila_symplectic_kgc"),
    base!("solitary_beach"),
    base!("wedge_trapezoid_dbc", "Benchmark_4_run30.txt"),
    base!("beeman_cubic_dbc"),
    base!("beeman_fixed_rf"),
];

/// xorshift64*: small, and the same sequence on every machine.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[self.below(v.len())]
    }
    /// true with probability p percent
    fn chance(&mut self, p: u64) -> bool {
        self.next() % 100 < p
    }
}

/// The leading numbers of a case-file line (comma or blank separated, up
/// to the first word that is not a number).
fn numbers(line: &str) -> Vec<f64> {
    line.split(|c: char| c == ',' || c.is_whitespace())
        .filter(|t| !t.is_empty())
        .map_while(|t| t.parse::<f64>().ok())
        .collect()
}

fn first_int(line: &str) -> Option<i64> {
    numbers(line).first().map(|v| *v as i64)
}

/// A base case split into its option head, geometry body and time tail.
struct Split<'a> {
    /// h_SWL, the depth line of the head (kept)
    h_swl: &'a str,
    /// the geometry lines, from the geometry choice on
    body: Vec<&'a str>,
    /// the first time step of the tail
    dt: f64,
}

fn split(case: &str) -> Option<Split<'_>> {
    let lines: Vec<&str> = case.lines().filter(|l| !l.trim().is_empty()).collect();
    // start option, kernel, time stepping [, Verlet interval]
    let mut i = 3;
    if first_int(lines.get(2)?)? == 2 {
        i += 1;
    }
    // density filter [, its interval]
    let filter = first_int(lines.get(i)?)?;
    i += if filter > 0 { 2 } else { 1 };
    // kernel correction, viscosity kind, its value, vorticity, EoS
    let eos_at = i + 4;
    let h_swl = lines.get(eos_at + 1)?;
    // depth, coefficient (or TE0), wall treatment, its viscosity or interval
    let geometry_at = eos_at + 5;
    let n = lines.len();
    // the tail, from the end: precision, compiler, [TVD], Riemann solver
    let riemann_at = if numbers(lines.get(n - 3)?).len() >= 2 {
        n - 4
    } else {
        n - 3
    };
    let tail_at = riemann_at.checked_sub(6)?;
    if tail_at <= geometry_at {
        return None;
    }
    let dt = *numbers(lines.get(tail_at + 3)?).first()?;
    Some(Split {
        h_swl,
        body: lines[geometry_at..tail_at].to_vec(),
        dt,
    })
}

/// One random case: its text, the base's extra files and the options drawn.
pub struct Drawn {
    pub text: String,
    pub base: &'static str,
    pub extra: Vec<(&'static str, &'static [u8])>,
    pub options: Vec<(&'static str, String)>,
}

/// np of a generated case folder (INDAT line 26).
fn particles_of(dir: &Path) -> Option<i32> {
    let t = std::fs::read_to_string(dir.join("INDAT")).ok()?;
    t.lines().nth(25)?.trim().parse().ok()
}

/// The random valid case of `seed`: drawn until our generator accepts it
/// with at most [`MAX_PARTICLES`] particles. `scratch` is used for the trials.
pub fn draw(seed: u64, scratch: &Path) -> Result<Drawn> {
    let mut rng = Rng::new(seed);
    for _ in 0..200 {
        let d = draw_once(&mut rng);
        let dir = super::build::private_name(&scratch.join("draw"));
        std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
        for (name, bytes) in &d.extra {
            std::fs::write(dir.join(name), bytes).map_err(|e| Error::io(&dir, e))?;
        }
        let ok = crate::gen::run("random case", &d.text, Box::new(std::io::sink()), &dir).is_ok()
            && particles_of(&dir).is_some_and(|np| np <= MAX_PARTICLES);
        let _ = std::fs::remove_dir_all(&dir);
        if ok {
            return Ok(d);
        }
    }
    Err(Error::file(
        "xcheck --random",
        format!("no valid case drawn for seed {seed} in 200 tries"),
    ))
}

/// Counts of a random campaign.
#[derive(Default, Debug, Clone)]
pub struct Tally {
    pub identical: usize,
    pub different: usize,
    pub original_failed: usize,
    /// (option, value) -> cases
    pub mix: BTreeMap<(&'static str, String), usize>,
    /// The seeds of the cases that differ.
    pub different_seeds: Vec<u64>,
}

impl Tally {
    /// No case differs (the original failing is counted apart).
    pub fn all_identical(&self) -> bool {
        self.different == 0
    }
}

/// Cross-checks `n` random cases (seeds `seed`, `seed + 1`, ...), a line
/// each; a case that differs or whose original fails is written with its
/// extra files and the report into `fails/seed-S/`.
pub fn campaign(
    cfg: &Config,
    n: usize,
    seed: u64,
    fails: &Path,
    out: &mut dyn Write,
) -> Result<Tally> {
    let scratch = super::build::private_name(&std::env::temp_dir().join("sphysics-xcheck-random"));
    std::fs::create_dir_all(&scratch).map_err(|e| Error::io(&scratch, e))?;
    let mut t = Tally::default();
    let started = std::time::Instant::now();
    for i in 0..n as u64 {
        let s = seed + i;
        let d = draw(s, &scratch)?;
        let dir = scratch.join(format!("seed-{s}"));
        std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
        let case = dir.join("case.txt");
        std::fs::write(&case, &d.text).map_err(|e| Error::io(&case, e))?;
        let mut with: Vec<PathBuf> = Vec::new();
        for (name, bytes) in &d.extra {
            let p = dir.join(name);
            std::fs::write(&p, bytes).map_err(|e| Error::io(&p, e))?;
            with.push(p);
        }
        let mut c = cfg.clone();
        c.case = case.clone();
        c.with = with;
        c.keep = None;
        let mut report = Vec::new();
        let r = xcheck(&c, &mut report);
        let (word, keep) = t.count(&r, s);
        for (k, v) in &d.options {
            *t.mix.entry((k, v.clone())).or_default() += 1;
        }
        let secs = r.as_ref().map(|s| s.seconds).unwrap_or(0.0);
        let _ = writeln!(
            out,
            "case {} of {n}: seed {s}, base {}: {word} ({secs:.1} s)",
            i + 1,
            d.base
        );
        if keep {
            keep_failed(fails, s, &d, &report, out)?;
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
    let _ = std::fs::remove_dir_all(&scratch);
    t.write_mix(out);
    let _ = writeln!(
        out,
        "RESULT: {n} random cases (seeds {seed}..{}): {} identical, {} different, {} the original failed or hung ({:.0} s){}",
        seed + n as u64 - 1,
        t.identical,
        t.different,
        t.original_failed,
        started.elapsed().as_secs_f64(),
        if t.different_seeds.is_empty() {
            String::new()
        } else {
            format!("; differing seeds: {:?}", t.different_seeds)
        }
    );
    Ok(t)
}

impl Tally {
    /// A random case's verdict counted; its word for the campaign's line,
    /// and whether the case is kept (it differs, or the original failed).
    fn count(&mut self, r: &Result<super::Summary>, s: u64) -> (String, bool) {
        match r {
            Ok(sum) => match &sum.verdict {
                Verdict::Identical => {
                    self.identical += 1;
                    ("IDENTICAL".to_string(), false)
                }
                Verdict::Different => {
                    self.different += 1;
                    self.different_seeds.push(s);
                    (
                        format!("DIFFERENT ({})", sum.first.as_deref().unwrap_or("")),
                        true,
                    )
                }
                Verdict::OriginalFailed(why) => {
                    self.original_failed += 1;
                    (format!("ORIGINAL FAILED ({why})"), true)
                }
            },
            Err(e) => {
                self.different += 1;
                self.different_seeds.push(s);
                (format!("ERROR ({e})"), true)
            }
        }
    }

    /// The campaign's option mix: each option's values with their counts.
    fn write_mix(&self, out: &mut dyn Write) {
        let _ = writeln!(out, "option mix (option: value x cases):");
        let mut last = "";
        let mut row = String::new();
        for ((k, v), c) in &self.mix {
            if *k != last {
                if !row.is_empty() {
                    let _ = writeln!(out, "{row}");
                }
                row = format!("  {k}:");
                last = k;
            }
            row.push_str(&format!(" {v} x{c}"));
        }
        if !row.is_empty() {
            let _ = writeln!(out, "{row}");
        }
    }
}

/// A kept random case: its case file, extra files and cross-check report in
/// `fails/seed-S/`.
fn keep_failed(fails: &Path, s: u64, d: &Drawn, report: &[u8], out: &mut dyn Write) -> Result<()> {
    let f = fails.join(format!("seed-{s}"));
    std::fs::create_dir_all(&f).map_err(|e| Error::io(&f, e))?;
    std::fs::write(f.join("case.txt"), &d.text).map_err(|e| Error::io(&f, e))?;
    for (name, bytes) in &d.extra {
        std::fs::write(f.join(name), bytes).map_err(|e| Error::io(&f, e))?;
    }
    std::fs::write(f.join("xcheck.txt"), report).map_err(|e| Error::io(&f, e))?;
    let _ = writeln!(out, "  kept: {}", f.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_base_splits() {
        for b in BASES {
            let s = split(b.case).unwrap_or_else(|| panic!("{} does not split", b.name));
            assert!(
                first_int(s.body[0]).is_some_and(|g| g == 1 || g == 2),
                "{}",
                b.name
            );
            assert!(
                numbers(s.body[3]).len() >= 2,
                "{}: spacing line {:?}",
                b.name,
                s.body[3]
            );
        }
    }

    #[test]
    fn the_same_seed_draws_the_same_case() {
        let (mut a, mut b) = (Rng::new(7), Rng::new(7));
        assert_eq!(draw_once(&mut a).text, draw_once(&mut b).text);
    }
}
