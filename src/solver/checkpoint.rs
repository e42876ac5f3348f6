//! Exact checkpoints (`CHECKPOINT` in the case folder): an addition to the
//! original.
//!
//! The original's restart (i_restartRun = 1 or 3) reads the state back
//! from the last PART file, whose values have eight significant digits, so
//! a restarted run differs from the uninterrupted one after the restart
//! frame. When a run is interrupted (SIGINT, SIGTERM), the solver also
//! saves its whole state between the two steps where it stops: every
//! COMMON variable ([`Common`] serialises as a whole), the routine
//! selection, the step locals kept across steps, the main loop's detailed-
//! output counters, the health checks' memory, the probes' sampling state,
//! the length of every log it has open, and fast mode's neighbour list
//! (whose order the sums follow). `sphysics2d --resume` reads it
//! back, cuts the logs to those lengths, reopens them for appending and
//! goes on with the next step: every output file is then the same, byte
//! for byte, as if the run had never stopped.
//!
//! The file is a header line naming the checkpoint format and the
//! program's version, a CRC-32 of the rest, and the state encoded with
//! postcard (serde, compact variable-length integers, floats as their
//! little-endian bits, so every value comes back bit for bit). It is
//! written atomically like the frames and removed when a run completes.
//! It is tied to the format and to this program's version: a checkpoint of
//! another format (format 1, whose header names no format, was bincode)
//! or another version, a damaged one, or one of the other precision or mode is
//! refused with a message naming the file.

use super::common::Common;
use super::health::Health;
use super::moving_obj::SampledPaddle;
use super::observer::ObserverState as ProbeState;
use super::parameters::Options;
use super::real::Real;
use super::Sph;
use crate::error::{Error, Result};

/// The checkpoint's file name in the case folder.
pub const FILE: &str = "CHECKPOINT";

/// How every header line starts, whatever its format.
const HEADER_START: &str = "sphysics-rs checkpoint, ";

/// The encoding of the body: raised whenever the way the state is written
/// changes. Format 1 (no `format` field in its header) was bincode 1.3;
/// format 2 the state as one struct of all COMMON blocks, before it was
/// split into parts (the same values in another order); format 3 the MLS
/// moment matrices as 3 x 3 (now their upper triangles).
const FORMAT: u32 = 4;

/// The first bytes of a checkpoint: the format, raised whenever the state's
/// layout changes (a test holds the layout's fingerprint), and the
/// program's version.
const MAGIC: &[u8] = concat!(
    "sphysics-rs checkpoint, format 4, version ",
    env!("CARGO_PKG_VERSION"),
    "\n"
)
.as_bytes();

/// The format a header line names (1 for the headers before formats were
/// numbered), or None if the line is not a checkpoint header at all.
fn header_format(line: &str) -> Option<u32> {
    let rest = line.strip_prefix(HEADER_START)?;
    match rest.strip_prefix("format ") {
        Some(f) => f.split(',').next()?.trim().parse().ok(),
        None if rest.starts_with("version ") => Some(1),
        None => None,
    }
}

/// The main loop's own variables between two steps (the detailed-output
/// clock and count).
#[derive(Debug, Clone, Copy, Default, serde::Serialize, serde::Deserialize)]
pub struct LoopState {
    pub tdetail: f32,
    pub ngrabdet: i32,
}

/// Everything a run needs to go on from between two steps.
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(bound = "")]
struct Checkpoint<X: Real> {
    kind_xz: i32,
    fast: bool,
    c: Common<X>,
    opt: Options,
    ddt_p: f32,
    ddt_c: f32,
    sampled_paddle: Option<SampledPaddle>,
    health: Health,
    main_loop: LoopState,
    probes: Option<ProbeState>,
    files: Vec<(i32, String, u64)>,
    backend: super::backend::Saved<X>,
}

