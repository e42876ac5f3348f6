//! `sphysicsgen2d < case.txt`: the SPHYSICSgen_2D drop-in. Reads the case
//! file on stdin, writes the case files into the current folder.

use std::io::Read;
use std::process::ExitCode;

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let mut case_name = String::from("<stdin>");
    let mut text = String::new();
    if let Some(a) = args.next() {
        if a == "-h" || a == "--help" {
            println!("usage: sphysicsgen2d < case.txt   (or: sphysicsgen2d case.txt)");
            println!(
                "Writes INDAT, IPART, matlabin and the companion files into the current folder."
            );
            return ExitCode::SUCCESS;
        }
        match std::fs::read(&a) {
            Ok(b) => text = String::from_utf8_lossy(&b).into_owned(),
            Err(e) => {
                eprintln!("sphysicsgen2d: {}: {}", a, e);
                return ExitCode::FAILURE;
            }
        }
        case_name = a;
    } else {
        let mut b = Vec::new();
        if let Err(e) = std::io::stdin().read_to_end(&mut b) {
            eprintln!("sphysicsgen2d: <stdin>: {}", e);
            return ExitCode::FAILURE;
        }
        text = String::from_utf8_lossy(&b).into_owned();
    }
    let out = Box::new(std::io::BufWriter::new(std::io::stdout()));
    match sphysics::gen::run(&case_name, &text, out, std::path::Path::new(".")) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("sphysicsgen2d: error: {}", e);
            ExitCode::FAILURE
        }
    }
}
