#!/usr/bin/python3
"""Quality benchmark: this package against its peers, side by side on the very same noisy
files. For every model, noise case and seed it makes one noisy mesh with `fpsmooth noise`,
runs every method on it and measures the result against the clean model with `fpsmooth
compare` (mean face-normal angle error, Ev, Hausdorff distance, volume change) and the
wall time. The published benchmark inputs (noisy file and ground truth, faces matched by
index) run through the same methods once each.

usage: /usr/bin/python3 bench/quality.py BUILD [--models fandisk,...] [--cases normal:0.1,...]
           [--seeds 1,2,3,4,5] [--methods default,...] [--literature DIR] [--meshsdfilter PROGRAM] [--jobs 2]
           [--json FILE] [--markdown FILE] [--plots DIR] [--from-json FILE]

BUILD is the build folder holding fpsmooth and fpsmooth_perf (CGAL's functions); the
models are CGAL's data meshes unpacked there by the build (BUILD/data/data/meshes). Peers
that are not installed (meshlabserver and xvfb-run, python3-open3d, MeshSDFilter's
MeshDenoiser given as --meshsdfilter) are skipped with a note. Run with Debian's
/usr/bin/python3: python3-open3d is built for it.
"""
import argparse
import hashlib
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

from fpsmooth_runs import taubin_script, twostep_script

CAD_MODELS = ["fandisk", "anchor_dense", "joint", "turbine", "part", "mech-holes-shark"]
ORGANIC_MODELS = ["bunny00", "armadillo", "elephant"]
CASES = "normal:0.1,normal:0.2,normal:0.3,normal:0.5,random:0.3"
LITERATURE = [  # folder, noisy, ground truth, label
    ("guided-denoising", "Fandisk0.3_noisy.obj", "Fandisk0.3_gt.obj", "GuidedDenoising Fandisk0.3"),
    ("guided-denoising", "Fandisk0.7_noisy.obj", "Fandisk0.7_gt.obj", "GuidedDenoising Fandisk0.7"),
    ("guided-denoising", "Block0.4_noisy.obj", "Block0.4_gt.obj", "GuidedDenoising Block0.4"),
    ("guided-denoising", "SharpSphere0.3_noisy.obj", "SharpSphere0.3_gt.obj", "GuidedDenoising SharpSphere0.3"),
    ("guided-denoising", "Bunny0.2_noisy.obj", "Bunny0.2_gt.obj", "GuidedDenoising Bunny0.2"),
    ("guided-denoising", "Nicolo0.2_noisy.obj", "Nicolo0.2_gt.obj", "GuidedDenoising Nicolo0.2"),
    ("guided-denoising", "Julius0.2_noisy.obj", "Julius0.2_gt.obj", "GuidedDenoising Julius0.2"),
    ("guided-denoising", "Twelve0.5Impulsive_noisy.obj", "Twelve0.5Impulsive_gt.obj", "GuidedDenoising Twelve0.5Impulsive"),
    ("mesh-tgv", "fandisk_noisy.obj", "fandisk_gt.obj", "MeshTGV fandisk (0.25)"),
    ("mesh-tgv", "block_noisy.obj", "block_gt.obj", "MeshTGV block (random 0.35)"),
    ("gcn-denoiser", "fandisk_noisy.obj", "fandisk_gt.obj", "GCN-Denoiser fandisk (0.6)"),
]

OPEN3D_TAUBIN = """
import sys, open3d
mesh = open3d.io.read_triangle_mesh(sys.argv[1])
mesh = mesh.filter_smooth_taubin(number_of_iterations=30)
sys.exit(0 if open3d.io.write_triangle_mesh(sys.argv[2], mesh, write_ascii=True) else 1)
"""
SMOOTH_SHAPE_TIME_STEPS = ["1e-6", "1e-5", "1e-4"]
# MeshSDFilter's shipped DenoisingOptions.txt (Zhang et al. 2019, github bldeng/MeshSDFilter)
MESHSDFILTER_OPTIONS = """Lambda 2
Eta 1.5
Mu 1.5
Nu 0.3
MeshUpdateClosenessWeight 0.001
MeshUpdateIterations 20
OuterIterations 5
"""


