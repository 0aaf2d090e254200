"""Errors: every failed call raises a MurkError carrying the gRPC status and murk's message.

murk's INVALID_ARGUMENT messages list every problem of a scene or render, separated by "; ",
each with its key path and, for YAML text, the line (docs/server.md):
    scene_yaml:2: water.phase.g: must be in (-1, 1), got 1.2; lights[0].outer_deg: ...
`MurkError.problems` holds them taken apart; `details` is the message as sent.
"""

import re
from dataclasses import dataclass
from typing import List, Optional

import grpc


@dataclass(frozen=True)
class Problem:
    """One problem of a request: `key` is murk's key path (water.phase.g, lights[1].outer_deg)."""
    key: str
    message: str
    source: Optional[str] = None  # scene_yaml or render_yaml, for YAML text
    line: Optional[int] = None

    def __str__(self):
        where = f"{self.source}:{self.line}: " if self.source else ""
        return f"{where}{self.key}: {self.message}"


# source:line: key: message, or key: message. A key path is names with dots and [index].
_PROBLEM = re.compile(r"^(?:(?P<source>[A-Za-z_]\w*):(?P<line>\d+): )?(?P<key>[A-Za-z_][\w]*(?:\[\d+\]|\.[A-Za-z_]\w*)*): "
                      r"(?P<message>.*)$", re.S)


def parse_problems(details: str) -> List[Problem]:
    """The key-path problems in a murk message; a piece that is not one joins the one before."""
    problems: List[Problem] = []
    for piece in (details or "").split("; "):
        m = _PROBLEM.match(piece)
        if m:
            line = m.group("line")
            problems.append(Problem(m.group("key"), m.group("message"), m.group("source"),
                                    int(line) if line else None))
        elif problems:
            last = problems[-1]
            problems[-1] = Problem(last.key, last.message + "; " + piece, last.source, last.line)
    return problems


class MurkError(Exception):
    """A call that failed. `code` is a grpc.StatusCode, `code_name` its name (NOT_FOUND),
    `details` the server's message, `problems` its key-path entries, `method` the call."""

    def __init__(self, code: grpc.StatusCode, details: str, method: str = ""):
        self.code = code
        self.code_name = code.name if code is not None else "UNKNOWN"
        self.details = details or ""
        self.method = method
        self.problems = parse_problems(self.details)
        super().__init__(f"{method + ': ' if method else ''}{self.code_name}: {self.details}")

    @property
    def keys(self) -> List[str]:
        """The key paths the server named (empty when the message names none)."""
        return [p.key for p in self.problems]


class InvalidArgument(MurkError):
    """The scene, render or a field is wrong; `problems` says where."""


class NotFound(MurkError):
    """No such volume."""


class FailedPrecondition(MurkError):
    """The volume is not solved (still solving, failed or cancelled)."""


class ResourceExhausted(MurkError):
    """A server limit (grid, directions, bands, frames, image size, streams, queue, message size)."""


class Unauthenticated(MurkError):
    """No token or the wrong one."""


class PermissionDenied(MurkError):
    """The server refused the caller."""


class Unavailable(MurkError):
    """The server cannot be reached (after the client's retries)."""


class DeadlineExceeded(MurkError):
    """The call's deadline passed."""


class Cancelled(MurkError):
    """The call was cancelled."""


class Internal(MurkError):
    """The server or gRPC failed (for example a message gRPC could not decode)."""


class SolveFailed(FailedPrecondition):
    """wait_solved: the volume ended failed or cancelled. `volume` is its last state."""

    def __init__(self, volume, method: str = "WatchVolume"):
        self.volume = volume
        super().__init__(grpc.StatusCode.FAILED_PRECONDITION,
                         f"the volume is {volume.state}: {volume.error}", method)


_BY_CODE = {
    grpc.StatusCode.INVALID_ARGUMENT: InvalidArgument,
    grpc.StatusCode.NOT_FOUND: NotFound,
    grpc.StatusCode.FAILED_PRECONDITION: FailedPrecondition,
    grpc.StatusCode.RESOURCE_EXHAUSTED: ResourceExhausted,
    grpc.StatusCode.UNAUTHENTICATED: Unauthenticated,
    grpc.StatusCode.PERMISSION_DENIED: PermissionDenied,
    grpc.StatusCode.UNAVAILABLE: Unavailable,
    grpc.StatusCode.DEADLINE_EXCEEDED: DeadlineExceeded,
    grpc.StatusCode.CANCELLED: Cancelled,
    grpc.StatusCode.INTERNAL: Internal,
}


def error_class(code: grpc.StatusCode):
    """The MurkError subclass raised for a status code (MurkError itself for the others)."""
    return _BY_CODE.get(code, MurkError)


def from_rpc_error(e: grpc.RpcError, method: str) -> MurkError:
    """A grpc.RpcError (raised by a call or a stream) as the MurkError for its code."""
    code = e.code() if hasattr(e, "code") else grpc.StatusCode.UNKNOWN
    details = e.details() if hasattr(e, "details") else str(e)
    return error_class(code)(code, details, method)
