#!/usr/bin/env python3
"""Stream a survey from a murk server and write it as a PNG sequence and an MP4 with OpenCV,
the truth's centreline drawn in green with --overlay.

    stream_survey.py [--server 127.0.0.1:50051] [--scene scenes/auv_survey.yaml]
                     [--render scenes/render/survey_follow_cable.yaml] [-o survey/] [--mp4 survey.mp4]
                     [--quality fast] [--max-frames N] [--overlay]
"""

import argparse
import os
import sys

import cv2
import numpy as np

from murk_client import Client, MurkError


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--server", default="127.0.0.1:50051")
    p.add_argument("--token", default=os.environ.get("MURK_TOKEN"))
    p.add_argument("--scene", default="scenes/auv_survey.yaml")
    p.add_argument("--render", default="scenes/render/survey_follow_cable.yaml")
    p.add_argument("-o", "--out", default="survey", help="folder for frame_NNNNN.png")
    p.add_argument("--mp4", help="also write this video")
    p.add_argument("--quality", choices=["fast", "default", "high"], help="override the scene's solver quality")
    p.add_argument("--max-frames", type=int, default=0)
    p.add_argument("--overlay", action="store_true", help="draw the true centreline")
    a = p.parse_args()

    os.makedirs(a.out, exist_ok=True)
    video, pending = None, []
    with Client(a.server, token=a.token) as client:
        volume = client.create_volume(a.scene, quality=a.quality)
        print(f"{volume.name}: {'reused' if volume.reused else 'solving'}")
        volume = client.wait_solved(volume, progress=lambda v: print(
            f"\r  {v.state} {100 * v.progress:5.1f} %", end="", flush=True))
        print(f"\r  solved in {volume.solve_duration_s:.2f} s")
        with client.render(volume, a.render, max_frames=a.max_frames) as frames:
            for frame in frames:
                image = frame.bgr  # OpenCV's channel order
                if frame.image.dtype == np.uint16:
                    image = (image >> 8).astype(np.uint8)  # video is 8-bit
                if image.ndim == 2 and (a.overlay or a.mp4):
                    image = cv2.cvtColor(image, cv2.COLOR_GRAY2BGR)  # a mono sensor's frames
                if a.overlay:
                    image = np.ascontiguousarray(image)
                    for run in frame.truth.centreline:
                        # Fixed point with 4 fractional bits: OpenCV's sub-pixel drawing.
                        cv2.polylines(image, [np.round(run * 16).astype(np.int32)], False, (0, 255, 0), 1,
                                      cv2.LINE_AA, shift=4)
                cv2.imwrite(os.path.join(a.out, f"frame_{frame.index:05d}.png"), image)
                if a.mp4:
                    # The frame rate from the frames' own times: the writer starts at the second.
                    pending.append((frame.time_s, image))
                    if video is None and len(pending) == 2:
                        h, w = image.shape[:2]
                        video = cv2.VideoWriter(a.mp4, cv2.VideoWriter_fourcc(*"mp4v"),
                                                1.0 / max(pending[1][0] - pending[0][0], 1e-3), (w, h))
                    if video is not None:
                        for _, im in pending:
                            video.write(im)
                        pending.clear()
                print(f"frame {frame.index + 1}/{frame.frames} t={frame.time_s:.2f} s "
                      f"cable {'seen' if frame.truth.cable_visible else 'hidden'}")
    if a.mp4 and video is None and pending:  # a single frame: one second of it
        h, w = pending[0][1].shape[:2]
        video = cv2.VideoWriter(a.mp4, cv2.VideoWriter_fourcc(*"mp4v"), 1.0, (w, h))
        video.write(pending[0][1])
    if video is not None:
        video.release()
        print(f"wrote {a.mp4}")
    print(f"wrote {a.out}/frame_*.png")


if __name__ == "__main__":
    try:
        main()
    except MurkError as e:
        sys.exit(f"murk: {e}")
