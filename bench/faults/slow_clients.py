"""Slow and vanishing clients beside a fast one, on one solved volume, with the server's RSS
(/proc/PID/status) and its stats sampled every half second.

  baseline  (1/4 of the run)  the fast client F alone: its frame rate
  faults    (1/2)             F again, with S reading one frame a second and V, a separate
                              process that reads a few frames and is then SIGKILLed (its
                              connection vanishes mid-stream)
  slow only (1/4)             F done; S goes on: the server renders about as fast as S reads

Checked: V's stream slot is freed (active_streams drops) and with it its rendering; in the last
phase frames_rendered grows with S's reading, not with the renderer's speed (the render of a slow
stream waits for its reader); F keeps its rate; memory stays bounded. Frames are read as raw
messages (no PNG decoding in Python, which would slow the readers, not the server)."""

import os
import signal
import subprocess
import sys
import threading
import time

from faults_common import render_yaml, served_volume, wait_until

VANISH_AFTER = 5  # frames V reads before it is killed

_VANISHING = r"""
import os, signal, sys
sys.path.insert(0, sys.argv[1])
from murk_client import Client
from murk_client._proto import render_service_pb2
c = Client(sys.argv[2], retries=0)
req = render_service_pb2.RenderTrajectoryRequest(name=sys.argv[3], render_yaml=sys.argv[4])
for i, _ in enumerate(c._renders.RenderTrajectory(req, timeout=600, metadata=(("x-request-id", "vanishing"),))):
    if i + 1 >= int(sys.argv[5]):
        print("read", i + 1, flush=True)
        os.kill(os.getpid(), signal.SIGKILL)
"""


class Reader(threading.Thread):
    """Reads one stream's raw messages, `period` seconds apart (0: as fast as they come)."""

    def __init__(self, stub, request, period, until, name):
        super().__init__(daemon=True)
        self.stub, self.request, self.period, self.until, self.name = stub, request, period, until, name
        self.times, self.indices, self.error = [], [], None
        self.call = None

    def run(self):
        self.call = self.stub.RenderTrajectory(self.request, timeout=600,
                                                     metadata=(("x-request-id", self.name),))
        try:
            for msg in self.call:
                self.times.append(time.monotonic())
                self.indices.append(msg.frame.index)
                if time.monotonic() >= self.until:
                    break
                if self.period:
                    time.sleep(self.period)
        except Exception as e:  # a cancelled call ends here too
            self.error = str(e)
        finally:
            self.call.cancel()

    def rate(self, t0, t1):
        n = sum(1 for t in self.times if t0 <= t < t1)
        return n / (t1 - t0) if t1 > t0 else 0.0

    def in_order(self):
        return self.indices == list(range(self.indices[0], self.indices[0] + len(self.indices))) if self.indices \
            else True


