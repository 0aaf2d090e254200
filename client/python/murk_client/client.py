"""Client: one murk server. Every call has a deadline; UNAVAILABLE is retried with exponential
backoff (a stream only before its first frame, wait_solved by watching again); render() is an
iterator of Frames whose close() cancels the stream on the server. Mirrors the C++
client/service/service_client.h."""

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Dict, List, Optional, Union

import grpc

from . import requests
from ._proto import (render_service_pb2, render_service_pb2_grpc, stats_service_pb2, stats_service_pb2_grpc,
                     volume_service_pb2, volume_service_pb2_grpc)
from .errors import DeadlineExceeded, MurkError, SolveFailed, from_rpc_error
from .frame import Frame, decode_frame
from .volume import Volume, decode_volume

Pem = Union[bytes, str, Path, None]


def _pem(value: Pem) -> Optional[bytes]:
    """PEM bytes, or text, or the path of a PEM file."""
    if value is None or isinstance(value, bytes):
        return value
    if isinstance(value, Path) or (isinstance(value, str) and "-----BEGIN" not in value):
        return Path(value).read_bytes()
    return value.encode()


@dataclass
class TLS:
    """TLS settings. root_ca: the CA that signed the server's certificate (None: the system's
    roots); client_cert and client_key for servers that require client certificates
    (--tls-client-ca); server_name overrides the name checked in the server's certificate.
    Each PEM may be bytes, text or a file path."""
    root_ca: Pem = None
    client_cert: Pem = None
    client_key: Pem = None
    server_name: Optional[str] = None

    def credentials(self):
        return grpc.ssl_channel_credentials(_pem(self.root_ca), _pem(self.client_key), _pem(self.client_cert))


def _health_request(service: str) -> bytes:
    # grpc.health.v1.HealthCheckRequest {string service = 1;}: tag 0x0a, length, UTF-8. The
    # message is written by hand: Debian has no Python health stubs, and generating
    # grpc/health/v1 would make a package named grpc that hides grpcio's.
    data = service.encode()
    if len(data) > 127:
        raise ValueError("health check: service name too long")
    return b"\x0a" + bytes([len(data)]) + data if data else b""


def _health_status(data: bytes) -> int:
    # HealthCheckResponse {ServingStatus status = 1;}: tag 0x08, a varint (SERVING is 1).
    status, i = 0, 0
    while i < len(data):
        tag = data[i]
        i += 1
        value, shift = 0, 0
        while True:
            b = data[i]
            i += 1
            value |= (b & 0x7F) << shift
            shift += 7
            if not b & 0x80:
                break
        if tag == 0x08:
            status = value
        elif tag & 7 != 0:
            return 0  # not a health response
    return status


class FrameStream:
    """The frames of one RenderTrajectory call, in order: iterate it, or use it as a context
    manager. close() (also on leaving a `with` block, breaking out of a for loop over a
    generator that wraps it, or garbage collection) cancels the call, and the server stops
    rendering before its next frame."""

    def __init__(self, client: "Client", request, timeout: float):
        self._client = client
        self._request = request
        self._timeout = timeout
        self._closed = False
        self.received = 0       # frames returned so far
        self.frames = None      # frames in the whole trajectory, once the first frame is in
        self._call = self._start()

    def _start(self):
        return self._client._renders.RenderTrajectory(self._request, timeout=self._timeout,
                                                      metadata=self._client._metadata)

    def __iter__(self):
        return self

    def __next__(self) -> Frame:
        if self._closed:
            raise StopIteration
        backoff = self._client.backoff
        attempt = 0
        while True:
            try:
                msg = next(self._call)
                break
            except StopIteration:
                self._closed = True
                raise
            except grpc.RpcError as e:
                if e.code() == grpc.StatusCode.UNAVAILABLE and self.received == 0 and attempt < self._client.retries:
                    # Nothing was received: asking again cannot repeat a frame.
                    time.sleep(backoff)
                    backoff *= 2
                    attempt += 1
                    self._call = self._start()
                    continue
                self._closed = True
                raise from_rpc_error(e, "RenderTrajectory") from None
        self.received += 1
        self.frames = msg.frame.frames
        return decode_frame(msg.frame)

    def close(self):
        """Cancels the stream (nothing happens when it has ended)."""
        if not self._closed:
            self._closed = True
            self._call.cancel()

    cancel = close

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __del__(self):
        try:
            self.close()
        except Exception:  # pragma: no cover - interpreter shutdown
            pass


