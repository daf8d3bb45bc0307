"""Shared helpers of the benchmark scripts: run the fpsmooth tool and read its figures."""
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