def fpsmooth_args(*options):
    return lambda tools, noisy, out: [tools.fpsmooth, "smooth", noisy, out, "--quiet", "--threads", "1", *options]


def cgal_args(method, *extra):
    return lambda tools, noisy, out: [tools.perf, "smooth", noisy, out, method, *extra]


def meshlab_args(script):
    """meshlabserver on an OFF copy of the input (it aborts on the published OBJ files)."""
    def command(tools, noisy, out):
        if not noisy.endswith(".off"):
            # named after the whole path: two published folders both hold fandisk_noisy.obj
            copy = os.path.join(tools.workdir, hashlib.sha1(noisy.encode()).hexdigest()[:12] + ".off")
            if not os.path.exists(copy):
                run([tools.fpsmooth, "noise", noisy, copy, "--level", "0"])
            noisy = copy
        return ["xvfb-run", "-a", "meshlabserver", "-i", noisy, "-o", out, "-s", tools.script(script)]
    return command


def meshsdfilter_args(tools, noisy, out):
    """MeshSDFilter's MeshDenoiser at its shipped options, on one OpenMP thread like the others."""
    return ["env", "OMP_NUM_THREADS=1", tools.meshsdfilter, tools.script(MESHSDFILTER_OPTIONS, ".txt"), noisy, out]


