"""Tests of the Python module against the fpsmooth tool (same library, same numbers) and
of every argument and every bad-input case. Run by the README's test command (ctest runs
pytest with PYTHONPATH set to the built module, FPSMOOTH_BINARY and FPSMOOTH_TEST_DATA)."""
import json
import os
import subprocess
import threading

import numpy as np
import pytest

import fpsmooth

TOOL = os.environ.get("FPSMOOTH_BINARY", "fpsmooth")
DATA = os.environ.get("FPSMOOTH_TEST_DATA", "build/data/data/meshes")


def read_off(path):
    with open(path) as f:
        words = f.read().split()
    assert words[0] == "OFF"
    n, m = int(words[1]), int(words[2])
    v = np.array(words[4:4 + 3 * n], dtype=float).reshape(n, 3)
    f = np.array(words[4 + 3 * n:4 + 3 * n + 4 * m], dtype=np.int64).reshape(m, 4)
    assert (f[:, 0] == 3).all()
    return v, f[:, 1:]


def write_off(path, v, f):
    with open(path, "w") as out:
        out.write(f"OFF\n{len(v)} {len(f)} 0\n")
        for p in v:
            out.write(" ".join(repr(float(x)) for x in p) + "\n")
        for t in f:
            out.write("3 " + " ".join(str(int(i)) for i in t) + "\n")


def tool(*args):
    return subprocess.run([TOOL, *map(str, args)], check=True, capture_output=True, text=True)


def diagonal(v):
    return float(np.linalg.norm(v.max(axis=0) - v.min(axis=0)))


@pytest.fixture(scope="module")
def noisy_fandisk(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fandisk")
    noisy = folder / "noisy.off"
    tool("noise", os.path.join(DATA, "fandisk.off"), noisy, "--level", 0.2, "--seed", 3)
    v, f = read_off(noisy)
    return folder, noisy, v, f


def tool_smooth(folder, noisy, *options):
    out = folder / "out.off"
    tool("smooth", noisy, out, "--quiet", "--threads", 1, *options)
    return read_off(out)[0]


def grid(n=8, noise=0.0, seed=1):
    """An n x n grid of the unit square, two triangles a square, z perturbed by `noise`."""
    xs, ys = np.meshgrid(np.arange(n + 1) / n, np.arange(n + 1) / n)
    v = np.column_stack([xs.ravel(), ys.ravel(), np.zeros((n + 1) ** 2)])
    v[:, 2] += np.random.default_rng(seed).normal(0, noise, len(v))
    idx = lambda i, j: j * (n + 1) + i
    f = [[idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)] for j in range(n) for i in range(n)]
    f += [[idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)] for j in range(n) for i in range(n)]
    return v, np.array(f)


# --- the same numbers as the tool -------------------------------------------------------

def test_default_call_matches_the_tool_on_a_noisy_fandisk(noisy_fandisk):
    folder, noisy, v, f = noisy_fandisk
    expected = tool_smooth(folder, noisy)
    result = fpsmooth.smooth(v, f)
    assert result.shape == v.shape and result.dtype == np.float64
    assert np.abs(result - expected).max() <= 1e-9 * diagonal(v)
    assert np.abs(result - v).max() > 1e-3 * diagonal(v)  # it did smooth


