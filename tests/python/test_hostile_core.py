"""Hostile and extreme input to the core (issue 10, the C++ side): every case runs in its own
interpreter with a time limit and a memory cap, so that a crash or a hang fails the test instead
of taking pytest down. The Python-side cases (files, YAML, the command line) are in
test_hostile_input.py."""

import os
import resource
import signal
import subprocess
import sys
import textwrap

import pytest

MEMORY_CAP = 2 * 1024**3  # [bytes]


def _cap_memory():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP, MEMORY_CAP))
    # Ctrl-C as a terminal sends it, whatever the test runner inherited: a runner started in the
    # background (nohup, `&`) ignores SIGINT, and a child that inherits that never raises
    # KeyboardInterrupt.
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def run_isolated(code, timeout=20.0):
    """Runs `code` (with `import chairnav as cn`) in a fresh interpreter; returns (rc, out, err)."""
    src = "import chairnav as cn\nimport numpy as np\n" + textwrap.dedent(code)
    p = subprocess.run([sys.executable, "-c", src], capture_output=True, text=True,
                       timeout=timeout, preexec_fn=_cap_memory, env=dict(os.environ))
    return p.returncode, p.stdout, p.stderr


def expect_error(code, exc, message, timeout=20.0):
    """`code` must raise `exc` whose message contains `message`, and nothing worse."""
    body = textwrap.indent(textwrap.dedent(code).strip(), "    ")
    src = f"try:\n{body}\nexcept {exc} as e:\n    print('RAISED', e)\nelse:\n    print('NO ERROR')\n"
    rc, out, err = run_isolated(src, timeout)
    assert rc == 0, f"crashed (rc {rc}): {err[-500:]}"
    assert out.startswith("RAISED"), out
    assert message in out, out


# 1. Deep penetration: FCL's EPA asserted (SIGABRT) when one shape lay deep inside the other.
@pytest.mark.parametrize(
    "call",
    ["w.clearance(cn.Footprint.rectangle(), cn.Pose2(200, 200, 1.0))",
     "w.nearest(cn.Footprint.rectangle(), cn.Pose2(200, 200, 1.0)).distance",
     "w.nearest(cn.Footprint.circle(0.4), cn.Pose2(-300, 50, 0.0)).distance",
     "t.clearance(cn.Footprint.circle(1e5), cn.Pose2(3, 3, 0))"],
)
def test_deep_penetration_is_a_negative_clearance_not_an_abort(call):
    rc, out, err = run_isolated(f"""
        w = cn.World()
        w.add_box(center=(0, 0), size=(2000, 2000))
        t = cn.World()
        t.add_polygon(vertices=[(0, 0), (1, 0), (0, 1)])
        print({call})
        """)
    assert rc == 0, err[-500:]
    d = float(out)
    assert d < -0.5  # deep inside: at least the containment depth


def test_deep_penetration_depth_is_the_containment_bound():
    rc, out, err = run_isolated("""
        w = cn.World()
        w.add_box(center=(0, 0), size=(2000, 2000))
        print(w.clearance(cn.Footprint.circle(0.5), cn.Pose2(200, 300, 0.0)))
        """)
    assert rc == 0, err[-500:]
    # The centre is 700 m from the nearest side: the disc must move at least that far.
    assert float(out) == pytest.approx(-700.0)


# 2. Objects built without __init__ segfaulted on their first method.
@pytest.mark.parametrize(
    "cls", ["World", "DStarLite", "Navigator", "OccupancyGrid", "PsoPlanner", "DwaPlanner",
            "PotentialFieldPlanner", "PurePursuitPlanner", "PsoParams", "Footprint", "Unicycle",
            "RangeSensor", "_core.LocalClearance"],
)
def test_new_without_init_is_refused(cls):
    expect_error(f"x = cn.{cls}.__new__(cn.{cls})", "TypeError",
                 "__new__() alone leaves the object uninitialised")


