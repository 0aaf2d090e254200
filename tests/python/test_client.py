"""murk_client against live murk-server processes: frames and their types, the truth against
OpenCV's camera model, every cable's truth on a multi-cable scene (ids, labels, the label image,
runs against the scene's geometry, confusions and held-through-burial scored on it), errors and
their codes, cancellation seen in the server's stats, deadlines, retries, the token and TLS."""

import os
import socket
import subprocess
import tempfile
import threading
import time
import unittest

import cv2
import grpc
import numpy as np

import murk_client
import murk_client.requests
from murk_client import Client
from murk_client.evaluation import SequenceScore, score_frame, undistort_points
from murk_client.truth import BURIED, EXPOSED, PARTLY_COVERED
from server_process import SOURCE_DIR, ServerProcess, data

# tests/data/small_coastal.yaml as a dict: the same content, so the same volume.
CABLE = np.array([[-2.0, 0.0, 0.05], [2.0, 0.3, 0.05]])
SCENE = {
    "domain": {"size": [4, 4, 3], "origin": [-2, -2, 0]},
    "water": {"preset": "coastal"},
    "seabed": {"albedo": "sand"},
    "objects": [{"type": "cable", "id": "export-1", "points": CABLE.tolist(), "radius": 0.05, "albedo": 0.05}],
    "lights": [{"type": "point", "position": [0, 0, 2.5], "power_w": 50}],
    "solver": {"quality": "fast", "grid": [8, 8, 6]},
}
HELD = "held"  # the server below holds a scene of this name unsolved until it is cancelled
HELD_SCENE = ("name: held\ndomain: {size: [4, 4, 3], origin: [-2, -2, 0]}\nwater: {preset: turbid_harbor}\n"
              "lights: [{type: point, position: [0, 0, 2.5], power_w: 50}]\nsolver: {quality: fast, grid: [12, 12, 9]}\n")
# A pure Brown-Conrady camera (no flat port, whose refraction OpenCV's model leaves out), with
# every distortion term, looking down along the cable.
DISTORTED = {
    "camera": {"width": 160, "height": 120, "fov_deg": 70, "tilt_deg": 90, "flat_port": False,
               "distortion": {"k1": -0.2, "k2": 0.05, "p1": 0.001, "p2": -0.0015, "k3": 0.01}},
    "trajectory": {"frame_rate": 1, "generator": {"type": "straight_pass", "from": [-1, 0], "to": [1, 0],
                                                  "altitude": 1.5, "speed": 1.0}},
}
server = None
volume = None


def setUpModule():
    global server, volume
    server = ServerProcess("--max-voxels", "100000", env={"MURK_TEST_HOLD_SCENE": HELD})
    with Client(server.address) as c:
        volume = c.wait_solved(c.create_volume(data("small_coastal.yaml")), timeout=120)


def tearDownModule():
    if server:
        server.stop()


def wait_until(get, done, seconds=60.0):
    """Polls until done(get()) or the time passes (a bound for a stuck server, not a race)."""
    end = time.monotonic() + seconds
    value = get()
    while not done(value) and time.monotonic() < end:
        time.sleep(0.05)
        value = get()
    return value


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Volumes(unittest.TestCase):
    def test_same_content_is_the_same_volume_and_progress_is_reported(self):
        with Client(server.address) as c:
            again = c.create_volume(SCENE)
            self.assertEqual(again.name, volume.name, "a dict with the file's content is the same volume")
            self.assertTrue(again.reused)
            updates = []
            solved = c.wait_solved(again, progress=updates.append)
            self.assertEqual(solved.state, "solved")
            self.assertIsInstance(updates[-1], murk_client.Volume)
            self.assertEqual(updates[-1].state, "solved")
            self.assertIn(volume.name, [v.name for v in c.list_volumes()])

    def test_every_solver_keyword_reaches_the_request(self):
        s = murk_client.requests.solver_options(
            {"quality": "high", "sh_order": 3, "tolerance": 1e-5, "max_orders": 50, "delta_m": False,
             "voxel_optical_depth": 0.2, "veil_cells": 1})
        self.assertEqual((s.sh_order, s.max_orders, s.delta_m, s.veil_cells), (3, 50, False, 1))
        self.assertAlmostEqual(s.tolerance, 1e-5)
        self.assertAlmostEqual(s.voxel_optical_depth, 0.2)
        self.assertEqual(set(murk_client.requests.SOLVER_KEYS) - {"level_symmetric", "product", "grid", "quality"},
                         {"sh_order", "tolerance", "max_orders", "delta_m", "voxel_optical_depth", "veil_cells"})

    def test_solver_overrides_make_another_volume(self):
        with Client(server.address) as c:
            v = c.create_volume(data("small_coastal.yaml"), grid=6, level_symmetric=4)
            self.assertNotEqual(v.name, volume.name)
            self.assertTrue(c.wait_solved(v, timeout=120).solved)
            self.assertEqual(c.get_volume(v).voxels, 6 ** 3)
            c.delete_volume(v)
            with self.assertRaises(murk_client.NotFound):
                c.get_volume(v)


