"""chairnav bench / report: grids, keys, the resumable store, engines, bad input (issue #14).

Sweeps here are tiny (the potential-field and pure-pursuit planners on the paper's small rooms run
in 20-60 ms) so that the whole file stays well under a minute and a half on two cores.
"""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

import chairnav as cn
from chairnav import bench, bench_report

PY = sys.executable
ENTRY = "import sys; from chairnav.bench import main; sys.exit(main(sys.argv[1:]))"
FAST = ["paper-case1", "paper-case2"]


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        [str(Path(bench.__file__).resolve().parents[1]), env.get("PYTHONPATH", "")]
    )
    env.pop("CI", None)
    return env


def _cli(*argv, timeout=120):
    return subprocess.run(
        [PY, "-c", ENTRY, *map(str, argv)], env=_env(), capture_output=True, text=True,
        timeout=timeout,
    )


def _comparable(rows):
    """Rows keyed by run, without the columns that measure the machine."""
    return {
        r["key"]: {k: v for k, v in r.items() if k not in bench.TIMING_COLUMNS} for r in rows
    }


# --------------------------------------------------------------------------------------------
# Grids and keys


def test_seeds_parse_ranges_and_lists():
    assert bench.parse_seeds("0-3") == [0, 1, 2, 3]
    assert bench.parse_seeds("5,1,1,2-3") == [1, 2, 3, 5]
    for bad in ("a", "3-1", "1,,2", "-1"):
        with pytest.raises(bench.BenchError, match="--seeds"):
            bench.parse_seeds(bad)


def test_param_grid_is_the_cross_product_per_planner():
    sweep = bench.define_sweep(
        ["paper-case1"], ["pso", "dwa"], [0, 1],
        ["pso.alpha3=0.05,0.1,0.3", "pso.particles=20,40", "navigator.goal_tolerance=0.2,0.3"],
    )
    pso = sweep.settings("pso")
    dwa = sweep.settings("dwa")
    assert len(pso) == 3 * 2 * 2 and len(dwa) == 2  # a pso grid does not multiply dwa's runs
    assert {"navigator.goal_tolerance": 0.3, "pso.alpha3": 0.1, "pso.particles": 40} in pso
    assert all(isinstance(s["pso.particles"], int) for s in pso)
    tasks = bench.expand_runs(sweep)
    assert len(tasks) == 1 * 2 * (12 + 2)
    assert len({t["key"] for t in tasks}) == len(tasks)
    # keys are the definition, not the order: the same sweep written another way has the same keys
    again = bench.define_sweep(
        ["paper-case1"], ["pso", "dwa"], [1, 0],
        ["navigator.goal_tolerance=0.2,0.3", "pso.particles=20,40", "pso.alpha3=0.05,0.1,0.3"],
    )
    assert {t["key"] for t in bench.expand_runs(again)} == {t["key"] for t in tasks}


@pytest.mark.parametrize(
    "planners, params, message",
    [
        (["nope"], [], "unknown planner 'nope'"),
        (["dwa"], ["pso.alpha3=0.1"], "planner 'pso' is not in --planners"),
        (["pso"], ["pso.bogus=1"], "unknown parameter 'bogus' of pso"),
        (["pso"], ["pso.alpha3=abc"], "expected a number, got 'abc'"),
        (["pso"], ["pso.particles=2.5"], "expected an integer, got '2.5'"),
        (["pso"], ["pso.particles=-3"], "particles must be positive"),
        (["pso"], ["pso.warm_start=maybe"], "expected true or false"),
        (["pso"], ["wheels.x=1"], "unknown planner or group 'wheels'"),
        (["pso"], ["pso.alpha3=0.1", "pso.alpha3=0.2"], "given twice"),
        (["pso"], ["sensor.beams=x"], "expected an integer"),
    ],
)
def test_bad_parameters_are_named(planners, params, message):
    with pytest.raises(bench.BenchError, match=message):
        bench.define_sweep(["paper-case1"], planners, [0], params)


def test_suites_resolve_names_dirs_and_files(tmp_path):
    for name in ("a", "b"):
        (tmp_path / f"{name}.yaml").write_text(cn.scenario_path("paper-case1").read_text())
    worlds = bench.resolve_suite(str(tmp_path))
    assert [w.world_id for w in worlds] == [f"{tmp_path.name}/a", f"{tmp_path.name}/b"]
    assert {w.family for w in worlds} == {tmp_path.name}
    assert bench.resolve_suite(str(tmp_path / "a.yaml"))[0].world_id == "a"
    assert bench.resolve_suite("paper-fig1")[0].family == "paper-fig1"
    with pytest.raises(bench.BenchError, match="unknown suite 'doors-9999'"):
        bench.resolve_suite("doors-9999")


# --------------------------------------------------------------------------------------------
# One sweep, end to end


def _reference_sweep(out, workers=2):
    return bench.run_sweep(
        bench.define_sweep(FAST, ["potential-field", "pure-pursuit"], [0, 1],
                           ["potential-field.repulsion_gain=0.02,0.04"]),
        out, workers=workers, progress=False,
    )


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    out = tmp_path_factory.mktemp("ref") / "sweep"
    stats = _reference_sweep(out)
    return out, stats, bench.load_results(out)


