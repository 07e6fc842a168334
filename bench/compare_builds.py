#!/usr/bin/python3
"""Stage shares and speed of two riser builds on the same case, measured in one run: the builds
take turns (A B A B ...), so that both see the same machine load. Reads each run's results.h5.

Usage: compare_builds.py RISER_BEFORE RISER_AFTER [--case preset:inelastic] [--end 0.2] [--repeats 3]
Prints a Markdown table: median wall time, simulated seconds per wall second, SIMPLE
iterations per step and the share of each stage, for each build, and the ratio."""
import argparse
import statistics
import subprocess
import tempfile

import h5py

STAGES = ["forces", "collisions", "sources", "gas", "observers"]


def run(riser, case, end_s, directory):
    patch = '{"time": {"end_s": %r}, "output": {"snapshot_interval_s": %r, "checkpoint_interval_s": %r}}' % (
        end_s, end_s, end_s)
    subprocess.run([riser, "run", case, "--set", patch, "--dir", directory, "--quiet"], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with h5py.File(f"{directory}/results.h5") as f:
        a = f.attrs
        stages = {s: float(a[f"stage_{s}_s"]) for s in STAGES}
        return {"wall_s": float(a["wall_time_s"]), "simulated_s": float(a["simulated_time_s"]),
                "iterations": float(a["mean_simple_iterations"]), "stages": stages}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("--case", default="preset:inelastic")
    parser.add_argument("--end", type=float, default=0.2)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    results = {"before": [], "after": []}
    with tempfile.TemporaryDirectory() as work:
        for k in range(args.repeats):
            for label, riser in (("before", args.before), ("after", args.after)):
                results[label].append(run(riser, args.case, args.end, f"{work}/{label}{k}"))
    print(f"{args.case} to {args.end:g} s, {args.repeats} runs of each build taking turns\n")
    print("| build | wall s (median) | sim-s per wall-s | SIMPLE its/step | " + " | ".join(STAGES) + " |")
    print("|---|---|---|---|" + "---|" * len(STAGES))
    medians = {}
    for label, runs in results.items():
        wall = statistics.median(r["wall_s"] for r in runs)
        medians[label] = wall
        total = {s: statistics.median(r["stages"][s] for r in runs) for s in STAGES}
        whole = sum(total.values())
        shares = " | ".join(f"{100 * total[s] / whole:.1f}% ({total[s]:.2f} s)" for s in STAGES)
        print(f"| {label} | {wall:.2f} | {runs[0]['simulated_s'] / wall:.4f} | {runs[0]['iterations']:.2f} | {shares} |")
    print(f"\nspeed-up (median wall before / after): {medians['before'] / medians['after']:.2f}")


if __name__ == "__main__":
    main()
