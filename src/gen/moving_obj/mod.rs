//! MovingObj: port of gate, wavemaker, RaichlenWedge_Particles, FloatingBodies_Particles, FloatingSquare_Particles, Antifer_Particles, Tetrapod_Particles.
//!
//! The moving boundaries: a gate and a wavemaker paddle (prescribed motion,
//! parameters in the files `gate` and `wavemaker`), the sliding wedge of the
//! Raichlen benchmark (`Tsunami_Landslide.txt`) and the floating bodies
//! (`Floating_Bodies.txt`). Their particles are boundary particles, so their
//! density and pressure are set later for all of them by p_boundaries or
//! correct_p_boundaries.
//!
//! Types follow the original's implicit typing: `dx`, `dz`, the local
//! `ZZmin/ZZmax`, `XX_extra`, `Xwall`, `dxW/dyW/dzW` and the `x1, z1` positions
//! are REAL(8); the body tables, `dy` and the other locals (`x`, `z`, `hk`,
//! `dx_Box`, `u1`, ...) are REAL(4).
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::common::NUM_FB_MAX;
use super::obstacles::bad_input;
use super::Gen;
use crate::error::Result;
use crate::fortran::edit::e64;
use crate::fortran::intrinsics::{int64, nint64, powc32};
use crate::fortran::{Item, Slot};

mod antifer;
mod floating;
mod wavemaker;
mod wedge;

/// Declared length of the paddle file name (CHARACTER(LEN=40)) in both
/// programs; the solver reads it back with the same length.
const PADDLE_NAME_LEN: usize = 40;

/// The name as a CHARACTER(LEN=40) variable holds and prints it.
fn padded_name(s: &str) -> String {
    format!("{:<width$}", s, width = PADDLE_NAME_LEN)
}

impl Gen {
    /// Port of gate (unit 77 'gate' is open).
    pub fn gate(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
    ) -> Result<()> {
        let _ = (beta, theta);
        let (Xwall, ZZmin, ZZmax) = self.read_gate()?;
        let YYmax = 0f32;
        let M_end = 0i32;
        let M_ini = 0i32;

        let L_end = nint64(ZZmax / dz);
        let L_ini = nint64(ZZmin / dz);

        self.say(&[
            Item::I(M_end),
            Item::I(M_ini),
            Item::I(L_end),
            Item::I(L_ini),
        ]);
        self.say(&[Item::S("Begining of gate at "), Item::I(*nn + 1)]);

        self.c.moving.ngate_ini = *nn + 1;

        for j in M_ini..=M_end {
            for k in L_ini..=L_end {
                self.place_at_rest(nn, Xwall, j as f32 * dy, k as f64 * dz);

                let yj = (j as f32 + 0.5) * dy;
                let zk = (k as f32 + 0.5) as f64 * dz;
                if yj <= YYmax && zk <= ZZmax {
                    self.place_at_rest(nn, Xwall + 0.5f32 as f64 * dx, yj, zk);
                }
            }
        }

        self.say(&[Item::S("End of gate at "), Item::I(*nn)]);

        self.c.moving.ngate_end = *nn;

        self.write_gate_file();
        Ok(())
    }

    /// gate: its x, its extent in z (Xwall, ZZmin, ZZmax), read; its
    /// velocity and start time, read into the state.
    fn read_gate(&mut self) -> Result<(f64, f64, f64)> {
        let mut Xwall = 0f64;
        self.say_str(" Gate position in X coordinates ??");
        self.say_str(" X Wall ??");
        self.read(
            &mut [Slot::R8(&mut Xwall)],
            "Gate position in X coordinates",
        )?;
        self.say(&[Item::R8(Xwall)]);

        let mut ZZmin = 0f64;
        let mut ZZmax = 0f64;
        self.say_str(" Start and end of the gate in Z ??");
        self.say_str(" ZZMin, ZZmax ??");
        self.read(
            &mut [Slot::R8(&mut ZZmin), Slot::R8(&mut ZZmax)],
            "gate ZZMin, ZZmax",
        )?;
        self.say(&[Item::R8(ZZmin), Item::R8(ZZmax)]);

        self.say_str(" GATE Velocity  ?? ");
        self.say_str(" Vx,Vz??");
        let (mut vx, mut vz) = (self.c.moving.VXgate, self.c.moving.VZgate);
        self.read(
            &mut [Slot::R4(&mut vx), Slot::R4(&mut vz)],
            "GATE Velocity Vx,Vz",
        )?;
        self.c.moving.VXgate = vx;
        self.c.moving.VZgate = vz;
        self.say(&[Item::R4(vx), Item::R4(vz)]);

        self.say_str(" Initial time to start gate movement??");
        self.say_str(" tgate ??");
        let mut tgate = self.c.moving.tgate;
        self.read(&mut [Slot::R4(&mut tgate)], "tgate")?;
        self.c.moving.tgate = tgate;
        self.say(&[Item::R4(tgate)]);

        Ok((Xwall, ZZmin, ZZmax))
    }

