"""The Python module: plan and evaluate from files and dicts, errors, statuses, waypoints in both
frames, and planning on two threads at once. Run by CTest (PythonModule) under /usr/bin/python3."""
import json
import math
import os
import subprocess
import threading

import numpy as np
import pytest

import riskpath

SOURCE = os.environ.get("RISKPATH_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SCENARIO_1 = os.path.join(SOURCE, "examples", "paper-scenario-1.yaml")


def scenario(**extra):
    """Scenario 1's risk and the README's vehicle as a dict, with `extra` keys on top."""
    s = {
        "start": [0, 0],
        "risks": [{"position": [10, 0], "peak": 1.0, "decay": 0.02}],
        "vehicle": {"wheelbase_m": 3.0, "max_lateral_accel_g": 0.4, "speed_mps": 4.0, "radius_m": 2.7},
        "optimizer": {"seed": 1},
    }
    s.update(extra)
    return s


def test_plan_from_a_file_gives_the_cli_s_risk_to_the_last_bit():
    r = riskpath.plan(SCENARIO_1, seed=1)
    assert r.status == "ok"
    cli = os.environ.get("RISKPATH_CLI")
    if cli:
        out = subprocess.run([cli, "plan", SCENARIO_1, "--seed", "1", "-q"], capture_output=True, check=True, text=True)
        assert json.loads(out.stdout)["metrics"]["risk"] == r.risk
        # An algorithm override as the CLI's --algorithm (the other algorithm's sizes to defaults).
        fast = riskpath.plan(SCENARIO_1, seed=1, algorithm="fast")
        out = subprocess.run([cli, "plan", SCENARIO_1, "--seed", "1", "--algorithm", "fast", "-q"], capture_output=True,
                             check=True, text=True)
        assert json.loads(out.stdout)["metrics"]["risk"] == fast.risk
    assert r.risk == r.metrics["risk"]
    assert r.violations == []
    assert r.closest is None
    assert json.loads(r.to_json())["status"] == "ok"


def test_plan_from_a_dict_equals_the_same_scenario_from_a_file(tmp_path):
    path = tmp_path / "s.json"
    path.write_text(json.dumps(scenario()))
    a, b = riskpath.plan(scenario()), riskpath.plan(path)
    assert a.status == b.status == "ok"
    assert a.params == b.params and a.risk == b.risk


def test_evaluate_from_a_file_and_a_dict():
    published = {"x1": 0.967, "x2": 4.281, "x3": 4.055, "x4": 8.420, "h": 5.227}
    e = riskpath.evaluate(SCENARIO_1, published)
    assert e.status == "ok"
    assert e.metrics["length_m"] == pytest.approx(23.33, abs=0.01)  # docs/model.md §7
    f = riskpath.evaluate(scenario(), [0.967, 4.281, 4.055, 8.420, 5.227])
    assert f.metrics["length_m"] == e.metrics["length_m"]


def test_bad_input_raises_value_error_naming_the_field():
    bad = scenario()
    bad["vehicle"]["speed_mps"] = -1
    with pytest.raises(ValueError, match=r"vehicle\.speed_mps = -1: must be > 0"):
        riskpath.plan(bad)
    with pytest.raises(ValueError, match="algorithm"):
        riskpath.plan(scenario(), algorithm="simplex")
    with pytest.raises(ValueError, match=r"params\.h"):
        riskpath.evaluate(scenario(), {"x1": 1, "x2": 2, "x3": 3, "x4": 4})
    with pytest.raises(ValueError):
        riskpath.plan(os.path.join(SOURCE, "no-such-file.yaml"))


def test_no_feasible_path_is_a_status_with_the_closest_candidate():
    r = riskpath.plan(scenario(corridor={"left_m": 0.5, "right_m": 0.5}))
    assert r.status == "infeasible"
    assert r.risk is None
    assert r.closest is not None and set(r.closest["params"]) == {"x1", "x2", "x3", "x4", "h"}
    assert any(v["limit"] == "min_distance" for v in r.violations)
    assert r.argument.startswith("proven: ")


def test_waypoints_in_both_frames_agree_through_the_frame_transform():
    # Start at (100, 50), global path heading 90 deg: the path frame's +X is the scenario's +Y.
    r = riskpath.plan(scenario(start=[100, 50], heading_deg=90, risks=[{"position": [100, 60], "peak": 1, "decay": 0.02}]))
    assert r.status == "ok"
    path, local = r.waypoints(0.1, "path"), r.waypoints(0.1, frame="scenario")
    assert path.dtype.names == ("s", "x", "y", "yaw_rad", "curvature", "t_s", "speed_mps")
    assert local[0]["x"] == pytest.approx(100.0, abs=1e-12) and local[0]["y"] == pytest.approx(50.0, abs=1e-12)
    assert local[0]["yaw_rad"] == pytest.approx(math.pi / 2, abs=1e-12)
    np.testing.assert_allclose(local["x"], 100.0 - path["y"], atol=1e-9)
    np.testing.assert_allclose(local["y"], 50.0 + path["x"], atol=1e-9)
    np.testing.assert_allclose(np.cos(local["yaw_rad"] - math.pi / 2), np.cos(path["yaw_rad"]), atol=1e-12)
    np.testing.assert_array_equal(local["s"], path["s"])
    np.testing.assert_allclose(path["t_s"], path["s"] / 4.0)
    assert (path["speed_mps"] == 4.0).all()


def test_yaw_follows_the_tangent():
    # Each 1 mm chord's direction against the mean yaw at its ends: they differ by the chord's
    # discretisation, O(dk/ds ds^2), ~5e-5 rad at 1 cm on this path's steepest curvature rise.
    w = riskpath.plan(scenario()).waypoints(0.001)
    chord = np.arctan2(np.diff(w["y"]), np.diff(w["x"]))
    middle = 0.5 * (w["yaw_rad"][1:] + w["yaw_rad"][:-1])
    keep = np.diff(w["s"]) > 1e-4  # the short step at P5
    np.testing.assert_allclose(chord[keep], middle[keep], atol=1e-6)


def test_geodetic_waypoints_carry_lon_lat():
    r = riskpath.plan(os.path.join(SOURCE, "examples", "test-vehicle.yaml"))
    w, p = r.waypoints(1.0, "scenario"), r.waypoints(1.0)
    assert "lon_deg" in w.dtype.names and "lat_deg" in w.dtype.names
    assert w[0]["lon_deg"] == pytest.approx(108 + 16 / 60 + 8.02 / 3600, abs=1e-9)
    assert w[0]["x"] == pytest.approx(0.0, abs=1e-9) and w[0]["yaw_rad"] == pytest.approx(math.pi / 2, abs=1e-9)
    np.testing.assert_array_equal(p["lon_deg"], w["lon_deg"])  # the same points in either frame


def test_two_threads_plan_at_once_as_one_after_the_other():
    jobs = [scenario(), scenario(risks=[{"position": [8, -6], "peak": 1, "decay": 0.02}])]
    sequential = [riskpath.plan(s).params for s in jobs]
    results = [None, None]

    def run(i):
        results[i] = riskpath.plan(jobs[i]).params

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == sequential


def test_several_risks_are_planned_by_the_chain_as_the_cli_plans_them():
    two = os.path.join(SOURCE, "examples", "two-risks.yaml")
    r = riskpath.plan(two, seed=1)
    assert r.status == "ok"
    assert len(r.params["offsets_m"]) == 2 and len(r.params["shapes"]) == 3
    cli = os.environ.get("RISKPATH_CLI")
    if cli:
        out = subprocess.run([cli, "plan", two, "--seed", "1", "-q"], capture_output=True, check=True, text=True)
        assert json.loads(out.stdout)["metrics"]["risk"] == r.risk
    w = r.waypoints(0.05)
    risks = json.loads(r.to_json())["risks"]
    for risk in risks:  # clear of every keep-out circle
        d = np.hypot(w["x"] - risk["position"][0], w["y"] - risk["position"][1])
        assert d.min() > risk["radius_m"] - 1e-9
    # The chain's genes back through evaluate give the same report.
    p = r.params
    genes = list(p["offsets_m"]) + [s[k] for s in p["shapes"] for k in ("p1", "p2", "p3", "p4")] + [p["exit_length_m"]]
    assert riskpath.evaluate(two, genes).risk == pytest.approx(r.risk, rel=1e-12)


def test_a_road_that_bends_gives_road_stations_in_the_waypoints():
    r = riskpath.plan(os.path.join(SOURCE, "examples", "curved-road-geodetic.yaml"), seed=1)
    assert r.status == "ok"
    w = r.waypoints(0.5, frame="scenario")
    assert {"road_s_m", "offset_m", "lon_deg", "lat_deg"} <= set(w.dtype.names)
    assert np.all(np.diff(w["road_s_m"]) > 0)
    assert abs(w["offset_m"][-1]) < 1e-9 and np.abs(w["offset_m"]).max() <= 8.0 + 1e-9  # the corridor
