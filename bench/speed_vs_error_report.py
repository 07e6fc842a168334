#!/usr/bin/python3
"""The accuracy-cost report of `riser bench`: reads DIR/results.json and writes DIR/report.md
with its plots DIR/*.png. Usage: speed_vs_error_report.py DIR

For each verification scene, every setting's error against its exact or published reference and
its cost, with the Pareto front (the settings no other setting beats on both). For the reference
riser, each setting's statistics (mean over seeds) against the baseline's (the paper's setting), with the
seed-to-seed scatter as the yardstick: a difference within twice its standard error is not
called an error. Then the cost per step against particle and cell count, with fitted exponents.
"""
import json
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

SIGNIFICANCE = 2.0  # differences beyond this many standard errors are errors
STATISTICS = [  # key, label, unit
    ("outflow_kg_s", "solids outflow", "kg/s"),
    ("cluster_fraction", "cluster fraction", ""),
    ("slip_m_s", "slip velocity", "m/s"),
    ("initial_left_fraction", "initial particles left", ""),
]
SHORT = {
    "time.dt_s": "dt",
    "gas.grid.nx": "nx",
    "gas.grid.ny": "ny",
    "gas.solver.simple_tolerance": "SIMPLE tol",
    "gas.solver.algorithm": "",
    "gas.solver.convection": "",
    "collisions.collapse_remedy.contact_duration_s": "t_c",
    "collisions.search_cell_diameters": "search cell",
}


def knob_text(knobs):
    """A setting's knobs as `dt 5e-05, 22 x 44`."""
    parts = []
    if "gas.grid.nx" in knobs and "gas.grid.ny" in knobs:
        parts.append(f"{knobs['gas.grid.nx']:g} x {knobs['gas.grid.ny']:g}")
    both = "gas.grid.nx" in knobs and "gas.grid.ny" in knobs
    for name, value in knobs.items():
        if both and name in ("gas.grid.nx", "gas.grid.ny"):
            continue
        shown = value if isinstance(value, str) else f"{value:g}"
        parts.append(f"{SHORT.get(name, name)} {shown}".strip())
    return ", ".join(parts)


def pareto(points):
    """Indices of the points (cost, error) that no other point beats or equals on both."""
    front = []
    for i, (cost_i, error_i) in enumerate(points):
        dominated = any(
            cost_j <= cost_i and error_j <= error_i and (cost_j < cost_i or error_j < error_i)
            for j, (cost_j, error_j) in enumerate(points)
            if j != i
        )
        if not dominated:
            front.append(i)
    return sorted(front, key=lambda i: points[i][0])


def shares(stages):
    total = sum(stages.values())
    if total <= 0:
        return "-"
    names = [("forces_s", "forces"), ("collisions_s", "collisions"), ("sources_s", "sources"), ("gas_s", "gas")]
    return ", ".join(f"{label} {100 * stages[key] / total:.0f}%" for key, label in names if stages[key] > 0)


def fmt(value, digits=3):
    if value == 0:
        return "0"
    if abs(value) >= 1e4 or abs(value) < 1e-3:
        return f"{value:.{digits - 1}e}"
    return f"{value:.{digits}g}"


def failure_text(reason):
    """The solver's reason, up to its first semicolon (the advice follows it)."""
    return reason.split(";")[0]


def preset_values(preset, members):
    """The preset's own values of the knobs, from `riser resolve` beside this script (None where
    there is no riser to ask)."""
    riser = os.path.join(os.path.dirname(os.path.abspath(__file__)), "riser")
    if not os.path.exists(riser):
        return None
    resolved = json.loads(subprocess.run([riser, "resolve", f"preset:{preset}"], check=True,
                                         capture_output=True, text=True).stdout)
    values = {}
    for member in members:
        node = resolved
        for key in member.split("."):
            node = node[key]
        values[member] = node
    return values


def is_preset(knobs, defaults):
    """Whether a run's knobs are the preset's values; a knob a run does not name is at its
    default (the riser section names gas.solver.convection only where it is not upwind)."""
    return defaults is not None and all(knobs.get(k, v) == v for k, v in defaults.items())


