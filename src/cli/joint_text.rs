//! How `check` writes a joint's limits, shared by its table and its coupling notes.

use statics::model::Joint;
use statics::report::table;

/// Limits in degrees (revolute) or metres.
pub(super) fn shown_limits(j: &Joint) -> Option<(f64, f64)> {
    let unit = statics::AngleUnit::Degrees;
    j.limits
        .map(|(lo, hi)| (unit.joint_to_user(j.kind, lo), unit.joint_to_user(j.kind, hi)))
}

/// A joint's limits as `[lo, hi] deg` (or `m`), `-` without.
pub(super) fn limits_text(j: &Joint, p: usize) -> String {
    let unit = statics::AngleUnit::Degrees.joint_symbol(j.kind);
    shown_limits(j).map_or("-".into(), |(lo, hi)| {
        format!("[{}, {}] {unit}", table::fixed(lo, p), table::fixed(hi, p))
    })
}
