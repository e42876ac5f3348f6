//! Comparison of two run folders, the engine of `sphysics-diff`.