# name -> (label, command maker, peer needed); the package's methods first
METHODS = {
    "default": ("this package, default call", fpsmooth_args(), None),
    "paper": ("the paper's method (feature-weighted with the nearest normal, 1 pass, no tangential relaxation or "
              "fold untangling, no displacement bound, area weights in the vertex update)",
              fpsmooth_args("--filter", "feature", "--normal-passes", "1", "--tangential", "0", "--untangle", "0",
                            "--unbounded", "--nearest-normal", "--vertex-area-exponent", "1"), None),
    "default_nearest_normal": ("the default with the paper's nearest normal instead of the near mean",
                               fpsmooth_args("--nearest-normal"), None),
    "default_unbounded": ("the default without its displacement bounds", fpsmooth_args("--unbounded"), None),
    "default_rms_unbounded": ("the default without its root mean square displacement bound",
                              fpsmooth_args("--rms-unbounded"), None),
    "default_1_pass": ("the default with 1 filter pass per vertex update instead of 2",
                       fpsmooth_args("--normal-passes", "1"), None),
    "default_2_vertex_steps": ("the default with 2 vertex-update steps per iteration instead of 1",
                               fpsmooth_args("--vertex-steps", "2"), None),
    "feature_3": ("feature-weighted, 3 passes", fpsmooth_args("--filter", "feature", "--normal-passes", "3"), None),
    "default_no_tangential": ("the default without its tangential relaxation", fpsmooth_args("--tangential", "0"), None),
    "default_area_weights": ("the default with the paper's area weights in the vertex update instead of the area "
                             "to the power 3/4", fpsmooth_args("--vertex-area-exponent", "1"), None),
    "default_tangential_along_features": ("the default with its tangential relaxation along the features "
                                          "(beside a crease along it, not across)",
                                          fpsmooth_args("--tangential-along-features"), None),
    "default_no_untangling": ("the default without its fold untangling", fpsmooth_args("--untangle", "0"), None),
    "default_untangling_in_bounds": ("the default with its fold untangling's moves counted in the displacement "
                                     "bounds", fpsmooth_args("--count-untangling-in-bounds"), None),
    "default_no_correlation_stop": ("the default without its residual correlation stop",
                                    fpsmooth_args("--no-correlation-stop"), None),
    "default_correlation_over_thin_sheets": ("the default with the residual correlation over the faces by thin "
                                             "sheets too", fpsmooth_args("--correlation-over-thin-sheets"), None),
    "default_no_curvature_flow": ("the default without its curvature-flow fallback (where the loops took every "
                                  "move back, or their result reads as a mesh too coarse for its creases)",
                                  fpsmooth_args("--no-curvature-flow"), None),
    "default_no_thin_sheet_fairing": ("the default without its thin-sheet fairing (where the loops moved the "
                                      "vertices by thin sheets beyond the noise)",
                                      fpsmooth_args("--no-thin-sheet-fairing"), None),
    "default_no_volume_restoration": ("the default without its volume restoration (the enclosed volume the loops "
                                      "left on a closed mesh)", fpsmooth_args("--no-volume-restoration"), None),
    "default_no_high_noise_guidance": ("the default without its guidance normals at high noise (the near mean at "
                                       "every noise level)", fpsmooth_args("--no-high-noise-guidance"), None),
    "default_no_bound_raise": ("the default without its white-residual bound raise",
                               fpsmooth_args("--no-bound-raise"), None),
    "default_no_curved_rerun": ("the default without its curved-surface rerun",
                                fpsmooth_args("--curved-sigma-factor", "1"), None),
    "default_no_low_pass": ("the default without its low-pass candidate (the curved-surface rerun's result "
                            "always)", fpsmooth_args("--no-low-pass"), None),
    "default_no_rerun_at_iteration_limit": ("the default with its curved-surface rerun only where the correlation "
                                            "stop ended the loop, not where it ran every iteration",
                                            fpsmooth_args("--no-rerun-at-iteration-limit"), None),
    "default_rms_as_distances": ("the default with its automatic root mean square bound against the whole "
                                 "moves, not along the normals", fpsmooth_args("--rms-as-distances"), None),
    "default_no_noise_correction": ("the default without its residual-noise correction",
                                    fpsmooth_args("--noise-corrections", "0"), None),
    "default_surface_reading_1": ("the default with its residual-noise correction as before: 2 rounds, the "
                                  "result's reading taken as it is",
                                  fpsmooth_args("--noise-corrections", "2", "--surface-reading", "1"), None),
    "bilateral": ("bilateral filter (Zheng et al. 2011), automatic sigmas", fpsmooth_args("--filter", "bilateral"),
                  None),
    "bilateral_fixed": ("bilateral filter, range sigma 0.35", fpsmooth_args("--filter", "bilateral", "--range-sigma",
                                                                          "0.35"), None),
    "bilateral_20x10": ("bilateral filter, range sigma 0.35, 20 iterations of 10 vertex steps",
                        fpsmooth_args("--filter", "bilateral", "--range-sigma", "0.35", "--iterations", "20",
                                      "--vertex-steps", "10"), None),
    "guided": ("guided filter (Zhang et al. 2015), its settings: range sigma 0.35, 20 iterations of 10 vertex steps",
               fpsmooth_args("--filter", "guided", "--iterations", "20"), None),
    "guided_25": ("guided filter, range sigma 0.25, 20 iterations of 10 vertex steps",
                  fpsmooth_args("--filter", "guided", "--range-sigma", "0.25", "--iterations", "20",
                                "--vertex-steps", "10"), None),
    "mean": ("mean filter (eqs. 2-3)", fpsmooth_args("--filter", "mean"), None),
    "median": ("angle-median filter (eq. 1)", fpsmooth_args("--filter", "median"), None),
    "nearest": ("nearest-normal filter (eq. 9)", fpsmooth_args("--filter", "nearest"), None),
    "smooth_shape": ("CGAL smooth_shape, 10 it., best time step of " + "/".join(SMOOTH_SHAPE_TIME_STEPS),
                     None, "perf"),
    "angle_and_area": ("CGAL angle_and_area_smoothing (defaults)", cgal_args("angle_and_area", "1"), "perf"),
    "twostep_default": ("MeshLab TwoStep (defaults: 3 x 20 x 20, 60 deg)", meshlab_args(twostep_script(3, 20, 20)),
                        "meshlab"),
    "twostep_30": ("MeshLab TwoStep 30 x 1 x 1, 60 deg", meshlab_args(twostep_script(30)), "meshlab"),
    "taubin_meshlab": ("MeshLab Taubin (defaults: 10 steps)", meshlab_args(taubin_script()),
                       "meshlab"),
    "taubin_open3d": ("Open3D Taubin, 30 it.", lambda tools, noisy, out: ["/usr/bin/python3", tools.script(
        OPEN3D_TAUBIN, ".py"), noisy, out], "open3d"),
    "meshsdfilter": ("MeshSDFilter (Zhang et al. 2019), its shipped denoising options", meshsdfilter_args,
                     "meshsdfilter"),
}
METRICS = ["angle", "ev", "hausdorff", "volume", "seconds"]


