#!/usr/bin/env python3
"""P2 rig by FEM (issue 7): examples/p2_spindle_rig_fem.toml over P2's test speeds, Aitken-accelerated and plain
(P2's) iteration; prints the rows of docs/validation.md "P2 rig by FEM". Usage: reproduce_p2_fem.py [RBSIM_BINARY]"""
import subprocess

from rbsim_runner import example, root, run

MEASURED = {1000: {"housing": 22.6, "contact_point": 27.9}, 10000: {"housing": 41.5, "contact_point": 60.2}}
P2_STEPS = {500: 3, 10000: 7}
P2_DROP = {500: 2.4, 10000: 46.1}

# The case is run from a temporary folder: its base is named by its full path.
base = example("p2_spindle_rig_fem").replace('base = "p2_spindle_rig.toml"',
                                             f'base = "{root / "examples" / "p2_spindle_rig.toml"}"')
print("| rpm | power first / converged (W) | outer ring P1 | spacer P2 | contact point | housing | measured housing / "
      "contact | iterations Aitken / plain (P2) | 2nd-step power drop (P2) |")
print("|---|---|---|---|---|---|---|---|---|")
for rpm in (500, 1000, 3000, 6000, 10000):
    text = base + f'\n[operating]\ninner_ring_speed = "{rpm} rpm"\n'
    fem = run(text)[0]["fem"]
    steps, p = fem["iterations"], fem["probes_degC"]
    try:
        plain = run(text + '\n[thermal]\ncoupling_acceleration = "none"\n')[0]["fem"]
        n_plain = str(len(plain["iterations"]))
    except subprocess.CalledProcessError:
        n_plain = "> 50 (oscillates)"
    meas = MEASURED.get(rpm)
    shown = f"{meas['housing']} / {meas['contact_point']}" if meas else "–"
    print(f"| {rpm} | {steps[0]['power_W']:.1f} / {steps[-1]['power_W']:.1f} | {p['outer_ring']:.1f} | "
          f"{p['spacer']:.1f} | {p['contact_point']:.1f} | {p['housing']:.1f} | {shown} | {len(steps)} / {n_plain}"
          f" ({P2_STEPS.get(rpm, '–')}) | {100 * fem['second_step_power_drop']:.1f} % ({P2_DROP.get(rpm, '–')}) |")
