//! The cross-check's stages after its setup: both generators and their verdict, the original's
//! solver linked, a trial run, ours refusing what the original cannot run, and both solvers compared.

use super::*;

/// xcheck, the generators: both run on the case file and their files are
/// compared; a failure of either ends the check.
pub(super) fn generators(
    cfg: &Config,
    st: &Setup,
    summary: &mut Summary,
    out: &mut dyn Write,
) -> Result<Flow> {
    let Setup {
        tc,
        case_bytes,
        case_name,
        cache,
        tree,
        sc,
        froot,
        fcase,
        ours,
        ..
    } = st;
    // -- the generators
    let t0 = Instant::now();
    let gen_exe = build::generator(tc, tree, cache)?;
    let built = t0.elapsed().as_secs_f64();
    let fgen = run_original(
        &gen_exe,
        fcase,
        Some(case_bytes),
        &froot.join("gen.stdout"),
        &froot.join("gen.stderr"),
        cfg.timeout,
        None,
    )?;
    let text = String::from_utf8_lossy(case_bytes).into_owned();
    let gp = sc.root.join("ours-gen.stdout");
    let gout = std::fs::File::create(&gp).map_err(|e| Error::io(&gp, e))?;
    let ogen = crate::gen::run(
        case_name,
        &text,
        Box::new(std::io::BufWriter::new(gout)),
        ours,
    );
    generator_verdict(&fgen, &ogen, summary, out);
    if summary.verdict != Verdict::Identical {
        return Ok(Flow::Stop);
    }
    screen_for_comparison(&froot.join("gen.stdout"), &fcase.join("gen.stdout"))?;
    screen_for_comparison(&gp, &ours.join("gen.stdout"))?;
    let gen_report = report::compare_generator(fcase, ours)?;
    w(
        out,
        format!("generator: {} (build {built:.1} s)", gen_report.line),
    );
    if !gen_report.identical {
        let _ = write!(out, "{}", gen_report.detail);
        summary.verdict = Verdict::Different;
        summary.first = gen_report.first.clone();
        summary.first_step = Some(0);
    }

    Ok(Flow::Go)
}

/// xcheck, the generators' outcomes: where either failed, the verdict.
pub(super) fn generator_verdict(
    fgen: &Ran,
    ogen: &Result<()>,
    summary: &mut Summary,
    out: &mut dyn Write,
) {
    match (fgen, ogen) {
        (Ran::Failed(why), Err(e)) => {
            w(
                out,
                format!("generator: the original failed ({why}); ours refused the case too: {e}"),
            );
            summary.verdict = Verdict::OriginalFailed(format!("generator: {why}"));
        }
        (Ran::Failed(why), Ok(())) => {
            w(
                out,
                format!("generator: the original failed ({why}); ours wrote the case"),
            );
            summary.verdict = Verdict::OriginalFailed(format!("generator: {why}"));
        }
        (Ran::Ok, Err(e)) => {
            w(
                out,
                format!("generator: ours refused a case the original accepted: {e}"),
            );
            summary.verdict = Verdict::Different;
            summary.first = Some(format!("generator: {e}"));
            summary.first_step = Some(0);
        }
        (Ran::Ok, Ok(())) => {}
    }
}

/// xcheck, the original solver: linked from the routines its generator
/// chose, at the precision it chose.
pub(super) fn link_solver(st: &Setup, out: &mut dyn Write) -> Result<PathBuf> {
    let Setup {
        tc,
        case_name,
        cache,
        tree,
        fcase,
        fsrc,
        ..
    } = st;
    // -- the original solver, linked from what its generator chose
    let prec_path = fsrc.join(build::PRECISION_FILE);
    let precision = std::fs::read(&prec_path).map_err(|_| {
        Error::file(
            case_name.clone(),
            format!(
                "the original generator wrote no {} into its solver folder: does the case \
                 file choose compiler 1 (gfortran)? The reference build is gfortran's",
                build::PRECISION_FILE
            ),
        )
    })?;
    let mak_path = fcase.join("SPHYSICS.mak");
    let mak = std::fs::read_to_string(&mak_path).map_err(|e| Error::io(&mak_path, e))?;
    let routines = build::routines_of_makefile(&mak).ok_or_else(|| {
        Error::file(
            mak_path.display().to_string(),
            "names no objects (no `objects=` list)",
        )
    })?;
    let t1 = Instant::now();
    let solver = build::SolverSources::new(tc, tree, cache, &precision)?;
    let solver_exe = solver.link(&routines)?;
    w(
        out,
        format!(
            "solver:   {} routines linked ({:.1} s): {}",
            routines.len(),
            t1.elapsed().as_secs_f64(),
            solver_exe.display()
        ),
    );

    Ok(solver_exe)
}