impl<X: Real> Sph<X> {
    /// The stop on a signal between two steps: every log is flushed by the
    /// caller ([`super::run`] flushes on any error); RESTART already names
    /// the last complete frame, which is where a restart goes on from.
    pub fn interrupted(&mut self, sig: i32) -> Error {
        let _ = self.io.flush_live();
        let c = &self.c;
        let name = match sig {
            2 => "SIGINT".to_string(),
            15 => "SIGTERM".to_string(),
            s => format!("signal {}", s),
        };
        let from_frame = if c.clock.ngrab > 0 {
            format!(
                "RESTART names the last frame PART_{}: to continue from it, set i_restartRun \
                 to 1 in INDAT (or regenerate with i_restartRun = 3) and run again",
                crate::fortran::edit::im(c.clock.ngrab, 4, 4)
            )
        } else {
            "no frame was written yet: run again from the start".to_string()
        };
        let resume = if self.health.checkpoint_failed {
            from_frame
        } else {
            format!(
                "to continue exactly from here, run again with --resume (the state is in {}); \
                 or, as the original, {}",
                FILE, from_frame
            )
        };
        Error {
            file: "sphysics2d".into(),
            line: None,
            message: format!(
                "interrupted by {} at simulated time {:e} (step {}); {}",
                name, c.clock.time, c.clock.itime, resume
            ),
            signal: Some(sig),
        }
    }

    /// Save the state between two steps (see the module doc); flushes every
    /// open file first, so the recorded lengths are what is on disk.
    pub fn write_checkpoint(
        &mut self,
        main_loop: LoopState,
        probes: Option<ProbeState>,
    ) -> Result<()> {
        let files = self.io.open_files()?;
        let ck = Checkpoint {
            kind_xz: X::KIND,
            fast: self.switches.fast,
            c: self.c.clone(),
            opt: self.opt,
            ddt_p: self.ddt_p,
            ddt_c: self.ddt_c,
            sampled_paddle: self.sampled_paddle.clone(),
            health: self.health.clone(),
            main_loop,
            probes,
            files,
            backend: self.take_saved(),
        };
        let body = postcard::to_allocvec(&ck);
        self.restore_saved(ck.backend);
        let body =
            body.map_err(|e| Error::file(FILE, format!("cannot encode the state: {}", e)))?;
        let mut data = Vec::with_capacity(MAGIC.len() + 4 + body.len());
        data.extend_from_slice(MAGIC);
        data.extend_from_slice(&crc32fast::hash(&body).to_le_bytes());
        data.extend_from_slice(&body);
        self.io.write_file(FILE, &data)
    }

    /// Restore the state of the case folder's checkpoint and reopen its
    /// logs; returns the main loop's variables and the probes' state.
    pub fn read_checkpoint(&mut self) -> Result<(LoopState, Option<ProbeState>)> {
        let p = self.io.dir.join(FILE);
        let data = std::fs::read(&p).map_err(|e| {
            Error::file(
                FILE,
                format!(
                    "cannot read it ({}): --resume goes on from the checkpoint an interrupted \
                     run leaves in its folder",
                    e
                ),
            )
        })?;
        let ck: Checkpoint<X> = decode(&data)?;
        if ck.kind_xz != X::KIND {
            return Err(Error::file(
                FILE,
                format!(
                    "the checkpoint was written with kind_XZ = {} positions, this run has {} \
                     (PRECISION or --precision)",
                    ck.kind_xz,
                    X::KIND
                ),
            ));
        }
        if ck.fast != self.switches.fast {
            let mode = |f: bool| {
                if f {
                    "fast mode (--fast)"
                } else {
                    "the faithful mode"
                }
            };
            return Err(Error::file(
                FILE,
                format!(
                    "the checkpoint was written in {}: resume it in the same mode, not in {}",
                    mode(ck.fast),
                    mode(self.switches.fast)
                ),
            ));
        }
        self.io.reopen_files(&ck.files)?;
        self.c = ck.c;
        self.opt = ck.opt;
        self.ddt_p = ck.ddt_p;
        self.ddt_c = ck.ddt_c;
        self.sampled_paddle = ck.sampled_paddle;
        self.health = ck.health;
        self.restore_saved(ck.backend);
        Ok((ck.main_loop, ck.probes))
    }

