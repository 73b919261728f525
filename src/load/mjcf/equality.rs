//! `<equality><joint joint1 joint2 polycoef>`: joint1 follows joint2,
//! `q1 - q1_0 = a0 + a1 (q2 - q2_0)` with q_0 each joint's qpos0 (its `ref`). statics couples
//! joints linearly, so a polynomial coupling (a2, a3 or a4 not zero) or a joint held at a
//! constant (no joint2, or a1 = 0) on the chain is refused. `<connect>` and `<weld>` close a
//! loop that a serial chain cannot hold: they are reported where they touch the chain.

use super::tree::El;
use crate::error::{Error, Result};

/// One `<equality><joint>` as written.
pub(super) struct JointEquality {
    pub joint1: String,
    pub joint2: Option<String>,
    pub polycoef: [f64; 5],
    pub at: String,
}

/// Active joint equalities, and the bodies each `<connect>` or `<weld>` ties.
pub(super) struct Equalities {
    pub joints: Vec<JointEquality>,
    pub ties: Vec<(String, [String; 2])>,
}

/// Up to five finite numbers over the default `0 1 0 0 0`.
fn polycoef(el: &El) -> Result<[f64; 5]> {
    let mut out = [0.0, 1.0, 0.0, 0.0, 0.0];
    let Some(text) = el.get("polycoef") else {
        return Ok(out);
    };
    let words: Vec<&str> = text.split_whitespace().collect();
    let bad = || {
        el.error(format!(
            "<equality><joint>: polycoef=\"{text}\" must be at most 5 finite numbers"
        ))
    };
    if words.len() > 5 {
        return Err(bad());
    }
    for (slot, w) in out.iter_mut().zip(&words) {
        *slot = w.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(bad)?;
    }
    Ok(out)
}

pub(super) fn read(root: &El) -> Result<Equalities> {
    let mut out = Equalities {
        joints: Vec::new(),
        ties: Vec::new(),
    };
    for e in root.all("equality").flat_map(|e| e.children.iter()) {
        if e.get("active") == Some("false") {
            continue;
        }
        match e.tag.as_str() {
            "joint" => {
                let joint1 = e
                    .get("joint1")
                    .ok_or_else(|| e.error("<equality><joint> has no joint1=\"...\"".into()))?;
                out.joints.push(JointEquality {
                    joint1: joint1.to_string(),
                    joint2: e.get("joint2").map(str::to_string),
                    polycoef: polycoef(e)?,
                    at: e.at.clone(),
                });
            }
            "connect" | "weld" => {
                let body = |k: &str| e.get(k).unwrap_or("world").to_string();
                out.ties.push((e.tag.clone(), [body("body1"), body("body2")]));
            }
            _ => {}
        }
    }
    Ok(out)
}

impl JointEquality {
    /// The master, multiplier and offset of a linear coupling; an error for one statics
    /// cannot model, if `joint1` is on the chain (elsewhere it is not used).
    pub fn linear(&self, refs: impl Fn(&str) -> f64, on_chain: bool) -> Result<Option<(&str, f64, f64)>> {
        let [a0, a1, a2, a3, a4] = self.polycoef;
        let err = |message: String| Error::Parse {
            location: self.at.clone(),
            message,
        };
        let Some(master) = self.joint2.as_deref().filter(|_| a1 != 0.0) else {
            return match on_chain {
                true => Err(err(format!(
                    "<equality><joint> holds joint '{}' of the chain at a constant value: statics cannot lock a chain joint; \
                     make it a fixed part of the body, or end the chain before it",
                    self.joint1
                ))),
                false => Ok(None),
            };
        };
        if [a2, a3, a4].iter().any(|a| *a != 0.0) {
            return match on_chain {
                true => Err(err(format!(
                    "<equality><joint> couples joint '{}' to '{master}' by a polynomial (polycoef {a0} {a1} {a2} {a3} {a4}): \
                     statics couples joints linearly only (a2 = a3 = a4 = 0)",
                    self.joint1
                ))),
                false => Ok(None),
            };
        }
        Ok(Some((master, a1, refs(&self.joint1) + a0 - a1 * refs(master))))
    }
}
