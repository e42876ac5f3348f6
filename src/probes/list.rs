//! The PROBES file read and checked: gauges and transducers with their places, each line's
//! mistakes named, and every probe inside the domain and on a wall.

use super::*;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Spec {
    rate: Option<Spanned<f64>>,
    still_water: Option<Spanned<f64>>,
    #[serde(default)]
    gauge: Vec<GaugeSpec>,
    #[serde(default)]
    transducer: Vec<TransducerSpec>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct GaugeSpec {
    name: Spanned<String>,
    x: Spanned<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct TransducerSpec {
    name: Spanned<String>,
    x: Spanned<f64>,
    z: Spanned<f64>,
    diameter: Spanned<f64>,
    normal: Spanned<[f64; 2]>,
}

pub(super) fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// A probe's name is usable: not empty, no commas, quotes or surrounding
/// blanks, not `time`, and not one an earlier probe has (`names`, with
/// their lines).
fn probe_name_free(s: &str, names: &[(String, usize)], file: &str, line: usize) -> Result<()> {
    if s.is_empty() || s.contains([',', '"', '\n', '\r']) || s != s.trim() {
        return Err(Error::at(
            file,
            line,
            format!(
                "probe name {:?} must be non-empty, without commas, quotes or surrounding blanks",
                s
            ),
        ));
    }
    if s == "time" {
        return Err(Error::at(
            file,
            line,
            "probe name \"time\" is taken by the time column",
        ));
    }
    if let Some((_, l)) = names.iter().find(|(m, _)| *m == s) {
        return Err(Error::at(
            file,
            line,
            format!("probe name {:?} is already used on line {}", s, l),
        ));
    }
    Ok(())
}

/// A transducer's normal, which must be a unit vector (to 1e-3), made
/// exactly one.
fn unit_normal(n: [f64; 2], file: &str, line: usize) -> Result<[f64; 2]> {
    let len = n[0].hypot(n[1]);
    if !(len.is_finite() && (len - 1.0).abs() <= 1e-3) {
        return Err(Error::at(
            file,
            line,
            format!(
                "normal = [{}, {}] is not a unit vector (length {})",
                n[0], n[1], len
            ),
        ));
    }
    Ok([n[0] / len, n[1] / len])
}

impl ProbeList {
    /// The `PROBES` file of the case in `dir`, checked against the state
    /// `c`; None when the case has none.
    pub fn read<X: Real>(dir: &Path, c: &Common<X>) -> Result<Option<ProbeList>> {
        let p = dir.join(FILE);
        if !p.exists() {
            return Ok(None);
        }
        let text = std::fs::read_to_string(&p).map_err(|e| Error::io(&p, e))?;
        let list = ProbeList::parse(&text, FILE)?;
        list.check(c, FILE)?;
        Ok(Some(list))
    }

    /// Parses the text of a `PROBES` file (`file` names it in errors).
    pub fn parse(text: &str, file: &str) -> Result<ProbeList> {
        let spec: Spec = toml::from_str(text).map_err(|e| {
            let line = e.span().map(|s| line_of(text, s.start)).unwrap_or(1);
            let snippet = e
                .span()
                .map(|s| text[s.start..s.end.min(text.len())].to_string())
                .unwrap_or_default();
            Error::at(
                file,
                line,
                format!("{} (at {:?})", e.message().trim_end(), snippet),
            )
        })?;
        let at = |sp: std::ops::Range<usize>| line_of(text, sp.start);
        // Each value against the table of input values (crate::inputs).
        let value = |v: &Spanned<f64>, key: &str| -> Result<f64> {
            let x = *v.get_ref();
            crate::inputs::check_one(crate::inputs::File::Probes, key, x)
                .map_err(|m| Error::at(file, at(v.span()), m))?;
            Ok(x)
        };
        let rate = match &spec.rate {
            Some(r) => value(r, "rate")?,
            None => 1000.0,
        };
        let still_water = match &spec.still_water {
            Some(s) => Some(value(s, "still_water")?),
            None => None,
        };
        let mut names: Vec<(String, usize)> = Vec::new();
        let mut check_name = |n: &Spanned<String>| -> Result<String> {
            let s = n.get_ref().clone();
            let line = at(n.span());
            probe_name_free(&s, &names, file, line)?;
            names.push((s.clone(), line));
            Ok(s)
        };
        let mut gauges = Vec::new();
        let mut gauge_lines = Vec::new();
        for g in &spec.gauge {
            let name = check_name(&g.name)?;
            let x = value(&g.x, "x")?;
            gauge_lines.push(at(g.x.span()));
            gauges.push(Gauge { name, x });
        }
        let mut transducers = Vec::new();
        let mut transducer_lines = Vec::new();
        for t in &spec.transducer {
            let name = check_name(&t.name)?;
            let x = value(&t.x, "x")?;
            let z = value(&t.z, "z")?;
            let diameter = value(&t.diameter, "diameter")?;
            let normal = unit_normal(*t.normal.get_ref(), file, at(t.normal.span()))?;
            transducer_lines.push(at(t.x.span()));
            transducers.push(Transducer {
                name,
                x,
                z,
                diameter,
                normal,
            });
        }
        Ok(ProbeList {
            rate,
            still_water,
            gauges,
            transducers,
            gauge_lines,
            transducer_lines,
        })
    }

    /// Checks the probes against the particles of `c` (at the start of the
    /// run): inside the boundary particles' box, transducers near a
    /// boundary particle.
    pub fn check<X: Real>(&self, c: &Common<X>, file: &str) -> Result<()> {
        let nb = c.phys.nb.max(0) as usize;
        if nb == 0 {
            return Err(Error::file(
                file,
                "the case has no boundary particles to place probes against",
            ));
        }
        let (mut x0, mut x1, mut z0, mut z1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for i in 1..=nb {
            let (x, z) = (c.part.xp[i].dble(), c.part.zp[i].dble());
            x0 = x0.min(x);
            x1 = x1.max(x);
            z0 = z0.min(z);
            z1 = z1.max(z);
        }
        for (g, &line) in self.gauges.iter().zip(&self.gauge_lines) {
            if g.x < x0 || g.x > x1 {
                return Err(Error::at(
                    file,
                    line,
                    format!(
                        "gauge {} at x = {} is outside the domain (boundary particles span x = {:.4} to {:.4})",
                        g.name, g.x, x0, x1
                    ),
                ));
            }
        }
        let reach = 2.0 * c.kern.h as f64;
        for (t, &line) in self.transducers.iter().zip(&self.transducer_lines) {
            if t.x < x0 || t.x > x1 || t.z < z0 || t.z > z1 {
                return Err(Error::at(
                    file,
                    line,
                    format!(
                        "transducer {} at (x, z) = ({}, {}) is outside the domain (boundary particles span x = {:.4} to {:.4}, z = {:.4} to {:.4})",
                        t.name, t.x, t.z, x0, x1, z0, z1
                    ),
                ));
            }
            let d = (1..=nb)
                .map(|i| (c.part.xp[i].dble() - t.x).hypot(c.part.zp[i].dble() - t.z))
                .fold(f64::MAX, f64::min);
            if d > reach {
                return Err(Error::at(
                    file,
                    line,
                    format!(
                        "transducer {} at (x, z) = ({}, {}) is not on a wall: the nearest boundary particle is {:.4} m away (more than 2h = {:.4} m)",
                        t.name, t.x, t.z, d, reach
                    ),
                ));
            }
        }
        Ok(())
    }
}
