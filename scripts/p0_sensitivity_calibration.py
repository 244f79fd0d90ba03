#!/usr/bin/env python3
"""P0 (valve-train rocker-arm needle bearing), issue 19: which of the case's unstated inputs drives the bearing's
hottest temperature and the needle-needle force, and what P0's test-condition temperature says about the heat,
checked against the trends of P0's Figures 14-15.

Part A (sensitivity): examples/p0_needle_dynamics_thermal.toml — the needle dynamics (half an outer-ring revolution)
and P0's four local heat sources averaged over it, feeding the bearing network, coupled (1.3 s a run). Outputs: the
hottest network node (the shaft raceway) and the largest needle-needle force over the window. Inputs: what P0 does
not give and the case assumes (the oil share of the oil-air mixture, the contact damping ratio, the fluid's elastic
limit, the needle-needle friction, the radial clearance, the outer surface's emissivity).

Part B (calibration with hold-out): examples/p0_needle_fem.toml — the section FEM with Palmgren's heat (row 38 of
docs/validation.md: 85.6 degC against P0's 65.9 degC). Free, one at a time: Palmgren's f0 (12 tabulated for needle
bearings in an oil bath; P0 does not say how much oil reaches the bearing), then its load factor f1 (5e-4). Calibration datum: the test condition (2580 N,
7000 rpm), 65.9 degC at the outer raceway. Hold-out: Figure 14's text (7000 rpm, 2000 and 4500 N: "65-70 degC",
taken as 67.5 +- 1.25 K, the range as +-2 sigma) and Figure 15's text (3000 N, 9000 rpm: 85 degC). P0 states no
measurement uncertainty: 1 K is assumed for the single values.

Usage: PYTHONPATH=build/python /usr/bin/python3 scripts/p0_sensitivity_calibration.py [--samples N] [--out DIR]
Prints the tables of docs/validation.md ("P0: sensitivity and calibration") and writes JSON to DIR.
"""

import argparse
import json
import os
import sys
import time

import rbsim
from rbsim import calibrate as cal
from rbsim import sensitivity as sa

HERE = os.path.dirname(os.path.abspath(__file__))
DYNAMICS_CASE = os.path.join(HERE, "..", "examples", "p0_needle_dynamics_thermal.toml")
FEM_CASE = os.path.join(HERE, "..", "examples", "p0_needle_fem.toml")
HOTTEST, NEEDLE_FORCE = "thermal.temperatures_degC.shaft_raceway", "dynamics.window.max_needle_needle_force_N"
RACEWAY = "fem.max_temperatures_degC.outer_raceway"

ASSUMPTIONS = [
    sa.Input("losses.oil_volume_fraction", 0.01, 0.3, log=True),          # 0.1 assumed
    sa.Input("dynamics.contact_damping_ratio", 0.1, 0.5),                 # 0.3 assumed
    sa.Input("dynamics.fluid_shear_modulus", 0.3, 3.0, "GPa", log=True),  # 1 GPa assumed
    sa.Input("dynamics.needle_contact.friction", 0.05, 0.2),              # 0.1 assumed
    sa.Input("bearing.radial_clearance", 0.0, 20.0, "um"),                # 0 assumed
    sa.Input("thermal.outer_surface_emissivity", 0.1, 0.9),               # 0.3 assumed
]
F0 = sa.Input("losses.palmgren_f0", 1.0, 24.0, log=True)
F1 = sa.Input("losses.palmgren_f1", 5e-5, 1e-3, log=True)


def fem_case():
    c = rbsim.load(FEM_CASE)
    c.set("losses.palmgren_f0", 12.0)  # the tabulated values, made explicit so that they can vary
    c.set("losses.palmgren_f1", 5e-4)
    return c


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--samples", type=int, default=64)
    p.add_argument("--out", default="results/p0_sensitivity_calibration")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    report = {"sensitivity": {}, "calibration": {}}

    t0 = time.perf_counter()
    s = sa.analyse(rbsim.load(DYNAMICS_CASE), ASSUMPTIONS, [HOTTEST, NEEDLE_FORCE], samples=a.samples, seed=5)
    print(f"## Sobol indices (N = {a.samples}, {s.evaluations} runs, {s.failed} failed, "
          f"{time.perf_counter() - t0:.0f} s)\n")
    for output in (HOTTEST, NEEDLE_FORCE):
        values = s.values[:, [HOTTEST, NEEDLE_FORCE].index(output)]
        table = s.table(output)
        report["sensitivity"][output] = table.to_dict(orient="list")
        print(f"{output.split('.')[-1]} (range over the design {values.min():.4g}..{values.max():.4g}): " + ", ".join(
            f"{r.input.split('.')[-1]} ST {r.ST:.2f} [{r.ST_low:.2f}, {r.ST_high:.2f}] S1 {r.S1:.2f}"
            for r in table.itertuples()))
    report["sensitivity"]["runs"], report["sensitivity"]["seconds"] = s.evaluations, s.seconds

    measured = [cal.Measurement(RACEWAY, 65.9, 1.0, {}, label="outer raceway, 2580 N, 7000 rpm")]
    holdout = [
        cal.Measurement(RACEWAY, 67.5, 1.25, {"operating.radial_load": "2000 N"}, label="Fig. 14, 2000 N"),
        cal.Measurement(RACEWAY, 67.5, 1.25, {"operating.radial_load": "4500 N"}, label="Fig. 14, 4500 N"),
        cal.Measurement(RACEWAY, 85.0, 1.0, {"operating.radial_load": "3000 N", "operating.outer_ring_speed": "9000 rpm"},
                        label="Fig. 15, 3000 N, 9000 rpm"),
    ]
    print("\n## Calibration on the test condition, prediction of Figures 14-15\n")
    for name, free in (("f0", F0), ("f1", F1)):
        fit = cal.calibrate(fem_case(), [free], measured, holdout=holdout, threads=0)
        low, high = fit.interval(free.key)
        report["calibration"][name] = {
            "value": [fit.values[free.key], fit.stderr[free.key], low, high], "runs": fit.evaluations,
            "seconds": fit.seconds, "success": fit.success, "at_bound": fit.at_bound,
            "calibration": fit.calibration_table().to_dict(orient="records"),
            "holdout": fit.holdout_table().to_dict(orient="records")}
        print(f"{name} = {fit.values[free.key]:.4g} ± {fit.stderr[free.key]:.2g} (95 %: {low:.4g}..{high:.4g}); "
              f"{fit.evaluations} runs, {fit.seconds:.1f} s" + (f"; ON A BOUND: {', '.join(fit.at_bound)}"
                                                                if fit.at_bound else ""))
        print("\n".join(fit.report_lines()))
    with open(os.path.join(a.out, "p0_sensitivity_calibration.json"), "w") as f:
        json.dump(report, f, indent=2, default=lambda x: x.item() if hasattr(x, "item") else str(x))
    return 0


if __name__ == "__main__":
    sys.exit(main())