/// xcheck, the trial run: how long the first N steps take (their times),
/// or, where ours refuses the run, whether the original runs it (the
/// verdict is then made here: None).
pub(super) fn trial(
    cfg: &Config,
    st: &Setup,
    solver_exe: &Path,
    summary: &mut Summary,
    out: &mut dyn Write,
) -> Result<Option<Vec<f32>>> {
    let Setup { sc, ours, .. } = st;
    // -- the trial run: how long the first N steps take
    let trial = sc.root.join("trial");
    copy_files(ours, &trial)?;
    // the case's own tmax: the trial stops after N steps or there
    rewrite_indat(&trial, None)?;
    let trial_run = run_ours(&trial, cfg.threads, cfg.fast_tolerance, Some(cfg.steps));
    if trial_run.is_ok() {
        let _ = std::fs::remove_dir_all(&trial);
    }
    match trial_run {
        Ok(t) => Ok(Some(t)),
        Err(e) => {
            ours_refused(cfg, st, solver_exe, &trial, &e, summary, out)?;
            Ok(None)
        }
    }
}

/// xcheck, where ours refused the run: whether the original runs it (its
/// own tmax, stopped after N frames), the frames both wrote compared, and
/// the verdict.
pub(super) fn ours_refused(
    cfg: &Config,
    st: &Setup,
    solver_exe: &Path,
    trial: &Path,
    e: &Error,
    summary: &mut Summary,
    out: &mut dyn Write,
) -> Result<()> {
    let Setup { froot, fcase, .. } = st;
    // Does the original run it? Its own tmax, stopped after N frames.
    w(out, format!("solver:   ours refused the run: {e}"));
    rewrite_indat(fcase, None)?;
    let overrun = fcase.join(format!("PART_{:04}", cfg.steps + 1));
    let fsol = run_original(
        solver_exe,
        fcase,
        None,
        &fcase.join("run.stdout"),
        &froot.join("run.stderr"),
        cfg.timeout,
        Some(&overrun),
    )?;
    let frames = (1..=cfg.steps)
        .take_while(|k| fcase.join(format!("PART_{k:04}")).exists())
        .count();
    // The trial ran with the same INDAT as the original here: the
    // frames both wrote before stopping are compared.
    let ours_frames = (1..=cfg.steps)
        .take_while(|k| trial.join(format!("PART_{k:04}")).exists())
        .count();
    let both = frames.min(ours_frames);
    let parted = (1..=both).find_map(|k| {
        let name = format!("PART_{k:04}");
        let f = crate::diff::compare_files(&fcase.join(&name), &trial.join(&name));
        (!f.is_identical()).then(|| (k, report::first_of(&f)))
    });
    let _ = std::fs::remove_dir_all(trial);
    if let Some((k, first)) = parted {
        w(
            out,
            format!("solver:   the frames part at step {k}: {first}"),
        );
        summary.verdict = Verdict::Different;
        summary.first = Some(first);
        summary.first_step = Some(k as i32);
        return Ok(());
    }
    w(
        out,
        format!("solver:   the {both} frames both wrote before stopping are identical"),
    );
    summary.verdict = refusal_verdict(cfg, fcase, &fsol, frames, e, summary, out);
    Ok(())
}

