//! Reading MJCF attributes: default classes (with `class` and `childclass` inheritance), the
//! compiler's angle unit and Euler sequence, numbers, and every orientation form.

use super::tree::El;
use crate::error::Result;
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, Unit, UnitQuaternion, Vector3};
use std::collections::HashMap;

/// The `<compiler>` settings that change what numbers mean.
#[derive(Debug, Clone)]
pub struct Compiler {
    /// Angles in the file are degrees (MJCF's default) rather than radians.
    pub degrees: bool,
    /// The Euler sequence: axes `x`/`y`/`z` rotate with the frame, `X`/`Y`/`Z` stay fixed.
    pub eulerseq: [u8; 3],
    /// `inertiafromgeom`: `auto` (geoms where a body has no `<inertial>`), `true`, `false`.
    pub inertia_from_geom: String,
    /// Geoms of groups in this range count when mass is inferred.
    pub group_range: (i64, i64),
}

impl Compiler {
    /// The settings of the model's (last) `<compiler>`.
    pub fn read(root: &El) -> Result<Compiler> {
        let mut c = Compiler {
            degrees: true,
            eulerseq: *b"xyz",
            inertia_from_geom: "auto".into(),
            group_range: (0, 5),
        };
        for el in root.all("compiler") {
            if let Some(a) = el.get("angle") {
                c.degrees = match a {
                    "degree" => true,
                    "radian" => false,
                    _ => return Err(el.error(format!("<compiler angle=\"{a}\">: angle is degree or radian"))),
                };
            }
            if let Some(seq) = el.get("eulerseq") {
                let b = seq.as_bytes();
                if b.len() != 3 || !b.iter().all(|c| b"xyzXYZ".contains(c)) {
                    return Err(el.error(format!("<compiler eulerseq=\"{seq}\">: three of x, y, z (lower case: rotating axes; upper case: fixed axes)")));
                }
                c.eulerseq = [b[0], b[1], b[2]];
            }
            if let Some(v) = el.get("inertiafromgeom") {
                c.inertia_from_geom = v.to_string();
            }
            if el.get("inertiagrouprange").is_some() {
                let [lo, hi] =
                    numbers::<2>(el, "inertiagrouprange", el.get("inertiagrouprange"))?.unwrap_or([0.0, 5.0]);
                c.group_range = (lo as i64, hi as i64);
            }
        }
        Ok(c)
    }

    /// An angle from the file in radians.
    pub fn angle(&self, v: f64) -> f64 {
        if self.degrees {
            v.to_radians()
        } else {
            v
        }
    }
}

/// One class: its parent and, per element type, the attributes it sets.
struct Class {
    parent: Option<String>,
    attrs: HashMap<String, Vec<(String, String)>>,
}

/// The model's default classes; the top one is `main`.
pub struct Defaults {
    classes: HashMap<String, Class>,
}

impl Defaults {
    /// Reads every `<default>` tree under the root.
    pub fn read(root: &El) -> Result<Defaults> {
        let mut d = Defaults {
            classes: HashMap::new(),
        };
        d.classes.insert(
            "main".into(),
            Class {
                parent: None,
                attrs: HashMap::new(),
            },
        );
        for top in root.all("default") {
            d.add(top, None)?;
        }
        Ok(d)
    }

    fn add(&mut self, el: &El, parent: Option<&str>) -> Result<()> {
        let name = el
            .get("class")
            .unwrap_or(if parent.is_none() { "main" } else { "" });
        if name.is_empty() {
            return Err(el.error("a nested <default> needs class=\"...\"".into()));
        }
        if parent.is_some() && self.classes.contains_key(name) {
            return Err(el.error(format!("default class '{name}' is defined twice")));
        }
        let class = self.classes.entry(name.to_string()).or_insert(Class {
            parent: parent.map(str::to_string),
            attrs: HashMap::new(),
        });
        for child in el.children.iter().filter(|c| c.tag != "default") {
            let set = class.attrs.entry(child.tag.clone()).or_default();
            set.extend(child.attrs.iter().cloned());
        }
        for child in el.all("default") {
            self.add(child, Some(name))?;
        }
        Ok(())
    }

    /// The value of `attr` for an element of type `tag` in `class`: the nearest class up the
    /// inheritance chain that sets it.
    fn lookup(&self, class: &str, tag: &str, attr: &str) -> Option<&str> {
        let mut at = Some(class);
        while let Some(name) = at {
            let c = self.classes.get(name)?;
            if let Some(set) = c.attrs.get(tag) {
                if let Some((_, v)) = set.iter().rev().find(|(k, _)| k == attr) {
                    return Some(v);
                }
            }
            at = c.parent.as_deref();
        }
        None
    }

    /// `el` with its class resolved: its own `class`, else `childclass` from the bodies
    /// around it, else `main`.
    pub fn resolve<'a>(&'a self, el: &'a El, childclass: &'a str) -> Result<Resolved<'a>> {
        let class = el.get("class").unwrap_or(childclass);
        if !self.classes.contains_key(class) {
            return Err(el.error(format!(
                "<{}> names default class '{class}', which is not defined",
                el.tag
            )));
        }
        Ok(Resolved {
            el,
            class,
            defaults: self,
        })
    }

    /// The value of `attr` for an actuator in `class`: MJCF keeps one actuator default per
    /// class, which `<general>`, `<motor>`, `<position>` and the other shortcuts all set.
    pub fn actuator_attr(&self, class: &str, attr: &str) -> Option<&str> {
        const TAGS: [&str; 9] = [
            "general",
            "motor",
            "position",
            "velocity",
            "intvelocity",
            "damper",
            "cylinder",
            "muscle",
            "adhesion",
        ];
        let mut at = Some(class);
        while let Some(name) = at {
            let c = self.classes.get(name)?;
            for tag in TAGS {
                if let Some((_, v)) = c
                    .attrs
                    .get(tag)
                    .and_then(|set| set.iter().rev().find(|(k, _)| k == attr))
                {
                    return Some(v);
                }
            }
            at = c.parent.as_deref();
        }
        None
    }

    /// True where `class` is defined.
    pub fn has(&self, class: &str) -> bool {
        self.classes.contains_key(class)
    }
}

