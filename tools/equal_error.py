"""Equal-error arithmetic of tools/bench --vs-cycles: how long each renderer takes to reach the
same error, from its error-against-samples curve.

Each renderer is measured against its own high-sample image of the same frame (N_ref samples per
pixel, rendered with another sampling seed so that it shares no samples with the lower counts).
The error of a count N is the relative mean square error over the frame's R, G and B values,
    relMSE(N) = sum (image_N - ref)^2 / sum ref^2        (tools/src/image_error.h),
and the reported relative RMSE is its square root.

The reference's own noise. The reference is not the converged image: with independent samples,
    measured(N) = true(N) + true(N_ref),
so the higher counts look worse than they are (at N = 64 against a 1024-sample reference, 1/16
of the measured error is the reference's). Both renderers sample with scrambled low-discrepancy
sequences, whose error falls at least as fast as 1/N, so the curve is modelled as a power law
    true(N) = a N^-p,   measured(N) = a (N^-p + N_ref^-p),
fitted to the measured counts (p by a golden-section search over [0.25, 3], a in closed form in
log space for each p), and the reference's share a N_ref^-p is subtracted from every measured
point. With p = 1 this is the familiar sigma^2/N + sigma^2/N_ref. The fitted p and the share are
reported with the curves.

Time at equal error. A renderer's curve is its (seconds, relative RMSE) points in order of
samples; the seconds it needs for an error e are interpolated linearly in log(seconds) against
log(error) between the two counts whose errors bracket e (extrapolated from the nearest segment
outside them, and said so). The common error is the geometric middle of the range that both
curves cover, and the ratio is Cycles' seconds over kao's there (above 1: kao is faster).

Pure Python (no NumPy): CTest runs tests/tools/equal_error_test.py with whatever python3 is first.
"""
import math


def fit_power_law(samples, mse, n_ref):
    """(a, p) of measured(N) = a (N^-p + N_ref^-p), least squares in log space."""
    logs = [math.log(m) for m in mse]

    def fit(p):
        basis = [math.log(n ** -p + n_ref ** -p) for n in samples]
        log_a = sum(l - b for l, b in zip(logs, basis)) / len(logs)
        residual = sum((l - b - log_a) ** 2 for l, b in zip(logs, basis))
        return residual, math.exp(log_a)

    lo, hi = 0.25, 3.0
    g = (math.sqrt(5) - 1) / 2
    x1, x2 = hi - g * (hi - lo), lo + g * (hi - lo)
    f1, f2 = fit(x1)[0], fit(x2)[0]
    for _ in range(100):
        if f1 < f2:
            hi, x2, f2 = x2, x1, f1
            x1 = hi - g * (hi - lo)
            f1 = fit(x1)[0]
        else:
            lo, x1, f1 = x1, x2, f2
            x2 = lo + g * (hi - lo)
            f2 = fit(x2)[0]
    p = (lo + hi) / 2
    return fit(p)[1], p


def corrected_curve(samples, seconds, mse, n_ref):
    """The curve with the reference's share taken out: a dict with the points and the fit."""
    a, p = fit_power_law(samples, mse, n_ref)
    share = a * n_ref ** -p
    points = []
    for n, s, m in sorted(zip(samples, seconds, mse)):
        # A point cannot lose more than the fit says is the reference's; keep it positive.
        true_mse = max(m - share, 1e-3 * m)
        points.append({"spp": n, "seconds": s, "relative_rmse": math.sqrt(true_mse),
                       "measured_relative_rmse": math.sqrt(m)})
    return {"points": points, "fit_exponent": p, "fit_scale": a, "reference_spp": n_ref,
            "reference_relative_rmse": math.sqrt(share)}


def seconds_at_error(points, error):
    """(seconds, extrapolated) for `error` on a curve's points (in order of samples)."""
    if len(points) < 2:
        raise ValueError("a curve needs at least two points")
    le = [math.log(p["relative_rmse"]) for p in points]
    lt = [math.log(p["seconds"]) for p in points]
    target = math.log(error)
    segment, inside = None, False
    for i in range(len(points) - 1):
        a, b = le[i], le[i + 1]
        if min(a, b) <= target <= max(a, b) and a != b:
            segment, inside = i, True
            break
    if segment is None:  # outside the curve: from the segment at the nearer end
        segment = 0 if abs(target - le[0]) < abs(target - le[-1]) else len(points) - 2
    i = segment
    if le[i + 1] == le[i]:
        return math.exp((lt[i] + lt[i + 1]) / 2), not inside
    f = (target - le[i]) / (le[i + 1] - le[i])
    return math.exp(lt[i] + f * (lt[i + 1] - lt[i])), not inside


def equal_error(kao_points, cycles_points):
    """The ratio of Cycles' seconds to kao's at the common error, and at each end of the overlap."""
    def span(points):
        errors = [p["relative_rmse"] for p in points]
        return min(errors), max(errors)

    (k_lo, k_hi), (c_lo, c_hi) = span(kao_points), span(cycles_points)
    lo, hi = max(k_lo, c_lo), min(k_hi, c_hi)
    overlap = lo <= hi
    target = math.sqrt(lo * hi)  # without an overlap: between the two curves, both extrapolated

    def at(e):
        k, k_ex = seconds_at_error(kao_points, e)
        c, c_ex = seconds_at_error(cycles_points, e)
        return {"relative_rmse": e, "kao_seconds": k, "cycles_seconds": c,
                "cycles_seconds_over_kao_seconds": c / k, "extrapolated": k_ex or c_ex}

    result = at(target)
    return {"cycles_seconds_over_kao_seconds_at_equal_error": result["cycles_seconds_over_kao_seconds"],
            "equal_error": result, "curves_overlap": overlap,
            "over_the_overlap": [at(lo), at(hi)] if overlap else []}
