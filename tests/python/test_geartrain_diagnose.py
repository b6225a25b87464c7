"""geartrain.diagnose, synchronous_average and condition_indicators (MODEL.md §15): the Python side of the
diagnostics chain against hand-computed cases, the study's structure, and bad input as ValueError."""

import math

import numpy as np
import pytest

import geartrain


def test_averaging_and_indicators_of_hand_made_signals():
    # 3 cos 8θ + sin 4θ on 64 samples per revolution over 4 revolutions, plus order 10.5 (cancels over an even
    # number of revolutions): the average is 3 cos 8θ + sin 4θ, whose difference and residual are sin 4θ, FM4 =
    # NA4 = 1.5 (a sinusoid), ER = RMS(sin 4θ) / RMS(3 cos 8θ) = 1/3.
    angle = np.arange(4 * 64 + 1) * 2 * math.pi / 64
    signal = 3 * np.cos(8 * angle) + np.sin(4 * angle) + np.cos(10.5 * angle)
    tsa = geartrain.synchronous_average(signal, angle, 64)
    assert tsa["revolutions"] == 4
    theta = np.arange(64) * 2 * math.pi / 64
    np.testing.assert_allclose(tsa["average"], 3 * np.cos(8 * theta) + np.sin(4 * theta), atol=1e-12)
    ci = geartrain.condition_indicators(tsa["average"], 8)
    assert ci["FM4"] == pytest.approx(1.5, abs=1e-9)
    assert ci["NA4"] == pytest.approx(1.5, abs=1e-9)
    assert ci["ER"] == pytest.approx(1 / 3, abs=1e-12)
    # an impulse of 8 at sample 0 (the derivation: model/src/analysis/diagnostics/tests.rs): FM4 = 53 902 / 5 476,
    # NA4 = 152 against the healthy variance 1/2
    faulty = tsa["average"].copy()
    faulty[0] += 8.0
    ci = geartrain.condition_indicators(faulty, 8, healthy=[tsa["average"]])
    assert ci["FM4"] == pytest.approx(53_902 / 5_476, abs=1e-9)
    assert ci["NA4"] == pytest.approx(152.0, abs=1e-9)


def test_bad_signals_raise_value_error_naming_the_variable():
    angle = np.linspace(0, 20, 100)
    with pytest.raises(ValueError, match="`angle`"):
        geartrain.synchronous_average(np.ones(100), angle[::-1], 16)
    bad = np.ones(100)
    bad[3] = np.nan
    with pytest.raises(ValueError, match=r"`signal`\[3\] = NaN"):
        geartrain.synchronous_average(bad, angle, 16)
    with pytest.raises(ValueError, match="healthy_runs"):
        geartrain.diagnose(healthy_runs=5)


def test_diagnose_returns_bands_and_detection_lengths():
    study = geartrain.diagnose(crack_steps=3, revolutions=4, transient_periods=116)
    assert study["deepest_crack_mm"] == pytest.approx(1.5010, abs=1e-3)
    (condition,) = study["conditions"]
    assert (condition["motor_hz"], condition["load"]) == (40.0, 1.0)
    force = condition["sensors"]["F_I"]
    assert set(condition["sensors"]) == {"F_I", "alpha_I1", "w_ripple_I1"}
    np.testing.assert_allclose(force["crack_mm"], np.arange(4) * study["deepest_crack_mm"] / 3)
    for name in study["indicators"]:
        healthy = force["healthy"][name]
        assert healthy.shape == (20,)
        band = force["band"][name]
        assert band["mean"] == pytest.approx(healthy.mean())
        assert band["std"] == pytest.approx(healthy.std(ddof=1))
        assert band["upper"] == pytest.approx(band["mean"] + 3 * band["std"])
    # at q_max FM4 of the mesh force is outside its healthy band, and so detected
    assert force["sweep"]["FM4"][-1] > force["band"]["FM4"]["upper"]
    assert force["detection_mm"]["FM4"] is not None


def test_detection_applies_the_band_rule():
    # healthy 1, 2, 3: mean 2, sample σ 1, band 2 ∓ 3 = [-1, 5]; the sweep leaves it at 1 mm (6), is back at 2 mm
    # (4, inside) and stays outside from 3 mm (7)
    d = geartrain.detection([1.0, 2.0, 3.0], [0.0, 1.0, 2.0, 3.0], [2.0, 6.0, 4.0, 7.0])
    assert (d["mean"], d["std"], d["lower"], d["upper"], d["runs"]) == (2.0, 1.0, -1.0, 5.0, 3)
    assert (d["detection_mm"], d["sustained_detection_mm"]) == (1.0, 3.0)
    assert geartrain.detection([1.0, 2.0, 3.0], [0.0, 1.0], [2.0, 3.0])["detection_mm"] is None
    with pytest.raises(ValueError, match="healthy indicator values"):
        geartrain.detection([1.0, 2.0], [0.0], [1.0])
