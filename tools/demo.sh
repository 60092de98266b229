#!/usr/bin/env bash
# The main job: installs dependencies, builds, simulates a short drive in the port world and
# summarises what it made (bags, ground truth, world description, simulator speed).
# Works from any current directory. Output goes to DULOC_DEMO_OUT (default: out/demo in the repo).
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
cmake --build "$build" -j "$jobs" --target duloc-sim duloc-bag duloc-eval >/dev/null

rm -rf "$out"
mkdir -p "$out"
echo "demo: simulating a 30 s drive of 2 IGVs in the port world (changed 0.3, 10 other vehicles)"
"$build/bin/duloc-sim" drive --world port --seed 7 --vehicles 2 --duration 30 --changed 0.3 \
  --dynamic 10 --imu-dropout 12:3 --out "$out" --stats "$out/sim_stats.json"

for bag in "$out"/IGV*/; do
  echo
  echo "demo: $(basename "$bag")"
  "$build/bin/duloc-bag" info "$bag"
done
python=/usr/bin/python3
[ -x "$python" ] || python=python3
"$python" "$root/tools/plot/plot_world.py" --world "$out/world.json" \
  --tum "$out/IGV01/ground_truth.tum" --tum "$out/IGV02/ground_truth.tum" --out "$out/port_map.png"
"$python" - "$out/sim_stats.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print()
print(f"demo: simulated {s['duration_s']:.0f} s for {s['vehicles']} vehicles in {s['simulate_s']:.1f} s "
      f"(real-time factor {s['real_time_factor']:.1f}, setup {s['setup_s']:.1f} s)")
print(f"demo: {s['sweeps']} sweeps, {s['points_per_sweep_mean']:.0f} points per sweep, "
      f"{s['rays_per_s'] / 1e6:.1f} M rays/s, {sum(s['bag_bytes']) / 2**20:.0f} MiB of bags")
PY
echo "demo: world $out/world.json, map with trajectories $out/port_map.png,"
echo "demo: ground truth $out/IGV01/ground_truth.tum, figures $out/sim_stats.json"
