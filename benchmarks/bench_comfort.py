"""Comfort of every planner on the shipped scenarios, with and without the velocity smoother
(issue 12): path length, time, Sigma|dw|, lateral acceleration peak, jerk RMS and the
discomfort score, so that PSO's advantage (or its lack) is not only smoothing.

Rerun: .venv/bin/python benchmarks/bench_comfort.py [SCENARIO ...]  (default: every shipped one)
"""

from __future__ import annotations

import sys

import chairnav as cn

KEYS = [("path_length", "path m", "{:6.2f}"), ("duration", "time s", "{:6.1f}"),
        ("sum_abs_dw", "S|dw|", "{:6.2f}"), ("lateral_acc_max", "a_n max", "{:6.2f}"),
        ("linear_jerk_rms", "j_t rms", "{:6.2f}"), ("lateral_jerk_rms", "j_n rms", "{:6.3f}"),
        ("discomfort", "discomf.", "{:8.1f}")]


def main(argv):
    names = argv or cn.list_scenarios()
    print(f"{'scenario':12s} {'planner':16s} {'smoother':8s} {'status':8s} "
          + " ".join(f"{h:>8s}" for _, h, _ in KEYS))
    for name in names:
        scn = cn.load_scenario(name)
        for planner in cn.planner_names():
            for smooth in (False, True):
                run = cn.simulate(scn, planner=planner, seed=0,
                                  navigator={"smooth_velocity": smooth})
                m = run.metrics
                cells = " ".join(f"{fmt.format(m[k]):>8s}" for k, _, fmt in KEYS)
                print(f"{name:12s} {planner:16s} {'on' if smooth else 'off':8s} "
                      f"{run.status:8s} {cells}", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
