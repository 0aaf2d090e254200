#!/usr/bin/python3
"""murk's fault campaign (issue 20; results in docs/server.md, "Fault campaign"):

  kill     kill -9 of murk-server at seeded random moments, restarts, and what survived
  disk     a store on an 8 MiB tmpfs filled up (needs root to mount; else it says so)
  clients  a slow client (1 frame/s) and one that vanishes mid-stream beside a fast one,
           with the server's RSS over time
  soak     8 streams for 10 minutes on one volume beside creates and deletes (only when asked:
           --only soak)

Run from the repository root, with the Release build:

  nice -n 10 /usr/bin/python3 bench/faults/run_faults.py --seed 1 --out /tmp/faults.json

Everything runs niced, one solve and one render thread per server, in a few minutes on 2 cores.
The exit status is 1 when a campaign found a problem (each is printed)."""

import argparse
import json
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from faults_common import DEFAULT_SERVER, REPO  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--server", default=os.environ.get("MURK_SERVER", DEFAULT_SERVER), help="murk-server binary")
    p.add_argument("--python-client", default=os.path.join(REPO, "build", "release", "python"),
                   help="the built murk_client package's folder (the murk_python target's output)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--kills", type=int, default=40, help="kill -9 count (at least 20 for issue 20)")
    p.add_argument("--only", choices=["kill", "disk", "clients", "soak"], action="append",
                   help="run only these campaigns (repeatable); default kill, disk and clients")
    p.add_argument("--clients-seconds", type=float, default=40.0, help="length of the slow-client run")
    p.add_argument("--soak-seconds", type=float, default=600.0, help="length of the soak")
    p.add_argument("--work", default=None, help="scratch folder (default: a new one in /tmp, removed at the end)")
    p.add_argument("--out", default=None, help="write the results as JSON here")
    args = p.parse_args()

    sys.path.insert(0, args.python_client)
    import murk_client as mc  # noqa: E402

    import disk_full  # noqa: E402
    import kill_campaign  # noqa: E402
    import slow_clients  # noqa: E402
    import soak  # noqa: E402

    if not os.access(args.server, os.X_OK):
        sys.exit(f"no murk-server at {args.server} (build it, or pass --server)")
    work = args.work or tempfile.mkdtemp(prefix="murk-faults-")
    os.makedirs(work, exist_ok=True)
    only = args.only or ["kill", "disk", "clients"]

    def log(text):
        print(text, flush=True)

    results = {"seed": args.seed, "server": args.server, "started": time.strftime("%Y-%m-%d %H:%M:%S")}
    problems = []
    if "kill" in only:
        r = kill_campaign.Campaign(mc, args.server, os.path.join(work, "kill"), args.kills, args.seed, log).run()
        results["kill"] = r
        problems += ["kill: " + x for x in r["problems"]]
        log("kill: " + json.dumps(r["counts"]))
    if "disk" in only:
        r = disk_full.run(mc, args.server, os.path.join(work, "disk"), log)
        results["disk"] = r
        problems += ["disk: " + x for x in r["problems"]]
        log("disk: " + json.dumps({k: v for k, v in r.items() if k != "problems"}))
    if "clients" in only:
        r = slow_clients.run(mc, args.server, os.path.join(work, "clients"), args.clients_seconds, log)
        results["clients"] = r
        problems += ["clients: " + x for x in r["problems"]]
        log("clients: " + json.dumps({k: v for k, v in r.items() if k not in ("problems", "rss")}))
    if "soak" in only:
        r = soak.run(mc, args.server, os.path.join(work, "soak"), args.soak_seconds, log)
        results["soak"] = r
        problems += ["soak: " + x for x in r["problems"]]
    results["problems"] = problems
    if args.out:
        with open(args.out, "w") as f:
            json.dump(results, f, indent=1)
    if not args.work:
        import shutil
        shutil.rmtree(work, ignore_errors=True)
    log(f"{len(problems)} problem(s)")
    for x in problems:
        log("  " + x)
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
