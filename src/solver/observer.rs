//! What the solver reports to after each step, without knowing who listens.
//!
//! The wave gauges and pressure transducers of [`crate::probes`] are such
//! observers: the caller of [`super::run_observed`] hands the solver a
//! maker of observers ([`Observers`]), which opens them once the initial
//! state is read (or resumes them from an exact checkpoint) and says how
//! much they will write (for the disk check before the run). The solver
//! then calls [`Observer::after_step`] after every step, flushes them at
//! the end and on an interrupt, and keeps [`ObserverState`] in the
//! checkpoint. So the probes depend on the solver, not the other way round.

use super::common::Common;
use super::real::Real;
use crate::error::Result;
use std::path::Path;

/// A run's observer, if it has one.
pub type Observed<X> = Option<Box<dyn Observer<X>>>;

/// One observer of a run.
pub trait Observer<X: Real> {
    /// After every step, with the state it ended in; `frame` on the steps
    /// that write a frame (the observer flushes its files there).
    fn after_step(&mut self, c: &Common<X>, frame: bool) -> Result<()>;
    /// Write out what is buffered (the end of the run, an interrupt).
    fn flush(&mut self) -> Result<()>;
    /// What an exact checkpoint keeps so that a resumed run observes as
    /// the uninterrupted one would.
    fn state(&self) -> ObserverState;
}

/// An observer's state in an exact checkpoint: the index of its next
/// sample and its previous evaluation's time and values.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ObserverState {
    pub next: i64,
    pub prev_time: f64,
    pub prev: Vec<f64>,
}

/// Makes a run's observer from its case folder.
pub trait Observers: Sync {
    /// The observer of the run in `dir` from its initial state `c` (None
    /// when the folder asks for none).
    fn open<X: Real>(&self, dir: &Path, c: &Common<X>) -> Result<Option<Box<dyn Observer<X>>>>;
    /// The observer of a run resumed from a checkpoint that kept `st`.
    fn resume<X: Real>(
        &self,
        dir: &Path,
        c: &Common<X>,
        st: &ObserverState,
    ) -> Result<Option<Box<dyn Observer<X>>>>;
    /// The least the observer will write over the `span` seconds to tmax:
    /// bytes, the input file responsible and the values that set it (for
    /// the disk check); None when it writes nothing.
    fn output_bytes<X: Real>(
        &self,
        dir: &Path,
        c: &Common<X>,
        span: f64,
    ) -> Result<Option<(f64, &'static str, String)>>;
}

/// No observer: the run alone.
pub struct Unobserved;

impl Observers for Unobserved {
    fn open<X: Real>(&self, _: &Path, _: &Common<X>) -> Result<Option<Box<dyn Observer<X>>>> {
        Ok(None)
    }
    fn resume<X: Real>(
        &self,
        _: &Path,
        _: &Common<X>,
        _: &ObserverState,
    ) -> Result<Option<Box<dyn Observer<X>>>> {
        Ok(None)
    }
    fn output_bytes<X: Real>(
        &self,
        _: &Path,
        _: &Common<X>,
        _: f64,
    ) -> Result<Option<(f64, &'static str, String)>> {
        Ok(None)
    }
}