class Frames(unittest.TestCase):
    def test_every_encoding_has_its_shape_and_dtype(self):
        render = data("small_pass.render.yaml")  # 48 x 36, 3 frames
        want = {None: (np.uint8, 3), "png8": (np.uint8, 3), "png16": (np.uint16, 3), "raw": (np.float32, 3),
                "exr": (np.float32, volume.bands)}
        with Client(server.address) as c:
            for encoding, (dtype, channels) in want.items():
                frames = list(c.render(volume, render, encoding=encoding))
                self.assertEqual([f.index for f in frames], [0, 1, 2], encoding)
                for f in frames:
                    self.assertEqual(f.image.shape, (36, 48, channels), encoding)
                    self.assertEqual(f.image.dtype, dtype, encoding)
                    self.assertEqual(f.frames, 3)
                    self.assertAlmostEqual(f.time_s, f.index * 1.0, delta=1e-9, msg="frame_rate 1")
                    self.assertEqual(len(f.channel_names), channels)
                    self.assertIsNone(f.truth.mask)
                    self.assertIsNone(f.truth.depth)
                if encoding == "exr":
                    nm = [int(n.rstrip("nm")) for n in frames[0].channel_names]
                    self.assertEqual(nm, sorted(nm), "bands by wavelength")
                    self.assertTrue(np.all(np.isfinite(frames[0].image)) and frames[0].image.max() > 0)

    def test_png_is_rgb_and_bgr_is_what_opencv_decodes(self):
        with Client(server.address) as c:
            f = next(iter(c.render(volume, data("small_pass.render.yaml"), max_frames=1)))
        opencv = cv2.imdecode(np.frombuffer(f.message.image.data, np.uint8), cv2.IMREAD_UNCHANGED)
        np.testing.assert_array_equal(f.bgr, opencv)
        np.testing.assert_array_equal(f.image, opencv[:, :, ::-1])

    def test_mask_and_depth_when_asked_and_the_centreline_lies_on_the_mask(self):
        with Client(server.address) as c:
            frames = list(c.render(volume, DISTORTED, include_mask=True, include_depth=True))
        self.assertEqual(len(frames), 3)
        for f in frames:
            t = f.truth
            self.assertEqual(t.mask.shape, (120, 160))
            self.assertEqual(t.mask.dtype, np.uint8)
            self.assertEqual(set(np.unique(t.mask)) - {0, 255}, set())
            self.assertEqual(t.depth.shape, (120, 160))
            self.assertEqual(t.depth.dtype, np.float32)
            # Looking down from 1.5 m above the seabed; rays that leave the 4 m wide domain first
            # see no surface (infinite depth).
            seen = t.depth[np.isfinite(t.depth)]
            self.assertTrue(np.all((seen > 1.0) & (seen < 4.0)), f"depth {seen.min()}..{seen.max()}")
            self.assertTrue(np.isfinite(t.depth[40:80, 50:110]).all(), "the middle of the frame sees the seabed")
            self.assertTrue(t.cable_visible)
            # murk keeps a centreline point where its pixel or one beside it sees the cable; in
            # OpenCV's convention (as Truth states it) that pixel is image[round(y), round(x)].
            for x, y in t.centreline_points():
                i, j = int(round(y)), int(round(x))
                self.assertTrue(t.mask[max(i - 1, 0):i + 2, max(j - 1, 0):j + 2].any(), f"({x}, {y}) off the mask")

    def test_render_frame_is_the_streamed_frame(self):
        with Client(server.address) as c:
            streamed = list(c.render(volume, data("small_pass.render.yaml")))
            one = c.render_frame(volume, data("small_pass.render.yaml"), index=1)
        self.assertEqual(one.index, 1)
        np.testing.assert_array_equal(one.image, streamed[1].image)

    def test_first_and_max_frames_page_the_trajectory(self):
        with Client(server.address) as c:
            page = list(c.render(volume, data("small_pass.render.yaml"), first_frame=1, max_frames=1))
        self.assertEqual([f.index for f in page], [1])