class Client:
    """One murk server.

    address: host:port. token: sent as "authorization: Bearer <token>" (--token-file).
    tls: None or False for plaintext, True for TLS with the system's roots, or a TLS.
    deadline: seconds for unary calls; stream_deadline for render(); solve_timeout for
    wait_solved(). retries: attempts after the first on UNAVAILABLE, backoff seconds doubling.
    """

    def __init__(self, address: str = "127.0.0.1:50051", token: Optional[str] = None,
                 tls: Union[None, bool, TLS] = None, *, deadline: float = 30.0, stream_deadline: float = 3600.0,
                 solve_timeout: float = 3600.0, retries: int = 4, backoff: float = 0.2, max_message_mb: int = 64):
        self.address = address
        self.deadline = deadline
        self.stream_deadline = stream_deadline
        self.solve_timeout = solve_timeout
        self.retries = retries
        self.backoff = backoff
        self._metadata = (("authorization", f"Bearer {token}"),) if token else ()
        options = [("grpc.max_receive_message_length", max_message_mb << 20),
                   ("grpc.max_send_message_length", max_message_mb << 20)]
        if tls is True:
            tls = TLS()
        if isinstance(tls, TLS):
            if tls.server_name:
                options.append(("grpc.ssl_target_name_override", tls.server_name))
            self._channel = grpc.secure_channel(address, tls.credentials(), options)
        elif tls in (None, False):
            self._channel = grpc.insecure_channel(address, options)
        else:
            raise TypeError(f"tls: None, False, True or a murk_client.TLS, not {type(tls).__name__}")
        self._volumes = volume_service_pb2_grpc.VolumeServiceStub(self._channel)
        self._renders = render_service_pb2_grpc.RenderServiceStub(self._channel)
        self._stats = stats_service_pb2_grpc.StatsServiceStub(self._channel)
        self._health = self._channel.unary_unary("/grpc.health.v1.Health/Check",
                                                 request_serializer=lambda b: b, response_deserializer=lambda b: b)

    def close(self):
        self._channel.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def _unary(self, method: str, call, request, timeout: Optional[float] = None):
        backoff = self.backoff
        for attempt in range(self.retries + 1):
            try:
                return call(request, timeout=self.deadline if timeout is None else timeout, metadata=self._metadata)
            except grpc.RpcError as e:
                if e.code() != grpc.StatusCode.UNAVAILABLE or attempt >= self.retries:
                    raise from_rpc_error(e, method) from None
            time.sleep(backoff)
            backoff *= 2
        raise AssertionError("unreachable")  # pragma: no cover

    # Volumes.

    def create_volume(self, scene: requests.Source, *, timeout: Optional[float] = None, **solver) -> Volume:
        """Starts solving a scene in the background and returns its Volume at once (`reused` when
        the same content exists). scene: YAML text, a file path, a dict or a murk.v1.Scene.
        Keyword arguments override the scene's solver section: quality, grid, level_symmetric,
        product, sh_order, tolerance, max_orders, delta_m, voxel_optical_depth, veil_cells."""
        request = requests.create_volume_request(scene, solver)
        return decode_volume(self._unary("CreateVolume", self._volumes.CreateVolume, request, timeout))

    def get_volume(self, volume) -> Volume:
        request = volume_service_pb2.GetVolumeRequest(name=requests.volume_name(volume))
        return decode_volume(self._unary("GetVolume", self._volumes.GetVolume, request))

    def list_volumes(self, page_size: int = 100) -> List[Volume]:
        """Every volume the server holds (all pages)."""
        out, token = [], ""
        while True:
            request = volume_service_pb2.ListVolumesRequest(page_size=page_size, page_token=token)
            r = self._unary("ListVolumes", self._volumes.ListVolumes, request)
            out.extend(decode_volume(v) for v in r.volumes)
            token = r.next_page_token
            if not token:
                return out

    def delete_volume(self, volume) -> None:
        request = volume_service_pb2.DeleteVolumeRequest(name=requests.volume_name(volume))
        self._unary("DeleteVolume", self._volumes.DeleteVolume, request)

    def cancel_volume(self, volume) -> Volume:
        request = volume_service_pb2.CancelVolumeRequest(name=requests.volume_name(volume))
        return decode_volume(self._unary("CancelVolume", self._volumes.CancelVolume, request))

    def wait_solved(self, volume, progress: Optional[Callable[[Volume], None]] = None,
                    timeout: Optional[float] = None) -> Volume:
        """Watches the volume until it is solved and returns it. progress(volume) is called with
        every update. Raises SolveFailed (FAILED_PRECONDITION) when it fails or is cancelled,
        DeadlineExceeded after `timeout` (default solve_timeout) seconds. A watch broken by a
        server restart (UNAVAILABLE) is started again."""
        name = requests.volume_name(volume)
        end = time.monotonic() + (self.solve_timeout if timeout is None else timeout)
        backoff, attempt = self.backoff, 0
        while True:
            left = end - time.monotonic()
            if left <= 0:
                raise DeadlineExceeded(grpc.StatusCode.DEADLINE_EXCEEDED, "still not solved", "WatchVolume")
            call = self._volumes.WatchVolume(volume_service_pb2.WatchVolumeRequest(name=name), timeout=left,
                                             metadata=self._metadata)
            last = None
            try:
                for v in call:
                    last = decode_volume(v)
                    if progress is not None:
                        progress(last)
            except grpc.RpcError as e:
                if e.code() != grpc.StatusCode.UNAVAILABLE or attempt >= self.retries:
                    raise from_rpc_error(e, "WatchVolume") from None
                time.sleep(backoff)
                backoff *= 2
                attempt += 1
                continue
            finally:
                call.cancel()  # a no-op when the stream has ended; stops it when progress() raised
            if last is not None and last.solved:
                return last
            if last is None:
                raise MurkError(grpc.StatusCode.UNKNOWN, "the watch ended without a volume", "WatchVolume")
            raise SolveFailed(last)

    # Frames.

    def render(self, volume, render: requests.Source, *, encoding: Optional[str] = None,
               include_mask: bool = False, include_depth: bool = False, first_frame: int = 0,
               max_frames: int = 0, timeout: Optional[float] = None) -> FrameStream:
        """The frames of a trajectory through a solved volume, as they are rendered.
        render: YAML text, a file path, a dict or a murk.v1.Render. encoding: None (the render's
        bits), png8, png16, exr or raw. Frames [first_frame, first_frame + max_frames); 0: to the
        end. Errors are raised by the iteration (the call starts at once)."""
        fields = requests.render_fields(render, encoding, include_mask, include_depth)
        request = render_service_pb2.RenderTrajectoryRequest(name=requests.volume_name(volume),
                                                             first_frame=first_frame, max_frames=max_frames, **fields)
        return FrameStream(self, request, self.stream_deadline if timeout is None else timeout)

    def render_frame(self, volume, render: requests.Source, index: int = 0, *, encoding: Optional[str] = None,
                     include_mask: bool = False, include_depth: bool = False,
                     timeout: Optional[float] = None) -> Frame:
        """One frame of the trajectory, from 0."""
        fields = requests.render_fields(render, encoding, include_mask, include_depth)
        request = render_service_pb2.RenderFrameRequest(name=requests.volume_name(volume), index=index, **fields)
        return decode_frame(self._unary("RenderFrame", self._renders.RenderFrame, request, timeout).frame)

    # The server.

    def stats(self) -> Dict[str, Union[int, float]]:
        """GetStats as a dict: solves_started, frames_rendered, active_streams, ... (stats_service.proto)."""
        r = self._unary("GetStats", self._stats.GetStats, stats_service_pb2.GetStatsRequest())
        return {f.name: getattr(r, f.name) for f in r.DESCRIPTOR.fields}

    def healthy(self, service: str = "") -> bool:
        """The standard gRPC health check: True when the server ("" : the whole server) is SERVING.
        Never raises for an unreachable server."""
        try:
            return _health_status(self._health(_health_request(service), timeout=self.deadline)) == 1
        except grpc.RpcError:
            return False

