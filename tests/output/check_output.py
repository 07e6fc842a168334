#!/usr/bin/python3
"""Checks the files of a sample run with h5py and an XML parser, independently of riser's own
reader: shapes, types, units, finite values, monotone times, the results' list of snapshots, and
XDMF indexes whose every HDF5 reference exists with the declared size. Layout: docs/output.md.

Usage: check_output.py SAMPLE_PROGRAM   (built from tests/unit/output/make_sample_output.cpp)
       check_output.py --run-dir DIR     (the directory of a `riser run`)
"""
import json
import math
import pathlib
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ElementTree

import h5py
import numpy

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def text(value):
    """h5py gives variable-length strings as bytes in datasets and as str in attributes."""
    return value.decode() if isinstance(value, bytes) else value


def where(dataset):
    return f"{pathlib.Path(dataset.file.filename).name}:{dataset.name}"


def check_unit(dataset, expected=None):
    unit = text(dataset.attrs.get("unit", ""))
    if check(unit != "", f"{where(dataset)} has no unit") and expected is not None:
        check(unit == expected, f"{where(dataset)}: unit {unit!r}, expected {expected!r}")


def check_finite(dataset):
    check(numpy.all(numpy.isfinite(dataset[...])), f"{where(dataset)} is not finite")


def check_grid(f):
    grid = f["grid"]
    nx, ny = int(grid.attrs["nx"]), int(grid.attrs["ny"])
    for name, n, length in (("x_edges", nx, grid.attrs["width_m"]),
                            ("y_edges", ny, grid.attrs["height_m"])):
        edges = grid[name]
        check(edges.shape == (n + 1,), f"{where(edges)} shape {edges.shape}")
        check_unit(edges, "m")
        check(numpy.all(numpy.diff(edges[...]) > 0), f"{where(edges)} is not increasing")
        check(edges[0] == 0 and math.isclose(edges[-1], length), f"{where(edges)} is not 0..L")
    check(math.isclose(grid.attrs["dx_m"] * nx, grid.attrs["width_m"]), "dx_m * nx != width_m")
    for field in f["gas"].values():
        check(field.shape in ((ny, nx), (ny, nx, 2)),
              f"{where(field)} shape {field.shape}, grid {ny} x {nx}")
        check(field.dtype == numpy.float64, f"{where(field)} is {field.dtype}")
        check_unit(field)
        check_finite(field)
    porosity = f["gas/porosity"][...]
    check(numpy.all((porosity > 0) & (porosity <= 1)), "porosity outside (0, 1]")


def check_particles(f):
    """Checks /particles and returns the number of particles."""
    particles = f["particles"]
    n = particles["id"].shape[0]
    expected = {
        "id": ((n,), numpy.uint64, None),
        "position": ((n, 2), numpy.float64, "m"),
        "velocity": ((n, 2), numpy.float64, "m/s"),
        "spin": ((n,), numpy.float64, "rad/s"),
        "diameter": ((n,), numpy.float64, "m"),
        "species": ((n,), numpy.uint8, None),
        "origin": ((n,), numpy.uint8, None),
    }
    check(set(particles) == set(expected), f"/particles holds {sorted(particles)}")
    for name, (shape, dtype, unit) in expected.items():
        dataset = particles[name]
        check(dataset.shape == shape and dataset.dtype == dtype,
              f"{where(dataset)}: {dataset.shape} {dataset.dtype}, expected {shape} {dtype}")
        if unit is None:
            check("description" in dataset.attrs, f"{where(dataset)} has no description")
        else:
            check_unit(dataset, unit)
            check_finite(dataset)
    species_names = [text(name) for name in f["species_names"][...]]
    check(numpy.all(particles["species"][...] < len(species_names)),
          "a species index past /species_names")
    x, y = particles["position"][...].T
    check(numpy.all((x >= 0) & (x <= f.attrs["domain_width_m"]) &
                    (y >= 0) & (y <= f.attrs["domain_height_m"])), "a particle outside the domain")
    check(len(numpy.unique(particles["id"][...])) == n, "particle ids repeat")
    return n


def check_snapshot(path):
    with h5py.File(path, "r") as f:
        check(f.attrs["riser_format_version"] == 1, f"{path.name}: riser_format_version")
        if "grid" in f:
            check_grid(f)
        return {"time_s": float(f.attrs["time_s"]), "step": int(f.attrs["step"]),
                "particle_count": check_particles(f)}


