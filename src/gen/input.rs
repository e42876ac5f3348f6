//! Port of the main program SPHYSICSgen_2D (Input): the option prompts, INDAT, IPART, matlabin, RESTART and the precision record, and precisionWrite.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::error::Result;

impl Gen {
    /// Port of the main program SPHYSICSgen_2D.
    pub fn main_program(&mut self) -> Result<()> {
        todo!("main program")
    }
}
