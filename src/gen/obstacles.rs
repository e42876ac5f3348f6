//! Obstacles: port of wall, obstacle, trapezoid.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::error::Result;

impl Gen {
    /// Port of wall.
    pub fn wall(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
    ) -> Result<()> {
        let _ = (nn, dx, dy, dz, beta, theta);
        todo!("wall")
    }

    /// Port of obstacle (rectangular obstacle; unit 55 'obstacle' is open).
    pub fn obstacle(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
        iopt_obst: i32,
    ) -> Result<()> {
        let _ = (nn, dx, dy, dz, beta, theta, iopt_obst);
        todo!("obstacle")
    }

    /// Port of trapezoid (unit 55 'obstacle' is open).
    pub fn trapezoid(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
        iopt_obst: i32,
    ) -> Result<()> {
        let _ = (nn, dx, dy, dz, beta, theta, iopt_obst);
        todo!("trapezoid")
    }
}
