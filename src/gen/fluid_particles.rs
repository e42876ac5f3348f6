//! FluidParticles: port of fluid_particles, set, fill_part, drop, wave.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::error::Result;

impl Gen {}