@pytest.mark.parametrize("arguments, options", [
    ({"iterations": 3}, ["--iterations", 3]),
    ({"filter": "bilateral", "iterations": 3}, ["--filter", "bilateral", "--iterations", 3]),
    ({"filter": "median", "iterations": 2}, ["--filter", "median", "--iterations", 2]),
    ({"filter": "guided", "iterations": 2}, ["--filter", "guided", "--iterations", 2]),
    ({"sigma": 0.05, "normal_passes": 1, "iterations": 3}, ["--sigma", 0.05, "--normal-passes", 1, "--iterations", 3]),
    ({"tangential": 0.02, "vertex_steps": 2, "iterations": 3},
     ["--tangential", 0.02, "--vertex-steps", 2, "--iterations", 3]),
    ({"sharp_angle": 60, "iterations": 3}, ["--sharp-angle", 60, "--iterations", 3]),
    ({"displacement_bound": float("inf"), "iterations": 3}, ["--unbounded", "--iterations", 3]),
    ({"displacement_bound": 0.002, "iterations": 3}, ["--displacement-bound", 0.002, "--iterations", 3]),
    ({"rms_displacement_bound": 0.001}, ["--rms-displacement-bound", 0.001]),
    ({"untangle": 0.5, "iterations": 3}, ["--untangle", 0.5, "--iterations", 3]),
    ({"noise_corrections": 0}, ["--noise-corrections", 0]),
    ({"surface_reading": 1.0}, ["--surface-reading", 1.0]),
    ({"count_untangling_in_bounds": True}, ["--count-untangling-in-bounds"]),
    ({"correlation_stop": -0.1}, ["--correlation-stop", -0.1]),
    ({"correlation_stop": float("inf")}, ["--no-correlation-stop"]),
    ({"curved_sigma_factor": 1.0}, ["--curved-sigma-factor", 1.0]),
    ({"curved_sigma_factor": 3.0}, ["--curved-sigma-factor", 3.0]),
    ({"low_pass": False}, ["--no-low-pass"]),
    ({"rerun_at_iteration_limit": False, "iterations": 3}, ["--no-rerun-at-iteration-limit", "--iterations", 3]),
    ({"rms_along_normals": False}, ["--rms-as-distances"]),
    ({"near_mean": False}, ["--nearest-normal"]),
    ({"tangential_along_features": True}, ["--tangential-along-features"]),
    ({"bound_raise": False}, ["--no-bound-raise"]),
    ({"thin_sheets_out_of_correlation": False}, ["--correlation-over-thin-sheets"]),
    ({"curvature_flow": False}, ["--no-curvature-flow"]),
    ({"thin_sheet_fairing": False}, ["--no-thin-sheet-fairing"]),
    ({"high_noise_guidance": False}, ["--no-high-noise-guidance"]),
    ({"volume_restoration": False}, ["--no-volume-restoration"]),
    ({"rms_displacement_bound": float("inf"), "iterations": 3}, ["--rms-unbounded", "--iterations", 3]),
    ({"filter": "bilateral", "spatial_sigma": 0.03, "range_sigma": 0.3, "iterations": 2},
     ["--filter", "bilateral", "--spatial-sigma", 0.03, "--range-sigma", 0.3, "--iterations", 2]),
    ({"tolerance": 0.5}, ["--tolerance", 0.5]),
])
def test_arguments_match_the_tool_options(noisy_fandisk, arguments, options):
    folder, noisy, v, f = noisy_fandisk
    expected = tool_smooth(folder, noisy, *options)
    assert np.abs(fpsmooth.smooth(v, f, **arguments) - expected).max() <= 1e-9 * diagonal(v)


def test_high_noise_guidance_keeps_a_very_noisy_fandisk_closer_to_the_clean_one():
    # fandisk at 0.6 mean edge lengths: the estimate reads 0.34, so the guidance normals take
    # most of the near mean's place; at 0.3 (0.24) they do not, and the keyword changes nothing
    v, f = read_off(os.path.join(DATA, "fandisk.off"))
    noisy = fpsmooth.add_noise(v, f, 0.6, seed=1)
    error = lambda p: fpsmooth.compare(v, p, f)["mean_normal_angle_degrees"]
    assert error(fpsmooth.smooth(noisy, f)) < 0.85 * error(fpsmooth.smooth(noisy, f, high_noise_guidance=False))
    less_noisy = fpsmooth.add_noise(v, f, 0.3, seed=1)
    assert np.array_equal(fpsmooth.smooth(less_noisy, f), fpsmooth.smooth(less_noisy, f, high_noise_guidance=False))


def test_curvature_flow_smooths_a_noisy_thin_triangle_mesh():
    # joint at 0.1: every move of the loops is taken back; the fallback's flow is what moves
    v, f = read_off(os.path.join(DATA, "joint.off"))
    noisy = fpsmooth.add_noise(v, f, 0.1, seed=1)
    assert np.array_equal(fpsmooth.smooth(noisy, f, curvature_flow=False), noisy)
    error = fpsmooth.compare(v, fpsmooth.smooth(noisy, f), f)["mean_normal_angle_degrees"]
    assert error < 0.6 * fpsmooth.compare(v, noisy, f)["mean_normal_angle_degrees"]


def test_add_noise_matches_the_tool(tmp_path):
    v, f = read_off(os.path.join(DATA, "fandisk.off"))
    tool("noise", os.path.join(DATA, "fandisk.off"), tmp_path / "n.off", "--level", 0.3, "--seed", 7,
         "--direction", "random")
    expected = read_off(tmp_path / "n.off")[0]
    assert np.abs(fpsmooth.add_noise(v, f, 0.3, seed=7, direction="random") - expected).max() <= 1e-12 * diagonal(v)
    assert not np.array_equal(fpsmooth.add_noise(v, f, 0.3, seed=1), fpsmooth.add_noise(v, f, 0.3, seed=2))


def test_compare_matches_the_tool(noisy_fandisk):
    folder, noisy, v, f = noisy_fandisk
    reference = os.path.join(DATA, "fandisk.off")
    expected = json.loads(tool("compare", reference, noisy, "--json").stdout)
    got = fpsmooth.compare(read_off(reference)[0], v, f)
    assert set(got) == set(expected)
    for key, value in expected.items():  # the tool prints 6 significant digits
        assert got[key] == pytest.approx(value, rel=1e-5, abs=1e-12), key


