//! `statics estimate-mass`: weigh a held object from measured joint torques, at one pose or
//! by least squares over several (repeated --q/--tau, or a CSV of measurements).

use super::wrench::{report_solution, wrench_rows};
use super::{render, tuple, warn, ElbowArg, Format, OutputArgs, RobotArg};
use crate::report::{json_number, number, table, Record};
use clap::{ArgAction, Args};
use statics::algo::ik::{self, Elbow, IkOptions, IkWorkspace};
use statics::algo::weighing::{weigh, Measurement, Weighing};
use statics::input::{pose::PoseTemplate, values};
use statics::model::{Robot, Workspace};
use statics::{Error, Result};
use std::path::PathBuf;

/// Forces pointing further than this from straight up suggest contact or a model error.
const SUSPICIOUS_ANGLE_DEG: f64 = 10.0;

#[derive(Debug, Args)]
pub struct MassArgs {
    /// With --input: stop with exit 1 at the first row that cannot be computed
    #[arg(long)]
    strict: bool,
    #[command(flatten)]
    robot: RobotArg,
    /// Joint values of a measurement (repeat with --tau for several poses); degrees for
    /// revolute joints (radians with --rad), metres for prismatic ones
    #[arg(long, value_name = "Q1,Q2,..", allow_hyphen_values = true, action = ArgAction::Append)]
    q: Vec<String>,
    /// Tool pose of a measurement instead of --q (repeatable; see `statics torques --help`)
    #[arg(long, value_name = "x=..,y=..,..", allow_hyphen_values = true, action = ArgAction::Append, conflicts_with = "q")]
    pose: Vec<String>,
    /// Measured joint efforts while holding the object still, one --tau per --q/--pose:
    /// N m (revolute), N (prismatic)
    #[arg(long, value_name = "T1,T2,..", allow_hyphen_values = true, action = ArgAction::Append)]
    tau: Vec<String>,
    /// A CSV of measurements with a header naming columns q1..qn and tau1..taun (others are
    /// ignored), one row per pose, instead of --q/--tau
    #[arg(long, value_name = "FILE.csv", conflicts_with_all = ["q", "pose", "tau"])]
    measurements: Option<PathBuf>,
    /// Batch mode: weigh each row of a CSV file ('-' reads stdin) separately (see `statics
    /// torques --help`); columns q1..qn (or pose columns) and tau1..taun, unless --q or --tau
    /// gives them for every row
    #[arg(long, value_name = "FILE|-", conflicts_with_all = ["measurements", "com"])]
    input: Option<String>,
    /// Also estimate the object's centre of mass offset from the tool point (tool axes);
    /// needs moments in the task space and several tool orientations
    #[arg(long)]
    com: bool,
    /// Use the pseudo-inverse where J^T is not square or is singular (see `statics wrench`)
    #[arg(long)]
    pinv: bool,
    /// Elbow branch for --pose on planar arms
    #[arg(long, value_enum, default_value_t = ElbowArg::Up)]
    elbow: ElbowArg,
    /// Read revolute joint values (and pose angles) in radians instead of degrees
    #[arg(long)]
    rad: bool,
    #[command(flatten)]
    output: OutputArgs,
}

fn efforts(robot: &Robot, text: &str) -> Result<Vec<f64>> {
    let v = values::numbers("--tau", text)?;
    values::per_joint("--tau", robot, &v, "joint efforts")?;
    Ok(v)
}

/// Measurements from a CSV file: columns q1..qn and tau1..taun by name.
fn read_csv(robot: &Robot, path: &std::path::Path, rad: bool) -> Result<Vec<Measurement>> {
    let shown = path.display().to_string();
    let text = statics::load::read_text(path)?;
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let header = reader
        .headers()
        .map_err(|e| Error::input(format!("{shown}: {e}")))?
        .clone();
    let n = robot.dof();
    let column = |name: &str| {
        header.iter().position(|h| h == name).ok_or_else(|| {
            Error::input(format!(
                "{shown}: no column '{name}' (the header needs q1..q{n} and tau1..tau{n})"
            ))
        })
    };
    let qcols: Vec<usize> = (1..=n).map(|i| column(&format!("q{i}"))).collect::<Result<_>>()?;
    let tcols: Vec<usize> = (1..=n)
        .map(|i| column(&format!("tau{i}")))
        .collect::<Result<_>>()?;
    let mut out = Vec::new();
    for (k, record) in reader.records().enumerate() {
        let line = k + 2;
        let record = record.map_err(|e| Error::input(format!("{shown}:{line}: {e}")))?;
        let cell = |c: usize, name: String| -> Result<f64> {
            let text = record.get(c).unwrap_or("");
            values::number(&format!("{shown}:{line}"), &name, text)
        };
        let user_q: Vec<f64> = qcols
            .iter()
            .enumerate()
            .map(|(i, c)| cell(*c, format!("q{}", i + 1)))
            .collect::<Result<_>>()?;
        let tau: Vec<f64> = tcols
            .iter()
            .enumerate()
            .map(|(i, c)| cell(*c, format!("tau{}", i + 1)))
            .collect::<Result<_>>()?;
        out.push(Measurement {
            q: values::joints_to_internal(robot, &user_q, rad),
            tau,
        });
    }
    if out.is_empty() {
        return Err(Error::input(format!(
            "{shown}: the file holds a header but no measurements"
        )));
    }
    Ok(out)
}

