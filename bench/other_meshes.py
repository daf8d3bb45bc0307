#!/usr/bin/python3
"""Beyond the quality benchmark's nine models: the default call against a variant of it
(the fpsmooth options given) on the other triangle meshes of CGAL's data folder, under
noise, so that a change judged on the benchmark is also seen on meshes it was not tuned on.

usage: /usr/bin/python3 bench/other_meshes.py BUILD --variant="OPTIONS" [--cases normal:0.1,...]
           [--seeds 1,2,3] [--faces 150:40000] [--archive data.tar.gz] [--markdown FILE]
           [--json FILE] [--jobs 2]

Every mesh of the folder with only triangles and a face count within --faces that is not
one of the benchmark's models gets the noise of each case (`fpsmooth noise`, the level in
mean edge lengths) for each seed, then the default call and the variant; both results
are compared with the clean mesh (`fpsmooth compare`): the mean face-normal error in
degrees and the faces folded over (more than 90 degrees off). The summary gives the
geometric mean of the variant's error over the default's (per mesh and case, means over
the seeds), the cases where either is ahead by more than 0.1%, the folds summed, and
the runs where the two differ by more than 5% (mostly a decision of the call that went
the other way: a stop, a rerun, a fallback).
"""
import math
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

from fpsmooth_runs import (data_folder_parser, extract_meshes, mesh_name, measure, off_faces,
                           parsed_data_folder_arguments, run, write_outputs)
from quality import CAD_MODELS, ORGANIC_MODELS

BENCHMARK_MODELS = set(CAD_MODELS + ORGANIC_MODELS)


def selected(path, least, most):
    """Whether the mesh at `path` is a triangle mesh of `least` to `most` faces outside the benchmark."""
    if mesh_name(path) in BENCHMARK_MODELS:
        return False
    faces = off_faces(path)
    return faces is not None and least <= len(faces) <= most and all(r[0] == "3" for r in faces)


def run_case(tool, variant, clean, case, seed, workdir):
    """One noisy copy of `clean`: the default's and the variant's error and folds, or None
    where the tool refused the mesh."""
    direction, level = case.split(":")
    stem = os.path.join(workdir, f"{mesh_name(clean)}_{direction}{level}_{seed}")
    try:
        run([tool, "noise", clean, stem + ".off", "--level", level, "--seed", seed, "--direction", direction])
        figures = {}
        for name, options in (("default", []), ("variant", variant)):
            run([tool, "smooth", stem + ".off", f"{stem}_{name}.off", "--threads", "1"] + options)
            c = measure(tool, clean, f"{stem}_{name}.off")
            figures[name] = {"angle": c["mean_normal_angle_degrees"], "flipped": c["faces_flipped"]}
        return figures
    except subprocess.CalledProcessError:
        return None


def summary(records, variant):
    groups = {}
    for r in records:
        groups.setdefault((r["mesh"], r["case"]), []).append(r)

    def mean(rows, name, metric):
        return sum(r[name][metric] for r in rows) / len(rows)

    logs, ahead, behind, lines = [], 0, 0, []
    for (mesh, case), rows in sorted(groups.items()):
        d, v = mean(rows, "default", "angle"), mean(rows, "variant", "angle")
        if d <= 0 or v <= 0:
            continue
        logs.append(math.log(v / d))
        ahead += v < 0.999 * d
        behind += v > 1.001 * d
        lines.append(f"| {mesh} | {case} | {d:.3f} | {v:.3f} | {v / d:.4f} | "
                     f"{sum(r['default']['flipped'] for r in rows)} | {sum(r['variant']['flipped'] for r in rows)} |")
    jumps = [r for r in records if min(r["default"]["angle"], r["variant"]["angle"]) > 0 and
             abs(math.log(r["variant"]["angle"] / r["default"]["angle"])) > math.log(1.05)]
    folds = [sum(r[n]["flipped"] for r in records) for n in ("default", "variant")]
    head = [f"The variant `{' '.join(variant)}` against the default call on {len(groups)} mesh and noise cases "
            f"({len(records)} runs, {len({m for m, _ in groups})} meshes): error {math.exp(sum(logs) / len(logs)):.4f} "
            f"times the default's (geometric mean over the cases), ahead in {ahead} cases and behind in {behind} "
            f"by more than 0.1%; faces folded over, summed: {folds[1]} against {folds[0]}; runs more than 5% apart: "
            f"{len(jumps)} (" + ", ".join(f"{r['mesh']} {r['case']} seed {r['seed']} {r['variant']['angle']:.2f} "
                                          f"against {r['default']['angle']:.2f}" for r in jumps) + ").", "",
            "| mesh | case | default | variant | variant / default | folded: default | folded: variant |",
            "|---|---|---:|---:|---:|---:|---:|"]
    return "\n".join(head + lines) + "\n"


def main():
    p = data_folder_parser(__doc__.splitlines()[0])
    p.add_argument("--variant", required=True,
                   help="fpsmooth smooth options of the variant, in one argument: --variant=\"--tangential 0\"")
    p.add_argument("--cases", default="normal:0.1,normal:0.3,random:0.3")
    p.add_argument("--seeds", default="1,2,3")
    p.add_argument("--faces", default="150:40000", help="LEAST:MOST faces of the meshes taken")
    a = parsed_data_folder_arguments(p)
    tool, variant = os.path.join(a.build, "fpsmooth"), a.variant.split()
    least, most = (int(x) for x in a.faces.split(":"))
    with tempfile.TemporaryDirectory() as workdir:
        meshes = [m for m in extract_meshes(a.archive, workdir) if selected(m, least, most)]
        jobs = [(m, c, s) for m in meshes for c in a.cases.split(",") for s in a.seeds.split(",")]
        with ThreadPoolExecutor(a.jobs) as ex:
            results = list(ex.map(lambda j: run_case(tool, variant, *j, workdir), jobs))
    records = [{"mesh": mesh_name(m), "case": c, "seed": s, **f}
               for (m, c, s), f in zip(jobs, results) if f]
    if not any(r["default"]["angle"] > 0 and r["variant"]["angle"] > 0 for r in records):
        sys.exit(f"no mesh of {a.archive} with {a.faces} faces gave both results")
    write_outputs(a, summary(records, variant), {"variant": variant, "records": records})


if __name__ == "__main__":
    main()
