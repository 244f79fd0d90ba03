#!/usr/bin/env python3
"""Cross-check of rbsim's FEM against CalculiX (issue 7): for each problem of tests/fem/fem_crosscheck.cpp, reads
the mesh, boundary conditions and rbsim's nodal temperatures, writes a CalculiX input deck for the same mesh (DC2D4
CPS4 plane (unit thickness), CAX4 axisymmetric or C3D8 elements in a heat-transfer step; CalculiX 2.20 has no DC2D4 and reads numbers of at most 20 characters; *BOUNDARY, *FILM, *DFLUX), runs ccx, and compares the nodal
temperatures: the largest difference must stay below 0.5 % of the temperature rise (max - min of the field).
Problems: planar, axisymmetric, solid[:N] (box), needle[:LAYERS] (P0's full 3D bearing meshed by Gmsh; default 2
layers, ~220 k nodes, ~50 s; needle:6 is the ~0.5 M-node comparison of docs/performance.md). For needle the same
bearing and conditions with the films as gap layers (rbsim's default, issue 18; no CalculiX element for them) are
solved as well and compared with the film bodies at the samples both write: within 0.5 % of the rise too.
Usage: calculix_crosscheck.py FEM_CROSSCHECK_BINARY [problem ...]   (exit 1 on a failed comparison)
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

# deal.II vertex order (lexicographic) -> Abaqus/CalculiX node order.
ORDER = {2: [0, 1, 3, 2], 3: [0, 1, 3, 2, 4, 5, 7, 6]}
# CalculiX face numbers by their local nodes (1-based, element node order).
FACES = {2: {1: (1, 2), 2: (2, 3), 3: (3, 4), 4: (4, 1)},
         3: {1: (1, 2, 3, 4), 2: (5, 8, 7, 6), 3: (1, 5, 6, 2), 4: (2, 6, 7, 3), 5: (3, 7, 8, 4), 6: (4, 8, 5, 1)}}


def write_deck(d, path):
    dim = d["dimension"]
    etype = {"planar": "CPS4", "axisymmetric": "CAX4", "solid": "C3D8"}[d["geometry"]]  # heat DOF 11 in a heat step
    lines = ["*HEADING", "rbsim FEM cross-check", "*NODE"]
    for i, x in enumerate(d["nodes"]):
        xyz = list(x) + [0.0] * (3 - len(x))
        lines.append(f"{i + 1}, {xyz[0]:.10e}, {xyz[1]:.10e}, {xyz[2]:.10e}")
    by_body = {}
    conn = []
    for e, c in enumerate(d["cells"]):
        nodes = [c["vertices"][k] + 1 for k in ORDER[dim]]
        conn.append(nodes)
        by_body.setdefault(c["body"], []).append(e + 1)
    for body, elems in by_body.items():
        lines.append(f"*ELEMENT, TYPE={etype}, ELSET=B{body}")
        for e in elems:
            lines.append(", ".join(str(v) for v in [e] + conn[e - 1]))
    for body in by_body:
        m = d["materials"][str(body)]
        lines += [f"*MATERIAL, NAME=M{body}", "*CONDUCTIVITY", f"{m['conductivity']:.10e}",
                  "*DENSITY", "7800.", "*SPECIFIC HEAT", "460."]
        lines += [f"*SOLID SECTION, ELSET=B{body}, MATERIAL=M{body}"] + (["1."] if dim == 2 else [])
    lines += ["*STEP", "*HEAT TRANSFER, STEADY STATE", "1., 1."]
    fixed, films, fluxes = {}, [], []
    for f in d["boundary_faces"]:
        b = d["boundaries"].get(str(f["boundary"]))
        if b is None:
            continue
        elem = f["cell"] + 1
        if b["kind"] == "temperature":
            for v in f["vertices"]:
                fixed[v + 1] = b["T"]
            continue
        face_nodes = {v + 1 for v in f["vertices"]}
        local = conn[f["cell"]]
        number = next(n for n, loc in FACES[dim].items() if {local[k - 1] for k in loc} == face_nodes)
        if b["kind"] == "convection":
            films.append(f"{elem}, F{number}, {b['T']:.10e}, {b['h']:.10e}")
        else:
            fluxes.append(f"{elem}, S{number}, {b['q']:.10e}")
    lines.append("*BOUNDARY")
    lines += [f"{n}, 11, 11, {T:.10e}" for n, T in sorted(fixed.items())]
    heat = [f"{e}, BF, {d['materials'][str(b)]['heat']:.10e}" for b, elems in by_body.items() for e in elems
            if d["materials"][str(b)]["heat"] != 0.0]
    if fluxes or heat:
        lines += ["*DFLUX"] + fluxes + heat
    if films:
        lines += ["*FILM"] + films
    lines += ["*NODE FILE", "NT", "*END STEP"]
    with open(path, "w") as fh:
        fh.write("\n".join(lines) + "\n")


def read_frd_temperatures(path):
    T, inside = {}, False
    with open(path) as fh:
        for line in fh:
            if line.startswith(" -4") and "NDTEMP" in line:
                inside = True
                continue
            if inside:
                if line.startswith(" -3"):
                    break
                if line.startswith(" -1"):
                    T[int(line[3:13])] = float(line[13:25])
    return T


def compare_film_layers(binary, name, bodies, rise, t_ccx, tmp):
    """The needle problem with gap-layer films against its film bodies at the shared samples (x, y, z, T)."""
    variant = name.replace("needle", "needle-layers", 1)
    out = os.path.join(tmp, f"{variant}.json")
    t0 = time.perf_counter()
    subprocess.run([binary, variant, out], check=True)
    t_layers = time.perf_counter() - t0
    d = json.load(open(out))
    worst = max(abs(a[3] - b[3]) for a, b in zip(d["samples"], bodies["samples"]))
    ok = len(d["samples"]) == len(bodies["samples"]) and worst <= 0.005 * rise
    print(f"{variant}: {d['nodes']} nodes, max |T_layers - T_bodies| at {len(d['samples'])} samples = {worst:.3e} K "
          f"({100 * worst / rise:.4f} % of the rise) {'ok' if ok else 'FAIL'}; rbsim {t_layers:.2f} s (whole "
          f"program; solve_steady {d['timing_s']['solve_steady']:.2f} s, AMG-CG {d['cg_iterations']} iterations), "
          f"{t_ccx / t_layers:.1f}x faster than ccx on the film bodies ({t_ccx:.2f} s)")
    return ok


def main():
    binary = sys.argv[1]
    problems = sys.argv[2:] or ["planar", "axisymmetric", "solid", "needle"]
    ccx = shutil.which("ccx") or shutil.which("ccx2.20")
    if ccx is None:
        print("calculix_crosscheck: ccx not found (Debian package calculix-ccx)")
        return 1
    failed = False
    with tempfile.TemporaryDirectory() as tmp:
        for name in problems:
            out = os.path.join(tmp, f"{name}.json")
            t0 = time.perf_counter()
            subprocess.run([binary, name, out], check=True)
            t_rbsim = time.perf_counter() - t0
            d = json.load(open(out))
            deck = os.path.join(tmp, name)
            write_deck(d, deck + ".inp")
            t0 = time.perf_counter()
            r = subprocess.run([ccx, "-i", name], cwd=tmp, capture_output=True, text=True,
                               env=dict(os.environ, OMP_NUM_THREADS="1"))
            t_ccx = time.perf_counter() - t0
            if r.returncode != 0 or not os.path.exists(deck + ".frd"):
                print(f"{name}: ccx failed\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}")
                failed = True
                continue
            T_ccx = read_frd_temperatures(deck + ".frd")
            T_rb = d["node_temperature_K"]
            rise = max(T_rb) - min(T_rb)
            worst = max(abs(T_ccx[i + 1] - T) for i, T in enumerate(T_rb))
            ok = worst <= 0.005 * rise
            failed |= not ok
            print(f"{name}: {len(T_rb)} nodes, rise {rise:.3f} K, max |T_ccx - T_rbsim| = {worst:.3e} K "
                  f"({100 * worst / rise:.5f} % of the rise) {'ok' if ok else 'FAIL'}; "
                  f"rbsim {t_rbsim:.2f} s (whole program; solve_steady {d['timing_s']['solve_steady']:.2f} s: "
                  f"setup {d['timing_s']['setup']:.2f}, assembly {d['timing_s']['assemble']:.2f}, AMG-CG "
                  f"{d['timing_s']['solve']:.2f} in {d['cg_iterations']} iterations), ccx {t_ccx:.2f} s; rbsim "
                  f"energy imbalance {d['energy_imbalance_relative']:.1e}")
            if name.startswith("needle"):
                failed |= not compare_film_layers(binary, name, d, rise, t_ccx, tmp)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