def recommendation(runs, front, defaults):
    """The sentence that chooses a default from the front: the cheapest setting on it whose error
    is no worse than the preset's own (or, without the preset's setting in the matrix, the knee:
    the cheapest within twice the best error)."""
    mine = [r for r in runs if is_preset(r["knobs"], defaults)]
    best = min(r["error"] for r in runs)
    if mine:
        target = mine[0]["error"] * 1.05 + mine[0].get("error_scatter", 0.0) * SIGNIFICANCE
        basis = f"no worse than the preset's own setting ({knob_text(mine[0]['knobs'])}: {fmt(mine[0]['error'])} for {fmt(mine[0]['wall_s'])} s)"
    else:
        target = 2.0 * best
        basis = "within twice the best error of the matrix (the preset's own setting is not in it)"
    choice = min((runs[i] for i in front if runs[i]["error"] <= target), key=lambda r: r["wall_s"])
    return choice, f"Choice: **{knob_text(choice['knobs'])}**, the cheapest setting on the front {basis}: {fmt(choice['error'])} for {fmt(choice['wall_s'])} s."


def scene_section(scene, out, lines):
    failed = [r for r in scene["runs"] if "failed" in r]
    runs = [r for r in scene["runs"] if "failed" not in r]
    members = sorted({m for r in runs for m in r["knobs"]})
    defaults = preset_values(scene["preset"], members) if runs else None
    points = [(r["wall_s"], max(r["error"], 1e-17)) for r in runs]
    front = pareto(points)
    lines.append(f"### {scene['name']}\n")
    lines.append(f"Reference: {scene['reference']}. Error: {scene['error_measure']}.\n")
    if scene.get("base_patch"):
        lines.append(f"Every run applies `{json.dumps(scene['base_patch'])}` to the preset, then its knobs. "
                     "`(preset)` marks the run whose knobs are the preset's own values.\n")
    lines.append("| setting | error | wall s | steps | ms per step | SIMPLE its/step | on the front |")
    lines.append("|---|---|---|---|---|---|---|")
    for i, r in enumerate(runs):
        per_step = 1e3 * r["wall_s"] / r["steps"] if r["steps"] else 0.0
        error = fmt(r["error"]) + (f" ± {fmt(r['error_scatter'])}" if r.get("seeds", 1) > 1 else "")
        lines.append(
            f"| {knob_text(r['knobs'])}{' (preset)' if is_preset(r['knobs'], defaults) else ''} | {error} | {fmt(r['wall_s'])} | {r['steps']} | "
            f"{fmt(per_step)} | {r['outer_iterations_per_step']:.1f} | {'yes' if i in front else ''} |"
        )
    for r in failed:
        lines.append(f"| {knob_text(r['knobs'])} | failed: {failure_text(r['failed'])} | | | | | |")
    words = "; ".join(
        f"{knob_text(runs[i]['knobs'])} ({fmt(runs[i]['error'])} for {fmt(runs[i]['wall_s'])} s)" for i in front
    )
    lines.append(f"\nFront, cheapest first: {words}.\n")
    if runs:
        lines.append(recommendation(runs, front, defaults)[1] + "\n")
    fig, ax = plt.subplots(figsize=(6, 4.2))
    xs = [p[0] for p in points]
    ys = [p[1] for p in points]
    ax.scatter(xs, ys, color="#888888", zorder=2, label="setting")
    ax.plot([xs[i] for i in front], [ys[i] for i in front], "-o", color="#d55e00", zorder=3, label="Pareto front")
    for i, r in enumerate(runs):
        ax.annotate(knob_text(r["knobs"]), (xs[i], ys[i]), fontsize=7, xytext=(4, 3), textcoords="offset points")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time (s)")
    ax.set_ylabel("error")
    ax.set_title(f"{scene['name']}: {scene['error_measure']}", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    name = f"scene_{scene['name']}.png"
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)
    lines.append(f"![{scene['name']}: error against wall time]({name})\n")
    return front


