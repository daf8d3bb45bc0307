#!/usr/bin/env python3
"""Quality benchmark of fpsmooth's filters: adds noise with `fpsmooth noise`, smooths the
very same noisy file with each method, and prints a Markdown table of `fpsmooth compare`
figures, the mean over seeds.

usage: quality.py FPSMOOTH MESH [MESH ...] [--levels 0.2,0.3] [--seeds 1,2,3,4,5]
                  [--direction normal] [--methods default,mean,median,nearest]
"""
import os
import sys
import tempfile
import time

from fpsmooth_runs import argument_parser, measure, run

METHODS = {
    "default": [],
    "feature": ["--filter", "feature"],
    "mean": ["--filter", "mean"],
    "median": ["--filter", "median"],
    "nearest": ["--filter", "nearest"],
}


def main():
    p = argument_parser(__doc__, levels="0.2,0.3", seeds="1,2,3,4,5")
    p.add_argument("--direction", default="normal")
    p.add_argument("--methods", default="default,mean,median,nearest")
    a = p.parse_args()
    methods = a.methods.split(",")
    seeds = a.seeds.split(",")
    print("| model | noise | method | angle error (deg) | Ev / edge | Hausdorff / diag | time (s) |")
    print("|---|---:|---|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        noisy, out = os.path.join(tmp, "noisy.off"), os.path.join(tmp, "out.off")
        for mesh in a.meshes:
            name = os.path.splitext(os.path.basename(mesh))[0]
            for level in a.levels.split(","):
                totals = {m: [0.0, 0.0, 0.0, 0.0] for m in ["noisy"] + methods}
                for seed in seeds:
                    run([a.tool, "noise", mesh, noisy, "--level", level, "--seed", seed,
                         "--direction", a.direction])
                    c = measure(a.tool, mesh, noisy)
                    totals["noisy"] = [t + x for t, x in zip(totals["noisy"], [
                        c["mean_normal_angle_degrees"], c["ev_per_mean_edge"], c["hausdorff_per_diagonal"], 0])]
                    for m in methods:
                        start = time.perf_counter()
                        run([a.tool, "smooth", noisy, out, "--quiet", "--iterations", a.iterations] + METHODS[m])
                        seconds = time.perf_counter() - start
                        c = measure(a.tool, mesh, out)
                        totals[m] = [t + x for t, x in zip(totals[m], [
                            c["mean_normal_angle_degrees"], c["ev_per_mean_edge"], c["hausdorff_per_diagonal"],
                            seconds])]
                for m, t in totals.items():
                    t = [x / len(seeds) for x in t]
                    print(f"| {name} | {level} | {m} | {t[0]:.2f} | {t[1]:.4f} | {t[2]:.5f} | {t[3]:.2f} |",
                          flush=True)


if __name__ == "__main__":
    sys.exit(main())
