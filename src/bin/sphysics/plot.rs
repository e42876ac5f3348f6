//! `sphysics plot`: PNG figures of a run folder: the fluid energies over
//! time (ENERGY), a particle snapshot coloured by pressure or speed, and the
//! probe series of `gauges.csv` / `pressure.csv` when present (header
//! `time,NAME,...`, one row per sample); and `sphysics flume profile -o`'s
//! incident height along the flume.
//!
//! Drawn with plotters into an RGB buffer, encoded here as PNG (zlib through
//! flate2); labels use DejaVu Sans, embedded in the binary (see
//! assets/fonts/LICENSE-DejaVu.txt).

use crate::frames::{self, Indat, Particles};
use plotters::coord::types::RangedCoordf64 as Rf64;
use plotters::prelude::*;
use std::io::Write;
use std::path::{Path, PathBuf};

static FONT: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");
const FONT_NAME: &str = "sans-serif";

fn font_once() -> Result<(), String> {
    static INIT: std::sync::Once = std::sync::Once::new();
    let mut r = Ok(());
    INIT.call_once(|| {
        r = plotters::style::register_font(FONT_NAME, FontStyle::Normal, FONT)
            .map_err(|_| "the embedded font cannot be read".to_string());
    });
    r
}

/// What to colour the particles by.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ColorBy {
    Pressure,
    Speed,
}

/// A PNG of `w`×`h` RGB pixels.
pub fn write_png(path: &Path, w: u32, h: u32, rgb: &[u8]) -> Result<(), String> {
    let err = |e: std::io::Error| format!("{}: {}", path.display(), e);
    let mut raw = Vec::with_capacity(rgb.len() + h as usize);
    for row in rgb.chunks(w as usize * 3) {
        raw.push(0u8); // filter: none
        raw.extend_from_slice(row);
    }
    let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
    z.write_all(&raw).map_err(err)?;
    let idat = z.finish().map_err(err)?;
    let mut ihdr = Vec::new();
    ihdr.extend_from_slice(&w.to_be_bytes());
    ihdr.extend_from_slice(&h.to_be_bytes());
    ihdr.extend_from_slice(&[8, 2, 0, 0, 0]); // 8-bit RGB
    let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
    for (kind, data) in [
        (b"IHDR", &ihdr[..]),
        (b"IDAT", &idat[..]),
        (b"IEND", &[][..]),
    ] {
        png.extend_from_slice(&(data.len() as u32).to_be_bytes());
        let mut crc = crc32fast::Hasher::new();
        crc.update(kind);
        crc.update(data);
        png.extend_from_slice(kind);
        png.extend_from_slice(data);
        png.extend_from_slice(&crc.finalize().to_be_bytes());
    }
    std::fs::write(path, png).map_err(err)
}

fn draw_err<E: std::fmt::Debug>(e: E) -> String {
    format!("drawing failed: {e:?}")
}

/// Render with a closure on a `w`×`h` canvas, then save as PNG.
fn render(
    path: &Path,
    (w, h): (u32, u32),
    f: impl FnOnce(&DrawingArea<BitMapBackend, plotters::coord::Shift>) -> Result<(), String>,
) -> Result<(), String> {
    font_once()?;
    let mut buf = vec![255u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        f(&root)?;
        root.present().map_err(draw_err)?;
    }
    write_png(path, w, h, &buf)
}

/// Columns of a whitespace-separated numeric file (ENERGY): rows that do
/// not parse entirely are skipped.
fn numeric_rows(path: &Path) -> Result<Vec<Vec<f64>>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {}", path.display(), e))?;
    Ok(text
        .lines()
        .filter_map(|l| {
            let v: Result<Vec<f64>, _> = l.split_whitespace().map(str::parse::<f64>).collect();
            v.ok().filter(|v| !v.is_empty())
        })
        .collect())
}

/// A line chart of named series against time.
fn line_chart(
    path: &Path,
    title: &str,
    ylabel: &str,
    t: &[f64],
    series: &[(String, Vec<f64>)],
) -> Result<(), String> {
    let (t0, t1) = range(t.iter().copied());
    let (y0, y1) = range(series.iter().flat_map(|(_, v)| v.iter().copied()));
    render(path, (900, 560), |root| {
        let mut chart = ChartBuilder::on(root)
            .caption(title, (FONT_NAME, 24))
            .margin(12)
            .x_label_area_size(46)
            .y_label_area_size(80)
            .build_cartesian_2d(t0..t1, y0..y1)
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .x_desc("time (s)")
            .y_desc(ylabel)
            .label_style((FONT_NAME, 15))
            .axis_desc_style((FONT_NAME, 17))
            .draw()
            .map_err(draw_err)?;
        for (k, (name, v)) in series.iter().enumerate() {
            let c = Palette99::pick(k).to_rgba();
            chart
                .draw_series(LineSeries::new(
                    t.iter().copied().zip(v.iter().copied()),
                    c.stroke_width(2),
                ))
                .map_err(draw_err)?
                .label(name.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
        }
        legend(&mut chart)
    })
}

/// The charts' legend box, drawn last.
fn legend<'a, 'b: 'a>(
    chart: &mut ChartContext<'a, BitMapBackend<'b>, Cartesian2d<Rf64, Rf64>>,
) -> Result<(), String> {
    chart
        .configure_series_labels()
        .label_font((FONT_NAME, 15))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(draw_err)
}

