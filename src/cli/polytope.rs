//! `statics polytope`: every wrench of 2 or 3 components the tool can exert with each joint
//! within its effort limit, gravity held; its faces by joint, and a picture.

use super::{FrameArg, JointArgs, OutputArgs, Result, RobotArg};
use clap::Args;
use statics::input::values;
use statics::model::Frame;
use statics::{Answer, Evaluator, Load, Query};
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct PolytopeArgs {
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    joints: JointArgs,
    /// 2 or 3 wrench components of the task space, the others held at zero [default: the
    /// force components: fx,fy (planar) or fx,fy,fz]
    #[arg(long, value_name = "fx,fy,..")]
    components: Option<String>,
    /// Axes the wrenches are given in
    #[arg(long, value_enum, default_value_t = FrameArg::World)]
    frame: FrameArg,
    /// Mass held at the tool point meanwhile, kg
    #[arg(
        long,
        value_name = "KG",
        allow_hyphen_values = true,
        conflicts_with = "no_gravity"
    )]
    payload: Option<String>,
    /// The payload's centre of mass off the tool point, tool axes, m (with --payload)
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, requires = "payload")]
    payload_com: Option<String>,
    /// The tool load from a file of `bodies:` (see `statics load-check`), instead of --payload
    #[arg(long, value_name = "FILE.yaml", conflicts_with_all = ["payload", "no_gravity"])]
    load: Option<PathBuf>,
    /// Leave out gravity: the limits bound J^T F alone
    #[arg(long)]
    no_gravity: bool,
    /// Exit 1 instead of warning (gravity alone past a joint's limit, a joint outside its range)
    #[arg(long)]
    strict: bool,
    /// Also draw the polytope (SVG, or PNG for a .png name): the polygon, or three projections of the polyhedron, with
    /// the inscribed circle and the limit-scaled ellipsoid; replaced only when drawn whole
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    plot: Option<PathBuf>,
    #[command(flatten)]
    at: super::at_point::AtArg,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: &PolytopeArgs) -> Result<String> {
    args.joints.no_batch("polytope")?;
    if let Some(path) = &args.plot {
        super::svg_file::check(path)?;
    }
    let robot = args.robot.load()?;
    let components = values::polytope_components("--components", &robot, args.components.as_deref())?;
    statics::algo::capacity::effort_limits_for(&robot, "the force polytope needs")?;
    let (payload, payload_com) = super::output_args::payload_of(
        &robot,
        args.payload.as_deref(),
        args.payload_com.as_deref(),
        args.load.as_deref(),
    )?;
    let load = Load {
        gravity: super::gravity(args.no_gravity),
        payload,
        payload_com,
    };
    let joints = args.joints.joints(&robot)?;
    let at = args.at.apply(robot)?;
    let robot = at.robot.clone();
    let query = Query::Polytope {
        joints: at.joints(joints)?,
        components,
        frame: Frame::from(args.frame),
        load: at.load(load),
    };
    let style = args.output.style(args.joints.ik.unit());
    let answer = Evaluator::new(&robot).answer(&query)?;
    let report = statics::report::report(&robot, &query, &answer, &style)?;
    if let (Some(path), Answer::Polytope(a)) = (&args.plot, &answer) {
        if !args.strict || report.warnings.is_empty() {
            let names: Vec<String> = a
                .polytope
                .components
                .iter()
                .map(|c| format!("{} ({})", c.wrench_name(), c.wrench_unit()))
                .collect();
            let title = format!(
                "Force polytope of {} at q = {} ({} frame)",
                robot.name,
                statics::report::text::tuple(&a.at.shown, style.precision),
                Frame::from(args.frame)
            );
            let svg = statics::report::polytope_plot::render(&a.polytope, &title, &names)?;
            super::svg_file::write(path, svg)?;
        }
    }
    super::emit_strict(&report, args.output.format, args.strict)
}
