#!/usr/bin/python3
"""Do no harm: every clean triangle mesh of CGAL's data folder through the default call
(`fpsmooth smooth IN OUT`) and MeshLab's Taubin Smooth at its defaults (the least harmful
peer), each result compared with its input by `fpsmooth compare`: the mean face-normal
change in degrees and the Hausdorff distance relative to the bounding-box diagonal.

usage: /usr/bin/python3 bench/clean_meshes.py BUILD [--archive data.tar.gz] [--markdown FILE]
           [--json FILE] [--jobs 2]

Meshes with polygons (the goal is about triangle meshes) or that the tool cannot read
are left out and counted. Goal (issue 11): at most 0.5 degree and 0.1% of the diagonal.
"""
import os
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

from fpsmooth_runs import (data_folder_parser, extract_meshes, mesh_name, measure, off_faces,
                           parsed_data_folder_arguments, taubin_script, write_outputs)

ANGLE_GOAL, HAUSDORFF_GOAL = 0.5, 0.001








def has_polygons(path):
    """Whether the ASCII OFF file at `path` has a face of more than three vertices."""
    faces = off_faces(path)
    return faces is not None and any(r[0].isdigit() and int(r[0]) > 3 for r in faces)


def run_mesh(tool, path, workdir, script):
    name = mesh_name(path)
    if has_polygons(path):
        return name, None
    out = os.path.join(workdir, name + "_default.off")
    smoothed = subprocess.run([tool, "smooth", path, out, "--threads", "1"], capture_output=True, text=True,
                              timeout=600)
    if smoothed.returncode != 0:
        return name, None
    row = {"faces_note": smoothed.stderr.strip().splitlines()[-1] if smoothed.stderr.strip() else ""}
    try:
        c = measure(tool, path, out)
    except subprocess.CalledProcessError:
        return name, None
    row["default"] = {"angle": c["mean_normal_angle_degrees"], "hausdorff": c["hausdorff_per_diagonal"]}
    if script:
        out_t = os.path.join(workdir, name + "_taubin.off")
        r = subprocess.run(["xvfb-run", "-a", "meshlabserver", "-i", path, "-o", out_t, "-s", script],
                           capture_output=True, text=True, timeout=600)
        if r.returncode == 0 and os.path.exists(out_t):
            try:
                t = measure(tool, path, out_t)
                row["taubin_meshlab"] = {"angle": t["mean_normal_angle_degrees"],
                                         "hausdorff": t["hausdorff_per_diagonal"]}
            except subprocess.CalledProcessError:
                pass
    return name, row


def markdown(rows, skipped):
    met = [n for n, r in rows.items() if r["default"]["angle"] <= ANGLE_GOAL and
           r["default"]["hausdorff"] <= HAUSDORFF_GOAL]
    lines = [f"{len(rows)} clean triangle meshes of CGAL's data folder ({skipped} left out: polygons or "
             f"unreadable). Within the goal (at most {ANGLE_GOAL} degree and {HAUSDORFF_GOAL:.1%} of the diagonal): "
             f"{len(met)} of {len(rows)}.", "",
             "| mesh | default: normal change (deg) | default: Hausdorff / diagonal | MeshLab Taubin: normal change | "
             "MeshLab Taubin: Hausdorff | default / Taubin (normal change) |", "|---|---:|---:|---:|---:|---:|"]
    for name in sorted(rows, key=lambda n: -rows[n]["default"]["angle"]):
        r = rows[name]
        d, t = r["default"], r.get("taubin_meshlab")
        ratio = f"{d['angle'] / t['angle']:.2f}" if t and t["angle"] > 0 else "-"
        lines.append(f"| {name} | {d['angle']:.3f} | {d['hausdorff']:.5f} | " +
                     (f"{t['angle']:.3f} | {t['hausdorff']:.5f} | " if t else "- | - | ") + ratio + " |")
    return "\n".join(lines) + "\n"








def main():
    a = parsed_data_folder_arguments(data_folder_parser(__doc__.splitlines()[0]))
    tool = os.path.join(a.build, "fpsmooth")
    have_meshlab = bool(shutil.which("meshlabserver") and shutil.which("xvfb-run"))
    if not have_meshlab:
        print("note: meshlabserver or xvfb-run missing: MeshLab's Taubin is left out", file=sys.stderr)
    with tempfile.TemporaryDirectory() as workdir:
        paths = extract_meshes(a.archive, workdir)
        script = None
        if have_meshlab:
            script = os.path.join(workdir, "taubin.mlx")
            with open(script, "w") as f:
                f.write(taubin_script())
        with ThreadPoolExecutor(a.jobs) as ex:
            results = list(ex.map(lambda path: run_mesh(tool, path, workdir, script), paths))
    rows = {n: r for n, r in results if r}
    write_outputs(a, markdown(rows, len(results) - len(rows)), rows)


if __name__ == "__main__":
    main()
