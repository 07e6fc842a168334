#!/usr/bin/python3
"""Every paper preset for its full 1.2 s (the paper's cases), checked with h5py: the run
succeeded without a value that is not finite, particle number balances, no two particles
overlap at the end, drag and gas force cancel to round-off; and the comparisons the paper
reports: inelastic, frictional particles (e = 0.9, mu = 0.3) form clusters where elastic ones
(e = 1, mu = 0) form far fewer, and in the sand-alumina mixture the alumina stays lower in the
riser than the sand.

Usage: paper_cases_check.py RISER RUNS_DIR   (runs each preset into RUNS_DIR/NAME unless a
succeeded results.h5 of the same case is already there)
"""
import json
import pathlib
import subprocess
import sys

import h5py
import numpy

PRESETS = ["inelastic", "elastic", "low_porosity_exponent", "binary_size", "binary_density",
           "binary_size_density", "binary_high_velocity"]
failures = []


def check(condition, message):
    print(("ok    " if condition else "FAIL  ") + message)
    if not condition:
        failures.append(message)
    return condition


def text(value):
    return value.decode() if isinstance(value, bytes) else value


def resolved(riser, name):
    out = subprocess.run([riser, "resolve", f"preset:{name}"], check=True, capture_output=True,
                         text=True).stdout
    return json.loads(out)


def physics(case):
    """The case without its diagnostics settings, which do not change what is simulated."""
    return {key: value for key, value in case.items() if key != "diagnostics"}


def ensure_run(riser, runs, name):
    results = runs / name / "results.h5"
    if results.exists():
        with h5py.File(results, "r") as f:
            if (text(f.attrs["status"]) == "succeeded"
                    and physics(json.loads(text(f.attrs["case"]))) == physics(resolved(riser, name))):
                return results
    subprocess.run([riser, "run", f"preset:{name}", "--dir", str(runs / name), "--quiet"],
                   check=False)
    return results


def overlaps(snapshot):
    """Pairs closer than their contact distance (less 1e-9 of it), by cell binning."""
    with h5py.File(snapshot, "r") as f:
        position = f["particles/position"][...]
        radius = 0.5 * f["particles/diameter"][...]
    cell = 2.0 * radius.max()
    keys = numpy.floor(position / cell).astype(int)
    bins = {}
    for index, key in enumerate(map(tuple, keys)):
        bins.setdefault(key, []).append(index)
    count = 0
    for (i, j), members in bins.items():
        near = [m for di in (-1, 0, 1) for dj in (-1, 0, 1) for m in bins.get((i + di, j + dj), [])]
        near = numpy.array(near)
        for a in members:
            others = near[near > a]
            distance = numpy.linalg.norm(position[others] - position[a], axis=1)
            count += int(numpy.sum(distance < (radius[others] + radius[a]) * (1 - 1e-9)))
    return count


def clustered_fraction(runs, name, threshold, after=0.4):
    """Fraction of particles in cluster cells (solids area fraction >= threshold), over the
    snapshots after `after`, from each snapshot's porosity (eq 23 inverted)."""
    coefficient = numpy.sqrt(2.0) / numpy.sqrt(numpy.pi * numpy.sqrt(3.0))
    fractions = []
    for path in sorted((runs / name / "snapshots").glob("snap_*.h5")):
        with h5py.File(path, "r") as f:
            if f.attrs["time_s"] < after:
                continue
            eps = f["gas/porosity"][...]
            solids = ((1.0 - eps) / coefficient) ** (2.0 / 3.0)
            position = f["particles/position"][...]
            ny, nx = eps.shape
            i = numpy.clip((position[:, 0] / f.attrs["domain_width_m"] * nx).astype(int), 0, nx - 1)
            j = numpy.clip((position[:, 1] / f.attrs["domain_height_m"] * ny).astype(int), 0, ny - 1)
            fractions.append(float(numpy.mean(solids[j, i] >= threshold)))
    return float(numpy.mean(fractions))


def late_mean(f, name, after=0.4):
    time = f["series/time"][...]
    return float(numpy.mean(f["series"][name][...][time >= after], axis=0).mean()) \
        if f["series"][name].ndim == 1 else numpy.mean(f["series"][name][...][time >= after], axis=0)


def mean_height(f, species, after=0.4):
    distribution = late_mean(f, f"height_distribution_{species}", after)
    heights = f[f"series/height_distribution_{species}_axis"][...]
    return float(numpy.sum(distribution * heights) / numpy.sum(distribution))


def main():
    riser, runs = sys.argv[1], pathlib.Path(sys.argv[2])
    runs.mkdir(parents=True, exist_ok=True)
    files = {name: ensure_run(riser, runs, name) for name in PRESETS}
    for name, path in files.items():
        if not check(path.exists(), f"{name}: results.h5 written"):
            continue
        with h5py.File(path, "r") as f:
            check(text(f.attrs["status"]) == "succeeded",
                  f"{name}: {text(f.attrs['status'])} {text(f.attrs['reason'])}")
            check(abs(f.attrs["simulated_time_s"] - 1.2) < 1e-9,
                  f"{name}: ran {f.attrs['simulated_time_s']} s")
            check(numpy.all(f["series/particle_count_error"][...] == 0),
                  f"{name}: particle number balances")
            check(f.attrs["worst_drag_momentum_imbalance"] < 1e-12,
                  f"{name}: drag momentum imbalance {f.attrs['worst_drag_momentum_imbalance']:.2g}")
            last = runs / name / text(f["snapshots/file"][-1])
        check(overlaps(last) == 0, f"{name}: no overlapping particles at the end")

    threshold = resolved(riser, "inelastic")["diagnostics"]["cluster_solids_fraction"]
    clustered = clustered_fraction(runs, "inelastic", threshold)
    dispersed = clustered_fraction(runs, "elastic", threshold)
    check(clustered > 0.1 and dispersed < 0.2 * clustered,
          f"particles in clusters after 0.4 s: inelastic {clustered:.3f}, elastic {dispersed:.3f} "
          "(paper Fig. 4, 5: clusters with e = 0.9, mu = 0.3, far fewer with e = 1, mu = 0)")
    with h5py.File(files["inelastic"], "r") as inelastic, h5py.File(files["elastic"], "r") as elastic:
        def downward(f):
            histogram = late_mean(f, "vertical_velocity_histogram")
            axis = f["series/vertical_velocity_histogram_axis"][...]
            return float(histogram[axis < 0].sum() / histogram.sum())
        check(downward(inelastic) > 2.0 * downward(elastic),
              f"particles moving down after 0.4 s: inelastic {downward(inelastic):.3f}, elastic "
              f"{downward(elastic):.3f} (paper Fig. 7: with inelastic collisions many move down)")
        left_inelastic = inelastic["series/left_sand"][-1]
        left_elastic = elastic["series/left_sand"][-1]
        check(left_elastic > left_inelastic,
              f"particles left by 1.2 s: elastic {left_elastic:.0f}, inelastic {left_inelastic:.0f} "
              "(paper Fig. 8: later more elastic particles leave)")
    with h5py.File(files["binary_size_density"], "r") as f:
        sand, alumina = mean_height(f, "sand"), mean_height(f, "alumina")
        check(alumina < sand, f"binary mixture: mean height alumina {alumina:.3f} m, sand {sand:.3f} m "
              "(paper Fig. 11, 12: the large, heavy class stays lower)")
    print(f"paper_cases_check: {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
