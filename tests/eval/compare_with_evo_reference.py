#!/usr/bin/python3
"""ctest: duloc-eval's JSON against evo_reference.py on generated trajectories whose estimate stamps
coincide with ground-truth stamps (where interpolation and evo's nearest-stamp matching agree),
with and without --align. Usage: compare_with_evo_reference.py --duloc-eval PATH"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import evo_reference  # noqa: E402

START_NS = 1_700_000_000 * 1_000_000_000
GT_PERIOD_NS = 20_000_000  # 50 Hz
LENGTH_TOL_M = 1e-6
ANGLE_TOL_DEG = 1e-6


def quat_xyzw(roll, pitch, yaw):
    cr, sr = np.cos(roll / 2), np.sin(roll / 2)
    cp, sp = np.cos(pitch / 2), np.sin(pitch / 2)
    cy, sy = np.cos(yaw / 2), np.sin(yaw / 2)
    return np.stack([sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
                     cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy], axis=-1)


def ground_truth(duration_s):
    """An S-shaped drive with slopes and some roll/pitch, at 50 Hz."""
    n = int(round(duration_s * 1e9 / GT_PERIOD_NS)) + 1
    stamps = START_NS + GT_PERIOD_NS * np.arange(n, dtype=np.int64)
    t = (stamps - START_NS) * 1e-9
    yaw = 0.6 * np.sin(0.15 * t) + 0.02 * t
    speed = 4.0 + 0.5 * np.sin(0.3 * t)
    dt = GT_PERIOD_NS * 1e-9
    x = 100.0 + np.cumsum(speed * np.cos(yaw)) * dt
    y = -40.0 + np.cumsum(speed * np.sin(yaw)) * dt
    z = 1.0 + 0.4 * np.sin(0.05 * t)
    q = quat_xyzw(0.01 * np.sin(0.7 * t), 0.02 * np.cos(0.4 * t), yaw)
    return stamps, np.stack([x, y, z], axis=1), q


def quat_multiply(a, b):
    ax, ay, az, aw = np.moveaxis(a, -1, 0)
    bx, by, bz, bw = np.moveaxis(b, -1, 0)
    return np.stack([aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz],
                    axis=-1)


def write_tum(path, stamps, xyz, q):
    with open(path, "w") as f:
        f.write("# timestamp tx ty tz qx qy qz qw\n")
        for s, p, r in zip(stamps, xyz, q):
            r = r / np.linalg.norm(r)
            f.write(f"{s // 1_000_000_000}.{s % 1_000_000_000:09d} {p[0]:.9f} {p[1]:.9f} "
                    f"{p[2]:.9f} {r[0]:.12f} {r[1]:.12f} {r[2]:.12f} {r[3]:.12f}\n")


def estimate(stamps, xyz, q, rng, map_yaw, map_offset, sigma_m, sigma_yaw, keep):
    """The ground truth seen in a rotated/shifted map frame, with noise, at the kept stamps."""
    q_map = quat_xyzw(0.004, -0.003, map_yaw)
    r_map = evo_reference.rotation_matrices(q_map[None, :])[0]
    p = xyz @ r_map.T + map_offset + rng.normal(0.0, sigma_m, xyz.shape)
    noise = quat_xyzw(np.zeros(len(q)), np.zeros(len(q)), rng.normal(0.0, sigma_yaw, len(q)))
    r = quat_multiply(quat_multiply(np.broadcast_to(q_map, q.shape), q), noise)
    return stamps[keep], p[keep], r[keep]


def cases(rng):
    stamps, xyz, q = ground_truth(60.0)
    n = len(stamps)
    all_kept = np.ones(n, dtype=bool)
    # Random single drops plus a 3 s dropout: the estimate is the shorter trajectory.
    sparse = rng.random(n) > 0.1
    sparse[(stamps > START_NS + 20_000_000_000) & (stamps < START_NS + 23_000_000_000)] = False
    yield ("same_rate_noise", (stamps, xyz, q),
           estimate(stamps, xyz, q, rng, 0.0, np.zeros(3), 0.05, 0.004, all_kept))
    yield ("shifted_map_sparse", (stamps, xyz, q),
           estimate(stamps, xyz, q, rng, 0.03, np.array([1.5, -0.7, 0.2]), 0.08, 0.006, sparse))
    # Ground truth with a 2 s gap and an estimate that starts 1 s before it and runs through it
    # (the estimate is then the longer trajectory).
    gt_keep = ~((stamps > START_NS + 30_000_000_000) & (stamps < START_NS + 32_000_000_000))
    early = START_NS - 1_000_000_000 + GT_PERIOD_NS * np.arange(50, dtype=np.int64)
    est = estimate(stamps, xyz, q, rng, -0.02, np.array([-0.3, 0.4, 0.0]), 0.15, 0.01, all_kept)
    est_early = (np.concatenate([early, est[0]]),
                 np.concatenate([np.repeat(est[1][:1], 50, axis=0), est[1]]),
                 np.concatenate([np.repeat(est[2][:1], 50, axis=0), est[2]]))
    yield ("gt_gap_early_start", (stamps[gt_keep], xyz[gt_keep], q[gt_keep]), est_early)


def compare(name, ours, reference):
    failures = []
    for key, expected in reference.items():
        if key == "align_translation_m":
            continue
        if key not in ours:
            failures.append(f"{name}: key {key} missing")
            continue
        if key == "poses":
            ok = ours[key] == expected
        else:
            tol = ANGLE_TOL_DEG if key.endswith("_deg") else LENGTH_TOL_M
            ok = abs(ours[key] - expected) <= tol
        status = "ok " if ok else "BAD"
        print(f"  {status} {key:22s} duloc-eval {ours[key]!r:>24}  reference {expected!r:>24}")
        if not ok:
            failures.append(f"{name}: {key} differs: {ours[key]} vs {expected}")
    return failures


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--duloc-eval", required=True)
    args = parser.parse_args()
    rng = np.random.default_rng(20261213)
    workdir = tempfile.mkdtemp(prefix=f"duloc_eval_evo_{os.getpid()}_")
    failures = []
    try:
        for name, gt, est in cases(rng):
            gt_path = os.path.join(workdir, f"{name}_gt.tum")
            est_path = os.path.join(workdir, f"{name}_est.tum")
            write_tum(gt_path, *gt)
            write_tum(est_path, *est)
            for align in (False, True):
                label = f"{name}{' --align' if align else ''}"
                print(label)
                json_path = os.path.join(workdir, "out.json")
                command = [args.duloc_eval, "--gt", gt_path, "--est", est_path, "--json", json_path]
                subprocess.run(command + (["--align"] if align else []), check=True,
                               stdout=subprocess.DEVNULL)
                with open(json_path) as f:
                    ours = json.load(f)
                reference = evo_reference.evaluate(gt_path, est_path, align=align)
                failures += compare(label, ours, reference)
    finally:
        shutil.rmtree(workdir)
    if failures:
        print("\n".join(failures), file=sys.stderr)
        return 1
    print("duloc-eval matches the evo reference")
    return 0


if __name__ == "__main__":
    sys.exit(main())
