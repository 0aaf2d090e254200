"""A frame's ground truth (murk.v1.GroundTruth) as numpy arrays. Every truth field is decoded here
and only here: versions 1 (the followed cable only) and 2 (every cable: its id, label, runs
classed by cover and seen, arc lengths, contrast to noise; the label image), docs/render-format.md.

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
# The truth versions decoded here; a newer one is refused, as docs/render-format.md asks of readers.
NEWEST_TRUTH_VERSION = 2
# murk.v1.CableCover's values, named as truth_i.json names them.
EXPOSED, PARTLY_COVERED, BURIED = "exposed", "partly_covered", "buried"
_COVERS = {1: EXPOSED, 2: PARTLY_COVERED, 3: BURIED}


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
class CableRun:
    """A stretch of one cable's centreline inside the image. It breaks where the cover or `seen`
    changes (the next run starts at this one's last point) and where the cable leaves the image."""
    cover: str        # exposed (>= 90 % of its diameter above the seabed), partly_covered or buried
    seen: bool        # the rays through its points end on the cable (false: buried, or hidden)
    s_begin_m: float  # arc length along the cable at its first point, m
    s_end_m: float    # ... at its last point
    points: np.ndarray  # (N, 2) float64, OpenCV pixels, distorted image: the cable's projected centre,
    #                     or where that is under the sand, the seabed above it

    @property
    def s_m(self):
        """(begin, end) arc length, m, as truth_i.json's s_m."""
        return self.s_begin_m, self.s_end_m


@dataclass
class CableContrast:
    """A cable's contrast against the seabed beside it on the noise-free frame (docs/evaluation.md)."""
    contrast_to_noise: float  # |seabed_level - cable_level| / noise
    cable_level: float        # mean sensor value in [0, 1] over the cable's pixels
    seabed_level: float       # ... over the seabed pixels beside it
    noise: float              # one sensor value's standard deviation at their mean level
    cable_pixels: int
    seabed_pixels: int


@dataclass
class CableTruth:
    """One cable of the scene in this frame (version 2)."""
    id: str            # the scene's id ("" when it gives none)
    label: int         # its value in Truth.labels: its place among the scene's cables, from 1
    visible: bool      # some run is seen
    runs: List[CableRun] = field(default_factory=list)
    contrast: Optional[CableContrast] = None  # None when it or the seabed beside it is not in the frame

    @property
    def contrast_to_noise(self) -> Optional[float]:
        return self.contrast.contrast_to_noise if self.contrast else None

    def seen_runs(self) -> List[np.ndarray]:
        """The points of the runs that are seen: its visible centreline."""
        return [r.points for r in self.runs if r.seen]

    def runs_of(self, cover: str) -> List[np.ndarray]:
        """The points of the runs with this cover (EXPOSED, PARTLY_COVERED, BURIED)."""
        if cover not in _COVERS.values():
            raise ValueError(f"cover must be one of {', '.join(_COVERS.values())}, got {cover!r}")
        return [r.points for r in self.runs if r.cover == cover]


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
    # The followed cable (the trajectory's `cable`, else the scene's first), as version 1 had it.
    cable_visible: bool
    centreline: List[np.ndarray] = field(default_factory=list)  # runs, each (N, 2) float64, OpenCV pixels
    mask: Optional[np.ndarray] = None   # (H, W) uint8, 255 on the followed cable; include_mask
    depth: Optional[np.ndarray] = None  # (H, W) float32, metres along the ray; include_depth
    message: object = None              # the murk.v1.GroundTruth, for fields not decoded here
    # Version 2 (a version-1 truth: version 1, no followed cable, no cables, no labels).
    truth_version: int = 1
    followed_cable: Optional[str] = None  # the followed cable's id; None: the scene has no cable
    followed_label: int = 0               # its label; 0: the scene has no cable
    cables: List[CableTruth] = field(default_factory=list)  # every cable, in label order
    labels: Optional[np.ndarray] = None   # (H, W) uint8, k on cable k, 0 elsewhere; include_mask

    def followed(self) -> Optional[CableTruth]:
        """The followed cable's CableTruth (None for version 1 or a scene without cables)."""
        return next((c for c in self.cables if c.label == self.followed_label), None) if self.followed_label else None

    def cable(self, key) -> CableTruth:
        """A cable by its id (str) or its label (int); KeyError if there is none."""
        for c in self.cables:
            if (c.id == key) if isinstance(key, str) else (c.label == key):
                return c
        raise KeyError(f"no cable {key!r} in the truth (cables: {[c.id or c.label for c in self.cables]})")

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


def _points(points) -> np.ndarray:
    """murk.v1.Points (murk's pixels) as (N, 2) float64 in OpenCV's."""
    return np.array([[p.x, p.y] for p in points], dtype=np.float64).reshape(-1, 2) - MURK_PIXEL_OFFSET


def _decode_cables(msg, width: int, height: int):
    """Version 2's fields: (followed_cable, followed_label, cables, labels). ValueError names the
    field of a message that breaks the contract."""
    cables = []
    for i, c in enumerate(msg.cables):
        runs = []
        for j, r in enumerate(c.runs):
            if r.cover not in _COVERS:
                raise ValueError(f"truth: cables[{i}].runs[{j}].cover: {r.cover} is not exposed, partly_covered "
                                 "or buried")
            runs.append(CableRun(cover=_COVERS[r.cover], seen=bool(r.seen), s_begin_m=r.s_begin_m,
                                 s_end_m=r.s_end_m, points=_points(r.points)))
        contrast = None
        if c.HasField("contrast"):
            k = c.contrast
            contrast = CableContrast(k.contrast_to_noise, k.cable_level, k.seabed_level, k.noise, k.cable_pixels,
                                     k.seabed_pixels)
        cables.append(CableTruth(id=c.id, label=c.label, visible=bool(c.visible), runs=runs, contrast=contrast))
    followed_label = msg.followed_label
    followed_cable = None
    if followed_label:
        f = next((c for c in cables if c.label == followed_label), None)
        if f is None:
            raise ValueError(f"truth: followed_label {followed_label} names no cable in cables")
        followed_cable = f.id
    labels = None
    if msg.labels_png:
        labels = codecs.decode_png(msg.labels_png)
        if labels.shape != (height, width) or labels.dtype != np.uint8:
            raise ValueError(f"truth: labels_png is {labels.dtype} {labels.shape}, not uint8 ({height}, {width})")
    return followed_cable, followed_label, cables, labels


def decode_truth(msg) -> Truth:
    """A murk.v1.GroundTruth as a Truth. ValueError for a truth version newer than this client
    knows (NEWEST_TRUTH_VERSION) or one that breaks its contract."""
    # A server from before version 2 sends no truth_version (0 here), nor the fields below it.
    version = msg.truth_version if _has(msg, "truth_version") and msg.truth_version else 1
    if version > NEWEST_TRUTH_VERSION:
        raise ValueError(f"truth_version {version} is newer than this murk_client reads "
                         f"({NEWEST_TRUTH_VERSION}): update murk_client")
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
    runs = [_points(run.points) for run in msg.centreline] if _has(msg, "centreline") else []
    followed_cable, followed_label, cables, labels = None, 0, [], None
    if version >= 2:
        followed_cable, followed_label, cables, labels = _decode_cables(msg, k.width, k.height)
    mask = codecs.decode_png(msg.mask_png) if _has(msg, "mask_png") and msg.mask_png else None
    depth = None
    if _has(msg, "depth_exr") and msg.depth_exr:
        d, _ = codecs.decode_exr(msg.depth_exr)
        depth = d[:, :, 0]
    return Truth(pose=_pose(rotation(msg.world_from_camera), camera_position),
                 vehicle_pose=_pose(rotation(msg.world_from_vehicle), vehicle_position),
                 camera_position=camera_position, vehicle_position=vehicle_position, K=K, dist=distortion.copy(),
                 width=k.width, height=k.height, intrinsics=intrinsics,
                 cable_visible=bool(msg.cable_visible), centreline=runs, mask=mask, depth=depth, message=msg,
                 truth_version=version, followed_cable=followed_cable, followed_label=followed_label, cables=cables,
                 labels=labels)
