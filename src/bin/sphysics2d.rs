//! `sphysics2d`: the SPHYSICS_2D drop-in. Run in a case folder (INDAT,
//! IPART and the companion files written by sphysicsgen2d); writes PART_nnnn,
//! EPART, DT, ENERGY, RESTART, sph.out, ... there.
//!
//! The position precision (kind_XZ) comes from the case's PRECISION file;
//! `--precision 4|8` overrides it.
//!
//! `--monaghan-ang-mom-correction` links (in the original's terms) the
//! angular-momentum-correction forms of the repulsive-force wall routine,
//! which the original's generator never selects (its makefile lines are
//! commented out); the case must use the repulsive-force boundary (iBC = 1).

use std::process::ExitCode;

fn usage() {
    println!("usage: sphysics2d [--precision 4|8] [--monaghan-ang-mom-correction] [case-folder]");
    println!("Runs SPHYSICS_2D in the case folder (default: the current folder).");
    println!("  --precision 4|8                 position precision (default: the PRECISION file)");
    println!("  --monaghan-ang-mom-correction   repulsive-force walls with the angular-momentum");
    println!("                                  correction (monaghanBC_*AngMomCorrection_2D)");
}

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let mut precision: Option<i32> = None;
    let mut switches = sphysics::solver::parameters::Switches::default();
    let mut dir = std::path::PathBuf::from(".");
    while let Some(a) = args.next() {
        match a.as_str() {
            "-h" | "--help" => {
                usage();
                return ExitCode::SUCCESS;
            }
            "--precision" => match args.next().as_deref() {
                Some("4") => precision = Some(4),
                Some("8") => precision = Some(8),
                other => {
                    eprintln!(
                        "sphysics2d: error: --precision needs 4 or 8, got {}",
                        other.unwrap_or("nothing")
                    );
                    return ExitCode::FAILURE;
                }
            },
            s if s.starts_with("--precision=") => match &s["--precision=".len()..] {
                "4" => precision = Some(4),
                "8" => precision = Some(8),
                v => {
                    eprintln!("sphysics2d: error: --precision needs 4 or 8, got {}", v);
                    return ExitCode::FAILURE;
                }
            },
            "--monaghan-ang-mom-correction" => switches.monaghan_ang_mom = true,
            s if s.starts_with('-') => {
                eprintln!("sphysics2d: error: unknown option {}", s);
                usage();
                return ExitCode::FAILURE;
            }
            s => dir = std::path::PathBuf::from(s),
        }
    }
    let kind = match sphysics::solver::precision_of(&dir, precision) {
        Ok(k) => k,
        Err(e) => {
            eprintln!("sphysics2d: error: {}", e);
            return ExitCode::FAILURE;
        }
    };
    let out = Box::new(std::io::BufWriter::new(std::io::stdout()));
    match sphysics::solver::run_with(&dir, kind, out, switches) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("sphysics2d: error: {}", e);
            ExitCode::FAILURE
        }
    }
}
