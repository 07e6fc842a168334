#!/usr/bin/python3
"""The particles' lateral profile (paper Fig. 14: particles drift to the walls and fall there):
for each run directory, over the snapshots in a time window, the particles in each of BINS
columns across the width, and their mean vertical velocity (the down-flow at the walls is where
it turns negative). Runs are grouped by LABEL=DIR,DIR,...; each group's profile is the mean over
its runs with the standard error s / sqrt(n) between runs. Prints a Markdown table of the wall
columns (the outermost bins on both sides, folded) against the core, and draws OUT.png (Debian's
python3-h5py and python3-matplotlib).

Usage: lateral_profile.py [--window T0 T1] [--bins N] [--out OUT.png] LABEL=DIR[,DIR...] ...
"""
import argparse
import glob
import math
import os

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def run_profile(run_dir, window, bins):
    """Particles per bin (mean per snapshot) and the mean vertical velocity per bin."""
    count = np.zeros(bins)
    momentum = np.zeros(bins)
    snapshots = 0
    for path in sorted(glob.glob(os.path.join(run_dir, "snapshots", "snap_*.h5"))):
        with h5py.File(path, "r") as f:
            t = f.attrs["time_s"]
            if not window[0] <= t <= window[1]:
                continue
            width = f.attrs["domain_width_m"]
            xy = f["particles/position"][...]
            velocity = f["particles/velocity"][...]
        column = np.clip((xy[:, 0] / width * bins).astype(int), 0, bins - 1)
        count += np.bincount(column, minlength=bins)
        momentum += np.bincount(column, weights=velocity[:, 1], minlength=bins)
        snapshots += 1
    if snapshots == 0:
        raise SystemExit(f"{run_dir}: no snapshot in the window {window[0]}-{window[1]} s")
    with np.errstate(invalid="ignore", divide="ignore"):
        mean_velocity = np.where(count > 0, momentum / count, np.nan)
    return count / snapshots, mean_velocity, momentum / snapshots, width


def mean_and_error(rows):
    rows = np.array(rows)
    mean = np.nanmean(rows, axis=0)
    n = rows.shape[0]
    error = np.nanstd(rows, axis=0, ddof=1) / math.sqrt(n) if n > 1 else np.zeros_like(mean)
    return mean, error


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--window", nargs=2, type=float, default=(0.4, 1.2))
    parser.add_argument("--bins", type=int, default=22)
    parser.add_argument("--out")
    parser.add_argument("groups", nargs="+", metavar="LABEL=DIR[,DIR...]")
    args = parser.parse_args()
    fig, (ax_count, ax_velocity) = plt.subplots(1, 2, figsize=(10, 4))
    print("| runs | seeds | particles in the 2 wall columns (per snapshot) | their mean v (m/s) "
          "| core mean v (m/s) | downward solids flux in the wall columns (particles m/s) |")
    print("| --- | --- | --- | --- | --- | --- |")
    for group in args.groups:
        label, _, dirs = group.partition("=")
        profiles = [run_profile(d, args.window, args.bins) for d in dirs.split(",")]
        width = profiles[0][3]
        centres = (np.arange(args.bins) + 0.5) / args.bins * width * 100.0
        count, count_error = mean_and_error([p[0] for p in profiles])
        velocity, velocity_error = mean_and_error([p[1] for p in profiles])
        walls = [0, args.bins - 1]
        core = list(range(args.bins // 4, args.bins - args.bins // 4))
        wall_count = [p[0][walls].sum() for p in profiles]
        wall_velocity = [p[2][walls].sum() / p[0][walls].sum() for p in profiles]
        core_velocity = [p[2][core].sum() / p[0][core].sum() for p in profiles]
        wall_flux = [p[2][walls].sum() for p in profiles]

        def cell(values, digits):
            m, e = mean_and_error([[v] for v in values])
            return f"{m[0]:.{digits}f} ± {e[0]:.{digits}f}"

        print(f"| {label} | {len(profiles)} | {cell(wall_count, 1)} | {cell(wall_velocity, 3)} "
              f"| {cell(core_velocity, 3)} | {cell(wall_flux, 1)} |")
        ax_count.errorbar(centres, count, yerr=count_error, label=label, capsize=2)
        ax_velocity.errorbar(centres, velocity, yerr=velocity_error, label=label, capsize=2)
    ax_count.set(xlabel="x (cm)", ylabel="particles per column",
                 title=f"particles across the width, {args.window[0]}-{args.window[1]} s")
    ax_velocity.axhline(0.0, color="grey", linewidth=0.5)
    ax_velocity.set(xlabel="x (cm)", ylabel="mean vertical velocity (m/s)",
                    title="their mean vertical velocity")
    for ax in (ax_count, ax_velocity):
        ax.legend()
    fig.tight_layout()
    if args.out:
        fig.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
