#!/usr/bin/env bash
# A small fleet end to end (4 agents, 60 s, yard) with every fault kind: duloc-fleet --check must
# pass (per-vehicle ATE bounds, every injected fault flagged, no false alarm on the healthy
# vehicle), the report files must exist and hold the figures the evaluator computes from the raw
# files, the agents must have started 0.5 s apart, and no process or shared-memory file of the run
# may be left. On the ideal world (--realism ideal): the per-vehicle ATE bounds and the drift timing
# are the fleet's checks of an estimator that meets them there; on the realistic world the
# estimator does not yet (docs/BENCHMARKS.md).
set -euo pipefail
bin=$1
cache=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/duloc_fleet_XXXXXX")
# A DDS domain of this run's own: the first of 10..229, from a place given by the pid, whose lock
# file no other test process holds (the same reservation as the C++ tests' testDomain()).
domain=
for i in $(seq 0 219); do
  d=$(( 10 + ($$ + i) % 220 ))
  exec {domain_lock}>"/tmp/duloc-test-domain-$d.lock"
  if flock -n "$domain_lock"; then domain=$d; break; fi
  exec {domain_lock}>&-
done
[ -n "$domain" ] || { echo "no free DDS test domain in 10..229"; exit 1; }
cleanup() {
  pkill -KILL -f -- "$work" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

set +e
"$bin/duloc-fleet" --world yard --seed 21 --realism ideal --vehicles 4 --duration 60 --changed 0.3 --dynamic 3 \
  --faults "imu-dropout:IGV02:15:5,lidar-blackout:IGV03:22:20,drift:IGV04,silent:IGV02:48,server-restart:33:3" \
  --domain "$domain" --http 0 --cache "$cache" --out "$work/run" --check --log-level info \
  2> "$work/fleet.log"
code=$?
set -e
grep -E "scheduled fault|alert raised|agent IGV|report:|fleet: wall" "$work/fleet.log" | tail -40
if [ "$code" -ne 0 ]; then
  echo "duloc-fleet exited $code"; tail -30 "$work/fleet.log"
  python3 -c "import json,sys; [print(c) for c in json.load(open(sys.argv[1]))['checks'] if not c['passed']]" \
    "$work/run/report/summary.json" 2>/dev/null || true
  exit 1
fi

for f in report/summary.json report/index.html report/port_map.png report/errors.png report/alerts.png; do
  [ -s "$work/run/$f" ] || { echo "missing $f"; exit 1; }
done
for v in IGV01 IGV02 IGV03 IGV04; do
  [ -s "$work/run/$v/estimate.tum" ] && [ -s "$work/run/$v/ground_truth.tum" ] || { echo "missing $v files"; exit 1; }
  "$bin/duloc-eval" --gt "$work/run/$v/ground_truth.tum" --est "$work/run/$v/estimate.tum" --json "$work/eval_$v.json" > /dev/null
done
if pgrep -f -- "$work/run" > /dev/null; then echo "processes of the run are still running"; pgrep -af -- "$work/run"; exit 1; fi
first=$(( 7400 + 250 * domain ))
for f in /dev/shm/fastrtps_port* /dev/shm/sem.fastrtps_port*; do
  [ -e "$f" ] || continue
  port=$(basename "$f" | sed -E 's/^(sem\.)?fastrtps_port([0-9]+).*/\2/')
  if [ "$port" -ge "$first" ] && [ "$port" -lt $(( first + 250 )) ]; then echo "stale shared-memory file $f"; exit 1; fi
done

python3 - "$work" <<'PY'
import datetime, json, re, sys
work = sys.argv[1]
s = json.load(open(f"{work}/run/report/summary.json"))
failures = []
# The agents start --agent-stagger (0.5 s) apart, on a schedule from the first one (each logged
# once spawned: a fork's time of leeway).
starts = [datetime.datetime.fromisoformat(m.group(1)) for m in
          re.finditer(r"^(\S+)Z I duloc-fleet: agent IGV\d+ started", open(f"{work}/fleet.log").read(), re.M)]
if len(starts) != 4:
    failures.append(f"{len(starts)} agent starts logged, not 4")
for k, t in enumerate(starts):
    if (t - starts[0]).total_seconds() < 0.5 * k - 0.1:
        failures.append(f"agent {k + 1} started {(t - starts[0]).total_seconds():.2f} s after the first")
for v in s["vehicles"]:
    e = json.load(open(f"{work}/eval_{v['vehicle']}.json"))
    for key in ("ate_mean_m", "ate_max_m", "lateral_max_m", "longitudinal_max_m", "availability", "poses"):
        if abs(v[key] - e[key]) > 1e-9:
            failures.append(f"{v['vehicle']} {key}: report {v[key]} != duloc-eval {e[key]}")
kinds = {f["kind"] for f in s["faults"]}
for kind in ("imu-dropout", "lidar-blackout", "drift", "silent", "server-restart"):
    if kind not in kinds:
        failures.append(f"the plan lacks {kind}")
for f in s["faults"]:
    if f["expected_alert"] and not f["detected"]:
        failures.append(f"fault {f['fault']} not flagged {f['expected_alert']}")
    if f["expected_alert"] == "OFFLINE" and f["detected"] and f["delay_s"] > 2.0:
        failures.append(f"OFFLINE {f['delay_s']:.2f} s after the vehicle went silent (limit 2 s)")
if not s["drift_events"]:
    failures.append("no vehicle's true error passed 0.5 m: 20 s without LiDAR should have made one")
t = s["tile_staleness"]
if not t["flagged_tiles"] or t["precision"] is None or t["precision"] < 0.8:
    failures.append(f"MAP_STALE: {t['flagged_tiles']} tiles flagged, precision {t['precision']} (want >= 1 and >= 0.8)")
healthy = set(s["healthy_vehicles"])
if not healthy:
    failures.append("no healthy vehicle to check for false alarms")
for a in s["false_alerts"]:
    if a["vehicle"] in healthy:
        failures.append(f"false alarm on healthy {a['vehicle']}: {a['kind']} at {a['raised_s']:.1f} s")
for key in ("rtf", "agent_cpu_s_mean", "dds_pose_samples"):
    if not s.get(key):
        failures.append(f"summary lacks {key}")
print("tiles:", {k: v for k, v in t.items() if k != "tiles"})
print("fleet:", {k: round(v, 4) if isinstance(v, float) else v for k, v in s["fleet"].items()}, "rtf", round(s["rtf"], 3))
for f in s["faults"]:
    print(" ", f["fault"], f["expected_alert"] or "-", "detected" if f["detected"] else "", f["delay_s"])
if failures:
    sys.exit("FAILED: " + "; ".join(failures))
print("fleet e2e: all checks passed")
PY
