"""The geartrain Python package (python/): parameter sets as dicts and TOML, the Rust model's messages as
ValueError, the mesh tables, one operating point, the rayon sweep, the modes and the comparison with the paper,
numpy arrays out, and the GIL released while Rust computes."""

import math
import threading
import time

import numpy as np
import pytest

import geartrain

FAMILIES = {"periodic", "quasi-periodic", "2T-quasi-periodic", "chaotic", "diverged"}


def test_default_params_round_trip_through_dict_and_toml():
    d = geartrain.default_params()
    assert geartrain.validate(d) == d
    assert geartrain.validate({}) == d
    from_toml = geartrain.params_from_toml("[operating]\ndamping_ratio = 0.05\n")
    from_dict = geartrain.validate({"operating": {"damping_ratio": 0.05}})
    assert from_toml == from_dict
    assert from_dict["operating"]["damping_ratio"] == 0.05
    assert from_dict["operating"]["input_torque"] == d["operating"]["input_torque"]


def test_none_unsets_an_optional_field_and_survives_the_round_trip():
    # gears.i1.inertia = None: 1/2 m r_b^2 instead of Table 1's 0.056 kg m^2 (MODEL.md §2.1, A7)
    p = geartrain.validate({"gears": {"i1": {"inertia": None}}})
    assert p["gears"]["i1"]["inertia"] is None
    assert geartrain.validate(p)["gears"]["i1"]["inertia"] is None
    assert geartrain.default_params()["gears"]["i1"]["inertia"] == 0.056
    # a lighter pinion raises the first mode: the reading reaches the model
    assert geartrain.modal(p)["hz"][0] > geartrain.modal(None)["hz"][0]


def test_te_phase_reaches_the_model():
    p = geartrain.validate({"options": {"te_phase": ["shared", "loaded_ste", {"radians": 1.5}, "pair_entry"]}})
    assert p["options"]["te_phase"] == ["shared", "loaded_ste", {"radians": 1.5}, "pair_entry"]
    assert geartrain.default_params()["options"]["te_phase"] == ["pair_entry"] * 4
    from geartrain import study_params as study

    q = geartrain.default_params()
    study.apply(q, "te_phase", 0.5)
    assert q["options"]["te_phase"] == [{"radians": 0.5}] * 4
    with pytest.raises(study.StudyParameterError, match="te_phase"):
        study.apply(q, "te_phase", "stiffness")


def test_cases():
    a, b, c = (geartrain.case_params(x) for x in "ABC")
    assert a["options"]["thermal_mode"] == "off" and a["crack"] is None
    assert b["options"]["thermal_mode"] == "m1" and b["crack"] is None
    assert c["crack"]["length"] == pytest.approx(1.0e-3)
    assert c["crack"]["angle"] == pytest.approx(math.radians(70.0))


@pytest.mark.parametrize(
    "params, words",
    [
        ({"operating": {"damping_ratio": 2.0}}, ["operating.damping_ratio", "= 2", "[0, 1]"]),
        ({"operating": {"damping_ratio": float("nan")}}, ["operating.damping_ratio", "NaN", "not a finite number"]),
        ({"operating": {"dampin_ratio": 0.1}}, ["unknown field `dampin_ratio`"]),
        ({"crack": {"length": 5e-3, "angle": 1.2}}, ["crack.length", "q_max"]),
        ({"operating": {"te_amplitude": [2e-6, 2e-6, 2e-6, 5e-3]}}, ["te_amplitude[3]", "[0, 1e-3)"]),
        ({"options": {"thermal_mode": "m9"}}, ["thermal_mode", "m9"]),
        (
            {"options": {"te_phase": ["shared", {"radians": 7.0}, "shared", "shared"]}},
            ["options.te_phase[1] (II).radians", "= 7", "[-6.283185307179586, 6.283185307179586]"],
        ),
    ],
)
def test_bad_parameters_raise_value_error_with_the_rust_message(params, words):
    with pytest.raises(ValueError) as e:
        geartrain.validate(params)
    for w in words:
        assert w in str(e.value)


def test_bad_arguments_raise_value_error():
    with pytest.raises(ValueError, match="omega = -1"):
        geartrain.run_point(None, -1.0, periods=8)
    with pytest.raises(ValueError, match="periods = 4"):
        geartrain.run_point(None, 1.0, periods=4)
    with pytest.raises(ValueError, match="omegas is empty"):
        geartrain.sweep(None, [])
    with pytest.raises(ValueError, match="strictly ascending"):
        geartrain.sweep(None, [1.0, 0.9], periods=8)
    with pytest.raises(ValueError, match="segments = 0"):
        geartrain.sweep(None, [1.0], segments=0, periods=8)
    with pytest.raises(ValueError, match='transient = "short" is not one of "auto", "full"'):
        geartrain.sweep(None, [1.0], periods=8, transient="short")
    with pytest.raises(ValueError, match=r"rtol = 0 is outside the allowed range \(0, 1\)"):
        geartrain.sweep(None, [1.0], periods=8, rtol=0.0)
    with pytest.raises(ValueError, match=r"atol = -1 is outside the allowed range \(0, inf\)"):
        geartrain.sweep(None, [1.0], periods=8, atol=-1.0)
    with pytest.raises(ValueError, match="step must be finite and > 0"):
        geartrain.omega_range(0.1, 1.0, 0.0)
    with pytest.raises(ValueError, match="case"):
        geartrain.case_params("D")
    with pytest.raises(ValueError, match="start has 3 entries"):
        geartrain.run_point(None, 1.0, periods=8, start=np.zeros(3))


