"""qsddre.fly: the closed loop agrees with the regulation binary byte for
byte, scenarios from files and dicts, and bad scenarios raise the binaries'
messages."""

import json
import pathlib

import numpy as np
import pytest

import qsddre
from conftest import run_binary


def quick_regulation():
    """The regulation scenario as `regulation --quick` flies it (250 Hz control, 50 Hz log)."""
    scenario = json.loads(pathlib.Path(qsddre.builtin_scenario("regulation")).read_text())
    scenario["control_rate_hz"] = 250.0
    scenario["log_rate_hz"] = 50.0
    return scenario


def test_sddre_flight_matches_the_regulation_binary_byte_for_byte(tmp_path):
    code, _, err = run_binary("regulation", "--out", tmp_path / "out", "--quick", "--no-plots", "--controller", "sddre")
    assert code == 0, err
    flight = qsddre.fly(quick_regulation(), controller="sddre", csv=True)
    written = (tmp_path / "out" / "regulation_sddre.csv").read_text()
    assert flight["csv"] == written
    header = written.splitlines()[0].split(",")
    assert list(flight["columns"]) == header
    table = np.loadtxt(tmp_path / "out" / "regulation_sddre.csv", delimiter=",", skiprows=1)
    for index, name in enumerate(header):
        # The CSV keeps 12 significant digits (TimeSeries::to_csv): the arrays are the unrounded values.
        np.testing.assert_allclose(flight["columns"][name], table[:, index], rtol=5e-12, atol=1e-300)


def test_flight_result_is_complete():
    flight = qsddre.fly(qsddre.builtin_scenario("regulation"), controller="sddre")
    assert flight["status"] == "completed" and flight["message"] == ""
    assert flight["plant"] == "quaternion" and flight["solver_failures"] == 0
    assert flight["control_steps"] == 10000  # 10 s at 1 kHz
    t = flight["columns"]["t_s"]
    assert t[0] == 0.0 and t[-1] == pytest.approx(10.0, abs=1e-12)
    # Table I: the regulation reaches (-2, 3, 1.5) m; the paper's SDDRE error is 4.69 mm.
    assert flight["metrics"]["position_error_mm"] < 20.0
    assert flight["csv"] is None


def test_overrides_and_the_euler_controllers():
    flight = qsddre.fly(quick_regulation(), controller="pd", integrator="cvode")
    assert flight["plant"] == "euler" and flight["status"] == "completed"
    sdre = qsddre.fly(quick_regulation(), controller="sddre", solver="steady-state")
    sdre_named = qsddre.fly(quick_regulation(), controller="sdre")
    np.testing.assert_array_equal(sdre["columns"]["x_m"], sdre_named["columns"]["x_m"])  # sdre = sddre with steady-state


def test_bad_scenarios_raise_the_binaries_message(tmp_path):
    scenario = quick_regulation()
    scenario["tf_s"] = -1.0
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(scenario))
    code, _, err = run_binary("regulation", "--out", tmp_path / "out", "--scenario", path)
    assert code == 2
    with pytest.raises(qsddre.InputError) as from_file:
        qsddre.fly(path)
    assert str(from_file.value) in err
    assert "/tf_s" in str(from_file.value)
    assert not (tmp_path / "out").exists()
    with pytest.raises(qsddre.InputError) as from_dict:
        qsddre.fly(scenario)
    assert str(from_dict.value) == str(from_file.value).replace(str(path), "dict")
    del scenario["tf_s"]
    with pytest.raises(qsddre.InputError, match="tf_s"):
        qsddre.fly(scenario)


def test_unknown_names_are_named():
    with pytest.raises(qsddre.InputError, match=r"/sddre/translation_solver: unknown .*valid choices"):
        qsddre.fly(quick_regulation(), solver="no-such-solver")
    with pytest.raises(qsddre.InputError, match=r"/integrator: unknown .*valid choices"):
        qsddre.fly(quick_regulation(), integrator="euler")
    with pytest.raises(qsddre.InputError, match=r"/controllers/0: unknown .*valid choices"):
        qsddre.fly(quick_regulation(), controller="lqr")
    with pytest.raises(qsddre.InputError, match="cannot be read"):
        qsddre.fly("/nonexistent/scenario.json")
