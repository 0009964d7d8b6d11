"""Issue 10, Python side: hostile input fails fast with a named error, never with a crash.

Every case runs in a fresh interpreter of its own, with its address space capped and a timeout:
a YAML bomb that expands, a hang, a runaway allocation or a segfault in the extension then fails
that one case (with the child's output in the message) instead of taking pytest down. A child
prints one ``RESULT {json}`` line per call it checks: what the call returned or raised, and how
long it took. Item numbers are the issue's.
"""

import ast
import json
import os
import resource
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

import chairnav

#: Address space of a child [bytes]: an interpreter with chairnav and matplotlib uses ~200 MB, so
#: anything that expands (an alias bomb, a 1e20-cell grid) hits this at once.
MEMORY_CAP = 1 << 30
#: The folder that holds the chairnav package under test (a source tree or site-packages).
PACKAGE_ROOT = str(Path(chairnav.__file__).resolve().parents[1])

PRELUDE = """
import json, sys, time
def report(f):
    t0 = time.perf_counter()
    try:
        value = f()
    except BaseException as e:
        out = {"raised": type(e).__name__, "mro": [c.__name__ for c in type(e).__mro__],
               "message": str(e)}
    else:
        out = {"raised": None, "value": repr(value)[:500]}
    out["ms"] = 1000 * (time.perf_counter() - t0)
    print("RESULT " + json.dumps(out), flush=True)
    return out
"""

MINIMAL = """\
world: {bounds: [[0, 6], [0, 4]], resolution: 0.5}
obstacles:
  - {type: box, center: [3, 3], size: [1, 1]}
start: {x: 1, y: 1, theta: 0}
goal: [5, 1]
"""


def _env(**extra):
    env = dict(os.environ)
    parts = [PACKAGE_ROOT] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else [])
    env["PYTHONPATH"] = os.pathsep.join(parts)
    env["MPLBACKEND"] = "Agg"
    env.pop("CHAIRNAV_DEBUG", None)
    env.update(extra)
    return env


def _limits():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP, MEMORY_CAP))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))  # a crash leaves no core file behind
    # SIGINT as a terminal delivers it, even when the test runner itself ignores it (started
    # in the background, its children would inherit the ignore and never see Ctrl-C).
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def child(code, timeout=60, cwd=None):
    """Run `code` (after PRELUDE) in a capped interpreter; its RESULT records, in order."""
    proc = subprocess.run(
        [sys.executable, "-W", "error", "-c", PRELUDE + textwrap.dedent(code)],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=_env(),
        preexec_fn=_limits,
        cwd=cwd,
    )
    assert proc.returncode == 0, (
        f"child exited with {proc.returncode}\nstdout:\n{proc.stdout[-3000:]}\n"
        f"stderr:\n{proc.stderr[-5000:]}"
    )
    results = [
        json.loads(line[7:]) for line in proc.stdout.splitlines() if line.startswith("RESULT ")
    ]
    assert results, f"the child reported nothing\nstdout:\n{proc.stdout}\nstderr:\n{proc.stderr}"
    return results


