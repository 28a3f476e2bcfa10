#!/usr/bin/env bash
# Same inputs and seed, same bytes - in the release build and in the asan build (AddressSanitizer +
# UBSan, RelWithDebInfo, another optimization level): every command that writes a result runs once
# with each binary on the same inputs and seeds, and every file they write is compared byte for byte.
#   render (40 frames of paper_path), run (float, fixed and firmware engines; overlay.avi included),
#   eval --json, track, localize (from the rendered truth's pixel observations), uart-decode (the
#   firmware run's uart.bin), table2 --json, cycles --json, budget (the firmware in the loop: --input and
#   --sweep), vectors (the whole set).
# Left out of the comparison, nothing else: the JSON fields that measure this machine or build (fps,
# wall_fps, wall_seconds, host_stack_bytes_max: ASan pads the stack) or name the output folder (input,
# camera, map, uart paths) or the build's folder (elf: the firmware ELF's path), and the date line
# SystemC writes into budget.vcd.
# Needs build/ and build-asan/ (./dev build, ./dev asan). OMNINAV_A / OMNINAV_B override the two
# binaries (e.g. release against release, to check the script itself). Prints one line per file and
# exits 1 if any differs. Argument 1: the work folder (default out/release_vs_asan).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out=${1:-out/release_vs_asan}
a=${OMNINAV_A:-build/bin/omninav}
b=${OMNINAV_B:-build-asan/bin/omninav}
rm -rf "$out" && mkdir -p "$out"

produce() {  # binary, folder
  local bin=$1 d=$2
  mkdir -p "$d"
  "$bin" render --scenario paper_path --frames 40 --seed 3 --out "$d/clip" >/dev/null
  "$bin" run --input "$d/clip" --out "$d/run" --seed 5 --overlay --no-progress >/dev/null
  "$bin" run --input "$d/clip" --out "$d/run_fixed" --engine fixed --seed 5 --no-progress >/dev/null
  "$bin" run --input "$d/clip" --out "$d/run_firmware" --engine firmware --seed 5 --max-frames 10 --no-progress >/dev/null
  "$bin" eval --run "$d/run" --truth "$d/clip" --json >"$d/eval.json"
  # One landmark from its truth in frame 0: a 24 px box around it.
  local init
  init=$(awk -F, 'NR == 2 { printf "%d,%d,24,24", $3 - 12, $4 - 12 }' "$d/clip/truth_landmarks.csv")
  "$bin" track --input "$d/clip" --init "$init" --out "$d/track" --seed 9 >/dev/null
  cut -d, -f1-4 "$d/clip/truth_landmarks.csv" >"$d/observations.csv"
  "$bin" localize --camera "$d/clip/camera.yaml" --map "$d/clip/map.yaml" --observations "$d/observations.csv" \
    --out "$d/localize.csv" >/dev/null
  "$bin" uart-decode --input "$d/run_firmware/uart.bin" --out "$d/uart_poses.csv" >/dev/null
  "$bin" table2 --trials 200 --seed 7 --json >"$d/table2.json"
  "$bin" cycles --json >"$d/cycles.json"
  "$bin" budget --sweep --tracks 2,4 --frames 6 --out "$d/budget_sweep" >/dev/null
  "$bin" budget --input "$d/clip" --frames 4 --out "$d/budget_firmware" >/dev/null
  "$bin" vectors --out "$d/vectors" >/dev/null
}

# JSON without the fields that measure time or name the folder, a VCD without its $date block;
# other files as they are.
normalized() {  # file
  case "$1" in
    *.json) python3 - "$1" <<'PY' ;;
import json, sys
skip = {"fps", "wall_fps", "wall_seconds", "host_stack_bytes_max", "input", "camera", "map", "uart", "elf"}
def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if k not in skip}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v
print(json.dumps(strip(json.load(open(sys.argv[1]))), indent=1, sort_keys=True))
PY
    *.vcd) sed '/^\$date/,/^\$end/d' "$1" ;;
    *) cat "$1" ;;
  esac
}

produce "$a" "$out/a"
produce "$b" "$out/b"
status=0 same=0
while IFS= read -r f; do
  if [ ! -f "$out/b/$f" ]; then
    echo "MISSING in $b: $f"
    status=1
  elif cmp -s <(normalized "$out/a/$f") <(normalized "$out/b/$f"); then
    same=$((same + 1))
  else
    echo "DIFFERENT: $f"
    status=1
  fi
done < <(cd "$out/a" && find . -type f | sed 's|^\./||' | sort)
extra=$(comm -13 <(cd "$out/a" && find . -type f | sort) <(cd "$out/b" && find . -type f | sort))
[ -n "$extra" ] && { echo "only from $b: $extra"; status=1; }
echo "release_vs_asan: $same files byte-identical ($a vs $b)$([ $status -ne 0 ] && echo ', SOME DIFFER')"
exit $status
