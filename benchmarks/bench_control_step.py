"""Control-step benchmark of the local planners, with a vectorised-numpy PSO as the baseline.

Scenes: 10, 100 and 1000 random rotated boxes (0.1-0.5 m sides) in a 30 m x 30 m square around
the chair, none within 1.5 m of it. Each planner runs one control step from a set of random
states (heading, way-point 3-5 m away, last command); the figures are the mean time per step
and per fitness evaluation, all measured in this run.

The numpy baseline is the same PSO as ``cn.PsoParams.paper()`` with a circular footprint: the
paper's Eq. (4) without inertia, 100 particles x 30 iterations, Eq. (8) one Euler period and
Eq. (10), rho the distance from the disc to the nearest box (point-to-rotated-box distances,
vectorised over particles x obstacles). Its fitness is checked against the C++ one before timing.
A second numpy variant first drops the obstacles that provably cannot be the nearest one (an
exact filter a careful Python user could add); it is reported beside the baseline.

The "plain Eq. (10)" mode (issue #12) is the textbook workload: a point robot, Eq. (8) one Euler
period, alpha3 / rho unsaturated to the nearest box, 100 particles x 30 iterations, no arc check,
no warm start, against a plain vectorised numpy PSO (no prefilter). chairnav runs it as
``cn.PsoParams.paper()`` with a 1 um disc (``Footprint.circle`` wants a positive radius; the numpy
side subtracts the same radius, so both compute the same Eq. (10)), on both clearance backends.
Both fitness functions are compared on random commands, and both swarms' best fitness per state.

Run:  PYTHONPATH=build/<name>/stage python benchmarks/bench_control_step.py [--quick] [--plain]
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

import chairnav as cn
import numpy as np

COUNTS = (10, 100, 1000)
RADIUS = 0.4  # circular footprint [m]
POINT = 1e-6  # the "point robot" of the plain Eq. (10) mode: a 1 um disc [m]


def make_scene(n: int, seed: int):
    """World and numpy arrays (centres (M, 2), half sizes (M, 2), angles (M,)) of n boxes."""
    rng = np.random.default_rng(seed)
    centres, halves, angles = [], [], []
    while len(centres) < n:
        c = rng.uniform(-15.0, 15.0, 2)
        if np.hypot(*c) < 1.5:
            continue
        centres.append(c)
        halves.append(rng.uniform(0.05, 0.25, 2))
        angles.append(rng.uniform(-math.pi, math.pi))
    world = cn.World()
    for c, h, a in zip(centres, halves, angles):
        world.add_box(center=c, size=2 * h, angle=a)
    return world, (np.array(centres), np.array(halves), np.array(angles))


def make_states(count: int, seed: int):
    rng = np.random.default_rng(seed)
    states = []
    for _ in range(count):
        theta = rng.uniform(-math.pi, math.pi)
        r, phi = rng.uniform(3.0, 5.0), rng.uniform(-math.pi, math.pi)
        last = cn.Command(rng.uniform(0.0, 0.8), rng.uniform(-0.5, 0.5))
        states.append((cn.Pose2(0.0, 0.0, theta), (r * math.cos(phi), r * math.sin(phi)), last))
    return states


class NumpyPso:
    """The paper preset's PSO for a disc footprint, vectorised with numpy."""

    def __init__(self, params, boxes, prefilter: bool = False, seed: int = 0, radius=RADIUS):
        self.p = params
        self.radius = radius
        self.centres, self.halves, self.angles = boxes
        self.cos, self.sin = np.cos(self.angles), np.sin(self.angles)
        self.prefilter = prefilter
        self.rng = np.random.default_rng(seed)
        self.evaluations = 0

    def _point_box(self, x, y, idx):
        # Signed distance from points (x, y) (N,) to boxes idx (M,): (N, M).
        dx = x[:, None] - self.centres[idx, 0][None, :]
        dy = y[:, None] - self.centres[idx, 1][None, :]
        c, s = self.cos[idx][None, :], self.sin[idx][None, :]
        ex = np.abs(c * dx + s * dy) - self.halves[idx, 0][None, :]
        ey = np.abs(-s * dx + c * dy) - self.halves[idx, 1][None, :]
        outside = np.hypot(np.maximum(ex, 0.0), np.maximum(ey, 0.0))
        return outside + np.minimum(np.maximum(ex, ey), 0.0)

    def fitness(self, pose, waypoint, X, idx):
        p = self.p
        v, w = X[:, 0], X[:, 1]
        x = pose.x + v * math.cos(pose.theta) * p.dt  # Eq. (8)
        y = pose.y + v * math.sin(pose.theta) * p.dt
        d_f = (x - waypoint[0]) ** 2 + (y - waypoint[1]) ** 2  # Eq. (9)
        rho = self._point_box(x, y, idx).min(axis=1) - self.radius
        with np.errstate(divide="ignore"):
            f = p.alpha1 * d_f + p.alpha2 * np.abs(w * p.dt) + p.alpha3 / rho  # Eq. (10)
        f[rho <= 0.0] = np.inf
        self.evaluations += len(X)
        return f

    def candidates(self, pose):
        idx = np.arange(len(self.angles))
        if not self.prefilter:
            return idx
        # Within one period the disc moves at most reach; an obstacle farther than the nearest
        # one's distance + 2 reach can never be the nearest.
        reach = self.p.limits.max_linear_velocity * self.p.dt
        d = self._point_box(np.array([pose.x]), np.array([pose.y]), idx)[0]
        return idx[d <= d.min() + 2.0 * reach]

    def compute(self, pose, waypoint):
        p, rng = self.p, self.rng
        lo = np.array([0.0, -p.limits.max_angular_velocity])
        hi = np.array([p.limits.max_linear_velocity, p.limits.max_angular_velocity])
        n = p.particles
        idx = self.candidates(pose)
        X = lo + (hi - lo) * rng.random((n, 2))  # Step 1
        V = 0.5 * (lo + (hi - lo) * rng.random((n, 2)) - X)
        P, fP = X.copy(), np.full(n, np.inf)
        g = 0
        for it in range(p.iterations):
            f = self.fitness(pose, waypoint, X, idx)  # Step 2
            better = f <= fP  # Step 3
            P[better], fP[better] = X[better], f[better]
            g = int(np.argmin(fP))
            if it + 1 == p.iterations:
                break
            r1, r2 = rng.random((n, 2)), rng.random((n, 2))  # Step 4, Eqs. (4)-(7)
            V = V + p.cognitive * r1 * (P - X) + p.social * r2 * (P[g] - X)
            X = np.clip(X + V, lo, hi)
        return P[g], fP[g]


