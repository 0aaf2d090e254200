"""Shared pieces of the fault campaign (bench/faults/run_faults.py): a murk-server process that
can be killed at any moment, an independent check of volume files (docs/volume-format.md), a copy
of the catalogue as it stood at a kill, and the small scenes and renders the campaign uses."""

import hashlib
import os
import shutil
import sqlite3
import struct
import subprocess
import tempfile
import threading
import time

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DEFAULT_SERVER = os.path.join(REPO, "build", "release", "server", "murk-server")

# The catalogue's state column (server/store/catalogue.h: VolumeState).
STATES = {1: "queued", 2: "solving", 3: "solved", 4: "failed", 5: "cancelled"}


class Server:
    """One murk-server process on a port it picks, niced, with its log in `log_path`.

    start() returns once the server prints its port (recovery of the store is done by then), or
    at once with wait=False, for kills during start-up."""

    def __init__(self, binary, data_dir, log_path, flags=(), env=None, quiet=True):
        self.binary, self.data_dir, self.log_path = binary, data_dir, log_path
        self.flags, self.env, self.quiet = list(flags), env, quiet
        self.process = None
        self.port = None
        self.ready = threading.Event()
        self.started_at = None
        self.startup_s = None

    def start(self, wait=True, timeout=120.0):
        args = ["nice", "-n", "10", self.binary, "--address", "127.0.0.1:0", "--data-dir", self.data_dir,
                *(["--quiet"] if self.quiet else []), *self.flags]
        self.ready.clear()
        self.port = None
        os.makedirs(os.path.dirname(self.log_path), exist_ok=True)
        log = open(self.log_path, "a")
        self.started_at = time.monotonic()
        # nice execs the server, so the child's pid is the server's.
        self.process = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=log, text=True,
                                        env=dict(os.environ, **(self.env or {})))
        log.close()
        threading.Thread(target=self._read, args=(self.process,), daemon=True).start()
        if wait:
            if not self.ready.wait(timeout) or self.port is None:
                self.kill()
                raise RuntimeError(f"murk-server did not start; see {self.log_path}")
        return self

    def _read(self, process):
        for line in process.stdout:
            if line.startswith("murk-server listening on port ") and process is self.process:
                self.port = int(line.split()[-1])
                self.startup_s = time.monotonic() - self.started_at
                self.ready.set()
        if process is self.process:
            self.ready.set()  # exited

    @property
    def address(self):
        return f"127.0.0.1:{self.port}"

    @property
    def pid(self):
        return self.process.pid

    def alive(self):
        return self.process is not None and self.process.poll() is None

    def kill(self):
        """SIGKILL, and reap it. Returns True when it was still running (a real kill)."""
        if self.process is None:
            return False
        was_alive = self.process.poll() is None
        if was_alive:
            self.process.kill()
        self.process.wait()
        return was_alive

    def terminate(self, timeout=30.0):
        """SIGTERM, a graceful stop; returns the exit status."""
        if self.process.poll() is None:
            self.process.terminate()
        try:
            return self.process.wait(timeout)
        except subprocess.TimeoutExpired:
            self.kill()
            return None

    def rss_kib(self):
        """VmRSS from /proc/PID/status, in KiB (None once it has exited)."""
        try:
            with open(f"/proc/{self.pid}/status") as f:
                for line in f:
                    if line.startswith("VmRSS:"):
                        return int(line.split()[1])
        except OSError:
            return None
        return None


# Volume files (docs/volume-format.md): magic, u32 version, u64 payload size N, N bytes, u64
# FNV-1a 64 of the payload (the standard offset basis and prime, as core/base/hash.cpp).
FNV_OFFSET, FNV_PRIME, MASK64 = 0xcbf29ce484222325, 0x100000001B3, (1 << 64) - 1


def fnv1a64(data: bytes) -> int:
    h = FNV_OFFSET
    for b in data:
        h = ((h ^ b) * FNV_PRIME) & MASK64
    return h


