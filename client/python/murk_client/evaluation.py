"""When a detected centreline counts as found: murk-track's definition (docs/evaluation.md,
client/evaluation/frame_match.cpp), for detectors written in Python.

Both polylines are taken to undistorted pixels. The truth's principal axis parametrises both;
256 samples cover the truth's extent along it (samples between its runs skipped); the overlap is
the fraction of those where the detection exists too; the offset is the mean distance from the
detection's points there to the true polyline; the angle is between the chords of both across
the overlap. Correct: visible truth, overlap >= min_overlap, offset <= offset_fraction x width,
angle <= angle_deg. Every shift of both polylines gives the same answers, so OpenCV's pixel
convention (as Truth states it) measures as murk's does.
"""

from dataclasses import dataclass, field
from typing import List, Optional, Sequence

import numpy as np

SAMPLES = 256  # along the truth's axis, as frame_match.cpp


@dataclass
class MatchTolerance:
    offset_fraction: float = 0.05       # of the image width
    angle_deg: float = 5.0
    min_overlap: float = 0.5            # fraction of the truth's extent the detection must cover
    min_visible_fraction: float = 0.05  # a visible centreline shorter than this (of the width) is marginal


@dataclass
class FrameMatch:
    truth: str = "absent"      # visible, absent or marginal
    overlaps: bool = False     # the detection overlaps the truth: the errors below are defined
    overlap: float = 0.0
    offset_px: float = 0.0     # undistorted pixels
    angle_deg: float = 0.0     # in [0, 90]
    correct: bool = False


