"""Shared helpers of the benchmark scripts: run the fpsmooth tool and read its figures, and
the MeshLab filter scripts the peers run with."""
import argparse
import json
import subprocess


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


if __name__ == "__main__":
    # `fpsmooth_runs.py twostep STEPS NORMAL FIT` prints the script (for shell scripts)
    import sys
    if len(sys.argv) == 5 and sys.argv[1] == "twostep":
        print(twostep_script(*sys.argv[2:]), end="")
    else:
        sys.exit("usage: fpsmooth_runs.py twostep STEPS NORMAL FIT")