class TruthAgainstOpenCV(unittest.TestCase):
    def test_projecting_the_cable_with_k_and_dist_gives_the_truth_centreline(self):
        # The scene's cable is a straight two-point span; murk samples it 64 times (at k / 64,
        # core/scene/geometry.cpp) and keeps the samples it sees. cv2.projectPoints of the same
        # samples with the truth's pose, K and dist must land on the truth's points.
        samples = CABLE[0] + (CABLE[1] - CABLE[0]) * (np.arange(65)[:, None] / 64)
        with Client(server.address) as c:
            frames = list(c.render(volume, DISTORTED))
        for f in frames:
            t = f.truth
            rvec, tvec = t.rvec_tvec
            projected = cv2.projectPoints(samples, rvec, tvec, t.K, t.dist)[0].reshape(-1, 2)
            pinhole = cv2.projectPoints(samples, rvec, tvec, t.K, np.zeros(5))[0].reshape(-1, 2)
            truth = t.centreline_points()
            self.assertGreater(len(truth), 20, f"frame {f.index}: the cable crosses the frame")
            # Each truth point is one of the projected samples: 1e-6 px covers the double-precision
            # round trip through the rotation vector; a half-pixel or lens-model slip is far larger.
            d = np.linalg.norm(truth[:, None, :] - projected[None, :, :], axis=2)
            nearest = d.argmin(axis=1)
            self.assertLess(d.min(axis=1).max(), 1e-6, f"frame {f.index}")
            # Undistorted with K and dist, the truth is the pinhole projection, so the straight
            # cable is straight again.
            undistorted = cv2.undistortPointsIter(truth.reshape(-1, 1, 2), t.K, t.dist, None, t.K,
                                                  (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 50, 1e-12))
            np.testing.assert_allclose(undistorted.reshape(-1, 2), pinhole[nearest], atol=1e-6)
            # The projected samples inside the frame (1 px clear of its edge) are all in the truth.
            inside = np.all((projected > 1) & (projected < [t.width - 2, t.height - 2]), axis=1)
            self.assertEqual(set(np.flatnonzero(inside)) - set(nearest), set(), f"frame {f.index}")

    def test_pose_is_a_rigid_transform_and_looks_down(self):
        with Client(server.address) as c:
            t = next(iter(c.render(volume, DISTORTED, max_frames=1))).truth
        r = t.pose[:3, :3]
        np.testing.assert_allclose(r.T @ r, np.eye(3), atol=1e-12)
        self.assertAlmostEqual(np.linalg.det(r), 1.0, delta=1e-12)
        np.testing.assert_allclose(r[:, 2], [0, 0, -1], atol=1e-9, err_msg="tilt 90: the optical axis points down")
        np.testing.assert_allclose(t.camera_from_world @ t.pose, np.eye(4), atol=1e-12)
        self.assertAlmostEqual(t.K[0, 2], t.intrinsics.cx - 0.5, msg="OpenCV's pixel centres")


# scenes/survey_line.yaml: the export cable (label 1) exposed, buried 2 m (x from -1 to 1), exposed,
# crossed near x = 3 by the telecom cable (label 2), a straight polyline at these points.
SURVEY = os.path.join(SOURCE_DIR, "scenes", "survey_line.yaml")
TELECOM = np.array([[2.0, -4.0, 0.03], [4.0, 4.0, 0.03]])
# Small frames of a pure Brown-Conrady camera (as DISTORTED): the truth is geometry, so the
# coarsest solve serves.
SURVEY_CAMERA = {"width": 96, "height": 72, "fov_deg": 70, "tilt_deg": 90, "flat_port": False,
                 "distortion": {"k1": -0.1, "k2": 0.02}}
# Along the export cable from x = -2 to 4 at 2 m: exposed, into and out of the burial, the crossing.
ALONG = {"camera": SURVEY_CAMERA, "trajectory": {"frame_rate": 1, "generator": {
    "type": "straight_pass", "from": [-2, 0], "to": [4, 0], "altitude": 2.0, "speed": 1.0}}}
