//! The entries of the table of input values, in the order the programs read
//! them: the generator's case file (by prompt), the solver's INDAT (by
//! record) and IPART (by column).

use super::File::{
    CaseFile, FloatingBodies, Gate, Indat, Ipart, PaddleTable, Probes, Restart, Wavemaker, Wedge,
};
use super::Rule::*;
use super::When::{self, Always, Is, IsNot};
use super::{File, Input, Rule};

/// A record of one of the solver's other files, keyed by its Fortran name.
const fn f(
    file: File,
    name: &'static str,
    slot: usize,
    what: &'static str,
    rule: Rule,
    when: When,
    hint: &'static str,
) -> Input {
    e(file, name, slot, what, what, rule, when, hint)
}

/// One entry (the constructor keeps the table one line an entry).
// One argument a column of the table: a struct literal a line would be longer.
#[allow(clippy::too_many_arguments)]
const fn e(
    file: File,
    key: &'static str,
    slot: usize,
    name: &'static str,
    what: &'static str,
    rule: Rule,
    when: When,
    hint: &'static str,
) -> Input {
    Input {
        file,
        key,
        slot,
        name,
        what,
        rule,
        when,
        hint,
        warn_only: false,
    }
}

/// An entry whose rule only warns (the original runs such values).
const fn warn(i: Input) -> Input {
    Input {
        warn_only: true,
        ..i
    }
}

/// A yes/no answer of the case file.
const fn flag(key: &'static str, name: &'static str, what: &'static str) -> Input {
    e(CaseFile, key, 0, name, what, Flag, Always, "")
}

/// A case-file value with no condition.
const fn c(
    key: &'static str,
    slot: usize,
    name: &'static str,
    what: &'static str,
    rule: Rule,
    hint: &'static str,
) -> Input {
    e(CaseFile, key, slot, name, what, rule, Always, hint)
}

/// An INDAT record.
const fn d(
    name: &'static str,
    what: &'static str,
    rule: Rule,
    when: When,
    hint: &'static str,
) -> Input {
    e(Indat, name, 0, name, what, rule, when, hint)
}

const START: Rule = OneOf(
    &[0, 1, 2, 3],
    "0 new run, 1 restart, 2 new run with checkpointing, 3 restart with checkpointing",
);
const KERNEL: Rule = OneOf(
    &[1, 2, 3, 5],
    "1 Gaussian, 2 quadratic, 3 cubic spline or 5 quintic Wendland",
);
const ALGORITHM: Rule = OneOf(
    &[1, 2, 3, 4],
    "1 predictor-corrector, 2 Verlet, 3 symplectic or 4 Beeman",
);
const FILTER: Rule = OneOf(&[0, 1, 2], "0 none, 1 Shepard or 2 MLS");
const CORRECTION: Rule = OneOf(
    &[0, 1, 2],
    "0 none, 1 kernel correction or 2 gradient kernel correction",
);
const VISCOSITY: Rule = OneOf(&[1, 2, 3], "1 artificial, 2 laminar or 3 laminar + SPS");
const EOS: Rule = OneOf(
    &[1, 2, 3],
    "1 Tait, 2 ideal gas or 3 Morris; 4 (Poisson) is not available",
);
const BOUNDARY: Rule = OneOf(
    &[1, 2],
    "1 repulsive force (Monaghan & Kos) or 2 dynamic (Dalrymple & Knio)",
);
const LATTICE: Rule = OneOf(&[1, 2], "1 SC or 2 BCC");
const RIEMANN: Rule = OneOf(
    &[0, 1, 2],
    "0 none, 1 conservative (Vila) or 2 non-conservative (Parshikov)",
);