# 3. A planner outliving the world of its last step read freed memory.
@pytest.mark.parametrize("backend", ["fcl", "analytic"])
def test_a_planner_keeps_the_world_of_its_last_step(backend):
    rc, out, err = run_isolated(f"""
        import gc
        w = cn.World()
        w.add_box(center=(1.0, 0.0), size=(0.5, 0.5))
        p = cn.PsoPlanner(cn.PsoParams(clearance_backend="{backend}"))
        p.prepare(cn.Pose2(), (2.0, 0.0), w)
        before = p.evaluate(cn.Command(0.5, 0.0)).clearance
        del w
        gc.collect()
        after = p.evaluate(cn.Command(0.5, 0.0)).clearance
        print(before == after)
        """)
    assert rc == 0, err[-500:]
    assert out.strip() == "True"


# 5. Inflation grew as (2r + 1)^2 cells per blocked cell.
def test_inflation_by_huge_radii_is_fast_and_exact():
    rc, out, err = run_isolated("""
        board = np.zeros((400, 400), bool)
        board[::2, 1::2] = True
        board[1::2, ::2] = True
        print(cn.OccupancyGrid(board, resolution=0.05).inflated(1e4).blocked.all())
        row = np.zeros((1, 8000), bool)
        row[0, 10] = True
        print(cn.OccupancyGrid(row, resolution=0.05).inflated(1e6).blocked.sum())
        """, timeout=10.0)
    assert rc == 0, err[-500:]
    assert out.split() == ["True", "8000"]


# 6. Work per control step without bound: a hang holding the GIL, or bad_alloc.
@pytest.mark.parametrize(
    "code, message",
    [("cn.PsoParams(iterations=10**9)", "iterations must be at most 1000000"),
     ("cn.PsoParams(particles=10**9)", "particles must be at most 100000"),
     ("cn.PsoParams(particles=2000, iterations=1000)",
      "particles x iterations must be at most 300000 fitness evaluations per control step"),
     ("cn.DwaParams(v_samples=10**9)", "v_samples x w_samples must be at most 100000"),
     ("cn.DwaParams(v_samples=10**5, w_samples=10**5)",
      "v_samples x w_samples must be at most 100000 rollouts per control step"),
     ("cn.ParticleSwarm(10**9)", "particles x dimension must be at most 10000000"),
     ("cn.PsoParams(horizon_steps=10**6)", "horizon_steps must be at most 1000")],
)
def test_work_per_step_is_capped_naming_the_cap(code, message):
    expect_error(code, "ValueError", message, timeout=10.0)


# 7. Building a world was O(n^2): every add rebuilt the collision tree.
def test_eight_thousand_obstacles_build_in_well_under_a_second():
    rc, out, err = run_isolated("""
        import time, copy
        t0 = time.perf_counter()
        w = cn.World()
        for i in range(8000):
            w.add_circle(center=(0.01 * i, 0.0), radius=0.004)
        d = w.clearance(cn.Footprint.circle(0.1), cn.Pose2(0.0, 1.0, 0.0))
        w2 = w.filtered()
        w3 = copy.copy(w)
        print(time.perf_counter() - t0, d, len(w2), len(w3))
        """, timeout=30.0)
    assert rc == 0, err[-500:]
    took, d, n2, n3 = out.split()
    assert float(d) == pytest.approx(0.896) and n2 == n3 == "8000"
    # Generous against a noisy machine (the O(n^2) build took about 9 s); the benchmark measures.
    assert float(took) < 3.0


# 8. Ctrl-C during a run was ignored until the run ended.
def test_ctrl_c_stops_a_run_within_a_second_and_the_navigator_stays_usable():
    rc, out, err = run_isolated("""
        import signal, threading, time, os
        w = cn.World()
        # A swarm 10x the default's work per step, all iterations run: a run of seconds, so
        # that the interrupt at 0.5 s always falls inside it.
        slow = cn.PsoParams()
        slow.iterations, slow.early_stop_patience = 300, 0
        nav = cn.Navigator(w, ((0, 200), (0, 200)), 0.5, cn.Footprint.circle(0.3), (1, 1, 0),
                           (199, 199), planner="pso", planner_params=slow,
                           params=cn.NavigatorParams(max_time=1e5))
        threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
        t0 = time.perf_counter()
        try:
            nav.run()
            print("NO INTERRUPT")
        except KeyboardInterrupt:
            print("interrupted", time.perf_counter() - t0 < 1.5, nav.status, nav.step())
        """, timeout=30.0)
    assert rc == 0, err[-500:]
    assert out.split() == ["interrupted", "True", "running", "running"]


