#!/usr/bin/env bash
# reports/navigation.md (issue 5): the navigator end to end on paper_path and landmark_sequence with
# the three localization methods, the pipeline throughput (bench_pipeline, Google Benchmark) and
# the peak resident memory of `omninav run` on a 3000-frame sequence (/usr/bin/time -v).
# Called by scripts/reports.sh from the repository root with OMNINAV and OMNINAV_BUILD set.
set -euo pipefail
OMNINAV=${OMNINAV:-build/bin/omninav}
BUILD=${OMNINAV_BUILD:-build}
WORK=out/reports/navigation
mkdir -p "$WORK" reports
for scenario in paper_path landmark_sequence; do
  echo "[navigation] render $scenario"
  "$OMNINAV" render --scenario "$scenario" --out "$WORK/seq/$scenario" --force >/dev/null
  for method in ml closed paper; do
    run="$WORK/runs/$scenario/$method"
    echo "[navigation]   $scenario / fmepf-100 / $method"
    "$OMNINAV" run --input "$WORK/seq/$scenario" --out "$run" --method "$method" --seed 1 --force --no-progress >/dev/null
    "$OMNINAV" eval --run "$run" --truth "$WORK/seq/$scenario" --json >"$run/eval.json"
  done
done

# Issue 13's acceptance: every built-in scenario, FMEPF-100 / ml, default options (--window auto) and
# the fixed --window 16 that the firmware runs. calibration_drive is the drive a user calibrates the
# camera from (its camera.yaml is the nominal, miscalibrated camera on purpose): as a user would, its
# runs use `omninav calibrate drive`'s output (calibrated.yaml beside the runs; the report says so).
for scenario in $("$OMNINAV" render --list | awk '{print $1}'); do
  [ -d "$WORK/seq/$scenario" ] || { echo "[navigation] render $scenario"; \
    "$OMNINAV" render --scenario "$scenario" --out "$WORK/seq/$scenario" --force >/dev/null; }
  camera=()
  if [ "$scenario" = calibration_drive ]; then
    echo "[navigation]   $scenario / calibrate drive"
    mkdir -p "$WORK/acceptance/$scenario"
    "$OMNINAV" calibrate drive --input "$WORK/seq/$scenario" --out "$WORK/acceptance/$scenario/calibrated.yaml" \
      --no-progress --force >/dev/null
    camera=(--camera "$WORK/acceptance/$scenario/calibrated.yaml")
  fi
  for window in default 16; do
    run="$WORK/acceptance/$scenario/$window"
    echo "[navigation]   $scenario / fmepf-100 / --window $window"
    extra=("${camera[@]}"); [ "$window" = 16 ] && extra+=(--window 16)
    "$OMNINAV" run --input "$WORK/seq/$scenario" --out "$run" --seed 1 --force --no-progress "${extra[@]}" >/dev/null
  done
done

# Field-based processing on the interlaced scenarios (--fields single|both; frame = the runs above).
for scenario in pal_turn_in_place pal_drive; do
  for window in default 16; do
    for fields in single both; do
      run="$WORK/fields/$scenario/${window}_$fields"
      echo "[navigation]   $scenario / fmepf-100 / --window $window --fields $fields"
      extra=(); [ "$window" = 16 ] && extra=(--window 16)
      "$OMNINAV" run --input "$WORK/seq/$scenario" --out "$run" --fields "$fields" --seed 1 --force --no-progress \
        "${extra[@]}" >/dev/null
    done
  done
done

if [ -x "$BUILD/bin/bench_pipeline" ]; then
  echo "[navigation] bench_pipeline"
  "$BUILD/bin/bench_pipeline" --benchmark_out="$WORK/bench_pipeline.json" --benchmark_out_format=json >/dev/null
fi

# Peak RSS on a 3000-frame sequence: frames are streamed from disk, so memory must stay flat.
if [ -x /usr/bin/time ]; then
  echo "[navigation] peak RSS of omninav run on 3000 frames"
  "$OMNINAV" render --scenario landmark_sequence --frames 3000 --out "$WORK/seq/long3000" --force >/dev/null
  /usr/bin/time -v "$OMNINAV" run --input "$WORK/seq/long3000" --out "$WORK/runs/long3000" --force --no-progress \
    >/dev/null 2>"$WORK/time_v.txt"
  rm -f "$WORK/seq/long3000/frames.uyvy"  # 2.5 GB; the truth and the run's outputs stay
fi

/usr/bin/python3 scripts/reports/navigation_report.py --work "$WORK" --out reports/navigation.md
