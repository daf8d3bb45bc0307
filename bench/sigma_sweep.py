#!/usr/bin/env python3
"""Sweeps sigma of eq. 11 as multiples of the automatic choice and prints the mean
face-normal error of each, so the automatic rule can be held against the best fixed
sigma chosen afterwards.

usage: sigma_sweep.py FPSMOOTH MESH [MESH ...] [--levels 0.1,0.2] [--seeds 1,2] [--factors ...]
"""
import os
import re
import sys
import tempfile

from fpsmooth_runs import argument_parser, measure, run


def angle_error(tool, reference, result):
    return measure(tool, reference, result)["mean_normal_angle_degrees"]


def automatic_sigma(tool, noisy, out):
    # no curved-surface rerun: it would follow the loop cut at one iteration, at another sigma
    err = run([tool, "smooth", noisy, out, "--iterations", "1", "--curved-sigma-factor", "1"]).stderr
    return float(re.search(r"sigma ([0-9.eE+-]+)", err).group(1))


def main():
    p = argument_parser(__doc__, levels="0.1,0.2,0.3,0.5", seeds="1,2")
    p.add_argument("--factors", default="0.5,1,1.5,2,4", help="multiples of the automatic sigma")
    a = p.parse_args()
    factors = [float(f) for f in a.factors.split(",")]
    print("model level | auto | " + " | ".join(f"x{f:g}" for f in factors) + " | best factor")
    with tempfile.TemporaryDirectory() as tmp:
        noisy, out = os.path.join(tmp, "noisy.off"), os.path.join(tmp, "out.off")
        for mesh in a.meshes:
            for level in a.levels.split(","):
                sums = [0.0] * (len(factors) + 1)
                seeds = a.seeds.split(",")
                for seed in seeds:
                    run([a.tool, "noise", mesh, noisy, "--level", level, "--seed", seed])
                    sigma = automatic_sigma(a.tool, noisy, out)
                    run([a.tool, "smooth", noisy, out, "--quiet", "--iterations", a.iterations])
                    sums[0] += angle_error(a.tool, mesh, out)
                    for k, f in enumerate(factors):
                        run([a.tool, "smooth", noisy, out, "--quiet", "--iterations", a.iterations,
                             "--sigma", repr(f * sigma)])
                        sums[k + 1] += angle_error(a.tool, mesh, out)
                means = [s / len(seeds) for s in sums]
                best = min(range(len(factors)), key=lambda k: means[k + 1])
                print(f"{os.path.basename(mesh)} {level} | " + " | ".join(f"{m:.2f}" for m in means)
                      + f" | x{factors[best]:g}", flush=True)


if __name__ == "__main__":
    sys.exit(main())
