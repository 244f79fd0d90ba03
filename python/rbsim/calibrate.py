"""What measurements say about the inputs a case cannot state: weighted least squares of chosen free inputs against
measured outputs (lmfit, Debian's python3-lmfit), the parameter covariance, predictions on hold-out measurements with
their bands, and optionally the posterior by MCMC (emcee, Debian's python3-emcee). docs/sensitivity.md.

A calibration always names its calibration data and its hold-out data: the fit sees only the first, the second is
predicted and compared.

    import rbsim
    from rbsim.calibrate import Measurement, calibrate
    fit = calibrate(rbsim.load("examples/p2_spindle_pair.toml"), ["losses.spin_friction_coefficient=0.001:0.1"],
                    [Measurement("losses.total_W", 120.0, 5.0, {"operating.inner_ring_speed": "1000 rpm"})],
                    holdout=[Measurement("losses.total_W", 800.0, 30.0, {"operating.inner_ring_speed": "10000 rpm"})])
    fit.values, fit.stderr, fit.holdout_table()
"""

from __future__ import annotations

import dataclasses
import math
import re
import time
from typing import Mapping, Sequence

import numpy as np

from . import api
from .sensitivity import Input, parse_input, require_set


@dataclasses.dataclass(frozen=True)
class Measurement:
    """A measured output (a summary path / sweep column) with its standard uncertainty, at the operating condition
    the case gets by ``condition`` (case keys -> case-file values, e.g. {"operating.inner_ring_speed": "1000 rpm"})."""

    output: str
    value: float
    sigma: float
    condition: Mapping[str, str] = dataclasses.field(default_factory=dict)
    label: str = ""

    def __post_init__(self):
        if not (math.isfinite(self.value) and math.isfinite(self.sigma) and self.sigma > 0.0):
            raise api._input_error(self.output,
                                   f"needs a finite value and sigma > 0 (got {self.value} ± {self.sigma})")


_MEASURED = re.compile(r"^\s*([^=@\s]+)\s*=\s*([-+0-9.eE]+)\s*(?:±|\+-|\+/-)\s*([0-9.eE+]+)\s*(?:@(.*))?$")


def parse_measured(spec: str) -> Measurement:
    """``"PATH=VALUE±SIGMA[@KEY=VALUE,KEY=VALUE]"`` (the CLI's --measured and --holdout; ``+-`` for ±), e.g.
    ``"losses.total_W=120±5@operating.inner_ring_speed=1000 rpm"``."""
    m = _MEASURED.match(spec)
    if not m:
        raise api._input_error("--measured", f"{spec!r} is not PATH=VALUE±SIGMA[@KEY=VALUE,...]")
    condition = {}
    for part in filter(None, (m.group(4) or "").split(",")):
        key, sep, value = part.partition("=")
        if not sep or not key.strip():
            raise api._input_error("--measured", f"condition {part!r} of {spec!r} is not KEY=VALUE")
        condition[key.strip()] = value.strip()
    return Measurement(m.group(1), float(m.group(2)), float(m.group(3)), condition)


class _Model:
    """The outputs of the measurements for given free input values: one rbsim design per call, one point per distinct
    operating condition (run in parallel), each with the free inputs set."""

    def __init__(self, case: api.Case, free: Sequence[Input], measurements: Sequence[Measurement], threads: int):
        self.case, self.free, self.threads = case, list(free), threads
        self.conditions: list[tuple] = []
        self.where: list[int] = []
        for m in measurements:
            key = tuple(sorted(m.condition.items()))
            if key not in self.conditions:
                self.conditions.append(key)
            self.where.append(self.conditions.index(key))
        self.outputs = [m.output for m in measurements]
        keys = sorted({k for cond in self.conditions for k, _ in cond})
        self.condition_values = {}
        for key in keys:  # every point sets every condition key: the case's own value where a condition omits it
            base = case.get(key)
            if base is None:
                raise api._input_error(key, "a measurement's condition names a key the case does not set")
            self.condition_values[key] = [dict(cond).get(key, base) for cond in self.conditions]
        self.evaluations = 0

    def __call__(self, theta: np.ndarray) -> np.ndarray:
        n = len(self.conditions)
        design = {i.key: (np.full(n, float(v)), i.unit) for i, v in zip(self.free, theta)}
        for key, values in self.condition_values.items():
            design[key] = [str(v) if not isinstance(v, str) else v for v in values]
        frame = api.evaluate(self.case, design, threads=self.threads)
        self.evaluations += n
        out = np.full(len(self.outputs), np.nan)
        for j, (point, output) in enumerate(zip(self.where, self.outputs)):
            if frame["status"][point] == "ok":
                if output not in frame.columns:
                    raise api._input_error(output, "is not a scalar output of this case (see `rbsim sweep`'s columns)")
                out[j] = frame[output][point]
        return out


