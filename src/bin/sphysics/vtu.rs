//! `sphysics vtu`: ParaView files from a run folder. Each frame (IPART as
//! frame 0, PART_nnnn) becomes one `.vtu` (VTK XML UnstructuredGrid, ASCII
//! data, one VTK_VERTEX cell per particle, points (x, 0, z)), and one `.pvd`
//! collection lists them with their simulated times.

use crate::frames::{self, Frame, Indat, Particles};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Which particles to write.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Select {
    All,
    Fluid,
    Boundary,
}

/// Write every frame of `dir` into `out`; returns the .pvd path and the
/// number of frames.
pub fn write_all(dir: &Path, out: &Path, sel: Select) -> Result<(PathBuf, usize), String> {
    let indat = frames::read_indat(dir)?;
    let list = frames::list_frames(dir, &indat)?;
    if list.is_empty() {
        return Err(format!(
            "{}: no frames (no IPART and no PART_nnnn files)",
            dir.display()
        ));
    }
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {}", out.display(), e))?;
    let mut pvd = String::from(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n",
    );
    for f in &list {
        let ps = frames::read_particles(&f.path, indat.np)?;
        let file = format!("{}.vtu", vtu_stem(f));
        let xml = vtu_xml(&ps, &indat, sel);
        let p = out.join(&file);
        std::fs::write(&p, xml).map_err(|e| format!("{}: {}", p.display(), e))?;
        let _ = writeln!(
            pvd,
            "    <DataSet timestep=\"{:e}\" group=\"\" part=\"0\" file=\"{}\"/>",
            f.time, file
        );
    }
    pvd.push_str("  </Collection>\n</VTKFile>\n");
    let p = out.join("frames.pvd");
    std::fs::write(&p, pvd).map_err(|e| format!("{}: {}", p.display(), e))?;
    Ok((p, list.len()))
}

/// `PART_0000` for IPART, the frame's own name otherwise.
pub fn vtu_stem(f: &Frame) -> String {
    if f.index == 0 && f.name == "IPART" {
        "PART_0000".into()
    } else {
        f.name.clone()
    }
}

/// One frame as a VTU document. Point data: u, w, rho, p, mass (as in the
/// frame file), velocity (u, 0, w), type (0 boundary, 1 fluid), id (the
/// particle's 1-based index in the frame file).
pub fn vtu_xml(ps: &Particles, indat: &Indat, sel: Select) -> String {
    let keep: Vec<usize> = (0..ps.len())
        .filter(|&i| {
            let boundary = i < indat.nb;
            match sel {
                Select::All => true,
                Select::Fluid => !boundary,
                Select::Boundary => boundary,
            }
        })
        .collect();
    let n = keep.len();
    let mut s = String::with_capacity(n * 200 + 2000);
    s.push_str("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <UnstructuredGrid>\n");
    let _ = writeln!(
        s,
        "    <Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{n}\">"
    );
    s.push_str("      <PointData Scalars=\"p\" Vectors=\"velocity\">\n");
    let f32s = |s: &mut String, name: &str, v: &[f32]| {
        let _ = write!(
            s,
            "        <DataArray type=\"Float32\" Name=\"{name}\" format=\"ascii\">\n         "
        );
        for &i in &keep {
            let _ = write!(s, " {:e}", v[i]);
        }
        s.push_str("\n        </DataArray>\n");
    };
    f32s(&mut s, "u", &ps.u);
    f32s(&mut s, "w", &ps.w);
    f32s(&mut s, "rho", &ps.rho);
    f32s(&mut s, "p", &ps.p);
    f32s(&mut s, "mass", &ps.mass);
    s.push_str("        <DataArray type=\"Float32\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n         ");
    for &i in &keep {
        let _ = write!(s, " {:e} 0 {:e}", ps.u[i], ps.w[i]);
    }
    s.push_str("\n        </DataArray>\n");
    s.push_str("        <DataArray type=\"Int32\" Name=\"type\" format=\"ascii\">\n         ");
    for &i in &keep {
        s.push_str(if i < indat.nb { " 0" } else { " 1" });
    }
    s.push_str("\n        </DataArray>\n");
    s.push_str("        <DataArray type=\"Int32\" Name=\"id\" format=\"ascii\">\n         ");
    for &i in &keep {
        let _ = write!(s, " {}", i + 1);
    }
    s.push_str("\n        </DataArray>\n      </PointData>\n");
    s.push_str("      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n         ");
    for &i in &keep {
        let _ = write!(s, " {:e} 0 {:e}", ps.x[i], ps.z[i]);
    }
    s.push_str("\n        </DataArray>\n      </Points>\n      <Cells>\n");
    s.push_str(
        "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n         ",
    );
    for k in 0..n {
        let _ = write!(s, " {k}");
    }
    s.push_str("\n        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n         ");
    for k in 0..n {
        let _ = write!(s, " {}", k + 1);
    }
    s.push_str("\n        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n         ");
    for _ in 0..n {
        s.push_str(" 1");
    }
    s.push_str(
        "\n        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n",
    );
    s
}
