"""Sensitivity (Morris, Sobol) and calibration (least squares with hold-out, covariance, MCMC): the estimators against
analytic values, the calibration's confidence intervals against their coverage on synthetic data, the design run
locally and on Dask alike."""

import math

import numpy as np
import pytest

import rbsim
from rbsim import calibrate as cal
from rbsim import sensitivity as sa

SOBOL_SAMPLES = 4096  # per matrix: 4096 x (3 + 2) Ishigami evaluations


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_sobol_indices_of_ishigami_within_0_02_of_the_analytic_values(seed):
    exact = sa.ishigami_indices()
    design = sa.saltelli_design(3, SOBOL_SAMPLES, seed)
    est = sa.sobol_indices(sa.ishigami(design), 3, bootstrap=100, seed=seed)
    assert np.max(np.abs(est["S1"] - exact["S1"])) < 0.02, est["S1"]
    assert np.max(np.abs(est["ST"] - exact["ST"])) < 0.02, est["ST"]
    # the bootstrap intervals hold the estimates and are not degenerate
    assert np.all(est["S1_low"] < est["S1"]) and np.all(est["S1"] < est["S1_high"])
    assert np.all(est["ST_low"] < est["ST"]) and np.all(est["ST"] < est["ST_high"])
    # the total-effect ranking x1 > x2 > x3 (0.558, 0.442, 0.244)
    assert list(np.argsort(-est["ST"])) == [0, 1, 2]


def test_morris_elementary_effects_of_ishigami_match_their_expectation():
    """Morris at 4 levels (step 2/3 of each range): E|EE| per unit cube is 7 * 0.75 / (2/3) = 7.875 for x2 (exact at
    every step), 0.866 (1 + 0.1 E[z3^4]) / (2/3) = 7.704 for x1 and 0.1 (pi^4 - (pi/3)^4) 0.433 / (2/3) = 6.249 for
    x3 over the design's levels. Morris screens x3 as the least influential; x1 and x2 lie within 2 % of each other
    (the total indices 0.558 and 0.442 separate them; a fixed step cannot)."""
    points, moved = sa.morris_design(3, 4000, levels=4, seed=3)
    ix = sa.morris_indices(points, moved, sa.ishigami(points))
    assert ix["mu_star"][1] == pytest.approx(7.875, rel=1e-12)
    assert ix["mu_star"][0] == pytest.approx(7.704, rel=0.03)
    assert ix["mu_star"][2] == pytest.approx(6.249, rel=0.05)
    assert int(np.argmin(ix["mu_star"])) == 2
    assert np.all(ix["effects"] == 4000)
    # x3 acts only through its interaction with x1: its effects' spread exceeds their mean
    assert ix["sigma"][2] > ix["mu_star"][2]


def test_morris_design_moves_each_input_once_per_trajectory_on_the_grid():
    points, moved = sa.morris_design(5, 7, levels=6, seed=1)
    assert points.shape == (7 * 6, 5)
    grid = np.arange(6) / 5
    assert np.all(np.min(np.abs(points[:, :, None] - grid[None, None, :]), axis=2) < 1e-12)
    for t in range(7):
        steps = moved[t * 6 + 1:(t + 1) * 6]
        assert sorted(steps) == list(range(5))
        diff = np.abs(np.diff(points[t * 6:(t + 1) * 6], axis=0))
        assert np.allclose(diff.max(axis=1), 6 / 10)


def test_inputs_parse_and_refuse_bad_ranges():
    i = sa.parse_input("lubricant.temperature=30:50 degC")
    assert (i.key, i.low, i.high, i.unit, i.log) == ("lubricant.temperature", 30.0, 50.0, "degC", False)
    assert sa.parse_input("slip.damping=1e-3:1e-1 log").log
    with pytest.raises(rbsim.InputError) as e:
        sa.parse_input("operating.radial_load=5:1 kN")
    assert e.value.key == "operating.radial_load"
    with pytest.raises(rbsim.InputError):
        sa.parse_input("operating.radial_load")


def pair_case():
    return rbsim.Case.example("p2_spindle_pair")


def test_sobol_on_a_case_threads_and_dask_give_the_same_indices():
    inputs = [sa.Input("losses.spin_friction_coefficient", 0.005, 0.02),
              sa.Input("losses.rolling_friction_length", 0.0001, 0.0004, "mm"),
              sa.Input("lubricant.temperature", 30.0, 50.0, "degC")]
    local = sa.analyse(pair_case(), inputs, ["losses.total_W"], samples=32, seed=5, threads=2)
    assert local.failed == 0 and local.evaluations == 32 * 5
    st = local.indices["losses.total_W"]["ST"]
    assert np.all(np.isfinite(st)) and np.all(st >= -0.05)
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        remote = sa.analyse(pair_case(), inputs, ["losses.total_W"], samples=32, seed=5, client=client)
    np.testing.assert_array_equal(local.values, remote.values)
    np.testing.assert_array_equal(local.indices["losses.total_W"]["ST"], remote.indices["losses.total_W"]["ST"])


