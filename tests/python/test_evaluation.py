"""murk_client.evaluation on the hand-made cases of tests/client/frame_match_test.cpp,
sequence_metrics_test.cpp and contrast_curve_test.cpp, with the same exact answers
(docs/evaluation.md), and its undistortion against OpenCV's."""

import math
import unittest

import cv2
import numpy as np

from murk_client.evaluation import (FrameMatch as Match, MatchTolerance, OtherMatch, SequenceScore, match_frame,
                                    match_others, match_undistorted, rates_by_contrast, score_frame, undistort_points)
from murk_client.truth import BURIED, EXPOSED, CableContrast, CableRun, CableTruth, Truth

WIDTH = 320  # tolerance 16 px


def vertical(x, y0, y1, n=11):
    return np.array([[x, y0 + (y1 - y0) * i / (n - 1)] for i in range(n)])


def two_cables(followed_seen, cnr=None):
    """frame_match_test.cpp's version-2 truth: the followed cable (export, label 1) down x = 100,
    the other (telecom, label 2) down x = 250; no lens distortion, so pixels are as given."""
    K = np.array([[200.0, 0, 160], [0, 200.0, 120], [0, 0, 1]])
    contrast = None if cnr is None else CableContrast(cnr, 0.1, 0.3, 0.2 / cnr, 100, 300)
    ours = CableTruth("export", 1, followed_seen,
                      [CableRun(EXPOSED if followed_seen else BURIED, followed_seen, 0.0, 2.0, vertical(100, 0, 200))],
                      contrast)
    other = CableTruth("telecom", 2, True, [CableRun(EXPOSED, True, 0.0, 2.0, vertical(250, 0, 200))])
    return Truth(pose=np.eye(4), vehicle_pose=np.eye(4), camera_position=np.zeros(3), vehicle_position=np.zeros(3),
                 K=K, dist=np.zeros(5), width=320, height=240, intrinsics=None, cable_visible=followed_seen,
                 centreline=[vertical(100, 0, 200)] if followed_seen else [], truth_version=2,
                 followed_cable="export", followed_label=1, cables=[ours, other])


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


