//! Waveflume_AAU: reading the paddle motion series that a wavemaker with prescribed motion uses.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::error::Result;

impl Gen {}
