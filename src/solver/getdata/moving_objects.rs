//! getdata's moving objects (read_moving_objects): the gate, wavemaker, wedge and paddle files.

use super::*;
use crate::solver::common::RigidBodies;
use crate::solver::moving_obj::SampledPaddle;

/// The wavemaker file's Nfreq wave components (amplitude, period, phase,
/// start time), read into 1-based tables.
pub(super) fn read_wave_components(
    r: &mut crate::inputs::Reader,
    moving: &mut Moving,
    nf: usize,
) -> Result<()> {
    // Index 0 is unused (the Fortran arrays start at 1); the tables
    // grow as the records are read, so a wrong, huge Nfreq ends as a
    // short-file error, not as an attempt to reserve the memory.
    for v in [
        &mut moving.A_wavemaker,
        &mut moving.Period,
        &mut moving.phase,
        &mut moving.twinitial,
    ] {
        v.clear();
        v.push(0.0);
    }
    for _ in 1..=nf {
        let (mut a, mut per, mut ph, mut tw) = (0f32, 0f32, 0f32, 0f32);
        r.read(&mut [Slot::R4(&mut a)], "A_wavemaker")?;
        r.read(&mut [Slot::R4(&mut per)], "Period")?;
        r.read(&mut [Slot::R4(&mut ph)], "phase")?;
        r.read(&mut [Slot::R4(&mut tw)], "twinitial")?;
        moving.A_wavemaker.push(a);
        moving.Period.push(per);
        moving.phase.push(ph);
        moving.twinitial.push(tw);
    }
    Ok(())
}

/// read_paddle_file's table: (time, x, u) rows to the end of the file, each
/// value checked (times that go back are warned of once), into 1-based
/// tables whose last slot is what the end of file left, as in the original.
fn read_paddle_rows(r: &mut ListReader, name: &str, moving: &mut Moving) -> Result<()> {
    let mut seen = crate::inputs::Seen::default();
    // Index 0 is unused: the Fortran arrays start at 1.
    moving.time_paddle = vec![0.0];
    moving.x_paddle = vec![0.0];
    moving.u_paddle = vec![0.0];
    loop {
        let (mut t, mut x, mut u) = (0f32, 0f32, 0f32);
        const ROW: &str = "time_paddle,x_paddle,u_paddle (prescribed paddle motion)";
        let more = read_or_end(
            r,
            &mut [Slot::R4(&mut t), Slot::R4(&mut x), Slot::R4(&mut u)],
            ROW,
        )?;
        if more {
            let line = r.line();
            let slots = [Slot::R4(&mut t), Slot::R4(&mut x), Slot::R4(&mut u)];
            seen.record_slots(File::PaddleTable, ROW, &slots, line)
                .map_err(|m| Error::at(name, line, m))?;
        }
        // At the end of file this is the partly read (or untouched, 0)
        // slot after the data, as in the original's arrays.
        moving.time_paddle.push(t);
        moving.x_paddle.push(x);
        moving.u_paddle.push(u);
        if !more {
            break;
        }
    }
    if let Some((line, m)) = seen.warnings.first() {
        use std::io::Write;
        let _ = writeln!(
            std::io::stderr(),
            "sphysics2d: warning: {}:{}: {}{}",
            name,
            line,
            m,
            match seen.warnings.len() {
                1 => String::new(),
                n => format!(" ({} rows like it)", n),
            }
        );
    }
    Ok(())
}

/// read_moving_objects, the gate file: whether a gate moves, its particles, velocity and start.
pub(super) fn read_gate_file(
    io: &Io,
    moving: &mut Moving,
    clock: &mut Clock,
    phys: &Physics,
) -> Result<()> {
    let mut r = crate::inputs::Reader::new(open_input(io, "gate")?, File::Gate);
    r.read(&mut [Slot::I(&mut moving.iopt_gate)], "iopt_gate")?;
    if moving.iopt_gate == 1 {
        r.read(&mut [Slot::I(&mut moving.ngate_ini)], "ngate_ini")?;
        r.read(&mut [Slot::I(&mut moving.ngate_end)], "ngate_end")?;
        r.read(
            &mut [Slot::R4(&mut moving.VXgate), Slot::R4(&mut moving.VZgate)],
            "VXgate,VZgate",
        )?;
        r.read(&mut [Slot::R4(&mut clock.tgate)], "tgate")?;
        check_range(
            "gate",
            r.line(),
            "ngate_ini..ngate_end",
            moving.ngate_ini,
            moving.ngate_end,
            phys.np,
        )?;
    } else {
        moving.ngate_ini = 1;
        moving.ngate_end = 0;
    }
    Ok(())
}

