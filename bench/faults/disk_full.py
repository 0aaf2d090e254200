"""Disk full: a store on an 8 MiB tmpfs (a loop-mounted ext4 file if tmpfs cannot be mounted).

1. Volumes of ~2.2 MB each are created one after another until the disk refuses them.
2. The store is checked: every solved row has a whole file (checksum recomputed), every failed
   row says why and has no file, no .tmp is left, every solved volume still renders, health
   says SERVING.
3. With one solve held mid-way (MURK_TEST_HOLD_SCENE) and one queued, the disk is filled to the
   last byte: create, delete, stats; then the held solve is cancelled, so that the solve worker's
   row updates meet the full disk. The server must stay up and consistent.
4. A start on the full disk with those rows to resume.
5. The filler is removed: the interrupted rows resume, and a failed volume created again solves."""

import os
import shutil
import subprocess
import time

from faults_common import (Server, catalogue_snapshot, check_volume_file, frame_hash, render_yaml, scene_variants,
                           volume_files, wait_until)

SIZE_MB = 8
HELD = "faults-held"  # the scene the first server holds mid-solve (StoreOptions::hold_scene)


def _mount(mnt, log):
    """Mounts a small filesystem at mnt; returns its kind, or None with the reasons."""
    os.makedirs(mnt, exist_ok=True)
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={SIZE_MB}m", "tmpfs", mnt], capture_output=True,
                       text=True)
    if r.returncode == 0:
        return "tmpfs", None
    why = f"tmpfs: {r.stderr.strip()}"
    img = mnt + ".img"
    with open(img, "wb") as f:
        f.truncate(SIZE_MB << 20)
    subprocess.run(["mkfs.ext4", "-q", "-F", img], capture_output=True)
    r = subprocess.run(["mount", "-o", "loop", img, mnt], capture_output=True, text=True)
    if r.returncode == 0:
        return "ext4 loop", None
    os.remove(img)
    return None, why + f"; ext4 loop: {r.stderr.strip()}"


def _umount(mnt):
    subprocess.run(["umount", mnt], capture_output=True)
    if os.path.exists(mnt + ".img"):
        os.remove(mnt + ".img")


def _held_scene():
    v = scene_variants([(8, 8, 6)])[0]["yaml"]
    return v.replace("name: faults-0", f"name: {HELD}")


def _tail(path, n=2000):
    with open(path) as f:
        return f.read()[-n:]


def _free(path):
    s = os.statvfs(path)
    return s.f_bavail * s.f_frsize


def _fill(path):
    """Writes a filler file until the filesystem refuses; returns its size."""
    n = 0
    with open(path, "wb", buffering=0) as f:
        for size in (1 << 20, 1 << 16, 1 << 12, 1 << 9, 1):
            block = b"\0" * size
            try:
                while True:
                    n += f.write(block)
            except OSError:
                pass
    return n


def _try(mc, fn):
    """(result, None) or (None, 'CODE: details')."""
    try:
        return fn(), None
    except mc.MurkError as e:
        return None, f"{e.code_name}: {e.details}"


