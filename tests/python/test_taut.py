"""Tests of the Python module (run by make check through CTest, PYTHONPATH=build/python)."""

import json
import os
import signal
import subprocess
import tempfile
import threading

import numpy as np
import pytest

import taut

CLI = os.environ.get("TAUT_CLI", "build/bin/taut")
SHARED = os.environ.get("TAUT_SHARED") or os.environ.get("TAUT_DEFAULT_SHARED", "../shared")


def test_version():
    assert taut.__version__.count(".") == 2


def test_arrays_round_trip_and_share_memory():
    t = np.linspace(0, 2 * np.pi, 90, endpoint=False)
    pts = np.stack([np.sin(t) + 2 * np.sin(2 * t), np.cos(t) - 2 * np.cos(2 * t), -np.sin(3 * t)], axis=1)
    link = taut.Link(pts)
    assert link.component_count == 1 and link.vertex_count == 90 and link.closed == [True]
    assert np.array_equal(link.points[0], pts)
    view = link.points[0]
    view[0, 0] += 1.0  # a view into the link, not a copy
    assert link.points[0][0, 0] == pts[0, 0] + 1.0
    two = taut.Link([pts, pts + 10.0], closed=[True, False])
    assert two.closed == [True, False] and len(two) == 2
    assert taut.Link([pts, pts + 10.0], open=[False, True]).closed == [True, False]
    assert taut.Link(pts, open=True).closed == [False]
    with tempfile.TemporaryDirectory() as d:
        for ext in ("vect", "tsv", "json"):
            path = os.path.join(d, "k." + ext)
            two.write(path)
            again = taut.read(path)
            assert again.closed == [True, True] if ext == "tsv" else again.closed == [True, False]
            assert np.allclose(again.points[1], pts + 10.0)
        with pytest.raises(RuntimeError):
            two.write(os.path.join(d, "k.vect"))  # refuses to replace a file


def test_measure_agrees_with_the_cli():
    link = taut.make("trefoil:120")
    m = taut.measure(link)
    cli = json.loads(subprocess.run([CLI, "measure", "trefoil:120", "--json"], capture_output=True, check=True).stdout)
    for key in ("ropelength", "thickness", "length", "struts", "kinks", "minrad_min"):
        assert m[key] == pytest.approx(cli[key], rel=1e-12), key
    assert m["strut_edges"].shape == (m["struts"], 4)
    assert m["kink_vertices"].shape == (m["kinks"], 2)
    assert np.all(m["strut_lengths"] > 0)


def test_tighten_equals_the_cli():
    result = taut.tighten(taut.make("trefoil:90"))
    with tempfile.TemporaryDirectory() as d:
        subprocess.run([CLI, "tighten", "trefoil:90", "-o", os.path.join(d, "run")], capture_output=True, check=True)
        with open(os.path.join(d, "run", "summary.json")) as f:
            cli = json.load(f)
        final = taut.read(os.path.join(d, "run", "final.vect"))
    assert result.converged and cli["termination"] == "converged"
    assert result.ropelength == pytest.approx(cli["ropelength"], rel=1e-9)
    assert result.steps == cli["steps"]
    assert np.allclose(result.link.points[0], final.points[0], atol=1e-12)
    log = result.log
    assert len(log["step"]) == result.steps and log["ropelength"][-1] > 0
    assert [s["kind"] for s in result.stages] == [s["kind"] for s in cli["stages"]]
    assert taut.identify(result.link)["type"] == "3_1"


def test_a_progress_callable_stops_the_run():
    seen = []

    def progress(step):
        seen.append(step["ropelength"])
        return step["step"] < 25

    result = taut.tighten("trefoil:90", progress=progress)
    assert result.termination == "interrupted"
    assert result.steps == 25 and len(seen) == 25


def test_ctrl_c_stops_the_run_with_keyboard_interrupt():
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        taut.tighten("trefoil:300", stop_residual=1e-9, plateau_window=0, max_steps=10**6)
    timer.cancel()


def test_identify_curves_codes_and_names():
    assert taut.identify("pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]]")["type"] == "3_1"
    assert taut.identify("dt:4 6 2")["type"] == "3_1"
    hopf = taut.identify(taut.make("hopf"))
    assert hopf["type"] == "2^2_1" and hopf["components"] == 2
    if os.path.exists(os.path.join(SHARED, "data", "knot_atlas_gpl", "PD4Knots.m")):
        os.environ["TAUT_SHARED"] = SHARED
        assert taut.identify("7_4")["type"] == "7_4"
        assert taut.identify(taut.make("6^3_2"))["type"] == "6^3_2"