/// Every entry, one a line.
#[rustfmt::skip]
pub static TABLE: &[Input] = &[
    // --- the case file: the options, in SPHYSICSgen_2D's order ---
    c("Choose Starting options", 0, "i_restartRun", "starting option", START, ""),
    c("Choose KERNEL", 0, "i_kernel", "kernel", KERNEL, ""),
    c("Choose ALGORITHM", 0, "i_algorithm", "time-stepping algorithm", ALGORITHM, ""),
    c("ndt_VerletPerform ?", 0, "ndt_VerletPerform", "ndt_VerletPerform", AtLeast(1), "the steps between Verlet's Euler steps; the solver divides by it"),
    c("Use Density filter (0=no, 1=Shepard, 2=MLS) ??", 0, "i_densityFilter", "density filter", FILTER, ""),
    c("ndt_FilterPerform ?", 0, "ndt_FilterPerform", "ndt_FilterPerform", AtLeast(1), "the steps between filter passes"),
    c("Use kernel & gradient correction ??", 0, "i_kernelCorrection", "kernel correction", CORRECTION, ""),
    c("Kind of viscosity  ??", 0, "i_viscos", "viscosity treatment", VISCOSITY, ""),
    c("Alpha  ??", 0, "viscos_val", "the artificial viscosity alpha", NonNegative, ""),
    c("Laminar Viscosity Nu  ??", 0, "viscos_val", "the laminar viscosity nu", NonNegative, ""),
    flag("vorticity printing ? (1=yes)", "i_vort", "vorticity printing"),
    c("Choose Equation of State (EoS)", 0, "i_EoS", "equation of state", EOS, ""),
    e(CaseFile, "Maximum Depth in the simulation, h_SWL", 0, "h_SWL", "the maximum depth h_SWL", Positive, IsNot("i_EoS", 2), "it sets B, the equation of state's stiffness"),
    c("Coefficient of Speed of sound ( 10 , 40 ) ??", 0, "coef", "the sound-speed coefficient", Positive, "typically 10 to 40"),
    c("Set an intial value for TE", 0, "TE0", "the initial TE", Finite, ""),
    c("Choose Boundary Type", 0, "iBC", "boundary type", BOUNDARY, ""),
    c("Enter wall viscosity value for Monaghan & Kos (1999)", 0, "visc_wall", "the wall viscosity", NonNegative, ""),
    c("ndt_DBCPerform ? (1 means no correction)", 0, "ndt_DBCPerform", "ndt_DBCPerform", AtLeast(0), "0 or 1: no correction, n: every n steps"),
    c("Geometry of the zone", 0, "i_geometry", "geometry of the zone", OneOf(&[1, 2, 3], "1 box, 2 beach or 3 externally fixed geometry"), ""),
    c("Fluid Particle Lattice Structure ??", 0, "lattice", "lattice", LATTICE, ""),
    // --- the geometry: box or beach (Geometry) ---
    c("Box dimension LX,LZ?", 0, "vlx", "the box length LX", Positive, "m"),
    c("Box dimension LX,LZ?", 1, "vlz", "the box height LZ", Positive, "m"),
    c("Spacing dx,dz?", 0, "dx", "the spacing dx", Positive, "m"),
    c("Spacing dx,dz?", 1, "dz", "the spacing dz", Positive, "m"),
    c("Inclination of floor in X ( beta ) ??", 0, "beta_deg", "the floor inclination beta", Checked("geometry::check_slope: between -90 and 90 degrees"), "degrees"),
    c("Length of the flat bed before beach ??", 0, "vlx1", "the flat bed's length", NonNegative, "m"),
    c("Slope (deg) of the inclined plane ( beta ) ??", 0, "beta_deg", "the beach slope beta", Checked("geometry::check_slope: between -90 and 90 degrees"), "degrees"),
    c("Periodic Lateral boundaries in X, Y, & Z-Directions ? (1=yes)", 0, "i_periodicOBs(1)", "periodicity in X", Flag, ""),
    c("Periodic Lateral boundaries in X, Y, & Z-Directions ? (1=yes)", 1, "i_periodicOBs(2)", "periodicity in Y", Flag, ""),
    c("Periodic Lateral boundaries in X, Y, & Z-Directions ? (1=yes)", 2, "i_periodicOBs(3)", "periodicity in Z", Flag, ""),
    flag("Add wall inside the box (1=y)", "iopt_addwall", "add a wall"),
    flag("Add another wall inside the box (1=y)", "iopt_addwall", "add another wall"),
    flag("If wavemaker will be added, left wall is not needed", "iopt_wavemaker", "a wavemaker in place of the left wall"),
    flag("Add wavemaker inside the box (1=y)", "iopt_wavemaker", "add a wavemaker"),
    flag("Add another wavemaker inside the box (1=y)", "iopt_wavemaker", "add another wavemaker"),
    flag("Add another wavemaker For beach (1=y)", "iopt_wavemaker", "add another wavemaker"),
    flag("Add wavemaker inside the flume (1=y)", "iopt_wavemaker", "add a wavemaker"),
    flag("Add another wavemaker inside the flume (1=y)", "iopt_wavemaker", "add another wavemaker"),
    flag("Add obstacle {} (1=y)", "iopt_obst", "add an obstacle"),
    flag("Add another obstacle inside the beach (1=y)", "iopt_obst", "add another obstacle"),
    flag("Add gate {} (1=y)", "iopt_gate", "add a gate"),
    flag("Add another gate {} (1=y)", "iopt_gate", "add another gate"),
    flag("Add slidingWedge ?", "iopt_RaichlenWedge", "add a sliding wedge"),
    flag("Add Floating Bodies (1=yes) ?", "iopt_FloatingObject", "add a floating body"),
    flag("Add another Floating Body (1=yes)", "iopt_FloatingObject", "add another floating body"),
    flag("Add water in the flat region ?? (1=y)", "i_water", "water in the flat region"),
    flag("Add water in the inclined region ?? (1=y)", "i_water2", "water in the inclined region"),
    flag("Add a solitary wave ?? (1=y)", "i_wave", "add a solitary wave"),
    // --- walls and obstacles (Obstacles) ---
    c("X Wall", 0, "Xwall", "the wall's position X", Checked("obstacles::wall: inside the box"), "m"),
    c("Zwall", 0, "Zwall", "the wall's height", Positive, "m"),
    c("Which kind of obstacle", 0, "iopt_kind", "kind of obstacle", OneOf(&[1, 2], "1 solid or 2 one line of points"), ""),
    c("Choose rectangular (1) or trapezoid (2)", 0, "i_obstacleShape", "obstacle shape", OneOf(&[1, 2], "1 rectangular or 2 trapezoid"), ""),
    c("Density of points", 0, "ndens", "density of points (ndens)", AtLeast(1), ""),
    c("obstacle XMin, Xmax", 0, "XXmin", "the obstacle's XMin", Finite, "m"),
    c("obstacle XMin, Xmax", 1, "XXmax", "the obstacle's XMax", MoreThan("XXmin"), "m"),
    c("obstacle ZMin, Zmax", 0, "ZZmin", "the obstacle's ZMin", Finite, "m"),
    c("obstacle ZMin, Zmax", 1, "ZZmax", "the obstacle's ZMax", MoreThan("ZZmin"), "m"),
    c("obstacle slope in X direction", 0, "slope", "the obstacle's slope", Finite, ""),
    c(" Enter (x,z)-start  of trapezoid", 0, "x_trapezoid", "the trapezoid's x", Finite, "m"),
    c(" Enter (x,z)-start  of trapezoid", 1, "z_trapezoid", "the trapezoid's z", Finite, "m"),
    c(" Enter (x,z)-start  of trapezoid top", 0, "x_trapezoid", "the trapezoid's x", Finite, "m"),
    c(" Enter (x,z)-start  of trapezoid top", 1, "z_trapezoid", "the trapezoid's z", Finite, "m"),
    c(" Enter (x,z)-finish of trapezoid top", 0, "x_trapezoid", "the trapezoid's x", Finite, "m"),
    c(" Enter (x,z)-finish of trapezoid top", 1, "z_trapezoid", "the trapezoid's z", Finite, "m"),
    c(" Enter (x,z)-finish of trapezoid", 0, "x_trapezoid", "the trapezoid's x", Finite, "m"),
    c(" Enter (x,z)-finish of trapezoid", 1, "z_trapezoid", "the trapezoid's z", Finite, "m"),
    // --- gates and wavemakers (MovingObj) ---
    c("Gate position in X coordinates", 0, "Xwall", "the gate's position X", Finite, "m"),
    c("gate ZZMin, ZZmax", 0, "ZZmin", "the gate's ZZMin", Finite, "m"),
    c("gate ZZMin, ZZmax", 1, "ZZmax", "the gate's ZZMax", MoreThan("ZZmin"), "m"),
    c("GATE Velocity Vx,Vz", 0, "VXgate", "the gate's velocity Vx", Finite, "m/s"),
    c("GATE Velocity Vx,Vz", 1, "VZgate", "the gate's velocity Vz", Finite, "m/s"),
    c("tgate", 0, "tgate", "the gate's start time", NonNegative, "s"),
    c("Paddle Type", 0, "i_paddleType", "paddle type", OneOf(&[1, 2, 3], "1 piston, 2 piston-flap or 3 prescribed motion"), ""),
    c("X_PaddleCentre", 0, "X_PaddleCentre", "the paddle's centre X_PaddleCentre", Finite, "m"),
    c("paddle Still Water Level (SWL)", 0, "paddle_SWL", "the paddle's still-water level", Positive, "m"),
    c("piston-flap flap_length", 0, "flap_length", "the flap's pivot depth flap_length", NonNegative, "m below the bed"),
    c("wavemaker ZZMin, ZZmax", 0, "ZZmin", "the wavemaker's ZZMin", Finite, "m"),
    c("wavemaker ZZMin, ZZmax", 1, "ZZmax", "the wavemaker's ZZMax", MoreThan("ZZmin"), "m"),
    c("twavemaker", 0, "twavemaker", "the wavemaker's start time", NonNegative, "s"),
    c("Number of frequencies", 0, "Nfreq", "the number of frequencies", AtLeast(0), ""),
    c("Wavemaker Stroke", 0, "stroke", "the wavemaker's stroke", NonNegative, "m, twice the amplitude"),
    c("wavemaker Amplitude", 0, "A_wavemaker", "the wavemaker's amplitude", NonNegative, "m"),
    e(CaseFile, "wavemaker Period", 0, "Period", "the wavemaker's period", Positive, IsNot("i_paddleType", 3), "s"),
    c("wavemaker Period", 0, "Period", "the wavemaker's period", NonNegative, "s"),
    c("wavemaker Phase", 0, "Phase", "the wavemaker's phase", Finite, "radians"),
    c("wavemaker twinitial", 0, "twinitial", "the wavemaker's twinitial", Finite, "s"),
    // --- the sliding wedge and floating bodies (MovingObj) ---
    c("block-top elevation above SWL", 0, "bigDelta", "the block-top elevation", Finite, "m"),
    c("wedge specific Weight", 0, "specificWeight", "the wedge's specific weight", Positive, "relative to water"),
    c("block_length, block_height, block_width", 0, "block_length", "the block length", Positive, "m"),
    c("block_length, block_height, block_width", 1, "block_height", "the block height", Positive, "m"),
    c("block_length, block_height, block_width", 2, "block_width", "the block width", Positive, "m"),
    c("block discretisation size dxW, dzW", 0, "dxW", "the block spacing dxW", Positive, "m"),
    c("block discretisation size dxW, dzW", 1, "dzW", "the block spacing dzW", Positive, "m"),
    c("type of Floating Object", 0, "iopt_FloatingObject", "type of floating object", OneOf(&[1, 2, 4], "1 square, 2 Antifer or 4 tetrapod"), ""),
    c("floating body specific Weight", 0, "specificWeight", "the body's specific weight", Positive, "relative to water; sets its mass"),
    c("x,z of Bottom Left Corner", 0, "x_BottomLeft", "the body's corner x", Finite, "m"),
    c("x,z of Bottom Left Corner", 1, "z_BottomLeft", "the body's corner z", Finite, "m"),
    c("(x,z) shift of Centre of Gravity", 0, "xdiff_CofG", "the centre-of-gravity shift x", Finite, "m"),
    c("(x,z) shift of Centre of Gravity", 1, "zdiff_CofG", "the centre-of-gravity shift z", Finite, "m"),
    c("initial U,W velocity of Object", 0, "bigU", "the body's velocity U", Finite, "m/s"),
    c("initial U,W velocity of Object", 1, "bigW", "the body's velocity W", Finite, "m/s"),
    c("initial Body Angle (deg) and Rotation Rate (Omega)", 0, "bodyAngle", "the body's angle", Finite, "degrees"),
    c("initial Body Angle (deg) and Rotation Rate (Omega)", 1, "bigOmega", "the body's rotation rate", Finite, "rad/s"),
    c("coefficient of Friction", 0, "friction_coeff", "the friction coefficient", NonNegative, ""),
    c("square cylinder X & Z Dimensions", 0, "X", "the square's width", Positive, "m"),
    c("square cylinder X & Z Dimensions", 1, "Z", "the square's height", Positive, "m"),
    c("Antifer Lengths: Bottom, Top, Height", 0, "bot", "the Antifer's bottom length", Positive, "m"),
    c("Antifer Lengths: Bottom, Top, Height", 1, "top", "the Antifer's top length", Positive, "m"),
    c("Antifer Lengths: Bottom, Top, Height", 2, "hei", "the Antifer's height", Positive, "m"),
    // --- the fluid (FluidParticles) ---
    c("Which Initial condition", 0, "initial", "initial condition", OneOf(&[1, 2, 3], "1 particles one by one, 2 a filled block or 3 a round drop"), ""),
    flag("Correct pressure at boundaries ?? (1=y)", "i_correct_pb", "correct pressure at boundaries"),
    flag("Fill a new region ?? (1=y)", "iopt_fill_part", "fill a new region"),
    c("Number of particles ??", 0, "number", "the number of particles", AtLeast(1), ""),
    c("Position X,Z", 0, "xp", "the particle's x", Finite, "m"),
    c("Position X,Z", 1, "zp", "the particle's z", Finite, "m"),
    c("Velocity X,Z", 0, "up", "the particle's u", Finite, "m/s"),
    c("Velocity X,Z", 1, "wp", "the particle's w", Finite, "m/s"),
    c("Cube containing particles: XMin, Xmax", 0, "XXmin", "the fluid block's XMin", Checked("fluid_particles: inside the tank"), "m"),
    c("Cube containing particles: XMin, Xmax", 1, "XXmax", "the fluid block's XMax", Checked("fluid_particles: inside the tank"), "m"),
    c("Cube containing particles: ZMin, Zmax", 0, "ZZmin", "the fluid block's ZMin", Checked("fluid_particles: inside the tank"), "m"),
    c("Cube containing particles: ZMin, Zmax", 1, "ZZmax", "the fluid block's ZMax", Checked("fluid_particles: inside the tank"), "m"),
    c("Center of the drop: Xcen, Zcen", 0, "Xcen", "the drop's centre x", Finite, "m"),
    c("Center of the drop: Xcen, Zcen", 1, "Zcen", "the drop's centre z", Finite, "m"),
    c("Radius", 0, "Radius", "the drop's radius", Positive, "m"),
    c("Velocity in X, Z", 0, "uveloc", "the drop's velocity u", Finite, "m/s"),
    c("Velocity in X, Z", 1, "wveloc", "the drop's velocity w", Finite, "m/s"),
    c("solitary wave: XMin, Xmax", 0, "XXmin", "the solitary wave's XMin", Finite, "m"),
    c("solitary wave: XMin, Xmax", 1, "XXmax", "the solitary wave's XMax", MoreThan("XXmin"), "m"),
    c("solitary wave: YMin, YMax", 0, "YYmin", "the solitary wave's YMin", Finite, "m"),
    c("solitary wave: YMin, YMax", 1, "YYmax", "the solitary wave's YMax", Finite, "m"),
    c("solitary wave: ZZMin", 0, "ZZmin", "the solitary wave's ZZMin", Finite, "m"),
    c("solitary wave: depth", 0, "D", "the solitary wave's depth", Positive, "m"),
    c("solitary wave: amplitude", 0, "A", "the solitary wave's amplitude", NonNegative, "m"),
    c("solitary wave: x0", 0, "x0", "the solitary wave's crest x0", Finite, "m"),
    // --- times, time step, smoothing length, Riemann solver, precision ---
    c("please input the tmax and out:", 0, "tmax", "tmax", Positive, "the simulated time in s"),
    c("please input the tmax and out:", 1, "out", "out", NonNegative, "0 for a frame every step, else the frame interval in s"),
    c("initial recording time", 0, "trec_ini", "the initial output time", Finite, "s"),
    c("For detailed recording during RUN: step, start, end", 0, "dtrec_det", "the detailed-recording interval", NonNegative, "s"),
    c("For detailed recording during RUN: step, start, end", 1, "t_sta_det", "the detailed-recording start", Finite, "s"),
    c("For detailed recording during RUN: step, start, end", 2, "t_end_det", "the detailed-recording end", Finite, "s; below the start for none"),
    c("input dt:, Variable time step (1=y)", 0, "dt", "dt", Positive, "the first time step in s"),
    c("input dt:, Variable time step (1=y)", 1, "ivar_dt", "the variable time step", Flag, ""),
    e(CaseFile, "CFL number (0.1 - 0.5)", 0, "CFL_number", "the CFL number", Above(0.0, 1.0), Is("ivar_dt", 1), "typically 0.1 to 0.5"),
    c("h=coefficient*sqrt(dx*dx+dy*dy+dz*dz): Coefficient ??", 0, "coefficient", "the smoothing-length coefficient", Positive, "h = coefficient * sqrt(dx*dx + dz*dz)"),
    c("Choose Riemann Solver", 0, "iRiemannSolver", "Riemann solver", RIEMANN, ""),
    c("Use TVD, slope limiter (beta_lim)?", 0, "iTVD", "the TVD slope limiter", Flag, ""),
    e(CaseFile, "Use TVD, slope limiter (beta_lim)?", 1, "beta_lim", "the slope limiter beta_lim", Within(1.0, 2.0), Is("iTVD", 1), "1 minmod to 2 superbee"),
    c("Which compiler is desired?", 0, "i_compile_opt", "compiler", OneOf(&[1, 2, 3, 4], "1 gfortran, 2 ifort, 3 Windows ifort or 4 Silverfrost FTN95"), "read and accepted; no makefile is written"),
    c("Enter Desired Precision of XYZ variables", 0, "i_Precision", "precision of XYZ variables", OneOf(&[1, 2], "1 single or 2 double"), ""),
    // --- INDAT, in getdata's order ---
    d("i_kernel", "i_kernel", KERNEL, Always, ""),
    d("i_algorithm", "i_algorithm", ALGORITHM, Always, ""),
    d("i_densityFilter", "i_densityFilter", FILTER, Always, ""),
    d("i_viscos", "i_viscos", VISCOSITY, Always, ""),
    d("iBC", "iBC", BOUNDARY, Always, ""),
    d("i_periodicOBs(1)", "i_periodicOBs(1)", Flag, Always, "periodic in X"),
    d("i_periodicOBs(2)", "i_periodicOBs(2)", Flag, Always, "periodic in Y"),
    d("i_periodicOBs(3)", "i_periodicOBs(3)", Flag, Always, "periodic in Z"),
    d("lattice", "lattice", LATTICE, Always, ""),
    d("i_EoS", "i_EoS", EOS, Always, ""),
    d("h_SWL", "h_SWL", Finite, Always, "m"),
    d("B", "B", Positive, Is("i_EoS", 1), "it sets the sound speed sqrt(gamma*B/rho0)"),
    d("gamma", "gamma", Positive, Is("i_EoS", 1), "it sets the sound speed sqrt(gamma*B/rho0)"),
    d("coef", "coef", Finite, Always, ""),
    d("eps", "eps", Within(0.0, 1.0), Always, "the XSPH coefficient, typically 0.5"),
    d("rho0", "rho0", Positive, Always, "kg/m3"),
    d("viscos_val", "viscos_val", NonNegative, Always, "alpha, or nu in m2/s"),
    d("visc_wall", "visc_wall", NonNegative, Always, ""),
    d("vlx", "vlx", Positive, Always, "m"),
    d("vly", "vly", Finite, Always, "m"),
    d("vlz", "vlz", Positive, Always, "m"),
    d("dx0", "dx0", Positive, Always, "m"),
    d("dy0", "dy0", Finite, Always, "m"),
    d("dz0", "dz0", Positive, Always, "m"),
    d("h", "h", Positive, Always, "m"),
    d("np", "np", AtLeast(1), Always, "checked against nb and nbf by getdata"),
    d("nb", "nb", AtLeast(0), Always, ""),
    d("nbf", "nbf", AtLeast(0), Always, ""),
    d("ivar_dt", "ivar_dt", Flag, Always, ""),
    d("dt", "dt", Finite, Always, "s"),
    d("dt", "dt", Positive, Is("ivar_dt", 0), "with a fixed step the run would never end"),
    d("tmax", "tmax", Positive, Always, "s"),
    d("out", "out", NonNegative, Always, "s; 0 for a frame every step"),
    d("trec_ini", "trec_ini", Finite, Always, "s"),
    d("dtrec_det", "dtrec_det", NonNegative, Always, "s"),
    d("t_sta_det", "t_sta_det", Finite, Always, "s"),
    d("t_end_det", "t_end_det", Finite, Always, "s"),
    d("i_restartRun", "i_restartRun", START, Always, ""),
    d("CFL_number", "CFL_number", Above(0.0, 1.0), Is("ivar_dt", 1), "the time step would be 0, NaN or unstable"),
    d("TE0", "TE0", Finite, Always, ""),
    d("i_kernelcorrection", "i_kernelcorrection", CORRECTION, Always, ""),
    d("iRiemannSolver", "iRiemannSolver", RIEMANN, Always, ""),
    d("iTVD", "iTVD", Flag, Always, ""),
    d("beta_lim", "beta_lim", Finite, Always, ""),
    d("i_vort", "i_vort", Flag, Always, ""),
    d("ndt_VerletPerform", "ndt_VerletPerform", AtLeast(0), Always, ""),
    d("ndt_VerletPerform", "ndt_VerletPerform", AtLeast(1), Is("i_algorithm", 2), "the Euler-step period; the original divides by it"),
    d("ndt_FilterPerform", "ndt_FilterPerform", AtLeast(0), Always, ""),
    d("ndt_FilterPerform", "ndt_FilterPerform", AtLeast(1), IsNot("i_densityFilter", 0), "the filter period"),
    d("ndt_DBCPerform", "ndt_DBCPerform", AtLeast(0), Always, ""),
    d("ndt_DBCPerform", "ndt_DBCPerform", AtLeast(1), Is("iBC", 2), "the correction period"),
    // --- IPART, a record per particle (format 7e16.8) ---
    e(Ipart, "x", 0, "xp", "x", Finite, Always, "m"),
    e(Ipart, "z", 0, "zp", "z", Finite, Always, "m"),
    e(Ipart, "u", 0, "up", "u", Finite, Always, "m/s"),
    e(Ipart, "w", 0, "wp", "w", Finite, Always, "m/s"),
    e(Ipart, "rho", 0, "rhop", "rho", Positive, Always, "kg/m3"),
    e(Ipart, "p", 0, "p", "p", Finite, Always, "Pa; recomputed from rho"),
    e(Ipart, "mass", 0, "pm", "mass", Positive, Always, "kg; a 6-column record reads it as 0"),
    // --- gate, wavemaker, wedge and floating bodies (getdata's moving objects) ---
    f(Gate, "iopt_gate", 0, "iopt_gate", Flag, Always, ""),
    f(Gate, "ngate_ini", 0, "ngate_ini", AtLeast(1), Always, "checked against np by getdata"),
    f(Gate, "ngate_end", 0, "ngate_end", AtLeast(0), Always, ""),
    e(Gate, "VXgate,VZgate", 0, "VXgate", "VXgate", Finite, Always, "m/s"),
    e(Gate, "VXgate,VZgate", 1, "VZgate", "VZgate", Finite, Always, "m/s"),
    f(Gate, "tgate", 0, "tgate", NonNegative, Always, "s"),
    f(Wavemaker, "iopt_wavemaker", 0, "iopt_wavemaker", Flag, Always, ""),
    f(Wavemaker, "i_paddleType", 0, "i_paddleType", OneOf(&[1, 2, 3], "1 piston, 2 piston-flap or 3 prescribed motion"), Always, ""),
    f(Wavemaker, "nwavemaker_ini", 0, "nwavemaker_ini", AtLeast(1), Always, "checked against np by getdata"),
    f(Wavemaker, "nwavemaker_end", 0, "nwavemaker_end", AtLeast(0), Always, ""),
    f(Wavemaker, "X_PaddleCentre", 0, "X_PaddleCentre", Finite, Always, "m"),
    f(Wavemaker, "X_PaddleStart", 0, "X_PaddleStart", Finite, Always, "m"),
    f(Wavemaker, "paddle_SWL", 0, "paddle_SWL", Positive, Always, "m"),
    f(Wavemaker, "flap_length", 0, "flap_length", NonNegative, Always, "m below the bed"),
    f(Wavemaker, "stroke", 0, "stroke", NonNegative, Always, "m"),
    f(Wavemaker, "twavemaker", 0, "twavemaker", NonNegative, Always, "s"),
    f(Wavemaker, "Nfreq", 0, "Nfreq", AtLeast(0), Always, ""),
    f(Wavemaker, "A_wavemaker", 0, "A_wavemaker", NonNegative, Always, "m"),
    f(Wavemaker, "Period", 0, "Period", Positive, IsNot("i_paddleType", 3), "s"),
    f(Wavemaker, "Period", 0, "Period", NonNegative, Always, "s"),
    f(Wavemaker, "phase", 0, "phase", Finite, Always, "radians"),
    f(Wavemaker, "twinitial", 0, "twinitial", Finite, Always, "s"),
    warn(e(PaddleTable, "time_paddle,x_paddle,u_paddle (prescribed paddle motion)", 0, "time_paddle", "time_paddle", Increasing, Always, "s; where rows overlap in time the later ones move the paddle, as in the original")),
    e(PaddleTable, "time_paddle,x_paddle,u_paddle (prescribed paddle motion)", 0, "time_paddle", "time_paddle", Finite, Always, "s"),
    e(PaddleTable, "time_paddle,x_paddle,u_paddle (prescribed paddle motion)", 1, "x_paddle", "x_paddle", Finite, Always, "m"),
    e(PaddleTable, "time_paddle,x_paddle,u_paddle (prescribed paddle motion)", 2, "u_paddle", "u_paddle", Finite, Always, "m/s"),
    f(Wedge, "iopt_RaichlenWedge", 0, "iopt_RaichlenWedge", Flag, Always, ""),
    f(Wedge, "bslope", 0, "bslope", Finite, Always, ""),
    f(Wedge, "i_RBend", 0, "i_RBend", AtLeast(1), Always, "the number of measurements that follow"),
    e(Wedge, "RBtime,RBxpos (time, wedge position in cm)", 0, "RBtime", "RBtime", Increasing, Always, "s; the times must increase"),
    e(Wedge, "RBtime,RBxpos (time, wedge position in cm)", 1, "RBxpos", "RBxpos", Finite, Always, "cm"),
    f(FloatingBodies, "iopt_FloatingBodies", 0, "iopt_FloatingBodies", Flag, Always, ""),
    f(FloatingBodies, "nbfm", 0, "nbfm", AtLeast(0), Always, ""),
    f(FloatingBodies, "bigMass", 0, "bigMass", Positive, Always, "kg"),
    f(FloatingBodies, "bigInertiaYY", 0, "bigInertiaYY", Positive, Always, "kg m2"),
    e(FloatingBodies, "XcylinderDimension,ZcylinderDimension", 0, "XcylinderDimension", "XcylinderDimension", NonNegative, Always, "m"),
    e(FloatingBodies, "XcylinderDimension,ZcylinderDimension", 1, "ZcylinderDimension", "ZcylinderDimension", NonNegative, Always, "m"),
    f(FloatingBodies, "cylinderDensity", 0, "cylinderDensity", Positive, Always, "kg/m3"),
    f(FloatingBodies, "FB_SpecificWeight", 0, "FB_SpecificWeight", Positive, Always, ""),
    f(FloatingBodies, "friction_coeff", 0, "friction_coeff", NonNegative, Always, ""),
    e(FloatingBodies, "bigU,bigW,bigOmegaY", 0, "bigU", "bigU", Finite, Always, "m/s"),
    e(FloatingBodies, "bigU,bigW,bigOmegaY", 1, "bigW", "bigW", Finite, Always, "m/s"),
    e(FloatingBodies, "bigU,bigW,bigOmegaY", 2, "bigOmegaY", "bigOmegaY", Finite, Always, "rad/s"),
    f(FloatingBodies, "nb_FB", 0, "nb_FB", AtLeast(0), Always, "checked against np by getdata"),
    // --- RESTART: the record the frame restart reads (i8,e16.8,i8,e16.8) ---
    f(Restart, "itime", 0, "itime", AtLeast(0), Always, "the step of the frame"),
    f(Restart, "time", 0, "time", Finite, Always, "s; below 0 accepted, as the original reads it"),
    f(Restart, "ngrab", 0, "ngrab", AtLeast(0), Always, "the frame number: PART_ngrab"),
    f(Restart, "dt", 0, "dt", Finite, Always, "s"),
    // --- PROBES (TOML): the values; names and normals are checked by probes::ProbeList::parse ---
    f(Probes, "rate", 0, "rate", Positive, Always, "samples per second"),
    f(Probes, "still_water", 0, "still_water", Finite, Always, "m, the gauges' zero"),
    f(Probes, "x", 0, "x", Finite, Always, "m; inside the boundary particles' box (probes::ProbeList::check)"),
    f(Probes, "z", 0, "z", Finite, Always, "m; within 2h of a boundary particle (probes::ProbeList::check)"),
    f(Probes, "diameter", 0, "diameter", NonNegative, Always, "m, a transducer's face; 0 a point"),
];
