//! Random valid case files over the original's option space (filled in below).

use super::Config;
use crate::Result;
use std::io::Write;
use std::path::Path;

/// Counts of a random campaign.
#[derive(Default, Debug, Clone)]
pub struct Tally {
    pub identical: usize,
    pub different: usize,
    pub original_failed: usize,
}

impl Tally {
    pub fn all_identical(&self) -> bool {
        self.different == 0
    }
}

pub fn campaign(
    _cfg: &Config,
    _n: usize,
    _seed: u64,
    _fails: &Path,
    _out: &mut dyn Write,
) -> Result<Tally> {
    Ok(Tally::default())
}
