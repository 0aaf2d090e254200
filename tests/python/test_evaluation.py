"""murk_client.evaluation on the hand-made cases of tests/client/frame_match_test.cpp, with the
same exact answers (docs/evaluation.md), and its undistortion against OpenCV's."""

import math
import unittest

import cv2
import numpy as np

from murk_client.evaluation import MatchTolerance, SequenceScore, match_frame, match_undistorted, undistort_points
from murk_client.truth import Truth

WIDTH = 320  # tolerance 16 px


def vertical(x, y0, y1, n=11):
    return np.array([[x, y0 + (y1 - y0) * i / (n - 1)] for i in range(n)])


class FrameMatch(unittest.TestCase):
    def test_parallel_offset_is_the_distance(self):
        m = match_undistorted([vertical(100, 0, 200)], vertical(103, -50, 250, 2), WIDTH)
        self.assertEqual(m.truth, "visible")
        self.assertTrue(m.overlaps)
        self.assertEqual(m.overlap, 1.0)
        self.assertAlmostEqual(m.offset_px, 3.0, delta=1e-9)
        self.assertAlmostEqual(m.angle_deg, 0.0, delta=1e-6)
        self.assertTrue(m.correct)

    def test_tilted_line_gives_its_mean_distance_and_angle(self):
        # Through (100, 0) at 3 degrees: distance y tan 3deg, mean over y in (0, 200) = 100 tan 3deg.
        tan3 = math.tan(math.radians(3))
        m = match_undistorted([vertical(100, 0, 200)], [[100, 0], [100 + 200 * tan3, 200]], WIDTH)
        self.assertAlmostEqual(m.offset_px, 100 * tan3, delta=1e-6)
        self.assertAlmostEqual(m.angle_deg, 3.0, delta=1e-6)
        self.assertTrue(m.correct)
        tan6 = math.tan(math.radians(6))
        steep = match_undistorted([vertical(100, 0, 200)], [[90, 0], [90 + 200 * tan6, 200]], WIDTH)
        self.assertAlmostEqual(steep.angle_deg, 6.0, delta=1e-6)
        self.assertFalse(steep.correct, "beyond 5 degrees")

    def test_offset_beyond_five_percent_of_the_width_is_wrong(self):
        self.assertTrue(match_undistorted([vertical(100, 0, 200)], vertical(115.9, 0, 200, 2), WIDTH).correct)
        m = match_undistorted([vertical(100, 0, 200)], vertical(116.1, 0, 200, 2), WIDTH)
        self.assertAlmostEqual(m.offset_px, 16.1, delta=1e-9)
        self.assertFalse(m.correct)

    def test_short_detection_covers_too_little(self):
        # Covers y in [0, 80] of [0, 200]: 102 of the 256 samples.
        m = match_undistorted([vertical(100, 0, 200)], vertical(100, 0, 80, 2), WIDTH)
        self.assertAlmostEqual(m.overlap, 102 / 256, delta=1e-12)
        self.assertFalse(m.correct)

    def test_gaps_between_runs_do_not_count(self):
        m = match_undistorted([vertical(100, 0, 80), vertical(100, 120, 200)], vertical(102, 0, 200, 2), WIDTH)
        self.assertEqual(m.overlap, 1.0)
        self.assertAlmostEqual(m.offset_px, 2.0, delta=1e-9)
        self.assertTrue(m.correct)

    def test_crossing_detection_does_not_overlap(self):
        m = match_undistorted([vertical(100, 0, 200)], [[0, 100], [320, 100]], WIDTH)
        self.assertFalse(m.correct)
        self.assertLess(m.overlap, 0.01)

    def test_short_truth_is_marginal_and_no_truth_absent(self):
        self.assertEqual(match_undistorted([vertical(100, 0, 10)], vertical(100, 0, 10, 2), WIDTH).truth, "marginal")
        self.assertFalse(match_undistorted([vertical(100, 0, 10)], vertical(100, 0, 10, 2), WIDTH).correct)
        self.assertEqual(match_undistorted([], vertical(100, 0, 10, 2), WIDTH).truth, "absent")
        self.assertFalse(match_undistorted([vertical(100, 0, 200)], None, WIDTH).overlaps)

    def test_measures_in_undistorted_pixels(self):
        # A straight line in undistorted pixels bends in the frame; undistorted again, a parallel
        # detection 4 px away measures 4 px. Distorted here by OpenCV itself.
        K = np.array([[230.0, 0, 159.5], [0, 230.0, 119.5], [0, 0, 1]])
        dist = np.array([-0.25, 0.06, 0, 0, 0])

        def distort(pixels):
            rays = np.hstack([(pixels - K[:2, 2]) / [K[0, 0], K[1, 1]], np.ones((len(pixels), 1))])
            return cv2.projectPoints(rays, np.zeros(3), np.zeros(3), K, dist)[0].reshape(-1, 2)

        truth = Truth(pose=np.eye(4), vehicle_pose=np.eye(4), camera_position=np.zeros(3),
                      vehicle_position=np.zeros(3), K=K, dist=dist, width=320, height=240, intrinsics=None,
                      cable_visible=True, centreline=[distort(vertical(60, 10, 230, 23))])
        m = match_frame(truth, distort(vertical(64, 0, 240, 25)))
        self.assertAlmostEqual(m.offset_px, 4.0, delta=1e-3)
        self.assertAlmostEqual(m.angle_deg, 0.0, delta=1e-3)
        self.assertTrue(m.correct)


class Undistort(unittest.TestCase):
    def test_agrees_with_opencv(self):
        K = np.array([[300.0, 0, 161.0], [0, 290.0, 118.0], [0, 0, 1]])
        dist = np.array([-0.3, 0.1, 0.002, -0.001, -0.02])
        pts = np.random.default_rng(3).uniform([0, 0], [320, 240], (200, 2))
        want = cv2.undistortPointsIter(pts.reshape(-1, 1, 2), K, dist, None, K,
                                       (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 50, 1e-10)).reshape(-1, 2)
        # 1e-6 px: both iterate the same fixed point, OpenCV to a 1e-10 step in normalised units.
        np.testing.assert_allclose(undistort_points(pts, K, dist), want, atol=1e-6)
        np.testing.assert_array_equal(undistort_points(pts, K, np.zeros(5)), pts)


class Score(unittest.TestCase):
    def test_rates_count_as_murk_track(self):
        s = SequenceScore()
        hit = match_undistorted([vertical(100, 0, 200)], vertical(101, 0, 200, 2), WIDTH)
        miss = match_undistorted([vertical(100, 0, 200)], vertical(150, 0, 200, 2), WIDTH)
        absent = match_undistorted([], None, WIDTH)
        marginal = match_undistorted([vertical(100, 0, 10)], None, WIDTH)
        for m, detected in ((hit, True), (hit, True), (miss, True), (absent, True), (absent, False),
                            (marginal, False)):
            s.add(m, detected)
        self.assertEqual((s.visible, s.correct, s.absent, s.false_alarms, s.marginal), (3, 2, 2, 1, 1))
        self.assertAlmostEqual(s.detection_rate, 2 / 3)
        self.assertAlmostEqual(s.false_alarm_rate, 1 / 2)


if __name__ == "__main__":
    unittest.main()
