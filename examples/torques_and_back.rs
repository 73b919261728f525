//! Load a built-in robot, compute the joint torques for a tool wrench, and get the wrench
//! back from those torques: `cargo run --example torques_and_back`.

use statics::{builtin, AngleUnit, Answer, Evaluator, Frame, Gravity, Inversion, Joints, Load, Query};

fn main() -> Result<(), statics::Error> {
    // The vertical 2R arm of the textbook's example 6.2, at (60, -90) degrees.
    let robot = builtin::load("vertical-2r")?;
    let at = Joints::given(&robot, vec![60.0, -90.0], AngleUnit::Degrees)?;
    let mut eval = Evaluator::new(&robot);

    // tau = J^T F + G(q): the tool pushes down on a scale with 20 N while holding the arm up.
    let push = vec![0.0, -20.0];
    let query = Query::Torques {
        joints: at.clone(),
        wrench: push.clone(),
        frame: Frame::World,
        load: Load::gravity(),
        currents: false,
    };
    let Answer::Torques(t) = eval.answer(&query)? else {
        unreachable!("a torques query has a torques answer")
    };
    println!("tau = {:.4?} N m, of which gravity {:.4?} N m", t.tau, t.gravity);

    // F = J^-T (tau - G(q)): the same torques give back the push.
    let back = Query::Wrench {
        joints: at,
        tau: t.tau.clone(),
        frame: Frame::World,
        gravity: Gravity::On,
        inversion: Inversion::Exact,
        bands: None,
    };
    let Answer::Wrench(w) = eval.answer(&back)? else {
        unreachable!("a wrench query has a wrench answer")
    };
    println!(
        "F = {:.4?} N (condition number {:.2})",
        w.solution.x.as_slice(),
        w.solution.condition
    );
    for (got, want) in w.solution.x.iter().zip(&push) {
        assert!(
            (got - want).abs() < 1e-9,
            "the wrench comes back: {got} vs {want}"
        );
    }
    Ok(())
}
