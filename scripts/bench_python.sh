#!/usr/bin/env bash
# The Python module against its peers (python/bench.py): builds robot_statics into a venv of
# its own with Pinocchio (`pin`), pycapacity and scipy, then times them on one model.
# usage: scripts/bench_python.sh MODEL.urdf --tip LINK [--n 1000000]
#   e.g. scripts/bench_python.sh panda.urdf --tip panda_link8
# The venv is kept in ${TMPDIR:-/tmp}/statics-bench-venv between runs.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { sed -n '2,6p' "$0"; exit 2; }
VENV=${TMPDIR:-/tmp}/statics-bench-venv
[ -x "$VENV/bin/python" ] || python3 -m venv "$VENV"
"$VENV/bin/pip" install --quiet --upgrade pip
"$VENV/bin/pip" install --quiet numpy pin pycapacity scipy
"$VENV/bin/pip" install --quiet --force-reinstall --no-deps ./python
"$VENV/bin/python" python/bench.py "$@"
