#![no_main]
//! Any bytes as an MJCF file: an error or a chain, never a panic; an accepted chain survives
//! every query. The first byte picks whether a tip (a body or site) is named. No file is
//! read beside it: `<include>` has no directory to resolve against.
use libfuzzer_sys::fuzz_target;
use statics::load::mjcf::parse;
use statics::load::ChainChoice;

#[path = "common.rs"]
mod common;

fuzz_target!(|data: &[u8]| {
    let Some((first, rest)) = data.split_first() else { return };
    let Ok(text) = std::str::from_utf8(rest) else { return };
    let choice = ChainChoice {
        tip: (first % 3 == 1).then(|| "attachment_site".to_string()),
        root: (first % 3 == 2).then(|| "base".to_string()),
    };
    if let Ok(loaded) = parse(text, "fuzz.xml", None, &choice) {
        common::exercise(&loaded.robot);
    }
});
