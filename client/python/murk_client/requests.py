"""Requests from Python values: scenes and renders as YAML text, a file, a dict or a typed message;
solver overrides as keyword arguments.

A dict is sent as JSON text in scene_yaml / render_yaml: JSON is YAML (flow style), so the
server reads it with the same loader and its errors name the same key paths as a file's.
"""

import json
import os
from pathlib import Path
from typing import Any, Dict, Union

from ._proto import render_pb2, render_service_pb2, scene_pb2, volume_service_pb2

Source = Union[str, os.PathLike, Dict[str, Any], Any]

ENCODINGS = {
    None: render_service_pb2.IMAGE_ENCODING_UNSPECIFIED,
    "png": render_service_pb2.IMAGE_ENCODING_UNSPECIFIED,  # the render's bits: 8 or 16
    "png8": render_service_pb2.IMAGE_ENCODING_PNG8,
    "png16": render_service_pb2.IMAGE_ENCODING_PNG16,
    "exr": render_service_pb2.IMAGE_ENCODING_EXR,
    "raw": render_service_pb2.IMAGE_ENCODING_RAW,
}

_QUALITY = {"fast": scene_pb2.QUALITY_FAST, "default": scene_pb2.QUALITY_DEFAULT, "high": scene_pb2.QUALITY_HIGH}
SOLVER_KEYS = ("quality", "grid", "level_symmetric", "product", "sh_order", "tolerance", "max_orders", "delta_m",
               "voxel_optical_depth", "veil_cells")


def source_text(source: Source, what: str):
    """(text, typed message): exactly one is not None. `what` (scene, render) names the argument
    in errors. A str naming an existing file, or a Path, is read; any other str is the text."""
    typed = scene_pb2.Scene if what == "scene" else render_pb2.Render
    if isinstance(source, typed):
        return None, source
    if isinstance(source, dict):
        return json.dumps(source), None
    if isinstance(source, os.PathLike):
        return Path(source).read_text(), None
    if isinstance(source, str):
        if "\n" not in source and source.strip() and os.path.isfile(source):
            return Path(source).read_text(), None
        return source, None
    raise TypeError(f"{what}: YAML text, a file path, a dict or a murk.v1.{typed.__name__}, "
                    f"not {type(source).__name__}")


def solver_options(overrides: Dict[str, Any]):
    """murk.v1.SolverOptions from create_volume's keyword arguments (docs/scene-format.md, solver):
    quality="fast", grid=8 or (16, 16, 8), level_symmetric=8 or product=(polar, azimuthal),
    sh_order, tolerance, max_orders, delta_m, voxel_optical_depth, veil_cells. None when there are none."""
    unknown = sorted(set(overrides) - set(SOLVER_KEYS))
    if unknown:
        raise TypeError(f"unknown solver override(s) {', '.join(unknown)}; known: {', '.join(SOLVER_KEYS)}")
    given = {k: v for k, v in overrides.items() if v is not None}
    if not given:
        return None
    s = scene_pb2.SolverOptions()
    if "quality" in given:
        q = given["quality"]
        if q not in _QUALITY:
            raise ValueError(f"solver quality: one of {', '.join(_QUALITY)}, got {q!r}")
        s.quality = _QUALITY[q]
    if "grid" in given:
        g = given["grid"]
        s.grid.extend([int(g)] if isinstance(g, (int, float)) else [int(n) for n in g])
    if "level_symmetric" in given and "product" in given:
        raise ValueError("solver directions: level_symmetric or product, not both")
    if "level_symmetric" in given:
        s.level_symmetric = int(given["level_symmetric"])
    if "product" in given:
        polar, azimuthal = given["product"]
        s.product.polar, s.product.azimuthal = int(polar), int(azimuthal)
    for key, kind in (("sh_order", int), ("tolerance", float), ("max_orders", int), ("delta_m", bool),
                      ("voxel_optical_depth", float), ("veil_cells", int)):
        if key in given:
            setattr(s, key, kind(given[key]))
    return s


def create_volume_request(scene: Source, overrides: Dict[str, Any]):
    text, typed = source_text(scene, "scene")
    r = volume_service_pb2.CreateVolumeRequest(scene_yaml=text) if text is not None else \
        volume_service_pb2.CreateVolumeRequest(scene=typed)
    solver = solver_options(overrides)
    if solver is not None:
        r.solver.CopyFrom(solver)
    return r


def render_fields(render: Source, encoding, include_mask: bool, include_depth: bool) -> Dict[str, Any]:
    """The fields RenderTrajectoryRequest and RenderFrameRequest share."""
    if encoding not in ENCODINGS:
        raise ValueError(f"encoding: one of {', '.join(str(k) for k in ENCODINGS if k)}, got {encoding!r}")
    text, typed = source_text(render, "render")
    fields = {"encoding": ENCODINGS[encoding], "include_mask": bool(include_mask),
              "include_depth": bool(include_depth)}
    if text is not None:
        fields["render_yaml"] = text
    else:
        fields["render"] = typed
    return fields


def volume_name(volume) -> str:
    """A Volume, a murk.v1.Volume or its name."""
    name = getattr(volume, "name", volume)
    if not isinstance(name, str):
        raise TypeError(f"volume: a Volume or its name (volumes/...), not {type(volume).__name__}")
    return name
