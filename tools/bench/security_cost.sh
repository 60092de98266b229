#!/usr/bin/env bash
# The cost of DDS-Security on the demo: tools/demo.sh run secured, then with DULOC_DEMO_SECURITY=off,
# one after the other; prints each run's CPU seconds by role (from report/summary.json) and its
# real-time factor. Both runs must pass the demo's checks. Environment: as tools/demo.sh
# (DULOC_BUILD_DIR, DULOC_DEMO_VEHICLES, DULOC_DEMO_DURATION, ...); SECURITY_COST_OUT (default
# /tmp/duloc_security_cost) holds the two runs (their bags removed after each).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
out=${SECURITY_COST_OUT:-/tmp/duloc_security_cost}
mkdir -p "$out"
for mode in on off; do
  echo "security_cost: demo with DDS-Security $mode (log $out/demo_$mode.log)"
  DULOC_DEMO_OUT="$out/$mode" DULOC_DEMO_HTTP=0 DULOC_DEMO_SECURITY=$mode "$root/tools/demo.sh" \
    >"$out/demo_$mode.log" 2>&1 || { echo "security_cost: the demo failed ($mode)"; tail -5 "$out/demo_$mode.log"; exit 1; }
  rm -rf "$out/$mode/sim"  # ~8 GB of bags per run; the report stays
done
python3 - "$out/on/report/summary.json" "$out/off/report/summary.json" <<'PY'
import json, sys
runs = []
for path in sys.argv[1:]:
    s = json.load(open(path))
    cpu = {}
    for p in s["processes"]:
        role = "agents" if p["name"].startswith("IGV") else p["name"]
        cpu[role] = cpu.get(role, 0.0) + p["cpu_s"]
    cpu["all"] = sum(cpu.values())
    runs.append((cpu, s["rtf"]))
(on, rtf_on), (off, rtf_off) = runs
print("| CPU [s] over the run | secured | unsecured | change |")
print("|---|---|---|---|")
for role in ["agents", "duloc-mapserver", "duloc-monitor", "all"]:
    print(f"| {role} | {on[role]:.1f} | {off[role]:.1f} | {100 * (on[role] / off[role] - 1):+.0f} % |")
print(f"| real-time factor | {rtf_on:.2f} | {rtf_off:.2f} | |")
PY