/// read_moving_objects, the wavemaker file: the paddle's type, particles and motion (and the prescribed motion's table).
pub(super) fn read_wavemaker_file<X: Real>(
    io: &mut Io,
    moving: &mut Moving,
    clock: &mut Clock,
    part: &Particles<X>,
    phys: &Physics,
    sampled: &mut Option<SampledPaddle>,
) -> Result<()> {
    let mut r = crate::inputs::Reader::new(open_input(io, "wavemaker")?, File::Wavemaker);
    r.read(&mut [Slot::I(&mut moving.iopt_wavemaker)], "iopt_wavemaker")?;
    if moving.iopt_wavemaker == 1 {
        let mut X_PaddleStart = 0f32;
        r.read(&mut [Slot::I(&mut moving.i_paddleType)], "i_paddleType")?;
        r.read(&mut [Slot::I(&mut moving.nwavemaker_ini)], "nwavemaker_ini")?;
        r.read(&mut [Slot::I(&mut moving.nwavemaker_end)], "nwavemaker_end")?;
        r.read(
            &mut [Slot::R4(&mut moving.X_PaddleCentre)],
            "X_PaddleCentre",
        )?;
        r.read(&mut [Slot::R4(&mut X_PaddleStart)], "X_PaddleStart")?;
        r.read(&mut [Slot::R4(&mut moving.paddle_SWL)], "paddle_SWL")?;
        r.read(&mut [Slot::R4(&mut moving.flap_length)], "flap_length")?;
        r.read(&mut [Slot::R4(&mut moving.stroke)], "stroke")?;
        r.read(&mut [Slot::R4(&mut clock.twavemaker)], "twavemaker")?;
        let mut paddle_fileName = String::new();
        r.read(&mut [Slot::S(&mut paddle_fileName)], "paddle_fileName")?;
        let paddle_line = r.line();
        // character(LEN=40): longer names are cut, as in the original.
        let paddle_fileName: String = paddle_fileName.chars().take(40).collect();
        r.read(&mut [Slot::I(&mut moving.Nfreq)], "Nfreq")?;
        check_range(
            "wavemaker",
            r.line(),
            "nwavemaker_ini..nwavemaker_end",
            moving.nwavemaker_ini,
            moving.nwavemaker_end,
            phys.np,
        )?;
        let nf = moving.Nfreq.max(0) as usize;
        read_wave_components(&mut r, moving, nf)?;
        for v in [
            &mut moving.A_wavemaker,
            &mut moving.Period,
            &mut moving.phase,
            &mut moving.twinitial,
        ] {
            v.push(0.0);
        }
        for i in 1..=phys.nb as usize {
            moving.xp_ini[i] = part.xp[i].r4();
        }
        moving.A_wavemaker[nf + 1] = moving.A_wavemaker[nf];
        moving.Period[nf + 1] = moving.Period[nf];
        moving.phase[nf + 1] = 0.0;
        moving.twinitial[nf + 1] = 100.0 * clock.tmax;
        moving.ind_wm = 0;
        moving.ind1_wm = 1;

        if moving.i_paddleType == 3 {
            read_paddle_file(io, moving, sampled, &paddle_fileName, paddle_line)?;
        }
    } else {
        moving.nwavemaker_ini = 1;
        moving.nwavemaker_end = 0;
    }
    Ok(())
}

/// read_moving_objects, Tsunami_Landslide.txt: whether the Raichlen wedge slides, its slope, and its measured motion.
pub(super) fn read_wedge_files<X: Real>(
    io: &mut Io,
    moving: &mut Moving,
    part: &Particles<X>,
    phys: &Physics,
) -> Result<()> {
    let mut r = crate::inputs::Reader::new(open_input(io, "Tsunami_Landslide.txt")?, File::Wedge);
    r.read(
        &mut [Slot::I(&mut moving.iopt_RaichlenWedge)],
        "iopt_RaichlenWedge",
    )?;
    if moving.iopt_RaichlenWedge == 1 {
        r.read(&mut [Slot::R4(&mut moving.bslope)], "bslope")?;
        io.log(&[Item::S(" ")])?;
        io.log(&[Item::S("-- Opening Raichlen Wedge Input Files --")])?;
        io.log(&[Item::S(" ")])?;
        io.say(&[Item::S(" ")]);
        io.say(&[Item::S("-- Opening Raichlen Wedge Input Files --")]);
        io.say(&[Item::S(" ")]);
        read_wedge_file(io, moving)?;
        for i in moving.nbf as usize + 1..=phys.nb as usize {
            moving.xp_Wedge_initial[i - moving.nbf as usize] = part.xp[i].r4();
            moving.zp_Wedge_initial[i - moving.nbf as usize] = part.zp[i].r4();
        }
        io.log(&[Item::S("Wedge info loaded")])?;
        io.log(&[Item::S(" ")])?;
        io.say(&[Item::S("Wedge info loaded")]);
        io.say(&[Item::S(" ")]);
    }
    Ok(())
}

