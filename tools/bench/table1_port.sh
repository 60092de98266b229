#!/usr/bin/env bash
# The estimator's accuracy table (the paper's Table I) on simulated port drives: one survey of the
# port -> prior map -> tiles, then for each day seed a changed drive day with traffic and two IMU
# dropouts, localized by duloc-agent in dual, lio and map mode and scored by duloc-eval.
#
#   tools/bench/table1_port.sh BUILD_BIN OUT_DIR [DAY_SEEDS...]
#
# Environment: WORLD_SEED (3), DURATION (600 s), CHANGED (0.3), DYNAMIC (20),
# IMU_DROPOUTS ("150:5 420:5"), SURVEY_RATE (0.5 sweeps/s), SURVEY_DURATION (9000 s).
# The survey, map and tiles are kept in OUT_DIR and reused. Prints the table (Markdown) and
# writes OUT_DIR/table1.json.
set -euo pipefail
bin=${1:?usage: table1_port.sh BUILD_BIN OUT_DIR [DAY_SEEDS...]}
out=${2:?usage: table1_port.sh BUILD_BIN OUT_DIR [DAY_SEEDS...]}
shift 2
seeds=("$@")
[ ${#seeds[@]} -gt 0 ] || seeds=(11 12 13)
world_seed=${WORLD_SEED:-3}
duration=${DURATION:-600}
changed=${CHANGED:-0.3}
dynamic=${DYNAMIC:-20}
dropouts=${IMU_DROPOUTS:-"150:5 420:5"}
mkdir -p "$out"
cd "$out"
log() { echo "[$(date +%H:%M:%S)] $*" >&2; }

if [ ! -f tiles/manifest.json ]; then
  log "survey of port seed $world_seed"
  "$bin/duloc-sim" survey --world port --seed "$world_seed" --sweep-rate "${SURVEY_RATE:-0.5}" \
    --duration "${SURVEY_DURATION:-9000}" --no-labels --out survey --log-level warn
  log "prior map"
  "$bin/duloc-mapbuild" --survey survey/survey --out map.pcd --log-level warn
  log "tiles"
  "$bin/duloc-tiler" --map map.pcd --tile-size 50 --out tiles --map-id port --log-level warn > /dev/null
  rm -rf survey
fi

dropout_args=()
for d in $dropouts; do dropout_args+=(--imu-dropout "$d"); done
for seed in "${seeds[@]}"; do
  drive="drive_$seed"
  if [ ! -f "$drive/IGV01/ground_truth.tum" ]; then
    log "drive day $seed: ${duration} s, changed $changed, dynamic $dynamic, IMU dropouts $dropouts"
    "$bin/duloc-sim" drive --world port --seed "$world_seed" --day-seed "$seed" --vehicles 1 \
      --duration "$duration" --changed "$changed" --dynamic "$dynamic" "${dropout_args[@]}" \
      --no-labels --out "$drive" --log-level warn
  fi
  for mode in dual lio map; do
    log "day $seed: duloc-agent --mode $mode"
    "$bin/duloc-agent" --bag "$drive/IGV01" --tiles tiles --mode "$mode" --out "$drive/est_$mode.tum" \
      --stats "$drive/stats_$mode.json" --log-level warn
    "$bin/duloc-eval" --gt "$drive/IGV01/ground_truth.tum" --est "$drive/est_$mode.tum" \
      --json "$drive/eval_$mode.json" > /dev/null
  done
done

python3 - "${seeds[@]}" <<'PY'
import json, sys
seeds = sys.argv[1:]
rows = []
print("| day seed | mode | ATE max [m] | ATE mean [m] | lateral max [m] | lateral mean [m] | longitudinal max [m] | longitudinal mean [m] | availability | sweep median / p99 [ms] | RSS [MB] |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for s in seeds:
    for m in ("dual", "lio", "map"):
        e = json.load(open(f"drive_{s}/eval_{m}.json"))
        st = json.load(open(f"drive_{s}/stats_{m}.json"))
        rows.append({"day_seed": int(s), "mode": m, **e, "frame_ms_median": st["frame_ms_median"],
                     "frame_ms_p99": st["frame_ms_p99"], "rss_mb": st["rss_mb"]})
        print(f"| {s} | {m} | {e['ate_max_m']:.3f} | {e['ate_mean_m']:.3f} | {e['lateral_max_m']:.3f} | "
              f"{e['lateral_mean_m']:.3f} | {e['longitudinal_max_m']:.3f} | {e['longitudinal_mean_m']:.3f} | "
              f"{100 * e['availability']:.2f} % | {st['frame_ms_median']:.1f} / {st['frame_ms_p99']:.1f} | "
              f"{st['rss_mb']:.0f} |")
json.dump(rows, open("table1.json", "w"), indent=1)
PY
