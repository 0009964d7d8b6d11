"""Figures: the chair's outline along the paths, and w(t) on a time axis per run (issue 12)."""

import types

import matplotlib

matplotlib.use("Agg")
import numpy as np

import chairnav as cn
from chairnav import plot


def fake_run(x, y, theta, t=None, status="reached"):
    n = len(x)
    t = np.arange(n) * 0.1 if t is None else np.asarray(t)
    return types.SimpleNamespace(x=np.asarray(x, float), y=np.asarray(y, float),
                                 theta=np.asarray(theta, float), t=t, w=np.zeros(n),
                                 status=status)


def test_outlines_every_metre_and_at_both_ends():
    xs = np.linspace(0.0, 5.0, 51)  # 0.1 m apart, straight
    run = fake_run(xs, np.zeros(51), np.zeros(51))
    keep = plot.outline_indices(run, spacing=1.0)
    assert keep[0] == 0 and keep[-1] == 50
    assert np.allclose(np.diff(xs[keep]), 1.0)


def test_a_pivot_on_the_spot_shows():
    # Half a turn on the spot, then nothing: an outline per quarter turn.
    th = np.linspace(0.0, np.pi, 31)
    run = fake_run(np.zeros(31), np.zeros(31), th)
    keep = plot.outline_indices(run)
    assert keep == [0, 15, 30]


def test_figures_draw_outlines_and_their_own_time_axes():
    scn = cn.load_scenario("paper-fig1")
    short = fake_run([1.0, 2.0, 3.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], t=[0.0, 5.0, 10.0])
    long = fake_run([1.0, 1.5], [1.0, 1.0], [0.0, 0.0], t=[0.0, 300.0], status="timeout")
    for r in (short, long):
        r.initial_path, r.initial_waypoints, r.replans, r.planner = [], [], [], "pso"
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    plot.draw_outlines(ax, cn.Footprint.rectangle(), short, "tab:blue")
    assert len(ax.patches) == len(plot.outline_indices(short)) == 3
    corners = ax.patches[1].get_xy()[:4]
    assert np.allclose(corners, cn.Footprint.rectangle().corners(cn.Pose2(2.0, 1.0, 0.0)))
    fig, ax = plt.subplots()
    plot.draw_outlines(ax, cn.Footprint.circle(0.4), short, "tab:blue")
    assert [p.get_radius() for p in ax.patches] == [0.4] * 3
    fig, ax = plt.subplots()
    plot.draw_map(ax, scn)
    bare = len(ax.patches)
    assert len(plot.figure_paths(scn, [short], ["pso"]).axes[0].patches) == bare + 3
    fig = plot.figure_omega([short, long], ["pso", "dwa"])
    assert fig.axes[0].get_xlim() == (0.0, 10.0)  # not squeezed by the 300 s run
    assert fig.axes[1].get_xlim() == (0.0, 300.0)


def test_cell_centres_are_origin_plus_half_a_cell_past_the_index():
    from chairnav import plot

    xy = plot.cell_centres([(0, 0), (2, 3), (5, 1)], (-1.0, 4.0), 0.25)
    np.testing.assert_allclose(xy, [(-0.875, 4.125), (-0.125, 4.625), (-0.625, 5.375)])
    # cells_to_xy is the same over bounds whose lower corner is that origin.
    np.testing.assert_array_equal(
        plot.cells_to_xy([(2, 3)], ((-1.0, 9.0), (4.0, 8.0)), 0.25), xy[1:2])
    assert plot.cell_centres(np.zeros((0, 2)), (0.0, 0.0), 1.0).shape == (0, 2)
