"""Predictive golf-swing simulation with flexible shafts, from Python.

The functions are the `swingsim` command line's commands. Each returns what the command prints
with `--json`, as plain dicts with the same field names and bit-identical numbers; a swing's
dict also holds its time series under `"series"`, as NumPy arrays. A failure raises a
`swingsim.errors` exception with the command's message. The computation runs with the GIL
released, so threads can run several calls at once.

    import swingsim
    blue = swingsim.optimize("blue")
    print(blue["clubhead_speed_mps"], blue["carry_m"])

Models are files: `model=None` is the golfer of the repository the module was built from
(`model-spec/models/golfer.json`), a path another model file, and a `Model` from
`load_model` names its file.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from .errors import InputError, ModelError, RunError, SwingError, SwingsimError

__all__ = [
    "Model",
    "load_model",
    "read_timings",
    "simulate",
    "optimize",
    "compare",
    "fit",
    "ball",
    "flight",
    "shaft",
    "SwingsimError",
    "InputError",
    "ModelError",
    "RunError",
    "SwingError",
]

PathLike = Union[str, "os.PathLike[str]"]


@dataclass(frozen=True)
class Model:
    """A model file, read and checked: its path, name, torque generators and shaft."""

    path: str
    name: str
    generators: Tuple[str, ...]
    shaft: Optional[str]


ModelArg = Union[None, PathLike, Model]


def _model_path(model: ModelArg) -> Optional[str]:
    if model is None:
        return None
    if isinstance(model, Model):
        return model.path
    if isinstance(model, (str, os.PathLike)):
        return os.fspath(model)
    raise TypeError(f"model must be a path, a swingsim.Model or None, not {type(model).__name__}")


def _floats(name: str, values: Sequence[float]) -> List[float]:
    if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
        raise TypeError(f"{name} must be a sequence of numbers, not {type(values).__name__}")
    return list(values)


def _names(name: str, values: Union[None, str, Sequence[str]]) -> List[str]:
    if values is None:
        return []
    if isinstance(values, str):
        return [values]
    return [os.fspath(v) if isinstance(v, os.PathLike) else v for v in values]


def _restarts(restarts: Optional[int]) -> Optional[int]:
    if isinstance(restarts, int) and not isinstance(restarts, bool) and restarts < 0:
        raise InputError(f"restarts must be 0 or more, got {restarts}")
    return restarts


def _with_arrays(swing: Dict[str, Any]) -> Dict[str, Any]:
    series = swing["series"]
    for key, value in series.items():
        if key != "coordinates":
            series[key] = np.asarray(value, dtype=np.float64)
    return swing


def load_model(path: Optional[PathLike] = None) -> Model:
    """Reads and checks a model file (the default golfer for `None`).

    Raises `ModelError` (with `file` and `path`) for a file that cannot be read or is
    invalid, or whose gravity does not pull the ball down."""
    info = _native.load_model(None if path is None else os.fspath(path))
    return Model(
        path=os.fspath(info["path"]),
        name=info["name"],
        generators=tuple(info["generators"]),
        shaft=info["shaft"],
    )


def read_timings(path: PathLike, model: ModelArg = None) -> List[float]:
    """The timings in a timings file (an array, or an object with a `timings` array, as
    `optimize --save` writes), checked for the model's generators."""
    return _native.read_timings(os.fspath(path), _model_path(model))


def simulate(
    timings: Union[Sequence[float], PathLike], shaft: str = "blue", *, model: ModelArg = None
) -> Dict[str, Any]:
    """One swing with given timings: `swingsim simulate --json`.

    `timings` are [t_on, t_off] per generator (s), flat, or a timings file; `shaft` a
    simulator's name (green, orange, red, blue, rigid) or a shaft file (`.json`). Returns the
    swing's fields and its time series under `"series"`: `t` (s), `q` and `u` (one column per
    coordinate, named in `coordinates`), `torques`, `clubhead_speed_mps`, `face_centre_m` and
    `tip_deflection_m`, NumPy arrays."""
    path = _model_path(model)
    if isinstance(timings, (str, os.PathLike)):
        values = _native.read_timings(os.fspath(timings), path)
    else:
        values = _floats("timings", timings)
    return _with_arrays(_native.simulate(values, shaft, path))


