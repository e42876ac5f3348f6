//! The worker threads of a sweep ([`Par`]): a pool of a given size, or the calling thread alone,
//! and the even cuts of a range into one piece per worker.

use super::*;

/// The thread setting of a run: how many workers, and their pool.
#[derive(Clone, Default)]
pub struct Par {
    /// 1: everything on the calling thread.
    pub threads: usize,
    /// Fast mode (`--fast`): the dynamic-boundary ac sweep takes
    /// [`crate::solver::fast::dalrymple`] (same physics, the same bits at any
    /// thread count, not the faithful term order).
    pub fast: bool,
    /// Fast mode's dynamic-boundary kernel on its scalar pair loop instead
    /// of the batched, vectorised one (environment `SPHYSICS_FAST_SCALAR=1`):
    /// the same bits, slower; there so the tests can show the two agree.
    pub fast_scalar: bool,
    /// Fast mode's neighbour list with four-byte offsets even where two
    /// would do (environment `SPHYSICS_FAST_WIDE=1`): the same bits; there
    /// so the tests can show the two kinds agree.
    pub fast_wide: bool,
    /// Fast mode's batched walk without its AVX2 steps, as on a processor
    /// without AVX2 (environment `SPHYSICS_FAST_PORTABLE=1`): the same
    /// bits; there so the tests can show the two agree.
    pub fast_portable: bool,
    /// Fast mode's density diffusion (see
    /// [`crate::solver::numerics::DensityDiffusion`]); off by default.
    pub delta: crate::solver::numerics::DensityDiffusion,
    /// Fast mode's dynamic-boundary pressure (see
    /// [`crate::solver::numerics::WallPressure`]); the continuity equation
    /// by default.
    pub wall_pressure: crate::solver::numerics::WallPressure,
    /// Fast mode's Shepard filter with the hydrostatic profile taken out of
    /// its sums (NUMERICS' `density_filter_hydrostatic`); off by default.
    pub filter_hydrostatic: bool,
    /// Fast mode's factor of the viscosity between the water and the
    /// dynamic boundary (NUMERICS' `boundary_viscosity_factor`); 1, the
    /// original's, by default.
    pub visc_bound: f32,
    /// Fast mode's damped start, s (NUMERICS' `settle_time`,
    /// [`crate::solver::settle`]); 0, none, by default.
    pub settle_time: f32,
    pool: Option<Arc<rayon::ThreadPool>>,
    /// Pair-list buffers of finished sweeps, kept for the next ones: a
    /// fresh list of that size costs page faults and regrowth copies on
    /// every sweep.
    pub(super) spare: Spare,
}

impl std::fmt::Debug for Par {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "Par {{ threads: {}, fast: {} }}",
            self.threads, self.fast
        )
    }
}

impl Par {
    /// `threads` workers; 0: the `SPHYSICS_THREADS` environment variable
    /// if set, else one per core.
    pub fn new(threads: usize) -> std::result::Result<Par, String> {
        let n = if threads == 0 {
            match std::env::var("SPHYSICS_THREADS") {
                Ok(v) if !v.trim().is_empty() => v.trim().parse::<usize>().map_err(|_| {
                    format!("SPHYSICS_THREADS = {:?} is not a number of threads", v)
                })?,
                _ => 0,
            }
        } else {
            threads
        };
        let n = if n == 0 {
            std::thread::available_parallelism()
                .map(|n| n.get())
                .unwrap_or(1)
        } else {
            n
        };
        if n <= 1 {
            return Ok(Par::serial());
        }
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .thread_name(|k| format!("sphysics-{}", k))
            // The main program runs on a worker (see `install`): the main
            // thread's stack size, not a spawned thread's default.
            .stack_size(8 << 20)
            .build()
            .map_err(|e| format!("cannot start {} worker threads: {}", n, e))?;
        Ok(Par {
            threads: n,
            fast: false,
            fast_scalar: false,
            fast_wide: false,
            fast_portable: false,
            delta: Default::default(),
            wall_pressure: Default::default(),
            filter_hydrostatic: false,
            visc_bound: 1.0,
            settle_time: 0.0,
            pool: Some(Arc::new(pool)),
            spare: Spare::default(),
        })
    }

    /// `f` on one of the pool's workers (the calling thread waits): the
    /// parallel parts `f` starts then run from inside the pool, without a
    /// hand-over from an outside thread and back each time, and the serial
    /// parts on a worker whose caches hold what it just computed. On the
    /// calling thread without a pool.
    pub fn install<R: Send>(&self, f: impl FnOnce() -> R + Send) -> R {
        match &self.pool {
            Some(pool) => pool.install(f),
            None => f(),
        }
    }

    /// How many pieces an element-by-element loop over `len` particles is
    /// cut into ([`par_slices!`]): one per worker, or one where the loop is
    /// too short to be worth a hand-over.
    pub fn parts(&self, len: usize) -> usize {
        if self.pool.is_some() && len >= PAR_SLICES_MIN {
            self.threads
        } else {
            1
        }
    }

    /// One thread, no pool.
    pub fn serial() -> Par {
        Par {
            threads: 1,
            fast: false,
            fast_scalar: false,
            fast_wide: false,
            fast_portable: false,
            delta: Default::default(),
            wall_pressure: Default::default(),
            filter_hydrostatic: false,
            visc_bound: 1.0,
            settle_time: 0.0,
            pool: None,
            spare: Spare::default(),
        }
    }

    /// An empty buffer, from the spare ones when there is one of that type.
    pub(crate) fn buffer<T: Send + 'static>(&self) -> Vec<T> {
        let mut spare = self.spare.lock().unwrap_or_else(|e| e.into_inner());
        match spare.iter().position(|b| b.is::<Vec<T>>()) {
            Some(k) => {
                let mut v = *spare
                    .swap_remove(k)
                    .downcast::<Vec<T>>()
                    .unwrap_or_default();
                v.clear();
                v
            }
            None => Vec::new(),
        }
    }

    /// `f(k)` for k in 0..n, on the pool when there is one; results in k
    /// order.
    ///
    /// The pool sees the closure only as a `dyn Fn` ([`map_on`]): handing
    /// every caller's closure type to rayon would instantiate rayon's job
    /// machinery once per pair routine, kernel, viscosity and precision,
    /// about a third of the optimised binary and of its compile time; this
    /// way it is instantiated once per result type. One indirect call per
    /// worker task costs nothing next to the sweep it runs.
    pub fn map<R: Send>(&self, n: usize, f: impl Fn(usize) -> R + Sync + Send) -> Vec<R> {
        match &self.pool {
            Some(pool) if n > 1 => map_on(pool, n, &f),
            _ => (0..n).map(f).collect(),
        }
    }
}

/// `f(k)` for k in 0..n on `pool`, results in k order (see [`Par::map`]).
pub(super) fn map_on<R: Send>(
    pool: &rayon::ThreadPool,
    n: usize,
    f: &(dyn Fn(usize) -> R + Sync),
) -> Vec<R> {
    pool.install(|| (0..n).into_par_iter().map(f).collect())
}