def mean_and_error(values):
    """Mean and standard error of the mean (sample standard deviation over sqrt n)."""
    a = np.asarray(values, dtype=float)
    if len(a) < 2:
        return float(a.mean()), 0.0
    return float(a.mean()), float(a.std(ddof=1) / math.sqrt(len(a)))


def riser_summary(run):
    samples = run["samples"]
    holdups = np.array([s["statistics"]["holdup"] for s in samples])
    summary = {
        "knobs": run["knobs"],
        "wall_s": float(np.median([s["wall_s"] for s in samples])),
        "steps": samples[0]["steps"],
        "stages": {k: float(np.mean([s["stages"][k] for s in samples])) for k in samples[0]["stages"]},
        "iterations": float(np.mean([s["outer_iterations_per_step"] for s in samples])),
        "holdup_mean": holdups.mean(axis=0),
        "holdup_se": holdups.std(axis=0, ddof=1) / math.sqrt(len(samples)) if len(samples) > 1 else 0 * holdups[0],
        "seeds": len(samples),
        "end_s": None,
    }
    for key, _, _ in STATISTICS:
        summary[key] = mean_and_error([s["statistics"][key] for s in samples])
    return summary


def varying(knobs, summaries):
    """The knobs whose value is not the same in every summary (the others say nothing in a label)."""
    return {k: v for k, v in knobs.items() if any(t["knobs"].get(k) != v for t in summaries)}


def reference_index(riser, summaries):
    """The baseline the section names (the paper's setting), else the smallest time step, then
    the most cells."""
    baseline = riser.get("baseline")
    for i, s in enumerate(summaries):
        if baseline is not None and s["knobs"] == baseline:
            return i
    return min(
        range(len(summaries)),
        key=lambda i: (summaries[i]["knobs"]["time.dt_s"], -summaries[i]["knobs"]["gas.grid.nx"] * summaries[i]["knobs"]["gas.grid.ny"]),
    )