def test_evaluate_runs_a_design_point_by_point():
    frame = rbsim.evaluate(pair_case(), {"operating.inner_ring_speed": ([2000, 6000, 4000], "rpm"),
                                         "lubricant.temperature": ["30 degC", "40 degC", "50 degC"]}, threads=2)
    assert list(frame["operating.inner_ring_speed_rpm"]) == [2000, 6000, 4000]
    for row in range(3):
        one = pair_case().set("operating.inner_ring_speed", f"{[2000, 6000, 4000][row]} rpm") \
            .set("lubricant.temperature", f"{[30, 40, 50][row]} degC").run()
        assert frame["losses.total_W"][row] == pytest.approx(one["losses"]["total_W"], rel=1e-12)
    with pytest.raises(rbsim.InputError):
        rbsim.evaluate(pair_case(), {"operating.inner_ring_speed": ([1, 2], "rpm"),
                                     "lubricant.temperature": ([30], "degC")})


# -- calibration ------------------------------------------------------------------------------------------------

# P2's pair with two free inputs the measurements can tell apart: the spin friction coefficient (the spin loss is
# proportional to it) and the oil temperature (the viscous drag, most of the total, follows the viscosity).
TRUE = {"losses.spin_friction_coefficient": 0.012, "lubricant.temperature": 38.0}
SPEEDS = [2000, 6000, 10000]
OUTPUTS = ["losses.total_W", "losses.by_source_W.spin"]
FREE = [sa.Input("losses.spin_friction_coefficient", 0.001, 0.05), sa.Input("lubricant.temperature", 20, 60, "degC")]


def synthetic(seed, relative_noise=0.02):
    """Measured total and spin losses of the P2 pair at three speeds: rbsim's own outputs at TRUE plus Gaussian
    noise of 2 % (one measurement per output and speed)."""
    n = len(SPEEDS)
    frame = rbsim.evaluate(pair_case(), {"losses.spin_friction_coefficient": [TRUE[FREE[0].key]] * n,
                                         "lubricant.temperature": ([TRUE[FREE[1].key]] * n, "degC"),
                                         "operating.inner_ring_speed": (SPEEDS, "rpm")})
    rng = np.random.default_rng(seed)
    data, exact = [], []
    for output in OUTPUTS:
        for y, v in zip(frame[output].to_numpy(), SPEEDS):
            s = relative_noise * y
            data.append(cal.Measurement(output, float(y + s * rng.standard_normal()), float(s),
                                        {"operating.inner_ring_speed": f"{v} rpm"}))
            exact.append(y)
    return data, np.array(exact)


def test_calibration_confidence_intervals_cover_the_true_inputs():
    """30 synthetic data sets: the 95 % intervals hold the true inputs in about 95 % of them (at least 80 %: the
    binomial probability of fewer than 25 of 30 at p = 0.95 is 1.6 %), and the normalised errors have a mean square
    near 1 (not inflated intervals that always cover)."""
    case = pair_case()
    covered = np.zeros(2)
    z2 = []
    runs = 30
    for seed in range(runs):
        data, _ = synthetic(seed)
        fit = cal.calibrate(case, FREE, data, threads=2)
        assert fit.success, fit.message
        for a, i in enumerate(FREE):
            low, high = fit.interval(i.key)
            covered[a] += low <= TRUE[i.key] <= high
            z2.append(((fit.values[i.key] - TRUE[i.key]) / fit.stderr[i.key]) ** 2)
    assert np.all(covered >= 25), covered
    assert 0.4 < np.mean(z2) < 2.0, np.mean(z2)


def test_calibration_names_its_data_and_predicts_the_holdout_within_its_band():
    """Fit on 2000 and 6000 rpm, predict 10 000 rpm (the hold-out) within the propagated band."""
    data, _ = synthetic(7)
    fitted = [m for m in data if m.condition["operating.inner_ring_speed"] != "10000 rpm"]
    held = [m for m in data if m.condition["operating.inner_ring_speed"] == "10000 rpm"]
    fit = cal.calibrate(pair_case(), FREE, fitted, holdout=held, threads=2)
    table = fit.holdout_table()
    assert len(fit.calibration) == 4 and len(fit.holdout) == 2
    assert list(table["condition"]) == ["operating.inner_ring_speed=10000 rpm"] * 2
    assert np.all(table["model_sigma"] > 0)
    assert table["within_95"].all(), table
    assert fit.dof == 2 and math.isfinite(fit.reduced_chi2)
    lines = fit.report_lines()  # the scripts' printout: one line per datum, named, with the band's verdict
    assert len(lines) == 6 and sum(line.startswith("  hold-out") for line in lines) == 2
    assert all("within the 95 % band" in line for line in lines if line.startswith("  hold-out"))


