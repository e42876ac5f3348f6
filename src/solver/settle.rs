//! A damped start (dynamic relaxation) for fast mode: NUMERICS'
//! `settle_time`. Water built on a lattice at the hydrostatic density is not
//! the discrete equilibrium of its kernel sums and its boundary: in its
//! first tenths of a second it settles onto the bed, and the column rings
//! in its vertical acoustic mode (about 4 depth / c0; 13-14 Hz in the
//! 0.40 m still flume), which the small artificial viscosity and the
//! density diffusion take seconds to damp. Until `settle_time` the fluid's
//! velocities decay at [`DAMPING`] per second (after each step, by
//! exp(-DAMPING dt)): the settling ends at rest and the ringing with it.
//! A flume's paddle holds still over that time (`sphysics flume build`
//! delays its series), so no wave is damped. The body force ramp of Adami,
//! Hu & Adams (2012, J. Comput. Phys. 231, 7057) serves the same end for
//! water started at uniform density; this water starts hydrostatic, so its
//! velocities are damped instead.
//!
//! Measured (docs/flume.md, "A damped start"): the short still flume's
//! wall transducers ring with a standard deviation of 3.5 % of the
//! hydrostatic pressure after 0.5 s without it, 1.8 % with 0.3 s at 50/s;
//! 0.2 s, or 20/s and 150/s, give the same within 0.3 %.

use super::common::Common;
use super::real::Real;

/// The decay rate of the fluid's velocities during the damped start, 1/s:
/// several times the acoustic mode's angular frequency over 2π, so the mode
/// dies within a few of its periods, and slow enough that the settling it
/// damps (about 0.02 s) ends well inside 0.3 s.
pub const DAMPING: f32 = 50.0;

/// The factor the velocities take after a step of `dt` that starts at
/// `time`: exp(-DAMPING dt) before `settle_time`, else 1.
pub fn factor(settle_time: f32, time: f32, dt: f32) -> f32 {
    if time < settle_time {
        (-DAMPING * dt).exp()
    } else {
        1.0
    }
}

/// The damped start after the step that began at `time`: the fluid
/// particles' velocities (not the boundary's, which the moving objects
/// drive) times [`factor`]. Element by element, so the same at any thread
/// count.
pub fn damp<X: Real>(c: &mut Common<X>, settle_time: f32, time: f32) {
    let f = factor(settle_time, time, c.clock.dt);
    if f == 1.0 {
        return;
    }
    for i in c.phys.nbp1 as usize..c.phys.np as usize + 1 {
        c.part.up[i] *= f;
        c.part.wp[i] *= f;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn damps_before_the_settle_time_only() {
        let dt = 1.0e-4;
        let f = factor(0.3, 0.0, dt);
        assert!((f - (-0.005f32).exp()).abs() < 1e-7, "{f}");
        assert_eq!(factor(0.3, 0.2999, dt), f);
        assert_eq!(factor(0.3, 0.3, dt), 1.0);
        assert_eq!(factor(0.0, 0.0, dt), 1.0);
        // over 0.3 s a velocity keeps exp(-15) of itself
        let left: f32 = (0..3000).map(|_| factor(0.3, 0.1, dt)).product();
        assert!((left / (-15.0f32).exp() - 1.0).abs() < 1e-2, "{left}");
    }
}
