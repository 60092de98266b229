#!/usr/bin/env bash
# The estimator's accuracy table (the paper's Table I) on simulated port drives: one survey of the
# port -> prior map (from the survey's RTK-INS /ins/odom) -> tiles, then for each day seed a changed
# drive day with traffic and two IMU dropouts, localized by duloc-agent in dual, lio and map mode
# (calibration: the nominal vehicle.yaml beside each bag) and scored by duloc-eval against the true
# pose (ground_truth.tum) and the RTK-like reference (reference_rtk.tum), as the paper scored.
#
#   tools/bench/table1_port.sh BUILD_BIN OUT_DIR [DAY_SEEDS...]
#
# Environment: REALISM (real; or ideal, or a list of sources: duloc-sim --realism), WORLD (port),
# WORLD_SEED (3), DURATION (600 s), CHANGED (0.3), DYNAMIC (20), IMU_DROPOUTS ("150:5 420:5"; "" for none),
# SURVEY_RATE (0.5 sweeps/s), SURVEY_DURATION (9000 s), MODES ("dual lio map"), MAPBUILD_ARGS (extra
# duloc-mapbuild options, e.g. "--no-calibrate-heads"; recorded in OUT_DIR/mapbuild_args.txt).
# The survey's map and tiles are kept in OUT_DIR and reused (use one OUT_DIR per realism). Prints
# the table (Markdown) with the paper's rows, and writes OUT_DIR/table1.json and OUT_DIR/map_score.json.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=localize_and_score.sh
source "$here/localize_and_score.sh"
bin=$(cd "${1:?usage: table1_port.sh BUILD_BIN OUT_DIR [DAY_SEEDS...]}" && pwd)
out=${2:?usage: table1_port.sh BUILD_BIN OUT_DIR [DAY_SEEDS...]}
shift 2
seeds=("$@")
[ ${#seeds[@]} -gt 0 ] || seeds=(11 12 13)
realism=${REALISM:-real}
world=${WORLD:-port}
world_seed=${WORLD_SEED:-3}
duration=${DURATION:-600}
changed=${CHANGED:-0.3}
dynamic=${DYNAMIC:-20}
dropouts=${IMU_DROPOUTS-"150:5 420:5"}
modes=${MODES:-"dual lio map"}
mkdir -p "$out"
cd "$out"
log() { echo "[$(date +%H:%M:%S)] $*" >&2; }
if [ -f realism.txt ] && [ "$(cat realism.txt)" != "$realism $world $world_seed" ]; then
  echo "table1_port.sh: $out holds a map of '$(cat realism.txt)', not '$realism $world $world_seed'" >&2
  exit 1
fi

if [ -f mapbuild_args.txt ] && [ "$(cat mapbuild_args.txt)" != "${MAPBUILD_ARGS:-}" ]; then
  echo "table1_port.sh: $out holds a map built with '$(cat mapbuild_args.txt)', not '${MAPBUILD_ARGS:-}'" >&2
  exit 1
fi

if [ ! -f tiles/manifest.json ]; then
  log "survey of $world seed $world_seed, realism $realism"
  "$bin/duloc-sim" survey --world "$world" --seed "$world_seed" --realism "$realism" \
    --sweep-rate "${SURVEY_RATE:-0.5}" --duration "${SURVEY_DURATION:-9000}" --no-labels --out survey \
    --log-level warn
  log "prior map from /ins/odom"
  read -r -a mapbuild_args <<< "${MAPBUILD_ARGS:-}"
  "$bin/duloc-mapbuild" --survey survey/survey --out map.pcd --report map_report.json --log-level warn \
    "${mapbuild_args[@]}"
  echo "${MAPBUILD_ARGS:-}" > mapbuild_args.txt
  log "map accuracy against the true surfaces"
  "$bin/duloc-mapscore" --world "$world" --seed "$world_seed" --realism "$realism" --map map.pcd \
    --report map_score.json
  log "tiles"
  "$bin/duloc-tiler" --map map.pcd --tile-size 50 --out tiles --map-id "$world" --log-level warn > /dev/null
  echo "$realism $world $world_seed" > realism.txt
  rm -rf survey map.pcd
fi

dropout_args=()
for d in $dropouts; do dropout_args+=(--imu-dropout "$d"); done
for seed in "${seeds[@]}"; do
  drive="drive_$seed"
  if [ ! -f "$drive/IGV01/ground_truth.tum" ]; then
    log "drive day $seed: ${duration} s, changed $changed, dynamic $dynamic, IMU dropouts $dropouts"
    "$bin/duloc-sim" drive --world "$world" --seed "$world_seed" --day-seed "$seed" --realism "$realism" \
      --vehicles 1 --duration "$duration" --changed "$changed" --dynamic "$dynamic" "${dropout_args[@]}" \
      --no-labels --no-compress --out "$drive" --log-level warn
  fi
  for mode in $modes; do
    log "day $seed: duloc-agent replay --mode $mode"
    localize_and_score "$drive" "$mode"
    # The RTK reference has outages of seconds: poses inside them are not scored.
    "$bin/duloc-eval" --gt "$drive/IGV01/reference_rtk.tum" --est "$drive/est_$mode.tum" --max-gt-gap 0.5 \
      --json "$drive/eval_rtk_$mode.json" > /dev/null
  done
done

python3 - "$realism" "$modes" "${seeds[@]}" <<'PY'
import json, sys
realism, modes, seeds = sys.argv[1], sys.argv[2].split(), sys.argv[3:]
rows = []
print(f"World: `{realism}`. Against: `truth` = ground_truth.tum (the true IMU pose), `rtk` = reference_rtk.tum.")
print()
print("| day seed | mode | against | ATE max [m] | ATE mean [m] | horizontal max / mean [m] | vertical max / mean [m] | "
      "lateral max / mean [m] | longitudinal max / mean [m] | availability | sweep median / p99 [ms] |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for s in seeds:
    for m in modes:
        st = json.load(open(f"drive_{s}/stats_{m}.json"))
        for ref, name in (("truth", f"drive_{s}/eval_{m}.json"), ("rtk", f"drive_{s}/eval_rtk_{m}.json")):
            e = json.load(open(name))
            rows.append({"day_seed": int(s), "mode": m, "reference": ref, "realism": realism, **e,
                         "frame_ms_median": st["frame_ms_median"], "frame_ms_p99": st["frame_ms_p99"],
                         "rss_mb": st["rss_mb"]})
            print(f"| {s} | {m} | {ref} | {e['ate_max_m']:.3f} | {e['ate_mean_m']:.3f} | "
                  f"{e['ate_h_max_m']:.3f} / {e['ate_h_mean_m']:.3f} | {e['ate_v_max_m']:.3f} / {e['ate_v_mean_m']:.3f} | "
                  f"{e['lateral_max_m']:.3f} / {e['lateral_mean_m']:.3f} | "
                  f"{e['longitudinal_max_m']:.3f} / {e['longitudinal_mean_m']:.3f} | "
                  f"{100 * e['availability']:.2f} % | {st['frame_ms_median']:.1f} / {st['frame_ms_p99']:.1f} |")
# The paper's Table I, "Ours" on its three real port datasets (RTK reference).
for name, vals in (("paper Fig. 4 (d)", (0.742, 0.165, 0.236, 0.031, 0.704, 0.030)),
                   ("paper Fig. 4 (g)", (0.927, 0.200, 0.898, 0.066, 0.533, 0.025)),
                   ("paper Fig. 4 (j)", (0.553, 0.262, 0.511, 0.116, 0.472, 0.075))):
    print(f"| {name} | DuLoc | rtk | {vals[0]:.3f} | {vals[1]:.3f} | | | {vals[2]:.3f} / {vals[3]:.3f} | "
          f"{vals[4]:.3f} / {vals[5]:.3f} | | |")
print()
print("Integrity (`tools/bench/integrity.py` on `--health-out`, against the truth):")
print()
print("| day seed | mode | TRACKING poses | TRACKING > 1 m | 3-sigma coverage | NEES in 95 % band | NEES median | "
      "excursions > 0.5 m (late) | DEGRADED / LOST / CV poses |")
print("|---|---|---|---|---|---|---|---|---|")
for s in seeds:
    for m in modes:
        i = json.load(open(f"drive_{s}/integrity_{m}.json"))
        st = i["states"]
        for r in rows:
            if r["day_seed"] == int(s) and r["mode"] == m and r["reference"] == "truth":
                r["integrity"] = {k: v for k, v in i.items() if k != "excursion_list"}
        print(f"| {s} | {m} | {i['tracking_poses']} | {i['tracking_over_1m']} | {100 * i['coverage_3sigma']:.2f} % | "
              f"{100 * i['nees_in_band']:.1f} % | {i['nees_median']:.1f} | {i['excursions']} ({i['late_excursions']}) | "
              f"{st.get('DEGRADED', 0)} / {st.get('LOST', 0)} / {st.get('CV', 0)} |")
json.dump(rows, open("table1.json", "w"), indent=1)
PY
