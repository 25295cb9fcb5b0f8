#!/usr/bin/env python3
"""Scaling of `poplar plan` from the paper's 5 x 4 garden to a 32 x 32 one (docs/benchmarks.md, "Scale").

For every garden of the series it runs `poplar -v plan FILE --weights 1,1,1,1` as a whole process under
/usr/bin/time (wall clock and peak resident set), reads the model sizes and the timings of its parts from plan.json,
and writes a Markdown table (stdout), a CSV file and an SVG plot of time and memory against the number of product
transitions (log-log). The gardens between the shipped ones are written in the style of scenarios/garden-16.yaml:
flowers at the same fractions of the grid, a 3 x 3 bird region (4 x 4 from 32 x 32 on), battery twice the side.

Python's standard library only: this script makes a figure for the documentation; nothing builds or tests with it.

Usage: tools/bench/scaling.py [--poplar build/tools/poplar] [--out docs/scaling] [--sizes 5x4,8,10,12,16,24,32]
                              [--repeat N] (best of N runs; default 1)
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SHIPPED = {"5x4": "scenarios/garden-stochastic.yaml", "16": "scenarios/garden-16.yaml",
           "32": "scenarios/garden-32.yaml"}


def scenario_text(n):
    """A square n x n garden in the style of garden-16.yaml."""
    def cell(fx, fy):
        return [min(n - 1, int(fx * n)), min(n - 1, int(fy * n))]
    side = 4 if n >= 32 else 3
    bx, by = n // 2, n // 3
    region = [[bx - 1 + dx, by - 1 + dy] for dy in range(side) for dx in range(side)]
    return "\n".join([
        f"name: garden-{n}",
        "garden:",
        f"  width: {n}",
        f"  height: {n}",
        "  flowers:",
        f"    tulip: [{cell(0.5, 9 / 16)}, {cell(1, 1)}]",
        f"    orchid: [{cell(1 / 16, 1 / 16)}, {cell(13 / 16, 4 / 16)}]",
        f"    daisy: [{cell(0, 0.5)}, {cell(10 / 16, 14 / 16)}]",
        f"bee: {{start: [0, 0], battery: {2 * n}, intended: 0.7}}",
        "bird:",
        f"  start: [{bx}, {by}]",
        f"  region: {region}",
        "rain: {start: [0.2, 0.4, 0.6, 0.8, 1.0], stop: [0.2, 0.4, 0.6, 0.8, 1.0]}",
        f"preferences: {os.path.join(REPO, 'scenarios', 'garden.pdfa.yaml')}",
        ""])


def run(poplar, scenario, workdir):
    """One whole-process plan: (wall s, peak MB, plan.json)."""
    out = os.path.join(workdir, "plan")
    timing = os.path.join(workdir, "time.txt")
    cmd = ["/usr/bin/time", "-f", "%e %M", "-o", timing, poplar, "--quiet", "plan", scenario, "--weights", "1,1,1,1",
           "--out", out]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(timing) as f:
        wall, kb = f.read().split()[-2:]
    with open(os.path.join(out, "plan.json")) as f:
        plan = json.load(f)
    return float(wall), float(kb) / 1024.0, plan


def svg(rows, path):
    """Log-log plot: wall time (s) and peak memory (MB) against product transitions."""
    w, h, left, right, top, bottom = 640, 400, 70, 70, 30, 50
    xs = [r["product_transitions"] for r in rows]
    x0, x1 = math.log10(min(xs)) - 0.1, math.log10(max(xs)) + 0.1
    series = [("wall_s", "wall time (s)", "#1f77b4", left), ("peak_mb", "peak memory (MB)", "#d62728", w - right)]
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" '
             f'font-size="12"><rect width="{w}" height="{h}" fill="white"/>']

    def px(x):
        return left + (math.log10(x) - x0) / (x1 - x0) * (w - left - right)

    for key, label, colour, axis_x in series:
        ys = [r[key] for r in rows]
        y0, y1 = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))

        def py(y, y0=y0, y1=y1):
            return top + (y1 - math.log10(y)) / (y1 - y0) * (h - top - bottom)

        points = " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in zip(xs, ys))
        parts.append(f'<polyline points="{points}" fill="none" stroke="{colour}" stroke-width="2"/>')
        for x, y in zip(xs, ys):
            parts.append(f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="3" fill="{colour}"/>')
        anchor = "end" if axis_x == left else "start"
        dx = -6 if axis_x == left else 6
        for e in range(y0, y1 + 1):
            parts.append(f'<text x="{axis_x + dx}" y="{py(10 ** e) + 4:.1f}" fill="{colour}" '
                         f'text-anchor="{anchor}">{10 ** e:g}</text>')
        parts.append(f'<text x="{axis_x}" y="{top - 10}" fill="{colour}" text-anchor="middle">{label}</text>')
    for e in range(math.ceil(x0), math.floor(x1) + 1):
        parts.insert(1, f'<line x1="{px(10 ** e):.1f}" y1="{top}" x2="{px(10 ** e):.1f}" y2="{h - bottom}" '
                     f'stroke="#ddd"/><text x="{px(10 ** e):.1f}" y="{h - bottom + 16}" '
                     f'text-anchor="middle">1e{e}</text>')
    for r in rows:
        parts.append(f'<text x="{px(r["product_transitions"]):.1f}" y="{h - bottom - 6}" font-size="10" '
                     f'text-anchor="middle">{r["garden"]}</text>')
    parts.append(f'<text x="{w / 2}" y="{h - 12}" text-anchor="middle">product transitions (counted, not stored)'
                 f'</text><rect x="{left}" y="{top}" width="{w - left - right}" height="{h - top - bottom}" '
                 f'fill="none" stroke="black"/></svg>')
    with open(path, "w") as f:
        f.write("\n".join(parts) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--poplar", default=os.path.join(REPO, "build", "tools", "poplar"))
    parser.add_argument("--out", default=os.path.join(REPO, "docs", "scaling"))
    parser.add_argument("--sizes", default="5x4,8,10,12,16,24,32")
    parser.add_argument("--repeat", type=int, default=1)
    args = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for size in args.sizes.split(","):
            scenario = os.path.join(REPO, SHIPPED.get(size, ""))
            if not os.path.isfile(scenario):
                scenario = os.path.join(tmp, f"garden-{size}.yaml")
                with open(scenario, "w") as f:
                    f.write(scenario_text(int(size)))
            best = None
            for _ in range(args.repeat):
                wall, mb, plan = run(args.poplar, scenario, tmp)
                if best is None or wall < best[0]:
                    best = (wall, mb, plan)
            wall, mb, plan = best
            model, t = plan["model"], plan["timings_seconds"]
            rows.append({"garden": size if "x" in size else f"{size}x{size}", "mdp_states": model["mdp_states"],
                         "mdp_transitions": model["mdp_transitions"], "product_states": model["product_states"],
                         "product_transitions": model["product_transitions"], "wall_s": wall, "peak_mb": mb,
                         "mdp_s": t["mdp"], "product_s": t["product"], "setup_s": t["solver_setup"],
                         "solve_s": t["weighted"]})
            print(f"{rows[-1]['garden']}: {wall:.2f} s, {mb:.0f} MB", file=sys.stderr)
    with open(args.out + ".csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    svg(rows, args.out + ".svg")
    print("| garden | MDP states / transitions | product states / transitions | wall | peak RSS | MDP | product | "
          "set-up | solve |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for r in rows:
        print(f"| {r['garden']} | {r['mdp_states']:,} / {r['mdp_transitions']:,} | {r['product_states']:,} / "
              f"{r['product_transitions']:,} | {r['wall_s']:.2f} s | {r['peak_mb']:.0f} MB | {r['mdp_s']:.3f} s | "
              f"{r['product_s']:.3f} s | {r['setup_s']:.3f} s | {r['solve_s']:.3f} s |")


if __name__ == "__main__":
    main()