@dataclasses.dataclass
class CalibrationResult:
    free: list[Input]
    values: dict[str, float]
    stderr: dict[str, float]
    covariance: np.ndarray
    chi2: float
    dof: int
    calibration: list[Measurement]
    fitted: np.ndarray
    holdout: list[Measurement]
    predicted: np.ndarray
    predicted_sigma: np.ndarray  # from the parameter covariance (linear propagation), or the posterior's spread
    posterior: np.ndarray | None
    evaluations: int
    seconds: float
    success: bool
    message: str
    at_bound: list[str]  # free inputs that ended on a bound of their range: the fit wants more than the range allows

    @property
    def trustworthy(self) -> bool:
        """Converged, inside every range, and the data determine every free input (finite standard errors)."""
        return self.success and not self.at_bound

    @property
    def reduced_chi2(self) -> float:
        return self.chi2 / self.dof if self.dof > 0 else float("nan")

    def interval(self, key: str, level: float = 0.95) -> tuple[float, float]:
        """The parameter's two-sided confidence interval (normal approximation)."""
        from scipy.stats import norm

        z = norm.ppf(0.5 + level / 2.0)
        return self.values[key] - z * self.stderr[key], self.values[key] + z * self.stderr[key]

    def _table(self, measurements, model, sigma_model):
        import pandas as pd

        rows = []
        for m, y, s in zip(measurements, model, sigma_model):
            total = math.hypot(s, m.sigma)
            rows.append({"output": m.output, "label": m.label or m.output,
                         "condition": ", ".join(f"{k}={v}" for k, v in m.condition.items()),
                         "measured": m.value, "sigma": m.sigma, "model": y, "model_sigma": s,
                         "z": (y - m.value) / total if total > 0 else float("nan"),
                         "within_95": bool(abs(y - m.value) <= 1.96 * total)})
        return pd.DataFrame(rows)

    def calibration_table(self):
        """The calibration data against the fit (model_sigma: the fit's propagated uncertainty)."""
        return self._table(self.calibration, self.fitted, np.zeros(len(self.fitted)))

    def holdout_table(self):
        """The hold-out data against the prediction; within_95: |model - measured| within 1.96 sqrt(s_model^2 +
        s_measured^2)."""
        return self._table(self.holdout, self.predicted, self.predicted_sigma)

    def report_lines(self, digits: int = 2) -> list[str]:
        """One line per calibration datum (measured -> fitted) and per hold-out datum (measured, predicted with its
        band, and whether it falls within the 95 % band), each named by its measurement's label."""
        lines = [f"  calibration {r.label}: measured {r.measured} -> fitted {r.model:.{digits}f}"
                 for r in self.calibration_table().itertuples()]
        lines += [f"  hold-out {r.label}: measured {r.measured} ± {r.sigma}, predicted {r.model:.{digits}f} ± "
                  f"{r.model_sigma:.{digits}f} -> {'within' if r.within_95 else 'OUTSIDE'} the 95 % band (z = {r.z:.1f})"
                  for r in self.holdout_table().itertuples()]
        return lines


