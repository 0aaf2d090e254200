"""When a detected centreline counts as found: murk-track's definition (docs/evaluation.md,
client/evaluation/frame_match.cpp), for detectors written in Python.

Both polylines are taken to undistorted pixels. The truth's principal axis parametrises both;
256 samples cover the truth's extent along it (samples between its runs skipped); the overlap is
the fraction of those where the detection exists too; the offset is the mean distance from the
detection's points there to the true polyline; the angle is between the chords of both across
the overlap. Correct: visible truth, overlap >= min_overlap, offset <= offset_fraction x width,
angle <= angle_deg. Every shift of both polylines gives the same answers, so OpenCV's pixel
convention (as Truth states it) measures as murk's does.

With a version-2 truth, a centreline that is not the followed cable's may be another's (a
confusion) or lie on the followed cable's buried line (held through burial): the same test
against those runs (match_others, as client/evaluation/frame_match.cpp). SequenceScore counts
frames as murk-track's sequence metrics do (client/evaluation/sequence_metrics.cpp), and
rates_by_contrast bins them by the followed cable's contrast to noise (contrast_curve.cpp).
"""

from dataclasses import dataclass, field
from typing import Iterable, List, Optional, Sequence

import numpy as np

from .truth import BURIED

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


def match_runs(truth, runs: Sequence, detection, tol: MatchTolerance = MatchTolerance()) -> FrameMatch:
    """A detection against any runs of the frame (another cable's, a buried stretch's), both in
    the frame's (distorted) pixels, OpenCV's convention, undistorted with the Truth's camera."""
    und = [undistort_points(r, truth.K, truth.dist) for r in runs]
    det = None if detection is None else undistort_points(detection, truth.K, truth.dist)
    return match_undistorted(und, det, truth.width, tol)


def match_frame(truth, detection, tol: MatchTolerance = MatchTolerance()) -> FrameMatch:
    """A detection in the frame's (distorted) pixels, OpenCV's convention, against a Truth's
    followed cable (its seen centreline)."""
    return match_runs(truth, truth.centreline, detection, tol)


@dataclass
class OtherMatch:
    """What else a frame's centreline may be (version-2 truth; all false for version 1)."""
    other_cable_visible: bool = False  # another cable's seen runs make a visible truth (not marginal)
    confused_with: str = ""            # the other cable the detection is correct for instead (id, or "label k")
    burial: bool = False               # the followed cable is absent and its buried runs make a visible truth
    on_buried_line: bool = False       # ... and the detection is correct for that buried line


def match_others(truth, followed: FrameMatch, detection, tol: MatchTolerance = MatchTolerance()) -> OtherMatch:
    """`followed`: match_frame(truth, detection, tol). The detection against every other cable's
    seen runs and, where the followed cable is absent, against its buried runs."""
    out = OtherMatch()
    for c in truth.cables:
        if c.label == truth.followed_label:
            continue
        seen = c.seen_runs()
        if not seen:
            continue
        m = match_runs(truth, seen, detection, tol)
        if m.truth != "visible":
            continue
        out.other_cable_visible = True
        if not out.confused_with and m.correct and not followed.correct:
            out.confused_with = c.id or f"label {c.label}"
    f = truth.followed()
    if f is not None and followed.truth == "absent":
        m = match_runs(truth, f.runs_of(BURIED), detection, tol)
        out.burial = m.truth == "visible"
        out.on_buried_line = out.burial and m.correct
    return out


@dataclass
class FrameResult:
    """One frame scored as murk-track scores it. `detected`: the detector measured a centreline in
    this frame; `held`: it reported a track's prediction instead (either is a centreline)."""
    match: FrameMatch
    other: OtherMatch = field(default_factory=OtherMatch)
    detected: bool = False
    held: bool = False
    contrast_to_noise: Optional[float] = None  # the followed cable's, when it is in the frame

    @property
    def has_centreline(self) -> bool:
        return self.detected or self.held

    @property
    def correct(self) -> bool:
        return self.has_centreline and self.match.correct

    @property
    def confusion(self) -> bool:
        """The centreline is another cable's."""
        return self.has_centreline and bool(self.other.confused_with)

    @property
    def held_through_burial(self) -> bool:
        """The centreline stays on the followed cable's buried line."""
        return self.has_centreline and self.other.on_buried_line


def score_frame(truth, detection, tol: MatchTolerance = MatchTolerance(), detected: Optional[bool] = None,
                held: bool = False) -> FrameResult:
    """A frame's detection (distorted pixels, OpenCV's convention, or None) against every cable of
    its Truth. `detected` defaults to "a detection was given and it is not `held`"."""
    m = match_frame(truth, detection, tol)
    f = truth.followed()
    if detected is None:
        detected = detection is not None and not held
    return FrameResult(match=m, other=match_others(truth, m, detection, tol), detected=bool(detected),
                       held=bool(held), contrast_to_noise=f.contrast_to_noise if f is not None else None)