def test_bad_input_raises_value_error_with_file_and_line():
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "bad.tsv")
        with open(path, "w") as f:
            f.write("0 0 0\n1 x 0\n")
        with pytest.raises(ValueError, match=r"bad\.tsv:2:"):
            taut.read(path)
    with pytest.raises(ValueError):
        taut.Link(np.zeros((3, 2)))
    with pytest.raises(ValueError):
        taut.Link(np.zeros((3, 3)))  # repeats a vertex
    with pytest.raises(ValueError):
        taut.identify("pd:[[1,5,2]]")
    with pytest.raises(TypeError, match="unknown option"):
        taut.tighten("trefoil:60", max_stpes=3)
    with pytest.raises(ValueError):
        taut.tighten("trefoil:60", method="fastest")


def test_atlas_rows():
    with tempfile.TemporaryDirectory() as d:
        db = os.path.join(d, "a.sqlite")
        subprocess.run([CLI, "atlas", "trefoil:24", "--db", db, "--max-steps-per-run", "20", "--coarsen", "1",
                        "--resolution", "0"], capture_output=True, check=True)
        rows = taut.atlas_rows(db)
        assert len(rows) == 1 and rows[0]["type"] == "3_1" and rows[0]["steps"] == 20
        with pytest.raises(ValueError):
            taut.atlas_rows(os.path.join(d, "missing.sqlite"))


def test_shipped_atlas_rows_and_curves():
    source = os.environ.get("TAUT_SOURCE_DIR", ".")
    rows = taut.shipped_atlas(os.path.join(source, "data", "atlas"))
    trefoil = next(r for r in rows if r["name"] == "3_1")
    link = trefoil["link"]
    assert link.vertex_count == trefoil["vertices"] and trefoil["type"] == "3_1"
    assert taut.measure(link)["ropelength"] == pytest.approx(trefoil["ropelength"], rel=1e-6)
    assert taut.measure(link)["thickness"] == pytest.approx(0.5, rel=1e-9)
    assert trefoil["command"].startswith("taut atlas '3_1'")
    with pytest.raises(ValueError, match="atlas.csv"):
        taut.shipped_atlas(os.path.join(source, "no-such-atlas"))


def test_mesh_adsorb_and_inflate():
    knot = taut.make("trefoil:200")
    m = taut.mesh(knot, radius=0.1, sides=24)
    assert m["triangles"].shape == (2 * 200 * 24, 3) and m["vertices"].shape == (200 * 24, 3)
    assert m["volume"] == pytest.approx(np.pi * 0.1**2 * knot.length(), rel=0.03)  # a thin tube: pi r^2 L
    a = taut.adsorb(scene="tennis-ball", elements=40, max_iterations=50)
    assert a["iterations_step2"] == 50 and a["nodes"].shape == (80, 3)
    assert a["B_inf"] < 1e-10 and a["C_inf"] < 1e-10  # on the surface, lengths kept
    inflated = taut.inflate("trefoil", elements=40, max_outer=2)
    assert inflated["outer_iterations"] == 2 and inflated["ropelength"] < inflated["ropelength_initial"]
    assert taut.identify(inflated["link"])["type"] == "3_1"
    with pytest.raises(ValueError):
        taut.adsorb(scene="no-such-scene")


def test_relax_lowers_the_energy_and_keeps_the_type():
    start = taut.make("dt:4 10 14 12 2 8 6")
    relaxed, summary = taut.relax(start, steps=10)
    assert summary["steps"] == 10 and summary["energy"] < 0.8 * summary["energy_initial"]
    assert summary["ropelength"] < 0.8 * summary["ropelength_initial"]
    assert relaxed.length() == pytest.approx(start.length(), rel=1e-6)
    assert taut.identify(relaxed)["type"] == "7_2"
    coarse, summary = taut.relax(start, vertices=84, steps=10)
    assert coarse.vertex_count == 84 and summary["vertices"] == 84
    with pytest.raises(ValueError):
        taut.relax(start, metric="h1")
