#!/usr/bin/python3
"""Plots a study as the paper's figures, each member as mean curves over its seeds with a band of
one standard error either side (s / sqrt(n), as in summary.json):
  over time: the particles in the riser (the paper's Fig. 8) and the share of the initial bed
  still in it;
  along the height, averaged over the study's window: the solids holdup (area fraction) and each
  species' particles per height bin (Figs. 10-12);
  histograms over the window: vertical velocity and kinetic energy per mass (Fig. 7).
Reads DIR/results.h5 as `riser study` (or GET /api/v1/studies/{id}/results.h5) wrote it; uses
Debian's python3-h5py and python3-matplotlib (/usr/bin/python3).

Usage: plot_study.py DIR|RESULTS.h5 [OUT.png] [--column NAME]...
  OUT.png defaults to study.png beside the results; each --column replaces the time panels by a
  panel of that series.
"""
import pathlib
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

LINESTYLES = ["-", "--", ":", "-."]


def band(axis, curve, colour, label, scale=1.0, linestyle="-"):
    x = curve["axis"][()]
    mean = curve["mean"][()] * scale
    error = curve["standard_error"][()] * scale
    axis.plot(x, mean, color=colour, label=label, linestyle=linestyle)
    axis.fill_between(x, mean - error, mean + error, color=colour, alpha=0.25, linewidth=0)


def label_axis(axis, xlabel, ylabel):
    axis.set_xlabel(xlabel)
    axis.set_ylabel(ylabel)
    axis.grid(alpha=0.3)


def main(argv):
    columns = [argv[i + 1] for i, a in enumerate(argv) if a == "--column" and i + 1 < len(argv)]
    args = [a for a in argv if not a.startswith("--") and a not in columns]
    if not args:
        print(__doc__, file=sys.stderr)
        return 1
    source = pathlib.Path(args[0])
    results = source / "results.h5" if source.is_dir() else source
    out = pathlib.Path(args[1]) if len(args) > 1 else results.parent / "study.png"
    with h5py.File(results, "r") as f:
        time_panels = columns or ["particles_in_riser", "initial_particles_in_riser"]
        figure, axes = plt.subplots(2, 3, figsize=(16, 9))
        time_axes = list(axes[0][:2])
        members = [f["members"][name] for name in f["members"]]
        occupied = [[], []]  # the histograms' bins that hold particles, to zoom on them
        for m, member in enumerate(members):
            colour = plt.cm.tab10(m % 10)
            name = member.attrs["name"]
            series = member["time_series"]
            profiles = member["profiles"]
            for axis, column in zip(time_axes, time_panels):
                if column not in series:
                    continue
                curve = series[column]
                scale = 1.0
                if column == "initial_particles_in_riser" and not columns:
                    first = curve["mean"][0]
                    scale = 1.0 / first if first else 1.0
                band(axis, curve, colour, f"{name} ({curve.attrs['seeds']} seeds)", scale)
            if "solids_area_fraction" in profiles:
                band(axes[0][2], profiles["solids_area_fraction"], colour, name)
            species = [p for p in profiles if p.startswith("height_distribution_")]
            for k, profile in enumerate(species):
                band(axes[1][0], profiles[profile], colour,
                     f"{name}: {profile.removeprefix('height_distribution_')}",
                     linestyle=LINESTYLES[k % len(LINESTYLES)])
            for k, histogram in enumerate(["vertical_velocity_histogram",
                                           "kinetic_energy_histogram"]):
                if histogram in profiles:
                    band(axes[1][1 + k], profiles[histogram], colour, name)
                    occupied[k].extend(profiles[histogram]["axis"][()][
                        profiles[histogram]["mean"][()] > 0])
        for axis, column in zip(time_axes, time_panels):
            ylabel = column.replace("_", " ")
            if column == "initial_particles_in_riser" and not columns:
                ylabel = "share of the initial bed in the riser"
            label_axis(axis, "time (s)", ylabel)
        label_axis(axes[0][2], "height (m)", "solids area fraction (holdup), window mean")
        label_axis(axes[1][0], "height (m)", "particles per height bin, window mean")
        label_axis(axes[1][1], "vertical velocity (m/s)", "particles per bin, window mean")
        label_axis(axes[1][2], "kinetic energy per mass (J/kg)", "particles per bin, window mean")
        for k, bins in enumerate(occupied):
            if bins:
                lo, hi = min(bins), max(bins)
                margin = 0.1 * (hi - lo) if hi > lo else 0.5
                axes[1][1 + k].set_xlim(lo - margin, hi + margin)
        axes[1][2].set_yscale("symlog", linthresh=1.0)
        axes[1][2].set_ylim(bottom=0)
        axes[0][0].legend(fontsize=8)
        axes[1][0].legend(fontsize=7)
        figure.suptitle(f"study {f.attrs['study']}: mean over seeds, band one standard error")
    figure.tight_layout()
    figure.savefig(out, dpi=100)
    print(f"plot_study: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
