#!/usr/bin/env python3
"""The P0 needle-bearing equations of rbsim's NeedleDynamicsModel (docs/theory/dynamics.md; with needle tilt, or
planar when the export says so), written again in NumPy
and integrated with SciPy's solve_ivp(method="BDF") — the comparison the dynamics issue asks for.

Input: the JSON that `bench_dynamics --export FILE` writes (the model's constants, the tolerances, the Jacobian's
sparsity, two states with rbsim's right-hand sides, and rbsim's wall time and end state on the same window).
Checks that the right-hand sides agree, integrates the window with SciPy (same rtol/atol, the Jacobian's sparsity
given so that SciPy also forms it by grouped differences), and prints one JSON line with both wall times.
Usage: scipy_needle_dynamics.py EXPORT.json
"""
import json
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.sparse import csc_matrix


class NeedleModel:
    def __init__(self, p):
        self.p = p
        self.Z = p["needles"]
        self.xi = np.array(p["slice_xi"])
        self.drop = np.array(p["slice_drop"])
        self.tilt = bool(p["tilt"])
        self.P = 9 if self.tilt else 5
        self.e = 10.0 / 9.0

    def palmgren(self, a, slope):
        """Load, stiffness, moment sum(xi q) and tilt stiffness of the sliced contacts (arrays over contacts); slice k
        at xi_k has the approach a + xi_k slope - drop_k."""
        xi, drop = self.xi[None, :], self.drop[None, :]
        d = a[:, None] + xi * slope[:, None] - drop
        pos = d > 0.0
        root = np.where(pos, np.power(np.where(pos, d, 1.0), self.e - 1.0), 0.0)
        ks = self.p["slice_stiffness"]
        q = d * root
        # An untilted contact's moment is exactly zero (rbsim's crown-group path), not the round-off of the sum.
        moment = np.where(slope == 0.0, 0.0, np.sum(xi * q, axis=1))
        return (ks * np.sum(q, axis=1), self.e * ks * np.sum(root, axis=1), ks * moment,
                self.e * ks * np.sum(xi * xi * root, axis=1))

    def eyring_mu(self, vv, pm, h):
        p = self.p
        eta0, alpha = p["eta"], p["alpha"]
        c = np.log(eta0) + 9.67
        z = alpha / (5.1e-9 * c)
        eta = eta0 * np.exp(c * (np.power(1.0 + pm / 1.96e8, z) - 1.0))
        tau = np.minimum(p["tau0"] * np.arcsinh(eta * np.abs(vv) / h / p["tau0"]), p["limit"] * pm)
        return np.sign(vv) * tau / pm

    def contact(self, approach, rate, slope, slope_rate, u_race, u_needle, u_per_xi, Rx):
        """Normal load, traction, moment (elastic + damping), elastic moment and load centre of the raceway
        contacts (arrays over needles); the traction acts at the load centre."""
        p = self.p
        z = np.zeros_like(approach)
        load, trac, moment, emoment, centre = z.copy(), z.copy(), z.copy(), z.copy(), z.copy()
        on = approach + 0.5 * p["L"] * np.abs(slope) > 0.0
        if not np.any(on):
            return load, trac, moment, emoment, centre
        Q, k, M, kt = self.palmgren(approach[on], slope[on])
        on_idx = np.flatnonzero(on)
        good = Q > 0.0
        on_idx, Q, k, M, kt = on_idx[good], Q[good], k[good], M[good], kt[good]
        on = np.zeros_like(on)
        on[on_idx] = True
        damping = 2.0 * p["damping_ratio"] * np.sqrt(k * p["m"])
        tdamp = 2.0 * p["damping_ratio"] * np.sqrt(kt * p["tilt_inertia"]) if self.tilt else 0.0
        ld = np.maximum(0.0, Q + damping * rate[on])
        load[on] = ld
        emoment[on] = M
        moment[on] = M + tdamp * slope_rate[on]
        cen = np.clip(M / Q, -0.5 * p["L"], 0.5 * p["L"])
        centre[on] = cen
        un = u_needle[on] + cen * u_per_xi[on]
        vs = u_race[on] - un
        entr = 0.5 * np.abs(u_race[on] + un)
        L, Ep = p["L"], p["Ep"]
        act = (ld > 0.0) & (vs != 0.0)
        if not np.any(act):
            return load, trac, moment, emoment, centre
        ld, vs, entr, R = ld[act], vs[act], entr[act], Rx
        b = np.sqrt(8.0 * (ld / L) * R / (np.pi * Ep))
        U = p["eta"] * np.maximum(entr, 1e-6) / (Ep * R)
        G = p["alpha"] * Ep
        W = ld / (L * Ep * R)
        h = 4.0 / 3.0 * 2.65 * U**0.7 * G**0.54 * W**-0.13 * R  # Dowson-Higginson, central = 4/3 minimum
        pm = ld / (2.0 * b * L)
        u = np.maximum(entr, 1e-3)
        ke = p["fluid_shear_modulus"] * 2.0 * b * L * b / (h * u)
        # Elastic build-up over the transit (traction/elastic_limit): F = ke vs while ke |vs| <= F_L / 2, else
        # F_L (1 - F_L / (4 ke vs)), with F_L = mu(vs) Q the law alone.
        limit = self.eyring_mu(vs, pm, h) * ld
        elastic = ke * vs
        ratio = np.divide(elastic, limit, out=np.zeros_like(vs), where=np.abs(limit) > 0.0)
        safe = np.where(ratio > 0.5, ratio, 1.0)
        force = np.where(ratio > 0.5, limit * (1.0 - 0.25 / safe), np.where(ratio > 0.0, elastic, 0.0))
        t = np.zeros(on.sum())
        t[act] = force
        trac[on] = t
        return load, trac, moment, emoment, centre

    def rhs(self, t, y):
        p = self.p
        Z, D, half, P = self.Z, p["D"], 0.5 * p["D"], self.P
        m, J, M = p["m"], p["J"], p["ring_mass"]
        r_i, r_o = p["r_i"], p["r_o"]
        X, Y, Uring, Vring = y[0], y[1], y[2], y[3]
        s = y[4:].reshape(Z, P)
        x, yy, u, v, w = s[:, 0], s[:, 1], s[:, 2], s[:, 3], s[:, 4]
        zero = np.zeros(Z)
        ax, ay, bx, by = (s[:, 5], s[:, 6], s[:, 7], s[:, 8]) if self.tilt else (zero, zero, zero, zero)
        gx, gy = p["misalignment"]
        r = np.hypot(x, yy)
        nx, ny = x / r, yy / r
        tx, ty = -ny, nx
        vr, vt = u * nx + v * ny, u * tx + v * ty
        orbit = vt / r
        a_t = ax * tx + ay * ty
        li, ti, mi, emi, ci = self.contact(r_i + half - r, -vr, -(ax * nx + ay * ny), -(bx * nx + by * ny),
                                           (p["shaft_speed"] - orbit) * r_i, vt - w * half - orbit * r_i,
                                           bx * tx + by * ty, 0.5 * D * r_i / (r_i + half))
        tang = ti + emi * a_t / r
        fx = li * nx + tang * tx
        fy = li * ny + tang * ty
        torque = -half * ti
        qax = mi * nx + ci * ti * tx
        qay = mi * ny + ci * ti * ty
        qx, qy = x - X, yy - Y
        rho = np.hypot(qx, qy)
        mx, my = qx / rho, qy / rho
        sx, sy = -my, mx
        rel_r = (u - Uring) * mx + (v - Vring) * my
        rel_t = (u - Uring) * sx + (v - Vring) * sy
        phidot = rel_t / rho
        dax, day = (ax - gx, ay - gy) if self.tilt else (zero, zero)
        lo_, to, mo, emo, co = self.contact(rho + half - r_o, rel_r, dax * mx + day * my, bx * mx + by * my,
                                            (p["ring_speed"] - phidot) * r_o, rel_t + w * half - phidot * r_o,
                                            bx * sx + by * sy, 0.5 * D * r_o / (r_o - half))
        tang_o = to - emo * (dax * sx + day * sy) / rho
        ofx, ofy = lo_ * mx - tang_o * sx, lo_ * my - tang_o * sy
        fx, fy = fx - ofx, fy - ofy
        torque = torque + half * to
        qax = qax - mo * mx + co * to * sx
        qay = qay - mo * my + co * to * sy
        d = np.zeros((Z, P))
        d[:, 0], d[:, 1] = u, v
        d[:, 2], d[:, 3], d[:, 4] = fx / m, fy / m, torque / J
        if self.tilt:
            It = p["tilt_inertia"]
            d[:, 5], d[:, 6] = bx, by
            d[:, 7] = (qax - J * w * by) / It
            d[:, 8] = (qay + J * w * bx) / It
        # Needle-needle contacts (j, j+1), IMPACT law with a cubic damping ramp and regularised Coulomb friction, at
        # the contact points along the needles.
        law = p["needle_contact"]
        b = np.roll(s, -1, axis=0)
        bax, bay, bbx, bby = (b[:, 5], b[:, 6], b[:, 7], b[:, 8]) if self.tilt else (zero, zero, zero, zero)
        for xi, share in p["pair_points"]:
            pax, pay = x + xi * ax, yy + xi * ay
            pbx, pby = b[:, 0] + xi * bax, b[:, 1] + xi * bay
            vax, vay = u + xi * bx, v + xi * by
            vbx, vby = b[:, 2] + xi * bbx, b[:, 3] + xi * bby
            ex0, ey0 = pbx - pax, pby - pay
            dist = np.hypot(ex0, ey0)
            overlap = D - dist
            c = overlap > 0.0
            if not np.any(c):
                continue
            ex, ey = ex0 / dist, ey0 / dist
            esx, esy = -ey, ex
            rate = -((vbx - vax) * ex + (vby - vay) * ey)
            sr = np.clip(overlap / law["damping_depth"], 0.0, 1.0)
            ramp = sr * sr * (3.0 - 2.0 * sr)
            F = np.where(c, share * np.maximum(0.0, law["stiffness"] * np.power(np.maximum(overlap, 0.0), law["exponent"])
                                               + law["max_damping"] * ramp * rate), 0.0)
            slip = (vax - vbx) * esx + (vay - vby) * esy + (w + b[:, 4]) * half
            f = law["friction"] * F * np.tanh(slip / p["friction_regularisation"])
            Fx, Fy = -F * ex - f * esx, -F * ey - f * esy
            aw = -half * f / J
            d[:, 2] += Fx / m - np.roll(Fx / m, 1)
            d[:, 3] += Fy / m - np.roll(Fy / m, 1)
            d[:, 4] += aw + np.roll(aw, 1)
            if self.tilt:
                It = p["tilt_inertia"]
                d[:, 7] += xi * Fx / It - np.roll(xi * Fx / It, 1)
                d[:, 8] += xi * Fy / It - np.roll(xi * Fy / It, 1)
        out = np.empty_like(y)
        out[0], out[1] = Uring, Vring
        out[2] = (p["load"][0] + ofx.sum()) / M
        out[3] = (p["load"][1] + ofy.sum()) / M
        out[4:] = d.ravel()
        return out


