#!/usr/bin/python3
"""ctest: tools/plot/plot_trajectory.py writes a readable PNG for two estimates against ground
truth, and fails with a message naming the file on bad input.
Usage: check_plot_trajectory.py --script PATH [--keep DIR]"""

import argparse
import os
import shutil
import struct
import subprocess
import sys
import tempfile

import numpy as np

START_S = 1_700_000_000


def write_tum(path, t, xyz, yaw):
    with open(path, "w") as f:
        for ti, p, y in zip(t, xyz, yaw):
            ns = int(round(ti * 1e9))
            f.write(f"{START_S + ns // 1_000_000_000}.{ns % 1_000_000_000:09d} "
                    f"{p[0]:.6f} {p[1]:.6f} {p[2]:.6f} 0 0 {np.sin(y / 2):.9f} {np.cos(y / 2):.9f}\n")


def drive(t):
    """A 60 m radius turn followed by a straight: positions and heading."""
    yaw = np.minimum(t, 30.0) * 5.0 / 60.0
    x = np.where(t < 30, 60 * np.sin(yaw), 60 * np.sin(2.5) + 5 * (t - 30) * np.cos(2.5))
    y = np.where(t < 30, 60 * (1 - np.cos(yaw)), 60 * (1 - np.cos(2.5)) + 5 * (t - 30) * np.sin(2.5))
    return np.stack([x, y, np.full_like(t, 0.8)], axis=1), yaw


def png_size(path):
    with open(path, "rb") as f:
        header = f.read(24)
    if header[:8] != b"\x89PNG\r\n\x1a\n" or header[12:16] != b"IHDR":
        raise AssertionError(f"{path} is not a PNG")
    return struct.unpack(">II", header[16:24])


def run(script, *arguments):
    return subprocess.run([sys.executable, script, *arguments], capture_output=True, text=True)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--script", required=True)
    parser.add_argument("--keep", help="also copy the figure here, to look at it")
    args = parser.parse_args()
    rng = np.random.default_rng(7)
    workdir = tempfile.mkdtemp(prefix=f"duloc_plot_{os.getpid()}_")
    try:
        t_gt = np.arange(0, 45.0001, 0.02)
        xyz, yaw = drive(t_gt)
        write_tum(os.path.join(workdir, "gt.tum"), t_gt, xyz, yaw)
        # 100 Hz estimate with noise and a lateral bias; 20 Hz one with a 4 s dropout.
        t_a = np.arange(0, 45.0001, 0.01)
        xyz_a, yaw_a = drive(t_a)
        left = np.stack([-np.sin(yaw_a), np.cos(yaw_a), 0 * yaw_a], axis=1)
        xyz_a += 0.05 * left + rng.normal(0, 0.02, xyz_a.shape)
        write_tum(os.path.join(workdir, "a.tum"), t_a, xyz_a, yaw_a)
        t_b = np.arange(2.0, 45.0001, 0.05)
        t_b = t_b[(t_b < 20) | (t_b > 24)]
        xyz_b, yaw_b = drive(t_b)
        xyz_b[:, 0] += 0.1 * np.sin(0.2 * t_b)
        write_tum(os.path.join(workdir, "b.tum"), t_b, xyz_b, yaw_b)

        out = os.path.join(workdir, "fig.png")
        result = run(args.script, "--gt", os.path.join(workdir, "gt.tum"),
                     "--est", os.path.join(workdir, "a.tum"), "--label", "100 Hz, lateral bias",
                     "--est", os.path.join(workdir, "b.tum"), "--label", "20 Hz, dropout",
                     "--out", out, "--title", "plot_trajectory.py test")
        if result.returncode != 0:
            raise AssertionError(f"plot failed: {result.stderr}")
        width, height = png_size(out)
        if width < 800 or height < 500 or os.path.getsize(out) < 20_000:
            raise AssertionError(f"figure too small: {width}x{height}, {os.path.getsize(out)} B")
        print(f"wrote {width}x{height} PNG, {os.path.getsize(out)} bytes")
        if args.keep:
            shutil.copy(out, args.keep)

        missing = os.path.join(workdir, "missing.tum")
        result = run(args.script, "--gt", os.path.join(workdir, "gt.tum"), "--est", missing,
                     "--out", os.path.join(workdir, "bad.png"))
        if result.returncode == 0 or missing not in result.stderr:
            raise AssertionError(f"missing file not reported: {result.returncode} {result.stderr}")
        with open(os.path.join(workdir, "bad.tum"), "w") as f:
            f.write("# header\n1700000000.0 1 2 3 0 0 0 1\n1700000000.1 1 2\n")
        result = run(args.script, "--gt", os.path.join(workdir, "bad.tum"), "--est",
                     os.path.join(workdir, "a.tum"), "--out", os.path.join(workdir, "bad.png"))
        if result.returncode == 0 or "bad.tum:3" not in result.stderr:
            raise AssertionError(f"malformed line not reported: {result.stderr}")
        if os.path.exists(os.path.join(workdir, "bad.png")):
            raise AssertionError("a figure was written for bad input")
    finally:
        shutil.rmtree(workdir)
    print("plot_trajectory.py ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
