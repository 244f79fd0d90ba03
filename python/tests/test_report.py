"""report.html for each kind of result, opened in headless Chromium: every image loads, no section is empty."""

import os
import re
import shutil
import subprocess

import matplotlib.image
import pytest

import rbsim

CHROMIUM = shutil.which("chromium")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--virtual-time-budget=10000"]

CASES = {  # report name -> (example, changes, expected sections; the first is where the screenshot starts)
    "ball": ("p2_spindle_pair", {}, ["inputs", "load", "stiffness", "losses"]),
    "roller": ("catalogue_nu210", {}, ["load", "inputs", "stiffness", "losses", "life"]),
    "thermal": ("p1_split_inner_ring", {"thermal.duration": "1800 s"}, ["thermal", "inputs", "load", "losses"]),
    "slip_series": ("p3_startup", {}, ["slip"]),
    "fem": ("p2_spindle_rig_fem", {"fem.size": "3 mm"}, ["fem", "load", "losses"]),
}


def chromium(args, tmp_path):
    profile = tmp_path / "chromium-profile"
    return subprocess.run([CHROMIUM, *FLAGS, f"--user-data-dir={profile}", *args], capture_output=True, text=True,
                          timeout=120)


def check_page(page, tmp_path, name, expected):
    dom = chromium(["--dump-dom", f"file://{page}"], tmp_path).stdout
    body = re.search(r"<body([^>]*)>", dom)
    assert body, dom[:500]
    attrs = dict(re.findall(r'data-([a-z-]+)="(\d+)"', body.group(1)))
    assert int(attrs["images-broken"]) == 0
    assert int(attrs["images-loaded"]) >= 1
    assert int(attrs["sections-empty"]) == 0
    sections = set(re.findall(r'<section id="([a-z_]+)"', dom))
    assert set(expected) <= sections, sorted(set(expected) - sections)
    shot = tmp_path / f"report_{name}.png"
    chromium([f"--screenshot={shot}", "--window-size=1200,2000", f"file://{page}#{expected[0]}"], tmp_path)
    assert shot.exists()
    pixels = matplotlib.image.imread(str(shot))
    # not a blank page: a good share of the pixels differ from the page's white
    assert (pixels[..., :3].min(axis=2) < 0.9).mean() > 0.02
    target = os.environ.get("RBSIM_SCREENSHOT_DIR")
    if target:
        shutil.copy(shot, os.path.join(target, shot.name))


@pytest.mark.skipif(CHROMIUM is None, reason="Debian's chromium is not installed (scripts/install-deps.sh)")
@pytest.mark.parametrize("name", sorted(CASES))
def test_report_renders(name, examples_dir, cli, tmp_path):
    example, changes, expected = CASES[name]
    case = rbsim.Case.from_file(os.path.join(examples_dir, f"{example}.toml"))
    for k, v in changes.items():
        case.set(k, v)
    case_file = tmp_path / f"{example}.toml"
    case_file.write_text(case.to_toml())
    for csv in (f for f in os.listdir(examples_dir) if f.endswith(".csv")):
        shutil.copy(os.path.join(examples_dir, csv), tmp_path / csv)
    out = tmp_path / "results"
    subprocess.run([cli, "run", str(case_file), "--out", str(out), "-q", "--report"], check=True,
                   capture_output=True)
    check_page(str(out / "report.html"), tmp_path, name, expected)


@pytest.mark.skipif(CHROMIUM is None, reason="Debian's chromium is not installed (scripts/install-deps.sh)")
def test_report_of_a_sweep(examples_dir, cli, tmp_path):
    out = tmp_path / "sweep"
    subprocess.run([cli, "sweep", os.path.join(examples_dir, "p2_spindle_pair.toml"), "--vary",
                    "operating.inner_ring_speed=2000:12000:6 rpm", "--vary", "operating.axial_load=100:300:2 N",
                    "--out", str(out), "-q"], check=True, capture_output=True)
    subprocess.run([cli, "report", str(out)], check=True, capture_output=True)
    check_page(str(out / "report.html"), tmp_path, "sweep", ["sweep"])


def test_report_refuses_a_folder_without_results(cli, tmp_path):
    p = subprocess.run([cli, "report", str(tmp_path)], capture_output=True, text=True)
    assert p.returncode == 2 and "summary.json" in p.stderr
