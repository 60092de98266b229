#!/usr/bin/python3
# (Debian's interpreter: python3-numpy and python3-matplotlib are installed for it, not for
# whatever `python3` comes first on PATH.)
"""Plots estimated trajectories against ground truth (as the DuLoc paper's Fig. 4): a top-down view
of the paths, and the translation, lateral and longitudinal error over time.

Errors follow duloc-eval without --align: the ground truth (T_map_imu, TUM) is interpolated at each
estimate stamp; lateral/longitudinal are the error on the ground truth heading's left normal and
direction. Estimates outside the ground truth or inside ground-truth gaps are left out.

  plot_trajectory.py --gt gt.tum --est a.tum [--est b.tum] [--label A --label B] --out fig.png
"""

import argparse
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as error:
    sys.exit(f"plot_trajectory.py: {error}; it needs numpy and matplotlib "
             "(Debian: apt-get install python3-numpy python3-matplotlib)")

AVAILABILITY_THRESHOLD_M = 0.2  # duloc-eval's default


class InputError(Exception):
    pass


def parse_stamp_ns(text):
    negative = text.startswith("-")
    whole, _, fraction = text.lstrip("-").partition(".")
    if not (whole or fraction) or not (whole or "0").isdigit() or not (fraction or "0").isdigit():
        raise ValueError(f"bad timestamp '{text}'")
    value = int(whole or "0") * 1_000_000_000 + int((fraction + "000000000")[:9])
    return -value if negative else value


def read_tum(path):
    """(stamps_ns int64 (n,), xyz (n,3), quat_xyzw (n,4)); InputError naming file:line."""
    stamps, rows = [], []
    try:
        with open(path) as f:
            for number, line in enumerate(f, start=1):
                fields = line.split()
                if not fields or fields[0].startswith("#"):
                    continue
                try:
                    if len(fields) != 8:
                        raise ValueError("expected 'timestamp tx ty tz qx qy qz qw'")
                    stamps.append(parse_stamp_ns(fields[0]))
                    rows.append([float(v) for v in fields[1:]])
                except ValueError as error:
                    raise InputError(f"{path}:{number}: {error}") from None
    except OSError as error:
        raise InputError(f"cannot read trajectory file '{path}': {error.strerror}") from None
    if not rows:
        raise InputError(f"{path}: no poses")
    stamps = np.array(stamps, dtype=np.int64)
    if np.any(np.diff(stamps) <= 0):
        raise InputError(f"{path}: timestamps do not increase")
    data = np.array(rows)
    return stamps, data[:, 0:3], data[:, 3:7]


def yaw_of(quat_xyzw):
    x, y, z, w = quat_xyzw.T
    return np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def errors_against(gt, est, max_gt_gap_ns):
    """Per scored estimate: time [s since GT start], translation, lateral, longitudinal [m]."""
    gt_ns, gt_xyz, gt_q = gt
    est_ns, est_xyz, _ = est
    inside = (est_ns >= gt_ns[0]) & (est_ns <= gt_ns[-1])
    after = np.clip(np.searchsorted(gt_ns, est_ns, side="left"), 1, len(gt_ns) - 1)
    exact = gt_ns[np.minimum(np.searchsorted(gt_ns, est_ns), len(gt_ns) - 1)] == est_ns
    short_gap = (gt_ns[after] - gt_ns[after - 1]) <= max_gt_gap_ns
    scored = inside & (exact | short_gap)
    # Linear interpolation of position and (unwrapped) yaw between the GT neighbours.
    t = est_ns.astype(np.float64)
    g = gt_ns.astype(np.float64)
    p_gt = np.stack([np.interp(t, g, gt_xyz[:, k]) for k in range(3)], axis=1)
    yaw_gt = np.interp(t, g, np.unwrap(yaw_of(gt_q)))
    e = (est_xyz - p_gt)[scored]
    yaw_gt = yaw_gt[scored]
    longitudinal = e[:, 0] * np.cos(yaw_gt) + e[:, 1] * np.sin(yaw_gt)
    lateral = -e[:, 0] * np.sin(yaw_gt) + e[:, 1] * np.cos(yaw_gt)
    time_s = (est_ns[scored] - gt_ns[0]) * 1e-9
    return time_s, np.linalg.norm(e, axis=1), lateral, longitudinal