def check_series(f):
    time = f["series/time"][...]
    check_unit(f["series/time"], "s")
    check(numpy.all(numpy.diff(time) > 0), "/series/time is not increasing")
    for name, dataset in f["series"].items():
        check_unit(dataset)
        check("description" in dataset.attrs, f"{where(dataset)} has no description")
        check_finite(dataset)
        if "axis" in dataset.attrs:
            axis = f["series"][text(dataset.attrs["axis"])]
            check(dataset.shape == (len(time), axis.shape[0]),
                  f"{where(dataset)} shape {dataset.shape}, axis {axis.shape}")
        elif not name.endswith("_axis"):
            check(dataset.shape == (len(time),), f"{where(dataset)} shape {dataset.shape}")


def check_results(run_dir, snapshots):
    with h5py.File(run_dir / "results.h5", "r") as f:
        check(f.attrs["riser_format_version"] == 1, "results.h5: riser_format_version")
        check(json.loads(f.attrs["case"]) == json.loads(text(f["case/json"][()])),
              "the case attribute differs from /case/json")
        check_series(f)
        listed = [text(name) for name in f["snapshots/file"][...]]
        check(listed == [path.relative_to(run_dir).as_posix() for path in snapshots],
              f"/snapshots/file lists {listed}")
        for name in ("time_s", "step", "particle_count"):
            check(list(f["snapshots"][name][...]) == [info[name] for info in snapshots.values()],
                  f"/snapshots/{name} differs from the snapshot files")


def check_data_item(run_dir, item):
    """An HDF data item, 'file.h5:/path': the dataset exists and holds Dimensions' elements."""
    file_name, _, dataset_path = item.text.strip().partition(":")
    path = run_dir / file_name
    if not check(path.is_file(), f"XDMF names a missing file {file_name}"):
        return
    with h5py.File(path, "r") as f:
        if check(dataset_path in f, f"XDMF names a missing dataset {file_name}:{dataset_path}"):
            declared = math.prod(int(n) for n in item.get("Dimensions").split())
            check(f[dataset_path].size == declared,
                  f"{where(f[dataset_path])} holds {f[dataset_path].size}, XDMF says {declared}")


def check_xdmf(run_dir, name, snapshots):
    """Checks one index file and returns its time steps (Grid elements)."""
    root = ElementTree.parse(run_dir / name).getroot()
    check(root.tag == "Xdmf" and root.get("Version") == "2.0", f"{name}: root {root.attrib}")
    collection = root.find("Domain/Grid")
    check(collection.get("CollectionType") == "Temporal", f"{name}: not a temporal collection")
    steps = collection.findall("Grid")
    times = [float(step.find("Time").get("Value")) for step in steps]
    check(times == [info["time_s"] for info in snapshots.values()], f"{name}: times {times}")
    for item in collection.iter("DataItem"):
        if item.get("Format") == "HDF":
            check_data_item(run_dir, item)
    return steps


def check_particle_counts(steps, snapshots):
    for step, info in zip(steps, snapshots.values()):
        topology = step.find("Grid/Topology")
        count = 0 if topology is None else int(topology.get("NumberOfElements"))
        check(count == info["particle_count"],
              f"particles.xdmf: {count} particles where the file has {info['particle_count']}")


def check_run_dir(run_dir, sample):
    check(not list(run_dir.rglob("*.part")), "a .part file remains")
    files = sorted((run_dir / "snapshots").glob("*.h5"))
    snapshots = {path: check_snapshot(path) for path in files}
    check(len(snapshots) >= 2, f"{len(snapshots)} snapshots")
    times = [info["time_s"] for info in snapshots.values()]
    check(all(a < b for a, b in zip(times, times[1:])), f"snapshot times {times}")
    if sample:
        check(any(info["particle_count"] == 0 for info in snapshots.values()),
              "no snapshot without particles")
    else:
        with h5py.File(run_dir / "results.h5", "r") as f:
            check(text(f.attrs["status"]) == "succeeded", f"status {f.attrs['status']}")
            check(numpy.all(f["series/particle_count_error"][...] == 0),
                  "particle number does not balance")
        header = (run_dir / "series.csv").read_text().splitlines()[0]
        check(header.startswith("time_s,particles_in_riser[1]"), f"series.csv header {header[:40]}")
    check_results(run_dir, snapshots)
    check_xdmf(run_dir, "gas.xdmf", snapshots)
    check_particle_counts(check_xdmf(run_dir, "particles.xdmf", snapshots), snapshots)
    return snapshots


def main():
    if sys.argv[1] == "--run-dir":
        snapshots = check_run_dir(pathlib.Path(sys.argv[2]), sample=False)
    else:
        with tempfile.TemporaryDirectory() as directory:
            run_dir = pathlib.Path(directory) / "run"
            subprocess.run([sys.argv[1], str(run_dir)], check=True)
            snapshots = check_run_dir(run_dir, sample=True)
    for failure in failures:
        print("FAILED:", failure)
    print(f"check_output: {len(snapshots)} snapshots, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
