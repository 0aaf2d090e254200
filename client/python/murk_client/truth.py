"""A frame's ground truth (murk.v1.GroundTruth) as numpy arrays. Every truth field is decoded here
and only here.

Pixel coordinates are OpenCV's: the centre of the pixel in column i is at x = i (image[y, x]).
murk states pixels with the pixel in column i spanning [i, i+1) (docs/evaluation.md), so its
centreline points and principal point are moved by -0.5 here. With that, `K` and `dist` are
what cv2.calibrateCamera would give for this camera: cv2.projectPoints(points_world, rvec, tvec,
K, dist) lands on the truth's centreline, and cv2.undistortPoints(centreline, K, dist, P=K)
straightens it (both but for the flat port's refraction, which OpenCV's lens model leaves out;
a render with `flat_port: false` is a pure Brown-Conrady camera).
"""

from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np

from . import codecs

# murk's pixel coordinates minus OpenCV's (pixel centres at i + 0.5 against i).
MURK_PIXEL_OFFSET = 0.5


def _has(msg, name: str) -> bool:
    """The message type has this field (older or newer protos may lack it) and, for a
    submessage, it is set."""
    f = msg.DESCRIPTOR.fields_by_name.get(name)
    if f is None:
        return False
    if f.label == f.LABEL_REPEATED:
        return True
    if f.message_type is not None:
        return msg.HasField(name)
    return True


def quaternion_matrix(w: float, x: float, y: float, z: float) -> np.ndarray:
    """The rotation of a unit quaternion (w, x, y, z), normalised first."""
    q = np.array([w, x, y, z], dtype=np.float64)
    n = np.linalg.norm(q)
    if n == 0:
        return np.eye(3)
    w, x, y, z = q / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def rotation_vector(r: np.ndarray) -> np.ndarray:
    """The axis-angle vector (cv2.Rodrigues' rvec) of a rotation matrix."""
    cos = np.clip((np.trace(r) - 1) / 2, -1.0, 1.0)
    angle = np.arccos(cos)
    axis = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    s = np.linalg.norm(axis)
    if s > 1e-9:
        return axis / s * angle
    if cos > 0:
        return np.zeros(3)  # no rotation
    # A half turn: the axis is the column of R + I with the largest norm.
    b = r + np.eye(3)
    v = b[:, int(np.argmax(np.linalg.norm(b, axis=0)))]
    return v / np.linalg.norm(v) * np.pi


def _pose(rotation: np.ndarray, position: np.ndarray) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = rotation
    t[:3, 3] = position
    return t


@dataclass
class Intrinsics:
    """The camera as murk states it (murk's pixel convention: cx, cy are 0.5 more than OpenCV's)."""
    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    distortion: np.ndarray  # k1, k2, p1, p2, k3


@dataclass
class Truth:
    """The ground truth of one frame. Positions in metres, world frame (z up); camera frame x right,
    y down, z forward, as OpenCV's."""
    pose: np.ndarray             # 4x4 world_from_camera: camera points to world points
    vehicle_pose: np.ndarray     # 4x4 world_from_vehicle (x forward, y port, z up)
    camera_position: np.ndarray  # (3,)
    vehicle_position: np.ndarray  # (3,)
    K: np.ndarray                # 3x3 OpenCV camera matrix (OpenCV pixel convention)
    dist: np.ndarray             # (5,) k1, k2, p1, p2, k3 as OpenCV orders them
    width: int
    height: int
    intrinsics: Intrinsics       # as the server sent them (murk's pixel convention)
    cable_visible: bool
    centreline: List[np.ndarray] = field(default_factory=list)  # runs, each (N, 2) float64, OpenCV pixels
    mask: Optional[np.ndarray] = None   # (H, W) uint8, 255 on the cable; include_mask
    depth: Optional[np.ndarray] = None  # (H, W) float32, metres along the ray; include_depth
    message: object = None              # the murk.v1.GroundTruth, for fields not decoded here

    @property
    def camera_from_world(self) -> np.ndarray:
        """4x4: world points to camera points (the inverse of `pose`)."""
        r = self.pose[:3, :3].T
        return _pose(r, -r @ self.pose[:3, 3])

    @property
    def rvec_tvec(self):
        """(rvec, tvec) for cv2.projectPoints of world points, each (3, 1) float64."""
        c = self.camera_from_world
        return rotation_vector(c[:3, :3]).reshape(3, 1), c[:3, 3].reshape(3, 1).copy()

    def centreline_points(self) -> np.ndarray:
        """Every run's points in one (N, 2) array."""
        return np.concatenate(self.centreline) if self.centreline else np.zeros((0, 2))


def decode_truth(msg) -> Truth:
    """A murk.v1.GroundTruth as a Truth."""
    k = msg.intrinsics
    distortion = np.zeros(5)
    values = list(k.distortion)[:5]
    distortion[:len(values)] = values
    intrinsics = Intrinsics(k.width, k.height, k.fx, k.fy, k.cx, k.cy, distortion)
    K = np.array([[k.fx, 0.0, k.cx - MURK_PIXEL_OFFSET], [0.0, k.fy, k.cy - MURK_PIXEL_OFFSET], [0.0, 0.0, 1.0]])

    def position(p):
        return np.array([p.x, p.y, p.z], dtype=np.float64)

    def rotation(q):
        return quaternion_matrix(q.w, q.x, q.y, q.z)

    camera_position = position(msg.camera_position)
    vehicle_position = position(msg.vehicle_position)
    runs = []
    if _has(msg, "centreline"):
        for run in msg.centreline:
            pts = np.array([[p.x, p.y] for p in run.points], dtype=np.float64).reshape(-1, 2)
            runs.append(pts - MURK_PIXEL_OFFSET)
    mask = codecs.decode_png(msg.mask_png) if _has(msg, "mask_png") and msg.mask_png else None
    depth = None
    if _has(msg, "depth_exr") and msg.depth_exr:
        d, _ = codecs.decode_exr(msg.depth_exr)
        depth = d[:, :, 0]
    return Truth(pose=_pose(rotation(msg.world_from_camera), camera_position),
                 vehicle_pose=_pose(rotation(msg.world_from_vehicle), vehicle_position),
                 camera_position=camera_position, vehicle_position=vehicle_position, K=K, dist=distortion.copy(),
                 width=k.width, height=k.height, intrinsics=intrinsics,
                 cable_visible=bool(msg.cable_visible), centreline=runs, mask=mask, depth=depth, message=msg)