/// (min, max) with a margin; a flat or empty range is widened.
fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut a, mut b) = (f64::INFINITY, f64::NEG_INFINITY);
    for x in v.filter(|x| x.is_finite()) {
        a = a.min(x);
        b = b.max(x);
    }
    if !a.is_finite() {
        return (0.0, 1.0);
    }
    if b - a <= f64::EPSILON * a.abs().max(1.0) {
        return (a - 0.5 * a.abs().max(1.0), b + 0.5 * b.abs().max(1.0));
    }
    let m = 0.04 * (b - a);
    (a - m, b + m)
}

/// energy.png from ENERGY (time, then kinetic, potential and thermal energy
/// of the fluid, then the same of the boundary; energy_2D): the fluid's
/// kinetic energy, the change of its potential energy and of its mechanical
/// energy (kinetic + potential) since the first record, and its thermal
/// energy.
pub fn energy_png(dir: &Path, out: &Path) -> Result<PathBuf, String> {
    let rows = numeric_rows(&dir.join("ENERGY"))?;
    let rows: Vec<&Vec<f64>> = rows.iter().filter(|r| r.len() >= 4).collect();
    if rows.is_empty() {
        return Err(format!(
            "{}: no energy records",
            dir.join("ENERGY").display()
        ));
    }
    let t: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    let (ek0, ep0) = (rows[0][1], rows[0][2]);
    let series = vec![
        ("kinetic".to_string(), rows.iter().map(|r| r[1]).collect()),
        (
            "potential - potential(0)".to_string(),
            rows.iter().map(|r| r[2] - ep0).collect(),
        ),
        (
            "kinetic + potential - same at t(0)".to_string(),
            rows.iter().map(|r| r[1] + r[2] - ek0 - ep0).collect(),
        ),
        ("thermal".to_string(), rows.iter().map(|r| r[3]).collect()),
    ];
    let p = out.join("energy.png");
    line_chart(
        &p,
        "Fluid energy (ENERGY)",
        "energy (J per m width)",
        &t,
        &series,
    )?;
    Ok(p)
}

/// A probe CSV (`time,NAME,...`) as a line chart; None if it is absent.
pub fn csv_png(
    dir: &Path,
    out: &Path,
    file: &str,
    ylabel: &str,
) -> Result<Option<PathBuf>, String> {
    let path = dir.join(file);
    if !path.is_file() {
        return Ok(None);
    }
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {}", path.display(), e))?;
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap_or("")
        .split(',')
        .map(|s| s.trim().to_string())
        .collect();
    if header.len() < 2 {
        return Err(format!(
            "{}: header `time,NAME,...` expected",
            path.display()
        ));
    }
    let mut t = Vec::new();
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); header.len() - 1];
    for (n, l) in lines.enumerate() {
        if l.trim().is_empty() {
            continue;
        }
        let v: Result<Vec<f64>, _> = l.split(',').map(|s| s.trim().parse::<f64>()).collect();
        let v = v.map_err(|_| format!("{}, line {}: not a number", path.display(), n + 2))?;
        if v.len() != header.len() {
            return Err(format!(
                "{}, line {}: {} values, the header has {}",
                path.display(),
                n + 2,
                v.len(),
                header.len()
            ));
        }
        t.push(v[0]);
        for (c, x) in cols.iter_mut().zip(&v[1..]) {
            c.push(*x);
        }
    }
    let series: Vec<(String, Vec<f64>)> = header[1..].iter().cloned().zip(cols).collect();
    let p = out.join(format!("{}.png", file.trim_end_matches(".csv")));
    line_chart(&p, file, ylabel, &t, &series)?;
    Ok(Some(p))
}

