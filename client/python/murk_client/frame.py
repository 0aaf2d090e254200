"""A rendered frame (murk.v1.RenderedFrame): its image as a numpy array and its ground truth."""

from dataclasses import dataclass
from typing import List

import numpy as np

from . import codecs
from ._proto import render_service_pb2
from .truth import Truth, decode_truth

_ENCODING_NAMES = {
    render_service_pb2.IMAGE_ENCODING_PNG8: "png8",
    render_service_pb2.IMAGE_ENCODING_PNG16: "png16",
    render_service_pb2.IMAGE_ENCODING_EXR: "exr",
    render_service_pb2.IMAGE_ENCODING_RAW: "raw",
}


@dataclass
class Frame:
    """One frame. `image` is (H, W, C), or (H, W) with one channel:
    png8 and png16: uint8 and uint16 sRGB, channels R, G, B (or one grey channel);
    exr: float32 band radiances in W m^-2 sr^-1, one channel per band, in `channel_names` order;
    raw: float32 linear sensor values, R, G, B (or Y)."""
    index: int       # in the trajectory, from 0
    time_s: float    # along the trajectory, from its start
    frames: int      # in the whole trajectory
    encoding: str    # png8, png16, exr or raw
    image: np.ndarray
    channel_names: List[str]
    truth: Truth
    message: object = None  # the murk.v1.RenderedFrame, for fields not decoded here

    @property
    def bgr(self) -> np.ndarray:
        """The image with its channels in OpenCV's order (B, G, R) for cv2.imwrite and friends;
        grey images as they are."""
        if self.image.ndim == 3 and self.image.shape[2] in (3, 4) and self.encoding != "exr":
            order = [2, 1, 0, 3][:self.image.shape[2]]
            return np.ascontiguousarray(self.image[:, :, order])
        return self.image


def decode_image(img):
    """A murk.v1.Image as (array, encoding name, channel names)."""
    encoding = _ENCODING_NAMES.get(img.encoding)
    names = list(img.channel_names)
    if encoding in ("png8", "png16"):
        a = codecs.decode_png(img.data)
        if not names:
            names = ["R", "G", "B", "A"][:a.shape[2]] if a.ndim == 3 else ["Y"]
    elif encoding == "exr":
        a, file_names = codecs.decode_exr(img.data)
        a, names = codecs.reorder_channels(a, file_names, names)
    elif encoding == "raw":
        a = codecs.decode_raw(img.data, img.width, img.height, img.channels)
    else:
        raise ValueError(f"image encoding {img.encoding} is not known to this murk_client")
    if a.shape[0] != img.height or a.shape[1] != img.width:
        raise ValueError(f"image is {a.shape[1]}x{a.shape[0]}, but the message says {img.width}x{img.height}")
    return a, encoding, names


def decode_frame(msg) -> Frame:
    """A murk.v1.RenderedFrame as a Frame."""
    image, encoding, names = decode_image(msg.image)
    return Frame(index=msg.index, time_s=msg.time.seconds + msg.time.nanos * 1e-9, frames=msg.frames,
                 encoding=encoding, image=image, channel_names=names, truth=decode_truth(msg.truth), message=msg)