def riser_section(riser, out, lines):
    failed = [r for r in riser["runs"] if "failed" in r]
    summaries = [riser_summary(r) for r in riser["runs"] if "failed" not in r]
    ref = summaries[reference_index(riser, summaries)]
    defaults = preset_values(riser["preset"], sorted({k for s in summaries for k in s["knobs"]}))
    ref_total = float(ref["holdup_mean"].sum())
    lines.append("## The reference riser\n")
    lines.append(
        f"Preset `{riser['preset']}` (the paper's reference case) run to {riser['end_s']:g} s; every statistic is "
        f"averaged over the diagnostic records from {riser['average_from_s']:g} s on, then over {ref['seeds']} seeds "
        f"(the random bed and feed), with `{json.dumps(riser.get('base_patch', {}))}` applied to every setting. The yardstick is the baseline, {knob_text(ref['knobs'])}. "
        f"A difference is called an error only when it exceeds {SIGNIFICANCE:g} standard errors of the difference "
        "of the two seed means (the scatter); otherwise the table marks it `~` (within the scatter).\n"
    )
    lines.append(
        "Holdup: the time-mean solids area fraction in each of the height bins; its difference is "
        "sum|h - h_ref| / sum h_ref over the bins, and its scatter the same sum of the bins' standard errors.\n"
    )
    header = "| setting | wall s (median) | steps | SIMPLE its/step | holdup difference (scatter) |"
    rule = "|---|---|---|---|---|"
    for _, label, unit in STATISTICS:
        header += f" {label} {('(' + unit + ')') if unit else ''} |"
        rule += "---|"
    lines.append(header + " stage shares |")
    lines.append(rule + "---|")
    rows = []
    for s in summaries:
        se = np.sqrt(s["holdup_se"] ** 2 + ref["holdup_se"] ** 2)
        difference = float(np.abs(s["holdup_mean"] - ref["holdup_mean"]).sum() / ref_total)
        scatter = float(se.sum() / ref_total)
        s["holdup_difference"] = difference
        s["holdup_scatter"] = scatter
        significant = [difference > SIGNIFICANCE * scatter] if s is not ref else [False]
        cells = [f"{fmt(difference)} ({fmt(scatter)}){'' if significant[0] else ' ~'}" if s is not ref else f"reference (seed scatter {fmt(float(ref['holdup_se'].sum() / ref_total))})"]
        for key, _, _ in STATISTICS:
            mean, error = s[key]
            ref_mean, ref_error = ref[key]
            if s is ref:
                cells.append(f"{fmt(mean)} ± {fmt(error)}")
                continue
            delta = mean - ref_mean
            combined = math.hypot(error, ref_error)
            hit = abs(delta) > SIGNIFICANCE * combined
            significant.append(hit)
            cells.append(f"{fmt(mean)} ± {fmt(error)} ({'+' if delta >= 0 else ''}{fmt(delta)}{'' if hit else ' ~'})")
        s["significant"] = any(significant)
        rows.append(
            f"| {knob_text(s['knobs'])}{' (preset)' if is_preset(s['knobs'], defaults) else ''} | {fmt(s['wall_s'])} | {s['steps']} | {s['iterations']:.1f} | "
            + " | ".join(cells)
            + f" | {shares(s['stages'])} |"
        )
    lines.extend(rows)
    for r in failed:
        lines.append(f"| {knob_text(r['knobs'])} | failed: {failure_text(r['failed'])} |" + " |" * (len(STATISTICS) + 4))
    lines.append("")
    points = [(s["wall_s"], max(s["holdup_difference"], s["holdup_scatter"], 1e-6)) for s in summaries]
    front = pareto([(s["wall_s"], s["holdup_difference"]) for s in summaries])
    within = [s for s in summaries if s is not ref and not s["significant"]]
    cheapest = min(within, key=lambda s: s["wall_s"]) if within else ref
    lines.append(
        "Front (holdup difference against wall time, cheapest first): "
        + "; ".join(f"{knob_text(summaries[i]['knobs'])} ({fmt(summaries[i]['holdup_difference'])} for {fmt(summaries[i]['wall_s'])} s)" for i in front)
        + ".\n"
    )
    lines.append(
        f"Cheapest setting with every statistic within the scatter of the baseline: **{knob_text(cheapest['knobs'])}**, "
        f"{fmt(cheapest['wall_s'])} s against {fmt(ref['wall_s'])} s for the baseline "
        f"({ref['wall_s'] / cheapest['wall_s']:.1f} times cheaper).\n"
    )
    mine = [s for s in summaries if is_preset(s["knobs"], defaults)]
    if mine:
        verdict = "within the scatter of the baseline" if not mine[0]["significant"] or mine[0] is ref else "different from the baseline beyond the scatter"
        lines.append(
            f"The preset's own setting, {knob_text(mine[0]['knobs'])}, takes {fmt(mine[0]['wall_s'])} s and is {verdict}; "
            f"the cheapest setting within the scatter is {mine[0]['wall_s'] / cheapest['wall_s']:.1f} times cheaper than it.\n"
        )
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 5.2))
    for i, s in enumerate(summaries):
        colour = "#d55e00" if i in front else "#777777"
        if s is ref:
            ax.errorbar(s["wall_s"], s["holdup_scatter"], fmt="s", color="#0072b2", label="baseline (its seed scatter)")
        else:
            ax.errorbar(s["wall_s"], max(s["holdup_difference"], 1e-6), yerr=SIGNIFICANCE * s["holdup_scatter"], fmt="o", color=colour, capsize=3)
        shown = s["holdup_scatter"] if s is ref else max(s["holdup_difference"], 1e-6)
        ax.annotate(knob_text(varying(s["knobs"], summaries)), (s["wall_s"], shown), fontsize=7,
                    xytext=(4, -10 if i % 2 else 4), textcoords="offset points")
    fx = [summaries[i]["wall_s"] for i in front if summaries[i] is not ref]
    fy = [summaries[i]["holdup_difference"] for i in front if summaries[i] is not ref]
    ax.plot(fx, fy, "-", color="#d55e00", label="Pareto front")
    floor = SIGNIFICANCE * math.sqrt(2.0) * float(ref["holdup_se"].sum() / ref_total)
    ax.axhline(floor, ls="--", color="#0072b2", lw=0.8, label="scatter floor (2 s.e. of a difference)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time per run (s, median of seeds)")
    ax.set_ylabel("holdup profile difference from the baseline")
    ax.set_title(f"reference riser: error bars {SIGNIFICANCE:g} standard errors", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(0.0, -0.16), ncol=2)
    heights = riser["height_m"]
    for s in summaries:
        bx.plot(s["holdup_mean"], heights, label=knob_text(s["knobs"]), lw=2.5 if s is ref else 1)
    bx.set_xlabel("solids area fraction (time mean)")
    bx.set_ylabel("height (m)")
    bx.set_xscale("log")
    bx.set_title("holdup profiles, mean of seeds", fontsize=8)
    bx.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "riser.png"), dpi=110)
    plt.close(fig)
    lines.append("![reference riser: holdup difference against wall time, and the profiles](riser.png)\n")
    return summaries, ref, cheapest


