//! `statics sensor` and `statics sensor-calibrate`: a wrist force/torque sensor (6.4.2).

use super::{FrameArg, JointArgs, OutputArgs, Result, RobotArg};
use clap::Args;
use statics::input::values;
use statics::model::Frame;
use statics::{Error, Query};
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct SensorArgs {
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    joints: JointArgs,
    /// The sensor's reading (fx=..,..,mz=..): the wrench the end-effector exerts on the
    /// sensor, in sensor axes, about the sensor origin; a still end-effector in free air
    /// reads its own weight plus the bias. With --input, the readings are columns fx..mz
    #[arg(
        long,
        value_name = "fx=..,..",
        allow_hyphen_values = true,
        required_unless_present = "input"
    )]
    reading: Option<String>,
    /// With --input: stop with exit 1 at the first row that cannot be computed
    #[arg(long)]
    strict: bool,
    /// Axes of the contact wrench (reported at the tool point)
    #[arg(long, value_enum, default_value_t = FrameArg::World)]
    frame: FrameArg,
    #[command(flatten)]
    output: OutputArgs,
    #[command(flatten)]
    batch_out: super::batch::BatchOutArgs,
}

pub fn run(args: &SensorArgs) -> Result<String> {
    let robot = args.robot.load()?;
    let frame = Frame::from(args.frame);
    if let Some(input) = &args.joints.input {
        if args.reading.is_some() {
            return Err(Error::input(
                "--reading and --input: with --input the readings are the columns fx..mz",
            )
            .into());
        }
        let job = statics::batch::Job::Sensor { frame };
        return super::batch::run_with(
            &super::at_point::AtArg::default().apply(robot)?,
            job,
            input,
            &args.joints,
            &args.output,
            args.strict,
            (&args.batch_out, &args.robot.robot),
        );
    }
    let query = Query::Sensor {
        joints: args.joints.joints(&robot)?,
        reading: values::wrench("--reading", &robot, args.reading.as_deref())?,
        frame,
    };
    super::answer_one(
        &robot,
        &query,
        &args.output.style(args.joints.ik.unit()),
        args.output.format,
        false,
    )
}

#[derive(Debug, Args)]
pub struct CalibrateArgs {
    #[command(flatten)]
    robot: RobotArg,
    /// Readings in free air: a CSV with columns q1..qn (degrees unless --rad, metres for
    /// prismatic joints) and the reading's fx..mz (task components), one row per pose;
    /// poses must turn the sensor to at least three orientations
    #[arg(long, value_name = "FILE.csv")]
    measurements: PathBuf,
    /// Joint values in radians
    #[arg(long)]
    rad: bool,
    /// Also write the robot file back to FILE.yaml with `sensor.load` and `sensor.bias`
    /// replaced by the calibration (the robot must be a YAML file; its comments are not kept)
    #[arg(short = 'o', long = "output", value_name = "FILE.yaml")]
    write: Option<PathBuf>,
    #[command(flatten)]
    output: OutputArgs,
}

/// The robot file's YAML with the sensor's load and bias replaced, written atomically.
fn write_back(
    args: &CalibrateArgs,
    robot: &statics::Robot,
    c: &statics::algo::sensor::Calibration,
    out: &std::path::Path,
) -> Result<()> {
    let source = std::path::Path::new(&args.robot.robot);
    if statics::builtin::source(&args.robot.robot).is_some() || !source.exists() {
        return Err(Error::input(
            "-o: the robot must be a YAML file to write back (a built-in robot has none)",
        )
        .into());
    }
    let text = statics::load::read_text(source)?;
    if statics::load::Format::of(&text) != statics::load::Format::Yaml {
        return Err(Error::input(
            "-o: the robot must be a YAML file (a URDF or MJCF file has no sensor field; wrap it in YAML)",
        )
        .into());
    }
    if out.extension().and_then(|e| e.to_str()) != Some("yaml")
        && out.extension().and_then(|e| e.to_str()) != Some("yml")
    {
        return Err(Error::input(format!(
            "-o {}: writes a YAML robot file (.yaml or .yml)",
            out.display()
        ))
        .into());
    }
    if std::fs::canonicalize(out).ok() == std::fs::canonicalize(source).ok() {
        return Err(Error::input(format!(
            "-o {}: is the robot file itself; write to another file",
            out.display()
        ))
        .into());
    }
    let mut doc: serde_yaml::Value =
        serde_yaml::from_str(&text).map_err(|e| Error::input(format!("{}: {e}", source.display())))?;
    let com = c.com_or(robot.sensor.as_ref().map_or([0.0; 3], |s| s.com.into()));
    let sensor = doc
        .get_mut("sensor")
        .and_then(serde_yaml::Value::as_mapping_mut)
        .ok_or_else(|| Error::input(format!("{}: has no `sensor` mapping to update", source.display())))?;
    let load = serde_yaml::to_value(serde_yaml::Mapping::from_iter([
        ("mass".into(), c.mass.into()),
        ("com".into(), serde_yaml::to_value(com).unwrap_or_default()),
    ]))
    .unwrap_or_default();
    sensor.insert("load".into(), load);
    sensor.insert("bias".into(), serde_yaml::to_value(&c.bias).unwrap_or_default());
    let yaml = serde_yaml::to_string(&doc).map_err(|e| Error::input(format!("cannot write YAML: {e}")))?;
    // The written file must load as a robot before it replaces anything.
    let dir = out.parent().map(std::path::Path::to_path_buf).unwrap_or_default();
    statics::load::yaml::parse_file(&yaml, &out.display().to_string(), Some(&dir), &Default::default())?;
    let file = statics::report::atomic::AtomicFile::create(out)?;
    {
        use std::io::Write;
        let mut w = file.writer()?;
        w.write_all(yaml.as_bytes())
            .and_then(|()| w.flush())
            .map_err(|e| Error::write(out.display().to_string(), e))?;
    }
    file.commit()?;
    Ok(())
}

pub fn calibrate(args: &CalibrateArgs) -> Result<String> {
    let report = calibration(args)?;
    super::emit(&report, args.output.format)
}

/// The calibration's report, written back to the robot file where `-o` asks.
pub fn calibration(args: &CalibrateArgs) -> Result<statics::report::Report> {
    let robot = args.robot.load()?;
    let text = statics::load::read_text(&args.measurements)?;
    let shown = args.measurements.display().to_string();
    let (qs, readings) =
        statics::batch::readings_from_csv(&robot, &text, &shown, super::args::unit(args.rad))?;
    let mut ws = statics::Workspace::new(&robot);
    let c = statics::algo::sensor::calibrate(&robot, &mut ws, &qs, &readings)?;
    if let Some(out) = &args.write {
        write_back(args, &robot, &c, out)?;
    }
    Ok(statics::report::calibration::report(
        &robot,
        &c,
        qs.len(),
        args.write.is_some(),
        args.output.precision(),
    ))
}