class Tools:
    """The binaries and the temporary scripts the methods run."""

    def __init__(self, build, workdir, meshsdfilter=""):
        self.fpsmooth = os.path.join(build, "fpsmooth")
        self.perf = os.path.join(build, "fpsmooth_perf")
        self.meshsdfilter = meshsdfilter
        self.workdir = workdir
        self.scripts = {}

    def script(self, text, ext=".mlx"):
        if text not in self.scripts:
            path = os.path.join(self.workdir, f"script{len(self.scripts)}{ext}")
            with open(path, "w") as f:
                f.write(text)
            self.scripts[text] = path
        return self.scripts[text]


def available_peers(build, meshsdfilter):
    have = {"perf": os.path.exists(os.path.join(build, "fpsmooth_perf"))}
    have["meshsdfilter"] = bool(meshsdfilter) and os.access(meshsdfilter, os.X_OK)
    have["meshlab"] = bool(shutil.which("meshlabserver") and shutil.which("xvfb-run"))
    have["open3d"] = subprocess.run(["/usr/bin/python3", "-c", "import open3d"], capture_output=True).returncode == 0
    return have


def run(cmd):
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"failed ({result.returncode}): {' '.join(cmd)}\n{result.stderr[-2000:]}")
    return result


def measure(tools, reference, result):
    c = json.loads(run([tools.fpsmooth, "compare", reference, result, "--json"]).stdout)
    return {"angle": c["mean_normal_angle_degrees"], "flipped": c["faces_flipped"], "ev": c["ev_per_mean_edge"],
            "hausdorff": c["hausdorff_per_diagonal"], "volume": c["volume_change"]}


def timed_measure(tools, cmd, reference, out):
    start = time.perf_counter()
    run(cmd)
    seconds = time.perf_counter() - start
    figures = measure(tools, reference, out)
    figures["seconds"] = seconds
    os.remove(out)
    return figures


def run_method(tools, method, reference, noisy, out):
    """The figures of `method` on `noisy`; smooth_shape's best time step is the one with
    the least angle error (chosen afterwards, in its favour)."""
    if method == "smooth_shape":
        tries = [timed_measure(tools, [tools.perf, "smooth", noisy, out, "smooth_shape", "10", t], reference, out)
                 for t in SMOOTH_SHAPE_TIME_STEPS]
        return min(tries, key=lambda f: f["angle"])
    return timed_measure(tools, METHODS[method][1](tools, noisy, out), reference, out)


def run_case(tools, methods, job):
    """One noisy file (a model, noise case and seed, or a published pair) and every method on it."""
    reference, noisy, key = job["reference"], job["noisy"], job["key"]
    ext = os.path.splitext(noisy)[1]
    results = {"noisy": measure(tools, reference, noisy)}
    results["noisy"]["seconds"] = 0.0
    for m in methods:
        # MeshLab writes OFF faithfully; its OBJ writer reordered one published file's faces
        out = os.path.join(tools.workdir, f"{key}_{m}_out{'.off' if METHODS[m][2] == 'meshlab' else ext}")
        try:
            results[m] = run_method(tools, m, reference, noisy, out)
        except RuntimeError as e:
            print(f"note: {m} on {key}: {str(e).splitlines()[0]}", file=sys.stderr)
    return results


def synthetic_jobs(tools, meshes, models, cases, seeds):
    jobs = []
    for model in models:
        reference = os.path.join(meshes, model + ".off")
        for case in cases:
            direction, level = case.split(":")
            for seed in seeds:
                key = f"{model}_{direction}{level}_s{seed}"
                noisy = os.path.join(tools.workdir, key + ".off")
                run([tools.fpsmooth, "noise", reference, noisy, "--level", level, "--seed", seed,
                     "--direction", direction])
                jobs.append({"reference": reference, "noisy": noisy, "key": key,
                             "model": model, "case": case, "seed": seed})
    return jobs


def literature_jobs(folder):
    jobs = []
    for sub, noisy, truth, label in LITERATURE:
        n, t = os.path.join(folder, sub, noisy), os.path.join(folder, sub, truth)
        missing = [p for p in (n, t) if not os.path.exists(p)]
        if missing:
            print(f"note: {label} left out: no {', '.join(missing)}", file=sys.stderr)
            continue
        jobs.append({"reference": t, "noisy": n, "key": label.replace(" ", "_").replace("(", "").replace(")", ""),
                     "label": label})
    return jobs


