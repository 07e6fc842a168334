#!/usr/bin/python3
"""Carry-over of each class from the study configs/studies/binary_carry_over.json: the share of
each species' particles (initial and fed) that have left the riser by the end of the run, mean
over the seeds with its standard error, against the entry velocity of fed particles, one line
per feed rate. Reads the study's summary.json; prints a Markdown table and draws OUT.png
(Debian's python3-matplotlib).

Usage: carry_over.py DIR/summary.json [OUT.png]
"""
import json
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

SPECIES = ("sand", "alumina")


def main(argv):
    if not argv:
        print(__doc__, file=sys.stderr)
        return 1
    study = json.load(open(argv[0]))
    points = {}  # feed rate -> [(entry velocity, {species: (mean, error)})]
    for member in study["members"]:
        rate = float(re.search(r"mass_rate_kg_s_per_m = ([0-9.e-]+)", member["name"]).group(1))
        entry = float(re.search(r"velocity_m_s = \[[^,]+,([0-9.e-]+)\]", member["name"]).group(1))
        stats = {s["name"]: s for s in member["statistics"]}
        left = {sp: (stats["left_fraction_" + sp]["mean"], stats["left_fraction_" + sp]["standard_error"])
                for sp in SPECIES}
        points.setdefault(rate, []).append((entry, left, member["runs_succeeded"]))
    print("| feed (kg/(s m)) | entry velocity (m/s) | seeds | sand carried over | alumina carried over |")
    print("| --- | --- | --- | --- | --- |")
    for rate in sorted(points):
        for entry, left, seeds in sorted(points[rate]):
            cells = " | ".join(f"{left[sp][0]:.3f} ± {left[sp][1]:.3f}" for sp in SPECIES)
            print(f"| {rate:g} | {entry:g} | {seeds} | {cells} |")
    if len(argv) > 1:
        fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
        for ax, sp in zip(axes, SPECIES):
            for rate in sorted(points):
                rows = sorted(points[rate])
                ax.errorbar([r[0] for r in rows], [r[1][sp][0] for r in rows],
                            yerr=[r[1][sp][1] for r in rows], marker="o", capsize=3,
                            label=f"feed {rate:g} kg/(s m)")
            ax.set(xlabel="entry velocity of fed particles (m/s)",
                   title=f"{sp}: share carried over by {study['members'][0]['window_s'][1]:g} s")
            ax.grid(alpha=0.3)
        axes[0].set_ylabel("share of the class's particles that left")
        axes[0].legend()
        fig.tight_layout()
        fig.savefig(argv[1], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
