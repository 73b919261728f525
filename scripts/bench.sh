#!/usr/bin/env bash
# Whole-process benchmarks of statics, against a floor program (the same rows written with
# the same formatter and nothing else) and, when numpy is there, a vectorised numpy peer.
# Uses hyperfine when installed (apt-get install hyperfine), else /usr/bin/time.
# usage: scripts/bench.sh            (from the project root; builds the release binaries)
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
cargo build --release --quiet --example floor
S=target/release/statics
FLOOR=target/release/examples/floor
OUT=${TMPDIR:-/tmp}/statics-bench
mkdir -p "$OUT"

SWEEP3R="$S sweep --robot planar-3r --vary x=0.2:1.1 --points 1000000 --pose y=0,phi=0 --force fy=10 --format csv"
SWEEP560="$S sweep --robot puma560 --vary q2=-45:225 --points 100000 --q 10,0,-90,20,30,40 --force fx=5,fz=-20 --format csv"
QUERY="$S torques --robot puma560 --q 10,20,-90,20,30,40 --force fz=-20 --format json"

peak_rss() { /usr/bin/time -f "%M" "$@" 2>&1 >/dev/null | tail -n 1; }

if command -v hyperfine >/dev/null 2>&1; then
  hyperfine --warmup 2 --runs 10 -N \
    "$FLOOR 1000000" \
    "$SWEEP3R" \
    "$SWEEP560" \
    "$QUERY" \
    --export-markdown "$OUT/hyperfine.md"
  hyperfine --warmup 1 --runs 5 \
    "$FLOOR 1000000 > $OUT/floor.csv" \
    "$SWEEP3R -o $OUT/sweep.csv"
else
  for cmd in "$FLOOR 1000000" "$SWEEP3R" "$SWEEP560" "$QUERY"; do
    /usr/bin/time -f "%e s  %M kB  $cmd" $cmd > /dev/null
  done
fi

# Loading a large URDF against a built-in robot: robots/ur5.urdf padded to about 200 kB with
# the visual, collision and gazebo blocks that vendor descriptions carry.
BIG_URDF="$OUT/ur5-big.urdf"
python3 - "$BIG_URDF" <<'PY'
import sys
text = open("robots/ur5.urdf").read()
blocks = []
while sum(map(len, blocks)) < 100_000:
    k = len(blocks)
    blocks.append(
        f'  <gazebo reference="base_link"><material>Gazebo/Grey</material>'
        f'<plugin name="p{k}" filename="libp.so"><rate>100</rate></plugin></gazebo>\n'
        f'  <!-- visual and collision meshes, {k} -->\n'
        f'  <material name="m{k}"><color rgba="0.7 0.7 0.7 1"/></material>\n'
    )
visual = (
    '<visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://ur/base.dae"/>'
    '</geometry><material name="grey"/></visual><collision><geometry><cylinder radius="0.1" length="0.2"/>'
    '</geometry></collision>\n'
)
text = text.replace('<link name="shoulder_link">', '<link name="shoulder_link">\n' + visual * (100_000 // len(visual)), 1)
text = text.replace("</robot>", "".join(blocks) + "</robot>")
open(sys.argv[1], "w").write(text)
PY
if command -v hyperfine >/dev/null 2>&1; then
  hyperfine --warmup 10 --runs 100 -N \
    "$S torques --robot puma560 --q 0,0,0,0,0,0" \
    "$S torques --robot $BIG_URDF --q 0,0,0,0,0,0"
fi

echo "peak RSS of the planar-3r sweep (kB), 1e5 / 1e6 / 1e7 points:"
for n in 100000 1000000 10000000; do
  printf '  %s points: %s kB\n' "$n" "$(peak_rss $S sweep --robot planar-3r --vary x=0.2:1.1 --points $n --pose y=0,phi=0 --force fy=10 --format csv)"
done

if python3 -c "import numpy" 2>/dev/null; then
  t_np=$( { /usr/bin/time -f "%e" python3 scripts/numpy_sweep.py 1000000 "$OUT/numpy.csv" >/dev/null; } 2>&1 | tail -n 1)
  t_st=$( { /usr/bin/time -f "%e" $SWEEP3R -o "$OUT/statics.csv" >/dev/null; } 2>&1 | tail -n 1)
  echo "numpy peer: ${t_np} s, statics: ${t_st} s, ratio: $(python3 -c "print(f'{$t_np / max($t_st, 1e-9):.1f}x')")"
else
  echo "numpy not installed: skipping the numpy peer (pip install numpy)"
fi
