#!/usr/bin/env python3
"""Run your own cable detector over a campaign-like loop (waters x altitudes, as murk-track
campaign does) and score it against murk's truth with murk-track's definition of a correct
detection (docs/evaluation.md): detection rate = correct / visible frames, false-alarm rate =
absent frames with a detection on no cable's line / absent frames; with several cables in the
scene (scenes/survey_line.yaml), confusions (a detection of another cable) and frames held
through burial (a detection on the followed cable's buried line) are counted too.

    detection_rate.py [--server 127.0.0.1:50051] [--scene scenes/auv_survey.yaml]
                      [--render scenes/render/survey_follow_cable.yaml]
                      [--waters clear_ocean coastal turbid_harbor] [--altitudes 1.5 3] [--quality fast]

Replace detect() with yours: it gets the frame's image (numpy, RGB) and its camera (K, dist) and
returns the cable's centreline as an (N, 2) polyline in the frame's pixels (OpenCV's
convention, distorted, as the image is), or None.
"""

import argparse
import copy
import os
import sys

import cv2
import numpy as np
import yaml

from murk_client import Client, MurkError
from murk_client.evaluation import MatchTolerance, SequenceScore, score_frame


def detect(image, K, dist):
    """A simple detector: the two longest near-parallel straight edges of the green channel
    (Canny, then probabilistic Hough), their mid-line extended across the frame."""
    grey = image[:, :, 1] if image.ndim == 3 else image
    if grey.dtype != np.uint8:
        grey = cv2.normalize(grey.astype(np.float32), None, 0, 255, cv2.NORM_MINMAX).astype(np.uint8)
    edges = cv2.Canny(cv2.GaussianBlur(grey, (5, 5), 1.5), 30, 90)
    h, w = grey.shape
    lines = cv2.HoughLinesP(edges, 1, np.pi / 180, threshold=40, minLineLength=w // 4, maxLineGap=w // 20)
    if lines is None:
        return None
    segs = sorted((l[0].astype(float) for l in lines), key=lambda s: -np.hypot(s[2] - s[0], s[3] - s[1]))
    a = segs[0]
    da = np.array([a[2] - a[0], a[3] - a[1]]) / np.hypot(a[2] - a[0], a[3] - a[1])
    mid = np.array([(a[0] + a[2]) / 2, (a[1] + a[3]) / 2])
    for b in segs[1:]:  # the other edge of the band: parallel within 5 degrees, within 10 % of the width
        db = np.array([b[2] - b[0], b[3] - b[1]]) / np.hypot(b[2] - b[0], b[3] - b[1])
        offset = abs(np.cross(da, np.array([b[0], b[1]]) - mid))
        if abs(np.dot(da, db)) > np.cos(np.radians(5)) and 2 < offset < 0.1 * w:
            mid = mid + np.cross(da, np.array([b[0], b[1]]) - mid) * np.array([-da[1], da[0]]) / 2
            break
    t = np.linspace(-2 * max(w, h), 2 * max(w, h), 200)
    line = mid + t[:, None] * da
    inside = (line[:, 0] >= 0) & (line[:, 0] <= w - 1) & (line[:, 1] >= 0) & (line[:, 1] <= h - 1)
    return line[inside] if inside.sum() >= 2 else None


def sequences(scene_path, render_path, waters, altitudes):
    """(labels, scene dict, render dict) for every combination, as a campaign file's axes do."""
    with open(scene_path) as f:
        scene = yaml.safe_load(f)
    with open(render_path) as f:
        render = yaml.safe_load(f)
    for water in waters:
        for altitude in altitudes:
            s, r = copy.deepcopy(scene), copy.deepcopy(render)
            if water != "scene":
                s["water"] = {"preset": water}
            # Altitude above the seabed: the trajectory generator's and the vehicle's (its lamps
            # light the solved volume from there), as murk-track's campaigns set it.
            r.setdefault("trajectory", {}).setdefault("generator", {})["altitude"] = altitude
            vehicle = s.setdefault("vehicle", {})
            position = list(vehicle.get("position", [0, 0, altitude]))
            seabed_z = s.get("domain", {}).get("origin", [0, 0, 0])[2]
            position[2] = seabed_z + altitude
            vehicle["position"] = position
            yield {"water": water, "altitude_m": altitude}, s, r


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--server", default="127.0.0.1:50051")
    p.add_argument("--token", default=os.environ.get("MURK_TOKEN"))
    p.add_argument("--scene", default="scenes/auv_survey.yaml")
    p.add_argument("--render", default="scenes/render/survey_follow_cable.yaml")
    p.add_argument("--waters", nargs="+", default=["clear_ocean", "coastal", "turbid_harbor"])
    p.add_argument("--altitudes", nargs="+", type=float, default=[1.5, 3.0])
    p.add_argument("--quality", choices=["fast", "default", "high"], default="fast")
    p.add_argument("--max-frames", type=int, default=0)
    a = p.parse_args()

    tol = MatchTolerance()  # murk-track's defaults: 5 % of the width, 5 degrees, half the extent
    total = SequenceScore()
    print(f"{'water':<15} {'altitude':>8} {'frames':>6} {'visible':>7} {'detection':>9} {'false alarms':>12}")
    with Client(a.server, token=a.token) as client:
        for labels, scene, render in sequences(a.scene, a.render, a.waters, a.altitudes):
            volume = client.wait_solved(client.create_volume(scene, quality=a.quality))
            score = SequenceScore()
            for frame in client.render(volume, render, max_frames=a.max_frames):
                detection = detect(frame.image, frame.truth.K, frame.truth.dist)
                score.add_frame(score_frame(frame.truth, detection, tol))
            total.merge(score)
            print(f"{labels['water']:<15} {labels['altitude_m']:>7.1f}m {len(score.matches):>6} {score.visible:>7} "
                  f"{score.detection_rate:>9.3f} {score.false_alarm_rate:>12.3f}")
    print(f"detection rate {total.detection_rate:.3f} ({total.correct} of {total.visible} frames with a visible "
          f"cable), false-alarm rate {total.false_alarm_rate:.3f} ({total.false_alarms} of {total.absent})")
    if total.other_cable_frames or total.burial_frames:
        print(f"confusions {total.confusions} of {total.other_cable_frames} frames with another cable in view, "
              f"held through burial {total.held_through_burial} of {total.burial_frames} burial frames")


if __name__ == "__main__":
    try:
        main()
    except MurkError as e:
        sys.exit(f"murk: {e}")
