#!/usr/bin/env python3
"""Issue 17's guarantees from outside: every mishandled input of the fuzzing report is an input error naming its key
(exit 2, nothing written); results folders are whole or absent under SIGKILL at every file boundary; a sweep killed
midway and resumed gives exactly the uninterrupted sweep's table. Usage: unbreakable_tests.py RBSIM EXAMPLES_DIR"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cli_support import Checks  # noqa: E402

rbsim, examples = str(Path(sys.argv[1]).resolve()), Path(sys.argv[2]).resolve()
check = Checks()


def run(*args, env=None, cwd=None):
    return subprocess.run([rbsim, *args], capture_output=True, text=True, timeout=300, cwd=cwd,
                          env=dict(os.environ, **(env or {})))


def folder_state(d: Path):
    """A results folder as {file: content} (the manifest's run id and the FEM timings left out), or None."""
    if not d.exists():
        return None
    state = {}
    for f in sorted(d.iterdir()):
        text = f.read_text() if f.is_file() else "<dir>"
        if f.name == "manifest.json":
            m = json.loads(text)
            m.pop("run_id", None)
            text = json.dumps(m, sort_keys=True)
        state[f.name] = text
    return state


tmp = Path(tempfile.mkdtemp(prefix="rbsim-unbreakable-"))
dg = (examples / "deep_groove_209.toml").read_text()
pair = (examples / "p2_spindle_pair.toml").read_text()


def case_with(name, text, **replace):
    for old, new in replace.items():
        assert old in text, old
        text = text.replace(old, new)
    path = tmp / f"{name}.toml"
    path.write_text(text)
    return path


# 1. The mishandled inputs of the report: exit 2, the key named, nothing written.
bad = {
    "absurd speed": (dg, {'inner_ring_speed = "3000 rpm"': 'inner_ring_speed = "6e+158 rpm"'},
                     "operating.inner_ring_speed"),
    "speed factor above 1e7": (dg, {'inner_ring_speed = "3000 rpm"': 'inner_ring_speed = "200000 rpm"'},
                               "operating.inner_ring_speed"),
    "load beyond 10 C0": (dg, {'radial_load = "8900 N"': 'radial_load = "1e12 N"'}, "operating.radial_load"),
    "5 mm clearance": (dg, {'radial_clearance = "15 um"': 'radial_clearance = "5 mm"'}, "bearing.radial_clearance"),
    "pitch diameter 1000 m": (dg, {'pitch_diameter = "64.9985 mm"': 'pitch_diameter = "1000 m"'},
                              "bearing.pitch_diameter"),
    "integer above 2^31": (dg, {'element_count = 9': 'element_count = 4294967305'}, "bearing.element_count"),
    "integer written as float": (dg, {'element_count = 9': 'element_count = 1e3'}, "bearing.element_count"),
    "unit exponent overflow": (dg, {'element_diameter = "12.7 mm"': 'element_diameter = "0.0127 (m^3)^-1431655765"'},
                               "bearing.element_diameter"),
    "case name with NUL": (dg, {'name = "deep_groove_209"': 'name = "a\\u0000b"'}, "case.name"),
    "case name of 300 characters": (dg, {'name = "deep_groove_209"': 'name = "' + "x" * 300 + '"'}, "case.name"),
    "base is a directory": (dg, {'[case]\n': f'[case]\nbase = "{tmp}"\n'}, "case.base"),
    "base is /dev/zero": (dg, {'[case]\n': '[case]\nbase = "/dev/zero"\n'}, "case.base"),
}
for label, (text, replace, key) in bad.items():
    try:
        path = case_with(f"bad_{abs(hash(label))}", text, **replace)
    except AssertionError as e:
        check(f"{label}: the example has {e}", False)
        continue
    out = tmp / f"out_{abs(hash(label))}"
    r = run("run", str(path), "--out", str(out))
    check(f"{label}: exit 2", r.returncode == 2, f"{r.returncode} {r.stderr}")
    check(f"{label}: names {key}", key in r.stderr, r.stderr)
    check(f"{label}: nothing written", not out.exists() and not (tmp / "results").exists(), r.stderr)

p1 = (examples / "p1_split_inner_ring.toml").read_text()
for label, key, old, new in [
        ("ambient below 0 K", "thermal.ambient_temperature", 'ambient_temperature = "26 degC"',
         'ambient_temperature = "-300 degC"'),
        ("initial temperature below 0 K", "thermal.initial_temperature", 'initial_temperature = "26 degC"',
         'initial_temperature = "-280 degC"')]:
    if old not in p1:
        check(f"{label}: example has {old!r}", False)
        continue
    path = tmp / f"p1_{abs(hash(label))}.toml"
    path.write_text(p1.replace(old, new))
    r = run("check", str(path))
    check(f"{label}: exit 2 naming {key}", r.returncode == 2 and key in r.stderr and "CVODE" not in r.stderr,
          r.stderr)

# the fuzzer's hang: a 4 kB designation made the did-you-mean compare it with every catalogue entry in full
long_name = case_with("long_designation", (examples / "catalogue_6208.toml").read_text(),
                      **{'designation = "6208"': 'designation = "Q' + "A" * 4000 + '"'})
r = run("check", str(long_name))
check("a 4 kB designation is an input error naming bearing.designation", r.returncode == 2 and
      "bearing.designation" in r.stderr, r.stderr[:300])

# integers above 2^31 in the keys the report named, each with its own key
for label, example, old, new, key in [
        ("slices", "p3_nu232.toml", "slices = 20", "slices = 3000000000", "bearing.slices"),
        ("coupling_max_iterations", "p3_nu232.toml", "[thermal]\n", "[thermal]\ncoupling_max_iterations = 4294967297\n",
         "thermal.coupling_max_iterations"),
        ("bearings", "p2_spindle_rig.toml", "bearings = 2", "bearings = 4294967298", "thermal.bearings"),
        ("dynamics.max_order", "p0_needle_dynamics.toml", "[dynamics]\n", "[dynamics]\nmax_order = 4294967301\n",
         "dynamics.max_order"),
        ("dynamics output samples", "p0_needle_dynamics.toml", "outputs_per_revolution = 80",
         "outputs_per_revolution = 100000", "dynamics.outputs_per_revolution")]:
    text = (examples / example).read_text()
    if old not in text:
        check(f"{label}: the example {example} has {old!r}", False)
        continue
    text = text.replace(old, new, 1).replace('base = "', f'base = "{examples}/')
    if label == "dynamics output samples":  # 1000 revolutions x 1e5 outputs = 1e8 samples
        text = text.replace("revolutions = 0.5", "revolutions = 1000", 1)
    path = tmp / f"int_{label.replace('.', '_').replace(' ', '_')}.toml"
    path.write_text(text)
    r = run("check", str(path))
    check(f"{label}: exit 2 naming {key}", r.returncode == 2 and key in r.stderr, r.stderr)

# a series that is /dev/zero
series_dir = tmp / "series"
series_dir.mkdir(exist_ok=True)
(series_dir / "zero.toml").write_text((examples / "p3_startup.toml").read_text().replace(
    'series = "p3_startup.csv"', 'series = "/dev/zero"').replace('base = "', f'base = "{examples}/'))
r = run("check", str(series_dir / "zero.toml"))
check("series = /dev/zero refused", r.returncode == 2 and "slip.series" in r.stderr and "regular" in r.stderr, r.stderr)

# a series with a duplicate column
series_dir.mkdir(exist_ok=True)
(series_dir / "s.csv").write_text("time_s,shaft_speed_rpm,oil_temperature_degC,torque_Nm,torque_Nm\n0,100,40,1,1\n")
startup = (examples / "p3_startup.toml").read_text().replace('series = "p3_startup.csv"', 'series = "s.csv"')
shutil.copy(examples / "p3_nu232.toml", series_dir / "p3_nu232.toml")
(series_dir / "case.toml").write_text(startup)
r = run("check", str(series_dir / "case.toml"))
check("duplicate series column", r.returncode == 2 and "appears twice" in r.stderr, r.stderr)

# a series or a study in which nothing can be computed (no roller carries load: the cage has no drive) exits 3, and
# its failed rows carry the error and empty result cells, never numbers
unloaded = series_dir / "unloaded"
unloaded.mkdir(exist_ok=True)
nu232 = (examples / "p3_nu232.toml").read_text()
shaft, losses = nu232.index("[slip.shaft]"), nu232.index("[losses]")
nu232 = nu232[:shaft] + nu232[losses:]  # loads from the series' radial_load_N column, not the shaft model
nu232 = nu232.replace('torque = "9947 N*m"\n', "").replace("[operating]\n", '[operating]\nradial_load = "0 N"\n')
(unloaded / "nu232_unloaded.toml").write_text(nu232)
(unloaded / "zero_load.csv").write_text("time_s,shaft_speed_rpm,oil_temperature_degC,radial_load_N\n"
                                        "0,144,45,0\n1,200,45,0\n")
(unloaded / "series.toml").write_text('[case]\nbase = "nu232_unloaded.toml"\nname = "unloaded_series"\n'
                                      'analyses = ["slip"]\n[slip]\nseries = "zero_load.csv"\n')
(unloaded / "study.toml").write_text(
    '[case]\nbase = "nu232_unloaded.toml"\nname = "unloaded_study"\nanalyses = ["slip"]\n[study]\noperating = [\n'
    '  { name = "500", set = { "operating.inner_ring_speed" = "500 rpm" } },\n'
    '  { name = "900", set = { "operating.inner_ring_speed" = "900 rpm" } },\n]\n'
    'variant = [ { name = "as is", set = {} } ]\n')
for label, case, table in [("series", "series.toml", "slip_series.csv"), ("study", "study.toml", "study_summary.csv")]:
    out = unloaded / f"out_{label}"
    r = run("run", str(unloaded / case), "--out", str(out), "-q")
    check(f"an all-failed {label} exits 3 with the first error", r.returncode == 3 and "every" in r.stderr and
          "no roller carries load" in r.stderr, f"{r.returncode} {r.stderr}")
    rows = (out / table).read_text().splitlines() if (out / table).exists() else []
    header = rows[0].split(",") if rows else []
    numeric = [k for k, name in enumerate(header) if name.startswith(("cage_slip", "roller_slip", "harris_",
                                                                      "load_zone", "radial_load", "load_azimuth"))]
    check(f"the all-failed {label}'s rows are marked failed with empty result cells", len(rows) == 3 and all(
        row.split(",")[header.index("status")] == "failed" and all(row.split(",")[k] == "" for k in numeric)
        for row in rows[1:]), "\n".join(rows))

# sweeps: threads, axis units, string keys, integer keys, grid size
for label, args, expect in [
        ("--threads 1000", ["--vary", "operating.radial_load=1:2:2 kN", "--threads", "1000"], "--threads"),
        ("axis of the wrong dimension", ["--vary", "operating.inner_ring_speed=1:2:3 kg"], "operating.inner_ring_speed"),
        ("axis on a text key", ["--vary", "lubricant.name=1:2:3"], "lubricant.name"),
        ("grid of 10^6 x 10^6 points", ["--vary", "operating.radial_load=1:2:1e6 kN",
                                        "--vary", "operating.inner_ring_speed=1:2:1e6 rpm"], "--vary"),
        ("grid of 65536^4 points", ["--vary", "operating.radial_load=1:2:65536 kN",
                                    "--vary", "operating.inner_ring_speed=1:2:65536 rpm",
                                    "--vary", "operating.axial_load=1:2:65536 N",
                                    "--vary", "operating.outer_ring_speed=1:2:65536 rpm"], "--vary")]:
    out = tmp / f"sweep_{abs(hash(label))}"
    r = run("sweep", str(examples / "deep_groove_209.toml"), *args, "--out", str(out))
    check(f"sweep {label}: exit 2 naming {expect}", r.returncode == 2 and expect in r.stderr, r.stderr)
    check(f"sweep {label}: nothing written", not out.exists())
out = tmp / "sweep_integer"
r = run("sweep", str(examples / "deep_groove_209.toml"), "--vary", "bearing.element_count=8:10:3", "--out", str(out))
rows = (out / "sweep.csv").read_text().splitlines() if (out / "sweep.csv").exists() else []
check("sweep over an integer key runs its points", r.returncode == 0 and len(rows) == 4 and
      all(",ok," in row for row in rows[1:]), r.stderr + "\n".join(rows[:3]))

# FEM size at the documented minimum passes the size check (it is refused by the memory estimate only if huge)
fem = (examples / "p0_needle_fem.toml").read_text()
if 'size = "' in fem:
    import re
    path = tmp / "fem_10um.toml"
    path.write_text(re.sub(r'size = "[^"]*"', 'size = "10 um"', fem, count=1).replace(
        'base = "p0_needle_bearing.toml"', f'base = "{examples / "p0_needle_bearing.toml"}"'))
    r = run("check", str(path))
    check("fem.size = 10 um is not refused by rounding", "between 10 um" not in r.stderr, r.stderr)
    path.write_text(path.read_text().replace('model = "section"', 'model = "solid"').replace(
        "[fem]\n", "[fem]\nlayers = 400\n"))
    r = run("check", str(path))
    check("a 400-layer solid at 10 um is refused before meshing with its estimate",
          r.returncode == 2 and ("GB" in r.stderr or "cells" in r.stderr), r.stderr)
    path.write_text(re.sub(r'size = "[^"]*"', 'size = "11 um"', fem, count=1).replace(
        'base = "p0_needle_bearing.toml"', f'base = "{examples / "p0_needle_bearing.toml"}"'))
    r = run("run", str(path), "--out", str(tmp / "fem_11um"))
    check("fem.size = 11 um on the section is refused up front with its cell estimate (not minutes of meshing)",
          r.returncode == 2 and "fem.size" in r.stderr and "cells" in r.stderr, r.stderr)

    # the solid's estimate counts the shaft's overhang layers: 400 layers and a 135 mm shaft (~3.6e7 cells) are
    # refused up front by the cell limit (the estimate without them passed, and the extrusion refused it after meshing)
    path.write_text(fem.replace('model = "section"', 'model = "solid"\nlayers = 400\nshaft_length = "135 mm"').replace(
        'base = "p0_needle_bearing.toml"', f'base = "{examples / "p0_needle_bearing.toml"}"'))
    r = run("check", str(path))
    check("a 400-layer solid with a 135 mm shaft is refused up front, its overhang layers counted",
          r.returncode == 2 and "fem.layers" in r.stderr and "overhangs" in r.stderr, r.stderr)

# the rig model: its meridian area over the size squared is estimated before Gmsh too
rig = (examples / "p2_spindle_rig_fem.toml").read_text()
if 'size = "1 mm"' in rig:
    path = tmp / "rig_fine.toml"
    path.write_text(rig.replace('size = "1 mm"', 'size = "20 um"', 1).replace('base = "', f'base = "{examples}/'))
    r = run("check", str(path))
    check("a 20 um rig mesh is refused before meshing with its cell estimate",
          r.returncode == 2 and "fem.size" in r.stderr and "cells" in r.stderr, r.stderr)
else:
    check("the rig example has size = 1 mm", False)

# 2. Whole or absent: run A into DIR, then B killed at each file boundary; DIR is always all A or all B.
case_a = case_with("whole_a", pair)
case_b = case_with("whole_b", pair, **{'inner_ring_speed = "10000 rpm"': 'inner_ring_speed = "6000 rpm"'})
ref_a, ref_b, target = tmp / "ref_a", tmp / "ref_b", tmp / "target"
for case, ref in ((case_a, ref_a), (case_b, ref_b)):
    r = run("run", str(case), "--out", str(ref), "-q")
    check(f"reference run {case.name}", r.returncode == 0, r.stderr)
state_a, state_b = folder_state(ref_a), folder_state(ref_b)
check("the two references differ", state_a != state_b)
boundaries = len(state_b) + 2  # each file, the manifest, the swap
for n in range(1, boundaries + 1):
    shutil.rmtree(target, ignore_errors=True)
    run("run", str(case_a), "--out", str(target), "-q")
    r = run("run", str(case_b), "--out", str(target), "-q", env={"RBSIM_TEST_KILL_AFTER_WRITES": str(n)})
    state = folder_state(target)
    check(f"killed after write {n} (exit {r.returncode}): the folder is the old run or the new one",
          state == state_a or state == state_b, sorted(state or {}))
    r = run("run", str(case_b), "--out", str(target), "-q")
    debris = [p.name for p in tmp.iterdir() if p.name.startswith(".target.")]
    check(f"after the kill at {n}, the next run completes and leaves no debris",
          r.returncode == 0 and folder_state(target) == state_b and not debris, f"{r.stderr} {debris}")
# a stale CSV of a different earlier run does not survive next to a new summary
shutil.rmtree(target, ignore_errors=True)
run("run", str(examples / "p3_nu232.toml"), "--out", str(target), "-q")
run("run", str(case_a), "--out", str(target), "-q")
check("stale files of an earlier, different run are gone", folder_state(target) == state_a,
      sorted(folder_state(target) or {}))
# a folder with foreign files is not replaced
foreign = tmp / "foreign"
foreign.mkdir()
(foreign / "notes.txt").write_text("mine")
r = run("run", str(case_a), "--out", str(foreign), "-q")
check("a folder with other files is refused, untouched", r.returncode == 2 and "--out" in r.stderr and
      (foreign / "notes.txt").read_text() == "mine", r.stderr)
# summary.json as a directory inside an earlier result: replaced as a whole, not an internal error
odd = tmp / "odd"
(odd / "summary.json").mkdir(parents=True)
r = run("run", str(case_a), "--out", str(odd), "-q")
check("DIR/summary.json a directory: the run replaces the folder", r.returncode == 0 and
      (odd / "summary.json").is_file(), r.stderr)

# 3. Resumable sweeps: killed after k points and resumed, the table equals the uninterrupted one.
grid = ["--vary", "operating.inner_ring_speed=2000:12000:6 rpm", "--vary", "operating.axial_load=100:400:4 N"]
full = tmp / "sweep_full"
r = run("sweep", str(case_a), *grid, "--out", str(full), "--threads", "2", "-q")
reference = (full / "sweep.csv").read_text() if r.returncode == 0 else ""
check("uninterrupted sweep", r.returncode == 0 and reference.count("\n") == 25, r.stderr)
for k in (1, 7, 23):
    part = tmp / f"sweep_killed_{k}"
    r = run("sweep", str(case_a), *grid, "--out", str(part), "--threads", "2", "-q",
            env={"RBSIM_TEST_KILL_AFTER_POINTS": str(k)})
    check(f"sweep killed after {k} points", r.returncode == -9 and not (part / "sweep.csv").exists(), r.returncode)
    r = run("sweep", str(case_a), *grid, "--out", str(part), "--threads", "2", "--resume")
    text = (part / "sweep.csv").read_text() if (part / "sweep.csv").exists() else ""
    check(f"resumed after {k}: exactly the uninterrupted rows", r.returncode == 0 and text == reference,
          r.stderr[-300:])
    check(f"resumed after {k}: it reused the finished points", f"resuming: {k} points" in r.stderr, r.stderr)
# a journal of another sweep is not resumed
other = tmp / "sweep_other"
run("sweep", str(case_a), *grid, "--out", str(other), "-q", env={"RBSIM_TEST_KILL_AFTER_POINTS": "3"})
r = run("sweep", str(case_b), *grid, "--out", str(other), "--resume", "-q")
check("a different sweep does not resume another's journal", r.returncode == 2 and "--resume" in r.stderr, r.stderr)

shutil.rmtree(tmp, ignore_errors=True)
check.finish()
