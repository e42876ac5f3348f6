//! `sphysics vtu` read back by an independent reader (vtkio): a short run of
//! our own dam-break case (golden/dambreak/case.txt, 3 frames) made in a temp
//! folder with `sphysics gen` and `sphysics run`, turned into .vtu files
//! whose point counts, positions and values must be those of the frame files;
//! and `sphysics plot` on the same run gives well-formed PNGs. Needs no
//! ../shared.

mod common;

use std::path::Path;
use std::process::Command;

use vtkio::model::{Attribute, DataSet, IOBuffer, Piece, VertexNumbers};

fn sphysics(args: &[&str], dir: &Path) -> std::process::Output {
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run sphysics");
    assert!(
        out.status.success(),
        "sphysics {args:?} failed ({}):\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// The (7e16.8) records of a frame file, parsed as the solver writes them.
fn frame_columns(p: &Path) -> Vec<[f64; 7]> {
    let text = std::fs::read_to_string(p).unwrap();
    text.lines()
        .map(|l| {
            let mut r = [0f64; 7];
            for (k, v) in r.iter_mut().enumerate() {
                *v = l[k * 16..(k + 1) * 16].trim().parse().unwrap();
            }
            r
        })
        .collect()
}

fn f32s(b: &IOBuffer) -> Vec<f32> {
    match b {
        IOBuffer::F32(v) => v.clone(),
        other => panic!("expected Float32 data, got {other:?}"),
    }
}

/// (np, nb) from the generated INDAT (records 26 and 27).
fn np_nb(d: &Path) -> (usize, usize) {
    let t = std::fs::read_to_string(d.join("INDAT")).unwrap();
    let rec: Vec<&str> = t.lines().collect();
    let first = |l: &str| {
        l.split_whitespace()
            .next()
            .unwrap()
            .parse::<usize>()
            .unwrap()
    };
    (first(rec[25]), first(rec[26]))
}

#[test]
fn vtu_frames_read_back_with_vtkio() {
    let case_dir = common::own_golden_dir().join("dambreak");
    let case = std::fs::read(case_dir.join("case.txt")).unwrap();
    let case = common::set_case_value(&case, "end time and output interval", "0.007,0.002");
    let d = common::fresh_dir("post-vtu");
    std::fs::write(d.join("case.txt"), &case).unwrap();
    sphysics(&["gen", "--dir", ".", "case.txt"], &d);
    let run = sphysics(&["run", ".", "--quiet", "--threads", "1"], &d);
    assert!(
        run.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let (np, nb) = np_nb(&d);
    let frames = common::frames_in(&d);
    assert!(frames.len() >= 2, "{frames:?}");
    let out = sphysics(&["vtu", "."], &d);
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(said.contains("frames.pvd"), "{said}");

    let pvd = std::fs::read_to_string(d.join("vtu/frames.pvd")).unwrap();
    let mut names = vec!["IPART".to_string()];
    names.extend(frames.iter().cloned());
    let mut last_time = -1.0;
    for (k, name) in names.iter().enumerate() {
        let vtu = format!("PART_{k:04}.vtu");
        // The collection lists each frame with a time that grows.
        let line = pvd
            .lines()
            .find(|l| l.contains(&format!("file=\"{vtu}\"")))
            .unwrap_or_else(|| panic!("{vtu} not in frames.pvd:\n{pvd}"));
        let t: f64 = line
            .split("timestep=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap()
            .parse()
            .unwrap();
        assert!(t > last_time, "{line}");
        last_time = t;

        let want = frame_columns(&d.join(name));
        assert_eq!(want.len(), np, "{name}");
        let vtk =
            vtkio::Vtk::import(d.join("vtu").join(&vtu)).unwrap_or_else(|e| panic!("{vtu}: {e:?}"));
        let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
            panic!("{vtu}: not an UnstructuredGrid")
        };
        assert_eq!(pieces.len(), 1);
        let Piece::Inline(p) = &pieces[0] else {
            panic!("{vtu}: piece not inline")
        };
        assert_eq!(p.num_points(), np, "{vtu}");
        assert_eq!(p.cells.types.len(), np);
        assert!(p
            .cells
            .types
            .iter()
            .all(|t| *t == vtkio::model::CellType::Vertex));
        if let VertexNumbers::XML { connectivity, .. } = &p.cells.cell_verts {
            assert_eq!(connectivity.len(), np);
        }
        let pts: Vec<f64> = p.points.cast_into().unwrap();
        assert_eq!(pts.len(), 3 * np);
        let mut arrays = std::collections::BTreeMap::new();
        for a in &p.data.point {
            if let Attribute::DataArray(a) = a {
                arrays.insert(a.name.clone(), a.data.clone());
            }
        }
        let col = |n: &str| f32s(&arrays[n]);
        let (u, w, rho, pr, m) = (col("u"), col("w"), col("rho"), col("p"), col("mass"));
        let ty: Vec<i32> = arrays["type"].cast_into().unwrap();
        for (i, r) in want.iter().enumerate() {
            assert_eq!(pts[3 * i] as f32, r[0] as f32, "{vtu} x of {}", i + 1);
            assert_eq!(pts[3 * i + 1], 0.0);
            assert_eq!(pts[3 * i + 2] as f32, r[1] as f32, "{vtu} z of {}", i + 1);
            for (got, k, what) in [
                (&u, 2, "u"),
                (&w, 3, "w"),
                (&rho, 4, "rho"),
                (&pr, 5, "p"),
                (&m, 6, "mass"),
            ] {
                assert_eq!(got[i], r[k] as f32, "{vtu} {what} of particle {}", i + 1);
            }
            assert_eq!(ty[i], i32::from(i >= nb), "{vtu} type of {}", i + 1);
        }
    }

    // sphysics plot: energy, particle snapshot and probe series PNGs, each a
    // well-formed PNG (chunk CRCs, IDAT inflating to the image's size).
    std::fs::write(
        d.join("gauges.csv"),
        "time,G1,G2\n0.0,0.50,0.40\n0.002,0.52,0.41\n0.004,0.55,0.43\n",
    )
    .unwrap();
    let out = sphysics(&["plot", ".", "--color", "speed", "--frame", "2"], &d);
    let listed = String::from_utf8_lossy(&out.stdout);
    for name in ["energy.png", "particles_PART_0002.png", "gauges.png"] {
        assert!(listed.contains(name), "{listed}");
        check_png(&d.join("plots").join(name));
    }
    assert!(!d.join("plots/pressure.png").exists());

    // --exaggerate stretches z: the snapshot grows taller, as wide as before.
    let flat = check_png(&d.join("plots/particles_PART_0002.png"));
    let out = sphysics(
        &[
            "plot",
            ".",
            "--frame",
            "2",
            "--exaggerate",
            "3",
            "--out",
            "tall",
        ],
        &d,
    );
    assert!(out.status.success(), "{out:?}");
    let tall = check_png(&d.join("tall/particles_PART_0002.png"));
    assert_eq!(tall.0, flat.0);
    assert!(tall.1 > flat.1, "{flat:?} -> {tall:?}");
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(["plot", ".", "--exaggerate", "0"])
        .current_dir(&d)
        .output()
        .expect("run sphysics");
    assert_eq!(out.status.code(), Some(2), "{out:?}");
    assert!(String::from_utf8_lossy(&out.stderr).contains("must be from 0.001 to 1000"));

    // --fluid-only keeps the np - nb fluid particles.
    sphysics(&["vtu", ".", "--fluid-only", "--out", "fluid"], &d);
    let vtk = vtkio::Vtk::import(d.join("fluid/PART_0001.vtu")).unwrap();
    let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
        panic!()
    };
    let Piece::Inline(p) = &pieces[0] else {
        panic!()
    };
    assert_eq!(p.num_points(), np - nb);
    common::cleanup(&d);
}

/// A PNG as `sphysics plot` writes it: signature, IHDR (8-bit RGB), chunk
/// CRCs, and IDAT that inflates to height rows of 1 + 3 × width bytes.
/// Checks the PNG at `p` (see the call) and gives its (width, height).
fn check_png(p: &Path) -> (u32, u32) {
    use std::io::Read;
    let b = std::fs::read(p).unwrap();
    assert_eq!(&b[..8], b"\x89PNG\r\n\x1a\n", "{}", p.display());
    let mut at = 8;
    let (mut w, mut h, mut idat) = (0u32, 0u32, Vec::new());
    let mut kinds = Vec::new();
    while at < b.len() {
        let len = u32::from_be_bytes(b[at..at + 4].try_into().unwrap()) as usize;
        let kind = &b[at + 4..at + 8];
        let data = &b[at + 8..at + 8 + len];
        let crc = u32::from_be_bytes(b[at + 8 + len..at + 12 + len].try_into().unwrap());
        let mut hsh = crc32fast::Hasher::new();
        hsh.update(kind);
        hsh.update(data);
        assert_eq!(hsh.finalize(), crc, "{}: CRC", p.display());
        match kind {
            b"IHDR" => {
                w = u32::from_be_bytes(data[0..4].try_into().unwrap());
                h = u32::from_be_bytes(data[4..8].try_into().unwrap());
                assert_eq!(&data[8..10], &[8, 2], "8-bit RGB");
            }
            b"IDAT" => idat.extend_from_slice(data),
            _ => {}
        }
        kinds.push(String::from_utf8_lossy(kind).into_owned());
        at += 12 + len;
    }
    assert_eq!(kinds.last().map(String::as_str), Some("IEND"));
    let mut raw = Vec::new();
    flate2::read::ZlibDecoder::new(&idat[..])
        .read_to_end(&mut raw)
        .unwrap();
    assert!(w > 100 && h > 100, "{w}x{h}");
    assert_eq!(raw.len(), (h * (1 + 3 * w)) as usize, "{}", p.display());
    // Not blank: some pixels are not white.
    assert!(raw.iter().any(|&v| v < 200), "{} is blank", p.display());
    (w, h)
}