def with_breaks(time_s, *series):
    """NaN-separated copies so dropouts show as gaps instead of straight lines across them."""
    if len(time_s) < 3:
        return (time_s, *series)
    steps = np.diff(time_s)
    breaks = np.nonzero(steps > 5.0 * np.median(steps))[0] + 1
    return tuple(np.insert(np.asarray(s, dtype=float), breaks, np.nan) for s in (time_s, *series))


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--gt", required=True, help="ground-truth trajectory (TUM, T_map_imu)")
    parser.add_argument("--est", required=True, action="append", help="estimate (repeatable)")
    parser.add_argument("--label", action="append", default=[],
                        help="legend label of each --est, in order (default: file name)")
    parser.add_argument("--out", required=True, help="output image (PNG)")
    parser.add_argument("--title", default="", help="figure title")
    parser.add_argument("--max-gt-gap", type=float, default=0.1,
                        help="longest ground-truth interval [s] interpolated across")
    args = parser.parse_args(argv)
    if len(args.label) > len(args.est):
        parser.error(f"{len(args.label)} --label for {len(args.est)} --est")
    args.label += [os.path.basename(p) for p in args.est[len(args.label):]]
    return args


def plot(args):
    gt = read_tum(args.gt)
    max_gap_ns = int(round(args.max_gt_gap * 1e9))
    fig = plt.figure(figsize=(14, 7.5), constrained_layout=True)
    grid = fig.add_gridspec(3, 2, width_ratios=[1.1, 1.0])
    top = fig.add_subplot(grid[:, 0])
    panels = [fig.add_subplot(grid[0, 1])]
    panels += [fig.add_subplot(grid[k, 1], sharex=panels[0]) for k in (1, 2)]

    top.plot(gt[1][:, 0], gt[1][:, 1], color="black", lw=2.0, ls="--", label="ground truth")
    top.plot(gt[1][0, 0], gt[1][0, 1], "o", color="black", ms=7, label="start")
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for index, (path, label) in enumerate(zip(args.est, args.label)):
        est = read_tum(path)
        color = colors[index % len(colors)]
        time_s, translation, lateral, longitudinal = errors_against(gt, est, max_gap_ns)
        if len(time_s) == 0:
            raise InputError(f"{path}: no pose overlaps the ground truth '{args.gt}' in time")
        _, est_x, est_y = with_breaks((est[0] - gt[0][0]) * 1e-9, est[1][:, 0], est[1][:, 1])
        top.plot(est_x, est_y, color=color, lw=1.2, label=label)
        broken = with_breaks(time_s, translation, lateral, longitudinal)
        for panel, values in zip(panels, broken[1:]):
            panel.plot(broken[0], values, color=color, lw=1.0, label=label)

    top.set_aspect("equal", adjustable="datalim")
    top.set_xlabel("x [m] (map)")
    top.set_ylabel("y [m] (map)")
    top.set_title("top-down trajectory")
    top.grid(True, alpha=0.3)
    top.legend(loc="best")
    panels[0].axhline(AVAILABILITY_THRESHOLD_M, color="grey", ls=":", lw=1.0,
                      label=f"{AVAILABILITY_THRESHOLD_M} m threshold")
    ylabels = ["translation error [m]", "lateral error [m]\n(+ left)",
               "longitudinal error [m]\n(+ ahead)"]
    for panel, ylabel in zip(panels, ylabels):
        panel.set_ylabel(ylabel)
        panel.grid(True, alpha=0.3)
    for panel in panels[1:]:
        panel.axhline(0.0, color="grey", lw=0.8)
    panels[0].set_ylim(bottom=0.0)
    panels[0].legend(loc="upper right", fontsize="small")
    for panel in panels[:2]:
        panel.tick_params(labelbottom=False)
    panels[2].set_xlabel("time since ground-truth start [s]")
    if args.title:
        fig.suptitle(args.title)
    fig.savefig(args.out, dpi=110)
    plt.close(fig)


def main(argv=None):
    args = parse_args(argv)
    try:
        plot(args)
    except InputError as error:
        print(f"plot_trajectory.py: error: {error}", file=sys.stderr)
        return 1
    except OSError as error:
        print(f"plot_trajectory.py: error: cannot write '{args.out}': {error.strerror}",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
