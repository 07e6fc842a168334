#!/usr/bin/python3
"""Minimum fluidisation from the study configs/studies/minimum_fluidisation.json: for each bed
(the paper's sand, its alumina) and each form of eq 23, the bed's pressure drop (less the gas's
own weight) against the superficial gas velocity, and U_mf by this rule: the plateau is the mean
pressure drop of the three highest velocities; the fixed-bed branch is the least-squares line
through the origin of the points below 0.8 of the plateau; U_mf is where the two meet. Beside it,
the Wen and Yu (1966) correlation: Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7. Reads the study's
summary.csv; prints a Markdown table and draws OUT.png (Debian's python3-matplotlib).

Usage: minimum_fluidisation.py DIR/summary.csv [OUT.png]
"""
import collections
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

GRAVITY, GAS_DENSITY, GAS_VISCOSITY = 9.81, 0.32, 4.552e-5  # Table 1
WIDTH_M, HEIGHT_M = 0.035, 0.2                               # the study's domain
BEDS = {"sand": (0.0007, 2650.0, 1000), "alumina": (0.0012, 1350.0, 350)}  # d, rho_p, count


def wen_yu_umf(d, rho_p):
    archimedes = d**3 * GAS_DENSITY * (rho_p - GAS_DENSITY) * GRAVITY / GAS_VISCOSITY**2
    reynolds = math.sqrt(33.7**2 + 0.0408 * archimedes) - 33.7
    return reynolds * GAS_VISCOSITY / (GAS_DENSITY * d)


def main(argv):
    if not argv:
        print(__doc__, file=sys.stderr)
        return 1
    drops = collections.defaultdict(dict)
    for row in csv.DictReader(open(argv[0])):
        if row["statistic"] == "pressure_drop":
            bed, conversion, velocity = row["member"].split()
            drops[(bed, conversion)][float(velocity[2:])] = float(row["mean"])
    gas_weight = GAS_DENSITY * GRAVITY * HEIGHT_M
    print("| bed | eq 23 | bed weight W (Pa) | plateau (Pa) | plateau / W | U_mf (m/s) | "
          "Wen-Yu U_mf (m/s) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    figure, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for (bed, conversion), points in sorted(drops.items()):
        d, rho_p, count = BEDS[bed]
        # The weight per area of a slab one diameter deep, less buoyancy.
        weight = count * math.pi / 6 * d**3 * (rho_p - GAS_DENSITY) * GRAVITY / (WIDTH_M * d)
        velocities = sorted(points)
        drop = [points[u] - gas_weight for u in velocities]
        plateau = sum(drop[-3:]) / 3
        fixed = [(u, p) for u, p in zip(velocities, drop) if p < 0.8 * plateau]
        slope = sum(u * p for u, p in fixed) / sum(u * u for u, _ in fixed)
        umf = plateau / slope
        print(f"| {bed} | {conversion} | {weight:.0f} | {plateau:.0f} | {plateau / weight:.2f} | "
              f"{umf:.2f} | {wen_yu_umf(d, rho_p):.3f} |")
        axis = axes[0 if bed == "sand" else 1]
        axis.plot(velocities, drop, "o-", label=f"{conversion}: U_mf {umf:.2f} m/s")
        axis.axhline(weight, color="grey", linestyle=":")
        axis.axvline(wen_yu_umf(d, rho_p), color="grey", linestyle="--")
    for axis, bed in zip(axes, ["sand", "alumina"]):
        axis.set_title(f"{bed}: bed weight (dotted), Wen-Yu U_mf (dashed)")
        axis.set_xlabel("superficial gas velocity (m/s)")
        axis.set_ylabel("bed pressure drop (Pa)")
        axis.grid(alpha=0.3)
        axis.legend(fontsize=8)
    figure.tight_layout()
    if len(argv) > 1:
        figure.savefig(argv[1], dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