def mean_over(rows, method, metric):
    values = [r["results"][method][metric] for r in rows if method in r["results"]]
    return sum(values) / len(values) if values else float("nan")


def group(records, model, case):
    return [r for r in records if r.get("model") == model and r.get("case") == case]


def methods_of(data):
    return [m for m in ["noisy"] + list(METHODS) if any(m in r["results"] for r in data["records"])]


def markdown(data):
    """The tables: one per model (rows: methods, columns: noise cases; the angle error and
    Ev, means over seeds), the published inputs, and the wins of the default call."""
    records, methods = data["records"], methods_of(data)
    label = {"noisy": "noisy input", **{m: METHODS[m][0] for m in METHODS}}
    lines = [f"Seeds {', '.join(data['seeds'])}; {data['iterations']} iterations for this package; "
             "mean face-normal angle error in degrees, then Ev (mean vertex distance to the clean "
             "surface, in mean edge lengths), means over the seeds. Bold: the least error of the row's "
             "noise case among all methods.", ""]
    for model in data["models"]:
        cases = [c for c in data["cases"] if group(records, model, c)]
        if not cases:
            continue
        lines += [f"### {model}", "", "| method | " + " | ".join(cases) + " | time (s) |",
                  "|---|" + "---:|" * (len(cases) + 1)]
        best = {c: min(mean_over(group(records, model, c), m, "angle") for m in methods if m != "noisy")
                for c in cases}
        for m in methods:
            cells = []
            for c in cases:
                a, ev = mean_over(group(records, model, c), m, "angle"), mean_over(group(records, model, c), m, "ev")
                text = f"{a:.2f} / {ev:.3f}"
                cells.append(f"**{text}**" if m != "noisy" and a <= best[c] + 1e-9 else text)
            t = sum(mean_over(group(records, model, c), m, "seconds") for c in cases) / len(cases)
            lines.append(f"| {label[m]} | " + " | ".join(cells) + f" | {t:.2f} |")
        lines.append("")
    published = [r for r in records if "label" in r]
    if published:
        shown = [m for m in methods if m != "angle_and_area"]
        lines += ["### Published inputs", "", "Columns are the methods above by key: " +
                  "; ".join(f"`{m}` {label[m]}" for m in shown) + ".", ""]
        for metric, title in (("angle", "mean face-normal angle error (degrees)"), ("ev", "Ev (mean edge lengths)")):
            lines += [f"{title}:", "", "| input | " + " | ".join(f"`{m}`" for m in shown) + " |",
                      "|---|" + "---:|" * len(shown)]
            for r in published:
                have = [m for m in shown if m != "noisy" and m in r["results"]]
                best = min(r["results"][m][metric] for m in have)
                cells = []
                for m in shown:
                    if m not in r["results"]:
                        cells.append("-")
                        continue
                    v = r["results"][m][metric]
                    text = f"{v:.2f}" if metric == "angle" else f"{v:.3f}"
                    cells.append(f"**{text}**" if m != "noisy" and v <= best + 1e-12 else text)
                lines.append(f"| {r['label']} | " + " | ".join(cells) + " |")
            lines.append("")
    lines += wins(data, methods)
    lines += volume_changes(data, methods)
    lines += ablations(data, methods)
    return "\n".join(lines)


def peers_of(methods):
    """The peers among `methods` (the methods that need a program of another project)."""
    return [m for m in methods if m in METHODS and METHODS[m][2]]


