#!/usr/bin/env bash
# Whole-process benchmarks of statics: every ratio of docs/performance.md's command-line table, from one run:
# the numerical-IK sweep on every core against one thread, batch mode and the figure 6.2
# sweep against the two-core floors of scripts/floor.rs, peak memory for short and long
# runs, a large URDF against a built-in robot and, when numpy is there, a numpy peer.
# Needs hyperfine (apt-get install hyperfine) and python3. Kernels: cargo bench --bench kernels.
# usage: scripts/bench.sh            (from the project root; builds the release binaries)
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
cargo build --release --quiet --example floor
S=target/release/statics
FLOOR=target/release/examples/floor
OUT=${TMPDIR:-/tmp}/statics-bench
mkdir -p "$OUT"
command -v hyperfine >/dev/null 2>&1 || { echo "bench.sh needs hyperfine (apt-get install hyperfine)"; exit 1; }

SWEEP3R="$S sweep --robot planar-3r --vary x=0.2:1.1 --points 1000000 --pose y=0,phi=0 --force fy=10 --format csv"
IKSWEEP="$S sweep --robot puma560 --vary x=0.3:0.6 --points 100000 --pose y=0.2,z=0.3,roll=0,pitch=90,yaw=0 --force fz=-20 --format csv"
BATCH="$S torques --robot puma560 --force fz=-20 --format csv --input $OUT/q1e6.csv"
QUERY="$S torques --robot puma560 --q 10,20,-90,20,30,40 --force fz=-20 --format json"

# 1e6 rows of puma560 joint values (degrees), the same every run.
python3 - "$OUT" <<'PY'
import random, sys
random.seed(1)
for n, name in [(100_000, "q1e5.csv"), (1_000_000, "q1e6.csv")]:
    with open(f"{sys.argv[1]}/{name}", "w") as f:
        f.write("q1,q2,q3,q4,q5,q6\n")
        for _ in range(n):
            f.write(",".join(f"{random.uniform(-90, 90):.4f}" for _ in range(6)) + "\n")
PY

peak_rss() { /usr/bin/time -f "%M" "$@" 2>&1 >/dev/null | tail -n 1; }

