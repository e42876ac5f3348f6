//! One random case drawn over the option space: the numerical options, the geometry of one of the
//! project's example cases (its lattice and spacing scaled), the times and the Riemann solver, in
//! the case file's order.

use super::*;

pub(super) fn draw_once(rng: &mut Rng) -> Drawn {
    let base = &BASES[rng.below(BASES.len())];
    let sp = split(base.case).expect("the project's example cases have the usual layout");
    let mut o: Vec<(&'static str, String)> = Vec::new();
    let mut l: Vec<String> = Vec::new();
    let put = |l: &mut Vec<String>, v: String, what: &str| l.push(format!("{v:<18} {what}"));
    let ph = draw_physics(rng, &mut l);
    l.insert(ph.h_swl_at, sp.h_swl.to_string());
    let lattice = rng.pick(&[1, 2]);
    let scale = rng.pick(&[1.0, 1.0, 1.25, 1.5]);
    for (k, b) in sp.body.iter().enumerate() {
        match k {
            // the geometry choice, then (box and beach) the lattice, the
            // tank, the spacing
            1 => put(&mut l, lattice.to_string(), "lattice"),
            3 => {
                let d = numbers(b);
                let (dx, dz) = (d[0] * scale, d.get(1).copied().unwrap_or(d[0]) * scale);
                put(&mut l, format!("{dx},{dz}"), "spacing dx, dz");
            }
            _ => l.push(b.to_string()),
        }
    }
    put(
        &mut l,
        "1.0,0.01".into(),
        "tmax, out (the harness sets both)",
    );
    put(&mut l, "0.".into(), "first output time");
    put(&mut l, "0.,1.0,-1.0".into(), "detailed output (none)");
    let tm = draw_time_and_riemann(rng, &mut l, &mut o, sp.dt, ph.visc, ph.bc);
    let Physics {
        start,
        kernel,
        alg,
        filter,
        kc,
        visc,
        vort,
        eos,
        coef,
        bc,
        ..
    } = ph;
    let TimeDraws {
        var,
        cfl,
        hc,
        riemann,
        prec,
    } = tm;
    o.extend([
        ("start", start.to_string()),
        ("kernel", kernel.to_string()),
        ("stepping", alg.to_string()),
        ("filter", filter.to_string()),
        ("kernel correction", kc.to_string()),
        ("viscosity", visc.to_string()),
        ("vorticity", vort.to_string()),
        ("EoS", eos.to_string()),
        ("coefficient", coef.to_string()),
        ("boundary", bc.to_string()),
        ("lattice", lattice.to_string()),
        ("spacing scale", scale.to_string()),
        ("variable dt", u8::from(var).to_string()),
        ("CFL", cfl.to_string()),
        ("h coefficient", hc.to_string()),
        ("Riemann", riemann.to_string()),
        ("precision", prec.to_string()),
    ]);
    Drawn {
        text: l.join("\n") + "\n",
        base: base.name,
        extra: base.extra.to_vec(),
        options: o,
    }
}

/// draw_once's numerical options, in the case file's order (their lines
/// pushed to `l`), and where the still-water depth's line goes among them.
pub(super) struct Physics {
    start: i32,
    kernel: i32,
    alg: i32,
    filter: i32,
    kc: i32,
    visc: i32,
    vort: u8,
    eos: i32,
    coef: i32,
    bc: i32,
    h_swl_at: usize,
}

/// draw_once's time options and Riemann solver.
pub(super) struct TimeDraws {
    var: bool,
    cfl: &'static str,
    hc: &'static str,
    riemann: i32,
    prec: i32,
}

/// draw_once: run type, kernel, stepping, filter, kernel correction,
/// viscosity, vorticity, equation of state, sound speed and walls.
pub(super) fn draw_physics(rng: &mut Rng, l: &mut Vec<String>) -> Physics {
    let put = |l: &mut Vec<String>, v: String, what: &str| l.push(format!("{v:<18} {what}"));
    let start = if rng.chance(20) { 2 } else { 0 };
    put(
        l,
        start.to_string(),
        "run type (0 new, 2 new with checkpoints)",
    );
    let kernel = rng.pick(&[1, 2, 3, 5]);
    put(l, kernel.to_string(), "kernel");
    let alg = if rng.chance(5) {
        4
    } else {
        rng.pick(&[1, 1, 2, 3, 3])
    };
    put(l, alg.to_string(), "time stepping");
    if alg == 2 {
        put(
            l,
            rng.pick(&[10, 40, 50]).to_string(),
            "Verlet: Euler step interval",
        );
    }
    let filter = rng.pick(&[0, 1, 2]);
    put(l, filter.to_string(), "density filter");
    if filter > 0 {
        put(l, rng.pick(&[5, 10, 30]).to_string(), "filter interval");
    }
    let kc = rng.pick(&[0, 1, 2]);
    put(l, kc.to_string(), "kernel correction");
    let visc = rng.pick(&[1, 2, 3]);
    put(l, visc.to_string(), "viscosity model");
    let vval = if visc == 1 {
        rng.pick(&["0.01", "0.08", "0.3"])
    } else {
        "1.0e-6"
    };
    put(l, vval.into(), "viscosity value");
    let vort = u8::from(rng.chance(20));
    put(l, vort.to_string(), "vorticity output");
    let eos = if rng.chance(20) { 3 } else { 1 };
    put(l, eos.to_string(), "equation of state");
    let h_swl_at = l.len();
    let coef = rng.pick(&[10, 16, 20, 30]);
    put(l, coef.to_string(), "sound-speed coefficient");
    let bc = rng.pick(&[1, 2]);
    put(l, bc.to_string(), "wall treatment");
    let bcv = if bc == 1 {
        rng.pick(&["0.0", "1.0e-5", "2.0e-4"]).to_string()
    } else if alg == 2 {
        "1".into()
    } else {
        rng.pick(&[1, 5, 15]).to_string()
    };
    put(l, bcv.clone(), "wall viscosity or correction interval");
    Physics {
        start,
        kernel,
        alg,
        filter,
        kc,
        visc,
        vort,
        eos,
        coef,
        bc,
        h_swl_at,
    }
}

/// draw_once: the first time step and whether it varies, CFL, h
/// coefficient, Riemann solver (with its TVD choice noted in `o`),
/// compiler and precision.
pub(super) fn draw_time_and_riemann(
    rng: &mut Rng,
    l: &mut Vec<String>,
    o: &mut Vec<(&'static str, String)>,
    first_dt: f64,
    visc: i32,
    bc: i32,
) -> TimeDraws {
    let put = |l: &mut Vec<String>, v: String, what: &str| l.push(format!("{v:<18} {what}"));
    let var = !rng.chance(20);
    let dt = if var {
        first_dt
    } else {
        rng.pick(&[2.0e-5, 5.0e-5])
    };
    put(
        l,
        format!("{dt:e},{}", u8::from(var)),
        "first dt, variable dt",
    );
    let cfl = rng.pick(&["0.1", "0.2", "0.3"]);
    put(l, cfl.into(), "CFL number");
    let hc = rng.pick(&["0.92", "1.0", "1.2", "1.3"]);
    put(l, hc.into(), "smoothing length coefficient");
    let riemann = if visc == 1 {
        0
    } else if bc == 1 {
        rng.pick(&[0, 0, 1, 2])
    } else {
        rng.pick(&[0, 0, 2])
    };
    put(l, riemann.to_string(), "Riemann solver");
    if riemann > 0 {
        let tvd = rng.pick(&[0, 1]);
        let beta = rng.pick(&["1.0", "1.3", "1.5"]);
        put(l, format!("{tvd},{beta}"), "TVD, beta_lim");
        o.push(("TVD", tvd.to_string()));
    }
    put(l, "1".into(), "compiler: gfortran");
    let prec = rng.pick(&[1, 2]);
    put(l, prec.to_string(), "precision");
    TimeDraws {
        var,
        cfl,
        hc,
        riemann,
        prec,
    }
}
