//! The COMMON blocks of SPHYSICS_2D (`common.2D`) as the solver's state.
//!
//! [`Common`] holds them in twelve parts, each a struct of whole COMMON
//! blocks named in its doc (`/kern/`, `/val_kernel/` and `/KGC/` are
//! [`Kern`], `c.kern`; the particle arrays of `/ccloc/` to `/newac/` are
//! [`Particles`], `c.part`; ...), so a routine can be handed the parts it
//! reads and writes. Inside a part every variable keeps its Fortran name.
//!
//! Conventions:
//! * every variable keeps its Fortran name and type (implicit typing: i..n
//!   INTEGER(4), others REAL(4); positions REAL(kind_XZ) = `X`);
//! * particle arrays are 1-based: index 0 is an unused slot, so `xp[i]` is
//!   `xp(i)`; they are [`PArr`]s allocated to np+1 by [`Common::alloc`] (no
//!   npar or nb_max limit); the few arrays that grow with an input file
//!   (wavemaker frequencies, paddle and wedge records) and the per-body
//!   arrays (num_FB_max + 1 slots) are plain `Vec`s;
//! * the cell lists `nc`/`ibox` are one growable list per cell and kind
//!   (`ibox[kind-1][ii]`, cells 1-based), so there is no nct_max or
//!   nplink_max limit; `nc(ii,kind)` is the length of that list;
//! * everything starts at zero, as COMMON storage does (the original relies
//!   on it: `time` is never assigned in a new run).

use super::real::Real;

mod parr;

/// Zero the named per-body arrays of a part (`Vec`s of `n` values).
macro_rules! zeroed {
    ($self:ident, $n:expr, $($f:ident),* $(,)?) => {
        $( $self.$f = vec![Default::default(); $n]; )*
    };
}

/// Zero the named particle arrays of a part ([`PArr`]s of `n` slots).
macro_rules! zeroed_p {
    ($self:ident, $n:expr, $($f:ident),* $(,)?) => {
        $( $self.$f = PArr::zeroed($n); )*
    };
}

mod arrays;
mod setup;

pub use arrays::*;
pub use parr::PArr;
pub use setup::*;

/// All COMMON blocks of common.2D, in twelve parts (each part's doc names
/// its blocks; inside a part every variable keeps its Fortran name).
///
/// Serialisable as a whole for the exact checkpoints of
/// [`super::checkpoint`]: a field added to a part is saved with no further
/// work.
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
#[serde(bound = "")]
pub struct Common<X: Real> {
    pub part: Particles<X>,
    pub cons: Conservative,
    pub clock: Clock,
    pub cells: Cells,
    pub kern: Kern,
    pub phys: Physics,
    pub visc: Viscous,
    pub march: Marching,
    pub filter: Filters,
    pub bp: BoundaryNormals,
    pub moving: Moving,
    pub rigid: RigidBodies<X>,

    // Beyond the COMMON blocks: what a pair routine hands to the caller.
    /// Records the non-conservative Riemann self routine writes to unit 146
    /// (`fort.146`, a debugging write left in the original), appended to
    /// that file after the sweep.
    pub fort146: Vec<String>,
    /// The first pair (itime, i, j) for which the Riemann solver found no
    /// wave pattern (the original prints diagnostics and stops).
    pub riemann_problem: Option<(i32, usize, usize)>,
}

/// The original's fixed number of floating bodies (`num_FB_max`): the body
/// arrays are sized to it and getdata stops beyond it, as the original does.
pub const NUM_FB_MAX: i32 = 21;

impl<X: Real> Common<X> {
    /// Zero-initialised state (no particles yet).
    pub fn new() -> Self {
        Self::default()
    }

    /// Allocate the particle arrays for `np` particles (1-based: np + 1
    /// slots), all zero; the boundary-only arrays get the same size so any
    /// boundary index is valid.
    pub fn alloc(&mut self, np: usize) {
        crate::memory::untouched_zeros(|| self.alloc_all(np + 1));
    }

    fn alloc_all(&mut self, n: usize) {
        self.part.alloc(n);
        self.cons.alloc(n);
        self.cells.alloc(n);
        self.kern.alloc(n);
        self.phys.alloc(n);
        self.visc.alloc(n);
        self.march.alloc(n);
        self.filter.alloc(n);
        self.bp.alloc(n);
        self.moving.alloc(n);
        self.rigid.alloc(n);
    }

    /// Make the cell lists cover cells 1..=n (new cells empty):
    /// [`Cells::ensure_cells`].
    pub fn ensure_cells(&mut self, n: usize) {
        self.cells.ensure_cells(n);
    }

    /// `nc(ii,kind)`: [`Cells::nc`].
    #[inline(always)]
    pub fn nc(&self, ii: i32, kind: i32) -> i32 {
        self.cells.nc(ii, kind)
    }
}