fn measurements(args: &MassArgs, robot: &Robot) -> Result<Vec<Measurement>> {
    if let Some(path) = &args.measurements {
        return read_csv(robot, path, args.rad);
    }
    let poses = args.q.len() + args.pose.len();
    if poses == 0 {
        return Err(Error::input(
            "give --q (or --pose) and --tau for each measurement, or --measurements FILE.csv",
        ));
    }
    if args.tau.len() != poses {
        return Err(Error::input(format!(
            "{poses} pose{} but {} --tau: give one --tau per --q or --pose, in the same order",
            if poses == 1 { "" } else { "s" },
            args.tau.len()
        )));
    }
    let mut out = Vec::with_capacity(poses);
    let mut ws = Workspace::new(robot);
    let mut iws = IkWorkspace::new(robot);
    let opts = IkOptions {
        elbow: match args.elbow {
            ElbowArg::Up => Elbow::Up,
            ElbowArg::Down => Elbow::Down,
        },
        ..IkOptions::default()
    };
    for (k, tau) in args.tau.iter().enumerate() {
        let q = match args.q.get(k) {
            Some(text) => values::joint_values("--q", robot, text, args.rad)?.1,
            None => {
                let template = PoseTemplate::parse(robot, Some(&args.pose[k]), None, args.rad)?;
                let mut q = vec![0.0; robot.dof()];
                ik::solve(robot, &mut ws, &mut iws, &template.target(None), &opts, &mut q)?;
                q
            }
        };
        out.push(Measurement {
            q,
            tau: efforts(robot, tau)?,
        });
    }
    Ok(out)
}

fn warn_suspicious(w: &Weighing) {
    for (k, m) in w.measurements.iter().enumerate() {
        if let Some(a) = m
            .angle_off_gravity
            .map(f64::to_degrees)
            .filter(|a| *a > SUSPICIOUS_ANGLE_DEG)
        {
            warn(&format!(
                "measurement {}: the force points {a:.1} deg off the upward direction: contact with \
                 something, or a robot model that does not match the arm",
                k + 1
            ));
        }
    }
}

pub fn run(args: &MassArgs) -> Result<String> {
    let robot = args.robot.load()?;
    if let Some(input) = &args.input {
        if args.q.len() > 1 || args.tau.len() > 1 || args.pose.len() > 1 {
            return Err(Error::input(
                "--input takes at most one --q (or --pose) and one --tau, applied to every row",
            ));
        }
        let opts = IkOptions {
            elbow: match args.elbow {
                ElbowArg::Up => Elbow::Up,
                ElbowArg::Down => Elbow::Down,
            },
            ..IkOptions::default()
        };
        let fixed = match (args.q.first(), args.pose.first()) {
            (Some(text), _) => Some(values::joint_values("--q", &robot, text, args.rad)?.1),
            (None, Some(text)) => {
                let template = PoseTemplate::parse(&robot, Some(text), None, args.rad)?;
                let mut q = vec![0.0; robot.dof()];
                let mut ws = Workspace::new(&robot);
                ik::solve(
                    &robot,
                    &mut ws,
                    &mut IkWorkspace::new(&robot),
                    &template.target(None),
                    &opts,
                    &mut q,
                )?;
                Some(q)
            }
            (None, None) => None,
        };
        let tau = args.tau.first().map(|t| efforts(&robot, t)).transpose()?;
        let job = super::batch::Job::Mass { tau, pinv: args.pinv };
        return super::batch::run(
            &robot,
            &job,
            input,
            args.rad,
            opts,
            fixed,
            args.output.batch_format(),
            args.strict,
        );
    }
    let ms = measurements(args, &robot)?;
    let mut ws = Workspace::new(&robot);
    let w = weigh(&robot, &mut ws, &ms, args.com, args.pinv)?;
    for m in &w.measurements {
        report_solution(&m.wrench);
    }
    if w.mass < 0.0 {
        warn(&format!(
            "the estimated mass is negative ({:.4} kg): the tool is pushed up by something other \
             than a held object, or the robot model does not match the arm",
            w.mass
        ));
    }
    warn_suspicious(&w);
    let p = args.output.precision();
    if ms.len() == 1 && !args.com {
        let mut record = Record::new();
        record.push("mass", w.mass);
        let t = wrench_rows(&robot, w.measurements[0].wrench.x.as_slice(), &mut record, p);
        let q_user = values::joints_to_user(&robot, &ms[0].q, args.rad);
        return render(&record, args.output.format, || {
            format!(
                "Object held by {} at q = {}, from tau = {}\nmass: {} kg\n\nWrench the tool exerts to hold it (world frame):\n\n{t}\n",
                robot.name,
                tuple(&q_user, p),
                tuple(&ms[0].tau, p),
                table::fixed(w.mass, p)
            )
        });
    }
    several(&robot, &w, args.output.format, p)
}

