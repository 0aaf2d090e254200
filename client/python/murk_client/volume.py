"""A solved (or solving) water volume (murk.v1.Volume) as plain Python values."""

from dataclasses import dataclass

from ._proto import volume_service_pb2


def _seconds(d) -> float:
    return d.seconds + d.nanos * 1e-9


@dataclass
class Volume:
    """state: queued, solving, solved, failed or cancelled. `progress` is 0..1 of the solve."""
    name: str           # volumes/{16 hex digits}
    state: str
    scene_name: str
    progress: float
    band: int           # the band being solved, of `bands`
    bands: int
    sweep: int
    residual: float
    elapsed_s: float
    remaining_s: float  # an estimate
    error: str          # failed, cancelled: why
    report: str         # solved: the solver's report
    voxels: int
    ordinates: int
    file_bytes: int
    solve_duration_s: float
    reused: bool        # CreateVolume: the same content existed, nothing new was queued
    resumed: bool       # the solve was interrupted by a server restart and started again
    message: object = None  # the murk.v1.Volume

    @property
    def solved(self) -> bool:
        return self.state == "solved"

    @property
    def done(self) -> bool:
        """Solved, failed or cancelled: nothing more will happen to it."""
        return self.state in ("solved", "failed", "cancelled")

    def __str__(self):
        return self.name


def state_name(state: int) -> str:
    """VOLUME_STATE_SOLVED -> solved."""
    return volume_service_pb2.VolumeState.Name(state).replace("VOLUME_STATE_", "").lower()


def decode_volume(v) -> Volume:
    p = v.progress
    return Volume(name=v.name, state=state_name(v.state), scene_name=v.scene_name, progress=p.fraction,
                  band=p.band, bands=v.bands or p.bands, sweep=p.sweep, residual=p.residual,
                  elapsed_s=_seconds(p.elapsed), remaining_s=_seconds(p.remaining), error=v.error,
                  report=v.report, voxels=v.voxels, ordinates=v.ordinates, file_bytes=v.file_bytes,
                  solve_duration_s=_seconds(v.solve_duration), reused=v.reused, resumed=v.resumed, message=v)
