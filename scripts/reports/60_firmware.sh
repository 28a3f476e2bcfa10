#!/usr/bin/env bash
# reports/firmware.md (issues 10, 13): the three engines (float reference, --engine fixed, --engine
# firmware) side by side on every built-in scenario at the default options (--window auto for all
# three), the firmware's poses compared frame by frame with the fixed engine's and the float
# reference's, and the landmark_sequence paths over the truth.
# Called by scripts/reports.sh from the repository root with OMNINAV set.
set -euo pipefail
OMNINAV=${OMNINAV:-build/bin/omninav}
WORK=out/reports/firmware
SCENARIOS=${FIRMWARE_REPORT_SCENARIOS:-$("$OMNINAV" render --list | awk '{print $1}' | tr '\n' ' ')}
mkdir -p "$WORK" reports
for scenario in $SCENARIOS; do
  echo "[firmware] render $scenario"
  "$OMNINAV" render --scenario "$scenario" --out "$WORK/seq/$scenario" --force >/dev/null
  for engine in float fixed firmware; do
    run="$WORK/runs/$scenario/$engine"
    echo "[firmware]   $scenario / $engine"
    "$OMNINAV" run --input "$WORK/seq/$scenario" --out "$run" --engine "$engine" --seed 1 --force --no-progress >/dev/null
    "$OMNINAV" eval --run "$run" --truth "$WORK/seq/$scenario" --json >"$run/eval.json"
  done
  rm -f "$WORK/seq/$scenario/frames.uyvy"  # the truth and the runs stay
done
/usr/bin/python3 scripts/reports/firmware_report.py --work "$WORK" --scenarios "$SCENARIOS" --out reports/firmware.md
