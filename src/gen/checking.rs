//! Checking: port of position_check, divide_dr_check, ac_dr_check, celij, self and periodicityCheck.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::error::Result;

impl Gen {
    /// Port of position_check.
    pub fn position_check(&mut self, dx: f64, dz: f64) -> Result<()> {
        let _ = (dx, dz);
        todo!("position_check")
    }
}
