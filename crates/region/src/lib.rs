//! Sweeps along polygon edges (placeholder until the region issue lands).
