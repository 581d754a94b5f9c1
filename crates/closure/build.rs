//! Tabulates which sign patterns of six wrenches' twenty determinants positively span `R^3`
//! (`src/signs.rs`, shared with the crate): `2^20` patterns, a minute as a constant, a few
//! milliseconds here.

#[allow(dead_code)]
#[path = "src/signs.rs"]
mod signs;

use std::fmt::Write as _;

fn main() {
    println!("cargo::rerun-if-changed=src/signs.rs");
    println!("cargo::rerun-if-changed=build.rs");
    let words = signs::tabulate::<{ 1 << 14 }>(6);
    let mut text = String::from("[");
    for w in &words {
        write!(text, "{w:#x},").expect("writing to a String");
    }
    text.push(']');
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR for build scripts");
    std::fs::write(std::path::Path::new(&out).join("spans_6.rs"), text)
        .expect("writing the table to OUT_DIR");
}
