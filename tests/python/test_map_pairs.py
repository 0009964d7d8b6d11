"""benchmarks/bench_map_pairs.py's pair generator (issue #13): one pair per shipped map is
solvable for the footprint, with its two unknown boxes on the way but off the start and goal."""

import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest

import chairnav as cn
from chairnav import worlds

_spec = importlib.util.spec_from_file_location(
    "bench_map_pairs", Path(__file__).resolve().parents[2] / "benchmarks" / "bench_map_pairs.py"
)
pairs = importlib.util.module_from_spec(_spec)
sys.modules["bench_map_pairs"] = pairs  # dataclasses look their module up
_spec.loader.exec_module(pairs)


@pytest.mark.parametrize("name", pairs.MAPS)
def test_a_drawn_pair_is_solvable_with_its_boxes_off_start_and_goal(name):
    pair = pairs.draw_pair(name, 0)
    scn = pair.scenario
    assert worlds.check_solvable(scn).sufficient
    unknown = [o for o in scn.world.obstacles if not o.known]
    assert len(unknown) == len(pair.boxes) == 2
    assert len(scn.world.filtered(known_only=True)) == len(cn.load_scenario(name).world.filtered())
    fp = scn.footprint
    boxes_only = cn.World()
    for b in pair.boxes:
        lo, hi = pairs.BOX_SIDES
        assert all(lo <= s <= hi for s in b["size"])
        boxes_only.add_box(center=b["center"], size=b["size"], angle=b["angle"], known=False)
    assert boxes_only.clearance(fp, scn.start) > 0
    headings = np.linspace(-math.pi, math.pi, 16, endpoint=False)
    gx, gy = scn.goal
    assert any(boxes_only.clearance(fp, cn.Pose2(gx, gy, th)) > 0 for th in headings)
    assert math.hypot(gx - scn.start.x, gy - scn.start.y) >= pairs.MIN_APART.get(
        name, pairs.MIN_APART_DEFAULT)
    # The same (map, index) is the same pair.
    again = pairs.draw_pair(name, 0)
    assert again.boxes == pair.boxes and again.scenario.goal == scn.goal
