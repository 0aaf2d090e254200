"""murk_client: murk's gRPC service from Python, frames as numpy arrays (docs/python.md).

    from murk_client import Client
    with Client("127.0.0.1:50051") as c:
        volume = c.wait_solved(c.create_volume("scenes/auv_survey.yaml", quality="fast"))
        for frame in c.render(volume, "scenes/render/survey_follow_cable.yaml"):
            frame.image, frame.truth.K, frame.truth.dist, frame.truth.centreline
            frame.truth.cables, frame.truth.labels  # every cable (truth version 2)
"""

from .client import TLS, Client, FrameStream
from .errors import (Cancelled, DeadlineExceeded, FailedPrecondition, Internal, InvalidArgument, MurkError,
                     NotFound, PermissionDenied, Problem, ResourceExhausted, SolveFailed, Unauthenticated,
                     Unavailable)
from .frame import Frame
from .truth import CableContrast, CableRun, CableTruth, Intrinsics, Truth
from .volume import Volume

__all__ = ["Client", "TLS", "FrameStream", "Frame", "Truth", "Intrinsics", "CableTruth", "CableRun", "CableContrast", "Volume", "MurkError", "Problem",
           "InvalidArgument", "NotFound", "FailedPrecondition", "SolveFailed", "ResourceExhausted",
           "Unauthenticated", "PermissionDenied", "Unavailable", "DeadlineExceeded", "Cancelled", "Internal"]
