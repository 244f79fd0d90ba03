#!/usr/bin/env python3
"""SKF four-component friction model for a 6206 deep-groove ball bearing, computed by hand from the catalogue
formulas (SKF Rolling bearings catalogue 2013, section Friction: Tables 2a/2b and the reduction factors) and compared
with `rbsim run examples/skf_6206.toml` (validation row, docs/validation.md).

Inputs: 6206 (d = 30, D = 62 mm), series 62 constants R1 = 3.9e-7, R2 = 1.7, S1 = 3.23e-3, S2 = 36.5, n = 3000 r/min,
nu = 20 mm^2/s, Fr = 3000 N, Fa = 0, low-level oil bath (K_rs = 3e-8, K_z = 3.1), mineral oil (mu_EHL = 0.05,
mu_bl = 0.15), no seals, drag not included (V_M diagram not transcribed).
Usage: skf_6206.py RBSIM_BINARY EXAMPLES_DIR
"""
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

d, D, n, nu, Fr = 30.0, 62.0, 3000.0, 20.0, 3000.0
R1, S1 = 3.9e-7, 3.23e-3
Krs, Kz, mu_bl, mu_ehl = 3e-8, 3.1, 0.15, 0.05
dm = 0.5 * (d + D)

G_rr = R1 * dm**1.96 * Fr**0.54                       # Fa = 0
G_sl = S1 * dm**-0.26 * Fr ** (5 / 3)
phi_ish = 1 / (1 + 1.84e-9 * (n * dm) ** 1.28 * nu**0.64)
phi_rs = 1 / math.exp(Krs * nu * n * (d + D) * math.sqrt(Kz / (2 * (D - d))))
phi_bl = 1 / math.exp(2.6e-8 * (n * nu) ** 1.4 * dm)
mu_sl = phi_bl * mu_bl + (1 - phi_bl) * mu_ehl
M_rr = phi_ish * phi_rs * G_rr * (nu * n) ** 0.6      # N mm
M_sl = G_sl * mu_sl
M = M_rr + M_sl
omega = n * 2 * math.pi / 60
expected = {"torque_Nm": M * 1e-3, "total_W": M * 1e-3 * omega,
            "rolling_W": M_rr * 1e-3 * omega, "sliding_W": M_sl * 1e-3 * omega}
print(f"hand calculation: G_rr = {G_rr:.5g}, G_sl = {G_sl:.5g}, phi_ish = {phi_ish:.5f}, phi_rs = {phi_rs:.5f}, "
      f"phi_bl = {phi_bl:.5g}, mu_sl = {mu_sl:.5f}, M_rr = {M_rr:.4f} N mm, M_sl = {M_sl:.4f} N mm, M = {M:.4f} N mm")

with tempfile.TemporaryDirectory() as tmp:
    case = Path(sys.argv[2]) / "skf_6206.toml"
    subprocess.run([sys.argv[1], "run", str(case), "--out", tmp, "--quiet"], check=True)
    losses = json.loads((Path(tmp) / "summary.json").read_text())["losses"]

actual = {"torque_Nm": losses["torque_Nm"], "total_W": losses["total_W"],
          "rolling_W": losses["by_source_W"]["rolling"], "sliding_W": losses["by_source_W"]["sliding"]}
failed = 0
for key, ref in expected.items():
    err = actual[key] / ref - 1
    ok = abs(err) < 1e-9
    failed += not ok
    print(f"{key:12s} hand {ref:.8g}  rbsim {actual[key]:.8g}  error {err:+.1e}  {'ok' if ok else 'FAIL'}")
print(f"{len(expected) - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