# Each pair of commands run alternately, 15 times each after 2 warm-ups, through the shell:
# the median wall and CPU (user + sys) seconds of each, into $OUT/NAME.json. Alternating
# keeps a slow minute of this noisy shared machine from landing on one side only.
measure() {
  local name=$1
  python3 - "$OUT/$name.json" "$2" "$3" <<'PY'
import json, resource, statistics, subprocess, sys, time
out, commands = sys.argv[1], sys.argv[2:]
wall, cpu = [[] for _ in commands], [[] for _ in commands]
for k in range(17):
    for i, c in enumerate(commands):
        r0, t0 = resource.getrusage(resource.RUSAGE_CHILDREN), time.perf_counter()
        subprocess.run(c, shell=True, stdout=subprocess.DEVNULL, check=True)
        t1, r1 = time.perf_counter(), resource.getrusage(resource.RUSAGE_CHILDREN)
        if k >= 2:
            wall[i].append(t1 - t0)
            cpu[i].append(r1.ru_utime + r1.ru_stime - r0.ru_utime - r0.ru_stime)
json.dump([{"wall": statistics.median(w), "cpu": statistics.median(c)} for w, c in zip(wall, cpu)], open(out, "w"))
PY
}

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(date -u +%F)"
echo "commands (S = target/release/statics, FLOOR = target/release/examples/floor, \$OUT = the generated inputs):"
for c in "$IKSWEEP" "$BATCH" "$SWEEP3R" "$FLOOR batch $OUT/q1e6.csv 6" "$FLOOR sweep 1000000" "$QUERY"; do
  c=${c//$FLOOR/FLOOR}; c=${c//$S/S}; echo "  ${c//$OUT/\$OUT}"
done
echo "  (the IK sweep also with RAYON_NUM_THREADS=1; the figure 6.2 sweep and its floor to /dev/null, then to a file with -o and >)"
measure ik "RAYON_NUM_THREADS=1 $IKSWEEP" "$IKSWEEP"
measure batch "$FLOOR batch $OUT/q1e6.csv 6" "$BATCH"
measure sweep_null "$FLOOR sweep 1000000" "$SWEEP3R"
measure sweep_file "$FLOOR sweep 1000000 > $OUT/floor.csv" "$SWEEP3R -o $OUT/sweep.csv"
hyperfine --warmup 2 --runs 10 -N --export-json "$OUT/query.json" "$QUERY" >/dev/null

python3 - "$OUT" <<'PY'
import json, sys
out = sys.argv[1]
def runs(name):
    return json.load(open(f"{out}/{name}.json"))
def line(label, a, b, target, higher_is_better=False):
    ratio = a / b
    ok = ratio >= target if higher_is_better else ratio <= target
    sign = ">=" if higher_is_better else "<="
    print(f"  {label:58s} {ratio:5.2f}x (target {sign} {target}x: {'ok' if ok else 'MISSED'})")
ik = runs("ik")
print("ratios (medians of 15 alternating runs):")
print(f"  numerical-IK sweep, 1e5 puma560 points: 1 thread {ik[0]['wall']*1e3:.0f} ms, every core {ik[1]['wall']*1e3:.0f} ms")
line("  speed-up on every core over one thread", ik[0]["wall"], ik[1]["wall"], 1.7, True)
b = runs("batch")
print(f"  batch, 1e6 puma560 torque rows: floor {b[0]['wall']*1e3:.0f} ms, statics {b[1]['wall']*1e3:.0f} ms")
line("  statics / floor, wall", b[1]["wall"], b[0]["wall"], 1.5)
for name, where in [("sweep_null", "/dev/null"), ("sweep_file", "a file")]:
    r = runs(name)
    print(f"  figure 6.2 sweep, 1e6 points to {where}: floor {r[0]['wall']*1e3:.0f} ms, statics {r[1]['wall']*1e3:.0f} ms")
    line("  statics / floor, wall", r[1]["wall"], r[0]["wall"], 1.15)
    line("  statics / floor, CPU (user + sys)", r[1]["cpu"], r[0]["cpu"], 1.15)
q = json.load(open(f"{out}/query.json"))["results"][0]
print(f"  one query (puma560 torques, JSON): {q['mean']*1e3:.2f} ms")
PY

echo "peak RSS (kB):"
for n in 100000 10000000; do
  printf '  planar-3r sweep, %s points: %s\n' "$n" "$(peak_rss $S sweep --robot planar-3r --vary x=0.2:1.1 --points $n --pose y=0,phi=0 --force fy=10 --format csv)"
done
for f in q1e5 q1e6; do
  printf '  puma560 batch, %s rows: %s\n' "$f" "$(peak_rss $S torques --robot puma560 --force fz=-20 --format csv --input $OUT/$f.csv)"
done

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
hyperfine --warmup 10 --runs 100 -N \
  "$S torques --robot puma560 --q 0,0,0,0,0,0" \
  "$S torques --robot $BIG_URDF --q 0,0,0,0,0,0" | grep -E "Time|faster|Benchmark"

if python3 -c "import numpy" 2>/dev/null; then
  t_np=$( { /usr/bin/time -f "%e" python3 scripts/numpy_sweep.py 1000000 "$OUT/numpy.csv" >/dev/null; } 2>&1 | tail -n 1)
  t_st=$( { /usr/bin/time -f "%e" $SWEEP3R -o "$OUT/statics.csv" >/dev/null; } 2>&1 | tail -n 1)
  echo "numpy peer: ${t_np} s, statics: ${t_st} s, ratio: $(python3 -c "print(f'{$t_np / max($t_st, 1e-9):.1f}x')")"
else
  echo "numpy not installed: skipping the numpy peer (pip install numpy)"
fi
