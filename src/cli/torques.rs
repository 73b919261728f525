//! `statics torques`: tau = J^T F + G(q).

use super::{render, tuple, JointArgs, JointValues, LoadingArgs, OutputArgs, RobotArg};
use crate::report::{table, Record};
use clap::Args;
use statics::algo::statics::joint_torques;
use statics::input::values;
use statics::model::{Frame, Robot, Workspace};
use statics::{Error, Result};

#[derive(Debug, Args)]
pub struct TorquesArgs {
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    joints: JointArgs,
    #[command(flatten)]
    loading: LoadingArgs,
    /// Exit 1 when a joint needs more than its tau_max (instead of a warning)
    #[arg(long)]
    strict: bool,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: &TorquesArgs) -> Result<String> {
    let robot = args.robot.load()?;
    if let Some(input) = &args.joints.input {
        let job = super::batch::Job::Torques {
            force: args.loading.wrench(&robot)?,
            frame: Frame::from(args.loading.frame),
            load: args.loading.load()?,
        };
        return super::batch::run_with(
            &robot,
            &job,
            input,
            &args.joints,
            args.output.batch_format(),
            args.strict,
        );
    }
    let JointValues {
        user: q_user,
        internal: q,
    } = args.joints.resolve(&robot)?;
    let f = args.loading.wrench(&robot)?;
    let load = args.loading.load()?;
    let payload = load.payload;
    let frame = Frame::from(args.loading.frame);
    let mut ws = Workspace::new(&robot);
    let tau = joint_torques(&robot, &mut ws, &q, &f, frame, load).clone();

    let mut record = Record::new();
    for (i, v) in q_user.iter().enumerate() {
        record.push(format!("q{}", i + 1), *v);
    }
    for (i, v) in tau.iter().enumerate() {
        record.push(format!("tau{}", i + 1), *v);
    }
    for (i, v) in ws.gravity.iter().enumerate() {
        record.push(format!("g{}", i + 1), *v);
    }
    let util = utilisation(&robot, tau.as_slice());
    for (i, u) in util.iter().enumerate() {
        if let Some(u) = u {
            record.push(format!("util{}", i + 1), *u);
        }
    }
    check_limits(&robot, tau.as_slice(), &util, args.strict)?;
    render(&record, args.output.format, || {
        let p = args.output.precision();
        let wrench: Vec<String> = robot
            .task_space
            .components()
            .iter()
            .zip(&f)
            .map(|(c, v)| {
                format!(
                    "{} = {} {}",
                    c.wrench_name(),
                    table::fixed(*v, p),
                    c.wrench_unit()
                )
            })
            .collect();
        let gravity = match (load.gravity, payload > 0.0) {
            (false, _) => "gravity off".to_string(),
            (true, false) => "with gravity".to_string(),
            (true, true) => format!("with gravity and a {} kg payload", table::fixed(payload, p)),
        };
        let limited = util.iter().any(Option::is_some);
        let mut header = vec!["joint", "type", "q", "tau", "unit", "of which gravity"];
        if limited {
            header.push("of tau_max");
        }
        let mut t = table::new(&header, 2);
        for (i, j) in robot.joints.iter().enumerate() {
            let mut row = vec![
                j.name.clone(),
                j.kind.name().to_string(),
                format!(
                    "{} {}",
                    table::fixed(q_user[i], p),
                    values::joint_unit(j.kind, args.joints.ik.rad)
                ),
                table::fixed(tau[i], p),
                j.kind.effort_unit().to_string(),
                table::fixed(ws.gravity[i], p),
            ];
            if limited {
                row.push(util[i].map_or("-".into(), percent));
            }
            t.add_row(row);
        }
        format!(
            "Joint torques of {} at q = {}, {}\nF ({} frame): {}\n\n{t}\n",
            robot.name,
            tuple(&q_user, p),
            gravity,
            frame,
            wrench.join(", ")
        )
    })
}

/// `|tau_i| / tau_max_i` for every joint that has a limit.
pub fn utilisation(robot: &Robot, tau: &[f64]) -> Vec<Option<f64>> {
    robot
        .joints
        .iter()
        .zip(tau)
        .map(|(j, t)| j.tau_max.map(|m| t.abs() / m))
        .collect()
}

/// `42.0 %`, or `OVER 120.5 %` past the limit.
pub fn percent(u: f64) -> String {
    if u > 1.0 {
        format!("OVER {:.1} %", u * 100.0)
    } else {
        format!("{:.1} %", u * 100.0)
    }
}

/// A warning per joint past its tau_max; with `strict`, an error naming the first.
fn check_limits(robot: &Robot, tau: &[f64], util: &[Option<f64>], strict: bool) -> Result<()> {
    for (i, u) in util.iter().enumerate() {
        let (Some(u), Some(max)) = (u, robot.joints[i].tau_max) else {
            continue;
        };
        if *u > 1.0 {
            let j = &robot.joints[i];
            let message = format!(
                "joint {} ({}) needs {:.4} {unit}, beyond its tau_max of {max} {unit} ({:.1} %)",
                i + 1,
                j.name,
                tau[i].abs(),
                u * 100.0,
                unit = j.kind.effort_unit()
            );
            if strict {
                return Err(Error::input(format!("--strict: {message}")));
            }
            super::warn(&message);
        }
    }
    Ok(())
}
