"""Sweeps and slip series on a Dask LocalCluster of 2 workers: equal to the local run, and complete when a worker
is killed mid-run."""

import os
import signal
import threading
import time

import numpy as np
import pandas as pd
import pytest

import rbsim
import rbsim.distributed as rd

distributed = pytest.importorskip("dask.distributed")

GRID = {"operating.inner_ring_speed": "1000:12000:40 rpm", "operating.axial_load": "50:500:25 N"}  # 1000 points


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def turbine_series(seed: int, seconds: int = 86400) -> pd.DataFrame:
    """A day of 1 Hz SCADA-like conditions for the P3 bearing: speed and torque wandering around their rated values,
    a slowly varying oil temperature."""
    rng = np.random.default_rng(seed)
    t = np.arange(seconds, dtype=float)
    speed = np.clip(1100 + np.cumsum(rng.normal(0, 4, seconds)), 300, 1440)
    torque = np.clip(6000 + np.cumsum(rng.normal(0, 40, seconds)), 500, 12000)
    oil = 45 + 5 * np.sin(2 * np.pi * t / 86400)
    return pd.DataFrame({"time_s": t, "shaft_speed_rpm": speed, "oil_temperature_degC": oil, "torque_Nm": torque,
                         "disk_force_N": np.zeros(seconds)})


def test_sweep_of_1000_points_equals_local(client, examples_dir):
    case = os.path.join(examples_dir, "p2_spindle_pair.toml")
    local = rbsim.sweep(case, GRID, threads=2)
    remote = rd.sweep(case, GRID, client=client)
    assert len(local) == 1000
    pd.testing.assert_frame_equal(local, remote, check_dtype=False)


def test_four_turbines_one_day_equal_local(client, examples_dir):
    case = rbsim.Case.from_file(os.path.join(examples_dir, "p3_startup.toml"))
    series = {f"turbine_{k}": turbine_series(k) for k in range(4)}
    remote = rd.slip_series_set(case, series, client=client, chunk_seconds=3 * 3600)
    for name, s in series.items():
        local = rbsim.slip_series(case, s["time_s"], s["shaft_speed_rpm"], s["oil_temperature_degC"],
                                  torque=s["torque_Nm"], disk_force=s["disk_force_N"], threads=2)
        assert len(remote[name]) == 86400
        pd.testing.assert_frame_equal(local, remote[name], check_dtype=False)


def test_a_killed_worker_loses_no_point(client, examples_dir):
    case = os.path.join(examples_dir, "p2_spindle_pair.toml")
    local = rbsim.sweep(case, GRID, threads=2)
    pids = client.run(os.getpid)  # worker address -> process id
    victim = sorted(pids.values())[0]
    progress, killed_at = [], []

    def kill_when_started():
        while len(progress) < 3:
            time.sleep(0.001)
        os.kill(victim, signal.SIGKILL)
        killed_at.append(len(progress))

    killer = threading.Thread(target=kill_when_started)
    killer.start()
    remote = rd.sweep(case, GRID, client=client, chunk_points=20,
                      progress=lambda stage, done, total, elapsed: progress.append(done))
    killer.join()
    assert killed_at and killed_at[0] < 45  # killed mid-run, with chunks still to come
    assert victim not in client.run(os.getpid).values()  # the victim is gone (its nanny may have restarted it) ...
    assert progress[-1] == len(progress) == 50  # ... and every chunk still arrived
    pd.testing.assert_frame_equal(local, remote, check_dtype=False)