/// The prescribed paddle motion file (i_paddleType = 3), unit 67 of the
/// original: one READ of (time, x, u) per record until end of file.
///
/// As in the original, each READ is list-directed (a record with too few
/// values continues on the next one, text after the third value is
/// ignored) and the end of file may fall inside a READ: the values read
/// before it stay in the slot after the last record, where the sample
/// print below shows them, but are not counted in n_paddleData.
///
/// Deliberate differences: the original stops once the file has more than
/// 20000 records (its arrays hold 20001); here the series grows with the
/// file, so any length works and shorter files give the same run. A
/// missing file is an error naming it; the original's OPEN would create
/// an empty file and run with a paddle that never moves.
fn read_paddle_file(
    io: &mut Io,
    moving: &mut Moving,
    sampled: &mut Option<SampledPaddle>,
    paddle_fileName: &str,
    wavemaker_line: usize,
) -> Result<()> {
    io.say(&[]);
    io.say(&[
        Item::S("Opening prescribed paddle file = "),
        Item::S(&format!("{:<40}", paddle_fileName)),
    ]);
    // gfortran drops the trailing blanks of a file name.
    let name = paddle_fileName.trim_end();
    if read_sampled_series(io, sampled, name)? {
        return Ok(());
    }
    let mut r = open_input(io, name).map_err(|e| {
        Error::file(
            name,
            format!(
                "{} (the prescribed paddle motion file that wavemaker names on line {} \
                 for i_paddleType = 3)",
                e.message, wavemaker_line
            ),
        )
    })?;
    read_paddle_rows(&mut r, name, moving)?;
    let records = moving.time_paddle.len() - 2;
    if records == 0 {
        // The original runs on with a paddle that never moves.
        return Err(Error::file(
            name,
            format!(
                "the file holds no complete (time, x, u) record: the paddle would never \
                 move (the prescribed paddle motion file that wavemaker names on line {} \
                 for i_paddleType = 3)",
                wavemaker_line
            ),
        ));
    }
    moving.n_paddleData = i32::try_from(records).map_err(|_| {
        Error::file(
            name,
            format!(
                "{} records of prescribed paddle motion are more than an INTEGER(4) counts",
                records
            ),
        )
    })?;
    say_paddle_sample(io, moving);
    Ok(())
}

/// read_paddle_file, a position-only series (what `sphysics flume
/// build` writes, marked by its header line): read as the sampled
/// paddle, the original's tables left unused. False for any other file.
fn read_sampled_series(
    io: &mut Io,
    sampled: &mut Option<SampledPaddle>,
    name: &str,
) -> Result<bool> {
    // A position-only series (what `sphysics flume build` writes) is
    // marked by its header line; the original's tables stay unused.
    if let Ok(bytes) = std::fs::read(io.dir.join(name)) {
        let text = String::from_utf8_lossy(&bytes);
        if crate::flume::series::has_header(&text) {
            let s = crate::flume::series::parse_series(name, &text, None)?;
            io.say(&[]);
            io.say(&[Item::S("Sampled paddle position series")]);
            io.say(&[Item::S("  samples = "), Item::I(s.len() as i32)]);
            *sampled = Some(crate::solver::moving_obj::SampledPaddle::new(s));
            return Ok(true);
        }
    }
    Ok(false)
}

/// read_paddle_file, the sample print: the first ten (time, x, u)
/// entries on the screen.
fn say_paddle_sample(io: &mut Io, moving: &mut Moving) {
    // The sample print reads entries 1..10 whether or not they exist;
    // the original's arrays are zero there.
    for v in [
        &mut moving.time_paddle,
        &mut moving.x_paddle,
        &mut moving.u_paddle,
    ] {
        if v.len() < 12 {
            v.resize(12, 0.0);
        }
    }
    io.say(&[]);
    io.say(&[Item::S("Sample print-out of prescribed paddle motion")]);
    io.say(&[Item::S("  n_paddleData = "), Item::I(moving.n_paddleData)]);
    io.say(&[Item::S(
        "  i,  time_paddle(i),    x_paddle(i),   u_paddle(i)",
    )]);
    for i in 1..=10usize {
        io.say(&[
            Item::I(i as i32),
            Item::R4(moving.time_paddle[i]),
            Item::R4(moving.x_paddle[i]),
            Item::R4(moving.u_paddle[i]),
        ]);
    }
    io.say(&[]);
}