/// `sphysics flume profile -o`: the stations' incident heights against
/// their distance from the paddle, the designed height as a dashed line,
/// the flume from the paddle (0) to the wall (`to_wall`).
pub fn profile_png(
    path: &Path,
    points: &[(f64, f64)],
    design: Option<f64>,
    to_wall: f64,
) -> Result<(), String> {
    let top = points
        .iter()
        .map(|p| p.1)
        .chain(design)
        .filter(|h| h.is_finite())
        .fold(0.0f64, f64::max);
    let y1 = if top > 0.0 { 1.15 * top } else { 1.0 };
    render(path, (900, 480), |root| {
        let mut chart = ChartBuilder::on(root)
            .caption("Incident wave height along the flume", (FONT_NAME, 24))
            .margin(12)
            .x_label_area_size(46)
            .y_label_area_size(80)
            .build_cartesian_2d(0.0..to_wall, 0.0..y1)
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .x_desc("distance from the paddle (m)")
            .y_desc("incident height Hi (m)")
            .label_style((FONT_NAME, 15))
            .axis_desc_style((FONT_NAME, 17))
            .draw()
            .map_err(draw_err)?;
        if let Some(h) = design {
            let dashes = (0..40).map(|i| {
                let a = to_wall * i as f64 / 40.0;
                PathElement::new(vec![(a, h), (a + 0.5 * to_wall / 40.0, h)], BLACK)
            });
            chart
                .draw_series(dashes)
                .map_err(draw_err)?
                .label(format!("designed H = {} m", h))
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
        }
        let c = Palette99::pick(0).to_rgba();
        chart
            .draw_series(LineSeries::new(points.iter().copied(), c.stroke_width(2)))
            .map_err(draw_err)?
            .label("Hi of each station (sphysics reflect)")
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        chart
            .draw_series(points.iter().map(|&p| Circle::new(p, 5, c.filled())))
            .map_err(draw_err)?;
        legend(&mut chart)
    })
}

/// A colour from blue (0) through cyan, green, yellow to red (1).
fn ramp(s: f64) -> RGBColor {
    let s = s.clamp(0.0, 1.0);
    let stops = [
        (0.0, (48, 18, 160)),
        (0.25, (30, 140, 230)),
        (0.5, (60, 200, 120)),
        (0.75, (240, 200, 40)),
        (1.0, (200, 30, 30)),
    ];
    for w in stops.windows(2) {
        let ((a, ca), (b, cb)) = (w[0], w[1]);
        if s <= b {
            let f = (s - a) / (b - a);
            let mix =
                |x: u8, y: u8| (f64::from(x) + f * (f64::from(y) - f64::from(x))).round() as u8;
            return RGBColor(mix(ca.0, cb.0), mix(ca.1, cb.1), mix(ca.2, cb.2));
        }
    }
    RGBColor(200, 30, 30)
}

/// The colour scale of a frame: the 1st to 99th percentile of the fluid's
/// values, so a few extreme particles at the walls do not wash out the rest.
fn colour_scale(fluid: &[usize], val: &[f64]) -> (f64, f64) {
    let mut v: Vec<f64> = fluid
        .iter()
        .map(|&i| val[i])
        .filter(|x| x.is_finite())
        .collect();
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        (0.0, 1.0)
    } else {
        let q = |f: f64| v[((v.len() - 1) as f64 * f).round() as usize];
        let (a, b) = (q(0.01), q(0.99));
        if b > a {
            (a, b)
        } else {
            (a - 0.5, a + 0.5)
        }
    }
}

/// A frame's caption: its name, time, what the colours show, the vertical
/// exaggeration, and how many particles left the tank.
fn frame_caption(stem: &str, time: f64, what: &str, exaggerate: f64, outside: usize) -> String {
    let stretched = if exaggerate == 1.0 {
        String::new()
    } else {
        format!(", z x{exaggerate}")
    };
    if outside > 0 {
        format!("{stem}  t = {time:.3} s  ({what}{stretched}; {outside} out of the tank)")
    } else {
        format!("{stem}  t = {time:.3} s  ({what}{stretched})")
    }
}

/// The colour bar beside a frame, from v0 to v1.
fn colour_bar(
    bar: &DrawingArea<BitMapBackend, plotters::coord::Shift>,
    (v0, v1): (f64, f64),
    what: &str,
    unit: &str,
) -> Result<(), String> {
    let bar = bar.margin(50, 40, 10, 30);
    let mut cb = ChartBuilder::on(&bar)
        .y_label_area_size(0)
        .right_y_label_area_size(70)
        .build_cartesian_2d(0.0..1.0, v0..v1)
        .map_err(draw_err)?;
    cb.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(format!("{what} ({unit})"))
        .label_style((FONT_NAME, 13))
        .axis_desc_style((FONT_NAME, 15))
        .draw()
        .map_err(draw_err)?;
    let n = 100;
    cb.draw_series((0..n).map(|k| {
        let a = v0 + (v1 - v0) * k as f64 / n as f64;
        let b = v0 + (v1 - v0) * (k + 1) as f64 / n as f64;
        Rectangle::new(
            [(0.0, a), (1.0, b)],
            ramp((k as f64 + 0.5) / n as f64).filled(),
        )
    }))
    .map_err(draw_err)?;
    Ok(())
}

