#!/usr/bin/env python3
"""Times this package against MeshLab's TwoStep Smooth and CGAL's smooth_shape, in one run.

    python3 bench/performance.py BUILD_DIR [--mesh fandisk.off] [--levels 1,2,3,4,5]

Loop-subdivides the mesh (CGAL's Subdivision_method_3) to each level, adds noise, and for
each size measures, each in its own process (so that each peak memory is its own):

  * this package's default call, 1 and 2 threads: seconds per iteration as the marginal
    time (time(N + 10) - time(N)) / 10, so reading, writing and set-up cancel out;
  * MeshLab 2020.09's TwoStep Smooth through meshlabserver under xvfb-run, 1 normal and
    1 fitting step per iteration, its marginal time per iteration measured the same way
    (skipped when meshlabserver is missing);
  * CGAL's smooth_shape, one iteration's marginal time (up to --smooth-shape-max faces);
  * the time to read and to write the mesh, and each process's peak memory.

Every timing is the least of --repeats runs (default 3): the machine is shared and noisy.

Prints a table and, with --json FILE, writes every figure. Ratios are of one run on one
machine; rerun rather than compare figures from different runs.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

from fpsmooth_runs import twostep_script

def peak_mb_of(cmd):
    """Runs cmd in its own process; returns (wall seconds, its peak resident memory in MB,
    its stdout). The peak comes from the kernel's accounting of that one child (wait4)."""
    start = time.perf_counter()
    process = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    out = process.stdout.read()
    _, status, usage = os.wait4(process.pid, 0)
    wall = time.perf_counter() - start
    process.returncode = os.waitstatus_to_exitcode(status)
    if process.returncode != 0:
        sys.exit(f"failed ({process.returncode}): {' '.join(cmd)}\n{out}")
    return wall, usage.ru_maxrss / 1024.0, out


REPEATS = 3  # every timing is the least of this many runs: the machine is shared and noisy


def fpsmooth_run(perf, mesh, method, iterations, threads):
    """The least time of REPEATS runs of each phase, and the largest peak memory."""
    runs = []
    for _ in range(REPEATS):
        _, peak, out = peak_mb_of([perf, "run", mesh, method, str(iterations), str(threads)])
        figures = json.loads(out.strip().splitlines()[-1])
        figures["peak_mb"] = peak
        runs.append(figures)
    best = {key: min(run[key] for run in runs) for key in ("read", "smooth", "write")}
    best.update(faces=runs[0]["faces"], peak_mb=max(run["peak_mb"] for run in runs))
    return best


def marginal_fpsmooth(perf, mesh, base, threads, method="feature"):
    short = fpsmooth_run(perf, mesh, method, base, threads)
    long = fpsmooth_run(perf, mesh, method, base + 10, threads)
    return (long["smooth"] - short["smooth"]) / 10.0, long


def meshlab_marginal(mesh_ply, base, workdir):
    """MeshLab TwoStep seconds per iteration and its peak memory (MB)."""
    def one(steps):
        script = os.path.join(workdir, f"twostep_{steps}.mlx")
        with open(script, "w") as f:
            f.write(twostep_script(steps))
        out = os.path.join(workdir, "meshlab_out.ply")
        runs = [peak_mb_of(["xvfb-run", "-a", "meshlabserver", "-i", mesh_ply, "-o", out, "-s", script])
                for _ in range(REPEATS)]
        return min(run[0] for run in runs), max(run[1] for run in runs)
    short, _ = one(base)
    long, peak = one(base + 10)
    return (long - short) / 10.0, peak


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("build", help="the build folder (holds fpsmooth and fpsmooth_perf)")
    p.add_argument("--mesh", default=None, help="base mesh (default: CGAL's fandisk from build/data)")
    p.add_argument("--levels", default="1,2,3,4,5", help="Loop subdivision levels")
    p.add_argument("--iterations", type=int, default=5, help="N of the marginal time (N + 10) - N")
    p.add_argument("--smooth-shape-max", type=int, default=2_100_000, help="largest mesh for smooth_shape")
    p.add_argument("--json", help="write every figure to this file")
    p.add_argument("--repeats", type=int, default=3, help="runs per timing (the least is kept)")
    args = p.parse_args()
    global REPEATS
    REPEATS = args.repeats

    tool = os.path.join(args.build, "fpsmooth")
    perf = os.path.join(args.build, "fpsmooth_perf")
    base = args.mesh or os.path.join(args.build, "data", "data", "meshes", "fandisk.off")
    have_meshlab = shutil.which("meshlabserver") and shutil.which("xvfb-run")
    results = []
    with tempfile.TemporaryDirectory(prefix="fpsmooth-perf-") as workdir:
        for level in [int(x) for x in args.levels.split(",")]:
            clean = os.path.join(workdir, f"level{level}.ply")
            noisy = os.path.join(workdir, f"level{level}_noisy.ply")
            subprocess.run([perf, "subdivide", base, clean, str(level)], check=True, capture_output=True)
            subprocess.run([tool, "noise", clean, noisy, "--level", "0.2", "--seed", "1"], check=True,
                           capture_output=True)
            row = {"level": level}
            row["fps_1"], one = marginal_fpsmooth(perf, noisy, args.iterations, 1)
            row["fps_2"], two = marginal_fpsmooth(perf, noisy, args.iterations, 2)
            row["paper_1"], _ = marginal_fpsmooth(perf, noisy, args.iterations, 1, "paper")
            row.update(faces=one["faces"], read=one["read"], write=one["write"], fps_peak_mb=one["peak_mb"],
                       fps_2_peak_mb=two["peak_mb"])
            if have_meshlab:
                row["meshlab"], row["meshlab_peak_mb"] = meshlab_marginal(noisy, args.iterations, workdir)
            if one["faces"] <= args.smooth_shape_max:
                s1 = fpsmooth_run(perf, noisy, "smooth_shape", 1, 1)
                s2 = fpsmooth_run(perf, noisy, "smooth_shape", 2, 1)
                row["smooth_shape"] = s2["smooth"] - s1["smooth"]
            results.append(row)
            print_row(row, len(results) == 1)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=1)


def print_row(row, header):
    if header:
        print(f"{'faces':>9} {'fps 1t s/it':>11} {'ns/face':>7} {'fps 2t':>8} {'2t gain':>7} "
              f"{'MeshLab':>8} {'ML/fps':>6} {'smooth_sh':>9} {'read s':>7} {'write s':>7} "
              f"{'fps MB':>7} {'ML MB':>7} {'paper 1t':>8} {'ML/paper':>8}")
    ml = row.get("meshlab")
    ss = row.get("smooth_shape")
    print(f"{row['faces']:>9} {row['fps_1']:>11.4f} {1e9 * row['fps_1'] / row['faces']:>7.1f} "
          f"{row['fps_2']:>8.4f} {row['fps_1'] / row['fps_2']:>7.2f} "
          f"{ml if ml is None else round(ml, 4)!s:>8} {'-' if ml is None else round(ml / row['fps_1'], 2)!s:>6} "
          f"{'-' if ss is None else round(ss, 3)!s:>9} {row['read']:>7.3f} {row['write']:>7.3f} "
          f"{row['fps_peak_mb']:>7.0f} {row.get('meshlab_peak_mb', float('nan')):>7.0f} {row['paper_1']:>8.4f} "
          f"{'-' if ml is None else round(ml / row['paper_1'], 2)!s:>8}", flush=True)


if __name__ == "__main__":
    main()
