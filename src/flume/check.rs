//! The flume description's checks (`Flume::check`, `Flume::check_text`): each value in its range,
//! named with its table, key and line of the description.

use super::*;

/// Where a bad value of a flume description is: the file's name and, when
/// there is one, its text (for the line of the key).
pub(super) struct Place<'a> {
    name: &'a str,
    text: Option<&'a str>,
}

impl Place<'_> {
    /// The error for the key `key` of table `table` (entry `index` of a
    /// list of tables): at its line where the text has it.
    fn at(&self, table: &str, index: Option<usize>, key: &str, msg: String) -> Error {
        match self.text.and_then(|t| key_line(t, table, index, key)) {
            Some(l) => Error::at(self.name, l, msg),
            None => Error::file(self.name, msg),
        }
    }

    /// [`Place::at`] for `what` written "key", "table.key" or
    /// "table.sub.key".
    fn locate(&self, what: &str, msg: String) -> Error {
        let (table, key) = match what.split_once('.') {
            Some((t, k)) => (t, k.rsplit('.').next().unwrap_or(k)),
            None => ("", what),
        };
        self.at(table, None, key, msg)
    }

    /// `what = v` is not valid, because `need`.
    fn bad(&self, what: &str, v: f64, need: &str) -> Result<()> {
        Err(self.locate(what, format!("{} = {} is not valid: {}", what, v, need)))
    }
}

/// The 1-based line where `key` is written in a TOML text: in the top level
/// (`table` ""), in `[table]`, or in the `index`-th (0-based) `[[table]]`;
/// that table's header line when the key is not written there (a default, or
/// an inline table); None when neither is found. Only for messages: the
/// values come from the parsed description.
pub(super) fn key_line(text: &str, table: &str, index: Option<usize>, key: &str) -> Option<usize> {
    let mut count: std::collections::HashMap<String, usize> = Default::default();
    let mut here = table.is_empty() && index.is_none();
    let mut header = None;
    for (i, l) in text.lines().enumerate() {
        let t = l.trim();
        if let Some(h) = t.strip_prefix("[[").and_then(|r| r.split("]]").next()) {
            let h = h.trim();
            let n = count.entry(h.to_string()).or_insert(0);
            *n += 1;
            here = h == table && index == Some(*n - 1);
        } else if let Some(h) = t.strip_prefix('[').and_then(|r| r.split(']').next()) {
            here = h.trim() == table && index.is_none();
        } else if here {
            if let Some(rest) = t.strip_prefix(key) {
                if rest.trim_start().starts_with('=') {
                    return Some(i + 1);
                }
            }
            continue;
        } else {
            continue;
        }
        if here && header.is_none() {
            header = Some(i + 1);
        }
    }
    header
}

impl Flume {
    /// Values the builder cannot work with.
    pub fn check(&self, name: &str) -> Result<()> {
        self.check_text(name, None)
    }

    /// [`Flume::check`], with the description's text (when there is one)
    /// to name the line of a bad value. Everything the builder writes that
    /// the generator or the solver would refuse (or run on wrongly) is
    /// refused here, in one place, before anything is written.
    pub fn check_text(&self, name: &str, text: Option<&str>) -> Result<()> {
        let p = Place { name, text };
        self.check_numerics(&p)?;
        self.check_structure(&p)?;
        self.check_paddle(&p)?;
        self.check_probe_names(&p)?;
        self.check_probes(&p)
    }

    /// check_text: the numerical options: the solver's, alpha, the wall viscosity and nu.
    pub(super) fn check_numerics(&self, p: &Place) -> Result<()> {
        self.numerics.solver().check(p.name, p.text, "numerics.")?;
        let n = &self.numerics;
        if n.wall_pressure != crate::solver::numerics::WallPressure::Continuity
            && n.boundary != super::Boundary::Dynamic
        {
            return Err(p.locate(
                "numerics.wall_pressure",
                format!(
                    "numerics.wall_pressure = \"{}\" needs numerics.boundary = \"dynamic\" (it sets the \
                     dynamic boundary's particles' pressure; the repulsive-force walls have none)",
                    n.wall_pressure.name()
                ),
            ));
        }
        if n.boundary_viscosity_factor != 1.0 && n.boundary != super::Boundary::Dynamic {
            return Err(p.locate(
                "numerics.boundary_viscosity_factor",
                format!(
                    "numerics.boundary_viscosity_factor = {} needs numerics.boundary = \"dynamic\" \
                     (it scales the viscosity between the water and the dynamic boundary's \
                     particles; the repulsive-force walls' friction is numerics.wall_viscosity)",
                    n.boundary_viscosity_factor
                ),
            ));
        }
        if !(n.alpha.is_finite() && n.alpha > 0.0 && n.alpha <= 1.0) {
            return p.bad("numerics.alpha", n.alpha, "the artificial viscosity's alpha must be above 0 and at most 1 (0.01 to 0.1 are usual)");
        }
        if !(n.wall_viscosity.is_finite() && (0.0..=1.0).contains(&n.wall_viscosity)) {
            return p.bad(
                "numerics.wall_viscosity",
                n.wall_viscosity,
                "the wall viscosity must be from 0 to 1",
            );
        }
        if !(n.nu.is_finite() && n.nu > 0.0 && n.nu <= 1.0) {
            return p.bad(
                "numerics.nu",
                n.nu,
                "the laminar viscosity nu must be above 0 and at most 1 m^2/s (water: 1e-6)",
            );
        }
        Ok(())
    }

