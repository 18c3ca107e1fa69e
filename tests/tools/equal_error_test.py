"""tools/equal_error.py on made-up curves with known answers: the power-law fit finds the exponent
and scale a reference's noise was added with, the correction takes exactly that share out, the
log-log interpolation is exact on power laws (and says when it extrapolates), and the ratio at
equal error is the known one. Run by CTest (Tools.EqualErrorArithmetic)."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import equal_error  # noqa: E402

COUNTS = [4, 8, 16, 32, 64]


def measured(a, p, n_ref):
    """A curve's measured relative MSE: its true a N^-p plus an independent reference's share."""
    return [a * n ** -p + a * n_ref ** -p for n in COUNTS]


def curve(seconds_per_spp, fixed, a, p, n_ref=1024):
    seconds = [fixed + seconds_per_spp * n for n in COUNTS]
    return equal_error.corrected_curve(COUNTS, seconds, measured(a, p, n_ref), n_ref)


class FitTest(unittest.TestCase):
    def test_finds_the_exponent_and_scale(self):
        for p in (1.0, 1.3, 0.8):
            a, fitted = equal_error.fit_power_law(COUNTS, measured(0.02, p, 256), 256)
            self.assertAlmostEqual(fitted, p, places=4)
            self.assertAlmostEqual(a / 0.02, 1.0, places=3)

    def test_takes_out_the_reference_share(self):
        c = curve(0.5, 1.0, 0.04, 1.0, n_ref=256)
        for pt in c["points"]:
            self.assertAlmostEqual(pt["relative_rmse"] ** 2 / (0.04 / pt["spp"]), 1.0, places=3)
            self.assertGreater(pt["measured_relative_rmse"], pt["relative_rmse"])
        self.assertAlmostEqual(c["reference_relative_rmse"] ** 2, 0.04 / 256, places=9)
        # At 64 of 256 samples the reference holds a fifth of the measured error.
        last = c["points"][-1]
        self.assertAlmostEqual(1 - last["relative_rmse"] ** 2 / last["measured_relative_rmse"] ** 2, 0.2, places=3)


class InterpolationTest(unittest.TestCase):
    def test_exact_on_a_power_law(self):
        # seconds = 2 N, error = N^-1/2: seconds(e) = 2 e^-2 exactly, in log-log.
        points = [{"spp": n, "seconds": 2.0 * n, "relative_rmse": n ** -0.5} for n in COUNTS]
        s, extrapolated = equal_error.seconds_at_error(points, 0.2)
        self.assertAlmostEqual(s, 2.0 / 0.04, places=6)
        self.assertFalse(extrapolated)
        s, extrapolated = equal_error.seconds_at_error(points, 0.05)  # below 64's 0.125
        self.assertAlmostEqual(s, 2.0 / 0.0025, places=3)
        self.assertTrue(extrapolated)

    def test_between_measured_points(self):
        points = [{"spp": 4, "seconds": 1.0, "relative_rmse": 0.1}, {"spp": 8, "seconds": 4.0, "relative_rmse": 0.01}]
        s, _ = equal_error.seconds_at_error(points, math.sqrt(0.1 * 0.01))
        self.assertAlmostEqual(s, 2.0, places=9)  # halfway in log error: halfway in log seconds


class EqualErrorTest(unittest.TestCase):
    def test_known_ratio(self):
        # Same time per sample, but Cycles needs 3x the samples for kao's variance: 3x the time
        # at equal error (no fixed cost, the same exponent).
        kao = curve(0.1, 0.0, 0.01, 1.0)
        cycles = curve(0.1, 0.0, 0.03, 1.0)
        r = equal_error.equal_error(kao["points"], cycles["points"])
        self.assertAlmostEqual(r["cycles_seconds_over_kao_seconds_at_equal_error"], 3.0, places=3)
        self.assertTrue(r["curves_overlap"])
        self.assertFalse(r["equal_error"]["extrapolated"])
        for end in r["over_the_overlap"]:
            self.assertAlmostEqual(end["cycles_seconds_over_kao_seconds"], 3.0, places=3)

    def test_faster_samples_and_lower_noise_multiply(self):
        # Cycles: twice the time per sample and twice the variance: 4x at equal error.
        r = equal_error.equal_error(curve(0.1, 0.0, 0.01, 1.0)["points"], curve(0.2, 0.0, 0.02, 1.0)["points"])
        self.assertAlmostEqual(r["cycles_seconds_over_kao_seconds_at_equal_error"], 4.0, places=3)

    def test_uncorrected_reference_noise_would_bias_the_ratio(self):
        # Against a 64-spp reference the measured curves flatten differently; the corrected
        # ratio stays the true 3.
        kao, cycles = curve(0.1, 0.0, 0.01, 1.0, 64)["points"], curve(0.1, 0.0, 0.03, 1.0, 64)["points"]
        r = equal_error.equal_error(kao, cycles)
        self.assertAlmostEqual(r["cycles_seconds_over_kao_seconds_at_equal_error"], 3.0, places=2)
        raw = [[dict(p, relative_rmse=p["measured_relative_rmse"]) for p in c] for c in (kao, cycles)]
        biased = equal_error.equal_error(*raw)["cycles_seconds_over_kao_seconds_at_equal_error"]
        self.assertGreater(abs(biased - 3.0), 0.3)


if __name__ == "__main__":
    unittest.main()
