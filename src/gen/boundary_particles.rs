//! BoundaryParticles: port of boundaries_left, boundaries_right, boundaries_bottom.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::error::Result;

impl Gen {}
