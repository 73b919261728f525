//! The text after the options in `--help` and the manual pages: examples that paste as
//! they are (lines end in `\` where a command goes on), conventions, exit codes.

pub(super) const EXAMPLES: &str = concat!(
    "\
Examples (a line ending in \\ goes on below; paste both):
  statics torques --robot planar-3r --q 61.9974,-105.0701,-46.9273 \\
      --force fy=-10
  statics torques --robot planar-3r --q 61.9974,-105.0701,-46.9273 \\
      --frame tool --force fx=10
  statics torques --robot planar-3r --pose x=0.6,y=0,phi=-90 --force fy=-10
  statics estimate-mass --robot vertical-2r --q 60,-90 --tau 616,204
  statics ik --robot puma560 --pose x=0.5,y=0.2,z=0.3,roll=0,pitch=90,yaw=0
  statics jacobian --robot puma560 --q 0,45,-90,0,30,0 --format json
  statics robots                 (list the built-in robots)

Conventions: F is the wrench the tool exerts on its environment (forces in N, then moments in
N m about the tool point), in world axes or, with --frame tool, in the tool frame's axes.
Angles are in degrees (--rad for radians); prismatic joint values are in metres.
",
    exit_codes!()
);

pub(super) const SWEEP_EXAMPLES: &str = concat!(
    "\
Examples (figures 6.2 and 6.3: the tool slides along x0, pointing along +x;
a line ending in \\ goes on below):
  statics sweep --robot planar-3r --vary x=0.2:1.1:0.01 --pose y=0,phi=0 \\
      --force fy=10 --plot fig6-2.svg
  statics sweep --robot planar-3r --vary x=0.2:1.1:0.01 --pose y=0,phi=0 \\
      --force fx=10 --format csv -o fig6-3.csv
  statics sweep --robot puma560 --vary q2=-45:225:1 --q 0,0,-90,0,0,0 \\
      --format csv

Rows: the swept variable, q1..qn, tau1..taun, g1..gn (the units of `statics torques`).
Points that cannot be solved are skipped and counted on stderr (--strict: exit 1 instead).
-o FILE and --plot FILE are replaced only when the whole sweep succeeds.
",
    exit_codes!()
);