/// xcheck, the verdict where ours refused the run and the frames both
/// wrote agree: the run goes NaN, the original failed or stopped too, or
/// ours refused what the original ran.
pub(super) fn refusal_verdict(
    cfg: &Config,
    fcase: &Path,
    fsol: &Ran,
    frames: usize,
    e: &Error,
    summary: &mut Summary,
    out: &mut dyn Write,
) -> Verdict {
    let nan_at = (1..=frames).find(|k| {
        std::fs::read(fcase.join(format!("PART_{k:04}")))
            .is_ok_and(|b| b.windows(3).any(|w| w.eq_ignore_ascii_case(b"nan")))
    });
    match fsol {
        // Our health check stops a run whose particles go NaN; the
        // original writes the NaN frames on. Not a difference of the
        // port: the case itself blows up.
        _ if nan_at.is_some() && e.message.contains("numerically wrong") => {
            let k = nan_at.unwrap_or(0);
            w(
                out,
                format!("solver:   the original wrote NaN from frame {k} on"),
            );
            Verdict::OriginalFailed(format!(
                "the run goes NaN: the original writes NaN from frame {k} on, ours stops: {e}"
            ))
        }
        Ran::Failed(why) if frames < cfg.steps as usize => {
            w(
                out,
                format!("solver:   the original failed too ({frames} frames): {why}"),
            );
            Verdict::OriginalFailed(format!("solver: {why} (and ours refused: {e})"))
        }
        // it stopped by itself (a Fortran STOP exits 0) before N steps
        Ran::Ok if frames < cfg.steps as usize => {
            let said = last_words(&fcase.join("run.stdout"));
            w(
                out,
                format!("solver:   the original stopped too, after {frames} frames: {said}"),
            );
            Verdict::OriginalFailed(format!(
                "solver: the original stopped after {frames} frames ({said}); ours refused: {e}"
            ))
        }
        _ => {
            w(out, format!("solver:   the original ran ({frames} frames)"));
            summary.first = Some(format!("solver: ours refused the run: {e}"));
            Verdict::Different
        }
    }
}

/// xcheck, both solvers over the N steps, and their outputs compared step
/// by step.
pub(super) fn both_solvers(
    cfg: &Config,
    st: &Setup,
    solver_exe: &Path,
    times: &[f32],
    summary: &mut Summary,
    out: &mut dyn Write,
) -> Result<()> {
    let Setup {
        froot, fcase, ours, ..
    } = st;
    let n = times.len().min(cfg.steps.max(0) as usize);
    let tmax = tmax_for_steps(times, n);
    for d in [&fcase, &ours] {
        rewrite_indat(d, Some(tmax))?;
    }
    w(
        out,
        format!(
            "steps:    {n} (INDAT: tmax {tmax:e}, out 0, first output time 0, in both folders)"
        ),
    );

    // -- both solvers
    let t2 = Instant::now();
    let fsol = run_original(
        solver_exe,
        fcase,
        None,
        &fcase.join("run.stdout"),
        &froot.join("run.stderr"),
        cfg.timeout,
        Some(&fcase.join(format!("PART_{:04}", n + 1))),
    )?;
    let t_orig = t2.elapsed().as_secs_f64();
    let t3 = Instant::now();
    let osol = run_ours(ours, cfg.threads, cfg.fast_tolerance, None);
    let t_ours = t3.elapsed().as_secs_f64();
    w(
        out,
        format!("ran:      original {t_orig:.2} s, ours {t_ours:.2} s"),
    );
    if let Ran::Failed(why) = &fsol {
        w(out, format!("solver: the original failed: {why}"));
    }
    if let Err(e) = &osol {
        w(out, format!("solver: ours stopped: {e}"));
    }
    summary.steps = n as i32;
    let rep = report::compare_steps(fcase, ours, n, cfg.fast_tolerance, out)?;
    if !rep.identical {
        if summary.verdict == Verdict::Identical {
            summary.first = rep.first.clone();
            summary.first_step = rep.first_step;
        }
        summary.verdict = Verdict::Different;
    }
    match (&fsol, &osol) {
        (Ran::Failed(why), _) => {
            summary.verdict = Verdict::OriginalFailed(format!("solver: {why}"))
        }
        (Ran::Ok, Err(e)) => {
            summary.verdict = Verdict::Different;
            summary.first.get_or_insert(format!("solver: {e}"));
        }
        _ => {}
    }
    Ok(())
}
