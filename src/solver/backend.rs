//! The one seam between the faithful routines and fast mode.
//!
//! The step routines (`marching*`) ask this module for the three things
//! fast mode does its own way: the neighbour lists ([`Sph::lists`]), the
//! particle interaction ([`Sph::interact`]) and the density filter's pair
//! walk ([`Sph::filter_pairs`]); the checkpoint asks it what fast mode must
//! keep across an interrupt ([`Saved`]). Here the run kind (the faithful
//! mode, or `--fast` and a case its walks support) picks the faithful
//! routine of `linklist`, `particle_interaction` and `density_filter` or the
//! walk of [`super::fast`]; no faithful module names fast mode.

use super::calculations;
use super::density_filter::FilterPair;
use super::fast;
use super::numerics::WallPressure;
use super::parameters::DensityFilter;
use super::real::Real;
use super::Sph;
use crate::error::{Error, Result};

/// What fast mode keeps across an interrupt: its neighbour list, whose order
/// every particle's sums follow (None in the faithful mode). The checkpoint
/// stores it as it is (serde, transparent).
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(bound = "", transparent)]
pub struct Saved<X: Real>(Option<fast::verlet::Verlet<X>>);

impl<X: Real> Sph<X> {
    /// Whether the particle interaction and the density filter walk fast
    /// mode's Verlet list (which reads only the particles' kinds, not the
    /// cell lists): fast mode, and not a faithful pair sweep (the periodic
    /// gather, kernel correction, the floating bodies).
    pub(crate) fn fast_walks(&self) -> bool {
        use fast::{dalrymple::supports, repulsive::supports_repulsive};
        let c = &self.c;
        self.par.fast
            && c.cells.i_periodicOBs[0] != 1
            && (supports(&self.opt) || supports_repulsive(&self.opt, c))
    }

    /// The neighbour lists for the current positions (the block every step
    /// routine starts its half steps with): `rebuild_lists` (the
    /// original's). When fast mode's walks read no cell list, only the kinds
    /// they would give the particles are found (what the Verlet list needs),
    /// without filing them: the same particles, the same checks.
    pub fn lists(&mut self) -> Result<()> {
        if !self.fast_walks() {
            return self.rebuild_lists();
        }
        calculations::check_limits_2D(&mut self.c, &mut self.io)?;
        if let Some(kind) = fast::verlet::unfiled_kinds(&self.c, &self.par) {
            self.fast.kind = Some(kind);
            // Nothing reads the fluid's cell lists unless they are filed
            // again (below, or by a later filing, whose ini_divide makes
            // them anew): the lists of the first filing are freed, some
            // 20-30 bytes a particle (a list per cell).
            if !self.c.cells.ibox[1].is_empty() {
                self.c.cells.ibox[1] = Vec::new();
            }
            return Ok(());
        }
        self.file_lists()?;
        self.fast.kind = Some(fast::verlet::filed_kinds(&self.c));
        Ok(())
    }

    /// The particle interaction: fast mode's walk where it applies (the
    /// dynamic boundary's or the repulsive-force walls'), else `ac` (the
    /// original's, on the faithful sweep, in fast mode too).
    pub fn interact(&mut self) -> Result<()> {
        let repulsive = self.par.fast && fast::repulsive::supports_repulsive(&self.opt, &self.c);
        let dynamic = self.par.fast && fast::dalrymple::supports(&self.opt);
        // The dynamic boundary's Verlet-list walk (periodicity takes the
        // faithful sweep): the one path with the options below.
        let dynamic_walk = dynamic && self.c.cells.i_periodicOBs[0] != 1;
        const DYNAMIC_WALK: &str = "fast mode's dynamic-boundary walk (--fast, iBC = 2, without \
             floating bodies, kernel correction, Riemann solver or periodicity); this case takes \
             another path";
        // Density diffusion lives in fast mode's two Verlet-list walks
        // only: any other path would run without it and say nothing.
        if self.par.delta.delta > 0.0 && !repulsive && !dynamic_walk {
            return Err(Error::file(
                "sphysics2d",
                "density diffusion runs only in fast mode's Verlet-list walks (--fast, iBC = 1 \
                 or 2, without floating bodies, kernel correction, Riemann solver or \
                 periodicity); this case takes another path",
            ));
        }
        if self.par.wall_pressure != WallPressure::Continuity && !dynamic_walk {
            return Err(Error::file(
                "NUMERICS",
                format!("wall_pressure = \"extrapolated\" runs only in {DYNAMIC_WALK}"),
            ));
        }
        if self.par.visc_bound != 1.0 && !dynamic_walk {
            return Err(Error::file(
                "NUMERICS",
                format!(
                    "boundary_viscosity_factor = {} runs only in {DYNAMIC_WALK}",
                    self.par.visc_bound
                ),
            ));
        }
        // The hydrostatic-corrected Shepard filter lives in fast mode's
        // filter walk only (the same walks as the interaction's).
        if self.par.filter_hydrostatic
            && !(self.fast_walks() && self.opt.filter == DensityFilter::Shepard)
        {
            return Err(Error::file(
                "NUMERICS",
                "density_filter_hydrostatic = true runs only with the Shepard filter \
                 (i_densityFilter = 1) in fast mode's Verlet-list walks (--fast, iBC = 1 or 2, \
                 without floating bodies, kernel correction, Riemann solver or periodicity); \
                 this case takes another path",
            ));
        }
        if dynamic {
            return self.ac_fast_dalrymple();
        }
        if repulsive {
            return self.ac_fast_repulsive();
        }
        self.ac()
    }

    /// The density filter's pairs from its first particle `ns` on, over fast
    /// mode's Verlet list: true when done here, false when the filter walks
    /// the cell lists itself (the faithful sweep).
    pub(crate) fn filter_pairs<F: FilterPair>(&mut self, ns: usize) -> bool {
        if !self.fast_walks() {
            return false;
        }
        crate::with_kernel!(self.opt.kernel, K => {
            if F::SHEPARD && self.par.filter_hydrostatic {
                fast::filter::sweep::<X, K, fast::filter::ShepardHydrostatic>(self, ns)
            } else {
                fast::filter::sweep::<X, K, F>(self, ns)
            }
        });
        true
    }

    /// Before a density filter, which allocates arrays of its own (the
    /// MLS moments): fast mode frees the interaction's place-ordered
    /// values first (a cache the next interaction fills again), so the
    /// two never add up at the run's peak memory. Nothing in the faithful
    /// mode.
    pub(crate) fn make_room_for_filter(&mut self) {
        self.fast.release_places();
    }

    /// Take what fast mode keeps across an interrupt (for the checkpoint;
    /// give it back with [`Sph::restore_saved`]).
    pub(crate) fn take_saved(&mut self) -> Saved<X> {
        Saved(self.fast.list.take())
    }

    /// Put back what [`Sph::take_saved`] took, or a checkpoint held.
    pub(crate) fn restore_saved(&mut self, s: Saved<X>) {
        self.fast.list = s.0;
    }
}
