//! Joint effort limits from an MJCF model: a joint's own `actuatorfrcrange`, and the
//! `forcerange` times `gear[0]` of each force-limited actuator whose transmission is that
//! joint. Several actuators on one joint add; a joint's `actuatorfrcrange` clamps their sum,
//! as MuJoCo clamps it. Tendon, site and body transmissions spread their force over several
//! joints by the model's geometry, so they are named in a warning and not mapped.

use super::attrs::{numbers, Defaults};
use super::tree::El;
use crate::error::Result;
use std::collections::HashMap;

/// What a joint carries into the efforts: its `actuatorfrcrange`, if limited.
pub type JointRanges = HashMap<String, (f64, f64)>;

/// Whether a `*limited` attribute (`true`, `false`, `auto`) limits, given whether the range
/// is written.
fn limited(el: &El, attr: &str, value: Option<&str>, has_range: bool) -> Result<bool> {
    match value.unwrap_or("auto") {
        "true" => Ok(true),
        "false" => Ok(false),
        "auto" => Ok(has_range),
        other => Err(el.error(format!("{attr}=\"{other}\": true, false or auto"))),
    }
}

/// A joint's `actuatorfrcrange` where `actuatorfrclimited` (auto: where the range is
/// written) says it applies; `value` reads an attribute with the joint's defaults.
pub fn joint_range<'a>(el: &El, value: impl Fn(&str) -> Option<&'a str>) -> Result<Option<(f64, f64)>> {
    let range = numbers::<2>(el, "actuatorfrcrange", value("actuatorfrcrange"))?;
    let on = limited(
        el,
        "actuatorfrclimited",
        value("actuatorfrclimited"),
        range.is_some(),
    )?;
    Ok(match range {
        Some([lo, hi]) if on => Some((lo, hi)),
        _ => None,
    })
}

/// Each joint's effort range (N m or N) from the model's actuators and the joints' own
/// ranges; a sentence in `warnings` for each actuator that is not mapped.
pub fn effort_ranges(
    root: &El,
    defaults: &Defaults,
    joints: &JointRanges,
    warnings: &mut Vec<String>,
) -> Result<HashMap<String, (f64, f64)>> {
    let mut sums: HashMap<String, (f64, f64)> = HashMap::new();
    for section in root.all("actuator") {
        for el in &section.children {
            let class = el.get("class").unwrap_or("main");
            if !defaults.has(class) {
                return Err(el.error(format!(
                    "<{}> names default class '{class}', which is not defined",
                    el.tag
                )));
            }
            let value = |attr: &str| el.get(attr).or_else(|| defaults.actuator_attr(class, attr));
            let name = el
                .get("name")
                .map_or_else(|| format!("<{}>", el.tag), |n| format!("'{n}'"));
            let Some(joint) = value("joint").or_else(|| value("jointinparent")) else {
                let through = ["tendon", "site", "body"]
                    .into_iter()
                    .find(|t| value(t).is_some());
                warnings.push(format!(
                    "actuator {name} acts through a {}: its force range is not mapped onto joint effort limits",
                    through.unwrap_or("transmission other than a joint")
                ));
                continue;
            };
            let range = numbers::<2>(el, "forcerange", value("forcerange"))?;
            if !limited(el, "forcelimited", value("forcelimited"), range.is_some())? {
                continue;
            }
            let Some([lo, hi]) = range else { continue };
            let gear = match value("gear").and_then(|g| g.split_whitespace().next()) {
                Some(g) => g
                    .parse::<f64>()
                    .ok()
                    .filter(|g| g.is_finite())
                    .ok_or_else(|| el.error(format!("actuator {name}: gear \"{g}\" is not a number")))?,
                None => 1.0,
            };
            let (a, b) = (gear * lo, gear * hi);
            let sum = sums.entry(joint.to_string()).or_insert((0.0, 0.0));
            sum.0 += a.min(b);
            sum.1 += a.max(b);
        }
    }
    // A joint's own range clamps what its actuators add up to, and stands alone without them.
    for (joint, &(lo, hi)) in joints {
        let entry = sums.entry(joint.clone()).or_insert((lo, hi));
        *entry = (entry.0.max(lo), entry.1.min(hi));
    }
    Ok(sums)
}
