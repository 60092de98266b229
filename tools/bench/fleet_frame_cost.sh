#!/usr/bin/env bash
# The estimators' cost per sensor period of a fleet run's vehicles, each measured alone: every
# drive bag a duloc-fleet run recorded (OUT/sim/IGVnn) is localized offline by duloc-agent, one
# after the other, and the per-period costs (estimator_ms_per_period: CPU per sweep plus the IMU
# samples of that 100 ms period) are summed. That sum is what the fleet's estimators need per
# 100 ms of sensor time on one core, without the cache and scheduling contention of running them
# all at once (the run's own report has that figure: estimator_load in report/summary.json).
#
#   tools/bench/fleet_frame_cost.sh BUILD_BIN FLEET_OUT_DIR TILES_DIR
#
# TILES_DIR: the run's tiles (duloc-fleet keeps them in ~/.cache/duloc-fleet/<world>_seed<S>/tiles).
# Prints one Markdown row per vehicle and the totals; writes FLEET_OUT_DIR/frame_cost.json.
set -euo pipefail
bin=${1:?usage: fleet_frame_cost.sh BUILD_BIN FLEET_OUT_DIR TILES_DIR}
run=${2:?usage: fleet_frame_cost.sh BUILD_BIN FLEET_OUT_DIR TILES_DIR}
tiles=${3:?usage: fleet_frame_cost.sh BUILD_BIN FLEET_OUT_DIR TILES_DIR}
[ -d "$run/sim" ] || { echo "fleet_frame_cost.sh: $run/sim: no drive bags (run duloc-fleet first)" >&2; exit 2; }
[ -f "$tiles/manifest.json" ] || { echo "fleet_frame_cost.sh: $tiles: no tile store" >&2; exit 2; }
work="$run/frame_cost"
mkdir -p "$work"
log() { echo "[$(date +%H:%M:%S)] $*" >&2; }

bags=("$run"/sim/IGV*)
for bag in "${bags[@]}"; do
  vehicle=$(basename "$bag")
  [ -f "$work/$vehicle.json" ] && continue
  log "$vehicle"
  "$bin/duloc-agent" replay --bag "$bag" --tiles "$tiles" --out "$work/$vehicle.tum" --stats "$work/$vehicle.json" \
    --log-level warn
done

python3 - "$work" "$run/frame_cost.json" <<'EOF'
import glob, json, os, sys
work, out = sys.argv[1], sys.argv[2]
rows = []
for path in sorted(glob.glob(os.path.join(work, "IGV*.json"))):
    s = json.load(open(path))
    rows.append({"vehicle": os.path.basename(path)[:-5], "points_mean": s["points_mean"],
                 "frame_cpu_ms_mean": s["frame_cpu_ms_mean"], "frame_cpu_ms_median": s["frame_cpu_ms_median"],
                 "imu_ms_mean": s["imu_ms_mean"], "estimator_ms_per_period": s["estimator_ms_per_period"]})
total = sum(r["estimator_ms_per_period"] for r in rows)
sweeps = sum(r["frame_cpu_ms_mean"] for r in rows)
print("| vehicle | points per sweep | sweep CPU mean / median [ms] | IMU per sample [us] | per period [ms] |")
print("|---|---|---|---|---|")
for r in rows:
    print(f"| {r['vehicle']} | {r['points_mean']:.0f} | {r['frame_cpu_ms_mean']:.2f} / {r['frame_cpu_ms_median']:.2f} "
          f"| {1000 * r['imu_ms_mean']:.1f} | {r['estimator_ms_per_period']:.2f} |")
print(f"\n{len(rows)} vehicles: sweeps {sweeps:.1f} ms, sweeps and IMU {total:.1f} ms per 100 ms sensor period")
json.dump({"vehicles": rows, "sum_frame_cpu_ms_mean": sweeps, "sum_estimator_ms_per_period": total,
           "sensor_period_ms": 100.0}, open(out, "w"), indent=1)
EOF
