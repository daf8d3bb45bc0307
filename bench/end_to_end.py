#!/usr/bin/env python3
"""What a user waits for: the whole `fpsmooth smooth IN.ply OUT.ply` run, from reading the
file to the written result, against MeshLab's meshlabserver on the same file, in one run.

    python3 bench/end_to_end.py BUILD_DIR [--levels 3] [--repeats 3] [--json FILE]

The input is what issue 12 names: CGAL's fandisk_large.off Loop-subdivided (CGAL's
Subdivision_method_3, through fpsmooth_perf) to each level, 0.2 mean edge lengths of
noise along the normals (seed 1), stored as the binary little-endian PLY of floats
that MeshLab writes (converted by meshlabserver; without MeshLab, the tool's own binary
PLY of doubles). For each size, each run in its own process, the least wall time of
--repeats runs and the largest peak resident memory (the kernel's count for the child):

  * fpsmooth smooth, the default call (30 iterations), 1 and 2 threads;
  * fpsmooth_perf read_write: the tool's reading, working copy and writing, each timed,
    and the ASCII writing's speed in MB per second;
  * fpsmooth smooth --iterations 1 --curved-sigma-factor 1, 1 thread: what the set-up
    costs besides (without the curved-surface rerun, which would follow a loop cut at
    one iteration);
  * meshlabserver with TwoStep Smooth 30 x 1 x 1 at 60 degrees, PLY in and out.

With several levels, each row also gives the whole run's time per face and its peak
bytes per face (issue 12's goal 3: time per face constant within 20% across sizes, about
200 bytes per face at peak), and --plot FILE draws both against the number of faces.
--meshlab-max FACES skips MeshLab above that size (its 30 iterations take minutes there).
--torus FACES adds goal 3's largest mesh: `bench/square_torus.py`'s noisy square-section
torus of that many faces (CGAL's subdivision cannot make 100 M faces on 24 GB), one
default run on two threads, its time and peak memory (no MeshLab, no repeats).

Ratios are of one run on one machine; rerun rather than compare figures of two runs.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

from fpsmooth_runs import twostep_script
from performance import peak_mb_of


def best_of(cmd, repeats):
    """The least wall time and the largest peak memory (MB) of `repeats` runs of cmd."""
    runs = [peak_mb_of(cmd) for _ in range(repeats)]
    return min(r[0] for r in runs), max(r[1] for r in runs)


def make_input(build, level, workdir, have_meshlab):
    tool, perf = os.path.join(build, "fpsmooth"), os.path.join(build, "fpsmooth_perf")
    base = os.path.join(build, "data", "data", "meshes", "fandisk_large.off")
    clean, noisy = os.path.join(workdir, "clean.ply"), os.path.join(workdir, "noisy.ply")
    subprocess.run([perf, "subdivide", base, clean, str(level)], check=True, capture_output=True)
    subprocess.run([tool, "noise", clean, noisy, "--level", "0.2", "--seed", "1"], check=True, capture_output=True)
    if not have_meshlab:
        return noisy
    scan = os.path.join(workdir, f"scan{level}.ply")
    subprocess.run(["xvfb-run", "-a", "meshlabserver", "-i", noisy, "-o", scan], check=True, capture_output=True)
    return scan


def run_torus(tool, faces):
    """One default two-thread run on the noisy square torus of about `faces` faces."""
    with tempfile.TemporaryDirectory(prefix="fpsmooth-torus-") as workdir:
        torus, out = os.path.join(workdir, "torus.ply"), os.path.join(workdir, "out.ply")
        generator = os.path.join(os.path.dirname(os.path.abspath(__file__)), "square_torus.py")
        subprocess.run([sys.executable, generator, torus, "--faces", str(faces)], check=True, capture_output=True)
        row = {"torus": True, "faces": faces_of(torus), "input_mb": os.path.getsize(torus) / 1e6}
        row["fps_2"], row["fps_2_mb"] = best_of([tool, "smooth", torus, out, "--quiet", "--threads", "2"], 1)
        return row


def faces_of(ply):
    with open(ply, "rb") as f:
        for line in f:
            if line.startswith(b"element face"):
                return int(line.split()[2])
            if line.startswith(b"end_header"):
                break
    sys.exit(f"{ply}: no face element")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("build", help="the build folder (holds fpsmooth and fpsmooth_perf)")
    p.add_argument("--levels", default="3", help="Loop subdivision levels of fandisk_large (3: 2,027,648 faces)")
    p.add_argument("--repeats", type=int, default=3, help="runs per timing (the least is kept)")
    p.add_argument("--json", help="write every figure to this file")
    p.add_argument("--plot", help="write an SVG of time and peak memory per face against size")
    p.add_argument("--meshlab-max", type=int, default=None, help="run MeshLab only up to this many faces")
    p.add_argument("--torus", type=int, default=None, help="also smooth a noisy square torus of this many faces")
    args = p.parse_args()
    tool = os.path.join(args.build, "fpsmooth")
    have_meshlab = bool(shutil.which("meshlabserver") and shutil.which("xvfb-run"))
    rows = []
    for level in [int(x) for x in args.levels.split(",")]:
        with tempfile.TemporaryDirectory(prefix="fpsmooth-e2e-") as workdir:
            scan = make_input(args.build, level, workdir, have_meshlab)
            out = os.path.join(workdir, "out.ply")
            row = {"level": level, "faces": faces_of(scan), "input_mb": os.path.getsize(scan) / 1e6}
            smooth = [tool, "smooth", scan, out, "--quiet"]
            row["fps_1"], row["fps_1_mb"] = best_of(smooth + ["--threads", "1"], args.repeats)
            row["fps_2"], row["fps_2_mb"] = best_of(smooth + ["--threads", "2"], args.repeats)
            io = [json.loads(subprocess.run([os.path.join(args.build, "fpsmooth_perf"), "read_write", scan],
                                            check=True, capture_output=True, text=True).stdout)
                  for _ in range(args.repeats)]
            for key in ("read", "copy", "write", "write_ascii"):
                row[key] = min(r[key] for r in io)
            row["ascii_mb_per_s"] = io[0]["ascii_mb"] / row["write_ascii"]
            one_iteration = ["--threads", "1", "--iterations", "1", "--curved-sigma-factor", "1"]
            row["one_iteration"], _ = best_of(smooth + one_iteration, args.repeats)
            row["output_same_encoding"] = open(out, "rb").read(64).split(b"\n")[1] == \
                open(scan, "rb").read(64).split(b"\n")[1]
            if have_meshlab and (args.meshlab_max is None or row["faces"] <= args.meshlab_max):
                script = os.path.join(workdir, "twostep.mlx")
                with open(script, "w") as f:
                    f.write(twostep_script(30))
                row["meshlab"], row["meshlab_mb"] = best_of(
                    ["xvfb-run", "-a", "meshlabserver", "-i", scan, "-o", out, "-s", script], args.repeats)
            rows.append(row)
            print_row(row, len(rows) == 1)
    if args.torus:
        torus_row = run_torus(tool, args.torus)
        print(f"square torus: {torus_row['faces']} faces, 2 threads {torus_row['fps_2']:.1f} s "
              f"({1e9 * torus_row['fps_2'] / torus_row['faces']:.0f} ns per face), peak {torus_row['fps_2_mb']:.0f} MiB "
              f"({torus_row['fps_2_mb'] * 2 ** 20 / torus_row['faces']:.0f} bytes per face)", flush=True)
        rows.append(torus_row)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)
    if args.plot:
        plot(rows, args.plot)


def plot(rows, path):
    """Time per face of the whole run and peak bytes per face, against the number of faces."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    torus = [r for r in rows if r.get("torus")]
    rows = [r for r in rows if not r.get("torus")]
    fig, (time_axes, memory_axes) = plt.subplots(1, 2, figsize=(10, 4))
    series = [("fps_1", "fpsmooth, 1 thread", "C0"), ("fps_2", "fpsmooth, 2 threads", "C1"),
              ("meshlab", "MeshLab TwoStep 30 x 1 x 1", "C2")]
    for key, label, color in series:
        points = [(r["faces"], 1e6 * r[key] / r["faces"]) for r in rows if key in r]
        if points:
            time_axes.plot(*zip(*points), marker="o", color=color, label=label)
        mb = key + "_mb"
        points = [(r["faces"], r[mb] * 2 ** 20 / r["faces"]) for r in rows if mb in r]
        if points and key != "fps_2":
            memory_axes.plot(*zip(*points), marker="o", color=color, label=label)
    for r in torus:
        label = "fpsmooth, 2 threads, square torus"
        time_axes.plot(r["faces"], 1e6 * r["fps_2"] / r["faces"], marker="s", color="C3", linestyle="none", label=label)
        memory_axes.plot(r["faces"], r["fps_2_mb"] * 2 ** 20 / r["faces"], marker="s", color="C3", linestyle="none",
                         label=label)
    memory_axes.axhline(200, color="grey", linestyle="--", label="issue 12's 200 bytes per face")
    for axes, title in ((time_axes, "whole run, microseconds per face"), (memory_axes, "peak memory, bytes per face")):
        axes.set_xscale("log")
        axes.set_xlabel("faces")
        axes.set_title(title)
        axes.set_ylim(bottom=0)
        axes.grid(True, alpha=0.3)
        axes.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path)


