"""kill -9 campaign: a murk-server is killed at seeded random moments (mid-solve, mid-write,
mid-stream, during start-up, anywhere) with several volumes in flight, restarted, and checked.

What is counted, per kill (the catalogue is read from a copy of its files right after the kill):
- lost: a row the catalogue held at the kill (or a create the server had answered) that is gone
  after the restart;
- torn served: a frame, after the restart, that differs from a clean solve's frame of the same
  scene; beside it, torn on disk: a row that says solved whose file is not whole (header, size,
  the payload's FNV-1a checksum, recomputed here);
- not resumed: a row queued or solving at the kill that does not reach solved after the restart.
Streams cut by a kill are resumed from the next frame (first_frame) on the restarted server;
every frame must equal the clean run's and none may be missing or repeated."""

import os
import random
import threading
import time

from faults_common import (Server, catalogue_snapshot, check_volume_file, frame_hash, render_yaml, scene_variants,
                           sha256_file, volume_files, wait_until)

GRIDS = [(16, 16, 12), (20, 20, 15), (24, 24, 18), (16, 16, 12), (20, 20, 15), (24, 24, 18)]
KINDS = ["solve", "write", "stream", "startup", "random"]
SETTLE_S = 180.0


def _client(mc, server):
    # No retries: a call to a killed server fails at once instead of waiting for it.
    return mc.Client(server.address, deadline=20, stream_deadline=120, solve_timeout=SETTLE_S, retries=0)


def _variant_of(volume):
    return int(volume.scene_name.rsplit("-", 1)[1])


def make_references(mc, binary, work, variants, stream_render, frame_render):
    """A clean run: each variant solved once (its file checked in full), its frame 0 and every
    frame of the stream."""
    server = Server(binary, os.path.join(work, "reference"), os.path.join(work, "reference.log"),
                    ["--solve-threads", "1", "--render-threads", "1", "--max-concurrent-solves", "2"]).start()
    refs = {}
    try:
        c = _client(mc, server)
        vols = [c.create_volume(v["yaml"]) for v in variants]
        for v, vol in zip(variants, vols):
            vol = c.wait_solved(vol)
            path = os.path.join(server.data_dir, "volumes", vol.name.split("/")[1] + ".murkvol")
            bad = check_volume_file(path, full=True)
            if bad:
                raise RuntimeError(f"the clean solve of variant {v['index']} fails the file check: {bad}")
            refs[v["index"]] = {
                "id": vol.name, "file_bytes": os.path.getsize(path),
                "frame": frame_hash(c.render_frame(vol, frame_render)),
                "stream": [frame_hash(f) for f in c.render(vol, stream_render)],
            }
        c.close()
    finally:
        server.kill()
    return refs