def fit_exponent(xs, ys):
    slope, _ = np.polyfit(np.log(xs), np.log(ys), 1)
    return float(slope)


def scaling_section(scaling, out, lines):
    lines.append("## Scaling of the coupled riser\n")
    lines.append(
        "Wall time per step (median of the timed steps, after two that settle the start). Particle count: the "
        "reference case's initial bed (area fraction 0.14 in the lowest 3 cm) with N particles of diameter "
        "0.7 mm sqrt(748 / N), no feed, on the paper's 22 x 44 grid; at a fixed area fraction each particle then "
        "meets others N^0.5 times as often, so the collision stage alone should grow as N^1.5. Cell count: the "
        "reference case with its feed, the grid refined k times each way (up to 4: finer cells would be smaller "
        "than the particles).\n"
    )
    exponents = {}
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, (key, label) in zip(axes, [("particles", "particles"), ("cells", "cells")]):
        points = scaling[key]
        xs = [p[key] for p in points]
        ys = [p["seconds_per_step"] for p in points]
        lines.append("| cells | particles | s per step | stage shares |")
        lines.append("|---|---|---|---|")
        for p in points:
            lines.append(f"| {p['cells']} | {p['particles']} | {fmt(p['seconds_per_step'])} | {shares(p['stages'])} |")
        k = fit_exponent(xs, ys) if len(xs) > 1 else float("nan")
        tail = fit_exponent(xs[-3:], ys[-3:]) if len(xs) > 3 else k
        exponents[key] = (k, tail)
        lines.append(
            f"\nFitted exponent (time per step ~ {label}^k, least squares in log-log): k = {k:.2f} over "
            f"{xs[0]:g} to {xs[-1]:g}" + (f"; k = {tail:.2f} over the last three points." if len(xs) > 3 else ".") + "\n"
        )
        ax.loglog(xs, ys, "o-")
        ax.set_xlabel(label)
        ax.set_ylabel("s per step")
        ax.set_title(f"k = {k:.2f}", fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "scaling.png"), dpi=110)
    plt.close(fig)
    lines.append("![wall time per step against particle and cell count](scaling.png)\n")
    return exponents


def main():
    out = sys.argv[1]
    results = json.load(open(os.path.join(out, "results.json")))
    lines = ["# Speed against error\n"]
    lines.append(
        "Generated by `riser bench --report` from `results.json` beside this file"
        + (" (the **quick** matrix, which checks the machinery, not the numerics)" if results.get("quick") else "")
        + f", on a machine with {results['hardware_threads']} hardware threads; within a section the runs go one at a time. Every error is in "
        "its reference's own terms, every cost in wall seconds and in steps. A setting is on the **Pareto front** "
        "when no other setting is both cheaper and more accurate.\n"
    )
    if "scenes" in results:
        lines.append("## Verification scenes\n")
        for scene in results["scenes"]:
            scene_section(scene, out, lines)
    if "riser" in results:
        riser_section(results["riser"], out, lines)
    if "scaling" in results:
        scaling_section(results["scaling"], out, lines)
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"speed_vs_error_report.py: wrote {os.path.join(out, 'report.md')}")


if __name__ == "__main__":
    main()
