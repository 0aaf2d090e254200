"""Soak: STREAMS concurrent frame streams on one solved volume for a fixed time, beside a churn of
creates, solves, renders and deletes of other volumes, with the server's RSS sampled every second.

Each reader streams a 2 m straight pass (frames of 160 x 120) from start to end and starts again,
for the whole run. Checked for every pass: its frames arrive with the indices 0 .. frames-1 in
order, none missing, none repeated (lost or reordered: must be 0), and every frame of an index has
the bytes the first pass of that index had (rendering is deterministic, so a differing frame is a
corrupt one). Reported: frames read, passes, the p99 and largest gap between two frames of one
pass, the churn's counts, and RSS at the start, at its peak and at the end with its trend (a
least-squares slope over the second half of the run, when caches have filled)."""

import hashlib
import threading
import time

from faults_common import render_yaml, scene_variants, served_volume, wait_until

STREAMS = 8


class PassReader(threading.Thread):
    """Streams whole passes on its own channel until `until`; a pass cut by the end of the run is
    not judged."""

    def __init__(self, mc, grpc, address, request, until, name, hashes, lock):
        super().__init__(daemon=True)
        self.mc, self.grpc, self.address, self.request, self.until, self.name = mc, grpc, address, request, until, name
        self.hashes, self.lock = hashes, lock
        self.frames = 0
        self.passes = 0
        self.gaps = []
        self.lost = self.reordered = self.corrupt = 0
        self.problems = []

    def run(self):
        # A client of its own: its own channel, as separate vehicles would have. Raw messages, so
        # the reader does not decode PNGs.
        renders = self.mc.Client(self.address, retries=0)._renders
        while time.monotonic() < self.until:
            call = renders.RenderTrajectory(self.request, timeout=600, metadata=(("x-request-id", self.name),))
            indices, last, total, cut = [], None, None, False
            try:
                for msg in call:
                    now = time.monotonic()
                    if last is not None:
                        self.gaps.append(now - last)
                    last = now
                    f = msg.frame
                    total = f.frames
                    indices.append(f.index)
                    self.frames += 1
                    self._check_bytes(f.index, hashlib.sha256(f.image.data).digest())
                    if now >= self.until:
                        cut = True
                        break
            except self.grpc.RpcError as e:
                self.problems.append(f"{self.name}: pass {self.passes + 1} failed: {e.code()} {e.details()}")
                return
            finally:
                call.cancel()
            if cut:
                return
            self.passes += 1
            if indices != list(range(total or 0)):
                missing = len(set(range(total or 0)) - set(indices))
                self.lost += missing
                self.reordered += indices != sorted(indices)
                self.problems.append(f"{self.name}: pass {self.passes}: {len(indices)} frames of {total}, "
                                     f"{missing} missing, in order: {indices == sorted(indices)}")

    def _check_bytes(self, index, digest):
        with self.lock:
            first = self.hashes.setdefault(index, digest)
        if first != digest:
            self.corrupt += 1
            self.problems.append(f"{self.name}: frame {index} differs from its first rendering")


class Churn(threading.Thread):
    """Creates a small volume (a new lamp power each time, so a new content id), waits for its
    solve, renders one frame of it and deletes it, until `until`."""

    def __init__(self, mc, address, until):
        super().__init__(daemon=True)
        self.mc, self.address, self.until = mc, address, until
        self.created = self.solved = self.rendered = self.deleted = 0
        self.problems = []

    def run(self):
        c = self.mc.Client(self.address, retries=0)
        base = scene_variants([(8, 8, 6)])[0]["yaml"]
        render = render_yaml(64, 48, 5)
        i = 0
        while time.monotonic() < self.until:
            i += 1
            text = base.replace("power_w: 50", f"power_w: {1000 + i}")
            try:
                v = c.create_volume(text)
                self.created += 1
                v = c.wait_solved(v, timeout=300)
                self.solved += 1
                c.render_frame(v, render)
                self.rendered += 1
                c.delete_volume(v)
                self.deleted += 1
            except self.mc.MurkError as e:
                self.problems.append(f"churn {i}: {e}")
                return


