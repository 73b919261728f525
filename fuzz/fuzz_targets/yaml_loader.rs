#![no_main]
//! Any bytes as a YAML robot description: an error or a robot, never a panic, a hang or
//! unbounded memory; an accepted robot survives every query.
use libfuzzer_sys::fuzz_target;

#[path = "common.rs"]
mod common;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(robot) = statics::load::yaml::parse(text, "fuzz.yaml") {
        common::exercise(&robot);
    }
});
