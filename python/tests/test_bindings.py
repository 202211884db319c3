"""The bindings against the `swingsim` command line: the same inputs give the same fields, bit
for bit, and the same errors with the same messages."""

from __future__ import annotations

import csv
import json
import math
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import swingsim
from swingsim.errors import InputError, ModelError, SwingError

from conftest import REPO, assert_bitwise, without_series

GOLFER = REPO / "model-spec" / "models" / "golfer.json"


@pytest.fixture(scope="module")
def rigid():
    return swingsim.optimize("rigid")


def test_optimize_is_the_cli_s(cli, rigid):
    assert_bitwise(without_series(rigid), cli.json("optimize", "--shaft", "rigid"))


def test_optimize_for_carry_is_the_cli_s(cli):
    ours = swingsim.optimize("rigid", objective="carry", lateral_weight=2.0)
    theirs = cli.json("optimize", "--shaft", "rigid", "--objective", "carry",
                      "--lateral-weight", "2")
    assert_bitwise(without_series(ours), theirs)


def test_simulate_and_its_series_are_the_cli_s(cli, rigid, tmp_path):
    timings = tmp_path / "timings.json"
    timings.write_text(json.dumps({"timings": rigid["timings"]}))
    out = tmp_path / "out"
    theirs = cli.json("simulate", "--shaft", "rigid", "--timings", str(timings), "--out", str(out))
    ours = swingsim.simulate(rigid["timings"], "rigid")
    assert_bitwise(without_series(ours), theirs)
    assert_bitwise(without_series(swingsim.simulate(timings, "rigid")), theirs)
    with open(out / "rigid_timeseries.csv") as f:
        rows = list(csv.reader(f))
    header, table = rows[0], np.array([[float(x) for x in r] for r in rows[1:]])
    s = ours["series"]
    n = len(s["coordinates"])
    ours_table = np.column_stack(
        [s["t"], s["q"], s["u"], s["torques"], s["clubhead_speed_mps"], s["face_centre_m"],
         s["tip_deflection_m"]]
    )
    assert len(header) == 1 + 3 * n + 5
    assert ours_table.shape == table.shape
    # Bitwise: the CSV prints each number in its shortest exact form.
    assert (ours_table.view(np.uint64) == table.view(np.uint64)).all()
    assert s["q"].shape == (len(s["t"]), n)


def test_compare_is_the_cli_s(cli, tmp_path):
    theirs = cli.json_lines("compare", "--shaft", "rigid", "--out", str(tmp_path))
    ours = swingsim.compare("rigid")
    assert_bitwise([without_series(s) for s in ours], theirs)


def test_fit_is_the_cli_s(cli, tmp_path):
    theirs = cli.json_lines("fit", "--strength", "0.8,1.1", "--shaft", "rigid",
                            "--out", str(tmp_path))
    ours = swingsim.fit([0.8, 1.1], "rigid")
    for golfer in ours:
        golfer["shafts"] = [without_series(s) for s in golfer["shafts"]]
    assert_bitwise(ours, theirs)


def test_ball_flight_and_shaft_are_the_cli_s(cli):
    assert_bitwise(
        swingsim.ball(45.0, 12.0, attack_deg=-1.5, face_deg=0.7, bulge_m=0.3),
        cli.json("ball", "--speed-mps", "45", "--loft-deg", "12", "--attack-deg", "-1.5",
                 "--face-deg", "0.7", "--bulge-m", "0.3"),
    )
    assert_bitwise(
        swingsim.flight(65.0, 12.0, 2800.0, sidespin_rpm=-300.0),
        cli.json("flight", "--ball-speed-mps", "65", "--launch-deg", "12",
                 "--backspin-rpm", "2800", "--sidespin-rpm", "-300"),
    )
    assert_bitwise(swingsim.shaft("blue"), cli.json("shaft", "blue"))
    blue = REPO / "model-spec" / "models" / "shafts" / "blue.json"
    assert_bitwise(swingsim.shaft(blue), cli.json("shaft", str(blue)))