/// The report for several measurements (or a centre-of-mass fit).
fn several(robot: &Robot, w: &Weighing, format: Format, p: usize) -> Result<String> {
    if !w.mass.is_finite() {
        return Err(Error::input(
            "the mass is not finite for these measurements; nothing printed",
        ));
    }
    let comps = robot.task_space.components();
    let angle = |m: &statics::algo::weighing::PerMeasurement| m.angle_off_gravity.map(f64::to_degrees);
    let com_names = ["com_x", "com_y", "com_z"];
    Ok(match format {
        Format::Json => {
            let mut obj = serde_json::Map::new();
            obj.insert("mass".into(), json_number(w.mass));
            obj.insert(
                "mass_std_error".into(),
                w.mass_std_error.map_or(serde_json::Value::Null, json_number),
            );
            obj.insert(
                "residual_std_error".into(),
                w.residual_std_error.map_or(serde_json::Value::Null, json_number),
            );
            if let Some(c) = w.com {
                for (name, v) in com_names.iter().zip(c.iter()) {
                    obj.insert((*name).into(), json_number(*v));
                }
            }
            let list: Vec<serde_json::Value> = w
                .measurements
                .iter()
                .map(|m| {
                    let mut o = serde_json::Map::new();
                    for (c, v) in comps.iter().zip(m.wrench.x.iter()) {
                        o.insert(c.wrench_name().into(), json_number(*v + 0.0));
                    }
                    o.insert(
                        "angle_off_gravity".into(),
                        angle(m).map_or(serde_json::Value::Null, json_number),
                    );
                    serde_json::Value::Object(o)
                })
                .collect();
            obj.insert("measurements".into(), serde_json::Value::Array(list));
            format!("{}\n", serde_json::Value::Object(obj))
        }
        Format::Csv => {
            let mut head = vec!["measurement".to_string(), "mass".into(), "mass_std_error".into()];
            head.extend(comps.iter().map(|c| c.wrench_name().to_string()));
            head.push("angle_off_gravity".into());
            let mut out = format!("{}\n", head.join(","));
            let opt = |v: Option<f64>| v.map(number).unwrap_or_default();
            for (k, m) in w.measurements.iter().enumerate() {
                let f: Vec<String> = m.wrench.x.iter().map(|v| number(*v + 0.0)).collect();
                out.push_str(&format!(
                    "{},{},{},{},{}\n",
                    k + 1,
                    number(w.mass),
                    opt(w.mass_std_error),
                    f.join(","),
                    opt(angle(m))
                ));
            }
            out
        }
        Format::Table => {
            let mut head: Vec<String> = vec!["measurement".into()];
            head.extend(
                comps
                    .iter()
                    .map(|c| format!("{} ({})", c.wrench_name(), c.wrench_unit())),
            );
            head.push("off vertical (deg)".into());
            let refs: Vec<&str> = head.iter().map(String::as_str).collect();
            let mut t = table::new(&refs, 1);
            for (k, m) in w.measurements.iter().enumerate() {
                let mut row = vec![format!("{}", k + 1)];
                row.extend(m.wrench.x.iter().map(|v| table::fixed(*v, p)));
                row.push(angle(m).map_or("-".into(), |a| table::fixed(a, 2)));
                t.add_row(row);
            }
            let se = w
                .mass_std_error
                .map_or("(no redundancy to estimate it)".to_string(), |s| {
                    format!("+- {} kg (standard error)", table::fixed(s, p))
                });
            let unit = if w.com.is_some() { "N and N m" } else { "N" };
            let rse = w.residual_std_error.map_or(String::new(), |s| {
                format!(
                    "\nresidual standard error of the fitted wrench components: {} {unit}",
                    table::compact(s)
                )
            });
            let com = w.com.map_or(String::new(), |c| {
                format!(
                    "\ncentre of mass from the tool point (tool axes): [{}, {}, {}] m",
                    table::fixed(c.x, p),
                    table::fixed(c.y, p),
                    table::fixed(c.z, p)
                )
            });
            format!(
                "Object held by {}, least squares over {} measurements\nmass: {} kg {se}{rse}{com}\n\nWrench the tool exerts in each (world frame):\n\n{t}\n",
                robot.name,
                w.measurements.len(),
                table::fixed(w.mass, p)
            )
        }
    })
}
