"""A murk-server process for the tests: started on a port it picks (--address 127.0.0.1:0; it
prints the port), with a temporary data folder, killed when the test ends however it ends.
MURK_SERVER names the binary (ctest sets it from the murk-server target)."""

import os
import shutil
import subprocess
import tempfile
import threading

SOURCE_DIR = os.environ.get("MURK_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def data(name: str) -> str:
    """A file of tests/data."""
    return os.path.join(SOURCE_DIR, "tests", "data", name)


class ServerProcess:
    def __init__(self, *flags, env=None, port=0, start_timeout=60.0):
        binary = os.environ.get("MURK_SERVER")
        if not binary:
            raise RuntimeError("MURK_SERVER must name the murk-server binary")
        self.dir = tempfile.mkdtemp(prefix="murk-python-test-")
        full_env = dict(os.environ, **(env or {}))
        # One solve and one render thread each: several test processes share the machine.
        args = [binary, "--address", f"127.0.0.1:{port}", "--data-dir", os.path.join(self.dir, "data"), "--quiet",
                "--solve-threads", "1", "--render-threads", "1", *flags]
        self.process = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=full_env, text=True)
        self.port = None
        found = threading.Event()

        def read():
            for line in self.process.stdout:
                if line.startswith("murk-server listening on port "):
                    self.port = int(line.split()[-1])
                    found.set()
            found.set()  # exited

        threading.Thread(target=read, daemon=True).start()
        if not found.wait(start_timeout) or self.port is None:
            err = self.process.stderr.read() if self.process.poll() is not None else ""
            self.stop()
            raise RuntimeError(f"murk-server did not start: {' '.join(args)}\n{err}")
        self.address = f"127.0.0.1:{self.port}"

    def stop(self):
        if self.process.poll() is None:
            self.process.kill()
        self.process.wait()
        for stream in (self.process.stdout, self.process.stderr):
            if stream:
                stream.close()
        shutil.rmtree(self.dir, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()
        return False