def check_volume_file(path, full=False):
    """None when the file is whole, else why not. The frame (magic, version, sizes) is always
    checked; `full` also recomputes the payload's checksum (slow in Python: ~0.2 s per MB)."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        return f"unreadable: {e.strerror}"
    if len(data) < 28 or data[:8] != b"MURKVOL1":
        return "no volume header"
    version, n = struct.unpack_from("<IQ", data, 8)
    if len(data) != 20 + n + 8:
        return f"size {len(data)} bytes, header says {20 + n + 8}"
    if full:
        stored, = struct.unpack_from("<Q", data, 20 + n)
        if fnv1a64(memoryview(data)[20:20 + n]) != stored:
            return "checksum mismatch"
    return None


def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def catalogue_snapshot(data_dir):
    """The catalogue's rows as they stand on disk now ({volumes/id: {state, resumed, error}}), read from a copy
    of the database and its WAL, so that reading it changes nothing the next server sees."""
    tmp = tempfile.mkdtemp(prefix="murk-faults-cat-")
    try:
        for suffix in ("", "-wal", "-shm"):
            src = os.path.join(data_dir, "catalogue.sqlite" + suffix)
            if os.path.exists(src):
                shutil.copy(src, os.path.join(tmp, "catalogue.sqlite" + suffix))
        if not os.path.exists(os.path.join(tmp, "catalogue.sqlite")):
            return {}
        db = sqlite3.connect(os.path.join(tmp, "catalogue.sqlite"))
        try:
            rows = db.execute("SELECT id, state, resumed, error FROM volumes").fetchall()
        finally:
            db.close()
        return {"volumes/" + i: {"state": STATES.get(s, f"?{s}"), "resumed": bool(r), "error": e or ""} for i, s, r, e in rows}
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def volume_files(data_dir):
    """{name: size} of the files in the store's volumes/ folder."""
    d = os.path.join(data_dir, "volumes")
    try:
        return {e.name: e.stat().st_size for e in os.scandir(d)}
    except FileNotFoundError:
        return {}


# The campaign's scenes: tests/data/small_coastal.yaml, each variant with its own lamp power (so
# its own content id) and one of a few grids (so solves and files of a few sizes).
def scene_variants(grids):
    with open(os.path.join(REPO, "tests", "data", "small_coastal.yaml")) as f:
        base = f.read()
    assert "power_w: 50" in base and "grid: [8, 8, 6]" in base, "tests/data/small_coastal.yaml changed"
    out = []
    for i, grid in enumerate(grids):
        text = base.replace("power_w: 50", f"power_w: {50 + 5 * i}")
        text = text.replace("grid: [8, 8, 6]", "grid: [" + ", ".join(str(g) for g in grid) + "]")
        out.append({"index": i, "grid": list(grid), "yaml": f"name: faults-{i}\n" + text})
    return out


def served_volume(mc, binary, work, flags, quiet=True):
    """A server on a new store in `work` with `flags`, and one solved volume on it (the first
    scene variant, 16x16x12): (server, client, volume). The caller kills the server."""
    os.makedirs(work, exist_ok=True)
    server = Server(binary, os.path.join(work, "store"), os.path.join(work, "server.log"), flags, quiet=quiet)
    server.start()
    try:
        client = mc.Client(server.address, retries=0)
        volume = client.wait_solved(client.create_volume(scene_variants([(16, 16, 12)])[0]["yaml"]))
    except BaseException:
        server.kill()
        raise
    return server, client, volume


def render_yaml(width, height, frame_rate, speed=1.0):
    """A straight pass over the small scene (as tests/data/small_pass.render.yaml), 2 m long."""
    return (f"camera: {{width: {width}, height: {height}, fov_deg: 70, tilt_deg: 90}}\n"
            f"trajectory:\n  frame_rate: {frame_rate}\n"
            f"  generator: {{type: straight_pass, from: [-1, 0], to: [1, 0], altitude: 1.5, speed: {speed}}}\n")


def frame_hash(frame):
    return hashlib.sha256(frame.message.image.data).hexdigest()


def wait_until(predicate, timeout, interval=0.02):
    """Polls until predicate() is truthy (returning it) or `timeout` seconds pass (None)."""
    end = time.monotonic() + timeout
    while True:
        value = predicate()
        if value:
            return value
        if time.monotonic() >= end:
            return None
        time.sleep(interval)
