"""Image bytes as numpy arrays: PNG (8 and 16 bit), OpenEXR (scanline; NONE, RLE, ZIPS, ZIP) and raw
float32. numpy and zlib only, so the package needs no imaging library.

Formats: PNG, ISO/IEC 15948 (https://www.w3.org/TR/png/); OpenEXR, "The OpenEXR File Layout"
(https://openexr.com/en/latest/OpenEXRFileLayout.html) and its compression notes. murk writes
PNG with zlib directly (filter "sub") and EXR through OpenImageIO (ZIP, float channels).
"""

import struct
import zlib
from typing import List, Sequence, Tuple

import numpy as np

_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_PNG_CHANNELS = {0: 1, 2: 3, 4: 2, 6: 4}  # colour type: grey, RGB, grey + alpha, RGBA


def _unfilter_row(kind: int, row: np.ndarray, prior: np.ndarray, bpp: int) -> np.ndarray:
    """Undo one PNG row filter (uint8 arrays; arithmetic modulo 256)."""
    if kind == 0:
        return row
    if kind == 1:  # sub: each byte plus the byte bpp to its left, a running sum per byte lane
        lanes = row.reshape(-1, bpp).astype(np.uint64)
        return (np.cumsum(lanes, axis=0) % 256).astype(np.uint8).reshape(-1)
    if kind == 2:  # up
        return (row.astype(np.uint16) + prior).astype(np.uint8)
    out = row.astype(np.int32)
    up = prior.astype(np.int32)
    for i in range(out.size):  # average and Paeth depend on the byte just decoded: sequential
        left = out[i - bpp] if i >= bpp else 0
        if kind == 3:
            out[i] = (out[i] + ((left + up[i]) >> 1)) & 0xFF
        elif kind == 4:
            upleft = up[i - bpp] if i >= bpp else 0
            p = left + up[i] - upleft
            pa, pb, pc = abs(p - left), abs(p - up[i]), abs(p - upleft)
            pred = left if pa <= pb and pa <= pc else (up[i] if pb <= pc else upleft)
            out[i] = (out[i] + pred) & 0xFF
        else:
            raise ValueError(f"PNG: unknown row filter {kind}")
    return out.astype(np.uint8)


def decode_png(data: bytes) -> np.ndarray:
    """A PNG as (H, W) for one channel or (H, W, C), uint8 or uint16, channels in the file's order
    (RGB, not OpenCV's BGR). Palette and interlaced files are not produced by murk and refused."""
    if not data.startswith(_PNG_SIGNATURE):
        raise ValueError("PNG: no PNG signature")
    pos, header, idat = len(_PNG_SIGNATURE), None, []
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    if header is None:
        raise ValueError("PNG: no IHDR chunk")
    width, height, depth, colour, _, _, interlace = header
    if colour not in _PNG_CHANNELS or depth not in (8, 16) or interlace:
        raise ValueError(f"PNG: colour type {colour}, depth {depth}, interlace {interlace} not supported")
    channels = _PNG_CHANNELS[colour]
    bpp = channels * depth // 8
    stride = width * bpp
    raw = np.frombuffer(zlib.decompress(b"".join(idat)), dtype=np.uint8)
    if raw.size != height * (stride + 1):
        raise ValueError(f"PNG: {raw.size} bytes of pixel data for {width}x{height}x{channels} at {depth} bits")
    rows = raw.reshape(height, stride + 1)
    out = np.empty((height, stride), dtype=np.uint8)
    prior = np.zeros(stride, dtype=np.uint8)
    for y in range(height):
        prior = out[y] = _unfilter_row(int(rows[y, 0]), rows[y, 1:], prior, bpp)
    pixels = out.view(">u2").astype(np.uint16) if depth == 16 else out
    pixels = pixels.reshape(height, width, channels)
    return pixels[:, :, 0] if channels == 1 else pixels


# OpenEXR pixel types: UINT, HALF, FLOAT (little-endian).
_EXR_TYPES = {0: np.dtype("<u4"), 1: np.dtype("<f2"), 2: np.dtype("<f4")}
_EXR_COMPRESSION = {0: "NONE", 1: "RLE", 2: "ZIPS", 3: "ZIP", 4: "PIZ", 5: "PXR24", 6: "B44", 7: "B44A",
                    8: "DWAA", 9: "DWAB"}
_EXR_LINES_PER_BLOCK = {0: 1, 1: 1, 2: 1, 3: 16}


def _exr_attributes(data: bytes) -> Tuple[dict, int]:
    attrs, pos = {}, 8
    while data[pos] != 0:
        end = data.index(b"\0", pos)
        name = data[pos:end].decode()
        end2 = data.index(b"\0", end + 1)
        kind = data[end + 1:end2].decode()
        size = struct.unpack("<i", data[end2 + 1:end2 + 5])[0]
        attrs[name] = (kind, data[end2 + 5:end2 + 5 + size])
        pos = end2 + 5 + size
    return attrs, pos + 1


