//! The report of a sensor calibration: mass, centre of mass and bias with their standard
//! errors, what the readings could not identify, and the residuals.

use super::table::{compact, fixed};
use super::{Machine, Record, Report};
use crate::algo::sensor::Calibration;
use crate::model::Robot;

/// The report of `c`, fitted on `robot` from `poses` readings; `written` says whether the
/// robot file was written back (then what could not be identified was kept from it).
pub fn report(robot: &Robot, c: &Calibration, poses: usize, written: bool, p: usize) -> Report {
    let mut record = Record::new();
    record.push("mass", c.mass);
    record.push("mass_std_error", c.mass_std_error);
    for (k, name) in ["com_x", "com_y", "com_z"].iter().enumerate() {
        if let (Some(v), Some(e)) = (c.com[k], c.com_std_error[k]) {
            record.push(*name, v);
            record.push(format!("{name}_std_error"), e);
        }
    }
    let comps = robot.task_space.components();
    for (k, comp) in comps.iter().enumerate() {
        record.push(format!("bias_{}", comp.wrench_name()), c.bias[k]);
        record.push(
            format!("bias_{}_std_error", comp.wrench_name()),
            c.bias_std_error[k],
        );
    }
    record.push("residual_force", c.residual_force);
    if let Some(r) = c.residual_moment {
        record.push("residual_moment", r);
    }
    let fmt = |v: f64, e: f64| format!("{} +/- {}", fixed(v, p), fixed(e, p));
    let mut text = format!(
        "Sensor calibration of {} from {poses} poses in free air (least squares; +/- one standard error)\n\nend-effector mass: {} kg\n",
        robot.name,
        fmt(c.mass, c.mass_std_error)
    );
    for (k, name) in ["x", "y", "z"].iter().enumerate() {
        if let (Some(v), Some(e)) = (c.com[k], c.com_std_error[k]) {
            text += &format!("centre of mass {name} (sensor axes): {} m\n", fmt(v, e));
        }
    }
    text += &unseen_com_line(robot, c, written).unwrap_or_default();
    for (k, comp) in comps.iter().enumerate() {
        text += &format!(
            "bias {}: {} {}\n",
            comp.wrench_name(),
            fmt(c.bias[k], c.bias_std_error[k]),
            comp.wrench_unit()
        );
    }
    text += &format!("residuals (root mean square): {} N", compact(c.residual_force));
    if let Some(r) = c.residual_moment {
        text += &format!(", {} N m", compact(r));
    }
    text.push('\n');
    Report {
        machine: Machine::Record(record),
        table: text,
        warnings: Vec::new(),
    }
}

/// What the report says of the centre-of-mass components that the readings cannot see,
/// and which value stands for them.
fn unseen_com_line(robot: &Robot, c: &Calibration, written: bool) -> Option<String> {
    const AXES: [&str; 3] = ["x", "y", "z"];
    let unseen: Vec<usize> = (0..3).filter(|&k| c.com[k].is_none()).collect();
    if unseen.is_empty() {
        return None;
    }
    let file: [f64; 3] = robot.sensor.as_ref().map_or([0.0; 3], |s| s.com.into());
    let (what, value) = if unseen.len() == 3 {
        (
            "centre of mass: not observable from force-only readings".to_string(),
            format!("[{}, {}, {}]", file[0], file[1], file[2]),
        )
    } else {
        let names: Vec<&str> = unseen.iter().map(|&k| AXES[k]).collect();
        let values: Vec<String> = unseen
            .iter()
            .map(|&k| format!("{} = {}", AXES[k], file[k]))
            .collect();
        (
            format!(
                "centre of mass {}: not observable from these readings (no moment component sees it)",
                names.join(", ")
            ),
            values.join(", "),
        )
    };
    Some(if written {
        format!("{what}; kept {value} from the file\n")
    } else {
        format!("{what}; the robot file's {value} stands\n")
    })
}
