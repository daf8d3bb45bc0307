"""Feature-preserving smoothing (denoising) of triangle meshes given as numpy arrays.

The same header-only C++ library as the ``fpsmooth`` command-line tool and the CGAL
function ``CGAL::Polygon_mesh_processing::feature_preserving_smoothing()``, so the results
are the tool's. ``V`` is an (n, 3) float array of vertex positions (float32 or float64,
any memory order) and ``F`` an (m, 3) integer array of triangles, each row three vertex
indices in counter-clockwise order. Inputs are never changed; results are new arrays.

Bad arrays raise ``TypeError`` (a wrong dtype) or ``ValueError`` (a wrong shape, a
non-finite coordinate, an index out of range, a face repeating a vertex, a non-manifold
or inconsistently oriented face), never a crash.
"""
from ._fpsmooth import add_noise as _add_noise
from ._fpsmooth import compare as _compare
from ._fpsmooth import feature_measure as _feature_measure
from ._fpsmooth import smooth as _smooth

__all__ = ["smooth", "feature_measure", "add_noise", "compare"]


def smooth(V, F, *, iterations=None, filter=None, sigma=None, normal_passes=None, tangential=None,
           vertex_steps=None, tolerance=None, constrained=None, sharp_angle=None, faces=None, threads=1,
           spatial_sigma=None, range_sigma=None, displacement_bound=None, rms_displacement_bound=None,
           untangle=None, noise_corrections=None, surface_reading=None, count_untangling_in_bounds=None,
           correlation_stop=None, curved_sigma_factor=None, low_pass=None, rerun_at_iteration_limit=None,
           rms_along_normals=None, near_mean=None, tangential_along_features=None, bound_raise=None,
           thin_sheets_out_of_correlation=None, curvature_flow=None, thin_sheet_fairing=None,
           high_noise_guidance=None, volume_restoration=None, vertex_area_exponent=None):
    """Smooth a triangle mesh, keeping its sharp edges and corners.

    Filters the face normals over 1-ring face neighbourhoods and moves the vertices to fit
    them, ``iterations`` times. With every argument left out this is the library's default
    call, ``PMP::feature_preserving_smoothing(mesh)``: 30 iterations of two feature-weighted
    filter passes and one vertex update with tangential relaxation 0.02 (0.25 at folded
    faces), the automatic sigma, no vertex moving farther than
    4 times the noise level estimated from the input, and a stop once the vertices have
    moved 1.5 times that level in root mean square (so a clean mesh comes back unchanged),
    that level corrected by what the estimate still reads on the result (up to 4 rounds),
    or once what the loop took away stops looking like noise (the residual correlation),
    then run again from the input with twice the sigma when that stop, or the last iteration
    before the root mean square bound, ended the loop on a smoothly curved surface.
    An argument left out (None) takes the library's default.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) integer array
    iterations : int, normal-filter passes each followed by the vertex update (default 30)
    filter : "feature" (default), "mean", "median", "nearest", "bilateral" or "guided"
    sigma : float > 0, sigma of the feature weight (default: automatic)
    normal_passes : int, filter passes before each vertex update (default 2 for "feature",
        1 for the others; the paper's method is 1)
    tangential : float in [0, 1], tangential relaxation after each vertex update (default
        0.02; 0 is the paper's update)
    untangle : float in [0, 1], tangential relaxation at faces folded against their
        neighbours, whose targets become their neighbours' (default 0.25; 0: none, as in
        the paper)
    vertex_steps : int, vertex-update steps per normal pass (default 10 for "guided",
        1 for the others)
    vertex_area_exponent : float in [0, 1], the vertex update weighs each face by its area
        to this power (default 0.75 for "feature", so that small faces beside large ones keep
        their planes; 1 for the others, the paper's update; 0: every face alike)
    tolerance : float >= 0, stop when no vertex moved more than this many mean edge
        lengths (default 0: run every iteration)
    constrained : (n,) bool array, vertices that never move
    sharp_angle : float in [0, 180], keep the edges sharper than this dihedral angle
        (degrees) as constraints (CGAL's ``detect_sharp_edges``)
    faces : (m,) bool array or integer index array, the faces to smooth; only vertices
        whose faces are all among them move (default: all faces)
    threads : int, 1 sequential (default), 0 all cores, k at most k threads; the result
        is the same for every count
    spatial_sigma, range_sigma : float > 0, the bilateral and guided filters' sigmas
        (default: automatic; the guided filter's range sigma 0.35)
    displacement_bound : float >= 0, no vertex moves farther than this from its input
        position (default: automatic; ``float("inf")``: unbounded, as in the paper)
    rms_displacement_bound : float >= 0, stop once the root mean square distance of the
        vertices from their input positions reaches this (default: automatic, 1.5 times
        the estimated noise level; none when ``displacement_bound`` is given alone;
        ``float("inf")``: none)
    noise_corrections : int in [0, 10], rounds of the residual-noise correction of the
        automatic bounds: the noise level estimated on the result is taken for the clean
        surface's own and subtracted in quadrature (default 4; 0: none)
    surface_reading : float in [0, 10], how many times the result's noise reading the
        correction takes for the clean surface's (default 1.5; larger values leave more of a
        coarse, curved mesh as it is)
    count_untangling_in_bounds : bool, whether both displacement bounds count the fold
        untangling's moves (default False: they leave them out, their sum per vertex held
        within the vertex bound, so that turning folded triangles back in the tangent plane
        does not use up the room the noise explains)
    correlation_stop : float in [-1, 1], stop after the first iteration whose residual
        correlation (of neighbouring vertices' displacements along the face normals, -0.5
        to 1) reaches this (default 0: what the loop took away is white noise no more;
        ``float("inf")``: none). Only with both bounds automatic
    curved_sigma_factor : float in [1, 100], when the correlation stop ended the loop, or it
        ran every iteration short of the root mean square bound, and the result reads as a smoothly curved surface (the 90th percentile of its feature measure
        between 3 and 12 times the median: no crisp creases), run again from the input with this multiple of the automatic sigma
        (default 2; 1: no rerun). Only with the "feature" filter, the automatic sigma and
        both bounds automatic
    low_pass : bool, whether that rerun weighs the low-pass filter (Taubin's lambda|mu) against
        its own result by generalised cross-validation and returns the one that scores
        better, the filter's steps chosen by an estimate of its normal error (default True)
    rerun_at_iteration_limit : bool, whether that rerun also follows a loop that ran every
        iteration short of the root mean square bound, not only one the correlation stop
        ended (default True)
    rms_along_normals : bool, whether the automatic root mean square bound measures the
        vertices' moves along their normals, as the noise estimate reads the noise, and a
        border vertex's whole move (default True; False: their distances, more error under
        noise in random directions)
    near_mean : bool, whether the "feature" filter blends the mean with the near mean, the
        mean normal of the nearest third of the neighbourhood (default True; where the
        correlation stop ends its loop, the call runs again from the input with the
        nearest normal), or with the paper's nearest normal (False)
    tangential_along_features : bool, whether the tangential relaxation keeps to the
        features: a vertex beside a crease moves along it rather than across it, a corner
        hardly moves (default False: anywhere orthogonal to the mean normal; True has less
        error but folds a few more faces near creases)
    bound_raise : bool, whether the automatic bounds grow by half, once, where the root
        mean square bound stops a loop whose residual is still white and whose result
        reads less than a quarter of the estimated noise level: the estimate read the noise
        low, as under noise in random directions (default True)
    thin_sheets_out_of_correlation : bool, whether the residual correlation stop leaves out
        the faces beside a part thinner than their neighbourhood (two of its normals more
        than 134 degrees apart), whose vertices the filter moves together, while those are
        at most half of the faces (default True)
    curvature_flow : bool, whether the call runs the curvature-flow fallback where its loops
        took every move back from an input it read noise on, or left a result too coarse for
        its creases (feature tail ratio below 3) that still reads a quarter of the noise: an implicit mean curvature flow from the
        input until what it takes away turns correlated or the vertices moved by twice the
        estimated noise level, unless its first step takes away something other than white
        noise (default True)
    thin_sheet_fairing : bool, whether, where the loops moved the vertices of the faces beside
        a part thinner than their neighbourhood, as a group, farther from the input than the
        displacement bound, those vertices and their neighbours go back to the input and one
        implicit curvature-flow step fairs them, every other vertex held, until they moved by
        the root mean square bound (default True)
    high_noise_guidance : bool, whether, where the estimated noise level is above 0.3 mean
        edge lengths, the feature-weighted filter blends with each face's guidance normal (the
        mean normal of the most consistent patch around it, as in the guided filter) instead of
        its near mean, wholly from 0.31 on (default True)
    volume_restoration : bool, whether, where the loops moved the vertices of a closed mesh,
        every vertex then moves along its normal by the one distance that gives the result
        the input's enclosed volume, at most the root mean square bound; not after the
        curvature-flow fallback (default True)

    Returns
    -------
    (n, 3) float64 array of the smoothed positions. The GIL is released while smoothing.
    """
    return _smooth(V, F, iterations=iterations, filter=filter, sigma=sigma, normal_passes=normal_passes,
                   tangential=tangential, vertex_steps=vertex_steps, tolerance=tolerance, constrained=constrained,
                   sharp_angle=sharp_angle, faces=faces, threads=threads, spatial_sigma=spatial_sigma,
                   range_sigma=range_sigma, displacement_bound=displacement_bound,
                   rms_displacement_bound=rms_displacement_bound, untangle=untangle,
                   noise_corrections=noise_corrections, surface_reading=surface_reading,
                   count_untangling_in_bounds=count_untangling_in_bounds, correlation_stop=correlation_stop,
                   curved_sigma_factor=curved_sigma_factor, low_pass=low_pass,
                   rerun_at_iteration_limit=rerun_at_iteration_limit,
                   rms_along_normals=rms_along_normals, near_mean=near_mean,
                   tangential_along_features=tangential_along_features, bound_raise=bound_raise,
                   thin_sheets_out_of_correlation=thin_sheets_out_of_correlation, curvature_flow=curvature_flow,
                   thin_sheet_fairing=thin_sheet_fairing, high_noise_guidance=high_noise_guidance,
                   volume_restoration=volume_restoration, vertex_area_exponent=vertex_area_exponent)


def feature_measure(V, F):
    """The feature measure s of every face (eqs. 7-8 of the paper), as an (m,) float64
    array: near 0 on smooth regions, large next to sharp edges and under noise."""
    return _feature_measure(V, F)


def add_noise(V, F, level, seed=1, direction="normal"):
    """Positions moved by zero-mean Gaussian noise of standard deviation ``level`` mean
    edge lengths, along the vertex normals (``direction="normal"``) or in random
    directions (``"random"``); the same seed gives the same noise as ``fpsmooth noise``
    on every machine. Returns a new (n, 3) float64 array."""
    return _add_noise(V, F, level, seed, direction)


def compare(V_ref, V, F):
    """The tool's error metrics of positions ``V`` against ``V_ref`` (same faces ``F``),
    as ``fpsmooth compare --json`` prints them: ``mean_normal_angle_degrees``,
    ``faces_compared``, ``faces_flipped`` (faces more than 90 degrees off), ``ev``, ``ev_per_mean_edge``, ``ev_per_diagonal``,
    ``hausdorff_per_diagonal`` and ``volume_change`` (None unless the mesh is closed)."""
    return _compare(V_ref, V, F)
