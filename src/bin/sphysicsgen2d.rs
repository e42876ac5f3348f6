//! `sphysicsgen2d < case.txt`: the SPHYSICSgen_2D drop-in. Reads the case
//! file on stdin (or from a path given as the only argument) and writes the
//! case files into the current folder.

use std::io::Read;
use std::process::ExitCode;

fn read_case(arg: Option<String>) -> Result<(String, String), String> {
    match arg {
        Some(path) => std::fs::read(&path)
            .map(|b| (path.clone(), String::from_utf8_lossy(&b).into_owned()))
            .map_err(|e| format!("{}: {}", path, e)),
        None => {
            let mut b = Vec::new();
            std::io::stdin()
                .read_to_end(&mut b)
                .map_err(|e| format!("<stdin>: {}", e))?;
            Ok((
                "<stdin>".to_string(),
                String::from_utf8_lossy(&b).into_owned(),
            ))
        }
    }
}

fn main() -> ExitCode {
    let arg = std::env::args().nth(1);
    if matches!(arg.as_deref(), Some("-h" | "--help")) {
        println!("usage: sphysicsgen2d < case.txt   (or: sphysicsgen2d case.txt)");
        println!("Writes INDAT, IPART, matlabin and the companion files into the current folder.");
        return ExitCode::SUCCESS;
    }
    let (case_name, text) = match read_case(arg) {
        Ok(v) => v,
        Err(e) => {
            eprintln!("sphysicsgen2d: error: {}", e);
            return ExitCode::FAILURE;
        }
    };
    let out = Box::new(std::io::BufWriter::new(std::io::stdout()));
    match sphysics::gen::run(&case_name, &text, out, std::path::Path::new(".")) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("sphysicsgen2d: error: {}", e);
            ExitCode::FAILURE
        }
    }
}
