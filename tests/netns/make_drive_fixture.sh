#!/usr/bin/env bash
# The network-fault tests' drive: the small yard of tests/wire/make_yard_fixture.sh (its survey,
# map and tiles, made once in YARD and shared with the tests that use it), and a 60 s drive of one
# vehicle in it, long enough to cut an agent off for 30 s with time on both sides; kept in OUT.
# Usage: make_drive_fixture.sh BIN_DIR YARD OUT
set -euo pipefail
bin=$1
yard=$2
out=$3
"$(dirname "$0")/../wire/make_yard_fixture.sh" "$bin" "$yard"
mkdir -p "$(dirname "$out")"
exec 9> "$out.build-lock"
flock 9
[[ -f "$out/ready" ]] && exit 0
rm -rf "$out.tmp" && mkdir -p "$out.tmp"
# The yard's world (seed 21) as the map was surveyed in; --realism ideal as the yard's drive.
"$bin/duloc-sim" drive --world yard --seed 21 --vehicles 1 --duration 60 --dynamic 3 --realism ideal \
  --out "$out.tmp/d" --log-level warn
touch "$out.tmp/ready"
rm -rf "$out" && mv "$out.tmp" "$out"
