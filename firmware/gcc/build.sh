#!/usr/bin/env bash
# The firmware's release build with tic6x-elf-gcc, beside the cl6x one (firmware/ti/): the same
# source list, compiled for the C64x+ and linked for the DM6437 memory map (dm6437.ld, mirroring
# firmware/ti/dm6437.cmd), then its footprint report (footprint.py).
#   firmware/gcc/build.sh SOURCES_LIST OUT_DIR
# SOURCES_LIST: one repository-relative .c path a line - scripts/firmware.sh passes the list it reads
# from firmware/ti/CMakeLists.txt, so both builds compile the same files. Writes OUT_DIR/
# omninav_dm6437_gcc.elf, its .map, the objects with their -fstack-usage (.su) and -fcallgraph-info
# (.ci) files, footprint.json; prints the footprint. Toolchain: scripts/toolchain/build.sh (./dev toolchain).
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
[ $# -eq 2 ] || { echo "usage: firmware/gcc/build.sh SOURCES_LIST OUT_DIR" >&2; exit 2; }
LIST=$1
OUT=$2
TC=$(bash "$ROOT/scripts/toolchain/build.sh" --prefix)
CC=$TC/bin/tic6x-elf-gcc
say() { printf '[firmware-gcc] %s\n' "$*"; }

# -O3 -march=c64x+            as cl6x's -mv6400+ -O3 (firmware/ti/cl6x_toolchain.cmake)
# -fdata-sections             one section per object: dm6437.ld places buffers by name
# -fstack-usage -fcallgraph-info=su  per-function frames and the call graph for the worst-case stack
# -fno-*unwind-tables         C only: no .c6xabi.exidx unwind tables in the image
# -Wno-unknown-pragmas        the sources' DATA_SECTION / DATA_ALIGN pragmas are cl6x's
CFLAGS=(-march=c64x+ -O3 -std=c99 -fdata-sections -fstack-usage -fcallgraph-info=su
  -fno-unwind-tables -fno-asynchronous-unwind-tables -Wall -Wno-unknown-pragmas -I"$ROOT")

rm -rf "$OUT/obj" && mkdir -p "$OUT/obj"
objs=()
while read -r f; do
  [ -n "$f" ] || continue
  o="$OUT/obj/$(basename "$f" .c).o"
  "$CC" "${CFLAGS[@]}" -c "$ROOT/$f" -o "$o"
  objs+=("$o")
done < "$LIST"
"$CC" -march=c64x+ -c "$HERE/dm6437_start.S" -o "$OUT/obj/dm6437_start.o"

ELF=$OUT/omninav_dm6437_gcc.elf
"$CC" -march=c64x+ -nostartfiles -T "$HERE/dm6437.ld" -Wl,-Map="$OUT/omninav_dm6437_gcc.map" -Wl,--no-warn-rwx-segments \
  "$OUT/obj/dm6437_start.o" "${objs[@]}" -Wl,--start-group -lm -lc -lnosys -lgcc -Wl,--end-group -o "$ELF"
say "${#objs[@]} sources + dm6437_start.S -> $ELF (map: $OUT/omninav_dm6437_gcc.map)"
python3 "$HERE/footprint.py" --readelf "$TC/bin/tic6x-elf-readelf" --linker-script "$HERE/dm6437.ld" \
  --mirror "$ROOT/firmware/ti/dm6437.cmd" --objects "$OUT/obj" --json "$OUT/footprint.json" "$ELF"