def cli(*args, timeout=60, cwd=None, **env):
    """``python -m chairnav ARGS`` in a capped interpreter."""
    return subprocess.run(
        [sys.executable, "-W", "error", "-m", "chairnav", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=_env(**env),
        preexec_fn=_limits,
        cwd=cwd,
    )


def raised(result, name, *fragments):
    """`result` is an exception that is a `name` (or a subclass) whose message has `fragments`."""
    assert result["raised"] is not None, f"expected {name}, the call returned {result['value']}"
    assert name in result["mro"], f"expected {name}, got {result['raised']}: {result['message']}"
    for fragment in fragments:
        assert fragment in result["message"], (fragment, result["message"])
    # Never a pybind11 dump: a C++ type name or the overload list means an unchecked argument.
    assert "Unable to cast" not in result["message"], result["message"]
    assert "incompatible function arguments" not in result["message"], result["message"]


def one_line_error(proc, code, *fragments):
    """The CLI exited with `code` and said so in one line on stderr, no traceback."""
    assert proc.returncode == code, (proc.returncode, proc.stdout[-2000:], proc.stderr[-3000:])
    assert "Traceback" not in proc.stderr, proc.stderr
    lines = [line for line in proc.stderr.splitlines() if line.strip()]
    assert lines and lines[-1].startswith("chairnav: "), proc.stderr
    for fragment in fragments:
        assert fragment in lines[-1], (fragment, lines[-1])
    return lines


def replace_keys(body):
    """MINIMAL with `body` appended, less MINIMAL's own top-level keys that `body` sets."""
    keys = {line.split(":")[0] for line in body.splitlines() if line[:1].isalpha()}
    kept, skipping = [], False
    for line in MINIMAL.splitlines():
        if line[:1].isalpha():
            skipping = line.split(":")[0] in keys
        if not skipping:
            kept.append(line)
    return "\n".join(kept) + "\n" + body + "\n"


def billion_laughs(levels=9, width=9, padding=1900):
    """The classic exponential-entity file: `width` ** `levels` strings from ~2 kB of YAML."""
    lines = ["lol0: &lol0 [" + ", ".join(['"lol"'] * width) + "]"]
    for i in range(1, levels):
        lines.append(f"lol{i}: &lol{i} [" + ", ".join([f"*lol{i - 1}"] * width) + "]")
    text = "\n".join(lines) + "\nobstacles: []\nstart: [0, 0]\ngoal: [1, 1]\n"
    return text + "#" * max(0, padding - len(text)) + "\n"


# --------------------------------------------------------------------------------------------
# 4. YAML alias bombs, huge and deep documents, unbounded values in messages


def test_alias_bomb_is_refused_within_100_ms(tmp_path):
    bomb = tmp_path / "bomb.yaml"
    bomb.write_text(billion_laughs())
    assert 1800 <= bomb.stat().st_size <= 2100  # the 1.9 KB of the issue
    (r,) = child(f"""
        import chairnav as cn
        cn.load_scenario("paper-fig1")  # the first load imports and warms up what loading needs
        report(lambda: cn.load_scenario({str(bomb)!r}))
    """)
    raised(r, "ScenarioError", str(bomb), "anchors (&lol0) are refused")
    assert r["ms"] < 100
    assert len(r["message"]) < 300


def test_aliases_and_merge_keys_are_refused_even_when_harmless(tmp_path):
    anchored = tmp_path / "anchor.yaml"
    anchored.write_text(MINIMAL + "places: {a: &p [1, 1], b: [2, 2]}\n")
    merged = tmp_path / "merge.yaml"
    merged.write_text(MINIMAL + "world2: {<<: {resolution: 0.5}}\n")
    a, m = child(f"""
        import chairnav as cn
        report(lambda: cn.load_scenario({str(anchored)!r}))
        report(lambda: cn.load_scenario({str(merged)!r}))
    """)
    raised(a, "ScenarioError", "anchor.yaml:6:", "anchors (&p) are refused")
    raised(m, "ScenarioError", "merge.yaml:6:", "merge keys (<<) are refused")


def test_a_document_over_4_mib_is_refused_without_parsing_it(tmp_path):
    big = tmp_path / "big.yaml"
    with open(big, "w") as f:
        f.write(MINIMAL)
        line = "# " + "x" * 1021 + "\n"  # 1 KiB comment lines
        for _ in range(4 * 1024 + 1):
            f.write(line)
    (r,) = child(f"""
        import chairnav as cn
        report(lambda: cn.load_scenario({str(big)!r}))
    """)
    raised(r, "ScenarioError", "big.yaml: larger than 4 MiB")
    assert r["ms"] < 500


@pytest.mark.parametrize("style", ["flow", "block"])
def test_nesting_500_deep_is_refused_at_depth_64(tmp_path, style):
    p = tmp_path / "deep.yaml"
    if style == "flow":
        p.write_text(MINIMAL + "description: " + "[" * 500 + "]" * 500 + "\n")
    else:
        p.write_text(MINIMAL + "description:\n" + "".join("  " * i + "- \n" for i in range(1, 501)))
    (r,) = child(f"""
        import chairnav as cn
        report(lambda: cn.load_scenario({str(p)!r}))
    """)
    raised(r, "ScenarioError", "deep.yaml:", "nested more than 64 levels deep")


def test_messages_cut_unbounded_values(tmp_path):
    long_goal = tmp_path / "goal.yaml"
    long_goal.write_text(MINIMAL.replace("goal: [5, 1]", "goal: " + "k" * 100_000))
    long_list = tmp_path / "list.yaml"
    long_list.write_text(MINIMAL + "places: {door: [" + ", ".join(["1"] * 20_000) + "]}\n")
    deep_value = tmp_path / "deepvalue.yaml"
    deep_value.write_text(MINIMAL + "description: " + "[" * 60 + "1" + "]" * 60 + "\n")
    results = child(f"""
        import chairnav as cn
        for p in ({str(long_goal)!r}, {str(long_list)!r}, {str(deep_value)!r}):
            report(lambda: cn.load_scenario(p))
    """)
    raised(results[0], "ScenarioError", "goal: unknown place 'kkkk", "...")
    raised(results[1], "ScenarioError", "places.door: expected [x, y], got [1, 1, 1")
    raised(results[2], "ScenarioError", "description: expected text, got list [[[")
    for r in results:
        # the path, the key, the problem and an 80-character repr at most
        assert len(r["message"]) < len(str(tmp_path)) + 250, r["message"]


# --------------------------------------------------------------------------------------------
# 9. use_global_planner is a real bool, and every accepted key is honoured


def test_use_global_planner_must_be_a_real_bool(tmp_path):
    text_flag = tmp_path / "text.yaml"
    text_flag.write_text(MINIMAL + 'use_global_planner: "false"\n')
    int_flag = tmp_path / "int.yaml"
    int_flag.write_text(MINIMAL + "navigator: {use_global_planner: 0}\n")
    results = child(f"""
        import chairnav as cn
        scn = cn.load_scenario("paper-fig1")
        report(lambda: cn.simulate(scn, use_global_planner="false"))
        report(lambda: cn.simulate(scn, navigator={{"use_global_planner": "false"}}))
        report(lambda: cn.simulate(scn, use_global_planner=1))
        report(lambda: cn.load_scenario({str(text_flag)!r}))
        report(lambda: cn.load_scenario({str(int_flag)!r}))
    """)
    for r in results[:2]:
        raised(r, "ValueError", "use_global_planner must be True or False, got 'false'")
    raised(results[2], "ValueError", "use_global_planner must be True or False, got 1")
    raised(results[3], "ScenarioError", "use_global_planner: expected true or false, got 'false'")
    raised(
        results[4], "ScenarioError", "navigator.use_global_planner: must be True or False, got 0"
    )


def test_use_global_planner_false_is_honoured_from_every_route(tmp_path):
    in_navigator = tmp_path / "nav.yaml"
    in_navigator.write_text(MINIMAL + "navigator: {use_global_planner: false}\n")
    contradiction = tmp_path / "both.yaml"
    contradiction.write_text(
        MINIMAL + "use_global_planner: true\nnavigator: {use_global_planner: false}\n"
    )
    results = child(f"""
        import chairnav as cn
        def flags(run):
            return (run.use_global_planner, run.navigator_params["use_global_planner"],
                    len(run.initial_path) > 0)
        scn = cn.load_scenario("paper-fig1")
        report(lambda: flags(cn.simulate(scn, max_time=1.0)))
        report(lambda: flags(cn.simulate(scn, max_time=1.0, navigator={{"use_global_planner": False}})))
        report(lambda: flags(cn.simulate(scn, max_time=1.0, use_global_planner=False)))
        yaml_scn = cn.load_scenario({str(in_navigator)!r})
        report(lambda: (yaml_scn.use_global_planner, yaml_scn.navigator))
        report(lambda: flags(cn.simulate(yaml_scn, max_time=1.0)))
        # the keyword beats the file
        report(lambda: flags(cn.simulate(yaml_scn, max_time=1.0, use_global_planner=True)))
        report(lambda: cn.simulate(scn, use_global_planner=False,
                                   navigator={{"use_global_planner": True}}))
        report(lambda: cn.load_scenario({str(contradiction)!r}))
    """)
    values = [r["value"] for r in results[:7] if r["raised"] is None]
    assert values == [
        "(True, True, True)",
        "(False, False, False)",
        "(False, False, False)",
        "(False, {})",
        "(False, False, False)",
        "(True, True, True)",
    ]
    raised(results[6], "ValueError", "use_global_planner given twice")
    raised(results[7], "ScenarioError", "navigator.use_global_planner: false contradicts")


#: A valid non-default value of every NavigatorParams field but dt and limits (the scenario's).
NAVIGATOR_VALUES = {
    "integration": "euler",
    "goal_tolerance": 0.4,
    "waypoint_radius": 0.7,
    "max_time": 0.7,
    "use_global_planner": False,
    "inflation_radius": 0.45,
    "inflation_margin": 0.05,
    "line_of_sight": False,
    "switch_on_line_of_sight": False,
    "waypoint_lookahead": 1.0,
    "safety_stop": False,
    "recovery": False,
    "progress_distance": 0.3,
    "progress_timeout": 20.0,
    "recovery_after": 4.0,
    "allow_reverse_recovery": False,
    "reverse_speed": 0.15,
    "reverse_distance": 0.8,
    "recovery_wait": 1.5,
    "cost_weight": 2.0,
    "cost_scaling_factor": 4.0,
    "cost_radius": 0.5,
    "refine_path": False,
    "follow_refined_path": True,
    "refine_divergence": 0.7,
    "refine_horizon": 5.0,
    "refine_subdivision": 3,
    "search_budget": 1500,
    "lookahead": 1.2,
    "fine_grid_resolution": 0.2,
    "track_tight": False,
    "tight_clearance": 0.1,
    "tight_speed": 0.25,
    "tight_acceleration": 0.3,
    "tight_turn_acceleration": 2.0,
    "tight_heading_lead": 0.2,
    "tight_guard": False,
    "tight_slow_ahead": 2.0,
    "smooth_velocity": True,
    "smoother": {"max_linear_velocity": 0.8, "min_linear_velocity": 0.0,
                 "max_angular_velocity": 1.5, "min_angular_velocity": -1.5,
                 "max_linear_accel": 0.4, "max_linear_decel": 1.0, "max_angular_accel": 1.0,
                 "max_angular_decel": 1.5, "max_linear_jerk": 5.0, "max_angular_jerk": 10.0,
                 "linear_deadband": 0.0, "angular_deadband": 0.0, "scale_velocities": True},
}


@pytest.mark.parametrize("route", ["scenario file", "navigator=", "keyword"])
def test_every_navigator_field_reaches_the_navigator(tmp_path, route):
    fields = set(chairnav.NavigatorParams.fields()) - {"dt", "limits"}
    assert set(NAVIGATOR_VALUES) == fields, "a new NavigatorParams field needs a value here"
    p = tmp_path / "s.yaml"
    p.write_text(MINIMAL)
    results = child(f"""
        import yaml
        import chairnav as cn
        values = {NAVIGATOR_VALUES!r}
        base = yaml.safe_load(open({str(p)!r}))
        for field, value in values.items():
            others = {{"max_time": 0.5}} if field != "max_time" else {{}}
            if {route!r} == "scenario file":
                data = dict(base, navigator={{field: value, **others}})
                open({str(p)!r} + ".2.yaml", "w").write(yaml.safe_dump(data))
                scn = cn.load_scenario({str(p)!r} + ".2.yaml")
                call = lambda: cn.simulate(scn)
            elif {route!r} == "navigator=":
                scn = cn.scenario.scenario_from_dict(base)
                call = lambda: cn.simulate(scn, navigator={{field: value}}, **others)
            else:
                scn = cn.scenario.scenario_from_dict(base)
                call = lambda: cn.simulate(scn, **{{field: value}}, **others)
            report(lambda: (field, call().navigator_params[field]))
    """)
    got = {}
    for r in results:
        assert r["raised"] is None, r
        field, value = ast.literal_eval(r["value"])
        got[field] = value
    assert got == NAVIGATOR_VALUES


def test_sensor_and_planner_keys_reach_the_run(tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text(
        MINIMAL + "sensor: {beams: 31, max_range: 3.0}\nplanners: {pso: {particles: 12}}\n"
    )
    (r,) = child(f"""
        import chairnav as cn
        scn = cn.load_scenario({str(p)!r})
        def used():
            run = cn.simulate(scn, max_time=0.5, sensor={{"field_of_view": 2.0}},
                              planner_params={{"iterations": 7}})
            s, q = run.sensor_params, run.planner_params
            return (s["beams"], s["max_range"], s["field_of_view"], q["particles"], q["iterations"])
        report(used)
    """)
    assert r["value"] == "(31, 3.0, 2.0, 12, 7)"


# --------------------------------------------------------------------------------------------
# 13. Files the CLI writes: safe names, no overwriting, staged demo


@pytest.mark.parametrize(
    "name, folder",
    [("../../x", "x-pso"), ("/abs/dir", "abs_dir-pso"), ("." * 3 + "y" * 150, "y" * 100)],
)
def test_scenario_names_become_safe_file_names(tmp_path, name, folder):
    work = tmp_path / "a" / "b"
    work.mkdir(parents=True)
    (work / "s.yaml").write_text(MINIMAL + f"name: {json.dumps(name)}\n")
    proc = cli("run", "s.yaml", cwd=work)
    assert proc.returncode == 0, proc.stderr
    written = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("trajectory.csv"))
    assert written == [Path("a", "b", "out", folder, "trajectory.csv")]
    assert len(folder) <= 100 and not folder.startswith(".")


def test_safe_filename_keeps_names_inside_one_folder():
    (r,) = child("""
        from chairnav.experiments import safe_filename
        names = ["../../x", "/abs/dir", "..", ".hidden", "a/../../b", "-rf", "é\\u202e\\x00", "ok-1.2_x"]
        report(lambda: [safe_filename(n) for n in names] + [len(safe_filename("z" * 500))])
    """)
    assert r["value"] == repr(
        ["x", "abs_dir", "scenario", "hidden", "a_.._.._b", "rf", "scenario", "ok-1.2_x", 100]
    )


def test_an_existing_folder_with_other_files_is_refused_unless_force(tmp_path):
    scn = tmp_path / "s.yaml"
    scn.write_text(MINIMAL)
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("keep me")
    proc = cli("run", scn, "--out", out)
    one_line_error(proc, 2, "--out", "holds other files", "--force")
    assert "[1/1]" not in proc.stderr  # refused before the run
    assert sorted(p.name for p in out.iterdir()) == ["notes.txt"]
    proc = cli("run", scn, "--out", out, "--force")
    assert proc.returncode == 0, proc.stderr
    assert (out / "notes.txt").read_text() == "keep me" and (out / "trajectory.csv").is_file()
    # The same command may write again into its own output; another command may not.
    assert cli("run", scn, "--out", out).returncode == 0
    one_line_error(cli("compare", scn, "--out", out), 2, "holds other files")


@pytest.mark.parametrize("command", ["run", "compare", "demo", "bench"])
def test_an_empty_out_is_a_usage_error(tmp_path, command):
    args = [command] + ([tmp_path / "s.yaml"] if command != "demo" else []) + ["--out", ""]
    (tmp_path / "s.yaml").write_text(MINIMAL)
    proc = cli(*args, cwd=tmp_path)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert "argument --out: an empty path names no folder" in proc.stderr
    assert list(tmp_path.iterdir()) == [tmp_path / "s.yaml"]  # nothing written in the cwd


def test_an_interrupted_demo_leaves_the_old_report(tmp_path):
    out = tmp_path / "report"
    out.mkdir()
    (out / "report.md").write_text("the old report")
    (out / ".chairnav-output").write_text("demo\n")
    with subprocess.Popen(
        [sys.executable, "-m", "chairnav", "demo", "--quick", "--out", str(out)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        env=_env(),
        preexec_fn=_limits,
    ) as proc:
        try:
            first = proc.stderr.readline()
            assert first.startswith("[1/"), first
            time.sleep(0.3)
            proc.send_signal(signal.SIGINT)
            err = proc.stderr.read()
            code = proc.wait(timeout=60)
        finally:
            if proc.poll() is None:
                proc.kill()
    assert code == 130, err
    assert err.rstrip().endswith("chairnav: interrupted") and "Traceback" not in err
    assert (out / "report.md").read_text() == "the old report"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report"]  # no staging folder left


def test_the_demo_publishes_its_folder_by_rename_or_into_a_forced_folder(tmp_path):
    (r,) = child(f"""
        import os
        from pathlib import Path
        from chairnav import experiments
        root = Path({str(tmp_path)!r})
        def stage(text):
            s = root / ("stage-" + text)
            s.mkdir()
            (s / "report.md").write_text(text)
            (s / experiments.OUTPUT_MARKER).write_text("demo\\n")
            return s
        out = root / "out"
        experiments._publish(stage("first"), out)           # absent: renamed into place
        experiments._publish(stage("second"), out)          # our own: replaced
        foreign = root / "foreign"
        foreign.mkdir()
        (foreign / "notes.txt").write_text("keep")
        experiments._publish(stage("third"), foreign)       # forced: files moved in
        report(lambda: (sorted(os.listdir(root)), (out / "report.md").read_text(),
                        sorted(os.listdir(foreign)), (foreign / "report.md").read_text()))
    """)
    assert r["value"] == repr(
        (["foreign", "out"], "second", [".chairnav-output", "notes.txt", "report.md"], "third")
    )


# --------------------------------------------------------------------------------------------
# 14. User errors are one line and an exit code, never a traceback


@pytest.mark.parametrize("kind", ["file", "under a file", "unwritable", "name over 255"])
def test_bad_out_fails_before_any_simulation(tmp_path, kind):
    (tmp_path / "afile").write_text("x")
    out = {
        "file": tmp_path / "afile",
        "under a file": tmp_path / "afile" / "sub",
        # /sys refuses new files even to root, which os.access would wave through
        "unwritable": Path("/sys/chairnav-test-out"),
        "name over 255": tmp_path / ("n" * 256),
    }[kind]
    expected = {
        "file": "is a file, not a folder",
        "under a file": "is a file, so no folder can be made under it",
        "unwritable": "cannot write in /sys",
        "name over 255": "a name of 256 bytes",
    }[kind]
    for command in (["run", "paper-fig1"], ["compare", "paper-fig1"], ["demo"]):
        proc = cli(*command, "--out", out)
        one_line_error(proc, 2, "--out", expected)
        assert "[1/" not in proc.stderr, proc.stderr  # no run had started


@pytest.mark.parametrize(
    "body, fragments",
    [
        ("description: " + "[" * 500 + "]" * 500, ["nested more than 64 levels deep"]),
        (
            "dt: 1" + "0" * 400,
            ["dt: expected a number within the range of a double, got <integer of 401 digits>"],
        ),
        ("dt: 1" + "0" * 5000, ["an integer with more than 4300 digits"]),
        (
            "obstacles:\n  - {type: [], center: [1, 1], radius: 1}",
            ["obstacles[0].type: expected box, circle or polygon, got []"],
        ),
        (
            "planners: {pso: {early_stop_tolerance: 1e-6}}",
            ["planners.pso.early_stop_tolerance: expected a number, got '1e-6'", "write 1.0e-6"],
        ),
        (
            "world: {resolution: 1e-1}",
            ["world.resolution: expected a number, got '1e-1'", "write 1.0e-1"],
        ),
        ("goal: [1, 1]\ngoal: [2, 2]", ["duplicate key 'goal' (first at line"]),
        ("places: {a: &a [1, 1], b: *a}", ["anchors (&a) are refused"]),
    ],
    ids=["deep", "10**400", "5000 digits", "unhashable type", "1e-6", "1e-1", "duplicate", "alias"],
)
def test_bad_yaml_is_one_line_and_exit_2(tmp_path, body, fragments):
    p = tmp_path / "bad.yaml"
    p.write_text(replace_keys(body))
    one_line_error(cli("run", p, "--out", tmp_path / "o"), 2, str(p), *fragments)
    assert not (tmp_path / "o").exists()


def test_bad_utf8_names_the_file(tmp_path):
    p = tmp_path / "latin1.yaml"
    p.write_bytes(MINIMAL.encode() + "description: caf\xe9\n".encode("latin-1"))
    one_line_error(
        cli("run", p), 2, f"{p}: not UTF-8 text (byte 0xe9 at offset {len(MINIMAL) + 16})"
    )


def test_internal_errors_are_one_line_unless_debug(tmp_path):
    # Fault injection: no known input makes chairnav fail unexpectedly (each found was fixed),
    # so a planted bug in the code the command calls stands for the next one.
    script = tmp_path / "planted.py"
    script.write_text(
        textwrap.dedent("""
        import sys
        from chairnav import cli, experiments
        def planted_bug(*args, **kwargs):
            raise KeyError("no such field")
        experiments.run_one = planted_bug
        sys.exit(cli.main(sys.argv[1:]))
    """)
    )

    def run(*args, **env):
        return subprocess.run(
            [sys.executable, str(script), *args],
            capture_output=True,
            text=True,
            timeout=60,
            env=_env(**env),
            preexec_fn=_limits,
        )

    proc = run("run", "paper-fig1")
    lines = one_line_error(
        proc, 3, "internal error: KeyError: 'no such field'", "please report", "--debug"
    )
    assert len(lines) == 1
    for proc in (
        run("--debug", "run", "paper-fig1"),
        run("run", "paper-fig1", "--debug"),
        run("run", "paper-fig1", CHAIRNAV_DEBUG="1"),
    ):
        assert proc.returncode == 3
        assert "Traceback (most recent call last)" in proc.stderr and "planted_bug" in proc.stderr
        assert (
            proc.stderr.rstrip().splitlines()[-1].startswith("chairnav: internal error: KeyError")
        )


def test_exit_codes_reached_not_reached_usage(tmp_path):
    scn = tmp_path / "s.yaml"
    scn.write_text(MINIMAL)
    assert cli("run", scn, "--out", tmp_path / "a").returncode == 0
    short = tmp_path / "short.yaml"
    short.write_text(MINIMAL + "navigator: {max_time: 0.5}\n")
    proc = cli("run", short, "--out", tmp_path / "b")
    assert proc.returncode == 1 and "timeout" in proc.stdout, proc.stderr
    assert cli("run", scn, "--no-such-option").returncode == 2
    one_line_error(cli("run", "no-such-scenario"), 2, "no scenario 'no-such-scenario'")
    help_text = cli("--help").stdout
    for code, meaning in (
        ("0", "done"),
        ("1", "did not reach"),
        ("2", "bad input"),
        ("3", "internal error"),
        ("130", "interrupted"),
    ):
        assert any(
            line.split()[:1] == [code] and meaning in line for line in help_text.splitlines()
        )


# --------------------------------------------------------------------------------------------
# 15. Named errors instead of pybind11 dumps


def test_params_errors_in_yaml_name_the_key(tmp_path):
    seed = tmp_path / "seed.yaml"
    seed.write_text(MINIMAL + "sensor: {seed: -1}\n")
    particles = tmp_path / "particles.yaml"
    particles.write_text(MINIMAL + "planners: {pso: {particles: 10.5}}\n")
    a, b = child(f"""
        import chairnav as cn
        report(lambda: cn.load_scenario({str(seed)!r}))
        report(lambda: cn.load_scenario({str(particles)!r}))
    """)
    raised(a, "ScenarioError", "seed.yaml: sensor.seed: must be an integer in [0, 2**64), got -1")
    raised(
        b, "ScenarioError", "particles.yaml: planners.pso.particles: must be an integer, got 10.5"
    )
    one_line_error(cli("run", particles), 2, "planners.pso.particles: must be an integer")


def test_simulate_takes_a_name_and_names_what_it_cannot_take():
    results = child("""
        import chairnav as cn
        report(lambda: cn.simulate("paper-fig1", max_time=1.0).scenario)
        report(lambda: cn.simulate(None))
        report(lambda: cn.simulate(42))
        report(lambda: cn.simulate("no-such-scenario"))
        report(lambda: cn.simulate(cn.load_scenario("paper-fig1"), planner=["pso"]))
        report(lambda: cn.simulate(cn.load_scenario("paper-fig1"), sensor="beams=3"))
    """)
    assert results[0]["value"] == "'paper-fig1'"
    raised(results[1], "TypeError", "simulate() takes a Scenario", "got NoneType")
    raised(results[2], "TypeError", "simulate() takes a Scenario", "got int")
    raised(results[3], "ScenarioError", "no scenario 'no-such-scenario'")
    raised(results[4], "ValueError", "unknown planner ['pso']")
    raised(results[5], "TypeError", "sensor must be a dict of its fields or a SensorParams")


def test_core_arguments_of_the_wrong_type_are_named():
    # The core's checks (the lead's): a wrong type names the argument, no pybind11 cast dump.
    results = child("""
        import chairnav as cn
        scn = cn.load_scenario("paper-fig1")
        args = (scn.world, scn.bounds, scn.resolution, scn.footprint, scn.start, scn.goal)
        report(lambda: cn.Navigator(*args, params="p"))
        report(lambda: cn.Navigator(*args, sensor="s"))
        pso = cn.PsoPlanner(cn.PsoParams(), footprint=scn.footprint)
        report(lambda: pso.compute(cn.Pose2(0, 0, 0), waypoint=(1, 1), world=[1, 2]))
    """)
    for r, name in zip(results, ("params", "sensor", "world")):
        assert r["raised"] in ("TypeError", "ValueError"), r
        raised(r, r["raised"], name)


# --------------------------------------------------------------------------------------------
# 16. Validated once, at load, naming the key


@pytest.mark.parametrize(
    "body, fragment",
    [
        (
            "planners: {pso: {dt: 0.2}}",
            "planners.pso.dt: 0.2 s differs from the scenario's dt 0.1 s",
        ),
        (
            "dt: 0.05\nplanners: {dwa: {dt: 0.1}}",
            "planners.dwa.dt: 0.1 s differs from the scenario's dt 0.05 s",
        ),
        ("navigator: {dt: 0.3}", "navigator.dt: 0.3 s differs from the scenario's dt 0.1 s"),
        (
            "navigator: {limits: {max_linear_velocity: 1.0}}",
            "navigator.limits: the chair's limits are chair.limits",
        ),
        ("places: 0", "places: expected a mapping, got int 0"),
        ("sensor: []", "sensor: expected a mapping, got list []"),
        ("name: [1, 2]", "name: expected text, got list [1, 2]"),
        ("places: {5: [1, 1]}", "places: a place's name is text, got 5"),
    ],
)
def test_bad_values_fail_at_load_naming_the_key(tmp_path, body, fragment):
    p = tmp_path / "s.yaml"
    p.write_text(MINIMAL + body + "\n")
    (r,) = child(f"""
        import chairnav as cn
        report(lambda: cn.load_scenario({str(p)!r}))
    """)
    raised(r, "ScenarioError", f"{p}: {fragment}")


def test_too_many_cells_fail_at_load_without_allocating(tmp_path):
    p = tmp_path / "fine.yaml"
    p.write_text(MINIMAL.replace("resolution: 0.5", "resolution: 1.0e-9"))
    (r,) = child(f"""
        import chairnav as cn
        report(lambda: cn.load_scenario({str(p)!r}))
    """)
    raised(
        r,
        "ScenarioError",
        "world.resolution: 1e-09 m cells over 6 m x 4 m make 2.4e+19 cells, more than 4e+07",
    )
    assert r["ms"] < 100


def test_duplicate_keys_name_the_key_and_both_lines(tmp_path):
    p = tmp_path / "dup.yaml"
    p.write_text(
        MINIMAL + "chair:\n  footprint: {type: circle, radius: 0.3}\n"
        "  footprint: {type: circle, radius: 0.4}\n"
    )
    (r,) = child(f"""
        import chairnav as cn
        report(lambda: cn.load_scenario({str(p)!r}))
    """)
    raised(
        r, "ScenarioError", f"{p}:8:3: not valid YAML: duplicate key 'footprint' (first at line 7)"
    )


# --------------------------------------------------------------------------------------------
# 17. Scenario and Run pickle and deep-copy exactly


def test_scenario_pickles_and_deep_copies_exactly(tmp_path):
    p = tmp_path / "every-kind.yaml"
    p.write_text(
        MINIMAL
        + textwrap.dedent("""\
        description: every kind of obstacle, places, params
        places: {door: [5, 1], corner: [1, 3]}
        sensor: {beams: 41}
        planners: {pso: {particles: 20}, dwa: {}}
        chair: {footprint: {type: rectangle, length: 0.9, width: 0.6, offset: 0.2}}
    """).replace(
            "obstacles:\n",
            "obstacles:\n  - {type: circle, center: [2, 3], radius: 0.3, known: false}\n"
            "  - {type: polygon, vertices: [[4, 2.5], [5, 2.5], [4.5, 3.5]]}\n"
            "  - {type: box, center: [5.5, 3.3], size: [0.4, 0.2], angle: 0.3}\n",
        )
    )
    results = child(f"""
        import copy, pickle
        import chairnav as cn
        for source in ({str(p)!r}, "paper-fig1", "depot"):
            scn = cn.load_scenario(source)
            report(lambda: pickle.loads(pickle.dumps(scn)) == scn)
            report(lambda: copy.deepcopy(scn) == scn)
        scn = cn.load_scenario({str(p)!r})
        def independent():
            twin = copy.deepcopy(scn)
            twin.world.add_circle(center=(1, 2), radius=0.1)
            twin.places["new"] = (2.0, 2.0)
            return (len(twin.world) - len(scn.world), "new" in scn.places, twin == scn)
        report(independent)
        def same_run():
            twin = pickle.loads(pickle.dumps(scn))
            a, b = cn.simulate(scn, seed=3), cn.simulate(twin, seed=3)
            return bool((a.x == b.x).all() and (a.y == b.y).all() and a.status == b.status)
        report(same_run)
    """)
    for r in results[:6]:
        assert r["raised"] is None and r["value"] == "True", r
    assert results[6]["value"] == "(1, False, False)", results[6]
    assert results[7]["value"] == "True", results[7]


def test_run_pickles_and_deep_copies_exactly():
    results = child("""
        import copy, pickle
        import numpy as np
        import chairnav as cn
        run = cn.simulate("paper-fig1", seed=1, max_time=8.0)
        report(lambda: (len(run.t) > 10, bool(np.isnan(run.compute_time[-1]))))
        report(lambda: pickle.loads(pickle.dumps(run)) == run)
        report(lambda: copy.deepcopy(run) == run)
        def fields_kept():
            twin = pickle.loads(pickle.dumps(run))
            return (twin.status, twin.metrics == run.metrics, len(twin.perceived_world),
                    len(run.perceived_world), twin.navigator_params == run.navigator_params)
        report(fields_kept)
    """)
    assert results[0]["value"] == "(True, True)"  # NaN entries: equal only as NaN == NaN
    for r in results[1:3]:
        assert r["raised"] is None and r["value"] == "True", r
    status, metrics_equal, n_twin, n_run, params_equal = ast.literal_eval(results[3]["value"])
    assert metrics_equal and params_equal and n_twin == n_run and status in ("timeout", "reached")


# --------------------------------------------------------------------------------------------
# Property-based: random nested data and random keyword arguments raise only named errors

FUZZ = r"""
import math, sys, time
import yaml
from hypothesis import HealthCheck, given, settings, strategies as st
import chairnav as cn
from chairnav import scenario as sc

# The issue allows these three; scenario files promise more, only ScenarioError (docs/errors.md).
ALLOWED = (cn.ScenarioError, ValueError, TypeError)
SCENARIO_ONLY = (cn.ScenarioError,)
SETTINGS = settings(max_examples=200, deadline=1000, database=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])

scalars = st.one_of(
    st.none(), st.booleans(),
    st.integers(min_value=-(10**30), max_value=10**30), st.sampled_from([10**400, -(10**400), 2**64]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=12), st.sampled_from(["1e-6", "box", "circle", "polygon", "rectangle", "pso",
                                           "kitchen", "euler", ".inf", "0.1"]),
)
keys = st.one_of(st.sampled_from(sorted(sc._TOP_KEYS) + ["type", "center", "size", "radius",
                 "vertices", "known", "x", "y", "theta", "bounds", "resolution", "footprint",
                 "limits", "particles", "seed", "beams", "dt", "use_global_planner"]),
                 st.text(max_size=8))
data = st.recursive(scalars, lambda children: st.one_of(
    st.lists(children, max_size=5), st.dictionaries(keys, children, max_size=6)), max_leaves=25)

# A valid document with every section; the fuzz replaces one node of it (or adds a key).
BASE = {"name": "base", "description": "every section",
        "world": {"bounds": [[0, 6], [0, 4]], "resolution": 0.5},
        "obstacles": [{"type": "box", "center": [3, 3], "size": [1, 1], "angle": 0.1},
                      {"type": "circle", "center": [5, 3], "radius": 0.3, "known": False},
                      {"type": "polygon", "vertices": [[0.5, 3], [1.5, 3], [1, 3.8]]}],
        "start": {"x": 1, "y": 1, "theta": 0}, "goal": "door", "places": {"door": [5, 1]},
        "chair": {"footprint": {"type": "rectangle", "length": 1.0, "width": 0.6, "offset": 0.2},
                  "limits": {"max_linear_velocity": 0.7}},
        "dt": 0.1, "sensor": {"beams": 11}, "navigator": {"max_time": 5.0},
        "planners": {"pso": {"particles": 10}, "dwa": {"dt": 0.1}}, "use_global_planner": True}

def all_paths(node, prefix=()):
    yield prefix
    if isinstance(node, dict):
        for k, v in node.items():
            yield from all_paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from all_paths(v, prefix + (i,))

PATHS = [p for p in all_paths(BASE) if p]
assert sc.scenario_from_dict(BASE).goal == (5.0, 1.0)

def set_path(doc, path, value):
    node = doc
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value
    return doc

def check(f, allowed=ALLOWED):
    try:
        f()
    except allowed:
        pass

@SETTINGS
@given(data)
def fuzz_whole_documents(doc):
    check(lambda: sc.scenario_from_dict(doc), SCENARIO_ONLY)

@SETTINGS
@given(st.sampled_from(PATHS), st.one_of(st.none(), keys), data)
def fuzz_one_node_of_a_valid_document(path, extra_key, value):
    import copy
    doc = copy.deepcopy(BASE)
    parent = doc
    for k in path[:-1]:
        parent = parent[k]
    if extra_key is not None and isinstance(parent, dict):
        parent[extra_key] = value  # a key more beside path's
    else:
        set_path(doc, path, value)
    check(lambda: sc.scenario_from_dict(doc), SCENARIO_ONLY)

@SETTINGS
@given(st.text(max_size=200))
def fuzz_yaml_text(text):
    import os, tempfile
    fd, name = tempfile.mkstemp(suffix=".yaml")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    try:
        check(lambda: sc.scenario_from_dict(sc.read_yaml(name)), SCENARIO_ONLY)
    finally:
        os.unlink(name)

PARAMS = [cn.UnicycleLimits, cn.PsoOptions, cn.PsoParams, cn.PotentialFieldParams, cn.DwaParams,
          cn.PurePursuitParams, cn.SensorParams, cn.NavigatorParams]
field_names = st.sampled_from(sorted({f for c in PARAMS for f in c.fields()}) + ["nope", ""])

@SETTINGS
@given(st.sampled_from(PARAMS), st.dictionaries(field_names, data, max_size=4))
def fuzz_params_constructors(cls, kwargs):
    check(lambda: cls(**kwargs))

t0 = time.perf_counter()
for test in (fuzz_whole_documents, fuzz_one_node_of_a_valid_document, fuzz_yaml_text,
             fuzz_params_constructors):
    test()
    print("RESULT", '{"raised": null, "value": "%s", "ms": %.0f}' % (test.__name__, 1000 * (time.perf_counter() - t0)), flush=True)
"""


def test_fuzz_raises_only_named_errors(tmp_path):
    results = child(FUZZ, timeout=120, cwd=tmp_path)
    assert [r["value"] for r in results] == [
        "fuzz_whole_documents",
        "fuzz_one_node_of_a_valid_document",
        "fuzz_yaml_text",
        "fuzz_params_constructors",
    ]
    assert results[-1]["ms"] < 20_000