def test_sweep_stores_one_row_per_run(reference):
    out, stats, rows = reference
    assert stats == {"total": 2 * 2 * 3, "skipped": 0, "ran": 12, "errors": 0}
    assert len(rows) == 12 and len({r["key"] for r in rows}) == 12
    bare = cn.simulate(cn.load_scenario("paper-case1"), planner="potential-field", seed=1,
                       planner_params={"repulsion_gain": 0.04})
    row = next(r for r in rows if r["world"] == "paper-case1" and r["seed"] == 1
               and r["params"] == '{"potential-field.repulsion_gain":0.04}')
    assert row["status"] == bare.status and row["error"] == ""
    for name, value in bare.metrics.items():
        if name not in bench.TIMING_COLUMNS:
            assert row[name] == pytest.approx(value, rel=0, abs=0), name
    assert row["wall_time"] > 0
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["sweep"]["planners"] == ["potential-field", "pure-pursuit"]
    assert not list((out / "results").glob(".*"))  # no temporary left behind


def test_rerun_skips_stored_keys(reference):
    out, _, rows = reference
    again = _reference_sweep(out)
    assert again == {"total": 12, "skipped": 12, "ran": 0, "errors": 0}
    assert len(bench.load_results(out)) == len(rows)


def test_another_sweep_in_the_same_dir_is_refused(reference):
    out, _, rows = reference
    before = sorted(p.name for p in (out / "results").iterdir())
    r = _cli("bench", "paper-case1", "--planners", "potential-field", "--out", out)
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and "holds another sweep" in r.stderr
    assert sorted(p.name for p in (out / "results").iterdir()) == before


def test_a_run_that_raises_is_recorded_and_the_sweep_goes_on(tmp_path):
    good = yaml.safe_load(cn.scenario_path("paper-case2").read_text())
    # Raises when the run loads it (the loader refuses a planner period that is not the
    # scenario's): each of its runs becomes an error row, and the good world still runs.
    bad = dict(good, planners={"dwa": {"dt": 0.2}})
    suite = tmp_path / "suite"
    suite.mkdir()
    (suite / "bad-dwa.yaml").write_text(yaml.safe_dump(bad))
    (suite / "good.yaml").write_text(yaml.safe_dump(good))
    out = tmp_path / "sweep"
    r = _cli("bench", suite, "--planners", "dwa,potential-field", "--seeds", "0",
             "--out", out, "--workers", "1")
    assert r.returncode == 0, r.stderr
    rows = {(x["world"].split("/")[-1], x["planner"]): x for x in bench.load_results(out)}
    for planner in ("dwa", "potential-field"):
        assert rows[("bad-dwa", planner)]["status"] == "error"
        assert "ScenarioError" in rows[("bad-dwa", planner)]["error"]
        assert "planners.dwa.dt" in rows[("bad-dwa", planner)]["error"]
    assert rows[("good", "potential-field")]["status"] == "reached"
    assert "2 raised" in r.stderr


# --------------------------------------------------------------------------------------------
# Killed mid-sweep: nothing lost, nothing twice


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGKILL])
def test_killed_sweep_resumes_to_the_uninterrupted_rows(tmp_path, sig):
    args = ["bench", "paper-fig1", "paper-case1", "--planners", "potential-field,pure-pursuit",
            "--seeds", "0-11", "--workers", "2", "--batch-size", "1", "--no-progress"]
    out = tmp_path / "sweep"
    # SIGINT's default disposition in the child, even when this runner ignores it (started in
    # the background), so that the interrupt is the Ctrl-C it stands for.
    p = subprocess.Popen([PY, "-c", ENTRY, *args, "--out", str(out)], env=_env(),
                         stderr=subprocess.PIPE, text=True, start_new_session=True,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            if len(list((out / "results").glob("part-*.parquet"))) >= 4:
                break
            time.sleep(0.01)
        if sig == signal.SIGKILL:
            os.killpg(p.pid, sig)  # the whole group: the parent and its pool workers
        else:
            os.kill(p.pid, sig)  # the parent only, as Ctrl-C's first effect that matters
        _, err = p.communicate(timeout=30)
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
    partial = bench.load_results(out)
    assert 4 <= len(partial) < 48, "the kill must land mid-sweep"
    if sig == signal.SIGINT:
        assert p.returncode == 130 and "resume" in err and "Traceback" not in err
    r = _cli(*args, "--out", out)
    assert r.returncode == 0, r.stderr
    rows = bench.load_results(out)
    assert len(rows) == 48 and len({x["key"] for x in rows}) == 48
    ref_out = tmp_path / "ref"
    assert _cli(*args, "--out", ref_out).returncode == 0
    assert _comparable(rows) == _comparable(bench.load_results(ref_out))


# --------------------------------------------------------------------------------------------
# Engines


def test_dask_local_cluster_and_scheduler_give_the_pool_rows(reference, tmp_path):
    import distributed
    _, _, rows = reference
    sweep = bench.define_sweep(FAST, ["potential-field", "pure-pursuit"], [0, 1],
                               ["potential-field.repulsion_gain=0.02,0.04"])
    stats = bench.run_sweep(sweep, tmp_path / "local", workers=2, dask="local", progress=False)
    assert stats["ran"] == 12
    assert _comparable(bench.load_results(tmp_path / "local")) == _comparable(rows)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, host="127.0.0.1",
                                  dashboard_address=":0", silence_logs=40) as cluster:
        stats = bench.run_sweep(sweep, tmp_path / "tcp", dask=cluster.scheduler_address,
                                progress=False)
    assert stats["ran"] == 12
    assert _comparable(bench.load_results(tmp_path / "tcp")) == _comparable(rows)