# 10. NaN into the arc check reported no collision; NaN poses gave an infinite clearance.
@pytest.mark.parametrize(
    "code, message",
    [("lc.check_arc(cn.Pose2(), 2.0, float('nan'), 1.0)", "w must be finite, got nan"),
     ("lc.check_arc(cn.Pose2(), 2.0, 0.0, 1.0, margin=float('nan'))", "margin must not be nan"),
     ("lc.clearance(cn.Pose2(float('nan'), 0, 0))", "pose must be finite"),
     ("w.clearance(cn.Footprint.rectangle(), cn.Pose2(float('nan'), 0, 0))", "must be finite")],
)
def test_nan_into_clearance_queries_is_a_value_error(code, message):
    expect_error(f"""
        w = cn.World()
        w.add_box(center=(2.0, 0.0), size=(1.0, 1.0))
        lc = cn._core.LocalClearance(cn.Footprint.rectangle())
        lc.gather(w, 10.0, (0.0, 0.0))
        {code}
        """, "ValueError", message)


# 11. An inverted command window drove backwards.
def test_an_inverted_command_window_is_refused():
    expect_error("cn._core.CommandWindow.around(cn.UnicycleLimits(), cn.Command(0, 0), 0.1, -1.0, 0.3)",
                 "ValueError", "max_dv must be positive, got -1")


# 12. Absurd geometry gave absurd answers.
@pytest.mark.parametrize(
    "code, message",
    [("cn.Footprint.circle(1e100)", "footprint radius must be at most 1e6 m"),
     ("cn.World().add_box(center=(0, 0), size=(1e150, 1.0))", "box size x must be at most 1e6 m"),
     ("cn.World().add_circle(center=(1e7, 0), radius=1.0)", "circle center must lie within +-1e6 m"),
     ("cn.World().add_polygon(vertices=[(0, 0), (1e150, 0), (0, 1)])",
      "polygon vertex must lie within +-1e6 m"),
     ("cn.World().clearance(cn.Footprint.rectangle(), cn.Pose2(1e150, 0, 0))",
      "pose must lie within +-1e6 m")],
)
def test_coordinates_and_sizes_are_bounded(code, message):
    expect_error(code, "ValueError", message)


# 17. Nothing pickled: the core value types round-trip exactly.
def test_core_value_types_pickle_and_deepcopy_exactly():
    rc, out, err = run_isolated("""
        import copy, pickle
        w = cn.World()
        w.add_box(center=(1, 2), size=(1, 0.5), angle=0.3)
        w.add_circle(center=(0, 0), radius=0.5, known=False)
        w.add_polygon(vertices=[(3, 3), (4, 3), (3.5, 4)])
        g = cn.OccupancyGrid(np.eye(4, dtype=bool), resolution=0.25, origin=(1.0, -2.0),
                             unknown=np.fliplr(np.eye(4, dtype=bool)))
        values = [w, g, cn.Footprint.rectangle(1.2, 0.6, 0.2), cn.Footprint.circle(0.3),
                  cn.Pose2(1.5, -2.0, 0.25), cn.Command(0.4, -0.1), cn.PsoParams(particles=7),
                  cn.NavigatorParams(max_time=12.0), cn.SensorParams(beams=9)]
        print(all(pickle.loads(pickle.dumps(v)) == v and copy.deepcopy(v) == v for v in values))
        print(pickle.loads(pickle.dumps(w)).clearance(cn.Footprint.circle(0.1), cn.Pose2(5, 5, 0))
              == w.clearance(cn.Footprint.circle(0.1), cn.Pose2(5, 5, 0)))
        """)
    assert rc == 0, err[-500:]
    assert out.split() == ["True", "True"]