/// The sliding wedge's measured motion, Benchmark_4_run30.txt (unit 78
/// of the original, a fixed name): i_RBend on the first READ, then one
/// READ of (time, x in cm) per measurement; x is stored in m.
///
/// The original's tables hold 1000 measurements and a longer file
/// overwrites the memory after them; here they grow with i_RBend, so any
/// count works (for counts up to 1000 the run is the same). They grow as
/// the records are read, so a wrong, huge count is reported as a short
/// file instead of exhausting memory. An empty, missing or short file is
/// an error naming the file (the original stops with a bare end-of-file
/// error, after creating the file when it is missing).
fn read_wedge_file(io: &mut Io, moving: &mut Moving) -> Result<()> {
    const NAME: &str = "Benchmark_4_run30.txt";
    let why = "the sliding wedge's motion, read because Tsunami_Landslide.txt has \
               iopt_RaichlenWedge = 1";
    let mut r78 =
        open_input(io, NAME).map_err(|e| Error::file(NAME, format!("{} ({})", e.message, why)))?;
    let mut seen = crate::inputs::Seen::default();
    crate::inputs::read(
        &mut r78,
        &mut seen,
        File::Wedge,
        &mut [Slot::I(&mut moving.i_RBend)],
        "i_RBend",
    )
    .map_err(|e| {
        if is_eof(&e) {
            Error::file(
                NAME,
                format!(
                    "the file is empty: its first value must be i_RBend, the number of \
                         time measurements that follow ({})",
                    why
                ),
            )
        } else {
            e
        }
    })?;
    let i_RBend = moving.i_RBend;
    io.both(&[
        Item::S("Number of time measurements, i_RBend "),
        Item::I(i_RBend),
    ])?;
    // Index 0 is unused: the Fortran arrays start at 1.
    moving.RBtime = vec![0.0];
    moving.RBxpos = vec![0.0];
    for i in 1..=i_RBend.max(0) {
        let (mut t, mut x) = (0f32, 0f32);
        crate::inputs::read(
            &mut r78,
            &mut seen,
            File::Wedge,
            &mut [Slot::R4(&mut t), Slot::R4(&mut x)],
            "RBtime,RBxpos (time, wedge position in cm)",
        )
        .map_err(|e| {
            if is_eof(&e) {
                Error::at(
                    NAME,
                    e.line.unwrap_or(0),
                    format!(
                        "unexpected end of file: i_RBend = {} on the first line announces {} \
                         time measurements, but the file ends after {}",
                        i_RBend,
                        i_RBend,
                        i - 1
                    ),
                )
            } else {
                e
            }
        })?;
        moving.RBtime.push(t);
        // conversion from cm to m
        moving.RBxpos.push(x * 0.01);
    }
    Ok(())
}

/// read_moving_objects, the end: whether anything moves
/// (iopt_movingObject), logged.
pub(super) fn moving_objects_summary<X: Real>(
    io: &mut Io,
    moving: &mut Moving,
    rigid: &RigidBodies<X>,
) -> Result<()> {
    moving.iopt_movingObject = if moving.iopt_gate == 1
        || moving.iopt_wavemaker == 1
        || moving.iopt_RaichlenWedge == 1
        || rigid.iopt_FloatingBodies == 1
    {
        1
    } else {
        0
    };
    let l = [
        Item::S("Moving Objects:iopt_movingObject "),
        Item::I(moving.iopt_movingObject),
    ];
    io.log(&[Item::S(" ")])?;
    io.log(&l)?;
    io.log(&[Item::S(" ")])?;
    io.say(&[Item::S(" ")]);
    io.say(&l);
    io.say(&[Item::S(" ")]);
    Ok(())
}

impl<X: Real> Sph<X> {
    /// gate, wavemaker, Tsunami_Landslide.txt and the floating-body file,
    /// in the original's order, each value checked against the table of
    /// input values as it is read.
    pub(super) fn read_moving_objects(&mut self, MovingObjectsFile: &str) -> Result<()> {
        let c = &mut self.c;
        read_gate_file(&self.io, &mut c.moving, &mut c.clock, &c.phys)?;
        read_wavemaker_file(
            &mut self.io,
            &mut c.moving,
            &mut c.clock,
            &c.part,
            &c.phys,
            &mut self.sampled_paddle,
        )?;
        read_wedge_files(&mut self.io, &mut c.moving, &c.part, &c.phys)?;
        self.read_floating_bodies_file(MovingObjectsFile)
    }
}