def main():
    p = json.load(open(sys.argv[1]))
    model = NeedleModel(p)
    worst = 0.0
    for ys, fs in (("y0", "f0"), ("y1", "f1")):
        y, f_rb = np.array(p[ys]), np.array(p[fs])
        f_py = model.rhs(0.0, y)
        scale = np.maximum(np.abs(f_rb), np.array(p["atol"]) * 1e3)
        worst = max(worst, float(np.max(np.abs(f_py - f_rb) / scale)))
    n = len(p["y0"])
    rows = [r for col in p["pattern_columns"] for r in col]
    cols = [c for c, col in enumerate(p["pattern_columns"]) for _ in col]
    sparsity = csc_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n))
    t0 = time.perf_counter()
    sol = solve_ivp(model.rhs, (0.0, p["window_s"]), np.array(p["y0"]), method="BDF", rtol=p["rtol"],
                    atol=np.array(p["atol"]), jac_sparsity=sparsity)
    wall = time.perf_counter() - t0
    end = sol.y[:, -1]
    P = model.P
    pos = [k for j in range(p["needles"]) for k in (4 + P * j, 5 + P * j)]
    print(json.dumps({
        "rhs_max_relative_difference": worst,
        "scipy_success": bool(sol.success), "scipy_message": sol.message, "scipy_steps": int(sol.t.size - 1),
        "scipy_rhs": int(sol.nfev), "scipy_jacobians": int(sol.njev), "scipy_wall_s": wall,
        "rbsim_wall_s": p["rbsim_wall_s"], "rbsim_steps": p["rbsim_steps"], "window_s": p["window_s"],
        "window_revolutions": p["window_s"] / p["period_s"],
        "speed_up": wall / p["rbsim_wall_s"],
        "max_position_difference_m": float(np.max(np.abs(end[pos] - np.array(p["rbsim_end"])[pos]))),
    }))


if __name__ == "__main__":
    main()
