#![no_main]
//! Any text as the value of --q, --tau, --force, --pose and --vary, for each built-in robot:
//! an error or a value, never a panic.
use libfuzzer_sys::fuzz_target;
use statics::input::{pose::PoseTemplate, range::SweepRange, values};
use statics::load::builtin;
use statics::AngleUnit;

fuzz_target!(|data: &[u8]| {
    let Some((first, rest)) = data.split_first() else { return };
    let Ok(text) = std::str::from_utf8(rest) else { return };
    let name = builtin::NAMES[*first as usize % builtin::NAMES.len()];
    let Ok(robot) = builtin::load(name) else { return };
    let unit = if first & 0x80 != 0 { AngleUnit::Radians } else { AngleUnit::Degrees };
    let _ = values::joint_values("--q", &robot, text, unit);
    let _ = values::numbers("--tau", text);
    let _ = values::wrench("--force", &robot, Some(text));
    let _ = values::payload(Some(text));
    if let Ok(t) = PoseTemplate::parse(&robot, Some(text), None, unit) {
        let target = t.target(None);
        assert!(target.translation.vector.iter().all(|v| v.is_finite()));
    }
    let points = (first & 0x40 != 0).then_some(u64::from(*first) * 1000);
    if let Ok(r) = SweepRange::parse(text, points) {
        for i in [0, r.count / 2, r.count.saturating_sub(1)] {
            assert!(r.value(i).is_finite());
        }
    }
});