def test_feature_measure_matches_the_tool(noisy_fandisk):
    folder, noisy, v, f = noisy_fandisk
    # the tool writes s of its result as VTK cell data, at full precision
    out, vtk = folder / "measured.off", folder / "s.vtk"
    tool("smooth", noisy, out, "--quiet", "--threads", 1, "--iterations", 2, "--feature-out", vtk)
    words = open(vtk).read().split("LOOKUP_TABLE default")[1].split()
    expected = np.array(words, dtype=float)
    got = fpsmooth.feature_measure(read_off(out)[0], f)
    assert got.shape == expected.shape
    assert np.abs(got - expected).max() <= 1e-12 * max(1.0, np.abs(expected).max())
    assert expected.max() > 0


def test_feature_measure_is_zero_on_flat_faces_and_large_at_an_edge():
    v, f = grid(6)
    v[:, 2] = np.where(v[:, 0] > 0.5, v[:, 0] - 0.5, 0.0)  # a crease along x = 0.5
    s = fpsmooth.feature_measure(v, f)
    assert s.shape == (len(f),)
    centroids_x = v[f].mean(axis=1)[:, 0]
    far = np.abs(centroids_x - 0.5) > 0.34
    assert np.all(s[far] == 0.0)
    assert s.max() > 0.1


# --- every argument ---------------------------------------------------------------------

def test_inputs_are_never_changed_and_float32_and_any_order_are_taken():
    v, f = grid(8, noise=0.02)
    v_before, f_before = v.copy(), f.copy()
    result = fpsmooth.smooth(v, f)
    assert np.array_equal(v, v_before) and np.array_equal(f, f_before)
    v32 = v.astype(np.float32)
    assert np.array_equal(fpsmooth.smooth(v32, f), fpsmooth.smooth(v32.astype(np.float64), f))
    assert np.array_equal(fpsmooth.smooth(np.asfortranarray(v), np.asfortranarray(f.astype(np.int32))), result)


def test_a_clean_mesh_comes_back_unchanged():
    v, f = grid(8)
    assert np.array_equal(fpsmooth.smooth(v, f), v)


def test_constrained_vertices_never_move():
    v, f = grid(16, noise=0.01)
    constrained = np.zeros(len(v), dtype=bool)
    constrained[::3] = True
    result = fpsmooth.smooth(v, f, constrained=constrained)
    assert np.array_equal(result[constrained], v[constrained])
    assert np.abs(result[~constrained] - v[~constrained]).max() > 0


def test_faces_as_mask_or_indices_smooth_only_their_vertices():
    v, f = grid(8, noise=0.02)
    chosen = np.arange(0, len(f) // 2)
    mask = np.zeros(len(f), dtype=bool)
    mask[chosen] = True
    by_mask, by_index = fpsmooth.smooth(v, f, faces=mask), fpsmooth.smooth(v, f, faces=chosen)
    assert np.array_equal(by_mask, by_index)
    outside = np.setdiff1d(np.arange(len(v)), np.unique(f[chosen]))
    touching = np.unique(f[~mask])
    assert np.array_equal(by_mask[outside], v[outside])
    assert np.array_equal(by_mask[touching], v[touching])  # a vertex with a face outside stays


def test_threads_give_the_same_result():
    v, f = grid(24, noise=0.01)
    one = fpsmooth.smooth(v, f, threads=1)
    assert np.array_equal(fpsmooth.smooth(v, f, threads=2), one)
    assert np.array_equal(fpsmooth.smooth(v, f, threads=0), one)


def test_the_displacement_bound_holds():
    v, f = grid(12, noise=0.03)
    result = fpsmooth.smooth(v, f, displacement_bound=0.004)
    assert np.linalg.norm(result - v, axis=1).max() <= 0.004 * (1 + 1e-12)


def test_the_rms_displacement_bound_holds():
    v, f = grid(12, noise=0.03)
    result = fpsmooth.smooth(v, f, rms_displacement_bound=0.002)
    assert np.sqrt((np.linalg.norm(result - v, axis=1) ** 2).mean()) <= 0.002 * (1 + 1e-12)


def test_calls_from_two_threads_at_once_give_their_own_results():
    v, f = grid(16, noise=0.02)
    expected = fpsmooth.smooth(v, f)
    results = [None, None]

    def work(k):
        results[k] = fpsmooth.smooth(v, f)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(r, expected) for r in results)


def test_isolated_vertices_and_empty_meshes():
    v, f = grid(4, noise=0.02)
    v_extra = np.vstack([v, [[5.0, 5.0, 5.0]]])
    assert np.array_equal(fpsmooth.smooth(v_extra, f)[-1], [5.0, 5.0, 5.0])
    empty = fpsmooth.smooth(np.zeros((0, 3)), np.zeros((0, 3), dtype=int))
    assert empty.shape == (0, 3)


