#!/usr/bin/env bash
# Runs every fuzz target for a set time (default 10 minutes each), seeded from the robots
# and test inputs. Needs cargo-fuzz (cargo install cargo-fuzz) and a nightly compiler, or
# RUSTC_BOOTSTRAP=1 on stable as here. Crashes land in fuzz/artifacts/TARGET/; keep each as a
# regression test (tests/bad_inputs or a unit test) once fixed.
# usage: scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(yaml_loader urdf_loader mjcf_loader spec_reader values)
mkdir -p fuzz/corpus/yaml_loader fuzz/corpus/urdf_loader fuzz/corpus/mjcf_loader fuzz/corpus/spec_reader fuzz/corpus/values
cp examples/*.yaml fuzz/corpus/spec_reader/ 2>/dev/null || true
cp robots/*.yaml tests/data/*.yaml tests/bad_inputs/catalogue.in/*.yaml fuzz/corpus/yaml_loader/ 2>/dev/null || true
for f in robots/*.urdf tests/data/urdf/*.urdf; do (printf '\001'; cat "$f") > "fuzz/corpus/urdf_loader/$(basename "$f")"; done
for f in robots/*.xml tests/data/mjcf/*.xml; do [ -f "$f" ] && (printf '\000'; cat "$f") > "fuzz/corpus/mjcf_loader/$(basename "$f")"; done
i=0
for v in "61.9974,-105.0701,-46.9273" "fy=-10,mz=0" "x=0.6,y=0,phi=-90" "x=0.2:1.1:0.01" "q2=-45:225:5" \
         "x=0,y=0,z=0.5,roll=0,pitch=90,yaw=0" "1e308,-1e308" "fx=1,fx=2"; do
  i=$((i + 1)); (printf "\\00$((i % 6))"; printf '%s' "$v") > "fuzz/corpus/values/seed$i"
done
cd fuzz
for t in "${targets[@]}"; do
  echo "== $t for ${secs}s"
  RUSTC_BOOTSTRAP=1 cargo fuzz run "$t" "corpus/$t" -- -max_total_time="$secs" -rss_limit_mb=2048 -timeout=10
done