def time_steps(step, states, repeats: int):
    """(mean, worst) seconds per call of step(state); the worst state's time is its median over
    the repeats (so one preempted call does not count)."""
    per_state = [[] for _ in states]
    for _ in range(repeats):
        for k, s in enumerate(states):
            t0 = time.perf_counter()
            step(s)
            per_state[k].append(time.perf_counter() - t0)
    mean = statistics.fmean(t for ts in per_state for t in ts)
    return mean, max(statistics.median(ts) for ts in per_state)


def check_numpy_matches_cpp(world, boxes, radius=RADIUS, params=None):
    """The numpy fitness equals PsoPlanner.evaluate for the paper preset (disc)."""
    params = cn.PsoParams.paper() if params is None else params
    planner = cn.PsoPlanner(params, footprint=cn.Footprint.circle(radius))
    ref = NumpyPso(params, boxes, radius=radius)
    rng = np.random.default_rng(5)
    worst = 0.0
    for pose, waypoint, _ in make_states(5, 11):
        planner.prepare(pose, waypoint, world)
        X = rng.uniform([0.0, -1.5], [0.8, 1.5], (200, 2))
        f_np = ref.fitness(pose, waypoint, X, np.arange(len(boxes[2])))
        f_cpp = np.array([planner.evaluate(cn.Command(v, w)).fitness for v, w in X])
        finite = np.isfinite(f_cpp)
        assert np.array_equal(finite, np.isfinite(f_np)), "collision verdicts differ"
        rel = np.abs(f_np[finite] - f_cpp[finite]) / np.abs(f_cpp[finite])
        worst = max(worst, float(np.max(rel)))
    return worst