def test_dask_broadcasts_the_worlds_and_a_world_that_does_not_load_is_an_error_row(tmp_path):
    import distributed  # noqa: F401
    good = yaml.safe_load(cn.scenario_path("paper-case2").read_text())
    suite = tmp_path / "suite"
    suite.mkdir()
    (suite / "bad-dwa.yaml").write_text(yaml.safe_dump(dict(good, planners={"dwa": {"dt": 0.2}})))
    (suite / "good.yaml").write_text(yaml.safe_dump(good))
    sweep = bench.define_sweep([str(suite)], ["dwa", "potential-field"], [0])
    assert set(bench._preload(bench.expand_runs(sweep))) == {f"{suite.name}/good"}
    bench.run_sweep(sweep, tmp_path / "pool", workers=1, progress=False)
    with bench.local_cluster(2) as cluster:
        # The workers get the loaded world from the broadcast, not from the file: moving the
        # files away after the sweep's definition leaves the good world's rows as they were.
        (suite / "good.yaml").rename(tmp_path / "moved.yaml")
        bench.run_sweep(sweep, tmp_path / "dask", dask=cluster.scheduler_address, progress=False)
    pool, dask = (_comparable(bench.load_results(tmp_path / d)) for d in ("pool", "dask"))
    assert dask == pool
    assert {r["status"] for k, r in dask.items() if "bad-dwa" in k} == {"error"}
    assert {r["status"] for k, r in dask.items() if "/good|" in k} == {"reached"}


def test_unreachable_scheduler_is_one_line_within_10_s(tmp_path):
    import distributed  # noqa: F401  (the test command installs the [dask] extra)
    t0 = time.monotonic()
    r = _cli("bench", "paper-case1", "--planners", "potential-field", "--dask",
             "tcp://127.0.0.1:9", "--out", tmp_path / "x")
    assert time.monotonic() - t0 < 10
    assert r.returncode == 2 and r.stderr.count("\n") == 1
    assert r.stderr.startswith("chairnav: --dask tcp://127.0.0.1:9: cannot reach the scheduler")


@pytest.mark.parametrize(
    "argv, message",
    [
        (["nope-suite"], "unknown suite 'nope-suite'"),
        (["paper-case1", "--planners", "potential-field", "--param", "pso.alpha3=0.1"],
         "planner 'pso' is not in --planners"),
        (["paper-case1", "--planners", "pso", "--param", "pso.alpha3=x"], "expected a number"),
        (["paper-case1", "--dask", "nowhere"], "expected 'local' or a scheduler address"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(argv, message, tmp_path, capsys):
    assert bench.main(["bench", *argv, "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err and err.startswith("chairnav: ")


def test_no_progress_bar_under_ci(monkeypatch):
    monkeypatch.setenv("CI", "1")
    assert bench._Progress(10, 0, None).bar is None


# --------------------------------------------------------------------------------------------
# Report


def test_bootstrap_is_seeded_and_over_worlds():
    rows = [{"world": f"w{i}", "status": "reached" if i < 3 else "collision"} for i in range(4)]
    rows += [{"world": "w0", "status": "reached"}] * 3  # one world's seeds stay together
    rate, low, high = bench_report.bootstrap_rate(rows, ("reached",), 500, seed=3)
    assert rate == pytest.approx(6 / 7)
    assert 0 <= low < rate < high <= 1 or high == 1
    assert bench_report.bootstrap_rate(rows, ("reached",), 500, seed=3) == (rate, low, high)
    assert bench_report.pareto_front([(1.0, 5.0), (0.9, 3.0), (0.8, 4.0), (1.0, 6.0)]) == [1, 0]


def test_report_writes_rates_boxplots_and_pareto(reference, tmp_path):
    out, _, rows = reference
    r = _cli("report", out, "--out", tmp_path / "rep", "--bootstrap", "200")
    assert r.returncode == 0, r.stderr
    md = (tmp_path / "rep" / "report.md").read_text()
    for status in ("success", "collision", "stuck"):
        assert status in md
    expected = sum(x["status"] == "reached" for x in rows if x["planner"] == "pure-pursuit")
    assert f"| pure-pursuit | 4 | 2 | {100 * expected / 4:.0f} %" in md
    assert "## Per world family" in md and "Pareto front" in md and "sum_abs_dw" in md
    for png in ("metrics.png", "pareto-potential-field.png"):
        assert (tmp_path / "rep" / png).stat().st_size > 1000
    assert _cli("report", tmp_path).returncode == 2