def optimize(
    shaft: str = "blue",
    *,
    model: ModelArg = None,
    start: Union[None, Sequence[float], PathLike] = None,
    objective: str = "clubhead",
    lateral_weight: float = 1.0,
    optimizer: str = "cobyla",
    restarts: Optional[int] = None,
    tol_x_s: Optional[float] = None,
    tol_fun: Optional[float] = None,
) -> Dict[str, Any]:
    """One shaft's timings optimised: `swingsim optimize --json`.

    `objective` is `"clubhead"` (the paper's M, eq. 3) or `"carry"` (carry minus
    `lateral_weight` times the lateral deviation); `optimizer` `"cobyla"`, `"sqp"` or `"nelder-mead"`
    (whose `restarts`, `tol_x_s` and `tol_fun` default to 5, 1e-4 s and 1e-4). `start` is the
    first timings (a sequence or a timings file; default the proximal-to-distal sequence).
    Returns the best swing as `simulate` does, with the optimiser's counts."""
    path = _model_path(model)
    if isinstance(start, (str, os.PathLike)):
        first: Optional[List[float]] = _native.read_timings(os.fspath(start), path)
    else:
        first = None if start is None else _floats("start", start)
    swing = _native.optimize(
        shaft, path, first, objective, lateral_weight, optimizer, _restarts(restarts), tol_x_s, tol_fun
    )
    return _with_arrays(swing)


def compare(
    shafts: Union[None, str, Sequence[str]] = None,
    *,
    shaft_files: Sequence[PathLike] = (),
    model: ModelArg = None,
    objective: str = "clubhead",
    lateral_weight: float = 1.0,
    optimizer: str = "cobyla",
    restarts: Optional[int] = None,
    tol_x_s: Optional[float] = None,
    tol_fun: Optional[float] = None,
) -> List[Dict[str, Any]]:
    """The shafts optimised in parallel: `swingsim compare --json`, one dict per shaft (the
    four flexible shafts by default). The settings are `optimize`'s."""
    swings = _native.compare(
        _names("shafts", shafts),
        [os.fspath(f) for f in shaft_files],
        _model_path(model),
        objective,
        lateral_weight,
        optimizer,
        _restarts(restarts),
        tol_x_s,
        tol_fun,
    )
    return [_with_arrays(s) for s in swings]


def fit(
    strengths: Sequence[float] = (0.8, 1.0, 1.2),
    shafts: Union[None, str, Sequence[str]] = None,
    *,
    model: ModelArg = None,
    objective: str = "clubhead",
    lateral_weight: float = 1.0,
    optimizer: str = "cobyla",
    restarts: Optional[int] = None,
    tol_x_s: Optional[float] = None,
    tol_fun: Optional[float] = None,
) -> List[Dict[str, Any]]:
    """Golfers of other strengths (every Tm scaled by each factor, 0.25 to 3): every shaft (a
    simulator's name or a shaft file) optimised for every golfer, as `swingsim fit`'s
    `fit.json`: per golfer its `strength`, `best_shaft` and `shafts` (one swing dict each)."""
    golfers = _native.fit(
        _floats("strengths", strengths),
        _names("shafts", shafts),
        _model_path(model),
        objective,
        lateral_weight,
        optimizer,
        _restarts(restarts),
        tol_x_s,
        tol_fun,
    )
    for golfer in golfers:
        golfer["shafts"] = [_with_arrays(s) for s in golfer["shafts"]]
    return golfers


def ball(
    speed_mps: float,
    loft_deg: float,
    *,
    attack_deg: float = 0.0,
    face_deg: float = 0.0,
    path_deg: float = 0.0,
    contact_toe_m: float = 0.0,
    contact_up_m: float = 0.0,
    bulge_m: Optional[float] = None,
    roll_m: Optional[float] = None,
    model: ModelArg = None,
) -> Dict[str, float]:
    """Impact and flight from the clubhead's conditions at impact: `swingsim ball --json`
    (angles in degrees, positive open/right and up; a flat face unless `bulge_m`/`roll_m`)."""
    return _native.ball(
        speed_mps,
        loft_deg,
        attack_deg,
        face_deg,
        path_deg,
        contact_toe_m,
        contact_up_m,
        bulge_m,
        roll_m,
        _model_path(model),
    )


def flight(
    ball_speed_mps: float,
    launch_deg: float,
    backspin_rpm: float,
    *,
    direction_deg: float = 0.0,
    sidespin_rpm: float = 0.0,
    model: ModelArg = None,
) -> Dict[str, float]:
    """The ball's flight alone from launch conditions: `swingsim flight --json` (direction
    positive right of the target, sidespin positive curving right)."""
    return _native.flight(
        ball_speed_mps, launch_deg, direction_deg, backspin_rpm, sidespin_rpm, _model_path(model)
    )


def shaft(name: PathLike) -> Dict[str, Any]:
    """A shaft's spec-sheet figures: `swingsim shaft NAME --json` for a shipped shaft (green,
    orange, red, blue) or a shaft file: mass, balance point, EI at the butt, middle and tip,
    frequency on a 5 in clamp, torque and bend point."""
    return _native.shaft(os.fspath(name))
