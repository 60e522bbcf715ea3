#!/usr/bin/env bash
# The Downward Lab experiment (experiments/README.md) on a few cells, locally with 2
# processes, in a virtual environment of its own; then its reports are checked.
# Reuses the release binary that `cargo test --release` built (builds it if missing).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
export TGAC_CORPUS="${TGAC_CORPUS:-$(cd .. && pwd)/shared/corpus}"
export TGAC="${TGAC:-$PWD/target/release/tgac}"
[ -x "$TGAC" ] || cargo build --release -q --bin tgac
work="$PWD/target/lab"
rm -rf "$work"
python3 -m venv "$work/venv"
"$work/venv/bin/pip" install -q --disable-pip-version-check -r experiments/requirements.txt
installed=$(date +%s)
export TGAC_EXP_DIR="$work/exp" TGAC_ENV=local TGAC_PROCESSES=2 TGAC_TIMEOUT=30
export TGAC_CELLS=1p1w10f,2p1w0f,1p4w20f TGAC_MISSIONS=2 TGAC_WINDOWS=2 TGAC_FLEX=10
"$work/venv/bin/python" experiments/tgac_experiment.py --all > "$work/experiment.log" 2>&1 ||
    { tail -40 "$work/experiment.log"; exit 1; }
"$work/venv/bin/python" experiments/check_report.py "$TGAC_EXP_DIR" \
    1p1w10f=controllable 2p1w0f=controllable "1p4w20f=no plan" m2p2w10f=controllable
end=$(date +%s)
echo "lab: venv and packages $((installed - start)) s, experiment and checks $((end - installed)) s"
