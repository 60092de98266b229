#!/usr/bin/env bash
# End to end on a small simulated port: survey -> prior map -> tiles -> a changed drive day with
# traffic and an IMU dropout -> duloc-agent in dual, lio and map modes -> evaluator. Asserts the
# dual-map accuracy, that the 100 Hz pose keeps flowing through the IMU dropout and the per-pose health
# (--health-out: one row per pose, mostly TRACKING, CV through the dropout). On the ideal world
# (--realism ideal: exact calibration, clocks and sensors, a true survey), where the bounds are exact;
# e2e_yard_real.sh runs the same pipeline on the realistic world.
set -euo pipefail
bin=$1
python=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/duloc_e2e_XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"

"$bin/duloc-sim" survey --world yard --seed 21 --realism ideal --sweep-rate 1 --dynamic 3 --out s --log-level warn
"$bin/duloc-mapbuild" --survey s/survey --out map.pcd --report map_report.json --log-level warn
"$bin/duloc-tiler" --map map.pcd --tile-size 50 --out tiles --log-level warn > /dev/null
"$bin/duloc-sim" drive --world yard --seed 21 --realism ideal --vehicles 1 --duration 40 --changed 0.3 --dynamic 5 \
  --imu-dropout 15:3 --out d --log-level warn
for mode in dual lio map; do
  "$bin/duloc-agent" replay --bag d/IGV01 --tiles tiles --mode "$mode" --out "est_$mode.tum" \
    --stats "stats_$mode.json" --health-out "health_$mode.csv" --log-level warn
  "$bin/duloc-eval" --gt d/IGV01/ground_truth.tum --est "est_$mode.tum" --json "eval_$mode.json" > /dev/null
done

# A rough start pose 1.45 m and 2.5 deg off the truth (a coarse GNSS fix): the start-pose search on
# the prior map must still find the vehicle.
rough=$("$python" - <<'PY'
import math
t = [float(v) for v in next(l for l in open("d/IGV01/ground_truth.tum") if not l.startswith("#")).split()]
qx, qy, qz, qw = t[4:8]
yaw = math.degrees(math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz)))
print(f"{t[1] + 1.1:.3f},{t[2] - 0.95:.3f},{t[3]:.3f},{yaw + 2.5:.3f}")
PY
)
"$bin/duloc-agent" replay --bag d/IGV01 --tiles tiles --initial-pose "$rough" --out est_rough.tum --log-level warn
"$bin/duloc-eval" --gt d/IGV01/ground_truth.tum --est est_rough.tum --json eval_rough.json > /dev/null

"$python" - <<'PY'
import json, sys
ev = {m: json.load(open(f"eval_{m}.json")) for m in ("dual", "lio", "map")}
rough = json.load(open("eval_rough.json"))
st = {m: json.load(open(f"stats_{m}.json")) for m in ("dual", "lio", "map")}
for m in ev:
    print(f"{m:5s} ATE mean {ev[m]['ate_mean_m']:.3f} max {ev[m]['ate_max_m']:.3f} lateral max "
          f"{ev[m]['lateral_max_m']:.3f} m, availability {ev[m]['availability']:.4f}, poses {ev[m]['poses']}, "
          f"sweep {st[m]['frame_ms_median']:.1f} ms median")
failures = []
def check(ok, what):
    if not ok:
        failures.append(what)
d = ev["dual"]
check(d["ate_mean_m"] <= 0.05, "dual ATE mean <= 0.05 m")
check(d["ate_max_m"] <= 0.25, "dual ATE max <= 0.25 m")
check(d["lateral_max_m"] <= 0.15, "dual lateral max <= 0.15 m")
check(d["availability"] >= 0.97, "dual availability >= 0.97")
# 40 s at 100 Hz from the first sweep: the pose never stalls, through the 3 s IMU dropout too.
check(d["poses"] >= 3900, "100 Hz pose output through the IMU dropout")
check(st["dual"]["cv_poses"] >= 250, "the constant-velocity model carried the dropout")
check(ev["map"]["ate_mean_m"] <= 0.10, "map mode ATE mean <= 0.10 m")
check(ev["lio"]["poses"] >= 3900, "lio mode runs the whole drive")
# --health-out: one row per TUM pose (same stamps), the file's state names, finite positive sigmas.
import csv, math
allowed = {"INITIALIZING", "TRACKING", "DEGRADED", "CV", "LOST"}
for m in ev:
    with open(f"health_{m}.csv") as f:
        header = f.readline().strip()
        rows = list(csv.reader(f))
    stamps = [l.split()[0].replace(".", "") for l in open(f"est_{m}.tum") if l.strip() and not l.startswith("#")]
    check(header == "stamp_ns,state,sigma_h_m,sigma_v_m", f"{m}: health header")
    check([r[0] for r in rows] == stamps, f"{m}: one health row per TUM pose ({len(rows)} rows, {len(stamps)} poses)")
    check(all(r[1] in allowed for r in rows), f"{m}: health states from {sorted(allowed)}")
    check(all(math.isfinite(float(v)) and float(v) > 0.0 for r in rows for v in r[2:4]), f"{m}: sigmas finite and > 0")
    counts = {s: sum(r[1] == s for r in rows) for s in allowed}
    check(st[m]["pose_states"] == counts, f"{m}: --stats pose_states match the file")
    print(f"{m:5s} health: " + ", ".join(f"{s} {n}" for s, n in sorted(counts.items()) if n) +
          f"; sigma_h median {sorted(float(r[2]) for r in rows)[len(rows) // 2]:.4f} m")
    if m == "dual":
        # The IMU dropout at 15 s for 3 s is CV, then DEGRADED while the 2 s rate window refills and
        # for the 2 s a recovery must last; everywhere else the healthy drive is TRACKING.
        t0 = int(rows[0][0])
        outside = [r for r in rows if not 14.5e9 <= int(r[0]) - t0 <= 22.5e9]
        check(counts["TRACKING"] >= 0.8 * len(rows), "dual: mostly TRACKING")
        check(all(r[1] == "TRACKING" for r in outside), "dual: TRACKING away from the IMU dropout")
        check(counts["CV"] >= 0.8 * st[m]["cv_poses"], "dual: CV while the constant-velocity model carried the dropout")
        check(counts["LOST"] == 0, "dual: never LOST")
print(f"rough start (1.45 m, 2.5 deg off): ATE mean {rough['ate_mean_m']:.3f} max {rough['ate_max_m']:.3f} m")
check(rough["ate_mean_m"] <= 0.05 and rough["ate_max_m"] <= 0.25, "a start pose 1.45 m / 2.5 deg off is found (without the grid search it diverges)")
if failures:
    sys.exit("FAILED: " + "; ".join(failures))
print("e2e: all checks passed")
PY
