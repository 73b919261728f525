//! Run a sweep with the library and consume its rows as they come: the textbook's figure
//! 6.3 (the planar 3R arm pushes along +x while its tool slides along x0), keeping the
//! point where joint 2 works hardest. `cargo run --example sweep_rows`.

use statics::input::pose::{PoseComp, PoseTemplate};
use statics::input::range::SweepRange;
use statics::report::{Format, RowFormat};
use statics::sweep::{Sweep, Swept};
use statics::{builtin, AngleUnit, Frame, IkOptions, Load};
use std::sync::atomic::AtomicBool;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let robot = builtin::load("planar-3r")?;
    let template = PoseTemplate::parse(&robot, Some("y=0,phi=0"), Some(PoseComp::X), AngleUnit::Degrees)?;
    let sweep = Sweep {
        robot: &robot,
        range: SweepRange::parse("x=0.2:1.1:0.05", None)?,
        swept: Swept::Pose {
            comp: PoseComp::X,
            template,
            ik: IkOptions::default(),
        },
        wrench: vec![10.0, 0.0, 0.0],
        frame: Frame::World,
        load: Load::gravity(),
        unit: AngleUnit::Degrees,
        capacity: None,
        polytope: None,
        on_failure: Default::default(),
    };
    let columns = sweep.columns();
    let tau2 = columns.iter().position(|c| c == "tau2").ok_or("no tau2 column")?;
    // Rows arrive as CSV text in order, a block at a time; a program could as well write
    // them to a file or a socket.
    let format = RowFormat::new(Format::Csv, columns, 4);
    let mut hardest = (0.0_f64, 0.0_f64);
    let stop = AtomicBool::new(false);
    let summary = sweep.run(&format, 0, &stop, |block| {
        for row in String::from_utf8_lossy(&block.bytes).lines() {
            let cells: Vec<f64> = row.split(',').filter_map(|c| c.parse().ok()).collect();
            if cells[tau2].abs() > hardest.1.abs() {
                hardest = (cells[0], cells[tau2]);
            }
        }
        Ok(())
    })?;
    println!(
        "{} points; joint 2 works hardest at x = {:.2} m: tau2 = {:.4} N m",
        summary.tally.written, hardest.0, hardest.1
    );
    for w in summary.warnings(&sweep) {
        eprintln!("warning: {w}");
    }
    Ok(())
}
