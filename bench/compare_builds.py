#!/usr/bin/python3
"""Stage shares and speed of two riser builds on the same case, measured in one run: the builds
take turns (A B A B ...), so that both see the same machine load. Reads each run's results.h5.

Usage: compare_builds.py RISER_BEFORE RISER_AFTER [--case preset:inelastic] [--end 0.2] [--repeats 3]
                         [--variant LABEL=JSON ...]
--variant: one more row, the after build with a merge patch the before build does not know,
e.g. --variant 'piso={"gas": {"solver": {"algorithm": "piso"}}}'; every row takes its turn.
Prints a Markdown table: median wall time, simulated seconds per wall second, pressure
corrections per step and the share of each stage, for each build, and the ratio."""
import argparse
import json
import statistics
import subprocess
import tempfile

import h5py

STAGES = ["forces", "collisions", "sources", "gas", "observers"]


def merged(patch, extra):
    """RFC 7396 merge of two patches given as dicts."""
    out = dict(patch)
    for key, value in extra.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merged(out[key], value)
        else:
            out[key] = value
    return out


def pressure_corrections(attributes):
    """Mean pressure corrections per step; builds before the rename report only SIMPLE's
    iterations (mean_simple_iterations, 1 under PISO) and PISO's correctors apart."""
    if "mean_pressure_corrections" in attributes:
        return float(attributes["mean_pressure_corrections"])
    if float(attributes.get("mean_piso_correctors", 0.0)) > 0.0:
        return float(attributes["mean_piso_correctors"])
    return float(attributes["mean_simple_iterations"])


def run(riser, case, end_s, directory, extra):
    patch = merged({"time": {"end_s": end_s},
                    "output": {"snapshot_interval_s": end_s, "checkpoint_interval_s": end_s}}, extra)
    subprocess.run([riser, "run", case, "--set", json.dumps(patch), "--dir", directory, "--quiet"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with h5py.File(f"{directory}/results.h5") as f:
        a = f.attrs
        stages = {s: float(a[f"stage_{s}_s"]) for s in STAGES}
        return {"wall_s": float(a["wall_time_s"]), "simulated_s": float(a["simulated_time_s"]),
                "pressure_corrections": pressure_corrections(a), "stages": stages}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("--case", default="preset:inelastic")
    parser.add_argument("--end", type=float, default=0.2)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--variant", action="append", default=[])
    args = parser.parse_args()
    rows = [("before", args.before, {}), ("after", args.after, {})]
    for variant in args.variant:
        label, patch = variant.split("=", 1)
        rows.append((f"after, {label}", args.after, json.loads(patch)))
    results = {label: [] for label, _, _ in rows}
    with tempfile.TemporaryDirectory() as work:
        for k in range(args.repeats):
            for n, (label, riser, extra) in enumerate(rows):
                results[label].append(run(riser, args.case, args.end, f"{work}/{n}-{k}", extra))
    print(f"{args.case} to {args.end:g} s, {args.repeats} runs of each row taking turns")
    for variant in args.variant:
        print(f"- variant {variant}")
    print()
    print("| build | wall s (median) | sim-s per wall-s | pressure corrections/step | " + " | ".join(STAGES) + " |")
    print("|---|---|---|---|" + "---|" * len(STAGES))
    medians = {}
    for label, runs in results.items():
        wall = statistics.median(r["wall_s"] for r in runs)
        medians[label] = wall
        total = {s: statistics.median(r["stages"][s] for r in runs) for s in STAGES}
        whole = sum(total.values())
        shares = " | ".join(f"{100 * total[s] / whole:.1f}% ({total[s]:.2f} s)" for s in STAGES)
        print(f"| {label} | {wall:.2f} | {runs[0]['simulated_s'] / wall:.4f} | {runs[0]['pressure_corrections']:.2f} | {shares} |")
    print()
    for label in medians:
        if label != "before":
            print(f"speed-up of {label} (median wall before / {label}): {medians['before'] / medians[label]:.2f}")


if __name__ == "__main__":
    main()
