//! Placeholder replaced by the set-up work.
fn main() {}
