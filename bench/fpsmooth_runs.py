"""Shared helpers of the benchmark scripts: run the fpsmooth tool and read its figures, the
MeshLab filter scripts the peers run with, and the runs over CGAL's data folder."""
import argparse
import json
import os
import subprocess
import sys
import tarfile


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True)


def measure(tool, reference, result):
    """`fpsmooth compare --json` of `result` against `reference`, as a dict."""
    return json.loads(run([tool, "compare", reference, result, "--json"]).stdout)


def argument_parser(description, levels, seeds):
    """The arguments every benchmark takes: the tool, the clean meshes, the noise levels,
    the seeds and the number of iterations."""
    p = argparse.ArgumentParser(description=description)
    p.add_argument("tool", help="the fpsmooth binary")
    p.add_argument("meshes", nargs="+", help="clean meshes (the references)")
    p.add_argument("--levels", default=levels, help="noise levels, in mean edge lengths")
    p.add_argument("--seeds", default=seeds)
    p.add_argument("--iterations", default="30")
    return p


def meshlab_script(name, params):
    """A meshlabserver filter script running the filter `name` with `params`, a list of
    (type, value, name); meshlabserver needs every parameter of the filter."""
    lines = [f'  <Param type="{t}" value="{v}" name="{n}"/>' for t, v, n in params]
    return ("<!DOCTYPE FilterScript>\n<FilterScript>\n" + f' <filter name="{name}">\n' + "\n".join(lines) +
            '\n  <Param type="RichBool" value="false" name="Selected"/>\n </filter>\n</FilterScript>\n')


def twostep_script(steps, normal=1, fit=1):
    """MeshLab 2020.09's TwoStep Smooth (Belyaev and Ohtake 2003): STEPS iterations of
    NORMAL normal-smoothing and FIT vertex-fitting steps, feature angle 60 degrees. Its
    defaults are 3 x 20 x 20; 30 x 1 x 1 is its strongest setting on these benchmarks."""
    return meshlab_script("TwoStep Smooth", [("RichInt", steps, "stepSmoothNum"), ("RichFloat", 60, "normalThr"),
                                             ("RichInt", normal, "stepNormalNum"), ("RichInt", fit, "stepFitNum")])


def taubin_script(steps=10):
    """MeshLab's Taubin Smooth with its defaults: lambda 0.5, mu -0.53, 10 steps."""
    return meshlab_script("Taubin Smooth", [("RichFloat", 0.5, "lambda"), ("RichFloat", -0.53, "mu"),
                                            ("RichInt", steps, "stepSmoothNum")])



def extract_meshes(archive, workdir):
    """Extracts the OFF meshes of CGAL's data archive into `workdir`; their paths, sorted."""
    with tarfile.open(archive) as tar:
        members = [m for m in tar.getmembers() if m.isfile() and m.name.startswith("data/meshes/")
                   and m.name.endswith(".off")]
        tar.extractall(workdir, members=members)
    return sorted(os.path.join(workdir, m.name) for m in members)


def mesh_name(path):
    """The name of the mesh file at `path`: its base name without `.off`."""
    return os.path.basename(path)[:-4]


def off_faces(path):
    """The face records (lists of fields) of the ASCII OFF file at `path`, or None where
    its header cannot be read (the tool then decides)."""
    with open(path, errors="replace") as f:
        records = [r for r in (line.split("#")[0].split() for line in f) if r]
    try:
        counts, first = (records[0][1:], 1) if len(records[0]) > 2 else (records[1], 2)
        vertices, faces = int(counts[0]), int(counts[1])
    except (IndexError, ValueError):
        return None
    return records[first + vertices:first + vertices + faces]


def data_folder_parser(description):
    """The arguments of a run over CGAL's data folder: the build, the archive, the outputs
    and the number of meshes processed at once."""
    p = argparse.ArgumentParser(description=description)
    p.add_argument("build")
    p.add_argument("--archive", default="/usr/share/doc/libcgal-dev/data.tar.gz")
    p.add_argument("--markdown")
    p.add_argument("--json")
    p.add_argument("--jobs", type=int, default=2)
    return p


def parsed_data_folder_arguments(p):
    a = p.parse_args()
    if not os.path.exists(a.archive):
        sys.exit(f"{a.archive}: no such file (Debian's libcgal-dev has it)")
    return a


def write_outputs(a, text, data):
    """Prints `text` and writes it to --markdown, `data` to --json, where given."""
    print(text)
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(text)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(data, f, indent=1)


if __name__ == "__main__":
    # `fpsmooth_runs.py twostep STEPS NORMAL FIT` prints the script (for shell scripts)
    if len(sys.argv) == 5 and sys.argv[1] == "twostep":
        print(twostep_script(*sys.argv[2:]), end="")
    else:
        sys.exit("usage: fpsmooth_runs.py twostep STEPS NORMAL FIT")
