#!/usr/bin/env python3
"""P2 (spindle bearings on a rig), issue 19: which unstated input drives the rig's temperatures, and what the 1000 rpm
measurements say about the one that matters most, checked against the 10 000 rpm measurements.

Case: examples/p2_spindle_rig.toml (the B7007 pair in the generic bearing network, losses iterated with the
temperatures; every rig dimension estimated). Measurements, P2 Fig. 12 text: housing 22.6 / 41.5 degC, contact point
27.9 / 60.2 degC at 1000 / 10 000 rpm, ambient 20 degC. The network's outer ring stands for the contact-point sensor
(as in docs/validation.md). P2 states no measurement uncertainty: 0.5 K (a thermocouple's) is assumed.

Usage: PYTHONPATH=build/python /usr/bin/python3 scripts/p2_sensitivity_calibration.py [--samples N] [--out DIR]
Prints the tables of docs/validation.md ("P2: sensitivity and calibration") and writes JSON and plots to DIR.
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
CASE = os.path.join(HERE, "..", "examples", "p2_spindle_rig.toml")
HOUSING, CONTACT = "thermal.temperatures_degC.housing_surface", "thermal.temperatures_degC.outer_ring"
MEASURED = {1000: {HOUSING: 22.6, CONTACT: 27.9}, 10000: {HOUSING: 41.5, CONTACT: 60.2}}
SIGMA_K = 0.5

# The assumptions of the case that P2 does not state, with ranges a rig of this kind can have.
ASSUMPTIONS = [
    sa.Input("losses.palmgren_f0", 0.25, 4.0, log=True),              # grease viscous factor (Palmgren's 2 assumed)
    sa.Input("losses.spin_friction_coefficient", 0.005, 0.02),          # P2's 0.01
    sa.Input("thermal.housing.emissivity", 0.3, 0.95),                  # painted: 0.81 assumed
    sa.Input("thermal.shaft.to_ambient_resistance", 2.0, 10.0, "K/W"),  # into the drive: 5 K/W assumed
    sa.Input("thermal.housing.outer_diameter", 120.0, 200.0, "mm"),     # 150 mm assumed
]


def case_at(rpm):
    c = rbsim.load(CASE)
    c.set("losses.palmgren_f0", 2.0)  # the tabulated grease value, made explicit so that it can vary
    c.set("operating.inner_ring_speed", f"{rpm} rpm")
    return c


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--samples", type=int, default=512)
    p.add_argument("--out", default="results/p2_sensitivity_calibration")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    report = {"sigma_K": SIGMA_K, "measured": MEASURED, "sensitivity": {}, "calibration": {}}

    print(f"## Sobol indices (N = {a.samples}, {a.samples * (len(ASSUMPTIONS) + 2)} runs per speed)\n")
    for rpm in (1000, 10000):
        t0 = time.perf_counter()
        s = sa.analyse(case_at(rpm), ASSUMPTIONS, [HOUSING, CONTACT], samples=a.samples, seed=1)
        report["sensitivity"][rpm] = {"runs": s.evaluations, "failed": s.failed, "seconds": s.seconds}
        for output in (HOUSING, CONTACT):
            table = s.table(output)
            report["sensitivity"][rpm][output] = table.to_dict(orient="list")
            print(f"{rpm} rpm, {output.split('.')[-1]}: " + ", ".join(
                f"{r.input.split('.')[-1]} ST {r.ST:.2f} [{r.ST_low:.2f}, {r.ST_high:.2f}] S1 {r.S1:.2f}"
                for r in table.itertuples()))
        print(f"  ({s.evaluations} runs, {s.failed} failed, {time.perf_counter() - t0:.1f} s)\n")

    def measurements(rpm, outputs):
        return [cal.Measurement(o, MEASURED[rpm][o], SIGMA_K, {"operating.inner_ring_speed": f"{rpm} rpm"},
                                label=f"{o.split('.')[-1]} {rpm} rpm") for o in outputs]

    variants = {
        "f0 on the 1000 rpm housing": ([ASSUMPTIONS[0]], measurements(1000, [HOUSING])),
        # the two most influential inputs (the Sobol ranking above) on both 1000 rpm sensors
        "f0 and the housing diameter on both 1000 rpm sensors": ([ASSUMPTIONS[0], ASSUMPTIONS[4]],
                                                                 measurements(1000, [HOUSING, CONTACT])),
    }
    holdout = measurements(10000, [HOUSING, CONTACT])
    print("## Calibration on 1000 rpm, prediction of 10 000 rpm\n")
    for name, (free, data) in variants.items():
        fit = cal.calibrate(case_at(1000), free, data, holdout=holdout, threads=0)
        entry = {"free": {i.key: [fit.values[i.key], fit.stderr[i.key], *fit.interval(i.key)] for i in free},
                 "chi2": fit.chi2, "dof": fit.dof, "runs": fit.evaluations, "seconds": fit.seconds,
                 "success": fit.success, "at_bound": fit.at_bound,
                 "calibration": fit.calibration_table().to_dict(orient="records"),
                 "holdout": fit.holdout_table().to_dict(orient="records")}
        report["calibration"][name] = entry
        print(f"{name}: " + ", ".join(f"{k.split('.')[-1]} = {v[0]:.4g} ± {v[1]:.2g} (95 %: {v[2]:.4g}..{v[3]:.4g})"
                                      for k, v in entry["free"].items())
              + f"; chi2 {fit.chi2:.3g} on {fit.dof} dof, {fit.evaluations} runs, {fit.seconds:.1f} s"
              + (f"; ON A BOUND: {', '.join(fit.at_bound)}" if fit.at_bound else ""))
        print("\n".join(fit.report_lines()))
    with open(os.path.join(a.out, "p2_sensitivity_calibration.json"), "w") as f:
        json.dump(report, f, indent=2, default=lambda x: x.item() if hasattr(x, "item") else str(x))
    return 0


if __name__ == "__main__":
    sys.exit(main())
