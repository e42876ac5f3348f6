//! Normals: port of normals_Calc_2D and normals_FileWrite_2D (repulsive-force boundaries).
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::error::Result;

impl Gen {
    /// Port of normals_Calc_2D.
    pub fn normals_Calc_2D(&mut self) {
        todo!("normals_Calc_2D")
    }

    /// Port of normals_FileWrite_2D (writes NORMALS.init).
    pub fn normals_FileWrite_2D(&mut self) {
        todo!("normals_FileWrite_2D")
    }
}
