//! The cross-check's runs: a scratch folder, the original's generator and solver run there, ours
//! run in-process beside them, INDAT's time lines set for a short run, the screens made comparable.

use super::*;

/// A scratch folder, removed on drop unless it is the user's `--keep`.
pub(super) struct Scratch {
    pub(super) root: PathBuf,
    pub(super) remove: bool,
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if self.remove {
            let _ = std::fs::remove_dir_all(&self.root);
        }
    }
}

pub(super) fn scratch(keep: Option<&Path>) -> Result<Scratch> {
    match keep {
        Some(k) => {
            if k.exists()
                && std::fs::read_dir(k)
                    .map_err(|e| Error::io(k, e))?
                    .next()
                    .is_some()
            {
                return Err(Error::file(
                    k.display().to_string(),
                    "--keep needs a new or empty folder (the runs are written into it)",
                ));
            }
            std::fs::create_dir_all(k).map_err(|e| Error::io(k, e))?;
            Ok(Scratch {
                root: k.to_path_buf(),
                remove: false,
            })
        }
        None => {
            let root = build::private_name(&std::env::temp_dir().join("sphysics-xcheck"));
            std::fs::create_dir_all(&root).map_err(|e| Error::io(&root, e))?;
            Ok(Scratch { root, remove: true })
        }
    }
}

/// How a program run of the original ended.
pub(super) enum Ran {
    Ok,
    Failed(String),
}

/// Runs `exe` in `cwd` with `stdin` bytes, stdout to `stdout_file`, stderr
/// kept for the message; killed after `timeout`, or as soon as the file
/// `overrun` appears (a frame past the last step asked for: a run that
/// does not reach tmax, e.g. with a time step of 0, would otherwise fill
/// the disk with frames until the timeout).
pub(super) fn run_original(
    exe: &Path,
    cwd: &Path,
    stdin: Option<&[u8]>,
    stdout_file: &Path,
    stderr_file: &Path,
    timeout: Duration,
    overrun: Option<&Path>,
) -> Result<Ran> {
    let out = std::fs::File::create(stdout_file).map_err(|e| Error::io(stdout_file, e))?;
    let err = std::fs::File::create(stderr_file).map_err(|e| Error::io(stderr_file, e))?;
    let mut child = Command::new(exe)
        .current_dir(cwd)
        .stdin(if stdin.is_some() {
            Stdio::piped()
        } else {
            Stdio::null()
        })
        .stdout(out)
        .stderr(err)
        .spawn()
        .map_err(|e| Error::file(exe.display().to_string(), format!("cannot start: {e}")))?;
    if let Some(bytes) = stdin {
        let mut pipe = child.stdin.take().expect("stdin was piped");
        // The generator may stop reading early (a bad line): a broken pipe
        // is then no error of ours.
        let _ = pipe.write_all(bytes);
    }
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().map_err(|e| Error::io(exe, e))? {
            break s;
        }
        if let Some(p) = overrun.filter(|p| p.exists()) {
            let _ = child.kill();
            let _ = child.wait();
            return Ok(Ran::Failed(format!(
                "{} ran past the steps asked for (it wrote {}: tmax is never reached; killed)",
                exe.file_name().unwrap_or_default().to_string_lossy(),
                p.file_name().unwrap_or_default().to_string_lossy()
            )));
        }
        if start.elapsed() > timeout {
            let _ = child.kill();
            let _ = child.wait();
            return Ok(Ran::Failed(format!(
                "{} did not finish within {} s (killed)",
                exe.file_name().unwrap_or_default().to_string_lossy(),
                timeout.as_secs()
            )));
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    if status.success() {
        return Ok(Ran::Ok);
    }
    let text = std::fs::read_to_string(stderr_file).unwrap_or_default();
    // the runtime's message, not its backtrace
    let tail: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !(l.is_empty() || l.starts_with('#') || l.starts_with("at ")))
        .collect();
    let tail = tail[tail.len().saturating_sub(4)..].join(" | ");
    Ok(Ran::Failed(format!(
        "{} exited with {status}{}",
        exe.file_name().unwrap_or_default().to_string_lossy(),
        if tail.is_empty() {
            String::new()
        } else {
            format!(": {tail}")
        }
    )))
}

/// The last non-blank line of a file (what a program said before it stopped).
pub(super) fn last_words(p: &Path) -> String {
    std::fs::read_to_string(p)
        .ok()
        .and_then(|t| {
            t.lines()
                .rev()
                .map(str::trim)
                .find(|l| !l.is_empty())
                .map(str::to_string)
        })
        .unwrap_or_default()
}

