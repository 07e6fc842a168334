#!/usr/bin/python3
"""Whether two riser builds give the same riser statistically: the reference case (or CASE) run
with seeds 1..N by each build, and for each statistic the difference of the two seed means
against the standard error of that difference. A change that alters results beyond round-off
(a different rounding of the drag, an iterative pressure solve) must leave every statistic
within 2 standard errors. The builds run two at a time (one of each, same seed), so that both
see the same machine.

Usage: compare_statistics.py RISER_BEFORE RISER_AFTER [--case preset:inelastic] [--seeds 8]
                             [--from 0.6] [--set JSON]
Statistics: time means from --from (s) to the end of the series columns below, and the
particles in the riser at the end. Prints a Markdown table: mean and standard error of the mean
of each build, the difference over its standard error."""
import argparse
import csv
import json
import math
import statistics
import subprocess
import tempfile

COLUMNS = ["particles_in_riser[1]", "solids_mass[kg]", "solids_outflow_rate[kg/s]",
           "mean_vertical_velocity_sand[m/s]", "cluster_particle_fraction[1]",
           "mean_slip_velocity[m/s]", "pressure_drop[Pa]", "pair_collisions[1]",
           "particle_kinetic_energy[J]"]


def time_means(series_csv, from_s):
    with open(series_csv) as f:
        rows = list(csv.DictReader(f))
    late = [r for r in rows if float(r["time_s"]) >= from_s]
    means = {c: statistics.fmean(float(r[c]) for r in late) for c in COLUMNS}
    means["particles at the end"] = float(rows[-1]["particles_in_riser[1]"])
    return means


def start(riser, case, seed, patch, directory):
    merged = dict(patch)
    merged["seed"] = seed
    return subprocess.Popen([riser, "run", case, "--set", json.dumps(merged), "--dir", directory,
                             "--quiet"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("--case", default="preset:inelastic")
    parser.add_argument("--seeds", type=int, default=8)
    parser.add_argument("--from", dest="from_s", type=float, default=0.6)
    parser.add_argument("--set", default="{}")
    args = parser.parse_args()
    patch = json.loads(args.set)
    results = {"before": [], "after": []}
    with tempfile.TemporaryDirectory() as work:
        for seed in range(1, args.seeds + 1):
            runs = {label: start(riser, args.case, seed, patch, f"{work}/{label}-{seed}")
                    for label, riser in (("before", args.before), ("after", args.after))}
            for label, process in runs.items():
                if process.wait() != 0:
                    raise SystemExit(f"the {label} build failed on seed {seed}")
                results[label].append(time_means(f"{work}/{label}-{seed}/series.csv", args.from_s))
    print(f"| statistic (mean from {args.from_s} s) | before | after | difference / SE |")
    print("| --- | --- | --- | --- |")
    worst = 0.0
    for name in results["before"][0]:
        values = {label: [r[name] for r in rs] for label, rs in results.items()}
        mean = {label: statistics.fmean(v) for label, v in values.items()}
        se = {label: statistics.stdev(v) / math.sqrt(len(v)) for label, v in values.items()}
        combined = math.hypot(se["before"], se["after"])
        z = (mean["after"] - mean["before"]) / combined if combined > 0 else 0.0
        worst = max(worst, abs(z))
        print(f"| {name} | {mean['before']:.5g} ± {se['before']:.2g} | "
              f"{mean['after']:.5g} ± {se['after']:.2g} | {z:+.2f} |")
    print(f"\nlargest |difference| / SE: {worst:.2f} over {args.seeds} seeds")


if __name__ == "__main__":
    main()
