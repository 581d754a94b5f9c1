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
    let mut words = vec![0u64; 1 << 14];
    for negative in 0..1u64 << 20 {
        if signs::spans_by_pairs(6, negative) {
            words[(negative >> 6) as usize] |= 1 << (negative & 63);
        }
    }
    let mut text = String::from("[");
    for w in &words {
        write!(text, "{w:#x},").expect("writing to a String");
    }
    text.push(']');
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR for build scripts");
    std::fs::write(std::path::Path::new(&out).join("spans_6.rs"), text)
        .expect("writing the table to OUT_DIR");
}