def test_calibration_posterior_by_mcmc_agrees_with_the_covariance():
    data, _ = synthetic(11)
    fit = cal.calibrate(pair_case(), FREE, data, threads=2)
    post = cal.calibrate(pair_case(), FREE, data, threads=2, mcmc_steps=300, seed=1)
    assert post.posterior is not None and post.posterior.shape[1] == 2
    for a, i in enumerate(FREE):
        mean, spread = np.mean(post.posterior[:, a]), np.std(post.posterior[:, a])
        assert abs(mean - fit.values[i.key]) < 1.0 * fit.stderr[i.key]
        assert 0.5 < spread / fit.stderr[i.key] < 2.0


def test_measurements_parse_and_refuse_bad_text():
    m = cal.parse_measured("losses.total_W=120±5@operating.inner_ring_speed=1000 rpm,lubricant.temperature=40 degC")
    assert (m.output, m.value, m.sigma) == ("losses.total_W", 120.0, 5.0)
    assert m.condition == {"operating.inner_ring_speed": "1000 rpm", "lubricant.temperature": "40 degC"}
    assert cal.parse_measured("losses.total_W=1.5e2+-3").sigma == 3.0
    for bad in ("losses.total_W=120", "losses.total_W=120±0", "=1±1"):
        with pytest.raises(rbsim.InputError):
            cal.parse_measured(bad)


def test_a_fit_that_ends_on_a_bound_says_so():
    """The true spin coefficient (0.012) lies below the range given: the fit ends on its lower bound and is flagged."""
    data, _ = synthetic(3)
    free = [sa.Input("losses.spin_friction_coefficient", 0.02, 0.05), FREE[1]]
    fit = cal.calibrate(pair_case(), free, data, threads=2)
    assert fit.at_bound == ["losses.spin_friction_coefficient"]
    assert not fit.trustworthy
    good = cal.calibrate(pair_case(), FREE, data, threads=2)
    assert good.at_bound == [] and good.trustworthy


@pytest.mark.parametrize("script", ["p2_sensitivity_calibration.py", "p3_sensitivity_calibration.py"])
def test_the_paper_studies_run(script, tmp_path):
    """The P2 and P3 studies of docs/validation.md run (small samples here; the documented numbers use the scripts'
    defaults) and state whether each hold-out prediction falls within its band."""
    import os
    import subprocess
    import sys

    root = os.path.join(os.path.dirname(__file__), "..", "..")
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(rbsim.__file__)))
    args = [sys.executable, "-W", "ignore", os.path.join(root, "scripts", script), "--samples", "16"]
    if script.startswith("p2"):
        args += ["--out", str(tmp_path)]
    r = subprocess.run(args, capture_output=True, text=True, cwd=root, env=env, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "## Sobol indices" in r.stdout and "hold-out" in r.stdout
    assert r.stdout.count("the 95 % band") >= 2


def test_the_report_shows_sensitivity_and_calibration_with_the_holdout(tmp_path):
    from rbsim import report, study_cli

    pair = rbsim.Case.example("p2_spindle_pair")
    case_file = tmp_path / "pair.toml"
    case_file.write_text(pair.to_toml())
    out = tmp_path / "study"
    assert study_cli.main(["sensitivity", str(case_file), "--input", "lubricant.temperature=30:50 degC", "--input",
                           "losses.spin_friction_coefficient=0.005:0.02", "--output", "losses.total_W",
                           "--samples", "8", "--out", str(out)]) == 0
    data, _ = synthetic(5)
    speed = "operating.inner_ring_speed"
    measured = [f"{m.output}={m.value}+-{m.sigma}@{speed}={m.condition[speed]}" for m in data]
    args = ["calibrate", str(case_file), "--free", "losses.spin_friction_coefficient=0.001:0.05", "--free",
            "lubricant.temperature=20:60 degC", "--out", str(out)]
    for k, spec in enumerate(measured):
        args += ["--holdout" if "10000 rpm" in spec else "--measured", spec]
    assert study_cli.main(args) == 0
    page = report.write_report(str(out))
    text = open(page, encoding="utf-8").read()
    assert 'id="sensitivity"' in text and 'id="calibration"' in text
    assert "Hold-out data (predicted, not fitted)" in text and "Calibration data (fitted)" in text
    assert (out / "report_files" / "sensitivity_0.png").exists() and (out / "report_files" / "calibration.png").exists()


def test_the_p1_ranking_runs():
    """scripts/p1_sensitivity.py at its smallest sample (8 x 6 runs of the 3 h coupled transient, ~20 s)."""
    import os
    import subprocess
    import sys

    root = os.path.join(os.path.dirname(__file__), "..", "..")
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(rbsim.__file__)))
    r = subprocess.run([sys.executable, "-W", "ignore", os.path.join(root, "scripts", "p1_sensitivity.py"),
                        "--samples", "8"], capture_output=True, text=True, env=env, timeout=900)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "48 runs, 0 failed" in r.stdout and "outer_ring at 3 h" in r.stdout