# --- bad input --------------------------------------------------------------------------

V_OK, F_OK = grid(3, noise=0.01)


@pytest.mark.parametrize("v, f, error, words", [
    (V_OK[:, :2], F_OK, ValueError, "shape (n, 3)"),
    (V_OK.ravel(), F_OK, ValueError, "shape (n, 3)"),
    (V_OK, F_OK[:, :2], ValueError, "shape (m, 3)"),
    (V_OK.astype(int), F_OK, TypeError, "float array"),
    (V_OK.astype(str), F_OK, TypeError, "float array"),
    (V_OK, F_OK.astype(float), TypeError, "integer array"),
    (np.where(np.arange(len(V_OK))[:, None] == 2, np.nan, V_OK), F_OK, ValueError, "non-finite"),
    (np.where(np.arange(len(V_OK))[:, None] == 2, np.inf, V_OK), F_OK, ValueError, "non-finite"),
    (V_OK, np.vstack([F_OK, [[0, 1, len(V_OK)]]]), ValueError, "outside"),
    (V_OK, np.vstack([F_OK, [[0, -1, 2]]]), ValueError, "outside"),
    (V_OK, np.vstack([F_OK, [[0, 0, 2]]]), ValueError, "repeats"),
    (V_OK, np.vstack([F_OK, F_OK[:1]]), ValueError, "cannot join"),        # a duplicate face
    (V_OK, np.vstack([F_OK[1:], F_OK[:1, ::-1]]), ValueError, "cannot join"),  # flipped face
])
def test_bad_arrays_raise_with_a_message(v, f, error, words):
    with pytest.raises(error, match=".*" + words.replace("(", r"\(").replace(")", r"\)")):
        fpsmooth.smooth(v, f)


def test_a_non_manifold_edge_raises():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1]], float)
    f = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])  # three faces on the edge (0, 1)
    with pytest.raises(ValueError, match="cannot join"):
        fpsmooth.smooth(v, f)


@pytest.mark.parametrize("arguments, error", [
    ({"filter": "gaussian"}, ValueError),
    ({"sigma": float("nan")}, ValueError),
    ({"sigma": -1.0}, ValueError),
    ({"iterations": 0}, ValueError),
    ({"iterations": 2.5}, ValueError),
    ({"normal_passes": 0}, ValueError),
    ({"tangential": 2.0}, ValueError),
    ({"tolerance": -1.0}, ValueError),
    ({"sharp_angle": 200.0}, ValueError),
    ({"displacement_bound": -1.0}, ValueError),
    ({"displacement_bound": float("nan")}, ValueError),
    ({"rms_displacement_bound": -1.0}, ValueError),
    ({"untangle": 1.5}, ValueError),
    ({"noise_corrections": 1.5}, ValueError),
    ({"noise_corrections": -1}, ValueError),
    ({"surface_reading": -0.5}, ValueError),
    ({"surface_reading": float("nan")}, ValueError),
    ({"correlation_stop": 2.0}, ValueError),
    ({"correlation_stop": float("nan")}, ValueError),
    ({"correlation_stop": float("-inf")}, ValueError),
    ({"curved_sigma_factor": 0.5}, ValueError),
    ({"curved_sigma_factor": float("nan")}, ValueError),
    ({"curved_sigma_factor": float("inf")}, ValueError),
    ({"rms_displacement_bound": float("nan")}, ValueError),
    ({"threads": -1}, ValueError),
    ({"constrained": np.zeros(3, dtype=bool)}, ValueError),
    ({"constrained": np.zeros(len(V_OK))}, TypeError),
    ({"faces": np.array([0, len(F_OK)])}, ValueError),
    ({"faces": np.zeros(len(F_OK) + 1, dtype=bool)}, ValueError),
    ({"faces": np.zeros(len(F_OK))}, TypeError),
    ({"filter": 3}, TypeError),
    ({"count_untangling_in_bounds": "yes"}, TypeError),
])
def test_bad_arguments_raise(arguments, error):
    with pytest.raises(error):
        fpsmooth.smooth(V_OK, F_OK, **arguments)


def test_bad_arguments_of_the_other_functions_raise():
    with pytest.raises(ValueError, match="direction"):
        fpsmooth.add_noise(V_OK, F_OK, 0.1, direction="sideways")
    with pytest.raises(ValueError, match="level"):
        fpsmooth.add_noise(V_OK, F_OK, -0.1)
    with pytest.raises(ValueError, match="same number of rows"):
        fpsmooth.compare(V_OK[:-1], V_OK, F_OK[:1])
    with pytest.raises(TypeError):
        fpsmooth.feature_measure(V_OK.astype(int), F_OK)