# Over the middle of the buried stretch at 1 m: nothing of the export cable is seen.
OVER_BURIAL = {"camera": SURVEY_CAMERA, "trajectory": {"frame_rate": 1, "generator": {
    "type": "straight_pass", "from": [-0.5, 0], "to": [0, 0], "altitude": 1.0, "speed": 0.5}}}
# Following the telecom cable by its id: it is the followed cable, not the scene's first.
FOLLOW_TELECOM = {"camera": SURVEY_CAMERA, "trajectory": {"frame_rate": 1, "duration_s": 2, "generator": {
    "type": "follow_cable", "cable": "telecom", "altitude": 2.0, "speed": 1.0}}}


def seen_points(cable):
    """The points of a cable's seen runs, in order. A run starts at the last point of the one before
    (where it does not leave the image): that joint is the earlier run's point (after a seen run,
    already counted; after an unseen one, unseen), so it is left out of the later run."""
    out = []
    for j, r in enumerate(cable.runs):
        if not r.seen:
            continue
        joint = j > 0 and np.array_equal(cable.runs[j - 1].points[-1], r.points[0])
        out.append(r.points[1:] if joint else r.points)
    return np.concatenate(out) if out else np.zeros((0, 2))


class MultiCableTruth(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with Client(server.address) as c:
            v = c.wait_solved(c.create_volume(SURVEY, quality="fast", grid=(12, 8, 5)), timeout=300)
            cls.along = list(c.render(v, ALONG, include_mask=True))
            cls.burial = list(c.render(v, OVER_BURIAL, include_mask=True))
            cls.telecom = list(c.render(v, FOLLOW_TELECOM, include_mask=True))

    def test_each_cable_carries_its_own_id_and_label_and_the_followed_one_is_named(self):
        for frames, followed in ((self.along, ("export", 1)), (self.burial, ("export", 1)),
                                 (self.telecom, ("telecom", 2))):
            self.assertGreater(len(frames), 1)
            for f in frames:
                t = f.truth
                self.assertEqual(t.truth_version, 2)
                self.assertEqual([(c.id, c.label) for c in t.cables], [("export", 1), ("telecom", 2)],
                                 "every cable, in the scene's order, labelled from 1")
                self.assertEqual((t.followed_cable, t.followed_label), followed, f"frame {f.index}")
                self.assertIs(t.followed(), t.cable(followed[0]))
                # The version-1 fields are the followed cable's: its seen runs, joints left out.
                np.testing.assert_array_equal(seen_points(t.followed()), t.centreline_points(),
                                              f"frame {f.index}: the centreline is {followed[0]}'s seen line")
                self.assertEqual(t.cable_visible, t.followed().visible)

    def test_the_label_image_marks_each_cable_with_its_label(self):
        in_view = set()
        for f in self.along + self.burial + self.telecom:
            t = f.truth
            self.assertEqual((t.labels.shape, t.labels.dtype), ((72, 96), np.uint8))
            self.assertLessEqual(set(np.unique(t.labels).tolist()), {0, 1, 2}, "only the cables' labels")
            np.testing.assert_array_equal(t.mask, np.where(t.labels == t.followed_label, 255, 0),
                                          "the mask is the followed cable's label")
            for c in t.cables:
                on = t.labels == c.label
                in_view |= {c.id} if on.any() else set()
                self.assertEqual(c.visible, any(r.seen for r in c.runs), f"frame {f.index} {c.id}")
                if c.visible:
                    self.assertTrue(on.any(), f"frame {f.index}: {c.id} is seen, so it has pixels")
                # Each seen point's pixel or one beside it is the cable's own label (as the mask test).
                for x, y in seen_points(c):
                    i, j = int(round(y)), int(round(x))
                    self.assertTrue(on[max(i - 1, 0):i + 2, max(j - 1, 0):j + 2].any(),
                                    f"frame {f.index}: {c.id}'s point ({x:.2f}, {y:.2f}) is off label {c.label}")
                if c.contrast:
                    k = c.contrast
                    self.assertEqual(k.cable_pixels, int(on.sum()), "the cable's level is over its labelled pixels")
                    self.assertAlmostEqual(k.contrast_to_noise, abs(k.seabed_level - k.cable_level) / k.noise,
                                           delta=1e-9 * k.contrast_to_noise, msg="CNR = |seabed - cable| / noise")
        self.assertEqual(in_view, {"export", "telecom"}, "both cables are in some frame")

    def test_runs_are_the_scenes_cables_with_their_arc_lengths_and_cover(self):
        # The telecom cable is one straight span: a run's ends are the projections of the points at
        # its arc lengths along it, and undistorted its points lie on the pinhole image of the
        # line (1e-6 px: double precision through the rotation vector; a slip of a sample is far more).
        d = (TELECOM[1] - TELECOM[0]) / np.linalg.norm(TELECOM[1] - TELECOM[0])
        runs = 0
        for f in self.along + self.telecom:
            t = f.truth
            rvec, tvec = t.rvec_tvec
            a, b = cv2.projectPoints(TELECOM, rvec, tvec, t.K, np.zeros(5))[0].reshape(-1, 2)
            normal = np.array([a[1] - b[1], b[0] - a[0]]) / np.linalg.norm(b - a)
            for r in t.cable("telecom").runs:
                runs += 1
                ends = TELECOM[0] + np.outer([r.s_begin_m, r.s_end_m], d)
                projected = cv2.projectPoints(ends, rvec, tvec, t.K, t.dist)[0].reshape(-1, 2)
                np.testing.assert_allclose(projected, r.points[[0, -1]], atol=1e-6, err_msg=f"frame {f.index}")
                off_line = np.abs((undistort_points(r.points, t.K, t.dist) - a) @ normal)
                self.assertLess(off_line.max(), 1e-6, f"frame {f.index}")
        self.assertGreater(runs, 2, "the telecom cable is in several frames")
        covers = set()
        for f in self.along:
            runs = f.truth.cable("export").runs
            covers |= {r.cover for r in runs}
            for p, q in zip(runs, runs[1:]):
                if np.array_equal(p.points[-1], q.points[0]):
                    self.assertEqual(p.s_end_m, q.s_begin_m, "a run starts where the one before ends")
                self.assertNotEqual((p.cover, p.seen), (q.cover, q.seen), "a run breaks where cover or seen changes")
            self.assertTrue(all(r.s_end_m > r.s_begin_m for r in runs), "in order along the cable")
        self.assertEqual(covers, {EXPOSED, PARTLY_COVERED, BURIED}, "the pass goes into and out of the burial")
        for f in self.burial:
            t = f.truth
            self.assertFalse(t.cable_visible)
            self.assertFalse((t.labels == 1).any(), "nothing of the export cable is seen")
            self.assertTrue(t.cable("export").runs, "but its buried line is stated")
            self.assertEqual({(r.cover, r.seen) for r in t.cable("export").runs}, {(BURIED, False)})

    def test_confusions_and_held_through_burial_are_scored_on_the_servers_truth(self):
        # murk-track's definitions (docs/evaluation.md): a centreline on the telecom cable's line
        # while the export cable is followed is a confusion and a miss; one held along the
        # buried line where nothing of it is seen is held through burial, not a false alarm.
        confused, found = SequenceScore(), SequenceScore()
        for f in self.along:
            t = f.truth
            telecom = t.cable("telecom").seen_runs()
            if not telecom:
                continue
            on_telecom = max(telecom, key=len)
            r = score_frame(t, on_telecom)
            confused.add_frame(r)
            self.assertEqual(r.other.confused_with, "telecom", f"frame {f.index}")
            found.add_frame(score_frame(t, max(t.centreline, key=len)))
        self.assertGreater(confused.visible, 0, "the crossing is in the pass")
        self.assertEqual((confused.confusions, confused.correct, confused.false_alarms), (confused.visible, 0, 0))
        self.assertEqual(confused.confusion_rate, 1.0)
        self.assertEqual((found.correct, found.confusions), (found.visible, 0), "the export cable's own line is found")
        self.assertEqual(found.other_cable_frames, found.visible, "with the telecom cable in view")
        held, off = SequenceScore(), SequenceScore()
        for f in self.burial:
            t = f.truth
            line = np.concatenate(t.cable("export").runs_of(BURIED))
            held.add_frame(score_frame(t, line, held=True))
            # A fifth of the width to its side: beyond the 5 % offset tolerance.
            chord = line[-1] - line[0]
            side = np.array([-chord[1], chord[0]]) / np.linalg.norm(chord)
            off.add_frame(score_frame(t, line + 0.2 * t.width * side, detected=True))
        self.assertEqual((held.absent, held.burial_frames, held.held_through_burial), (2, 2, 2))
        self.assertEqual((held.false_alarms, held.held_on_absent, held.held_through_burial_rate), (0, 0, 1.0))
        self.assertEqual((off.burial_frames, off.held_through_burial, off.false_alarms), (2, 0, 2))


class Errors(unittest.TestCase):
    def assertRaisesCode(self, code, call):
        with self.assertRaises(murk_client.MurkError) as e:
            call()
        self.assertEqual(e.exception.code, code, str(e.exception))
        self.assertIsInstance(e.exception, murk_client.errors.error_class(code))
        return e.exception

    def test_bad_requests_raise_with_their_codes_and_key_paths(self):
        with Client(server.address) as c:
            e = self.assertRaisesCode(grpc.StatusCode.INVALID_ARGUMENT, lambda: c.get_volume("bogus"))
            self.assertEqual(e.keys, ["name"])
            self.assertRaisesCode(grpc.StatusCode.NOT_FOUND, lambda: c.get_volume("volumes/0123456789abcdef"))
            bad = dict(SCENE, water={"absorption": 0.1, "scattering": 0.2,
                                     "phase": {"type": "henyey_greenstein", "g": 1.2}})
            e = self.assertRaisesCode(grpc.StatusCode.INVALID_ARGUMENT, lambda: c.create_volume(bad))
            self.assertIn("water.phase.g", e.keys)
            self.assertIn("must be in (-1, 1), got 1.2", e.problems[e.keys.index("water.phase.g")].message)
            with open(data("small_coastal.yaml")) as f:
                text = f.read().replace("power_w: 50", "power_w: -50")
            e = self.assertRaisesCode(grpc.StatusCode.INVALID_ARGUMENT, lambda: c.create_volume(text))
            self.assertEqual([(p.source, p.line, p.key) for p in e.problems], [("scene_yaml", 8, "lights[0].power_w")])
            e = self.assertRaisesCode(grpc.StatusCode.RESOURCE_EXHAUSTED,
                                      lambda: c.create_volume(data("small_coastal.yaml"), grid=64))
            self.assertIn("solver.grid", e.details)
            e = self.assertRaisesCode(grpc.StatusCode.INVALID_ARGUMENT,
                                      lambda: list(c.render(volume, {"camera": {"widht": 10}})))
            self.assertIn("camera.widht", e.keys)
            self.assertEqual(e.method, "RenderTrajectory")
            with self.assertRaises(TypeError):
                c.create_volume(SCENE, gird=8)

    def test_an_unsolved_volume_cannot_be_filmed_and_a_cancelled_one_fails_its_wait(self):
        with Client(server.address) as c:
            held = c.create_volume(HELD_SCENE)
            self.assertRaisesCode(grpc.StatusCode.FAILED_PRECONDITION,
                                  lambda: list(c.render(held, data("small_pass.render.yaml"))))
            c.cancel_volume(held)
            with self.assertRaises(murk_client.SolveFailed) as e:
                c.wait_solved(held)
            self.assertEqual(e.exception.code, grpc.StatusCode.FAILED_PRECONDITION)
            self.assertEqual(e.exception.volume.state, "cancelled")

    def test_deadlines(self):
        with Client(server.address, stream_deadline=0.001) as hurried:
            # Two 640 x 480 frames take far longer than 1 ms.
            big = dict(DISTORTED, camera={"width": 640, "height": 480})
            self.assertRaisesCode(grpc.StatusCode.DEADLINE_EXCEEDED, lambda: list(hurried.render(volume, big)))
        with Client(server.address) as c:
            held = c.create_volume(HELD_SCENE)
            self.assertRaisesCode(grpc.StatusCode.DEADLINE_EXCEEDED, lambda: c.wait_solved(held, timeout=0.5))
            c.cancel_volume(held)


class Cancellation(unittest.TestCase):
    # 1501 small frames (30 s at 50 Hz, both ends): far more than a test waits for.
    LONG = {"camera": {"width": 64, "height": 48},
            "trajectory": {"frame_rate": 50, "generator": {"type": "straight_pass", "from": [-1.5, 0], "to": [1.5, 0],
                                                           "altitude": 1.5, "speed": 0.1}}}

    def check_stopped(self, c, before, received):
        # The server frees a stream's slot only once its render job has stopped, so no active
        # stream means no more frames, however fast or slow this machine.
        s1 = wait_until(c.stats, lambda s: s["active_streams"] == 0)
        self.assertEqual(s1["active_streams"], 0, "the stream was not closed within the wait")
        s2 = c.stats()
        self.assertEqual(s2["frames_rendered"], s1["frames_rendered"], "rendering went on after close()")
        # Beyond those received, the frames in flight: the two-frame queue, the one being rendered
        # and what gRPC's flow-control window held unread (a few dozen 64 x 48 frames, depending
        # on how far the server got before the client read): far fewer than the 1501 asked for.
        self.assertLessEqual(s2["frames_rendered"] - before, received + 100,
                             "the stream rendered on after close() instead of stopping")

    def test_closing_the_iterator_cancels_the_stream_on_the_server(self):
        with Client(server.address) as c:
            before = c.stats()["frames_rendered"]
            stream = c.render(volume, self.LONG)
            got = [next(stream) for _ in range(3)]
            self.assertGreater(got[0].frames, 1000)
            self.assertEqual(c.stats()["active_streams"], 1)
            stream.close()
            self.assertEqual(list(stream), [], "a closed stream yields nothing more")
            self.check_stopped(c, before, 3)

    def test_leaving_a_with_block_cancels_too(self):
        with Client(server.address) as c:
            before = c.stats()["frames_rendered"]
            with c.render(volume, self.LONG) as stream:
                for f in stream:
                    if f.index == 1:
                        break
            self.check_stopped(c, before, 2)


class Retries(unittest.TestCase):
    def test_unavailable_is_retried_until_the_server_is_up(self):
        port = free_port()
        late = {}

        def start():
            time.sleep(1.0)
            late["server"] = ServerProcess(port=port)

        starter = threading.Thread(target=start)
        starter.start()
        try:
            # 0.2 + 0.4 + ... + 51.2 s of backoff: well past the server's start on a slow, busy
            # machine and gRPC's own reconnect backoff (1 s, then 1.6 s, ...).
            with Client(f"127.0.0.1:{port}", retries=9, backoff=0.2) as c:
                t0 = time.monotonic()
                v = c.create_volume(data("small_coastal.yaml"))
                self.assertGreater(time.monotonic() - t0, 0.5, "the first attempts cannot have reached a server")
                self.assertTrue(c.wait_solved(v, timeout=120).solved)
        finally:
            starter.join()
            if "server" in late:
                late["server"].stop()

    def test_unavailable_after_the_retries(self):
        with Client(f"127.0.0.1:{free_port()}", retries=2, backoff=0.05) as c:
            t0 = time.monotonic()
            with self.assertRaises(murk_client.Unavailable):
                c.get_volume(volume.name)
            self.assertGreaterEqual(time.monotonic() - t0, 0.05 + 0.1, "two retries, backoff doubling")
            self.assertFalse(c.healthy())


class Security(unittest.TestCase):
    def test_the_token(self):
        with ServerProcess(env={"MURK_TOKEN": "s3cret"}) as s:
            for token in (None, "wrong"):
                with Client(s.address, token=token, retries=0) as c:
                    with self.assertRaises(murk_client.Unauthenticated):
                        c.stats()
                    self.assertTrue(c.healthy(), "health stays open for probes")
            with Client(s.address, token="s3cret") as c:
                self.assertEqual(c.stats()["volumes_stored"], 0)

    def test_tls(self):
        with tempfile.TemporaryDirectory() as d:
            cert, key = os.path.join(d, "server.pem"), os.path.join(d, "server.key")
            subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", key, "-out", cert,
                            "-days", "1", "-subj", "/CN=murk-test", "-addext", "subjectAltName=DNS:murk-test"],
                           check=True, capture_output=True)
            with ServerProcess("--tls-cert", cert, "--tls-key", key) as s:
                tls = murk_client.TLS(root_ca=cert, server_name="murk-test")
                with Client(s.address, tls=tls) as c:
                    self.assertTrue(c.healthy())
                    self.assertEqual(c.stats()["active_streams"], 0)
                with Client(s.address, retries=0) as plain:
                    with self.assertRaises(murk_client.Unavailable):
                        plain.stats()


if __name__ == "__main__":
    unittest.main()
