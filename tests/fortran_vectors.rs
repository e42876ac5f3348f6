//! The Fortran I/O module against values recorded from gfortran 12.2
//! (`../shared/fortran-vectors`): every line must come out byte-identical.

mod common;
use sphysics::fortran::{edit, intrinsics, listwrite};

fn lines(name: &str) -> Option<Vec<String>> {
    let dir = common::require(common::vectors_dir())?;
    let text = String::from_utf8(common::read_maybe_gz(&dir.join(name))).unwrap();
    Some(text.lines().map(str::to_string).collect())
}

fn check(name: &str, f: impl Fn(&[&str]) -> (String, String)) {
    let Some(ls) = lines(name) else { return };
    let mut bad = 0;
    for l in &ls {
        let cols: Vec<&str> = l.split('\t').collect();
        let (got, want) = f(&cols);
        if got != want {
            if bad < 10 {
                eprintln!("{}: {:?}: got {:?} want {:?}", name, cols[0], got, want);
            }
            bad += 1;
        }
    }
    assert!(ls.len() > 1000, "{} has too few lines", name);
    assert_eq!(bad, 0, "{}: {} of {} lines differ", name, bad, ls.len());
}

fn r4(h: &str) -> f32 {
    f32::from_bits(u32::from_str_radix(h, 16).unwrap())
}
fn r8(h: &str) -> f64 {
    f64::from_bits(u64::from_str_radix(h, 16).unwrap())
}

#[test]
fn list_directed_real4() {
    check("ld_r4.tsv.gz", |c| {
        (
            listwrite::record(&[listwrite::Item::R4(r4(c[0]))]),
            c[1].to_string(),
        )
    });
}

#[test]
fn list_directed_real8() {
    check("ld_r8.tsv.gz", |c| {
        (
            listwrite::record(&[listwrite::Item::R8(r8(c[0]))]),
            c[1].to_string(),
        )
    });
}

#[test]
fn list_directed_mixed() {
    check("ld_mixed.tsv.gz", |c| {
        let x = r4(c[0]);
        let rec = listwrite::record(&[
            listwrite::Item::R4(x),
            listwrite::Item::I(c[2].parse().unwrap()),
            listwrite::Item::R8(r8(c[1])),
            listwrite::Item::R4(x),
        ]);
        (rec, c[3].to_string())
    });
}

#[test]
fn e16_8_real4() {
    check("e168_r4.tsv.gz", |c| {
        (edit::e32(r4(c[0]), 16, 8), c[1].to_string())
    });
}

#[test]
fn e16_8_real8() {
    check("e168_r8.tsv.gz", |c| {
        (edit::e64(r8(c[0]), 16, 8), c[1].to_string())
    });
}

#[test]
fn e24_16_real8() {
    check("e248_r8.tsv.gz", |c| {
        (edit::e64(r8(c[0]), 24, 16), c[1].to_string())
    });
}

#[test]
fn constant_powers_real4() {
    let Some(ls) = lines("pow_r4.tsv.gz") else {
        return;
    };
    let mut bad = 0;
    for l in &ls {
        let w: Vec<u32> = l
            .split_whitespace()
            .map(|h| u32::from_str_radix(h, 16).unwrap())
            .collect();
        let x = f32::from_bits(w[0]);
        let got = [
            intrinsics::powc32(x, 3),
            intrinsics::powc32(x, 5),
            intrinsics::powc32(x, 6),
            intrinsics::powc32(x, 7),
            intrinsics::powc32(x, 13),
            intrinsics::powr32(x, 1.5),
        ];
        for (k, g) in got.iter().enumerate() {
            let want = f32::from_bits(w[k + 1]);
            if g.to_bits() != want.to_bits() && !(g.is_nan() && want.is_nan()) {
                if bad < 10 {
                    eprintln!("x={:e} item {}: got {:e} want {:e}", x, k, g, want);
                }
                bad += 1;
            }
        }
    }
    assert_eq!(bad, 0);
}
