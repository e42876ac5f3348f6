//! Geometry: port of box, beach and external_geometry.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::error::Result;

impl Gen {}
