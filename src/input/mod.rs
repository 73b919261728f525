//! Command-line values checked into model terms: number lists, `name=value` pairs, wrenches,
//! poses and sweep ranges. Every parser returns a one-line error naming the flag and the
//! bad value; none panics on any input (they are fuzzed, see fuzz/).

pub mod pose;
pub mod range;
pub mod values;
