# Sourced by the port benchmarks (table1_port.sh, integrity_port.sh): one drive's bag localized by
# duloc-agent in one mode against the tiles in the working directory, then scored against the true
# pose by duloc-eval and, on --health-out, by integrity.py. Needs $bin (the build's bin directory)
# and $here (tools/bench).
#
#   localize_and_score DRIVE_DIR MODE
#
# Writes DRIVE_DIR/{est,stats,health,eval,integrity}_MODE.*.
localize_and_score() {
  local drive=$1 mode=$2
  "$bin/duloc-agent" replay --bag "$drive/IGV01" --tiles tiles --mode "$mode" --out "$drive/est_$mode.tum" \
    --stats "$drive/stats_$mode.json" --health-out "$drive/health_$mode.csv" --log-level warn
  "$bin/duloc-eval" --gt "$drive/IGV01/ground_truth.tum" --est "$drive/est_$mode.tum" \
    --json "$drive/eval_$mode.json" > /dev/null
  python3 "$here/integrity.py" --gt "$drive/IGV01/ground_truth.tum" --est "$drive/est_$mode.tum" \
    --health "$drive/health_$mode.csv" --json "$drive/integrity_$mode.json" > /dev/null
}