    /// Remove a checkpoint left by an earlier run (a new run from INDAT, or
    /// one that completed, makes it stale).
    pub fn remove_checkpoint(&self) -> Result<()> {
        let p = self.io.dir.join(FILE);
        match std::fs::remove_file(&p) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(Error::io(&p, e)),
            _ => Ok(()),
        }
    }
}

/// A checkpoint file's bytes decoded: its header (format and version),
/// its checksum and its state, each refused with the reason it cannot be
/// resumed from.
fn decode<X: Real>(data: &[u8]) -> Result<Checkpoint<X>> {
    let damaged = |why: String| {
        Error::file(
            FILE,
            format!(
                "{}: it cannot be resumed from (restart from the last frame instead: \
                 i_restartRun = 1 in INDAT)",
                why
            ),
        )
    };
    let Some(rest) = data.strip_prefix(MAGIC) else {
        let first = data.split(|&b| b == b'\n').next().unwrap_or(&[]);
        let first = String::from_utf8_lossy(&first[..first.len().min(80)]).into_owned();
        let expected = String::from_utf8_lossy(MAGIC).trim_end().to_string();
        return Err(damaged(match header_format(&first) {
            Some(f) if f != FORMAT => format!(
                "written in checkpoint format {} ({:?}), and this sphysics2d reads only \
                 format {} ({:?})",
                f, first, FORMAT, expected
            ),
            Some(_) => format!(
                "not a checkpoint of this version of sphysics2d (it starts {:?}, expected \
                 {:?})",
                first, expected
            ),
            None => format!(
                "not a checkpoint of sphysics2d (it starts {:?}, expected {:?})",
                first, expected
            ),
        }));
    };
    if rest.len() < 4 {
        return Err(damaged("the file is cut short".into()));
    }
    let (sum, body) = rest.split_at(4);
    if crc32fast::hash(body).to_le_bytes() != sum {
        return Err(damaged(
            "its checksum does not match: the file is damaged".into(),
        ));
    }
    let (ck, left): (Checkpoint<X>, &[u8]) = postcard::take_from_bytes(body)
        .map_err(|e| damaged(format!("its state does not read back ({})", e)))?;
    if !left.is_empty() {
        return Err(damaged(format!(
            "its state does not read back ({} bytes left over after it)",
            left.len()
        )));
    }
    Ok(ck)
}

#[cfg(test)]
mod tests {
    use super::*;
    use sha2::Digest;

    /// The state's layout (every part, field, name and order, as serde
    /// sees it) as a short fingerprint: postcard writes the values in this
    /// order without their names, so a checkpoint of another layout would
    /// read back as other values.
    fn layout_fingerprint() -> String {
        let mut c = Common::<f64>::default();
        c.alloc(1);
        let text = toml::to_string(&c).expect("the state as TOML");
        let names: Vec<&str> = text
            .lines()
            .filter_map(|l| l.split_once(" = ").map(|(k, _)| k).or(Some(l)))
            .filter(|k| !k.is_empty())
            .collect();
        let digest = sha2::Sha256::digest(names.join("\n").as_bytes());
        digest[..8].iter().map(|b| format!("{:02x}", b)).collect()
    }

    #[test]
    fn a_changed_state_layout_raises_the_format() {
        // When this fails, the parts of Common changed: raise FORMAT (and
        // the header in MAGIC), then put the new fingerprint here.
        assert_eq!(
            (FORMAT, layout_fingerprint().as_str()),
            (4, "31335d5a3a9999d2"),
            "the state's layout changed: raise checkpoint::FORMAT"
        );
        assert!(std::str::from_utf8(MAGIC)
            .unwrap()
            .contains(&format!("format {},", FORMAT)));
    }
}
