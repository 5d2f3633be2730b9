#![no_main]
//! Fuzz target `mat` (see `../targets.rs`).

#[path = "../targets.rs"]
mod targets;

libfuzzer_sys::fuzz_target!(|data: &[u8]| targets::mat(data));
