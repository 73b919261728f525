//! The bodies a tool carries: a tool changer, a gripper, a part, and what they add up to.

/// A rigid body of a tool load: a tool changer, a gripper, a part.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// What it is, for messages.
    pub name: String,
    /// kg, >= 0.
    pub mass: f64,
    /// Its centre of mass in tool axes from the tool point, m (its mount offset included).
    pub com: [f64; 3],
}

/// The bodies' total mass and their joint centre of mass (the tool point when massless).
pub fn combined(bodies: &[Body]) -> (f64, [f64; 3]) {
    let mass: f64 = bodies.iter().map(|b| b.mass).sum();
    if mass == 0.0 {
        return (0.0, [0.0; 3]);
    }
    let mut com = [0.0; 3];
    for b in bodies {
        for (c, v) in com.iter_mut().zip(b.com) {
            *c += b.mass * v / mass;
        }
    }
    (mass, com)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_bodies_combine_as_the_reference_says() {
        let bodies = [
            Body {
                name: "gripper".into(),
                mass: 1.2,
                com: [0.0, 0.0, 0.06],
            },
            Body {
                name: "part".into(),
                mass: 0.8,
                com: [0.02, 0.0, 0.15],
            },
        ];
        let (m, c) = combined(&bodies);
        assert!((m - 2.0).abs() < 1e-15);
        for (a, b) in c.iter().zip([0.008, 0.0, 0.096]) {
            assert!((a - b).abs() < 1e-15, "{c:?}");
        }
    }
}