def wins(data, methods):
    """Per model and case: the default call's error against the best of the package's
    other methods and against the best peer (CGAL, MeshLab, Open3D, MeshSDFilter)."""
    records = data["records"]
    peers = peers_of(methods)
    own = [m for m in methods if m in METHODS and not METHODS[m][2] and m != "default"]
    if not peers or not own or "default" not in methods:
        return []
    lines = ["### The default call against the package's other methods and the peers", "",
             "Folded: faces more than 90 degrees from the clean normal, mean over the seeds, for the default "
             "call and the peer that folds fewest.", "",
             "| model | case | default | best other method here | best peer | default / best peer "
             "| folded: default / fewest of a peer |",
             "|---|---|---:|---|---|---:|---:|"]
    for model in data["models"]:
        for c in data["cases"]:
            rows = group(records, model, c)
            if not rows:
                continue
            d = mean_over(rows, "default", "angle")
            o, o_who = min((mean_over(rows, m, "angle"), m) for m in own)
            p, p_who = min((mean_over(rows, m, "angle"), m) for m in peers)
            f, f_who = min((mean_over(rows, m, "flipped"), m) for m in peers)
            lines.append(f"| {model} | {c} | {d:.2f} | {o:.2f} ({o_who}) | {p:.2f} ({p_who}) | {d / p:.2f} "
                         f"| {mean_over(rows, 'default', 'flipped'):.1f} / {f:.1f} ({f_who}) |")
    return lines + [""]


def volume_changes(data, methods):
    """Per closed model and case: the default call's relative volume change and the noisy
    input's, each the largest magnitude over the seeds."""
    records = data["records"]
    if "default" not in methods:
        return []
    lines = ["### Volume change", "",
             "The default call's relative volume change against the clean mesh, and the noisy input's own, each "
             "the largest magnitude over the seeds (closed models only, '-' for open ones). The noise's uniform part "
             "along the normals changes the input's volume and cannot be told from an offset of the surface "
             "itself, so the input's own change is what an estimate from it reaches (doc/algorithm.md, "
             "\"Volume restoration\").", "", "| model | case | default: volume change | noisy input: volume change |",
             "|---|---|---:|---:|"]

    def largest(rows, method):
        volumes = [r["results"].get(method, {}).get("volume") for r in rows]
        return "-" if any(v is None for v in volumes) else f"{max(volumes, key=abs):+.4f}"

    for model in data["models"]:
        for c in data["cases"]:
            rows = [r for r in group(records, model, c) if "default" in r["results"]]
            if not rows:
                continue
            lines.append(f"| {model} | {c} | {largest(rows, 'default')} | {largest(rows, 'noisy')} |")
    return lines + [""]


ABLATION_GROUPS = [("all cases", CAD_MODELS + ORGANIC_MODELS),
                   ("regular CAD (fandisk, anchor_dense, mech-holes-shark)", ["fandisk", "anchor_dense", "mech-holes-shark"]),
                   ("turbine", ["turbine"]), ("thin-triangle CAD (joint, part)", ["joint", "part"]),
                   ("organic (bunny00, armadillo, elephant)", ORGANIC_MODELS)]


def ablations(data, methods):
    """Per method, the geometric mean over the cases of a group of (its mean error / the
    paper's method's mean error): below 1 is better than the paper's method."""
    records = data["records"]
    if "paper" not in methods:
        return []
    groups = [(title, [m for m in models if m in data["models"]]) for title, models in ABLATION_GROUPS]
    groups = [(title, models) for title, models in groups if models]
    lines = ["### Against the paper's method", "",
             "Geometric mean over the noise cases of the group of (the method's mean error / the paper's method's), "
             "the means over the seeds.", "",
             "| method | " + " | ".join(title for title, _ in groups) + " |", "|---|" + "---:|" * len(groups)]
    for m in [m for m in methods if m != "noisy"]:
        cells = []
        for _, models in groups:
            logs = [math.log(mean_over(rows, m, "angle") / mean_over(rows, "paper", "angle"))
                    for model in models for c in data["cases"]
                    for rows in [group(records, model, c)] if rows and any(m in r["results"] for r in rows)]
            cells.append(f"{math.exp(sum(logs) / len(logs)):.3f}" if logs else "-")
        lines.append(f"| `{m}` | " + " | ".join(cells) + " |")
    return lines + [""]