def run(mc, binary, work, seconds, log):
    import grpc
    from murk_client._proto import render_service_pb2, render_service_pb2_grpc

    out = {"problems": []}
    problems = out["problems"]
    server, c, vol = served_volume(mc, binary, work, ["--solve-threads", "1", "--render-threads", "1"], quiet=False)
    samples = []
    stop = threading.Event()
    try:
        # A long pass: 160x120 frames, far more than any phase reads.
        render = render_yaml(160, 120, 30, speed=0.01)
        req = render_service_pb2.RenderTrajectoryRequest(name=vol.name, render_yaml=render)
        out["frame_bytes"] = len(c.render_frame(vol, render).message.image.data)

        def stub(options=()):
            # Each reader on its own channel (its own HTTP/2 connection), as separate clients are.
            return render_service_pb2_grpc.RenderServiceStub(grpc.insecure_channel(server.address, list(options)))

        t0 = time.monotonic()

        def sample():
            while not stop.is_set():
                try:
                    st = c.stats()
                except mc.MurkError:
                    st = {}
                samples.append({"t": round(time.monotonic() - t0, 2), "rss_kib": server.rss_kib(),
                                "client_rss_kib": _self_rss_kib(),
                                "frames_rendered": st.get("frames_rendered"),
                                "active_streams": st.get("active_streams")})
                stop.wait(0.5)

        sampler = threading.Thread(target=sample, daemon=True)
        sampler.start()
        q = seconds / 4
        # Baseline: F alone.
        f0 = Reader(stub(), req, 0, t0 + q, "fast-alone")
        f0.start()
        f0.join()
        t1 = time.monotonic()
        # Faults: F, S and V.
        slow = Reader(stub(), req, 1.0, t1 + 3 * q, "slow")
        slow.start()
        # The same with gRPC's BDP probing off: the HTTP/2 window stays at its initial 64 KiB.
        slow_small = Reader(stub([("grpc.http2.bdp_probe", 0)]), req, 1.0, t1 + 3 * q, "slow-64k-window")
        slow_small.start()
        vanish = subprocess.Popen([sys.executable, "-c", _VANISHING, _client_path(mc),
                                   server.address, vol.name, render, str(VANISH_AFTER)],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        f1 = Reader(stub(), req, 0, t1 + 2 * q, "fast")
        f1.start()
        v_out, v_err = vanish.communicate(timeout=120)
        t_vanished = time.monotonic()
        out["vanishing_client"] = {"exit": vanish.returncode, "said": v_out.strip()}
        if vanish.returncode != -signal.SIGKILL:
            problems.append(f"the vanishing client did not die as planned: {vanish.returncode} {v_err[-500:]}")
        f1.join()
        t2 = time.monotonic()
        # Slow only: S goes on alone.
        slow.join()
        slow_small.join()
        t3 = time.monotonic()
        stop.set()
        sampler.join()

        def rendered_at(t):
            s = min(samples, key=lambda s: abs(s["t"] - (t - t0)))
            return s["frames_rendered"]

        # V's slot: active streams, counted from the samples after its death, must fall to F and
        # the two slow readers.
        freed = [s for s in samples if s["t"] >= t_vanished - t0 and s["active_streams"] is not None
                 and s["active_streams"] <= 3]
        out["vanished_slot_freed_after_s"] = round(freed[0]["t"] - (t_vanished - t0), 2) if freed else None
        if not freed:
            problems.append("the vanished client's stream was never freed")
        out["fast_fps_alone"] = round(f0.rate(t0 + 1, t1), 2)  # the first second holds the start-up
        out["fast_fps_with_faults"] = round(f1.rate(t1 + 1, t2), 2)
        out["fast_rate_kept"] = round(out["fast_fps_with_faults"] / out["fast_fps_alone"], 3) \
            if out["fast_fps_alone"] else None
        out["slow_fps"] = round(slow.rate(t1, t3), 2)
        # With S alone, the server renders what S reads and a bounded few ahead.
        lo, hi = t2 + 1, t3
        s_read = sum(1 for r in (slow, slow_small) for t in r.times if lo <= t < hi)
        r_lo, r_hi = rendered_at(lo), rendered_at(hi)
        out["slow_only_seconds"] = round(hi - lo, 1)
        out["slow_only_frames_read"] = s_read
        out["slow_only_frames_rendered"] = (r_hi - r_lo) if r_lo is not None and r_hi is not None else None
        out["frames_rendered_total"] = samples[-1]["frames_rendered"] if samples else None
        out["frames_read_total"] = len(f0.times) + len(f1.times) + len(slow.times) + len(slow_small.times) + \
            VANISH_AFTER
        for name, r in (("fast alone", f0), ("fast", f1), ("slow", slow), ("slow-64k-window", slow_small)):
            if not r.in_order():
                problems.append(f"{name}: frames out of order or missing: {r.indices[:20]}...")
            if r.error and "CANCELLED" not in r.error.upper():
                problems.append(f"{name}: {r.error[:300]}")
        # Every call has ended (and written its log line) once no stream is active.
        wait_until(lambda: c.stats()["active_streams"] == 0, 30)
        # Per stream, from the server's request log: frames handed to gRPC. The renderer runs at
        # most the two-frame queue and one frame in progress ahead of that.
        read = {"fast-alone": len(f0.times), "fast": len(f1.times), "slow": len(slow.times),
                "slow-64k-window": len(slow_small.times), "vanishing": VANISH_AFTER}
        sent = _frames_sent(server.log_path)
        out["streams"] = {k: {"read": read[k], "sent": sent.get(k, {}).get("frames_sent"),
                              "code": sent.get(k, {}).get("code")} for k in read}
        for k, v in out["streams"].items():
            if v["sent"] is None:
                problems.append(f"{k}: no request log line")
        rss = [s["rss_kib"] for s in samples if s["rss_kib"]]
        out["rss_mib"] = {"start": round(rss[0] / 1024, 1), "peak": round(max(rss) / 1024, 1),
                          "end": round(rss[-1] / 1024, 1)} if rss else None
        crss = [s["client_rss_kib"] for s in samples if s["client_rss_kib"]]
        out["client_rss_mib"] = {"start": round(crss[0] / 1024, 1), "peak": round(max(crss) / 1024, 1),
                                 "end": round(crss[-1] / 1024, 1)} if crss else None
        out["rss"] = samples
        if out["slow_only_frames_rendered"] is not None and out["slow_only_frames_rendered"] > s_read + 5:
            problems.append(f"with only the slow client, {out['slow_only_frames_rendered']} frames were rendered "
                            f"for {s_read} read")
        if out["fast_rate_kept"] is not None and out["fast_rate_kept"] < 0.7:
            problems.append(f"the fast stream fell to {out['fast_rate_kept']:.0%} of its rate beside the faults")
        wait_until(lambda: c.stats()["active_streams"] == 0, 30)
        out["active_streams_at_end"] = c.stats()["active_streams"]
    finally:
        stop.set()
        server.kill()
    return out


def _client_path(mc):
    return os.path.dirname(os.path.dirname(os.path.abspath(mc.__file__)))


def _frames_sent(log_path):
    """{request_id: the RenderTrajectory log line} from the server's JSON log."""
    import json
    out = {}
    with open(log_path) as f:
        for line in f:
            try:
                e = json.loads(line)
            except ValueError:
                continue
            if e.get("method") == "RenderTrajectory":
                out[e.get("request_id")] = e
    return out


def _self_rss_kib():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return None
