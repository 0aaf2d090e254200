"""murk_client's PNG and OpenEXR decoders against OpenCV's (libpng, OpenEXR) on images OpenCV
writes with every filter, depth, channel count, pixel type and compression murk_client reads."""

import os
import struct
import unittest
import zlib

os.environ.setdefault("OPENCV_IO_ENABLE_OPENEXR", "1")  # OpenCV reads and writes EXR only when asked
import cv2  # noqa: E402
import numpy as np  # noqa: E402

from murk_client import codecs  # noqa: E402


def smooth_and_noisy(shape, dtype, seed):
    """Half noise, half ramps: libpng's adaptive filtering picks different filters for each."""
    rng = np.random.default_rng(seed)
    top = np.iinfo(dtype).max
    a = rng.integers(0, top, shape, endpoint=True).astype(dtype)
    y, x = np.mgrid[0:shape[0], 0:shape[1]]
    ramp = ((x * 7 + y * 3) * (top // 200)) % top
    a[shape[0] // 2:] = (ramp[shape[0] // 2:].reshape(-1, shape[1], *([1] * (len(shape) - 2)))).astype(dtype)
    return a


def png_with_filter(image, kind):
    """An RGB PNG with every row filtered by `kind` (0 none, 1 sub, 2 up, 3 average, 4 Paeth)."""
    h, w, c = image.shape
    depth = image.dtype.itemsize * 8
    raw = image.astype(">u2").view(np.uint8) if depth == 16 else image
    rows = raw.reshape(h, -1).astype(np.int32)
    bpp = c * depth // 8
    left = np.zeros_like(rows)
    left[:, bpp:] = rows[:, :-bpp]
    up = np.zeros_like(rows)
    up[1:] = rows[:-1]
    upleft = np.zeros_like(rows)
    upleft[1:, bpp:] = rows[:-1, :-bpp]
    p = left + up - upleft
    pa, pb, pc = abs(p - left), abs(p - up), abs(p - upleft)
    paeth = np.where((pa <= pb) & (pa <= pc), left, np.where(pb <= pc, up, upleft))
    pred = [0, left, up, (left + up) // 2, paeth][kind]
    filtered = ((rows - pred) % 256).astype(np.uint8)
    body = np.hstack([np.full((h, 1), kind, np.uint8), filtered]).tobytes()

    def chunk(name, data):
        return struct.pack(">I", len(data)) + name + data + struct.pack(">I", zlib.crc32(name + data))

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(body)) + chunk(b"IEND", b""))


class Png(unittest.TestCase):
    def test_every_depth_and_channel_count_decodes_as_opencv_does(self):
        for dtype in (np.uint8, np.uint16):
            for channels in (1, 3, 4):
                shape = (23, 19) if channels == 1 else (23, 19, channels)
                image = smooth_and_noisy(shape, dtype, seed=channels)
                ok, png = cv2.imencode(".png", image)
                self.assertTrue(ok)
                got = codecs.decode_png(png.tobytes())
                # OpenCV hands colour back as BGR(A); murk_client keeps the file's RGB(A).
                want = cv2.imdecode(png, cv2.IMREAD_UNCHANGED)
                if channels >= 3:
                    want = want[:, :, [2, 1, 0, 3][:channels]]
                self.assertEqual(got.dtype, dtype)
                np.testing.assert_array_equal(got, want, err_msg=f"{dtype.__name__} x{channels}")

    def test_every_row_filter_decodes(self):
        # OpenCV's libpng settings write only the "sub" filter (murk's too): the other four are
        # written here, each predictor computed from the known bytes as the PNG standard defines it.
        for dtype in (np.uint8, np.uint16):
            image = smooth_and_noisy((9, 7, 3), dtype, seed=5)
            for kind in range(5):
                got = codecs.decode_png(png_with_filter(image, kind))
                np.testing.assert_array_equal(got, image, err_msg=f"{dtype.__name__}, filter {kind}")

    def test_refuses_what_is_not_png(self):
        with self.assertRaises(ValueError):
            codecs.decode_png(b"GIF89a")


class Exr(unittest.TestCase):
    def test_every_compression_and_pixel_type_decodes_as_opencv_does(self):
        y, x = np.mgrid[0:37, 0:53]
        image = np.dstack([np.sin(x / 7.0) + y / 40, np.cos(y / 5.0), x * y / 100.0]).astype(np.float32)
        for kind, name in ((cv2.IMWRITE_EXR_TYPE_FLOAT, "float"), (cv2.IMWRITE_EXR_TYPE_HALF, "half")):
            for compression in range(4):  # NONE, RLE, ZIPS, ZIP
                ok, exr = cv2.imencode(".exr", image, [cv2.IMWRITE_EXR_COMPRESSION, compression,
                                                       cv2.IMWRITE_EXR_TYPE, kind])
                self.assertTrue(ok)
                got, names = codecs.decode_exr(exr.tobytes())
                self.assertEqual(names, ["B", "G", "R"], "the file's (alphabetical) order")
                self.assertEqual(got.dtype, np.float32)
                np.testing.assert_array_equal(got, cv2.imdecode(exr, cv2.IMREAD_UNCHANGED),
                                              err_msg=f"{name}, compression {compression}")

    def test_channels_follow_the_order_asked_for(self):
        image = np.arange(2 * 3 * 3, dtype=np.float32).reshape(2, 3, 3)
        out, names = codecs.reorder_channels(image, ["B", "G", "R"], ["R", "G", "B"])
        self.assertEqual(names, ["R", "G", "B"])
        np.testing.assert_array_equal(out, image[:, :, ::-1])
        same, kept = codecs.reorder_channels(image, ["B", "G", "R"], ["X"])
        self.assertIs(same, image, "a different set of names leaves the file's order")


class Raw(unittest.TestCase):
    def test_little_endian_float32_interleaved(self):
        a = np.arange(4 * 5 * 3, dtype="<f4").reshape(4, 5, 3)
        np.testing.assert_array_equal(codecs.decode_raw(a.tobytes(), 5, 4, 3), a)
        self.assertEqual(codecs.decode_raw(a[:, :, 0].copy().tobytes(), 5, 4, 1).shape, (4, 5))
        with self.assertRaises(ValueError):
            codecs.decode_raw(a.tobytes(), 5, 4, 1)


if __name__ == "__main__":
    unittest.main()
