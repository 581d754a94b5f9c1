//! The polygrasp command line.
fn main() {}