/// particles_NNNN.png: the particles of one frame, the fluid coloured by
/// pressure or speed with a colour bar, the boundary in grey.
pub fn particles_png(
    ps: &Particles,
    indat: &Indat,
    stem: &str,
    time: f64,
    by: ColorBy,
    exaggerate: f64,
    out: &Path,
) -> Result<PathBuf, String> {
    // The axes span the walls (the boundary particles), or every particle
    // when there are none; particles the solver moved out of the domain are
    // left out of the picture (and counted in the caption).
    let nb = indat.nb.min(ps.len());
    let frame_of = if nb > 0 { 0..nb } else { 0..ps.len() };
    let (x0, x1) = range(ps.x[frame_of.clone()].iter().copied());
    let (z0, z1) = range(ps.z[frame_of].iter().copied());
    let inside = |i: usize| (x0..=x1).contains(&ps.x[i]) && (z0..=z1).contains(&ps.z[i]);
    let val: Vec<f64> = (0..ps.len())
        .map(|i| match by {
            ColorBy::Pressure => f64::from(ps.p[i]),
            ColorBy::Speed => f64::from(ps.u[i]).hypot(f64::from(ps.w[i])),
        })
        .collect();
    let fluid: Vec<usize> = (nb..ps.len()).filter(|&i| inside(i)).collect();
    let outside = ps.len() - nb - fluid.len();
    let (v0, v1) = colour_scale(&fluid, &val);
    // Equal scales in x and z (z stretched `exaggerate` times): the plot
    // area follows the domain's shape.
    let plot_w = 820.0;
    let plot_h = (plot_w * exaggerate * (z1 - z0) / (x1 - x0)).clamp(200.0, 900.0);
    let (w, h) = (plot_w as u32 + 200, plot_h as u32 + 110);
    let (what, unit) = match by {
        ColorBy::Pressure => ("pressure", "Pa"),
        ColorBy::Speed => ("speed", "m/s"),
    };
    let p = out.join(format!("particles_{stem}.png"));
    let dx = if indat.dx0 > 0.0 {
        f64::from(indat.dx0)
    } else {
        (x1 - x0) / 100.0
    };
    let dot = (plot_w * dx / (x1 - x0) * 0.4).clamp(1.0, 6.0).round() as i32;
    render(&p, (w, h), |root| {
        let (main, bar) = root.split_horizontally(w - 120);
        let mut chart = ChartBuilder::on(&main)
            .caption(
                frame_caption(stem, time, what, exaggerate, outside),
                (FONT_NAME, 22),
            )
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(56)
            .build_cartesian_2d(x0..x1, z0..z1)
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("x (m)")
            .y_desc("z (m)")
            .label_style((FONT_NAME, 14))
            .axis_desc_style((FONT_NAME, 16))
            .draw()
            .map_err(draw_err)?;
        chart
            .draw_series(
                (0..nb).filter(|&i| inside(i)).map(|i| {
                    Circle::new((ps.x[i], ps.z[i]), dot, RGBColor(110, 110, 110).filled())
                }),
            )
            .map_err(draw_err)?;
        chart
            .draw_series(fluid.iter().map(|&i| {
                let s = (val[i] - v0) / (v1 - v0);
                Circle::new((ps.x[i], ps.z[i]), dot, ramp(s).filled())
            }))
            .map_err(draw_err)?;
        colour_bar(&bar, (v0, v1), what, unit)
    })?;
    Ok(p)
}

/// The frame to draw: `--frame N` (0 = IPART), else the last one.
pub fn pick_frame(dir: &Path, indat: &Indat, n: Option<usize>) -> Result<frames::Frame, String> {
    let list = frames::list_frames(dir, indat)?;
    match n {
        Some(n) => list.into_iter().find(|f| f.index == n).ok_or_else(|| {
            format!(
                "{}: no frame {n} (PART_{n:04}{})",
                dir.display(),
                if n == 0 { " or IPART" } else { "" }
            )
        }),
        None => list.into_iter().last().ok_or_else(|| {
            format!(
                "{}: no frames (no IPART and no PART_nnnn files)",
                dir.display()
            )
        }),
    }
}
