#!/usr/bin/python3
"""The closed-loop velocity study (configs/studies/closed_loop_velocity.json) from its
summary.csv: Gs, the particles in the riser and the pressure drop against the superficial gas
velocity, one line per physics and inventory, each point the mean over the member's seeds with
two standard errors (between seeds; none with one seed). Prints a Markdown table of the same
means with two standard errors, the pressure drop over the weight of the solids in the riser
(one species, from the first run's case), and Gs's error from the runs' own block-averaged error
bars (within_run_standard_error, two of them; "-" where a run has none), and draws OUT.png (Debian's python3-h5py and python3-matplotlib). Members are named
"PHYSICS N=COUNT U=VELOCITY".

Usage: closed_loop_study.py DIR/summary.csv OUT.png
"""
import collections
import csv
import json
import math
import os
import sys

import h5py

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

STATISTICS = [("solids_circulation_rate", "Gs (kg/(m^2 s))"),
              ("particles_in_riser", "particles in the riser"),
              ("pressure_drop", "pressure drop (Pa)"),
              ("cluster_particle_fraction", "share of particles in clusters")]


def weight_per_solids_mass(summary):
    """Pa per kg of solids in the riser: g over the slab's cross-section, width times diameter."""
    study = json.load(open(os.path.join(os.path.dirname(summary), "summary.json")))
    run = study["members"][0]["runs"][0]["run"]
    case = json.loads(h5py.File(os.path.join(os.path.dirname(summary), run, "results.h5"),
                                "r").attrs["case"])
    if len(case["species"]) != 1:
        return None
    return math.hypot(*case["gravity_m_s2"]) / (case["domain"]["width_m"] *
                                                 case["species"][0]["diameter_m"])


def main(summary, out):
    values = collections.defaultdict(dict)
    seeds = {}
    within_gs = {}
    for row in csv.DictReader(open(summary)):
        physics, count, velocity = row["member"].split()
        key = (physics, int(count.split("=")[1]))
        u = float(velocity.split("=")[1])
        values[(key, u)][row["statistic"]] = (float(row["mean"]), float(row["standard_error"]))
        within = row.get("within_run_standard_error") or ""
        if row["statistic"] == "solids_circulation_rate":
            within_gs[(key, u)] = float(within) if within else None
        seeds[(key, u)] = int(row["seeds"])
    lines = sorted({key for key, _ in values})
    fig, axes = plt.subplots(1, len(STATISTICS), figsize=(5 * len(STATISTICS), 4.2))
    for ax, (name, label) in zip(axes, STATISTICS):
        for key in lines:
            us = sorted(u for k, u in values if k == key and name in values[(k, u)])
            means = [values[(key, u)][name][0] for u in us]
            errors = [2 * values[(key, u)][name][1] for u in us]
            ax.errorbar(us, means, yerr=errors, marker="o", capsize=3,
                        label=f"{key[0]}, {key[1]} particles")
        ax.set_xlabel("superficial gas velocity (m/s)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    per_kg = weight_per_solids_mass(summary)
    print("| physics | inventory | U (m/s) | seeds | " +
          " | ".join(label for _, label in STATISTICS) + " | drop / weight | Gs, runs' own 2 SE |")
    print("| --- | --- | --- | --- | " + " | ".join("---" for _ in STATISTICS) + " | --- | --- |")
    for key in lines:
        for u in sorted(u for k, u in values if k == key):
            cells = []
            for name, _ in STATISTICS:
                mean, error = values[(key, u)].get(name, (float("nan"), float("nan")))
                cells.append(f"{mean:.4g} ± {2 * error:.2g}" if seeds[(key, u)] > 1 else f"{mean:.4g}")
            stats = values[(key, u)]
            ratio = (stats["pressure_drop"][0] / (stats["solids_mass"][0] * per_kg)
                     if per_kg and "pressure_drop" in stats and "solids_mass" in stats else float("nan"))
            within = within_gs.get((key, u))
            print(f"| {key[0]} | {key[1]} | {u} | {seeds[(key, u)]} | " + " | ".join(cells) +
                  f" | {ratio:.2f} | " + (f"{2 * within:.2g}" if within is not None else "-") + " |")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
