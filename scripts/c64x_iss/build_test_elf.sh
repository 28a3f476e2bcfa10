#!/usr/bin/env bash
# Rebuilds tests/c64x_iss/data/cio_hello.elf from its assembly source with binutils (tic6x-elf-as,
# tic6x-elf-ld) and the ISS's linker script. usage: build_test_elf.sh BIN_DIR
set -euo pipefail
bin=${1:?usage: build_test_elf.sh BIN_DIR (holding tic6x-elf-as and tic6x-elf-ld)}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
data=$root/tests/c64x_iss/data
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin/tic6x-elf-as" -march=c64x+ -o "$tmp/cio_hello.o" "$data/cio_hello.s"
"$bin/tic6x-elf-ld" --no-warn-rwx-segments -T "$root/c64x_iss/target/iss.ld" -o "$data/cio_hello.elf" "$tmp/cio_hello.o"
echo "wrote $data/cio_hello.elf"
