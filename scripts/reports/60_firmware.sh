#!/usr/bin/env bash
# reports/firmware.md (issue 10): the three engines (float reference, --engine fixed, --engine
# firmware) side by side on the rendered scenarios at the firmware's default window (--window 16 for
# all three: the firmware has no --window auto yet, the host engines' default), the firmware's poses
# compared frame by frame with the fixed engine's, and the landmark_sequence paths over the truth.
# Called by scripts/reports.sh from the repository root with OMNINAV set.
set -euo pipefail
OMNINAV=${OMNINAV:-build/bin/omninav}
WORK=out/reports/firmware
SCENARIOS=${FIRMWARE_REPORT_SCENARIOS:-"paper_path fast_motion occlusion_chaff illumination distractors landmark_sequence"}
mkdir -p "$WORK" reports
for scenario in $SCENARIOS; do
  echo "[firmware] render $scenario"
  "$OMNINAV" render --scenario "$scenario" --out "$WORK/seq/$scenario" --force >/dev/null
  for engine in float fixed firmware; do
    run="$WORK/runs/$scenario/$engine"
    echo "[firmware]   $scenario / $engine"
    "$OMNINAV" run --input "$WORK/seq/$scenario" --out "$run" --engine "$engine" --window 16 --seed 1 --force --no-progress >/dev/null
    "$OMNINAV" eval --run "$run" --truth "$WORK/seq/$scenario" --json >"$run/eval.json"
  done
  rm -f "$WORK/seq/$scenario/frames.uyvy"  # the truth and the runs stay
done
/usr/bin/python3 scripts/reports/firmware_report.py --work "$WORK" --scenarios "$SCENARIOS" --out reports/firmware.md