def _propagate(model: _Model, theta: np.ndarray, cov: np.ndarray, steps: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Prediction and its standard deviation by linear propagation, J C J^T, J by central differences."""
    y0 = model(theta)
    J = np.zeros((len(y0), len(theta)))
    for a in range(len(theta)):
        up, down = theta.copy(), theta.copy()
        up[a] += steps[a]
        down[a] -= steps[a]
        J[:, a] = (model(up) - model(down)) / (2.0 * steps[a])
    return y0, np.sqrt(np.maximum(np.einsum("ia,ab,ib->i", J, cov, J), 0.0))


def calibrate(case, free: Sequence[Input | str], measured: Sequence[Measurement | str],
              holdout: Sequence[Measurement | str] = (), *, start: Mapping[str, float] | None = None,
              threads: int = 0, mcmc_steps: int = 0, mcmc_walkers: int = 0, seed: int = 0) -> CalibrationResult:
    """Fits the ``free`` inputs (bounded by their ranges) to the ``measured`` outputs by weighted least squares
    (lmfit's Levenberg-Marquardt, residuals (model - measured) / sigma), with the covariance from the Jacobian at the
    optimum (not scaled by the reduced chi-square: the sigmas are taken as the measurements' standard uncertainties).
    Predicts the ``holdout`` measurements with bands from the covariance, or from the posterior if ``mcmc_steps`` > 0
    (emcee, uniform priors on the ranges, ``mcmc_walkers`` walkers, default 4 per free input)."""
    import lmfit

    t0 = time.perf_counter()
    c = case if isinstance(case, api.Case) else api.load(case)
    ins = [parse_input(f) if isinstance(f, str) else f for f in free]
    data = [parse_measured(m) if isinstance(m, str) else m for m in measured]
    hold = [parse_measured(m) if isinstance(m, str) else m for m in holdout]
    if not ins:
        raise api._input_error("--free", "give at least one free input")
    if len(data) < len(ins):
        raise api._input_error("--measured", f"{len(data)} measurements cannot determine {len(ins)} free inputs")
    require_set(c, ins)
    model = _Model(c, ins, data, threads)
    y = np.array([m.value for m in data])
    sigma = np.array([m.sigma for m in data])
    names = [f"p{a}" for a in range(len(ins))]
    params = lmfit.Parameters()
    for name, i in zip(names, ins):
        guess = (start or {}).get(i.key, 0.5 * (i.low + i.high))
        params.add(name, value=guess, min=i.low, max=i.high)

    def residual_of(theta: np.ndarray) -> np.ndarray:
        r = (model(theta) - y) / sigma
        return np.where(np.isfinite(r), r, 1e6)  # a failed run is far from any measurement

    fit = lmfit.minimize(lambda p: residual_of(np.array([p[n].value for n in names])), params, method="leastsq",
                         scale_covar=False, epsfcn=1e-12)
    theta = np.array([fit.params[n].value for n in names])
    cov = fit.covar if fit.covar is not None else np.full((len(ins), len(ins)), np.nan)
    stderr = np.sqrt(np.diag(cov)) if np.all(np.isfinite(cov)) else np.full(len(ins), np.nan)
    fitted = model(theta)
    chi2 = float(np.sum(((fitted - y) / sigma) ** 2))

    posterior = None
    predicted = np.zeros(0)
    predicted_sigma = np.zeros(0)
    hold_model = _Model(c, ins, hold, threads) if hold else None
    if mcmc_steps > 0:
        posterior = _posterior(residual_of, ins, theta, stderr, mcmc_steps, mcmc_walkers, seed)
    if hold_model is not None:
        if posterior is not None:
            draws = posterior[np.random.default_rng(seed).choice(len(posterior), min(200, len(posterior)), False)]
            samples = np.array([hold_model(d) for d in draws])
            predicted, predicted_sigma = np.nanmean(samples, axis=0), np.nanstd(samples, axis=0, ddof=1)
        else:
            steps = np.array([max(1e-3 * (i.high - i.low), 1e-3 * s if np.isfinite(s) else 0.0)
                              for i, s in zip(ins, stderr)])
            predicted, predicted_sigma = _propagate(hold_model, theta, np.nan_to_num(cov), steps)
    evaluations = model.evaluations + (hold_model.evaluations if hold_model else 0)
    at_bound = [i.key for i, v in zip(ins, theta) if min(v - i.low, i.high - v) <= 1e-6 * (i.high - i.low)]
    return CalibrationResult(ins, {i.key: float(v) for i, v in zip(ins, theta)},
                             {i.key: float(s) for i, s in zip(ins, stderr)}, cov, chi2, len(data) - len(ins), data,
                             fitted, hold, predicted, predicted_sigma, posterior, evaluations,
                             time.perf_counter() - t0, bool(fit.success) and bool(np.all(np.isfinite(stderr))),
                             str(fit.message), at_bound)


def _posterior(residual_of, ins, theta, stderr, steps, walkers, seed) -> np.ndarray:
    """emcee samples of the free inputs (the second half of the chain, flattened): log p = -chi^2 / 2 inside the
    ranges (uniform priors), -inf outside."""
    import emcee

    n = len(ins)
    walkers = walkers or max(2 * n + 2, 4 * n)
    rng = np.random.default_rng(seed)
    spread = np.where(np.isfinite(stderr) & (stderr > 0), stderr, 1e-3 * np.array([i.high - i.low for i in ins]))
    lows, highs = np.array([i.low for i in ins]), np.array([i.high for i in ins])
    start = np.clip(theta + 0.1 * spread * rng.standard_normal((walkers, n)), lows, highs)

    def log_probability(x):
        if np.any(x < lows) or np.any(x > highs):
            return -np.inf
        r = residual_of(x)
        return -0.5 * float(np.sum(r * r))

    sampler = emcee.EnsembleSampler(walkers, n, log_probability)
    sampler.random_state = np.random.RandomState(seed).get_state()  # reproducible chains for a seed
    sampler.run_mcmc(start, steps, progress=False)
    return sampler.get_chain(discard=steps // 2, flat=True)