class OtherCables(unittest.TestCase):
    def test_a_detection_of_another_cable_is_a_confusion(self):
        t = two_cables(True)
        on_other = vertical(252, 0, 200, 2)
        m = match_frame(t, on_other)
        self.assertFalse(m.correct)
        o = match_others(t, m, on_other)
        self.assertTrue(o.other_cable_visible)
        self.assertEqual(o.confused_with, "telecom")
        on_ours = vertical(101, 0, 200, 2)
        self.assertEqual(match_others(t, match_frame(t, on_ours), on_ours).confused_with, "", "the followed cable found")
        t.cables[1].id = ""
        self.assertEqual(match_others(t, m, on_other).confused_with, "label 2", "a cable without an id")
        # Beside ours, 10 px away: a line within tolerance of both finds the followed one, no confusion.
        t.cables[1].runs[0].points = vertical(110, 0, 200)
        between = vertical(105, 0, 200, 2)
        m = match_frame(t, between)
        self.assertTrue(m.correct)
        o = match_others(t, m, between)
        self.assertTrue(o.other_cable_visible)
        self.assertEqual(o.confused_with, "", "correct for the followed cable: not a confusion")

    def test_a_held_track_on_the_buried_line_is_held_through_burial(self):
        t = two_cables(False)
        along = vertical(104, 0, 200, 2)
        m = match_frame(t, along)
        self.assertEqual(m.truth, "absent", "nothing of the followed cable is seen")
        o = match_others(t, m, along)
        self.assertTrue(o.burial)
        self.assertTrue(o.on_buried_line)
        off = vertical(140, 0, 200, 2)  # 40 px off: beyond 5 % of 320
        self.assertFalse(match_others(t, match_frame(t, off), off).on_buried_line)
        self.assertTrue(match_others(t, m, None).burial, "a burial frame whether or not anything is reported")

    def test_score_frame_puts_it_together(self):
        r = score_frame(two_cables(False, cnr=12.5), vertical(104, 0, 200, 2), held=True)
        self.assertTrue(r.held and not r.detected and r.held_through_burial and not r.confusion)
        self.assertEqual(r.contrast_to_noise, 12.5, "the followed cable's")
        r = score_frame(two_cables(True), vertical(252, 0, 200, 2))
        self.assertTrue(r.detected and r.confusion and not r.correct)
        self.assertFalse(score_frame(two_cables(True), None).has_centreline)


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

    def test_confusions_and_burial_are_not_false_alarms(self):
        # sequence_metrics_test.cpp's frames and answers.
        visible, absent = Match(truth="visible", correct=True), Match(truth="absent")
        miss = Match(truth="visible", correct=False)
        confused = OtherMatch(other_cable_visible=True, confused_with="telecom")
        crossing = OtherMatch(other_cable_visible=True)

        def buried(on_line):
            return OtherMatch(burial=True, on_buried_line=on_line)

        s = SequenceScore()
        for m, detected, held, other in (
                (visible, True, False, None),       # correct
                (visible, True, False, crossing),   # correct with the other cable in view: no confusion
                (miss, True, False, confused),      # on the other cable: a miss and a confusion
                (absent, True, False, confused),    # on the other cable with ours absent: a confusion
                (absent, False, True, buried(True)),   # held along the buried line
                (absent, True, False, buried(True)),   # measured along it (a faint trace): still held through burial
                (absent, True, False, buried(False)),  # off the line: a false alarm
                (absent, False, True, buried(False)),  # held off the line: held on absent
                (absent, False, False, buried(True)),  # nothing reported: a burial frame, not held
                (absent, True, False, None)):          # a plain false alarm
            s.add(m, detected, held, other)
        self.assertEqual((s.visible, s.correct), (3, 2))
        self.assertEqual((s.confusions, s.other_cable_frames), (2, 3))
        self.assertAlmostEqual(s.confusion_rate, 2 / 3)
        self.assertEqual((s.absent, s.burial_frames), (7, 5))
        self.assertEqual(s.held_through_burial, 2, "the frame that reports nothing holds nothing")
        self.assertAlmostEqual(s.held_through_burial_rate, 2 / 5)
        self.assertEqual(s.false_alarms, 2, "the frame off the buried line and the plain one only")
        self.assertEqual(s.held_on_absent, 1)
        self.assertAlmostEqual(s.false_alarm_rate, 2 / 7)
        pooled = SequenceScore()
        pooled.merge(s)
        pooled.merge(s)
        self.assertEqual((pooled.confusions, pooled.held_through_burial, len(pooled.frames)), (4, 4, 20))
        self.assertAlmostEqual(pooled.held_through_burial_rate, 2 / 5)

    def test_detection_rate_by_contrast_pools_visible_frames_into_octaves(self):
        # contrast_curve_test.cpp's frames and answers.
        a, b = SequenceScore(), SequenceScore()
        for score, kind, cnr, correct in ((a, "visible", 0.5, False), (a, "visible", 3.0, True),
                                          (a, "visible", 3.9, False), (a, "absent", 3.0, True),
                                          (b, "visible", 2.0, True), (b, "visible", 100.0, True),
                                          (b, "visible", None, True), (b, "marginal", 5.0, True)):
            score.add(Match(truth=kind, correct=correct), correct, contrast_to_noise=cnr)
        bins, unmeasured = rates_by_contrast([a, b])
        self.assertEqual([x.label for x in bins], ["0-1", "1-2", "2-4", "4-8", "8-16", "16-32", "32-64", "64+"])
        self.assertEqual((bins[0].visible, bins[0].detection_rate), (1, 0.0))
        self.assertEqual(bins[2].visible, 3, "2.0 (both sequences pooled), 3.0 and 3.9; not the absent frame")
        self.assertAlmostEqual(bins[2].detection_rate, 2 / 3)
        self.assertTrue(math.isnan(bins[3].detection_rate), "the marginal frame counts nowhere")
        self.assertEqual(bins[7].visible, 1)
        self.assertEqual(unmeasured, 1)


if __name__ == "__main__":
    unittest.main()
