//! `statics insertion`: peg-in-hole, quasi-static and planar (Whitney 1982): the fit's tilts,
//! two-point contact, the jamming diagram, and an insertion depth by depth.

use super::{OutputArgs, Result, RobotArg};
use clap::Args;
use statics::algo::insertion::{support_from_compliance, Fit, Start, Support};
use statics::input::values;
use statics::model::{AngleUnit, Frame, Workspace};
use statics::report::insertion::{report, steps, Question, SupportSource};
use statics::Error;
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct InsertionArgs {
    /// Peg diameter d, m
    #[arg(long, value_name = "M")]
    peg_diameter: f64,
    /// Hole diameter D, m
    #[arg(long, value_name = "M")]
    hole_diameter: f64,
    /// Coulomb friction coefficient mu at the contacts
    #[arg(long, value_name = "MU")]
    friction: f64,
    /// A tilt (deg): the depth at which a peg so tilted touches both walls, and whether it can wedge
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    tilt: Option<f64>,
    /// A depth of the peg tip's centre below the mouth (m): lambda and the jamming diagram
    #[arg(long, value_name = "M")]
    depth: Option<f64>,
    /// With --depth: the lateral force on the peg (N, toward the wall it meets)
    #[arg(long, value_name = "N", allow_hyphen_values = true, requires_all = ["depth", "insertion_force", "moment"])]
    lateral_force: Option<f64>,
    /// With --depth: the force pushing the peg in (N, > 0)
    #[arg(long, value_name = "N", requires_all = ["depth", "lateral_force", "moment"])]
    insertion_force: Option<f64>,
    /// With --depth: the moment about the peg tip's centre (N m, positive turning the top away from the wall)
    #[arg(long, value_name = "NM", allow_hyphen_values = true, requires_all = ["depth", "lateral_force", "insertion_force"])]
    moment: Option<f64>,
    /// The unloaded peg tip's offset from the hole's axis toward the wall it meets, m
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    initial_offset: Option<f64>,
    /// The unloaded peg's tilt, deg, positive when its top leans toward that wall
    #[arg(long, value_name = "DEG", allow_hyphen_values = true, default_value_t = 0.0)]
    initial_tilt: f64,
    /// The support's lateral stiffness at its compliance centre, N/m
    #[arg(long, value_name = "N/M", requires_all = ["angular_stiffness", "support_distance"], conflicts_with = "robot")]
    lateral_stiffness: Option<f64>,
    /// The support's angular stiffness at its compliance centre, N m/rad
    #[arg(long, value_name = "NM/RAD", requires_all = ["lateral_stiffness", "support_distance"])]
    angular_stiffness: Option<f64>,
    /// Height of the compliance centre above the peg tip on its axis, m
    #[arg(long, value_name = "M", allow_hyphen_values = true, requires_all = ["lateral_stiffness", "angular_stiffness"])]
    support_distance: Option<f64>,
    /// The support from a spatial robot's compliance at the tool point (joint springs and an
    /// `rcc`), tool z the insertion axis
    #[arg(long, value_name = "NAME|FILE", requires = "q")]
    robot: Option<String>,
    /// With --robot: the tool link, body or site of a URDF or MJCF model
    #[arg(long, value_name = "LINK", requires = "robot")]
    tip: Option<String>,
    /// With --robot: the base link or body of a URDF or MJCF model
    #[arg(long, value_name = "LINK", requires = "robot")]
    root: Option<String>,
    /// With --robot: the joint values (degrees, radians with --rad; metres for prismatic joints)
    #[arg(long, value_name = "Q1,Q2,..", allow_hyphen_values = true, requires = "robot")]
    q: Option<String>,
    /// --q in radians
    #[arg(long)]
    rad: bool,
    /// Chamfer width, m: whether it catches the peg
    #[arg(long, value_name = "M")]
    chamfer: Option<f64>,
    /// Depths to insert over, FROM:TO in m (needs --initial-offset and a support)
    #[arg(long, value_name = "FROM:TO")]
    depths: Option<String>,
    /// Points over --depths
    #[arg(long, value_name = "N", default_value_t = 50)]
    points: usize,
    /// Also draw the insertion force against depth and the path of (X, Y) over the jamming
    /// diagram (SVG, or PNG for a .png name); replaced only when drawn whole
    #[arg(long, value_name = "FILE.svg|FILE.png", requires = "depths")]
    plot: Option<PathBuf>,
    /// Exit 1 (and draw nothing) when the peg wedges, jams, misses the chamfer, or the
    /// numbers look mistaken: every warning is an error
    #[arg(long)]
    strict: bool,
    #[command(flatten)]
    output: OutputArgs,
}