class Campaign:
    def __init__(self, mc, binary, work, kills, seed, log):
        self.mc, self.binary, self.work, self.log = mc, binary, work, log
        self.rng = random.Random(seed)
        self.kills_wanted = kills
        self.variants = scene_variants(GRIDS)
        self.stream_render = render_yaml(96, 72, 10)  # 21 frames
        self.frame_render = render_yaml(48, 36, 1)
        self.store = os.path.join(work, "store")
        self.server = Server(binary, self.store, os.path.join(work, "campaign.log"),
                             ["--solve-threads", "1", "--render-threads", "1", "--max-concurrent-solves", "2"])
        self.refs = {}
        self.checked_sha = set()  # file hashes already checked in full
        self.acked_deletes = set()
        self.startup_times = []
        self.t = {k: 0 for k in ("kills", "kills_mid_solve", "kills_mid_write", "kills_mid_stream",
                                 "kills_during_startup", "restarts", "volumes_lost", "torn_served",
                                 "torn_on_disk", "not_resumed", "resumed", "adopted", "resurrected",
                                 "interrupted", "solved_checked", "frames_checked", "streams_cut",
                                 "stream_frames_lost", "stream_frames_repeated", "stream_frames_wrong",
                                 "tmp_left_after_restart", "ops_unanswered", "unexpected_states", "files_checked")}
        self.problems = []
        self.kinds = []
        self.in_flight = []  # rows queued or solving at each kill
        self.rounds = []

    def problem(self, text):
        self.problems.append(text)
        self.log(f"  PROBLEM: {text}")

    # --- the server ---------------------------------------------------------------------
    def restart(self):
        self.server.start()
        self.t["restarts"] += 1
        self.startup_times.append(self.server.startup_s)
        return _client(self.mc, self.server)

    def kill(self, stream_active=False):
        """Kills the server and returns the catalogue as it stood, classifying the moment."""
        starting = not self.server.ready.is_set()
        if not self.server.kill():
            self.problem("the server had exited before its kill")
        self.t["kills"] += 1
        rows = catalogue_snapshot(self.store)
        tmp = [n for n in volume_files(self.store) if n.endswith(".tmp")]
        self.in_flight.append(sum(1 for r in rows.values() if r["state"] in ("queued", "solving")))
        if starting:
            self.t["kills_during_startup"] += 1
        if any(r["state"] == "solving" for r in rows.values()):
            self.t["kills_mid_solve"] += 1
        if tmp:
            self.t["kills_mid_write"] += 1
        if stream_active:
            self.t["kills_mid_stream"] += 1
        return rows

    # --- one round ----------------------------------------------------------------------
    def ops_for_round(self, c):
        """Deletes three or four solved variants and creates them again (so their solves are in
        flight), and creates any variant the store lacks."""
        have = {_variant_of(v): v for v in c.list_volumes()}
        solved = sorted(i for i, v in have.items() if v.solved)
        redo = self.rng.sample(solved, min(len(solved), self.rng.randint(3, 4)))
        ops = []
        for i in redo:
            ops += [("delete", i), ("create", i)]
        ops += [("create", v["index"]) for v in self.variants if v["index"] not in have]
        return ops, set(solved) - set(redo)

    def run_ops(self, c, ops, acked, unanswered):
        for op, i in ops:
            time.sleep(self.rng.uniform(0, 0.05))
            name = self.refs[i]["id"]
            try:
                if op == "delete":
                    c.delete_volume(name)
                    self.acked_deletes.add(name)
                else:
                    c.create_volume(self.variants[i]["yaml"])
                    acked.add(name)
                    self.acked_deletes.discard(name)
            except self.mc.MurkError:
                unanswered.append((op, name))
                return  # the server is gone

    def round(self, c, kind):
        ops, steady = self.ops_for_round(c)
        acked, unanswered = set(), []
        worker = threading.Thread(target=self.run_ops, args=(c, ops, acked, unanswered))
        stream = None
        worker.start()
        if kind == "solve":
            ids = [self.refs[i]["id"] for op, i in ops if op == "create"]
            wait_until(lambda: any(self._state(c, n) == "solving" for n in ids), 30)
            time.sleep(self.rng.uniform(0, 0.25))
        elif kind == "write":
            wait_until(lambda: any(n.endswith(".tmp") for n in volume_files(self.store)), 30, interval=0.001)
            time.sleep(self.rng.uniform(0, 0.005))
        elif kind == "stream" and steady:
            stream = self.cut_stream(c, self.rng.choice(sorted(steady)))
        else:  # random, startup: anywhere in the round's first 1.5 s
            time.sleep(self.rng.uniform(0, 1.5))
        rows = self.kill(stream_active=stream is not None and stream["cut"])
        worker.join()
        c.close()
        self.t["ops_unanswered"] += len(unanswered)
        for name in acked:
            if name not in rows:
                self.t["volumes_lost"] += 1
                self.problem(f"{name}: its create was answered but the catalogue lacks it at the kill")
        if kind == "startup":
            rows = self.kill_during_startup(rows)
        c = self.restart()
        self.check_restart(c, rows)
        if stream is not None:
            self.resume_stream(c, stream)
        return c

    def kill_during_startup(self, before):
        est = sorted(self.startup_times)[len(self.startup_times) // 2] if self.startup_times else 0.5
        self.server.start(wait=False)
        time.sleep(self.rng.uniform(0, est))
        rows = self.kill()
        self.compare(before, {n: dict(r) for n, r in rows.items()}, "start-up kill")
        return rows

    def _state(self, c, name):
        try:
            return c.get_volume(name).state
        except self.mc.MurkError:
            return None

    # --- streams ------------------------------------------------------------------------
    def cut_stream(self, c, variant):
        """Streams a solved volume and returns after a random number of frames (the caller kills
        the server then); the frames so far are kept for the resume."""
        ref = self.refs[variant]
        cut_after = self.rng.randint(1, len(ref["stream"]) - 2)
        got = []
        stream = c.render(ref["id"], self.stream_render)
        for f in stream:
            got.append((f.index, frame_hash(f)))
            if len(got) >= cut_after:
                break
        # Not closed: the kill cuts it.
        return {"variant": variant, "got": got, "cut": len(got) < len(ref["stream"]), "call": stream}

    def resume_stream(self, c, s):
        ref = self.refs[s["variant"]]["stream"]
        self.t["streams_cut"] += 1
        got = list(s["got"])
        first = got[-1][0] + 1 if got else 0
        try:
            for f in c.render(self.refs[s["variant"]]["id"], self.stream_render, first_frame=first):
                got.append((f.index, frame_hash(f)))
        except self.mc.MurkError as e:
            self.problem(f"resumed stream failed: {e}")
        indices = [i for i, _ in got]
        self.t["stream_frames_repeated"] += len(indices) - len(set(indices))
        self.t["stream_frames_lost"] += len(set(range(len(ref))) - set(indices))
        self.t["stream_frames_wrong"] += sum(1 for i, h in got if i >= len(ref) or ref[i] != h)
        self.t["frames_checked"] += len(got)

    # --- checks -------------------------------------------------------------------------
    def compare(self, before, after, when):
        """Rows at one kill against the rows after the next start (or kill)."""
        for name, r in before.items():
            a = after.get(name)
            if a is None:
                self.t["volumes_lost"] += 1
                self.problem(f"{when}: {name} ({r['state']}) is gone")
                continue
            if r["state"] == "solved" and a["state"] != "solved":
                self.problem(f"{when}: {name} was solved and is now {a['state']} ({a['error']})")
                if a["state"] in ("queued", "solving"):
                    self.t["torn_on_disk"] += 1  # the start-up check refused its file
                else:
                    self.t["volumes_lost"] += 1
            elif r["state"] in ("queued", "solving"):
                if a["state"] in ("failed", "cancelled"):
                    self.t["not_resumed"] += 1
                    self.problem(f"{when}: {name} was {r['state']} and is now {a['state']}: {a['error']}")
                elif a["state"] in ("queued", "solving") and not a["resumed"] and when != "start-up kill":
                    self.problem(f"{when}: {name} was {r['state']}, is {a['state']} but not marked resumed")
            elif r["state"] in ("failed", "cancelled"):
                self.t["unexpected_states"] += 1
                self.problem(f"{when}: {name} is {r['state']}: {r['error']}")
        for name in after:
            if name in self.acked_deletes and name not in before:
                self.t["resurrected"] += 1
                self.problem(f"{when}: {name} was deleted and is back")

    def check_restart(self, c, rows):
        vols = {v.name: v for v in c.list_volumes()}
        after = {n: {"state": v.state, "resumed": v.resumed, "error": v.error} for n, v in vols.items()}
        self.compare(rows, after, f"restart {self.t['restarts']}")
        left = [n for n in volume_files(self.store) if n.endswith(".tmp")]
        self.t["tmp_left_after_restart"] += len(left)
        interrupted = [n for n, r in rows.items() if r["state"] in ("queued", "solving")]
        self.t["interrupted"] += len(interrupted)
        for n in interrupted:
            v = vols.get(n)
            if v is None:
                continue
            if v.state == "solved" and not v.resumed:
                self.t["adopted"] += 1  # its file was complete; only the row's update was lost
                continue
            try:
                v = c.wait_solved(n, timeout=SETTLE_S)
                self.t["resumed"] += 1
            except self.mc.MurkError as e:
                self.t["not_resumed"] += 1
                self.problem(f"{n} interrupted ({rows[n]['state']}) did not solve after the restart: {e}")
        # Settle whatever else is in flight (creates answered just before the kill).
        for n, v in vols.items():
            if n not in rows and not v.done:
                try:
                    c.wait_solved(n, timeout=SETTLE_S)
                except self.mc.MurkError as e:
                    self.t["not_resumed"] += 1
                    self.problem(f"{n} did not solve after the restart: {e}")
        for v in c.list_volumes():
            if v.solved:
                self.check_solved(c, v)

    def check_solved(self, c, v):
        i = _variant_of(v)
        ref = self.refs[i]
        self.t["solved_checked"] += 1
        path = os.path.join(self.store, "volumes", v.name.split("/")[1] + ".murkvol")
        if v.name != ref["id"]:
            self.problem(f"{v.name}: variant {i} has id {ref['id']} in the clean run")
        # Files are not byte-identical between solves (the report inside holds timings), so each
        # new file is checked in full once: header, size and the payload's checksum.
        sha = sha256_file(path) if os.path.exists(path) else None
        if sha not in self.checked_sha:
            bad = check_volume_file(path, full=True)
            self.t["files_checked"] += 1
            if bad:
                self.t["torn_on_disk"] += 1
                self.problem(f"{v.name} says solved but its file is not whole: {bad}")
            else:
                self.checked_sha.add(sha)
        try:
            h = frame_hash(c.render_frame(v.name, self.frame_render))
            self.t["frames_checked"] += 1
            if h != ref["frame"]:
                self.t["torn_served"] += 1
                self.problem(f"{v.name}: frame 0 differs from the clean run's")
        except self.mc.MurkError as e:
            self.t["volumes_lost"] += 1
            self.problem(f"{v.name} says solved but does not render: {e}")

    # --- the whole campaign -------------------------------------------------------------
    def run(self):
        t0 = time.monotonic()
        self.log("kill campaign: clean reference run")
        self.refs = make_references(self.mc, self.binary, self.work, self.variants, self.stream_render,
                                    self.frame_render)
        plan = []
        while len(plan) < self.kills_wanted:
            block = list(KINDS)
            self.rng.shuffle(block)
            plan += block
        c = self.restart()
        for v in self.variants:
            c.create_volume(v["yaml"])
        for v in self.variants:
            c.wait_solved(self.refs[v["index"]]["id"])
        r = 0
        while self.t["kills"] < self.kills_wanted:
            kind = plan[r]
            r += 1
            self.kinds.append(kind)
            before = dict(self.t)
            c = self.round(c, kind)
            delta = {k: self.t[k] - before[k] for k in self.t if self.t[k] != before[k]}
            self.rounds.append({"kind": kind, **delta})
            self.log(f"  round {r:2d} {kind:8s} kills {self.t['kills']:2d}  " + " ".join(
                f"{k}+{v}" for k, v in delta.items() if k not in ("kills", "restarts", "solved_checked",
                                                                  "frames_checked", "files_checked")))
        # A graceful stop at the end: exit status 0, nothing left behind.
        c.close()
        status = self.server.terminate()
        if status != 0:
            self.problem(f"SIGTERM at the end: exit status {status}")
        self.t["rounds"] = r
        self.t["seconds"] = round(time.monotonic() - t0, 1)
        self.t["startup_s_median"] = round(sorted(self.startup_times)[len(self.startup_times) // 2], 3)
        self.t["startup_s_max"] = round(max(self.startup_times), 3)
        self.t["file_bytes"] = sorted({r["file_bytes"] for r in self.refs.values()})
        self.t["in_flight_at_kill_mean"] = round(sum(self.in_flight) / len(self.in_flight), 2)
        self.t["in_flight_at_kill_max"] = max(self.in_flight)
        return {"counts": self.t, "rounds": self.rounds, "problems": self.problems}