_COUNTS = ("visible", "correct", "correct_held", "absent", "false_alarms", "held_on_absent", "marginal", "confusions",
           "other_cable_frames", "burial_frames", "held_through_burial")


def _rate(n: int, d: int) -> float:
    return n / d if d else float("nan")


@dataclass
class SequenceScore:
    """Frames counted as murk-track counts them (docs/evaluation.md; marginal frames count in no rate):
    detection rate = correct / visible (held centrelines count when correct); false-alarm rate =
    absent frames with a measured centreline that is neither a confusion nor held through burial
    / absent frames (a held one on no cable's line is `held_on_absent`); confusion rate =
    visible or absent frames whose centreline is another cable's / frames with another cable in
    view; held-through-burial rate = burial frames held through burial / burial frames."""
    visible: int = 0
    correct: int = 0
    correct_held: int = 0       # ... of them held, not measured
    absent: int = 0
    false_alarms: int = 0
    held_on_absent: int = 0
    marginal: int = 0
    confusions: int = 0
    other_cable_frames: int = 0  # visible or absent frames with another cable in view
    burial_frames: int = 0       # absent frames with the followed cable's buried line in view
    held_through_burial: int = 0
    matches: List[FrameMatch] = field(default_factory=list)
    frames: List[FrameResult] = field(default_factory=list)

    def add(self, m: FrameMatch, detected: bool, held: bool = False, other: Optional[OtherMatch] = None,
            contrast_to_noise: Optional[float] = None) -> FrameResult:
        """A frame: its match against the followed cable, whether a centreline was measured
        (`detected`) or held, and what else it matched (match_others; none without)."""
        r = FrameResult(match=m, other=other or OtherMatch(), detected=bool(detected), held=bool(held),
                        contrast_to_noise=contrast_to_noise)
        self.add_frame(r)
        return r

    def add_frame(self, r: FrameResult) -> None:
        m = r.match
        self.matches.append(m)
        self.frames.append(r)
        if m.truth != "marginal" and r.other.other_cable_visible:
            self.other_cable_frames += 1
        if m.truth == "absent":
            self.absent += 1
            self.burial_frames += r.other.burial
            if r.held_through_burial:
                self.held_through_burial += 1
            elif r.confusion:
                self.confusions += 1
            elif r.detected:
                self.false_alarms += 1
            elif r.held:
                self.held_on_absent += 1
        elif m.truth == "visible":
            self.visible += 1
            if r.correct:
                self.correct += 1
                self.correct_held += not r.detected
            elif r.confusion:
                self.confusions += 1
        else:
            self.marginal += 1

    def merge(self, other: "SequenceScore") -> None:
        """Pools another sequence's frames (groups pool frames: correct over visible)."""
        for name in _COUNTS:
            setattr(self, name, getattr(self, name) + getattr(other, name))
        self.matches.extend(other.matches)
        self.frames.extend(other.frames)

    @property
    def detection_rate(self) -> float:
        return _rate(self.correct, self.visible)

    @property
    def false_alarm_rate(self) -> float:
        return _rate(self.false_alarms, self.absent)

    @property
    def confusion_rate(self) -> float:
        return _rate(self.confusions, self.other_cable_frames)

    @property
    def held_through_burial_rate(self) -> float:
        return _rate(self.held_through_burial, self.burial_frames)


@dataclass
class ContrastBin:
    lo: float     # [lo, hi) of the followed cable's contrast-to-noise ratio
    hi: float     # inf for the last bin
    label: str    # "2-4", "64+"
    visible: int = 0
    correct: int = 0

    @property
    def detection_rate(self) -> float:
        return _rate(self.correct, self.visible)


def rates_by_contrast(scores: Iterable[SequenceScore]):
    """Detection rate against contrast to noise, as murk-track's report: every visible frame of
    the sequences pooled into octave bins [0, 1), [1, 2), [2, 4), ... [32, 64), [64, inf).
    Returns (bins, unmeasured): visible frames without a ratio (version-1 truth) fall in none."""
    bins = [ContrastBin(0.0, 1.0, "0-1")]
    lo = 1
    while lo < 64:
        bins.append(ContrastBin(float(lo), 2.0 * lo, f"{lo}-{2 * lo}"))
        lo *= 2
    bins.append(ContrastBin(64.0, float("inf"), "64+"))
    unmeasured = 0
    for s in scores:
        for f in s.frames:
            if f.match.truth != "visible":
                continue
            if f.contrast_to_noise is None:
                unmeasured += 1
                continue
            b = next((b for b in bins if b.lo <= f.contrast_to_noise < b.hi), None)
            if b is not None:  # a NaN ratio falls in none, as in murk-track
                b.visible += 1
                b.correct += f.correct
    return bins, unmeasured
