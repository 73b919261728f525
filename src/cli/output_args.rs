//! The arguments that say what loads the arm and how results are written: the wrench, its
//! frame, gravity and payload; the output format and precision.

use super::Result;
use clap::{Args, ValueEnum};
use statics::input::values;
use statics::model::{Frame, Robot};
use statics::report::{Format, Style};
use statics::{AngleUnit, Load};

/// Output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FormatArg {
    /// Aligned table for people
    Table,
    /// One header row and full-precision values
    Csv,
    /// One flat JSON object (a sweep: an array of them)
    Json,
}

impl From<FormatArg> for Format {
    fn from(f: FormatArg) -> Format {
        match f {
            FormatArg::Table => Format::Table,
            FormatArg::Csv => Format::Csv,
            FormatArg::Json => Format::Json,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FrameArg {
    /// Base/world axes
    World,
    /// The tool frame's axes
    Tool,
}

impl From<FrameArg> for Frame {
    fn from(f: FrameArg) -> Frame {
        match f {
            FrameArg::World => Frame::World,
            FrameArg::Tool => Frame::Tool,
        }
    }
}

/// What loads the arm: the tool's wrench, the axes it is given in, gravity and a payload.
#[derive(Debug, Args)]
pub struct LoadingArgs {
    /// Wrench the tool exerts on its environment, as name=value pairs from the robot's task
    /// space (fx fy fz in N, mx my mz in N m about the tool point; a value may carry its
    /// unit: fz=-10N, fz=-0.01kN, mx=2Nm, mx=2N.m); unnamed components are 0
    #[arg(long, value_name = "fx=..,mz=..", allow_hyphen_values = true)]
    pub force: Option<String>,
    /// Axes the wrench is given in
    #[arg(long, value_enum, default_value_t = FrameArg::World)]
    pub frame: FrameArg,
    /// Mass of an object held at the tool point, kg (adds its weight to G)
    #[arg(
        long,
        value_name = "KG",
        allow_hyphen_values = true,
        conflicts_with = "no_gravity"
    )]
    pub payload: Option<String>,
    /// The payload's centre of mass off the tool point, tool axes, m (with --payload; default
    /// the tool point)
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, requires = "payload")]
    pub payload_com: Option<String>,
    /// The tool load from a file of `bodies:` (name, mass, com, optional mount offset `at`),
    /// combined into one mass and centre of mass, instead of --payload
    #[arg(long, value_name = "FILE.yaml", conflicts_with_all = ["payload", "no_gravity"])]
    pub load: Option<std::path::PathBuf>,
    /// Leave out gravity: tau = J^T F only
    #[arg(long)]
    pub no_gravity: bool,
}

/// The payload and its centre of mass: `--payload` and `--payload-com`, or the bodies of
/// `--load FILE` combined (told on stderr, with how many bodies made it).
pub fn payload_of(
    robot: &Robot,
    payload: Option<&str>,
    payload_com: Option<&str>,
    file: Option<&std::path::Path>,
) -> Result<(f64, [f64; 3])> {
    let Some(file) = file else {
        let mass = values::payload(payload)?;
        return Ok((
            mass,
            values::payload_com("--payload-com", robot, payload_com, mass)?,
        ));
    };
    let bodies = statics::load::tool_load::read(file)?;
    let (mass, com) = statics::algo::tool_load::combined(&bodies);
    let names: Vec<&str> = bodies.iter().map(|b| b.name.as_str()).collect();
    let made = match bodies.len() {
        1 => format!("one body, {}", names[0]),
        n => format!("{n} bodies combined: {}", names.join(", ")),
    };
    let shown: Vec<String> = com.iter().map(|v| statics::output::tidy(*v)).collect();
    eprintln!(
        "note: --load {}: {} kg centred at ({}) m from the tool point, tool axes ({made})",
        file.display(),
        statics::output::tidy(mass),
        shown.join(", ")
    );
    Ok((mass, com))
}

impl LoadingArgs {
    /// The wrench in the robot's task-space order.
    pub fn wrench(&self, robot: &Robot) -> Result<Vec<f64>> {
        Ok(values::wrench("--force", robot, self.force.as_deref())?)
    }

    /// Gravity and payload.
    pub fn load(&self, robot: &statics::Robot) -> Result<Load> {
        let (payload, payload_com) = payload_of(
            robot,
            self.payload.as_deref(),
            self.payload_com.as_deref(),
            self.load.as_deref(),
        )?;
        Ok(Load {
            gravity: gravity(self.no_gravity),
            payload,
            payload_com,
        })
    }
}

#[derive(Debug, Args)]
pub struct OutputArgs {
    /// Output format
    #[arg(long, value_enum, default_value_t = FormatArg::Table)]
    pub format: FormatArg,
    /// Decimals shown in tables (csv and json always carry full precision)
    #[arg(long, default_value_t = 4, value_name = "N", value_parser = clap::value_parser!(u8).range(0..=15))]
    pub precision: u8,
}

impl OutputArgs {
    pub fn precision(&self) -> usize {
        usize::from(self.precision)
    }

    /// How reports show numbers, with joint values in `unit`.
    pub fn style(&self, unit: AngleUnit) -> Style {
        Style {
            precision: self.precision(),
            unit,
            ..Style::default()
        }
    }
}

/// Gravity on, or off with `--no-gravity`.
pub fn gravity(off: bool) -> statics::Gravity {
    if off {
        statics::Gravity::Off
    } else {
        statics::Gravity::On
    }
}