def print_row(row, header):
    if header:
        print(f"{'faces':>9} {'MB in':>6} {'fps 1t s':>8} {'ns/face':>7} {'fps 2t s':>8} {'2t gain':>7} {'read s':>6} {'copy s':>6} {'write s':>7} {'ASCII MB/s':>10} "
              f"{'1 it s':>6} {'MeshLab s':>9} {'ML/fps':>6} {'fps MB':>7} {'B/face':>6} {'ML MB':>6} {'same enc':>8}")
    ml = row.get("meshlab")
    print(f"{row['faces']:>9} {row['input_mb']:>6.1f} {row['fps_1']:>8.2f} {1e9 * row['fps_1'] / row['faces']:>7.0f} "
          f"{row['fps_2']:>8.2f} "
          f"{row['fps_1'] / row['fps_2']:>7.2f} {row['read']:>6.2f} {row['copy']:>6.2f} {row['write']:>7.2f} "
          f"{row['ascii_mb_per_s']:>10.0f} {row['one_iteration']:>6.2f} "
          f"{'-' if ml is None else round(ml, 2)!s:>9} {'-' if ml is None else round(ml / row['fps_1'], 2)!s:>6} "
          f"{row['fps_1_mb']:>7.0f} {row['fps_1_mb'] * 2 ** 20 / row['faces']:>6.0f} "
          f"{row.get('meshlab_mb', float('nan')):>6.0f} {row['output_same_encoding']!s:>8}",
          flush=True)


if __name__ == "__main__":
    main()
