#!/usr/bin/python3
"""The packed bed of preset packed_bed_rising_gas held below minimum fluidisation, with
collisions.sleep at several sleep speeds against the full collision cascade (no sleep), over
several seeds: the pressure drop over the bed's weight, and the cost per particle per step.
The table of docs/particles.md ("A packed bed with sleep, against the cascade").

Usage: packed_bed_sleep.py RISER [--seeds 8] [--speeds 0.01,0.003,0.001,0.0003,0.0001]
                           [--dir DIR]
Two runs at a time. With --dir the runs are kept there, and a run whose results.h5 exists is
read instead of run again (an interrupted measurement goes on where it stopped)."""
import argparse
import json
import math
import os
import statistics
import subprocess
import tempfile

import h5py
import numpy as np

WIDTH_M = 0.07  # the preset's domain
SLAB_DEPTH_M = 0.7e-3  # one particle diameter
GRAVITY_M_S2 = 9.81
FROM_S = 0.3  # the pressure drop is averaged from here to the end


def patch(seed, speed):
    p = {"seed": seed, "boundaries": {"bottom": {"inflow_velocity_m_s": 0.12}},
         "time": {"end_s": 0.6}, "output": {"snapshot_interval_s": 0.6, "checkpoint_interval_s": 0.6}}
    if speed is not None:
        p["collisions"] = {"sleep": {"speed_m_s": speed, "wake_speed_m_s": 0.05}}
    return p


def label(speed):
    return "cascade" if speed is None else "sleep" + str(speed).split(".")[1]


def start(riser, directory, seed, speed):
    if os.path.exists(f"{directory}/results.h5"):
        return None
    return subprocess.Popen([riser, "run", "preset:packed_bed_rising_gas", "--set",
                             json.dumps(patch(seed, speed)), "--dir", directory, "--quiet"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def measure(directory):
    """Pressure drop over the bed's weight per area, and ns per particle per step (the stage
    times over the steps and the mean particle count)."""
    with h5py.File(f"{directory}/results.h5") as f:
        t = np.asarray(f["series/time"])
        drop = np.asarray(f["series/pressure_drop"])
        weight = np.asarray(f["series/solids_mass"])[-1] * GRAVITY_M_S2 / (WIDTH_M * SLAB_DEPTH_M)
        a = f.attrs
        stages = sum(float(a[f"stage_{s}_s"]) for s in ("forces", "collisions", "sources", "gas"))
        particles = np.asarray(f["series/particles_in_riser"]).mean()
        return drop[t > FROM_S].mean() / weight, 1e9 * stages / float(a["steps"]) / particles


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("riser")
    parser.add_argument("--seeds", type=int, default=8)
    parser.add_argument("--speeds", default="0.01,0.003,0.001,0.0003,0.0001")
    parser.add_argument("--dir")
    args = parser.parse_args()
    speeds = [None] + [float(s) for s in args.speeds.split(",")]
    with tempfile.TemporaryDirectory() as scratch:
        work = args.dir or scratch
        results = {}
        for speed in speeds:
            directories = [f"{work}/{label(speed)}-{seed}" for seed in range(1, args.seeds + 1)]
            for pair in range(0, len(directories), 2):
                runs = [(d, start(args.riser, d, seed + 1, speed))
                        for seed, d in enumerate(directories) if pair <= seed < pair + 2]
                for d, process in runs:
                    if process is not None and process.wait() != 0:
                        raise SystemExit(f"the run in {d} failed")
            results[speed] = [measure(d) for d in directories]
    print(f"| treatment | dp / weight ({args.seeds} seeds, +- SE) | against the cascade |"
          " ns per particle per step (median) |")
    print("| --- | --- | --- | --- |")
    base = None
    for speed in speeds:
        drops = [r[0] for r in results[speed]]
        mean = statistics.fmean(drops)
        se = statistics.stdev(drops) / math.sqrt(len(drops))
        cost = statistics.median(r[1] for r in results[speed])
        if base is None:
            base = (mean, se)
            against = ""
        else:
            difference = mean - base[0]
            against = (f"{100 * difference / base[0]:+.1f}% "
                       f"({difference / math.hypot(se, base[1]):+.1f} SE)")
        name = "the cascade (no sleep)" if speed is None else f"sleep, speed_m_s {speed}"
        print(f"| {name} | {mean:.4f} +- {se:.4f} | {against} | {cost:.0f} |")


if __name__ == "__main__":
    main()