def _exr_channels(value: bytes) -> List[Tuple[str, int]]:
    out, pos = [], 0
    while value[pos] != 0:
        end = value.index(b"\0", pos)
        name = value[pos:end].decode()
        pixel_type, _, xs, ys = struct.unpack("<iB3xii", value[end + 1:end + 17])
        if (xs, ys) != (1, 1):
            raise ValueError(f"EXR: channel {name} is subsampled ({xs}x{ys})")
        out.append((name, pixel_type))
        pos = end + 17
    return out


def _exr_rle(data: bytes) -> bytes:
    out, i = bytearray(), 0
    while i < len(data):
        count = struct.unpack("b", data[i:i + 1])[0]
        if count < 0:  # -count literal bytes
            out += data[i + 1:i + 1 - count]
            i += 1 - count
        else:  # the next byte count + 1 times
            out += data[i + 1:i + 2] * (count + 1)
            i += 2
    return bytes(out)


def _exr_unpredict(data: bytes) -> bytes:
    """ZIP and RLE store byte differences (+128) of the two halves of each block, interleaved."""
    d = np.frombuffer(data, dtype=np.uint8).astype(np.int64) - 128
    if d.size:
        d[0] += 128  # the first byte is stored as it is; each next one as its difference + 128
    t = (np.cumsum(d) % 256).astype(np.uint8)
    half = (t.size + 1) // 2
    out = np.empty(t.size, dtype=np.uint8)
    out[0::2] = t[:half]
    out[1::2] = t[half:]
    return out.tobytes()


def decode_exr(data: bytes) -> Tuple[np.ndarray, List[str]]:
    """A scanline OpenEXR file as ((H, W, C) float32, channel names in the file's order, which is
    alphabetical)."""
    if data[:4] != b"\x76\x2f\x31\x01":
        raise ValueError("EXR: no OpenEXR magic number")
    version = struct.unpack("<I", data[4:8])[0]
    if version & 0x1200:  # tiled (0x200) or multi-part (0x1000)
        raise ValueError("EXR: tiled and multi-part files are not supported")
    attrs, pos = _exr_attributes(data)
    channels = _exr_channels(attrs["channels"][1])
    compression = attrs["compression"][1][0]
    if compression not in _EXR_LINES_PER_BLOCK:
        raise ValueError(f"EXR: {_EXR_COMPRESSION.get(compression, compression)} compression is not supported")
    x0, y0, x1, y1 = struct.unpack("<iiii", attrs["dataWindow"][1])
    width, height = x1 - x0 + 1, y1 - y0 + 1
    lines = _EXR_LINES_PER_BLOCK[compression]
    blocks = (height + lines - 1) // lines
    offsets = struct.unpack(f"<{blocks}Q", data[pos:pos + 8 * blocks])
    image = np.empty((height, width, len(channels)), dtype=np.float32)
    row_bytes = [width * _EXR_TYPES[t].itemsize for _, t in channels]
    for offset in offsets:
        y, size = struct.unpack("<ii", data[offset:offset + 8])
        block = data[offset + 8:offset + 8 + size]
        n = min(lines, y1 + 1 - y)
        expected = n * sum(row_bytes)
        if size < expected:  # stored raw when compressing did not make it smaller
            block = _exr_unpredict(zlib.decompress(block) if compression in (2, 3) else _exr_rle(block))
        if len(block) != expected:
            raise ValueError(f"EXR: block at line {y} has {len(block)} bytes, expected {expected}")
        at = 0
        for line in range(n):
            for c, (_, pixel_type) in enumerate(channels):
                image[y - y0 + line, :, c] = np.frombuffer(block, _EXR_TYPES[pixel_type], width, at)
                at += row_bytes[c]
    return image, [name for name, _ in channels]


def reorder_channels(image: np.ndarray, names: List[str], wanted: Sequence[str]) -> Tuple[np.ndarray, List[str]]:
    """The channels in `wanted`'s order (the server's channel_names: bands by wavelength) when the
    names are the same set; unchanged otherwise."""
    if not wanted or sorted(wanted) != sorted(names) or list(wanted) == names:
        return image, names
    index = [names.index(n) for n in wanted]
    return image[:, :, index], list(wanted)


def decode_raw(data: bytes, width: int, height: int, channels: int) -> np.ndarray:
    """Linear float32 sensor values, little-endian, interleaved: (H, W) or (H, W, C)."""
    expected = width * height * channels * 4
    if len(data) != expected:
        raise ValueError(f"raw image: {len(data)} bytes for {width}x{height}x{channels} float32 ({expected})")
    a = np.frombuffer(data, dtype="<f4").astype(np.float32).reshape(height, width, channels)
    return a[:, :, 0] if channels == 1 else a
