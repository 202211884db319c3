"""Type stubs of the native module; `swingsim` wraps it with defaults and NumPy arrays."""

from typing import Any, Dict, List, Optional, Tuple

def load_model(path: Optional[str] = None) -> Dict[str, Any]: ...
def read_timings(path: str, model: Optional[str] = None) -> List[float]: ...
def simulate(timings: List[float], shaft: str, model: Optional[str] = None) -> Dict[str, Any]: ...
def optimize(
    shaft: str,
    model: Optional[str],
    start: Optional[List[float]],
    objective: str,
    lateral_weight: float,
    optimizer: str,
    restarts: Optional[int],
    tol_x_s: Optional[float],
    tol_fun: Optional[float],
) -> Dict[str, Any]: ...
def compare(
    shafts: List[str],
    shaft_files: List[str],
    model: Optional[str],
    objective: str,
    lateral_weight: float,
    optimizer: str,
    restarts: Optional[int],
    tol_x_s: Optional[float],
    tol_fun: Optional[float],
) -> List[Dict[str, Any]]: ...
def fit(
    strengths: List[float],
    shafts: List[str],
    model: Optional[str],
    objective: str,
    lateral_weight: float,
    optimizer: str,
    restarts: Optional[int],
    tol_x_s: Optional[float],
    tol_fun: Optional[float],
) -> List[Dict[str, Any]]: ...
def ball(
    speed_mps: float,
    loft_deg: float,
    attack_deg: float,
    face_deg: float,
    path_deg: float,
    contact_toe_m: float,
    contact_up_m: float,
    bulge_m: Optional[float],
    roll_m: Optional[float],
    model: Optional[str],
) -> Dict[str, float]: ...
def flight(
    ball_speed_mps: float,
    launch_deg: float,
    direction_deg: float,
    backspin_rpm: float,
    sidespin_rpm: float,
    model: Optional[str],
) -> Dict[str, float]: ...
def shaft(shaft: str) -> Dict[str, Any]: ...
def sweep_jobs(jobs: str) -> List[Tuple[int, str, str]]: ...
def sweep_finished(jobs: str, out: str) -> List[str]: ...
def sweep_job(jobs: str, line: int, id: str, spec: str) -> Tuple[str, bool]: ...
