#!/usr/bin/env bash
# reports/tracking.md (issues 4, 13): every built-in scenario rendered once, then every tracker run on
# the same frames through the same navigator (same recognition starts every track), evaluated
# against the rendered truth; then every tracker through `omninav track` on the real videos of
# Debian's opencv-doc against hand-annotated truth (real_footage.py). Called by scripts/reports.sh
# from the repository root with OMNINAV set.
set -euo pipefail
OMNINAV=${OMNINAV:-build/bin/omninav}
WORK=out/reports/tracking
mkdir -p "$WORK" reports
SCENARIOS=${TRACKING_SCENARIOS:-"paper_table2 paper_path fast_motion occlusion_chaff illumination distractors landmark_sequence pal_turn_in_place pal_drive size_sweep"}
# name:kind:particles[:window] (window: --window, default auto as `omninav run`'s)
TRACKERS="fmepf-100:fmepf:100 fmepf-100-w16:fmepf:100:16 fmepf-50:fmepf:50 pf-100:pf:100 pf-300:pf:300 csrt:csrt:100 kcf:kcf:100 mosse:mosse:100 camshift:camshift:100"
for scenario in $SCENARIOS; do
  seq="$WORK/seq/$scenario"
  echo "[tracking] render $scenario"
  "$OMNINAV" render --scenario "$scenario" --out "$seq" --force >/dev/null
  for entry in $TRACKERS; do
    IFS=: read -r name kind particles window <<<"$entry"
    run="$WORK/runs/$scenario/$name"
    echo "[tracking]   $scenario / $name"
    "$OMNINAV" run --input "$seq" --out "$run" --tracker "$kind" --particles "$particles" --seed 1 --force \
      --window "${window:-auto}" --no-progress >/dev/null
    "$OMNINAV" eval --run "$run" --truth "$seq" --json >"$run/eval.json"
  done
done
echo "[tracking] real footage"
/usr/bin/python3 scripts/reports/real_footage.py --omninav "$OMNINAV" --work "$WORK" --out "$WORK/real_footage.md"
/usr/bin/python3 scripts/reports/tracking_report.py --work "$WORK" --out reports/tracking.md \
  --real-footage "$WORK/real_footage.md" --scenarios $SCENARIOS --trackers $(for e in $TRACKERS; do printf '%s ' "${e%%:*}"; done)
