//! `sphysics-diff DIR_A DIR_B`: compare two run folders byte for byte.
fn main() {
    todo!()
}