def undistort_points(points, K, dist, iterations: int = 50) -> np.ndarray:
    """cv2.undistortPoints(points, K, dist, P=K) in numpy: distorted pixels to where an ideal
    pinhole camera with the same K sees them (OpenCV's fixed-point iteration, Brown-Conrady k1,
    k2, p1, p2, k3). (N, 2) in, (N, 2) out."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    k1, k2, p1, p2, k3 = (list(np.asarray(dist, dtype=np.float64).ravel()) + [0.0] * 5)[:5]
    if p.size == 0 or not any((k1, k2, p1, p2, k3)):
        return p.copy()
    fx, fy, cx, cy = K[0][0], K[1][1], K[0][2], K[1][2]
    x0, y0 = (p[:, 0] - cx) / fx, (p[:, 1] - cy) / fy
    x, y = x0.copy(), y0.copy()
    for _ in range(iterations):
        r2 = x * x + y * y
        radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3))
        nx = (x0 - (2 * p1 * x * y + p2 * (r2 + 2 * x * x))) / radial
        ny = (y0 - (p1 * (r2 + 2 * y * y) + 2 * p2 * x * y)) / radial
        done = max(np.abs(nx - x).max(), np.abs(ny - y).max()) < 1e-14
        x, y = nx, ny
        if done:
            break
    return np.stack([x * fx + cx, y * fy + cy], axis=1)


def _at_axis(line: np.ndarray, o: np.ndarray, a: np.ndarray, s: float) -> Optional[np.ndarray]:
    """The point of a polyline at axis coordinate s (the first segment spanning it)."""
    t = (line - o) @ a
    for i in range(len(line) - 1):
        s0, s1 = t[i], t[i + 1]
        if s < min(s0, s1) or s > max(s0, s1):
            continue
        if s1 == s0:
            return line[i]
        return line[i] + (line[i + 1] - line[i]) * ((s - s0) / (s1 - s0))
    return None


def _distance_to_runs(p: np.ndarray, runs: Sequence[np.ndarray]) -> float:
    best = np.inf
    for r in runs:
        if len(r) == 1:
            best = min(best, float(np.linalg.norm(p - r[0])))
        if len(r) < 2:
            continue
        a, ab = r[:-1], r[1:] - r[:-1]
        len2 = (ab * ab).sum(axis=1)
        u = np.where(len2 > 0, np.clip(((p - a) * ab).sum(axis=1) / np.where(len2 > 0, len2, 1), 0, 1), 0)
        best = min(best, float(np.linalg.norm(p - (a + u[:, None] * ab), axis=1).min()))
    return best


def match_undistorted(truth: Sequence, detection, image_width: float,
                      tol: MatchTolerance = MatchTolerance()) -> FrameMatch:
    """truth: runs of (N, 2) points; detection: a polyline (N, 2), possibly empty or None. Both in
    undistorted pixels."""
    runs = [np.asarray(r, dtype=np.float64).reshape(-1, 2) for r in truth]
    runs = [r for r in runs if len(r)]
    m = FrameMatch()
    if not runs:
        return m  # absent
    pts = np.concatenate(runs)
    o = pts.mean(axis=0)
    d = pts - o
    sxx, sxy, syy = (d[:, 0] ** 2).sum(), (d[:, 0] * d[:, 1]).sum(), (d[:, 1] ** 2).sum()
    phi = 0.5 * np.arctan2(2 * sxy, sxx - syy)
    a = np.array([np.cos(phi), np.sin(phi)])
    s_all = d @ a
    s_min, s_max = s_all.min(), s_all.max()
    m.truth = "marginal" if s_max - s_min < tol.min_visible_fraction * image_width else "visible"
    det = np.zeros((0, 2)) if detection is None else np.asarray(detection, dtype=np.float64).reshape(-1, 2)
    if len(det) < 2:
        return m
    covered, det_points, truth_points = 0, [], []
    for i in range(SAMPLES):
        s = s_min + (s_max - s_min) * (i + 0.5) / SAMPLES
        t = next((q for q in (_at_axis(r, o, a, s) for r in runs) if q is not None), None)
        if t is None:
            continue  # between runs
        covered += 1
        q = _at_axis(det, o, a, s)
        if q is not None:
            det_points.append(q)
            truth_points.append(t)
    if covered == 0 or len(det_points) < 2:
        return m
    m.overlaps = True
    m.overlap = len(det_points) / covered
    m.offset_px = float(np.mean([_distance_to_runs(p, runs) for p in det_points]))
    dc, tc = det_points[-1] - det_points[0], truth_points[-1] - truth_points[0]
    cosine = abs(dc @ tc) / max(np.linalg.norm(dc) * np.linalg.norm(tc), 1e-300)
    m.angle_deg = float(np.degrees(np.arccos(min(1.0, cosine))))
    m.correct = (m.truth == "visible" and m.overlap >= tol.min_overlap
                 and m.offset_px <= tol.offset_fraction * image_width and m.angle_deg <= tol.angle_deg)
    return m


def match_frame(truth, detection, tol: MatchTolerance = MatchTolerance()) -> FrameMatch:
    """A detection in the frame's (distorted) pixels, OpenCV's convention, against a Truth."""
    runs = [undistort_points(r, truth.K, truth.dist) for r in truth.centreline]
    det = None if detection is None else undistort_points(detection, truth.K, truth.dist)
    return match_undistorted(runs, det, truth.width, tol)


@dataclass
class SequenceScore:
    """Detection and false-alarm rates over frames, as murk-track counts them: correct / visible,
    and absent frames with a detection / absent frames (marginal frames count neither way)."""
    visible: int = 0
    correct: int = 0
    absent: int = 0
    false_alarms: int = 0
    marginal: int = 0
    matches: List[FrameMatch] = field(default_factory=list)

    def add(self, m: FrameMatch, detected: bool) -> None:
        self.matches.append(m)
        if m.truth == "visible":
            self.visible += 1
            self.correct += m.correct
        elif m.truth == "absent":
            self.absent += 1
            self.false_alarms += bool(detected)
        else:
            self.marginal += 1

    def merge(self, other: "SequenceScore") -> None:
        """Pools another sequence's frames (groups pool frames: correct over visible)."""
        for name in ("visible", "correct", "absent", "false_alarms", "marginal"):
            setattr(self, name, getattr(self, name) + getattr(other, name))
        self.matches.extend(other.matches)

    @property
    def detection_rate(self) -> float:
        return self.correct / self.visible if self.visible else float("nan")

    @property
    def false_alarm_rate(self) -> float:
        return self.false_alarms / self.absent if self.absent else float("nan")
