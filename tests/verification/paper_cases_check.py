#!/usr/bin/python3
"""Every paper preset for its full 1.2 s (results-summary.md), checked with h5py: the run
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


def ensure_run(riser, runs, name):
    results = runs / name / "results.h5"
    if results.exists():
        with h5py.File(results, "r") as f:
            if (text(f.attrs["status"]) == "succeeded"
                    and json.loads(text(f.attrs["case"])) == resolved(riser, name)):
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

    with h5py.File(files["inelastic"], "r") as inelastic, h5py.File(files["elastic"], "r") as elastic:
        clustered = late_mean(inelastic, "cluster_particle_fraction")
        dispersed = late_mean(elastic, "cluster_particle_fraction")
        check(clustered > 2.0 * dispersed,
              f"particles in clusters after 0.4 s: inelastic {clustered:.3f}, elastic {dispersed:.3f} "
              "(paper Fig. 4, 5: far fewer clusters with e = 1, mu = 0)")
    with h5py.File(files["binary_size_density"], "r") as f:
        sand, alumina = mean_height(f, "sand"), mean_height(f, "alumina")
        check(alumina < sand, f"binary mixture: mean height alumina {alumina:.3f} m, sand {sand:.3f} m "
              "(paper Fig. 11, 12: the large, heavy class stays lower)")
    print(f"paper_cases_check: {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