    /// check_text: the structure's kind, and for a plain wall no toe or
    /// platform written beside it.
    fn check_structure_kind(&self, p: &Place) -> Result<()> {
        let s = &self.structure;
        if s.kind != STRUCTURE_AAU && s.kind != STRUCTURE_WALL {
            return Err(p.locate(
                "structure.kind",
                format!(
                    "structure.kind = {:?} is not valid: it must be \"{}\" (the thesis's toe, \
                     wall and platform) or \"{}\" (a plain vertical wall up to \
                     structure.platform_level, no toe, no platform)",
                    s.kind, STRUCTURE_AAU, STRUCTURE_WALL
                ),
            ));
        }
        if s.kind == STRUCTURE_WALL {
            for (key, v) in s.wall_zero_values() {
                if v != 0.0 {
                    let what = format!("structure.{}", key);
                    return p.bad(
                        &what,
                        v,
                        &format!(
                            "structure.kind = \"{}\" is a plain wall (no toe, no \
                             platform): leave {} out (or write 0)",
                            STRUCTURE_WALL, key
                        ),
                    );
                }
            }
        }
        Ok(())
    }

    /// check_text: the structure's dimensions against each other, the paddle's distance and the depth.
    pub(super) fn check_structure(&self, p: &Place) -> Result<()> {
        let s = &self.structure;
        self.check_structure_kind(p)?;
        for (what, v) in [
            ("dx", self.dx),
            ("depth", self.depth),
            ("tmax", self.tmax),
            ("out", self.out),
            ("dt", self.dt),
            ("cfl", self.cfl),
            ("h_coefficient", self.h_coefficient),
            ("sound_coefficient", self.sound_coefficient),
            ("probe_rate", self.probe_rate),
            ("paddle.rate", self.paddle.rate),
            ("paddle.distance", self.paddle.distance),
            ("paddle.top", self.paddle.top),
            ("structure.platform_level", s.platform_level),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return p.bad(what, v, "it must be a positive number");
            }
        }
        for (what, v) in [
            ("paddle.x", self.paddle.x),
            ("structure.toe_length", s.toe_length),
            ("structure.toe_height", s.toe_height),
            ("structure.toe_crest", s.toe_crest),
            ("structure.platform_length", s.platform_length),
            ("structure.thickness", s.thickness),
        ] {
            if !(v >= 0.0 && v.is_finite()) {
                return p.bad(what, v, "it must be zero or positive");
            }
        }
        if s.toe_length >= self.paddle.distance {
            return p.bad(
                "structure.toe_length",
                s.toe_length,
                "the toe must be shorter than the paddle's distance to the wall",
            );
        }
        if s.toe_height >= self.depth {
            return p.bad(
                "structure.toe_height",
                s.toe_height,
                "the toe must stay under the still-water level",
            );
        }
        if s.platform_level <= s.toe_height {
            return p.bad(
                "structure.platform_level",
                s.platform_level,
                "the platform must be above the toe",
            );
        }
        if self.depth >= s.platform_level {
            return p.bad(
                "depth",
                self.depth,
                &format!(
                    "the still-water level must be under the platform \
                     (structure.platform_level = {})",
                    s.platform_level
                ),
            );
        }
        Ok(())
    }

    /// check_text: the CFL number and the paddle: its height, and one motion (a series or a regular wave) with sensible values.
    pub(super) fn check_paddle(&self, p: &Place) -> Result<()> {
        // Above 1 the variable step outruns the CFL condition it is named
        // after; the solver would still run, on a step the physics cannot
        // follow.
        if self.cfl > 1.0 {
            return p.bad("cfl", self.cfl, "the CFL number must be at most 1");
        }
        if self.paddle.top <= self.depth {
            return p.bad(
                "paddle.top",
                self.paddle.top,
                "the paddle must reach above the still-water level",
            );
        }
        if self.paddle.series.is_some() && self.paddle.regular.is_some() {
            return Err(Error::file(
                p.name,
                "[paddle] has both series and regular: give one of them",
            ));
        }
        if let Some(r) = self.paddle.regular {
            for (what, v) in [
                ("paddle.regular.height", r.height),
                ("paddle.regular.period", r.period),
            ] {
                if !(v > 0.0 && v.is_finite()) {
                    return p.bad(what, v, "it must be a positive number");
                }
            }
            if !(r.ramp >= 0.0 && r.ramp.is_finite()) {
                return p.bad("paddle.regular.ramp", r.ramp, "it must be zero or positive");
            }
        }
        Ok(())
    }

    /// check_text: the gauges' and transducers' names: the solver's rules for PROBES' names, over both lists together.
    pub(super) fn check_probe_names(&self, p: &Place) -> Result<()> {
        // Gauges and transducers share one list of names in PROBES and in
        // the probe CSV's header, so the solver's rules for names apply
        // to both together.
        let mut names: Vec<(&str, &str, usize)> = Vec::new();
        let entries = self
            .gauge
            .iter()
            .enumerate()
            .map(|(k, g)| ("gauge", k, g.name.as_str()))
            .chain(
                self.transducer
                    .iter()
                    .enumerate()
                    .map(|(k, t)| ("transducer", k, t.name.as_str())),
            );
        for (table, k, n) in entries {
            let err = |msg: String| Err(p.at(table, Some(k), "name", msg));
            if n.is_empty() || n.contains([',', '"', '\n', '\r']) || n != n.trim() {
                return err(format!(
                    "{} name {:?} must be non-empty, without commas, quotes or surrounding blanks",
                    table, n
                ));
            }
            if n == "time" {
                return err(format!(
                    "{} name \"time\" is taken by the time column of the probe records",
                    table
                ));
            }
            if let Some((_, t2, k2)) = names.iter().find(|(m, _, _)| *m == n) {
                return err(format!(
                    "{} name {:?} is already used by {} number {}",
                    table,
                    n,
                    t2,
                    k2 + 1
                ));
            }
            names.push((n, table, k));
        }
        Ok(())
    }

    /// check_text: the gauges inside the flume, the transducers on the wall's face or under the platform.
    pub(super) fn check_probes(&self, p: &Place) -> Result<()> {
        let s = &self.structure;
        let d = self.paddle.distance;
        for (k, g) in self.gauge.iter().enumerate() {
            if !(g.position.is_finite() && g.position > 0.0 && g.position < d) {
                return Err(p.at(
                    "gauge",
                    Some(k),
                    "position",
                    format!(
                        "gauge {}: position = {} is outside the flume: it must be between \
                         the wall (0) and the paddle (paddle.distance = {})",
                        g.name, g.position, d
                    ),
                ));
            }
        }
        for (k, t) in self.transducer.iter().enumerate() {
            let bad_t = |key: &str, msg: String| {
                Err(p.at(
                    "transducer",
                    Some(k),
                    key,
                    format!("transducer {}: {}", t.name, msg),
                ))
            };
            if t.on != "wall" && t.on != "platform" {
                return bad_t(
                    "on",
                    format!("on = \"{}\" must be \"wall\" or \"platform\"", t.on),
                );
            }
            if !(t.diameter.is_finite() && t.diameter >= 0.0) {
                return bad_t(
                    "diameter",
                    format!("diameter = {} must be zero or positive", t.diameter),
                );
            }
            // The wall's face runs from the toe's top to the platform's
            // underside; the platform's underside from the wall to its edge.
            if t.on == "wall"
                && !(t.level.is_finite() && t.level >= s.toe_height && t.level <= s.platform_level)
            {
                return bad_t(
                    "level",
                    format!(
                        "level = {} is off the wall's face, which runs from the toe \
                         (structure.toe_height = {}) up to the platform \
                         (structure.platform_level = {})",
                        t.level, s.toe_height, s.platform_level
                    ),
                );
            }
            if t.on == "platform" && s.kind == STRUCTURE_WALL {
                return bad_t(
                    "on",
                    format!(
                        "on = \"platform\" needs a platform, and structure.kind = \"{}\" \
                         has none: put it on the wall",
                        STRUCTURE_WALL
                    ),
                );
            }
            if t.on == "platform"
                && !(t.distance.is_finite() && t.distance >= 0.0 && t.distance <= s.platform_length)
            {
                return bad_t(
                    "distance",
                    format!(
                        "distance = {} is off the platform, which reaches \
                         structure.platform_length = {} from the wall",
                        t.distance, s.platform_length
                    ),
                );
            }
        }
        Ok(())
    }
}