class Check:
    def __init__(self, mc, store, frame_render, problems):
        self.mc, self.store, self.frame_render, self.problems = mc, store, frame_render, problems

    def store_consistent(self, c, when, frames):
        """The catalogue, the files and the API agree; returns the solved names."""
        vols = {v.name: v for v in c.list_volumes()}
        rows = catalogue_snapshot(self.store)
        files = volume_files(self.store)
        if set(rows) != set(vols):
            self.problems.append(f"{when}: the API lists {sorted(vols)}, the catalogue {sorted(rows)}")
        solved = sorted(n for n, v in vols.items() if v.solved)
        for n, v in vols.items():
            f = n.split("/")[1] + ".murkvol"
            if v.solved:
                bad = check_volume_file(os.path.join(self.store, "volumes", f), full=True)
                if bad:
                    self.problems.append(f"{when}: {n} says solved, its file: {bad}")
            elif v.state == "failed":
                if not v.error:
                    self.problems.append(f"{when}: {n} failed without a reason")
                if f in files:
                    self.problems.append(f"{when}: {n} failed but its file is there")
        orphans = [f for f in files if f.endswith(".tmp") or "volumes/" + f.split(".")[0] not in vols]
        if orphans:
            self.problems.append(f"{when}: files with no row, or torn: {orphans}")
        for n in solved:
            frame, err = _try(self.mc, lambda: c.render_frame(n, self.frame_render))
            if err:
                self.problems.append(f"{when}: {n} is solved but does not render: {err}")
            elif frames.setdefault(n, frame_hash(frame)) != frame_hash(frame):
                self.problems.append(f"{when}: {n} renders a different frame")
        if not c.healthy():
            self.problems.append(f"{when}: health is not SERVING")
        return solved