fn positive(flag: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(Error::input(format!("{flag}: {v} must be a finite number > 0")).into())
    }
}

fn finite(flag: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::input(format!("{flag}: {v} must be a finite number")).into())
    }
}

/// The support the flags give, if any.
fn support(args: &InsertionArgs) -> Result<Option<(Support, SupportSource)>> {
    if let (Some(kx), Some(kth), Some(lg)) = (
        args.lateral_stiffness,
        args.angular_stiffness,
        args.support_distance,
    ) {
        let s = Support {
            kx: positive("--lateral-stiffness", kx)?,
            kth: positive("--angular-stiffness", kth)?,
            lg: finite("--support-distance", lg)?,
        };
        return Ok(Some((s, SupportSource::Given)));
    }
    let (Some(name), Some(q)) = (&args.robot, &args.q) else {
        return Ok(None);
    };
    let robot = RobotArg {
        robot: name.clone(),
        tip: args.tip.clone(),
        root: args.root.clone(),
    }
    .load()?;
    if robot.planar {
        return Err(Error::input(format!(
            "--robot: {} is planar; the insertion takes its support from a spatial arm's tool x-z plane",
            robot.name
        ))
        .into());
    }
    let unit = if args.rad {
        AngleUnit::Radians
    } else {
        AngleUnit::Degrees
    };
    let (_, internal) = values::joint_values("--q", &robot, q, unit)?;
    let mut ws = Workspace::new(&robot);
    let c = statics::algo::stiffness::compliance6(&robot, &mut ws, &internal, Frame::Tool, [0.0; 3])?;
    let s = support_from_compliance(&c).map_err(|e| Error::input(format!("--robot {}: {e}", robot.name)))?;
    Ok(Some((s, SupportSource::Robot(robot.name.clone(), q.clone()))))
}

/// The question the flags ask.
fn question(args: &InsertionArgs) -> Result<Question> {
    let fit = Fit {
        peg: args.peg_diameter,
        hole: args.hole_diameter,
        mu: args.friction,
    };
    fit.check()?;
    let support = support(args)?;
    let start = match args.initial_offset {
        Some(e) => Some(Start {
            offset: finite("--initial-offset", e)?,
            tilt: finite("--initial-tilt", args.initial_tilt)?.to_radians(),
        }),
        None => None,
    };
    let depths = match &args.depths {
        Some(text) => {
            if support.is_none() || start.is_none() {
                return Err(Error::input(
                    "--depths: an insertion needs --initial-offset and a support (--lateral-stiffness, \
                     --angular-stiffness and --support-distance, or --robot and --q)",
                )
                .into());
            }
            let parts: Vec<&str> = text.split(':').collect();
            let [from, to] = parts[..] else {
                return Err(Error::input(format!("--depths {text}: give FROM:TO in m, e.g. 0:0.02")).into());
            };
            let (from, to) = (
                values::number("--depths", "FROM", from)?,
                values::number("--depths", "TO", to)?,
            );
            if from < 0.0 || to < from {
                return Err(
                    Error::input(format!("--depths {text}: from 0 or more to a larger depth, m")).into(),
                );
            }
            Some((from, to, args.points.max(1)))
        }
        None => None,
    };
    let applied = match (args.lateral_force, args.insertion_force, args.moment) {
        (Some(fx), Some(fz), Some(m)) => Some([
            finite("--lateral-force", fx)?,
            positive("--insertion-force", fz)?,
            finite("--moment", m)?,
        ]),
        _ => None,
    };
    Ok(Question {
        fit,
        tilt: args
            .tilt
            .map(|t| finite("--tilt", t).map(f64::to_radians))
            .transpose()?,
        depth: args.depth.map(|d| positive("--depth", d)).transpose()?,
        applied,
        support,
        start,
        chamfer: args.chamfer.map(|w| finite("--chamfer", w)).transpose()?,
        depths,
    })
}

pub fn run(args: &InsertionArgs) -> Result<String> {
    if let Some(path) = &args.plot {
        super::svg_file::check(path)?;
    }
    let q = question(args)?;
    let r = report(&q, args.output.precision());
    if let (true, Some(first)) = (args.strict, r.warnings.first()) {
        return Err(Error::input(format!("--strict: {first}")).into());
    }
    if let (Some(path), Some(curve)) = (&args.plot, steps(&q)) {
        let svg = statics::report::insertion_plot::render(&q.fit, &curve.steps)?;
        super::svg_file::write(path, svg)?;
    }
    super::emit(&r, args.output.format)
}

/// The report of an insertion question, without its plot (for `statics run`).
pub fn report_of(args: &InsertionArgs) -> Result<statics::report::Report> {
    Ok(report(&question(args)?, args.output.precision()))
}
