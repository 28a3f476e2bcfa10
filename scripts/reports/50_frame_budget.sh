#!/usr/bin/env bash
# reports/frame_budget.md: firmware in the loop (omninav budget --input) on rendered paper_path and
# landmark_sequence and at the paper configuration (paper_path, 30 px window, 100 particles), with
# latency over frames plotted and systemc_model/PARAMETERS.md; then the sweep (omninav budget
# --sweep: the firmware in the loop on rendered scenes with 2-64 landmarks in view, fitted per track
# and per particle), the kernel cycle model and its calibration. Runs from the repository root with
# OMNINAV set (scripts/reports.sh).
set -euo pipefail
OUT=out/reports/frame_budget
mkdir -p "$OUT" reports
for scenario in paper_path landmark_sequence; do
  "$OMNINAV" render --scenario "$scenario" --out "$OUT/$scenario" --force
  "$OMNINAV" budget --input "$OUT/$scenario" --out "$OUT/fil_$scenario" --force
done
"$OMNINAV" budget --input "$OUT/paper_path" --window 30 --particles 100 --out "$OUT/fil_paper_config" --force
cp "$OUT/fil_paper_config/trace.json" reports/frame_budget_worst_frame_trace.json
"$OMNINAV" cycles --json > "$OUT/cycles.json"
"$OMNINAV" budget --sweep --tracks 2,8,16,64 --sweep-particles 50,100 --frames 25 --out "$OUT/sweep" --force
python3 scripts/reports/firmware_budget_report.py --paper-config "$OUT/fil_paper_config/budget.json" \
  --paper-path "$OUT/fil_paper_path/budget.json" --landmark-sequence "$OUT/fil_landmark_sequence/budget.json" \
  --out reports --parameters systemc_model/PARAMETERS.md
mkdir -p "$OUT/sweep_report"
python3 scripts/reports/frame_budget.py --cycles "$OUT/cycles.json" --sweep "$OUT/sweep/budget.json" --out "$OUT/sweep_report"
cp "$OUT/sweep_report/"*.png reports/
sed 's/^# /## /' "$OUT/sweep_report/frame_budget.md" >> reports/frame_budget.md
