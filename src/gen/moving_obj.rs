//! MovingObj: port of gate, wavemaker, RaichlenWedge_Particles, FloatingBodies_Particles, FloatingSquare_Particles, Antifer_Particles, Tetrapod_Particles.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::error::Result;

impl Gen {
    /// Port of gate (unit 77 'gate' is open).
    pub fn gate(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
    ) -> Result<()> {
        let _ = (nn, dx, dy, dz, beta, theta);
        todo!("gate")
    }

    /// Port of wavemaker (unit 66 'wavemaker' is open).
    pub fn wavemaker(
        &mut self,
        nn: &mut i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
        theta: f32,
    ) -> Result<()> {
        let _ = (nn, dx, dy, dz, beta, theta);
        todo!("wavemaker")
    }

    /// Port of RaichlenWedge_Particles (unit 88 'Tsunami_Landslide.txt' is open).
    pub fn RaichlenWedge_Particles(
        &mut self,
        nn: &mut i32,
        N1: i32,
        N: i32,
        M: i32,
        dx: f64,
        dy: f32,
        dz: f64,
        beta: f32,
    ) -> Result<()> {
        let _ = (nn, N1, N, M, dx, dy, dz, beta);
        todo!("RaichlenWedge_Particles")
    }

    /// Port of FloatingBodies_Particles (unit 88 'Floating_Bodies.txt' is open).
    /// `dz` is passed by reference in the original and some body types change it.
    pub fn FloatingBodies_Particles(
        &mut self,
        nn: &mut i32,
        N1: i32,
        N: i32,
        M: i32,
        dx: f64,
        dy: f32,
        dz: &mut f64,
        beta: f32,
    ) -> Result<()> {
        let _ = (nn, N1, N, M, dx, dy, dz, beta);
        todo!("FloatingBodies_Particles")
    }
}
