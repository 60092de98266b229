#!/usr/bin/env bash
# Integrity of duloc-agent on the hard days of the port: the drive day with --changed 0.6, 0.8 and
# 1.0 (that share of the container slots added, removed or moved since the survey) and with a 12 s
# LiDAR blackout, each with today's IMU dropouts, in each mode; scored by tools/bench/integrity.py
# on --health-out against the truth. Reuses the survey, map and tiles of a tools/bench/table1_port.sh
# OUT_DIR (run that first, same REALISM / WORLD / WORLD_SEED).
#
#   tools/bench/integrity_port.sh BUILD_BIN OUT_DIR [DAY_SEED]
#
# Environment: REALISM (real), WORLD (port), WORLD_SEED (3), DURATION (600 s), DYNAMIC (20),
# MODES ("dual lio map"). Prints a Markdown table; writes OUT_DIR/integrity.json.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=localize_and_score.sh
source "$here/localize_and_score.sh"
bin=$(cd "${1:?usage: integrity_port.sh BUILD_BIN OUT_DIR [DAY_SEED]}" && pwd)
out=${2:?usage: integrity_port.sh BUILD_BIN OUT_DIR [DAY_SEED]}
day=${3:-11}
realism=${REALISM:-real}
world=${WORLD:-port}
world_seed=${WORLD_SEED:-3}
modes=${MODES:-"dual lio map"}
cd "$out"
[ -f tiles/manifest.json ] || { echo "integrity_port.sh: no tiles in $out: run table1_port.sh first" >&2; exit 1; }
[ "$(cat realism.txt)" = "$realism $world $world_seed" ] ||
  { echo "integrity_port.sh: $out holds '$(cat realism.txt)', not '$realism $world $world_seed'" >&2; exit 1; }
log() { echo "[$(date +%H:%M:%S)] $*" >&2; }
cases=("changed_0.6:--changed 0.6" "changed_0.8:--changed 0.8" "changed_1.0:--changed 1.0"
       "blackout_12s:--changed 0.3 --lidar-dropout 300:12")
for entry in "${cases[@]}"; do
  name=${entry%%:*}
  read -r -a args <<< "${entry#*:}"
  drive="integrity_${name}_$day"
  if [ ! -f "$drive/IGV01/ground_truth.tum" ]; then
    log "drive $name, day $day"
    "$bin/duloc-sim" drive --world "$world" --seed "$world_seed" --day-seed "$day" --realism "$realism" \
      --vehicles 1 --duration "${DURATION:-600}" --dynamic "${DYNAMIC:-20}" --imu-dropout 150:5 --imu-dropout 420:5 \
      "${args[@]}" --no-labels --no-compress --out "$drive" --log-level warn
  fi
  for mode in $modes; do
    log "$name: duloc-agent replay --mode $mode"
    localize_and_score "$drive" "$mode"
  done
done

python3 - "$day" "$modes" "${cases[@]%%:*}" <<'PY'
import json, sys
day, modes, names = sys.argv[1], sys.argv[2].split(), sys.argv[3:]
rows = []
print("| drive | mode | ATE mean / max [m] | TRACKING > 1 m | 3-sigma coverage | NEES in 95 % band | "
      "excursions > 0.5 m (late) | TRACKING / DEGRADED / LOST / CV poses |")
print("|---|---|---|---|---|---|---|---|")
for name in names:
    for m in modes:
        d = f"integrity_{name}_{day}"
        e, i = json.load(open(f"{d}/eval_{m}.json")), json.load(open(f"{d}/integrity_{m}.json"))
        st = i["states"]
        rows.append({"drive": name, "day_seed": int(day), "mode": m, "ate_mean_m": e["ate_mean_m"],
                     "ate_max_m": e["ate_max_m"], **{k: v for k, v in i.items() if k != "excursion_list"}})
        print(f"| {name} | {m} | {e['ate_mean_m']:.3f} / {e['ate_max_m']:.3f} | {i['tracking_over_1m']} | "
              f"{100 * i['coverage_3sigma']:.2f} % | {100 * i['nees_in_band']:.1f} % | {i['excursions']} "
              f"({i['late_excursions']}) | {st.get('TRACKING', 0)} / {st.get('DEGRADED', 0)} / {st.get('LOST', 0)} / "
              f"{st.get('CV', 0)} |")
json.dump(rows, open("integrity.json", "w"), indent=1)
PY