/// An element and the class its missing attributes come from.
pub struct Resolved<'a> {
    pub el: &'a El,
    class: &'a str,
    defaults: &'a Defaults,
}

impl<'a> Resolved<'a> {
    /// The attribute as written, or from the class.
    pub fn get(&self, attr: &str) -> Option<&'a str> {
        self.el
            .get(attr)
            .or_else(|| self.defaults.lookup(self.class, &self.el.tag, attr))
    }

    /// Exactly `N` finite numbers, if the attribute is set.
    pub fn numbers<const N: usize>(&self, attr: &str) -> Result<Option<[f64; N]>> {
        numbers::<N>(self.el, attr, self.get(attr))
    }

    /// The element's frame (`pos` and one orientation form) relative to its parent.
    pub fn frame(&self, compiler: &Compiler) -> Result<Isometry3<f64>> {
        let pos = self.numbers::<3>("pos")?.unwrap_or_default();
        let rotation = orientation(self, compiler)?;
        Ok(Isometry3::from_parts(
            Translation3::from(Vector3::from(pos)),
            rotation,
        ))
    }
}

/// Exactly `N` finite numbers from `text` (attribute `attr` of `el`), if there is text.
pub fn numbers<const N: usize>(el: &El, attr: &str, text: Option<&str>) -> Result<Option<[f64; N]>> {
    let Some(text) = text else {
        return Ok(None);
    };
    let mut out = [0.0; N];
    let mut words = text.split_whitespace();
    let ok = out.iter_mut().all(|slot| {
        let v = words.next().and_then(|w| w.parse::<f64>().ok());
        v.filter(|v| v.is_finite()).map(|v| *slot = v).is_some()
    }) && words.next().is_none();
    if ok {
        return Ok(Some(out));
    }
    let shown: String = text.chars().take(40).flat_map(char::escape_default).collect();
    let name = el.get("name").map(|n| format!(" '{n}'")).unwrap_or_default();
    let what = if N == 1 {
        "a finite number".to_string()
    } else {
        format!("{N} finite numbers")
    };
    Err(el.error(format!("<{}>{name}: {attr}=\"{shown}\" must be {what}", el.tag)))
}

/// The rotation of an element: at most one of quat, axisangle, euler, xyaxes, zaxis.
fn orientation(r: &Resolved, compiler: &Compiler) -> Result<UnitQuaternion<f64>> {
    let forms: Vec<&str> = ["quat", "axisangle", "euler", "xyaxes", "zaxis"]
        .into_iter()
        .filter(|f| r.el.get(f).is_some())
        .collect();
    if forms.len() > 1 {
        return Err(r.el.error(format!(
            "<{}> gives its orientation twice ({}): give one",
            r.el.tag,
            forms.join(" and ")
        )));
    }
    let degenerate = |what: &str| r.el.error(format!("<{}>: {what} is degenerate", r.el.tag));
    if let Some([w, x, y, z]) = r.numbers::<4>("quat")? {
        let q = nalgebra::Quaternion::new(w, x, y, z);
        return (q.norm() > 1e-12)
            .then(|| UnitQuaternion::from_quaternion(q))
            .ok_or_else(|| degenerate("quat"));
    }
    if let Some([x, y, z, a]) = r.numbers::<4>("axisangle")? {
        let axis =
            Unit::try_new(Vector3::new(x, y, z), 1e-12).ok_or_else(|| degenerate("axisangle's axis"))?;
        return Ok(UnitQuaternion::from_axis_angle(&axis, compiler.angle(a)));
    }
    if let Some(e) = r.numbers::<3>("euler")? {
        let mut q = UnitQuaternion::identity();
        for (k, &c) in compiler.eulerseq.iter().enumerate() {
            let axis = match c.to_ascii_lowercase() {
                b'x' => Vector3::x_axis(),
                b'y' => Vector3::y_axis(),
                _ => Vector3::z_axis(),
            };
            let turn = UnitQuaternion::from_axis_angle(&axis, compiler.angle(e[k]));
            // Rotating axes compose on the right, fixed axes on the left.
            q = if c.is_ascii_lowercase() {
                q * turn
            } else {
                turn * q
            };
        }
        return Ok(q);
    }
    if let Some(v) = r.numbers::<6>("xyaxes")? {
        let x = Vector3::new(v[0], v[1], v[2]);
        let y = Vector3::new(v[3], v[4], v[5]);
        let x = x.try_normalize(1e-12).ok_or_else(|| degenerate("xyaxes"))?;
        let y = (y - x * x.dot(&y))
            .try_normalize(1e-12)
            .ok_or_else(|| degenerate("xyaxes"))?;
        let m = Matrix3::from_columns(&[x, y, x.cross(&y)]);
        return Ok(UnitQuaternion::from_rotation_matrix(
            &Rotation3::from_matrix_unchecked(m),
        ));
    }
    if let Some(z) = r.numbers::<3>("zaxis")? {
        let z = Vector3::from(z)
            .try_normalize(1e-12)
            .ok_or_else(|| degenerate("zaxis"))?;
        return Ok(UnitQuaternion::rotation_between(&Vector3::z(), &z)
            .unwrap_or_else(|| UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)));
    }
    Ok(UnitQuaternion::identity())
}
