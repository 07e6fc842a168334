#!/usr/bin/python3
"""Least-squares slope of log(time) against log(N) for one benchmark family in a Google
Benchmark JSON file: the cost exponent. Usage: fit_exponent.py RESULTS.json BENCHMARK_NAME"""
import json
import math
import sys

results = json.load(open(sys.argv[1]))["benchmarks"]
family = sys.argv[2]
points = {}
for entry in results:
    name = entry["name"]
    if not name.startswith(family + "/"):
        continue
    if entry.get("run_type") == "aggregate" and entry.get("aggregate_name") != "median":
        continue
    n = int(name.split("/")[1])
    points[n] = entry["real_time"]
xs = [math.log(n) for n in sorted(points)]
ys = [math.log(points[n]) for n in sorted(points)]
mean_x = sum(xs) / len(xs)
mean_y = sum(ys) / len(ys)
slope = sum((x - mean_x) * (y - mean_y) for x, y in zip(xs, ys)) / sum((x - mean_x) ** 2 for x in xs)
for n in sorted(points):
    print(f"{family}/{n}: {points[n]:.4g} {results[0].get('time_unit', '')}")
print(f"cost exponent (time per step ~ N^k): k = {slope:.3f}")