def test_load_model_finds_the_cli_s_golfer():
    model = swingsim.load_model()
    assert Path(model.path).resolve() == GOLFER.resolve()
    assert len(model.generators) == 4 and model.shaft == "blue"
    assert swingsim.load_model(GOLFER) == swingsim.Model(
        str(GOLFER), model.name, model.generators, model.shaft
    )


def test_a_missing_model_is_a_model_error_with_the_cli_s_message(cli, tmp_path):
    missing = tmp_path / "missing.json"
    with pytest.raises(ModelError) as raised:
        swingsim.optimize("rigid", model=missing)
    assert str(raised.value) == cli.error("optimize", "--shaft", "rigid", "--model", str(missing))
    assert raised.value.file == str(missing) and raised.value.path == "$"


def test_an_invalid_model_names_the_file_and_json_path(cli, tmp_path):
    model = json.loads(GOLFER.read_text())
    model["gravity_mps2"] = [0.0, 0.0, 9.81]
    bad = tmp_path / "golfer.json"
    bad.write_text(json.dumps(model))
    (tmp_path / "shafts").symlink_to(GOLFER.parent / "shafts")
    with pytest.raises(ModelError) as raised:
        swingsim.load_model(bad)
    assert raised.value.path == "$.gravity_mps2" and raised.value.file == str(bad)
    assert str(raised.value) == cli.error("flight", "--ball-speed-mps", "60", "--launch-deg",
                                          "10", "--backspin-rpm", "2500", "--model", str(bad))


def test_bad_settings_are_input_errors_with_the_cli_s_message(cli):
    with pytest.raises(InputError) as raised:
        swingsim.flight(float("nan"), 12.0, 2800.0)
    assert str(raised.value) == cli.error("flight", "--ball-speed-mps", "nan", "--launch-deg",
                                          "12", "--backspin-rpm", "2800")
    with pytest.raises(InputError) as raised:
        swingsim.optimize("wood")
    assert str(raised.value) == cli.error("optimize", "--shaft", "wood")
    with pytest.raises(InputError) as raised:
        swingsim.optimize("rigid", objective="carry", lateral_weight=30.0)
    assert str(raised.value) == cli.error("optimize", "--shaft", "rigid", "--objective", "carry",
                                          "--lateral-weight", "30")
    with pytest.raises(ValueError, match="objective"):
        swingsim.optimize("rigid", objective="distance")


def test_nan_timings_are_an_input_error():
    timings = [0.0, 0.1, 0.0, 0.1, math.nan, 0.2, 0.0, 0.2]
    with pytest.raises(InputError, match="invalid timings"):
        swingsim.simulate(timings, "rigid")
    with pytest.raises(InputError, match="invalid timings"):
        swingsim.simulate(timings[:3], "rigid")


def test_wrong_types_are_type_errors():
    with pytest.raises(TypeError):
        swingsim.ball("fast", 12.0)
    with pytest.raises(TypeError):
        swingsim.simulate([0.0, "0.1"] * 4, "rigid")
    with pytest.raises(TypeError):
        swingsim.optimize("rigid", model=3)
    with pytest.raises(TypeError):
        swingsim.optimize("rigid", restarts="5", optimizer="nelder-mead")
    with pytest.raises(InputError, match="restarts"):
        swingsim.optimize("rigid", restarts=-1, optimizer="nelder-mead")


def test_a_swing_without_impact_is_a_swing_error_with_its_time():
    with pytest.raises(SwingError) as raised:
        swingsim.simulate([0.0] * 8, "rigid")
    assert raised.value.time_s is not None and raised.value.time_s > 0


def test_the_gil_is_released_while_rust_computes():
    span = {}

    def work():
        span["start"] = time.monotonic()
        # The blue shaft's optimisation: a second or more, long enough to count ticks in.
        swingsim.optimize("blue")
        span["end"] = time.monotonic()

    thread = threading.Thread(target=work)
    ticks = []
    thread.start()
    while thread.is_alive():
        ticks.append(time.monotonic())
    thread.join()
    inside = [t for t in ticks if span["start"] + 0.05 < t < span["end"] - 0.05]
    assert span["end"] - span["start"] > 0.2
    assert len(inside) > 1000
