#!/usr/bin/env bash
# The main job: installs dependencies, builds, and runs the fleet end to end with duloc-fleet on
# embedded defaults: a simulated port (seed 7; the survey, prior map and tiles are made once and
# cached), 8 IGVs for 120 s with changed containers, traffic and the default faults, a local tile
# store served by duloc-mapserver, duloc-monitor with its live dashboard, one duloc-agent per
# vehicle, DDS on loopback secured with DDS-Security (the fleet's CA and identities made once in the
# cache: deploy/security/README.md). Prints the dashboard's address while it runs and the report's at the
# end; exits 0 only if the run met its accuracy and alert checks.
# Environment: DULOC_DEMO_OUT (run directory, default out/demo in the repo), DULOC_BUILD_DIR,
# DULOC_JOBS, DULOC_DEMO_VEHICLES (8), DULOC_DEMO_DURATION (120 s), DULOC_DEMO_HTTP (8080),
# DULOC_DEMO_REALISM (ideal: exact calibration and sensors, where the run's accuracy checks hold; real:
# the realistic port, whose figures docs/BENCHMARKS.md records; there one vehicle of eight still fails its
# accuracy check), DULOC_DEMO_SECURITY (on; off: the fleet unsecured, duloc-fleet --no-security).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${DULOC_BUILD_DIR:-$root/build}
out=${DULOC_DEMO_OUT:-$root/out/demo}
jobs=${DULOC_JOBS:-$(nproc)}

"$root/deploy/install-deps.sh"
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
echo "demo: building (Release) in $build"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
# Ninja's progress as a line every 5 % of the build (a fresh build takes a while); anything else it
# prints (a compiler error) is shown as it comes.
cmake --build "$build" -j "$jobs" --target duloc-fleet duloc-sim duloc-mapbuild duloc-tiler duloc-mapserver \
  duloc-monitor duloc-agent duloc-eval | awk '
    /^\[[0-9]+\/[0-9]+\] / { split(substr($1, 2, length($1) - 2), step, "/")
                             done = step[1] + 0; total = step[2] + 0
                             if (done == total || int(20 * done / total) > int(20 * (done - 1) / total)) {
                               printf "demo: build %d/%d steps\n", done, total; fflush() }
                             next }
    /^ninja: no work to do/ { print "demo: build up to date"; next }
    { print; fflush() }'


rm -rf "$out"
mkdir -p "$out"
code=0
realism=${DULOC_DEMO_REALISM:-ideal}
security=()
if [ "${DULOC_DEMO_SECURITY:-on}" = off ]; then
  security=(--no-security)
  echo "demo: DDS-Security off (DULOC_DEMO_SECURITY=off)"
else
  echo "demo: DDS-Security on: every process authenticated, its topics encrypted and access-controlled"
fi
echo "demo: a port day for ${DULOC_DEMO_VEHICLES:-8} IGVs, ${DULOC_DEMO_DURATION:-120} s, the $realism world (first run: the port survey"
echo "demo: and its prior map take a few minutes more and are cached in ~/.cache/duloc-fleet)"
"$build/bin/duloc-fleet" --world port --seed 7 --realism "$realism" --vehicles "${DULOC_DEMO_VEHICLES:-8}" \
  --duration "${DULOC_DEMO_DURATION:-120}" --changed 0.3 --dynamic 20 --faults default \
  --http "${DULOC_DEMO_HTTP:-8080}" --out "$out" --check "${security[@]}" || code=$?
python=/usr/bin/python3
[ -x "$python" ] || python=python3
"$python" - "$out/report/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
f = s["fleet"]
print(f"demo: fleet ATE mean {f['ate_mean_m']:.3f} m, max {f['ate_max_m']:.3f} m, availability "
      f"{100 * f['availability']:.2f} % ({s.get('realism', 'ideal')} world), real-time factor {s['rtf']:.2f}")
for fault in s["faults"]:
    result = ("flagged " + fault["expected_alert"] + f" after {fault['delay_s']:.1f} s") if fault["detected"] else \
        ("not flagged" if fault["expected_alert"] else "no alert expected")
    print(f"demo: fault {fault['fault']}: {result}")
gaps = s.get("pose_gaps", {})
if gaps:
    worst = max(gaps, key=lambda v: gaps[v]["max_s"])
    print(f"demo: longest silence between two poses of a vehicle {gaps[worst]['max_s']:.2f} s ({worst}); "
          f"{sum(g['over_1s'] for g in gaps.values())} silences over 1 s in all")
failed = [c["name"] for c in s["checks"] if not c["passed"]]
print("demo: every check passed" if not failed else "demo: FAILED checks: " + "; ".join(failed))
PY
echo "demo: report $out/report/index.html"
exit $code
