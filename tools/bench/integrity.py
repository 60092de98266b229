#!/usr/bin/env python3
"""Integrity of an estimate against the truth: what the agent said of itself (duloc-agent
replay --health-out CSV: stamp_ns,state,sigma_h_m,sigma_v_m per output pose) scored against its true error.

  integrity.py --gt ground_truth.tum --est est.tum --health health.csv [--json out.json]

Per output pose the true error e = p_est - p_gt (ground truth interpolated linearly; poses outside
it are not scored). Figures (the issue's integrity targets):
  tracking_over_1m        TRACKING poses whose horizontal error exceeds 1.0 m (must be 0)
  coverage_3sigma         share of TRACKING poses with e_h <= 3 sigma_h (target >= 0.99)
  excursions              stretches with e_h > 0.5 m; each must be DEGRADED or LOST within 2 s of its
                          start (late_excursions counts those that were not)
  nees_in_band            share of TRACKING poses whose NEES (e_h^2 / sigma_h^2 + e_v^2 / sigma_v^2, 3 dof;
                          sigma_h is the larger horizontal axis, so this NEES is a lower bound)
                          lies in the 95 % chi-square band [0.216, 9.348]
  nees_median             its median (3 for a consistent filter)
No third-party modules: runs wherever Python 3 does.
"""
import argparse
import bisect
import json
import math
import sys

CHI2_3DOF_95 = (0.2158, 9.3484)
BAD_STATES = ("DEGRADED", "LOST")


def load_tum(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            v = line.split()
            rows.append((float(v[0]), float(v[1]), float(v[2]), float(v[3])))
    if not rows:
        sys.exit(f"integrity.py: {path}: no poses")
    return rows


def load_health(path):
    rows = []
    with open(path) as f:
        header = f.readline().strip()
        if header != "stamp_ns,state,sigma_h_m,sigma_v_m":
            sys.exit(f"integrity.py: {path}: unexpected header '{header}'")
        for n, line in enumerate(f, start=2):
            v = line.strip().split(",")
            if len(v) != 4:
                sys.exit(f"integrity.py: {path}:{n}: expected 4 columns")
            rows.append((int(v[0]) * 1e-9, v[1], float(v[2]), float(v[3])))
    return rows


def interpolate(gt, stamps, t):
    i = bisect.bisect_left(stamps, t)
    if i <= 0 or i >= len(gt):
        return None
    a, b = gt[i - 1], gt[i]
    if b[0] - a[0] > 0.5:  # a gap in the reference: not scored
        return None
    f = (t - a[0]) / (b[0] - a[0])
    return tuple(a[k] + f * (b[k] - a[k]) for k in (1, 2, 3))


def score(gt, est, health, excursion_m=0.5, flag_within_s=2.0, tracking_limit_m=1.0):
    if len(est) != len(health):
        sys.exit(f"integrity.py: {len(est)} poses but {len(health)} health rows")
    stamps = [g[0] for g in gt]
    samples = []  # (t, state, e_h, e_v, sigma_h, sigma_v)
    for pose, row in zip(est, health):
        if abs(pose[0] - row[0]) > 1e-6:
            sys.exit(f"integrity.py: pose at {pose[0]:.9f} s has a health row at {row[0]:.9f} s")
        truth = interpolate(gt, stamps, pose[0])
        if truth is None:
            continue
        e_h = math.hypot(pose[1] - truth[0], pose[2] - truth[1])
        samples.append((pose[0], row[1], e_h, abs(pose[3] - truth[2]), row[2], row[3]))
    tracking = [s for s in samples if s[1] == "TRACKING"]
    covered = sum(1 for s in tracking if s[2] <= 3.0 * s[4])
    nees = sorted(s[2] ** 2 / max(s[4], 1e-9) ** 2 + s[3] ** 2 / max(s[5], 1e-9) ** 2 for s in tracking)
    in_band = sum(1 for v in nees if CHI2_3DOF_95[0] <= v <= CHI2_3DOF_95[1])
    excursions = []
    k = 0
    while k < len(samples):
        if samples[k][2] <= excursion_m:
            k += 1
            continue
        start = samples[k][0]
        flagged_at = None
        peak = 0.0
        while k < len(samples) and samples[k][2] > excursion_m:
            peak = max(peak, samples[k][2])
            if flagged_at is None and samples[k][1] in BAD_STATES:
                flagged_at = samples[k][0]
            k += 1
        # Flagged just before it began (the guard saw it coming) counts as in time.
        if flagged_at is None:
            j = bisect.bisect_left([s[0] for s in samples], start)
            for s in samples[max(0, j - int(flag_within_s * 100)):j]:
                if s[1] in BAD_STATES:
                    flagged_at = start
        delay = None if flagged_at is None else flagged_at - start
        excursions.append({"start_s": start, "end_s": samples[k - 1][0], "peak_m": peak, "flag_delay_s": delay})
    late = [e for e in excursions if e["flag_delay_s"] is None or e["flag_delay_s"] > flag_within_s]
    states = {}
    for s in samples:
        states[s[1]] = states.get(s[1], 0) + 1
    return {
        "poses_scored": len(samples),
        "states": states,
        "tracking_poses": len(tracking),
        "tracking_over_1m": sum(1 for s in tracking if s[2] > tracking_limit_m),
        "tracking_max_error_h_m": max((s[2] for s in tracking), default=0.0),
        "coverage_3sigma": covered / len(tracking) if tracking else 1.0,
        "nees_in_band": in_band / len(nees) if nees else 1.0,
        "nees_median": nees[len(nees) // 2] if nees else 0.0,
        "sigma_h_median_m": sorted(s[4] for s in tracking)[len(tracking) // 2] if tracking else 0.0,
        "excursions": len(excursions),
        "late_excursions": len(late),
        "excursion_list": excursions[:50],
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--gt", required=True, help="ground truth (or reference) TUM file")
    parser.add_argument("--est", required=True, help="the agent's TUM output (--out)")
    parser.add_argument("--health", required=True, help="the agent's --health-out CSV")
    parser.add_argument("--json", help="write the figures here")
    args = parser.parse_args()
    result = score(load_tum(args.gt), load_tum(args.est), load_health(args.health))
    text = json.dumps(result, indent=1)
    if args.json:
        with open(args.json, "w") as f:
            f.write(text + "\n")
    brief = {k: v for k, v in result.items() if k != "excursion_list"}
    print(json.dumps(brief))


if __name__ == "__main__":
    main()
