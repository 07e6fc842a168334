#!/usr/bin/python3
"""Renders snapshots of a riser run side by side: the porosity field as an underlay and the
particles drawn to scale, coloured by species or by vertical velocity. Uses Debian's python3-h5py
and python3-matplotlib (/usr/bin/python3).

Usage: render_snapshots.py OUT.png SNAPSHOT.h5... [--color species|velocity]
"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.collections
import matplotlib.pyplot as plt
import numpy


def draw(axis, path, color_by):
    with h5py.File(path, "r") as f:
        width = f.attrs["domain_width_m"]
        height = f.attrs["domain_height_m"]
        if "gas/porosity" in f:
            axis.imshow(f["gas/porosity"][...], origin="lower", extent=(0, width, 0, height),
                        cmap="Greys_r", vmin=0.4, vmax=1.0, interpolation="nearest")
        p = f["particles"]
        position = p["position"][...]
        radius = 0.5 * p["diameter"][...]
        if color_by == "species":
            colors = plt.cm.tab10(p["species"][...] % 10)
        else:
            colors = plt.cm.coolwarm(numpy.clip((p["velocity"][:, 1] + 3.0) / 6.0, 0.0, 1.0))
        circles = matplotlib.collections.EllipseCollection(
            2 * radius, 2 * radius, numpy.zeros_like(radius), units="xy", offsets=position,
            offset_transform=axis.transData, facecolors=colors, edgecolors="none")
        axis.add_collection(circles)
        axis.set_xlim(0, width)
        axis.set_ylim(0, height)
        axis.set_aspect("equal")
        axis.set_title(f"t = {f.attrs['time_s']:.2f} s\n{len(radius)} particles", fontsize=8)
        axis.tick_params(labelsize=6)


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--color")]
    color_by = "velocity" if "--color=velocity" in sys.argv else "species"
    out, files = args[0], args[1:]
    figure, axes = plt.subplots(1, len(files), figsize=(1.6 * len(files), 6.5), squeeze=False)
    for axis, path in zip(axes[0], files):
        draw(axis, path, color_by)
    figure.tight_layout()
    figure.savefig(out, dpi=160)


if __name__ == "__main__":
    main()