def plots(data, folder):
    """Error against noise level (normal direction), one panel per model, one line per method."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    records, methods = data["records"], [m for m in methods_of(data) if m != "noisy"]
    levels = [c for c in data["cases"] if c.startswith("normal:")]
    models = [m for m in data["models"] if group(records, m, levels[0])]
    columns = 3
    rows = (len(models) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(5 * columns, 3.6 * rows), squeeze=False)
    x = [float(c.split(":")[1]) for c in levels]
    for k, model in enumerate(models):
        ax = axes[k // columns][k % columns]
        for m in methods:
            y = [mean_over(group(records, model, c), m, "angle") for c in levels]
            style = {"linewidth": 2.5, "color": "black"} if m == "default" else {"linewidth": 1}
            ax.plot(x, y, marker="o", markersize=3, label=METHODS[m][0], **style)
        ax.set_title(model)
        ax.set_xlabel("noise (mean edge lengths, along the normal)")
        ax.set_ylabel("mean normal error (deg)")
        ax.set_yscale("log")
        ax.grid(True, which="both", alpha=0.3)
    for k in range(len(models), rows * columns):
        axes[k // columns][k % columns].axis("off")
    handles, names = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, names, loc="lower center", ncol=3, fontsize=8)
    fig.tight_layout(rect=(0, 0.09, 1, 1))
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, "error_vs_noise.svg")
    fig.savefig(path)
    print(f"wrote {path}", file=sys.stderr)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("build", help="build folder with fpsmooth, fpsmooth_perf and data/data/meshes")
    p.add_argument("--models", default=",".join(CAD_MODELS + ORGANIC_MODELS))
    p.add_argument("--cases", default=CASES, help="direction:level pairs, level in mean edge lengths")
    p.add_argument("--seeds", default="1,2,3,4,5")
    p.add_argument("--methods", default=",".join(METHODS))
    p.add_argument("--literature", default="",
                   help="folder of the published inputs: guided-denoising/, mesh-tgv/ and gcn-denoiser/ "
                        "with the noisy and ground-truth files of those projects (default: none)")
    p.add_argument("--meshsdfilter", default="",
                   help="MeshSDFilter's MeshDenoiser program, built from a snapshot of github bldeng/MeshSDFilter "
                        "(scripts/build_meshsdfilter.sh); without it that peer is skipped")
    p.add_argument("--jobs", type=int, default=2, help="noisy files processed at once")
    p.add_argument("--json", help="write the raw figures here")
    p.add_argument("--from-json", help="skip the runs: make the tables and plots from this raw file")
    p.add_argument("--markdown", help="write the tables here (default: stdout)")
    p.add_argument("--plots", help="write error_vs_noise.svg into this folder")
    a = p.parse_args()
    if a.from_json:
        with open(a.from_json) as f:
            data = json.load(f)
    else:
        data = benchmark(a)
    text = markdown(data)
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(text + "\n")
    else:
        print(text)
    if a.plots:
        plots(data, a.plots)


def benchmark(a):
    have = available_peers(a.build, a.meshsdfilter)
    methods = []
    for m in a.methods.split(","):
        if m not in METHODS:
            sys.exit(f"unknown method {m}; known: {', '.join(METHODS)}")
        peer = METHODS[m][2]
        if peer and not have[peer]:
            print(f"note: skipping {m}: {peer} is not available", file=sys.stderr)
        else:
            methods.append(m)
    data = {"models": [m for m in a.models.split(",") if m], "cases": a.cases.split(","), "seeds": a.seeds.split(","),
            "iterations": 30, "methods": methods, "records": []}
    with tempfile.TemporaryDirectory() as workdir:
        tools = Tools(a.build, workdir, a.meshsdfilter)
        jobs = synthetic_jobs(tools, os.path.join(a.build, "data", "data", "meshes"), data["models"],
                              data["cases"], data["seeds"])
        if a.literature:
            jobs += literature_jobs(a.literature)
        else:
            print("note: the published inputs are left out: give their folder with --literature DIR",
                  file=sys.stderr)
        start = time.perf_counter()
        with ThreadPoolExecutor(a.jobs) as pool:
            for done, (job, results) in enumerate(zip(jobs, pool.map(lambda j: run_case(tools, methods, j), jobs))):
                record = {k: v for k, v in job.items() if k not in ("reference", "noisy")}
                record["results"] = results
                data["records"].append(record)
                print(f"[{done + 1}/{len(jobs)}, {time.perf_counter() - start:.0f} s] {job['key']}: " +
                      ", ".join(f"{m} {r['angle']:.2f}" for m, r in results.items()), file=sys.stderr, flush=True)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(data, f, indent=1)
    return data


if __name__ == "__main__":
    sys.exit(main())