    /// gate: the `gate` file (its particles, velocity and start time).
    fn write_gate_file(&mut self) {
        self.wr(77, &[Item::I(self.c.moving.ngate_ini)]);
        self.wr(77, &[Item::I(self.c.moving.ngate_end)]);
        self.wr(
            77,
            &[
                Item::R4(self.c.moving.VXgate),
                Item::R4(self.c.moving.VZgate),
            ],
        );
        self.wr(77, &[Item::R4(self.c.moving.tgate)]);
    }
}

/// The per-body values the screen report prints.
struct BodyReport {
    density: f32,
    mass: f32,
    inertia: f32,
    xc: f32,
    zc: f32,
    u: f32,
    w: f32,
    angle: f32,
    omega: f32,
}

impl super::common::Common {
    fn body_report(&self, nb: usize) -> BodyReport {
        BodyReport {
            density: self.rigid.cylinderDensity[nb],
            mass: self.rigid.bigMass[nb],
            inertia: self.rigid.bigInertiaYY[nb],
            xc: self.rigid.Box_XC[nb],
            zc: self.rigid.Box_ZC[nb],
            u: self.rigid.bigU[nb],
            w: self.rigid.bigW[nb],
            angle: self.rigid.body_Angle[nb],
            omega: self.rigid.bigOmega[nb],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    /// A fresh folder for a test's input files.
    fn temp_dir(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!(
            "sphysics-moving-obj-{}-{}",
            tag,
            std::process::id()
        ));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    /// A generator reading `input` with the state box/beach leave behind.
    fn gen(input: &str, dir: &std::path::Path, iBC: i32) -> Gen {
        let mut g = Gen::new("case.txt", input, Box::new(std::io::sink()), dir);
        g.c.phys.pi = 4.0 * 1f32.atan();
        g.c.normals.iBC = iBC;
        g.c.phys.rho0 = 1000.0;
        g
    }

    fn file(g: &Gen, name: &str) -> String {
        let (_, b) = g.files().filter(|(n, _)| *n == name).last().unwrap();
        String::from_utf8(b.to_vec()).unwrap()
    }

    const PADDLE_INPUT: &str = "3  paddle type\n0.0  centre\npaddle.dat  file\n0.5  SWL\n\
        0.0,0.1  ZZmin ZZmax\n0.0  twavemaker\n1  Nfreq\n0.0  stroke\n0\n0\n0\n";

    #[test]
    fn prescribed_paddle_starts_at_first_row() {
        let d = temp_dir("paddle");
        std::fs::write(
            d.join("paddle.dat"),
            "0.00\t0.125\t-0.03\n0.05\t0.1279\t-0.02\n",
        )
        .unwrap();
        let mut g = gen(PADDLE_INPUT, &d, 1);
        g.open(66, "wavemaker");
        let mut nn = 10;
        g.wavemaker(&mut nn, 0.02, 0.0, 0.02, 0.0, 0.0).unwrap();
        // L = 0..=5: one repulsive layer of six particles at x = 0.125.
        assert_eq!(nn, 16);
        assert_eq!(g.c.moving.X_PaddleStart_3, 0.125);
        for k in 11..=16 {
            assert_eq!(g.c.part.xp[k], 0.125f32 as f64);
            assert_eq!(g.c.part.zp[k], (k - 11) as f64 * 0.02);
        }
        assert_eq!(g.c.normals.iBP_Pointer_Info[11][3..], [12, 11]);
        assert_eq!(g.c.normals.iBP_Pointer_Info[16][3..], [16, 15]);
        let w = file(&g, "wavemaker");
        let lines: Vec<&str> = w.lines().collect();
        assert_eq!(lines[0], "           3");
        assert_eq!(lines[1], "          11");
        assert_eq!(lines[2], "          16");
        assert_eq!(lines[9], format!(" {:<40}", "paddle.dat"));
        assert!(!g.is_open(66), "the wavemaker closes its unit");
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn missing_paddle_file_is_named() {
        let d = temp_dir("nofile");
        let mut g = gen(PADDLE_INPUT, &d, 1);
        g.open(66, "wavemaker");
        let mut nn = 0;
        let e = g.wavemaker(&mut nn, 0.02, 0.0, 0.02, 0.0, 0.0).unwrap_err();
        assert_eq!(e.file, "paddle.dat");
        assert!(e.message.contains("prescribed paddle motion"), "{}", e);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn non_numeric_paddle_row_names_file_and_line() {
        let d = temp_dir("badrow");
        std::fs::write(d.join("paddle.dat"), "\n0 0.1 0\n0.05 0.2 x1\n").unwrap();
        let mut g = gen(PADDLE_INPUT, &d, 1);
        g.open(66, "wavemaker");
        let mut nn = 0;
        let e = g.wavemaker(&mut nn, 0.02, 0.0, 0.02, 0.0, 0.0).unwrap_err();
        assert_eq!((e.file.as_str(), e.line), ("paddle.dat", Some(3)));
        assert!(e.message.contains("x1"), "{}", e);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn bad_paddle_type_is_an_error() {
        let d = std::env::temp_dir();
        let mut g = gen("4  paddle type\n", &d, 1);
        g.open(66, "wavemaker");
        let mut nn = 0;
        let e = g.wavemaker(&mut nn, 0.02, 0.0, 0.02, 0.0, 0.0).unwrap_err();
        assert_eq!((e.file.as_str(), e.line), ("case.txt", Some(1)));
        assert!(e.message.contains("paddle type = 4"), "{}", e);
    }

    #[test]
    fn second_wavemaker_goes_to_fort_66() {
        let d = std::env::temp_dir();
        let one = "1\n0.1\n0.0,0.04\n0.0\n1\n0.05\n1.4\n0\n0\n";
        let mut g = gen(&format!("{one}{one}"), &d, 1);
        g.open(66, "wavemaker");
        let mut nn = 0;
        g.wavemaker(&mut nn, 0.02, 0.0, 0.02, 0.0, 0.0).unwrap();
        g.wavemaker(&mut nn, 0.02, 0.0, 0.02, 0.0, 0.0).unwrap();
        assert_eq!(nn, 6);
        assert!(file(&g, "wavemaker").starts_with("           1\n           1\n           3\n"));
        assert!(file(&g, "fort.66").starts_with("           1\n           4\n           6\n"));
    }

    #[test]
    fn more_than_100_frequencies() {
        let d = std::env::temp_dir();
        let mut s = String::from("1\n0.1\n0.0,0.02\n0.0\n150\n");
        for n in 0..150 {
            s.push_str(&format!("{}\n1.0\n0\n0\n", n as f32 * 0.001));
        }
        let mut g = gen(&s, &d, 2);
        g.open(66, "wavemaker");
        let mut nn = 0;
        g.wavemaker(&mut nn, 0.02, 0.0, 0.02, 0.0, 0.0).unwrap();
        assert_eq!(g.c.moving.A_wavemaker[150], 149.0f32 * 0.001);
        assert_eq!(file(&g, "wavemaker").lines().count(), 11 + 4 * 150);
    }

    #[test]
    fn dalrymple_paddle_first_staggered_x_is_zero_based() {
        // Below ZZmin no paddle particle is placed, but the staggered one is,
        // at the x the reference build reads for the not yet set XX_extra (0).
        let d = std::env::temp_dir();
        let mut g = gen("1\n0.1\n0.0,0.04\n0.0\n1\n0.05\n1.4\n0\n0\n", &d, 2);
        g.open(66, "wavemaker");
        let mut nn = 0;
        g.wavemaker(&mut nn, 0.02, 0.0, 0.02, 0.0, 0.0).unwrap();
        assert_eq!(nn, 4);
        assert_eq!(g.c.part.xp[1], 0.5f32 as f64 * 0.02);
        assert_eq!(g.c.part.xp[2], 0.1f32 as f64);
        assert_eq!(g.c.part.xp[3], 0.1f32 as f64 + 0.5f32 as f64 * 0.02);
    }

    #[test]
    fn gate_record() {
        let d = std::env::temp_dir();
        let mut g = gen("0.388\n0.,0.02\n0.,1.5\n0\n", &d, 2);
        g.open(77, "gate");
        let mut nn = 100;
        g.gate(&mut nn, 0.005, 0.0, 0.005, 0.0, 0.0).unwrap();
        g.close(77);
        // k = 0..=4 plus four staggered particles below ZZmax.
        assert_eq!(nn, 109);
        assert_eq!(
            file(&g, "gate"),
            "         101\n         109\n   0.00000000       1.50000000    \n   0.00000000    \n"
        );
    }

    #[test]
    fn floating_square_record_and_outline() {
        let d = temp_dir("square");
        let input = "1\n0.06,0.06\n1.0\n2.38,0.16\n0.0,0.0\n0.0,0.0\n0.0,0.0\n0.20\n";
        let mut g = gen(input, &d, 1);
        g.open(88, "Floating_Bodies.txt");
        let mut nn = 518;
        let mut dz = 0.01;
        g.FloatingBodies_Particles(&mut nn, 200, 475, 0, 0.01, 0.0, &mut dz, 0.0)
            .unwrap();
        g.close(88);
        // Four sides of seven points each.
        assert_eq!(nn, 546);
        assert_eq!(dz, 0.01, "the original never changes dz here");
        let f = file(&g, "Floating_Bodies.txt");
        let want = "           1\n   3.59999990    \n   2.15999992E-03\n   \
            5.99999987E-02   5.99999987E-02\n   1000.00000    \n   1.00000000    \n  \
            0.200000003    \n   2.41000009      0.189999998    \n   0.00000000       \
            0.00000000       0.00000000    \n         546\n";
        assert_eq!(f, want);
    }

    #[test]
    fn unsupported_floating_types_are_errors() {
        let d = std::env::temp_dir();
        for t in [0, 3, 4, 7] {
            let mut g = gen(&format!("{t}\n"), &d, 1);
            g.open(88, "Floating_Bodies.txt");
            let mut nn = 0;
            let mut dz = 0.01;
            let e = g
                .FloatingBodies_Particles(&mut nn, 0, 0, 0, 0.01, 0.0, &mut dz, 0.0)
                .unwrap_err();
            assert_eq!(e.line, Some(1), "type {t}: {e}");
        }
    }
}
