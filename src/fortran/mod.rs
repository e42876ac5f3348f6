//! gfortran semantics that SPHYSICSgen_2D and SPHYSICS_2D depend on, reproduced
//! bit for bit (each rule was measured against gfortran 12 output; the
//! recorded values are checked in `tests/fortran_vectors.rs`):
//!
//! * [`listwrite`]: list-directed `write(u,*)` / `print*` of INTEGER, REAL(4),
//!   REAL(8) and CHARACTER items;
//! * [`edit`]: the edit descriptors the programs use (`Ew.d`, `ESw.d`, `Fw.d`,
//!   `Iw`, `Iw.m`);
//! * [`listread`]: list-directed `read(u,*)`, including null values, `r*c`
//!   repeats, `/` and comment text after the values;
//! * [`intrinsics`]: `x**n` as GCC expands it, `nint`, `int`, `min`, `max`.

pub mod edit;
pub mod intrinsics;
pub mod listread;
pub mod listwrite;

pub use listread::{ListReader, Slot};
pub use listwrite::{record, Item};