def run_plain(scenes, states, quick: bool) -> list[tuple[str, bool]]:
    """The plain Eq. (10) mode: numpy and chairnav side by side; returns the targets."""
    paper = cn.PsoParams.paper()
    point = cn.Footprint.circle(POINT)
    backends = (("analytic", cn.PsoParams.paper()), ("fcl", cn.PsoParams.paper()))
    backends[0][1].clearance_backend = "analytic"
    backends[1][1].clearance_backend = "fcl"
    print("Plain Eq. (10): point robot, one Euler period, alpha3 / rho unsaturated to the nearest")
    print("box, 100 particles x 30 iterations, no arc check, no warm start.")
    print(f"PsoParams.paper() uses the {paper.clearance_backend} backend by default.\n")
    for n in COUNTS:
        for name, params in backends:
            worst = check_numpy_matches_cpp(*scenes[n], radius=POINT, params=params)
            print(
                f"  numpy fitness vs C++ evaluate ({name}), {n} boxes: max rel. diff. {worst:.1e}"
            )
    rows = {}  # (label, n) -> (us per step, mean best fitness)
    for n in COUNTS:
        world, boxes = scenes[n]
        runners = {}  # label -> (step(state) -> best fitness, repeats)
        for name, params in backends:
            planner = cn.PsoPlanner(params, footprint=point)

            def step(s, planner=planner, world=world):
                planner.compute(s[0], s[1], world)
                return planner.diagnostics.fitness

            runners[f"C++ {name}"] = (step, 3 if quick else 10)
        ref = NumpyPso(paper, boxes, radius=POINT)
        runners["numpy"] = (lambda s, ref=ref: ref.compute(s[0], s[1])[1], 1 if quick else 2)
        for step, _ in runners.values():
            step(states[0])  # warm-up
        # Interleaved (every runner on a state, then the next state), so a change in the load of
        # the machine during the run weighs on all of them alike.
        times = {label: [] for label in runners}
        best = {label: [] for label in runners}
        for r in range(max(reps for _, reps in runners.values())):
            for s in states:
                for label, (step, reps) in runners.items():
                    if r >= reps:
                        continue
                    t0 = time.perf_counter()
                    f = step(s)
                    times[label].append(time.perf_counter() - t0)
                    best[label].append(f)
        for label in runners:
            rows[(label, n)] = (1e6 * statistics.fmean(times[label]), statistics.fmean(best[label]))
    print(f"\n{'plain Eq. (10)':<22}" + "".join(f" {str(n) + ' boxes':>24}" for n in COUNTS))
    print(f"{'':<22}" + "".join(f" {'us/step':>10}{'best f':>14}" for _ in COUNTS))
    for label in ("numpy", "C++ analytic", "C++ fcl"):
        cells = "".join(
            f" {rows[(label, n)][0]:>10.0f}{rows[(label, n)][1]:>14.6f}" for n in COUNTS
        )
        print(f"{label:<22}{cells}")
    print("\nRatios measured in this run (numpy / C++, plain Eq. (10)):")
    for n in COUNTS:
        base = rows[("numpy", n)][0]
        a, f = base / rows[("C++ analytic", n)][0], base / rows[("C++ fcl", n)][0]
        print(f"  {n:>4} boxes: {a:7.1f}x analytic backend, {f:7.1f}x fcl backend")
    targets = []
    for n, want in ((100, 10), (1000, 100)):
        for name, _ in backends:
            ratio = rows[("numpy", n)][0] / rows[(f"C++ {name}", n)][0]
            targets.append(
                (
                    (
                        f"plain Eq. (10), {name}: C++ step >= {want}x faster than numpy at {n} boxes"
                        f" ({ratio:.0f}x)"
                    ),
                    ratio >= want,
                )
            )
    return targets


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer states and repeats")
    ap.add_argument("--plain", action="store_true", help="only the plain Eq. (10) mode")
    args = ap.parse_args()
    n_states = 5 if args.quick else 10
    states = make_states(n_states, seed=1)
    scenes = {n: make_scene(n, seed=n) for n in COUNTS}
    print(f"chairnav {cn.__version__}: one control step, 100 particles x 30 iterations for PSO;")
    print(f"{len(states)} random states per scene; boxes in a 30 m square around the chair.\n")
    plain_targets = run_plain(scenes, states, args.quick)
    if args.plain:
        print("\nTargets:")
        for text, ok in plain_targets:
            print(f"  [{'met' if ok else 'MISSED'}] {text}")
        return
    print()
    disc, rect = cn.Footprint.circle(RADIUS), cn.Footprint.rectangle()
    paper, default = cn.PsoParams.paper(), cn.PsoParams()
    fcl = cn.PsoParams(clearance_backend="fcl")
    cpp_rows = [
        ("C++ PSO paper preset", "disc", lambda: cn.PsoPlanner(paper, footprint=disc)),
        ("C++ PSO paper preset", "rect", lambda: cn.PsoPlanner(paper, footprint=rect)),
        ("C++ PSO default", "disc", lambda: cn.PsoPlanner(default, footprint=disc)),
        ("C++ PSO default", "rect", lambda: cn.PsoPlanner(default, footprint=rect)),
        ("C++ PSO default, FCL backend", "disc", lambda: cn.PsoPlanner(fcl, footprint=disc)),
        ("C++ PSO default, FCL backend", "rect", lambda: cn.PsoPlanner(fcl, footprint=rect)),
        (
            "C++ potential field",
            "rect",
            lambda: cn.PotentialFieldPlanner(cn.PotentialFieldParams(), footprint=rect),
        ),
        ("C++ DWA", "rect", lambda: cn.DwaPlanner(cn.DwaParams(), footprint=rect)),
    ]
    results = {}  # (label, footprint, n) -> (us per step, us per evaluation)
    for n in COUNTS:
        worst = check_numpy_matches_cpp(*scenes[n])
        print(f"numpy fitness vs C++ PsoPlanner.evaluate, {n} boxes: max rel. diff. {worst:.1e}")
    print()
    for n in COUNTS:
        world, boxes = scenes[n]
        for label, fp, make in cpp_rows:
            planner = make()
            planner.compute(states[0][0], states[0][1], world, last_command=states[0][2])  # warm-up
            evals = []

            def step(s, planner=planner, evals=evals, world=world):
                planner.compute(s[0], s[1], world, last_command=s[2])
                evals.append(planner.diagnostics.evaluations)

            repeats = 1 if "FCL" in label else (3 if args.quick else 10)
            t, t_max = time_steps(step, states, repeats)
            mean_evals = statistics.fmean(evals)  # PF: distance queries, 0 with nothing near
            per_eval = 1e6 * t / mean_evals if mean_evals else math.nan
            results[(label, fp, n)] = (1e6 * t, per_eval, 1e6 * t_max)
        numpy_rows = (("numpy PSO paper preset", False), ("numpy PSO + exact prefilter", True))
        for label, prefilter in numpy_rows:
            ref = NumpyPso(paper, boxes, prefilter=prefilter)
            ref.compute(states[0][0], states[0][1])  # warm-up
            ref.evaluations = 0
            repeats = 1 if args.quick else 2
            t, t_max = time_steps(lambda s, ref=ref: ref.compute(s[0], s[1]), states, repeats)
            per_step_evals = ref.evaluations / (len(states) * repeats)
            results[(label, "disc", n)] = (1e6 * t, 1e6 * t / per_step_evals, 1e6 * t_max)

    labels = []
    for key in results:
        if key[:2] not in labels:
            labels.append(key[:2])
    head = f"{'planner':<31} {'footprint':<9}"
    head += "".join(f" {str(n) + ' boxes':>22}" for n in COUNTS)
    print(head)
    print(f"{'':<41}" + "".join(f" {'us/step':>11}{'us/eval':>11}" for _ in COUNTS))
    print("-" * len(head))
    for label, fp in labels:
        row = [results[(label, fp, n)] for n in COUNTS]
        cells = "".join(f" {r[0]:>11.0f}{r[1]:>11.3f}" for r in row)
        print(f"{label:<31} {fp:<9}{cells}")
    print("\nSlowest state (median of its repeats), us per step:")
    for label, fp in labels:
        worst = "".join(f" {results[(label, fp, n)][2]:>22.0f}" for n in COUNTS)
        print(f"{label:<31} {fp:<9}{worst}")

    print("\nRatios measured in this run (numpy / C++, same PSO, same disc footprint model):")
    cpp = {n: results[("C++ PSO paper preset", "disc", n)][0] for n in COUNTS}
    for n in COUNTS:
        base = results[("numpy PSO paper preset", "disc", n)][0] / cpp[n]
        smart = results[("numpy PSO + exact prefilter", "disc", n)][0] / cpp[n]
        print(f"  {n:>4} boxes: {base:7.1f}x vs the numpy baseline, {smart:6.1f}x vs numpy+filter")
    targets = [
        (
            "disc: C++ step >= 10x faster than numpy at 100 boxes",
            results[("numpy PSO paper preset", "disc", 100)][0] / cpp[100] >= 10,
        ),
        (
            "disc: C++ step >= 100x faster than numpy at 1000 boxes",
            results[("numpy PSO paper preset", "disc", 1000)][0] / cpp[1000] >= 100,
        ),
        (
            "rect (paper preset): step < 5 ms at 1000 boxes",
            results[("C++ PSO paper preset", "rect", 1000)][0] < 5000,
        ),
        (
            "rect (default): step < 5 ms at 1000 boxes",
            results[("C++ PSO default", "rect", 1000)][0] < 5000,
        ),
    ] + plain_targets
    print("\nTargets:")
    for text, ok in targets:
        print(f"  [{'met' if ok else 'MISSED'}] {text}")


if __name__ == "__main__":
    main()
