#!/usr/bin/env python3
"""P3 (wind-turbine gearbox NU 232), issue 19: which unstated cage input drives the slips, and what the case A
measurement says about the cage-pocket friction, checked against case C.

Case: examples/p3_nu232.toml (P3's combined slip model, P3's printed load zone), at P3's cases (sec. 4.1): A = 60 %
speed / 5 % power with cold oil (30 degC, the measurement's condition), C = rated speed and power at 51 degC.
Measurements (P3 sec. 4.2-4.3, read from the text; docs/validation.md rows 20a-22a): case A, cold oil: cage slip
~60 %, maximum roller slip ~80 %; high wind (case C): maximum roller slip falling to ~30 %. P3 gives them as
approximate numbers: a standard uncertainty of 5 points is assumed. The cage lands and the pocket friction are not in
P3 (rbsim estimates the lands; the pocket friction is Bercea's eq. 42 by default, ~0.4).

Usage: PYTHONPATH=build/python /usr/bin/python3 scripts/p3_sensitivity_calibration.py [--samples N]
"""

import argparse
import os
import sys
import time

import numpy as np

import rbsim
from rbsim import calibrate as cal
from rbsim import sensitivity as sa

CASE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "p3_nu232.toml")
CAGE, ROLLER = "slip.cage_slip", "slip.roller_slip_max"
CASES = {"A": {"operating.inner_ring_speed": "864 rpm", "slip.torque": "828.9 N*m", "lubricant.temperature": "30 degC"},
         "C": {"operating.inner_ring_speed": "1440 rpm", "slip.torque": "9947 N*m", "lubricant.temperature": "51 degC"}}
SIGMA = 0.05

INPUTS = [
    sa.Input("slip.pocket_friction", 0.05, 0.5),              # Bercea's eq. 42 gives ~0.4; P3's data point to 0.1-0.2
    sa.Input("bearing.cage.land_clearance", 0.2, 1.0, "mm"),  # diametral, 0.5 mm estimated
    sa.Input("bearing.cage.land_width", 6.0, 20.0, "mm"),     # 12 mm estimated
    sa.Input("bearing.radial_clearance", 0.0, 50.0, "um"),    # P3 Table 2: 20 um (operating)
]


def case_at(name):
    c = rbsim.load(CASE)
    c.set("slip.pocket_friction", 0.4)  # a number (not "bercea") so that it can vary; Bercea's value at case C
    for key, value in CASES[name].items():
        c.set(key, value)
    return c


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--samples", type=int, default=256)
    a = p.parse_args()
    print(f"## Sobol indices (N = {a.samples})\n")
    for name in ("A", "C"):
        s = sa.analyse(case_at(name), INPUTS, [CAGE, ROLLER], samples=a.samples, seed=2)
        for output in (CAGE, ROLLER):
            t = s.table(output)
            print(f"case {name}, {output.split('.')[-1]}: " + ", ".join(
                f"{r.input.split('.')[-1]} ST {r.ST:.2f} [{r.ST_low:.2f}, {r.ST_high:.2f}]" for r in t.itertuples()))
        print(f"  ({s.evaluations} runs, {s.failed} failed, {s.seconds:.1f} s)\n")

    def at(name, output, value):
        return cal.Measurement(output, value, SIGMA, CASES[name], label=f"{output.split('.')[-1]} case {name}")

    calibration = [at("A", CAGE, 0.60), at("A", ROLLER, 0.80)]
    holdout = [at("C", ROLLER, 0.30)]
    print("## Calibration on case A (cold oil), prediction of case C\n")
    # μ alone; μ and the clearance (the top two of the ranking); μ alone with the band from its posterior (emcee,
    # 300 steps of 4 walkers, uniform prior on the range) instead of the linearised covariance.
    for free, mcmc in (([INPUTS[0]], 0), ([INPUTS[0], INPUTS[3]], 0), ([INPUTS[0]], 300)):
        t0 = time.perf_counter()
        fit = cal.calibrate(case_at("A"), free, calibration, holdout=holdout, mcmc_steps=mcmc, seed=7)
        if mcmc:
            q = {i.key: np.percentile(fit.posterior[:, k], [2.5, 50, 97.5]) for k, i in enumerate(free)}
            print("posterior (MCMC): " + ", ".join(f"{k.split('.')[-1]} median {v[1]:.3g}, 95 % {v[0]:.3g}..{v[2]:.3g}"
                                                   for k, v in q.items()))
        print(", ".join(f"{i.key.split('.')[-1]} = {fit.values[i.key]:.3g} ± {fit.stderr[i.key]:.2g}" for i in free)
              + f"; chi2 {fit.chi2:.3g} on {fit.dof} dof, {fit.evaluations} runs, {time.perf_counter() - t0:.1f} s"
              + (f"; ON A BOUND: {', '.join(fit.at_bound)}" if fit.at_bound else ""))
        print("\n".join(fit.report_lines(digits=3)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