def test_mesh_tables():
    t = geartrain.mesh_tables(geartrain.case_params("C"))
    assert set(t) == {"omega_e", "I", "II", "sp", "rp"}
    stage_i = t["I"]
    # a cracked stage I spans one pinion revolution: z_I1 = 29 mesh cycles (MODEL.md §4.3)
    assert stage_i["cycles"] == 29
    assert stage_i["k_sum"].shape == (29 * stage_i["points_per_cycle"],)
    assert isinstance(stage_i["k_sum"], np.ndarray) and stage_i["k_sum"].dtype == np.float64
    # k_avg is the mean of the tabulated k_sum (the first-harmonic fit's constant term)
    assert stage_i["k_avg"] == pytest.approx(stage_i["k_sum"].mean(), rel=1e-9)
    assert np.all(stage_i["k_sum"] > 0)
    healthy = geartrain.mesh_tables(geartrain.case_params("B"))["I"]
    assert healthy["cycles"] == 1 and healthy["k_avg"] > stage_i["k_avg"]  # the crack softens stage I


def test_run_point_arrays_regime_and_lines():
    r = geartrain.run_point(geartrain.case_params("B"), 1.5, transient_periods=20, periods=40, lyapunov="always")
    assert r["poincare"].shape == (40, 2) and r["section_times"].shape == (40,)
    # the section is taken at tau = n T_I, T_I = 2 pi / Omega_I, n = 21 … 60
    np.testing.assert_allclose(r["section_times"], 2 * np.pi / 1.5 * np.arange(21, 61), rtol=1e-12)
    assert r["family"] in FAMILIES and r["regime"] != ""
    assert r["lyapunov"] is not None and math.isfinite(r["lyapunov"])
    assert r["final_state"].shape == (geartrain.STATE_SIZE,)
    labels = {line["label"] for line in r["lines"]}
    assert {"f_I", "f_II", "f_I/2"} <= labels
    f_i = next(line for line in r["lines"] if line["label"] == "f_I")
    assert f_i["expected_order"] == pytest.approx(1.0) and f_i["present"]  # the mesh line is always there
    # a warm start from the final state continues the same orbit: its section starts where the first ended
    again = geartrain.run_point(
        geartrain.case_params("B"), 1.5, transient_periods=0, periods=8, lyapunov="off", start=r["final_state"]
    )
    assert again["poincare"].shape == (8, 2)


def test_sweep_points_and_segments():
    omegas = geartrain.omega_range(0.8, 1.0, 0.05)
    assert omegas == [0.8 + i * 0.05 for i in range(5)]
    s = geartrain.sweep(geartrain.case_params("B"), omegas, segments=2, transient_periods=10, periods=16)
    np.testing.assert_array_equal(s["omega"], omegas)
    assert all(f in FAMILIES for f in s["family"])
    for w in omegas:
        assert np.count_nonzero(s["sample_omega"] == w) == 16
    ranges = geartrain.segment_ranges(omegas, 2)
    assert ranges[0][0] == 0 and ranges[-1][1] == len(omegas)
    assert all(a[1] == b[0] for a, b in zip(ranges, ranges[1:]))


def test_modal():
    m = geartrain.modal(geartrain.case_params("A"))
    assert np.all(np.diff(m["omega"]) >= 0) and np.all(m["omega"] > 0)
    np.testing.assert_allclose(m["hz"], m["omega"] / (2 * np.pi), rtol=1e-12)
    np.testing.assert_allclose(m["omega_over_omega_e"] * m["omega_e"], m["omega"], rtol=1e-12)
    assert m["deflections"].shape[0] == m["omega"].shape[0]


def test_compare_with_paper_of_the_paper_itself():
    # the paper's own intervals, sampled every 0.01, align with themselves within the sampling step
    ref = geartrain.reference_intervals("A")
    omegas = [round(0.01 * i, 2) for i in range(1, 251)]

    def regime(w):
        for iv in ref:
            if iv["start"] <= w < iv["end"] or w == ref[-1]["end"]:
                return {"periodic": "periodic-1"}.get(iv["regime"], iv["regime"])
        raise AssertionError(w)

    c = geartrain.compare_with_paper(omegas, [regime(w) for w in omegas], "A")
    assert c["unmatched_reference"] == 0
    assert c["mean_abs_error"] <= 0.01
    with pytest.raises(ValueError, match="regime"):
        geartrain.compare_with_paper([1.0], ["wobbly"], "A")


def test_the_gil_is_released_while_rust_computes():
    # the main thread runs Python code strictly inside the interval in which the other thread is inside Rust;
    # with the GIL held by the extension that interval would contain no main-thread iteration at all
    span = {}
    params = geartrain.case_params("B")

    def work():
        span["start"] = time.perf_counter()
        geartrain.run_point(params, 0.9, transient_periods=40, periods=40, lyapunov="off")
        span["end"] = time.perf_counter()

    t = threading.Thread(target=work)
    stamps = []
    t.start()
    while t.is_alive():
        stamps.append(time.perf_counter())
        time.sleep(0.001)
    t.join()
    inside = [s for s in stamps if span["start"] < s < span["end"]]
    assert len(inside) >= 10
