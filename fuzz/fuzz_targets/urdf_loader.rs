#![no_main]
//! Any bytes as a URDF: an error or a chain, never a panic; an accepted chain survives every
//! query. The first byte picks whether a tip link is named.
use libfuzzer_sys::fuzz_target;
use statics::load::urdf::{parse, ChainChoice};

#[path = "common.rs"]
mod common;

fuzz_target!(|data: &[u8]| {
    let Some((first, rest)) = data.split_first() else { return };
    let Ok(text) = std::str::from_utf8(rest) else { return };
    let choice = ChainChoice {
        tip: (first % 3 == 1).then(|| "tool0".to_string()),
        root: (first % 3 == 2).then(|| "base_link".to_string()),
    };
    if let Ok(loaded) = parse(text, "fuzz.urdf", &choice) {
        common::exercise(&loaded.robot);
    }
});