def run(mc, binary, work, log):
    os.makedirs(work, exist_ok=True)
    mnt = os.path.join(work, "mnt")
    kind, why = _mount(mnt, log)
    out = {"filesystem": kind, "size_mib": SIZE_MB, "problems": []}
    if kind is None:
        out["problems"].append(f"no small filesystem could be mounted ({why}); the disk-full campaign did not run")
        return out
    log(f"disk full: a {SIZE_MB} MiB {kind} at {mnt}")
    problems = out["problems"]
    store = os.path.join(mnt, "store")
    server = Server(binary, store, os.path.join(work, "server.log"), ["--solve-threads", "1", "--render-threads", "1"],
                    env={"MURK_TEST_HOLD_SCENE": HELD})
    frame_render = render_yaml(48, 36, 1)
    check = Check(mc, store, frame_render, problems)
    frames = {}
    try:
        server.start()
        c = mc.Client(server.address, deadline=20, solve_timeout=120, retries=0)
        # 1. Fill it with volumes.
        attempts, failures = [], 0
        for v in scene_variants([(16, 16, 12)] * 8):
            free_before = _free(mnt)
            vol, err = _try(mc, lambda: c.create_volume(v["yaml"]))
            if err is None:
                _, err = _try(mc, lambda: c.wait_solved(vol))
                vol = c.get_volume(vol.name)
            a = {"free_before": free_before, "create_error": err if vol is None else None,
                 "state": vol.state if vol else None, "error": vol.error if vol else None,
                 "file_bytes": vol.file_bytes if vol else None}
            attempts.append(a)
            log(f"  create #{len(attempts)} with {free_before} bytes free: {a['state']} {a['error'] or ''}"
                f"{a['create_error'] or ''}")
            failures += 0 if vol and vol.solved else 1
            if failures >= 2:
                break
        out["fill"] = attempts
        out["solved_before_full"] = sum(1 for a in attempts if a["state"] == "solved")
        out["failed_when_full"] = [a["error"] or a["create_error"] for a in attempts if a["state"] != "solved"]
        if not out["failed_when_full"]:
            problems.append("the disk never filled up")
        solved = check.store_consistent(c, "after filling", frames)
        out["served_after_fill"] = len(solved)

        # 3. Not a byte left, with a solve held mid-way (MURK_TEST_HOLD_SCENE) and one queued
        # behind it, so that the solve worker's next row updates meet the full disk.
        held = c.create_volume(_held_scene())
        if not wait_until(lambda: c.get_volume(held).state == "solving", 60):
            problems.append("the held solve never started")
        queued = c.create_volume(scene_variants([(8, 8, 6)] * 10)[9]["yaml"])
        filler = os.path.join(mnt, "filler")
        out["filler_bytes"] = _fill(filler)
        out["free_after_filler"] = _free(mnt)
        extra = scene_variants([(8, 8, 6)] * 9)[8]
        vol, err = _try(mc, lambda: c.create_volume(extra["yaml"]))
        out["create_on_full_disk"] = err or f"accepted: {vol.state}"
        _, err = _try(mc, lambda: c.delete_volume(solved[0]))
        out["delete_on_full_disk"] = err or "deleted"
        if err is None:
            solved = solved[1:]
        _, err = _try(mc, c.stats)
        out["stats_on_full_disk"] = err or "ok"
        log(f"  at 0 bytes free: create: {out['create_on_full_disk']}; delete: {out['delete_on_full_disk']}")
        # The cancel makes the worker write the held row (cancelled), then start the queued one
        # (solving): both writes meet the full disk.
        _, err = _try(mc, lambda: c.cancel_volume(held))
        out["cancel_on_full_disk"] = err or "answered"
        time.sleep(2.0)
        out["server_alive_after_worker_writes"] = server.alive()
        if not server.alive():
            out["server_exit"] = server.process.poll()
            out["server_log_tail"] = _tail(server.log_path)
            problems.append(f"the server died when a solve's row update met the full disk (exit status "
                            f"{out['server_exit']}): {out['server_log_tail'][-300:].strip()}")
        else:
            out["held_state_after_cancel"] = c.get_volume(held).state
            out["queued_state_after"] = c.get_volume(queued).state
            out["served_on_full_disk"] = len(check.store_consistent(c, "disk at 0 bytes", frames))
            c.close()
            out["sigterm_status"] = server.terminate()
            if out["sigterm_status"] != 0:
                problems.append(f"SIGTERM on the full disk: exit status {out['sigterm_status']}")
        log(f"  after the worker's writes: alive {out['server_alive_after_worker_writes']}, "
            f"held {out.get('held_state_after_cancel')}, queued {out.get('queued_state_after')}")

        # 4. A start on the full disk, with those two rows to resume.
        server.kill()
        server.env = None  # from here on nothing is held
        try:
            server.start(timeout=60)
            out["start_on_full_disk"] = "started"
            c = mc.Client(server.address, deadline=20, solve_timeout=120, retries=0)
            check.store_consistent(c, "started on the full disk", frames)
            c.close()
            server.terminate()
        except RuntimeError:
            out["start_on_full_disk"] = f"refused, exit status {server.process.poll()}: " + \
                _tail(server.log_path, 200).strip().splitlines()[-1]
        log(f"  start on the full disk: {out['start_on_full_disk']}")

        # 5. Room again: the interrupted rows resume, and a volume that failed for want of room
        # solves when it is created again (after deleting one solved volume to make room).
        os.remove(filler)
        server.kill()
        server.start()
        c = mc.Client(server.address, deadline=20, solve_timeout=120, retries=0)
        for name, what in ((held, "held"), (queued, "queued")):
            _, err = _try(mc, lambda: c.wait_solved(name))
            v = c.get_volume(name)
            out[f"{what}_after_room"] = f"{v.state}{' (resumed)' if v.resumed else ''}"
            if err:
                problems.append(f"the {what} volume does not solve once there is room: {err}")
        failed = [v for v in c.list_volumes() if v.state == "failed"]
        if failed and solved:
            c.delete_volume(solved[0])
            retry = next(v for v in scene_variants([(16, 16, 12)] * 8) if f"faults-{v['index']}" == failed[0].scene_name)
            vol, err = _try(mc, lambda: c.wait_solved(c.create_volume(retry["yaml"])))
            out["failed_created_again"] = err or vol.state
            if err:
                problems.append(f"a failed volume does not solve once there is room: {err}")
        log(f"  with room again: held {out['held_after_room']}, queued {out['queued_after_room']}, "
            f"failed one created again: {out.get('failed_created_again')}")
        check.store_consistent(c, "after freeing room", {})
        c.close()
        out["final_sigterm_status"] = server.terminate()
    finally:
        server.kill()
        time.sleep(0.2)
        _umount(mnt)
    shutil.rmtree(mnt, ignore_errors=True)
    return out
