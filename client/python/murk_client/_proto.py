"""The generated murk.v1 modules, in one place.

They are made at build time by protoc and grpc_python_plugin from proto/murk/v1/ into the
build tree (client/python/CMakeLists.txt), next to this package, and never committed.
"""

try:
    from murk.v1 import render_pb2, render_service_pb2, render_service_pb2_grpc
    from murk.v1 import scene_pb2, stats_service_pb2, stats_service_pb2_grpc
    from murk.v1 import volume_service_pb2, volume_service_pb2_grpc
except ImportError as e:  # pragma: no cover - only without a build
    raise ImportError(
        "murk_client needs the generated murk.v1 modules: build the murk_python target and put "
        "build/<dir>/python on PYTHONPATH (docs/python.md)") from e

__all__ = ["render_pb2", "render_service_pb2", "render_service_pb2_grpc", "scene_pb2", "stats_service_pb2",
           "stats_service_pb2_grpc", "volume_service_pb2", "volume_service_pb2_grpc"]