def slope_mib_per_min(samples):
    """Least-squares slope of RSS (MiB) against time (min)."""
    if len(samples) < 2:
        return None
    ts = [s["t"] / 60 for s in samples]
    ys = [s["rss_kib"] / 1024 for s in samples]
    mt, my = sum(ts) / len(ts), sum(ys) / len(ys)
    den = sum((t - mt) ** 2 for t in ts)
    return sum((t - mt) * (y - my) for t, y in zip(ts, ys)) / den if den else None


def percentile(xs, q):
    if not xs:
        return None
    s = sorted(xs)
    return s[min(len(s) - 1, int(round(q * (len(s) - 1))))]


def run(mc, binary, work, seconds, log):
    import grpc
    from murk_client._proto import render_service_pb2

    problems = []
    server, c, vol = served_volume(mc, binary, work, ["--solve-threads", "1", "--max-streams", str(STREAMS + 2)])
    samples = []
    stop = threading.Event()
    try:
        # A pass of 2 m at 0.2 m/s and 10 frames/s: 100 frames.
        req = render_service_pb2.RenderTrajectoryRequest(name=vol.name, render_yaml=render_yaml(160, 120, 10, 0.2))
        t0 = time.monotonic()
        until = t0 + seconds

        def sample():
            while not stop.is_set():
                rss = server.rss_kib()
                if rss:
                    samples.append({"t": round(time.monotonic() - t0, 1), "rss_kib": rss})
                stop.wait(1.0)

        sampler = threading.Thread(target=sample, daemon=True)
        sampler.start()
        hashes, lock = {}, threading.Lock()
        readers = [PassReader(mc, grpc, server.address, req, until, f"soak-{k}", hashes, lock) for k in range(STREAMS)]
        churn = Churn(mc, server.address, until)
        for r in readers:
            r.start()
        churn.start()
        for r in readers:
            r.join()
        churn.join()
        stop.set()
        sampler.join()
        for r in readers:
            problems += r.problems
        problems += churn.problems
        if not server.alive():
            problems.append("the server died during the soak")
        wait_until(lambda: c.stats()["active_streams"] == 0, 30)
        gaps = [g for r in readers for g in r.gaps]
        rss = [s["rss_kib"] / 1024 for s in samples]
        half = [s for s in samples if s["t"] >= seconds / 2]
        out = {
            "seconds": round(time.monotonic() - t0, 1), "streams": STREAMS,
            "frames_read": sum(r.frames for r in readers), "passes": sum(r.passes for r in readers),
            "distinct_frames": len(hashes),
            "frames_lost": sum(r.lost for r in readers),
            "passes_reordered": sum(r.reordered for r in readers),
            "frames_corrupt": sum(r.corrupt for r in readers),
            "streams_failed": sum(1 for r in readers if any("failed" in p for p in r.problems)),
            "frame_gap_s": {"median": percentile(gaps, 0.5), "p99": percentile(gaps, 0.99), "max": max(gaps, default=None)},
            "churn": {"created": churn.created, "solved": churn.solved, "rendered": churn.rendered,
                      "deleted": churn.deleted},
            "rss_mib": {"start": round(rss[0], 1), "peak": round(max(rss), 1), "end": round(rss[-1], 1),
                        "trend_second_half_mib_per_min": round(slope_mib_per_min(half) or 0.0, 3)} if rss else None,
            "rss_per_minute_mib": [round(s["rss_kib"] / 1024, 1) for s in samples if int(s["t"]) % 60 == 0],
            "active_streams_at_end": c.stats()["active_streams"],
        }
        for k in ("median", "p99", "max"):
            if out["frame_gap_s"][k] is not None:
                out["frame_gap_s"][k] = round(out["frame_gap_s"][k], 3)
        if out["passes"] < STREAMS:
            problems.append(f"only {out['passes']} passes completed")
        if churn.deleted == 0:
            problems.append("the churn never completed a create-solve-render-delete cycle")
        out["problems"] = problems
        log("soak: " + str({k: v for k, v in out.items() if k not in ("problems", "rss_per_minute_mib")}))
        return out
    finally:
        stop.set()
        server.kill()
