"""murk_client.truth on hand-made murk.v1.GroundTruth messages: version 2's every cable (id, label,
runs with cover, seen and arc lengths, contrast to noise) and the label image, moved to OpenCV's
pixels as the version-1 fields are; version 1 read as before; versions it does not know and
broken contracts refused (docs/render-format.md)."""

import unittest

import cv2
import numpy as np

from murk_client._proto import render_service_pb2 as pb
from murk_client.truth import BURIED, EXPOSED, PARTLY_COVERED, decode_truth

W, H = 8, 6


def ground_truth(version=2):
    g = pb.GroundTruth()
    g.intrinsics.width, g.intrinsics.height = W, H
    g.intrinsics.fx = g.intrinsics.fy = 10.0
    g.intrinsics.cx, g.intrinsics.cy = 4.0, 3.0
    g.world_from_camera.w = g.world_from_vehicle.w = 1.0
    g.cable_visible = True
    g.centreline.add().points.add(x=1.5, y=2.5)
    if version < 2:
        return g
    g.truth_version = version
    g.followed_cable, g.followed_label = "export", 1
    export = g.cables.add(id="export", label=1, visible=True)
    export.runs.add(cover=pb.CABLE_COVER_EXPOSED, seen=True, s_begin_m=0.0, s_end_m=1.25,
                    points=[pb.Point(x=1.5, y=2.5), pb.Point(x=3.5, y=2.5)])
    export.runs.add(cover=pb.CABLE_COVER_PARTLY_COVERED, seen=True, s_begin_m=1.25, s_end_m=1.5,
                    points=[pb.Point(x=3.5, y=2.5), pb.Point(x=4.5, y=2.5)])
    export.runs.add(cover=pb.CABLE_COVER_BURIED, seen=False, s_begin_m=1.5, s_end_m=2.0,
                    points=[pb.Point(x=4.5, y=2.5), pb.Point(x=7.5, y=2.5)])
    c = export.contrast
    c.contrast_to_noise, c.cable_level, c.seabed_level, c.noise = 12.0, 0.1, 0.4, 0.025
    c.cable_pixels, c.seabed_pixels = 4, 20
    g.cables.add(id="telecom", label=2, visible=False)  # out of the frame: no runs, no contrast
    labels = np.zeros((H, W), np.uint8)
    labels[2, 1:5], labels[4, 6] = 1, 2
    g.labels_png = cv2.imencode(".png", labels)[1].tobytes()
    g.mask_png = cv2.imencode(".png", np.where(labels == 1, 255, 0).astype(np.uint8))[1].tobytes()
    return g


class Version2(unittest.TestCase):
    def test_every_cable_with_its_runs_contrast_and_labels(self):
        t = decode_truth(ground_truth())
        self.assertEqual(t.truth_version, 2)
        self.assertEqual((t.followed_cable, t.followed_label), ("export", 1))
        self.assertEqual([(c.id, c.label, c.visible) for c in t.cables], [("export", 1, True), ("telecom", 2, False)])
        export = t.followed()
        self.assertIs(export, t.cable("export"))
        self.assertIs(t.cable(2), t.cable("telecom"))
        with self.assertRaises(KeyError):
            t.cable("power")
        self.assertEqual([(r.cover, r.seen, r.s_m) for r in export.runs],
                         [(EXPOSED, True, (0.0, 1.25)), (PARTLY_COVERED, True, (1.25, 1.5)), (BURIED, False, (1.5, 2.0))])
        # murk's pixel centres are at i + 0.5, OpenCV's at i: every point moves by -0.5, as the centreline.
        np.testing.assert_array_equal(export.runs[0].points, [[1.0, 2.0], [3.0, 2.0]])
        np.testing.assert_array_equal(t.centreline[0], [[1.0, 2.0]])
        self.assertEqual(export.runs[0].points.dtype, np.float64)
        self.assertEqual([p.tolist() for p in export.seen_runs()], [[[1, 2], [3, 2]], [[3, 2], [4, 2]]])
        self.assertEqual([p.tolist() for p in export.runs_of(BURIED)], [[[4, 2], [7, 2]]])
        with self.assertRaises(ValueError):
            export.runs_of("sunk")
        self.assertEqual(export.contrast_to_noise, 12.0)
        self.assertEqual((export.contrast.seabed_level, export.contrast.noise, export.contrast.seabed_pixels),
                         (0.4, 0.025, 20))
        telecom = t.cable("telecom")
        self.assertEqual((telecom.runs, telecom.contrast, telecom.contrast_to_noise), ([], None, None))
        self.assertEqual((t.labels.shape, t.labels.dtype), ((H, W), np.uint8))
        self.assertEqual(sorted(zip(*np.nonzero(t.labels))), [(2, 1), (2, 2), (2, 3), (2, 4), (4, 6)])
        self.assertEqual((t.labels[2, 1], t.labels[4, 6]), (1, 2))
        np.testing.assert_array_equal(t.mask, np.where(t.labels == t.followed_label, 255, 0))

    def test_without_include_mask_there_is_no_label_image(self):
        g = ground_truth()
        g.ClearField("labels_png")
        self.assertIsNone(decode_truth(g).labels)

    def test_a_scene_without_cables_follows_none(self):
        g = ground_truth()
        g.ClearField("cables")
        g.followed_cable, g.followed_label = "", 0
        t = decode_truth(g)
        self.assertEqual((t.followed_cable, t.followed(), t.cables), (None, None, []))


class Contract(unittest.TestCase):
    def test_version_1_reads_as_before(self):
        t = decode_truth(ground_truth(version=1))
        self.assertEqual((t.truth_version, t.followed_cable, t.followed_label, t.cables, t.labels), (1, None, 0, [], None))
        self.assertTrue(t.cable_visible)
        np.testing.assert_array_equal(t.centreline[0], [[1.0, 2.0]])

    def test_a_newer_version_is_refused(self):
        with self.assertRaisesRegex(ValueError, "truth_version 3 is newer than this murk_client reads"):
            decode_truth(ground_truth(version=3))

    def test_broken_contracts_name_their_field(self):
        g = ground_truth()
        g.followed_label = 5
        with self.assertRaisesRegex(ValueError, "followed_label 5 names no cable"):
            decode_truth(g)
        g = ground_truth()
        g.cables[0].runs[1].cover = pb.CABLE_COVER_UNSPECIFIED
        with self.assertRaisesRegex(ValueError, r"cables\[0\].runs\[1\].cover"):
            decode_truth(g)
        g = ground_truth()
        g.labels_png = cv2.imencode(".png", np.zeros((H, W + 1), np.uint8))[1].tobytes()
        with self.assertRaisesRegex(ValueError, "labels_png"):
            decode_truth(g)


if __name__ == "__main__":
    unittest.main()
