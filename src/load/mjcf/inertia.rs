//! A body's mass and centre of mass where the model does not state them: from its primitive
//! geoms, as MuJoCo's compiler infers them (each geom's `mass`, else `density` times its
//! volume, at the geom's centre).

use super::attrs::{Compiler, Defaults};
use super::tree::El;
use crate::error::Result;
use nalgebra::{Point3, Vector3};
use std::f64::consts::PI;

/// Default geom density, kg/m^3 (water).
const DENSITY: f64 = 1000.0;

/// Mass and centre of mass (body frame) of `body`'s geoms; `None` when it has none that
/// count. A mesh (whose volume statics cannot compute) is an error naming the body.
pub fn from_geoms(
    body: &El,
    name: &str,
    childclass: &str,
    defaults: &Defaults,
    compiler: &Compiler,
) -> Result<Option<(f64, Vector3<f64>)>> {
    let (mut mass, mut moment) = (0.0, Vector3::zeros());
    let mut any = false;
    for el in body.all("geom") {
        let g = defaults.resolve(el, childclass)?;
        let group = g.numbers::<1>("group")?.map_or(0, |[v]| v as i64);
        if group < compiler.group_range.0 || group > compiler.group_range.1 {
            continue;
        }
        let fromto = g.numbers::<6>("fromto")?;
        let kind = g
            .get("type")
            .unwrap_or(if fromto.is_some() { "capsule" } else { "sphere" });
        let size: Vec<f64> = match g.get("size") {
            Some(text) => text
                .split_whitespace()
                .map(|w| w.parse::<f64>().unwrap_or(f64::NAN))
                .collect(),
            None => Vec::new(),
        };
        let s = |k: usize| size.get(k).copied().unwrap_or(0.0);
        if size.iter().any(|v| !v.is_finite() || *v < 0.0) {
            return Err(el.error(format!(
                "<geom> of body '{name}': size must be non-negative finite numbers"
            )));
        }
        let (volume, centre) = match (kind, fromto) {
            ("capsule" | "cylinder", Some(ft)) => {
                let (a, b) = (Vector3::new(ft[0], ft[1], ft[2]), Vector3::new(ft[3], ft[4], ft[5]));
                let half = (b - a).norm() / 2.0;
                (round_volume(kind, s(0), half), (a + b) / 2.0)
            }
            ("capsule" | "cylinder", None) => (round_volume(kind, s(0), s(1)), position(&g)?),
            ("sphere", _) => (4.0 / 3.0 * PI * s(0).powi(3), position(&g)?),
            ("ellipsoid", _) => (4.0 / 3.0 * PI * s(0) * s(1) * s(2), position(&g)?),
            ("box", _) => (8.0 * s(0) * s(1) * s(2), position(&g)?),
            (other @ ("mesh" | "sdf" | "hfield" | "plane"), _) => {
                return Err(el.error(format!(
                    "body '{name}' has no <inertial>, and its mass would come from a {other} geom, which statics cannot measure: give the body an <inertial>"
                )))
            }
            (other, _) => return Err(el.error(format!("<geom> of body '{name}' has unknown type '{other}'"))),
        };
        let m = match g.numbers::<1>("mass")? {
            Some([m]) => m,
            None => g.numbers::<1>("density")?.map_or(DENSITY, |[d]| d) * volume,
        };
        if m < 0.0 {
            return Err(el.error(format!("<geom> of body '{name}': mass {m} is negative")));
        }
        any = true;
        mass += m;
        moment += centre * m;
    }
    Ok(any.then(|| {
        (
            mass,
            if mass > 0.0 {
                moment / mass
            } else {
                Vector3::zeros()
            },
        )
    }))
}

/// A capsule's or cylinder's volume from its radius and half-length.
fn round_volume(kind: &str, r: f64, half: f64) -> f64 {
    let cylinder = PI * r * r * 2.0 * half;
    if kind == "capsule" {
        cylinder + 4.0 / 3.0 * PI * r.powi(3)
    } else {
        cylinder
    }
}

fn position(g: &super::attrs::Resolved) -> Result<Vector3<f64>> {
    Ok(Point3::from(g.numbers::<3>("pos")?.unwrap_or_default()).coords)
}