/// Copies every regular file of `from` into `to`.
pub(super) fn copy_files(from: &Path, to: &Path) -> Result<()> {
    std::fs::create_dir_all(to).map_err(|e| Error::io(to, e))?;
    for e in std::fs::read_dir(from).map_err(|e| Error::io(from, e))? {
        let e = e.map_err(|e| Error::io(from, e))?;
        if e.file_type()
            .map_err(|er| Error::io(e.path(), er))?
            .is_file()
        {
            std::fs::copy(e.path(), to.join(e.file_name()))
                .map_err(|er| Error::io(e.path(), er))?;
        }
    }
    Ok(())
}

/// Sets tmax (unless None), out = 0 and the first output time 0 in an INDAT
/// text; its line ends are kept.
pub fn set_time_lines(indat: &str, tmax: Option<f32>) -> Result<String> {
    let eol = if indat.contains("\r\n") { "\r\n" } else { "\n" };
    let mut lines: Vec<String> = indat.lines().map(str::to_string).collect();
    if lines.len() < INDAT_TREC_LINE {
        return Err(Error::file(
            "INDAT",
            format!(
                "has {} lines, fewer than the {INDAT_TREC_LINE} the time lines need",
                lines.len()
            ),
        ));
    }
    // shortest text that reads back as the same binary32 value
    if let Some(tmax) = tmax {
        lines[INDAT_TMAX_LINE - 1] = format!("{tmax:e}");
    }
    lines[INDAT_OUT_LINE - 1] = "0.0".into();
    lines[INDAT_TREC_LINE - 1] = "0.0".into();
    let mut s = lines.join(eol);
    s.push_str(eol);
    Ok(s)
}

pub(super) fn rewrite_indat(dir: &Path, tmax: Option<f32>) -> Result<()> {
    let p = dir.join("INDAT");
    let text = std::fs::read_to_string(&p).map_err(|e| Error::io(&p, e))?;
    std::fs::write(&p, set_time_lines(&text, tmax)?).map_err(|e| Error::io(&p, e))
}

/// A tmax that ends a run after exactly `n` of the step end times `t`
/// (time after step 1, 2, ...): halfway between the ends of steps n-1 and n.
pub fn tmax_for_steps(t: &[f32], n: usize) -> f32 {
    match n {
        0 => 0.0,
        1 => t[0],
        _ => (0.5 * (f64::from(t[n - 2]) + f64::from(t[n - 1]))) as f32,
    }
}

/// Our solver in `dir` (screen lines to run.stdout), in-process.
pub(super) fn run_ours(
    dir: &Path,
    threads: usize,
    fast: bool,
    stop_after: Option<i32>,
) -> Result<Vec<f32>> {
    let kind = crate::solver::precision_of(dir, None)?;
    let p = dir.join("run.stdout");
    let scr = std::fs::File::create(&p).map_err(|e| Error::io(&p, e))?;
    let times = std::sync::Arc::new(std::sync::Mutex::new(Vec::new()));
    let t2 = times.clone();
    let observer: crate::solver::Progress = Box::new(move |t, _tmax, _step| {
        t2.lock().expect("not poisoned").push(t);
    });
    let sw = crate::solver::parameters::Switches {
        threads,
        fast,
        stop_after,
        ..Default::default()
    };
    crate::solver::run_observed(
        dir,
        kind,
        Box::new(std::io::BufWriter::new(scr)),
        sw,
        Some(observer),
        &crate::probes::InFolder,
    )?;
    let v = times.lock().expect("not poisoned").clone();
    Ok(v)
}

/// The generators' screen output as compared. Two lines differ by design:
/// the original says it opens its solver's precision include, ours that it
/// writes the PRECISION record (both left out); and after a wall's height
/// (`Zwall ??`) the original prints the wall's first row index before it
/// sets it, whatever its stack held (ours prints 0): that last number is
/// shown as `<unset>` on both sides.
pub(super) fn screen_for_comparison(from: &Path, to: &Path) -> Result<()> {
    let bytes = std::fs::read(from).map_err(|e| Error::io(from, e))?;
    let mut kept = Vec::with_capacity(bytes.len());
    let mut after_zwall = false;
    for line in bytes.split_inclusive(|&b| b == b'\n') {
        let l = String::from_utf8_lossy(line);
        if l.contains("precision_kind.2D") || l.contains("Writing PRECISION") {
            continue;
        }
        if after_zwall && l.split_whitespace().count() == 4 {
            let body = l.trim_end_matches(['\r', '\n']);
            // the number and the blanks of its field (its width follows its value)
            let t = body.trim_end();
            let head = t[..t.rfind(' ').map_or(0, |i| i + 1)].trim_end();
            kept.extend_from_slice(head.as_bytes());
            kept.extend_from_slice(b" <unset>");
            kept.extend_from_slice(&line[body.len()..]);
        } else {
            kept.extend_from_slice(line);
        }
        after_zwall = l.trim() == "Zwall ??";
    }
    std::fs::write(to, kept).map_err(|e| Error::io(to, e))
}
