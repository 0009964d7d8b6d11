"""The paper's experiments and the CLI's work: single runs, comparisons, the demo report.

Everything here is plain Python over :func:`chairnav.simulate`; the numbers in the report are the
runs' own metrics, and each claim of the paper is checked against them, holding or not.
"""

from __future__ import annotations

import csv
import dataclasses
import math
import os
import re
import shutil
import sys
import tempfile
import time
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core, plot
from .scenario import Scenario, load_scenario

__all__ = [
    "OutputError",
    "Variant",
    "check_animation_path",
    "check_output_dir",
    "compare",
    "demo",
    "metrics_table",
    "run_one",
    "safe_filename",
    "write_trajectory_csv",
]

PLANNERS = tuple(_core.planner_names())  # the C++ registry's order

#: Metric columns of the tables: (key in run.metrics, header, format).
COLUMNS = [
    ("path_length", "path [m]", "{:.2f}"),
    ("duration", "time [s]", "{:.1f}"),
    ("w_min", "w min", "{:+.2f}"),
    ("w_max", "w max", "{:+.2f}"),
    ("w_std", "w std", "{:.3f}"),
    ("sum_abs_dw", "Σ|Δw| [rad/s]", "{:.2f}"),
    ("angular_jerk_rms", "ang. jerk RMS", "{:.1f}"),
    ("lateral_acc_max", "lat. acc peak [m/s²]", "{:.2f}"),
    ("lateral_acc_rms", "lat. acc RMS [m/s²]", "{:.2f}"),
    ("linear_jerk_rms", "jerk RMS t [m/s³]", "{:.1f}"),
    ("lateral_jerk_rms", "jerk RMS n [m/s³]", "{:.1f}"),
    ("discomfort", "discomfort [s]", "{:.0f}"),
    ("min_clearance", "min clear. [m]", "{:.2f}"),
    ("replans", "re-plans", "{:d}"),
    ("compute_time_mean", "step [ms]", "{:.2f}"),
]
#: Metrics stored in SI units but shown scaled (seconds shown as milliseconds).
SCALE = {"compute_time_mean": 1e3, "compute_time_max": 1e3}


@dataclasses.dataclass
class Variant:
    """One planner configuration in an experiment."""

    label: str
    planner: str
    use_global_planner: bool = True
    params: Optional[Dict] = None  #: replaces the scenario's params for this planner
    navigator: Optional[Dict] = None  #: NavigatorParams fields for this variant


def _log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def _simulate(scn: Scenario, v: Variant, seed: int):
    from .simulate import simulate

    if v.params is not None:
        scn = dataclasses.replace(scn, planners={**scn.planners, v.planner: dict(v.params)})
    return simulate(scn, planner=v.planner, seed=seed, use_global_planner=v.use_global_planner,
                    navigator=dict(v.navigator or {}))


def params_dict(obj) -> Dict:
    """The fields of a bound params object (e.g. ``cn.PsoParams.paper()``) as a dict, without the
    control period and limits, which belong to the scenario."""
    return {k: v for k, v in obj.to_dict().items() if k not in ("dt", "limits")}


def _fmt(metrics: Dict, key: str, fmt: str) -> str:
    value = metrics.get(key)
    if value is None:
        return "–"
    if fmt.endswith("d}"):
        return fmt.format(int(value))
    if isinstance(value, float) and not math.isfinite(value):
        return "–"
    return fmt.format(float(value) * SCALE.get(key, 1.0))


def metrics_table(rows: Sequence[Tuple[str, object]], markdown: bool = True) -> str:
    """A table of (label, run) rows: status and the metric columns."""
    headers = ["planner", "status"] + [h for _, h, _ in COLUMNS]
    body = [
        [label, run.status] + [_fmt(run.metrics, k, f) for k, _, f in COLUMNS] for label, run in rows
    ]
    if markdown:
        lines = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
        lines += ["| " + " | ".join(r) + " |" for r in body]
        return "\n".join(lines)
    widths = [max(len(str(x)) for x in col) for col in zip(headers, *body)]
    fmt_row = lambda r: "  ".join(str(x).ljust(w) for x, w in zip(r, widths))  # noqa: E731
    return "\n".join([fmt_row(headers), fmt_row(["-" * w for w in widths])] + [fmt_row(r) for r in body])


def write_trajectory_csv(run, path: Path) -> None:
    """One row per control step: t, x, y, theta, v, w, clearance, way-point."""
    cols = ["t", "x", "y", "theta", "v", "w", "clearance", "waypoint_x", "waypoint_y", "compute_time"]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        arrays = [np.asarray(getattr(run, c)) for c in cols]
        for row in zip(*arrays):
            w.writerow([f"{x:.6g}" for x in row])


def _scenario(scenario: Union[str, Path, Scenario], goal=None) -> Scenario:
    if isinstance(scenario, Scenario):
        return scenario.with_goal(goal) if goal is not None else scenario
    return load_scenario(scenario, goal=goal)


def _timed(scn: Scenario, v: Variant, seed: int, tag: str):
    _log(f"{tag} {scn.name} / {v.label} ...")
    t0 = time.perf_counter()
    run = _simulate(scn, v, seed)
    wall = time.perf_counter() - t0
    sim = float(run.t[-1]) if len(run.t) else 0.0
    _log(
        f"{tag} {scn.name} / {v.label}: {run.status} after {sim:.1f} s simulated "
        f"({wall:.2f} s wall, {sim / max(wall, 1e-9):.0f}x real time)"
    )
    return run


# ----------------------------------------------------------------------------------------------
# Output folders and file names: checked before any simulation runs.

#: A file that marks a folder as written by a chairnav command; its text is the command. That
#: command may write into the folder again without ``force`` (re-running ``chairnav demo``
#: replaces its report); any other non-empty folder is refused unless ``force``.
OUTPUT_MARKER = ".chairnav-output"
#: The longest file name made from a scenario's or planner's name [characters].
MAX_FILENAME = 100
#: The longest name component a file system takes [bytes] (NAME_MAX on Linux, macOS, Windows).
NAME_MAX = 255


class OutputError(ValueError):
    """An output folder or file that cannot, or may not, be written; the message says why."""


def safe_filename(text: object, fallback: str = "scenario") -> str:
    """A file name made from any text (a scenario's name from a file, a planner label).

    Only ASCII letters, digits, ``.``, ``_`` and ``-`` are kept (any other run of characters,
    path separators among them, becomes one ``_``), leading dots, underscores and dashes are
    dropped (no hidden files, no ``..``, no option-like names), and the result is cut to
    :data:`MAX_FILENAME` characters; `fallback` when nothing is left.

    Examples
    --------
    >>> safe_filename("../../x"), safe_filename("/abs/dir"), safe_filename("pso (no D*)")
    ('x', 'abs_dir', 'pso_no_D_')
    """
    name = re.sub(r"[^A-Za-z0-9._-]+", "_", str(text)).lstrip("._-")[:MAX_FILENAME]
    return name or fallback


def _check_name_lengths(path: Path, what: str) -> None:
    for part in path.parts:
        n = len(os.fsencode(part))
        if n > NAME_MAX:
            raise OutputError(
                f"{what} {part[:40]}...: a name of {n} bytes; a file system takes at most {NAME_MAX}"
            )


def _nearest_existing(path: Path) -> Path:
    p = path
    while not os.path.lexists(p) and p.parent != p:
        p = p.parent
    return p


def _probe_writable(folder: Path, what: str, target: Path) -> None:
    """Create and remove a file in `folder`: the one test that also holds for root, read-only
    file systems and ACLs (``os.access`` is wrong for all three)."""
    try:
        fd, probe = tempfile.mkstemp(dir=folder, prefix=".chairnav-probe-")
        os.close(fd)
        os.unlink(probe)
    except OSError as e:
        raise OutputError(f"{what} {target}: cannot write in {folder} ({e.strerror or e})") from None


def _is_ours(folder: Path, kind: str) -> bool:
    try:
        return (folder / OUTPUT_MARKER).read_text().strip() == kind
    except (OSError, UnicodeDecodeError):
        return False


def check_output_dir(out: Union[str, Path], kind: str, force: bool = False) -> Path:
    """Check that `out` can be the output folder of the command `kind` (``"run"``, ``"compare"``,
    ``"demo"``), before anything runs.

    Refused: an empty path; a name component over :data:`NAME_MAX` bytes; a path that is a file
    or lies under a file; a folder that cannot be written (or created); an existing non-empty
    folder that holds other files than an earlier output of `kind`, unless `force`.

    Returns
    -------
    Path
        `out`.

    Raises
    ------
    OutputError
        Saying which of the above holds.
    """
    if not str(out).strip():
        raise OutputError("--out: an empty path names no folder")
    out = Path(out)
    _check_name_lengths(out, "--out")
    existing = _nearest_existing(out.absolute())
    if existing == out.absolute():
        if not existing.is_dir():
            raise OutputError(f"--out {out}: is a file, not a folder")
        try:
            entries = [e.name for e in os.scandir(existing)]
        except OSError as e:
            raise OutputError(f"--out {out}: cannot list the folder ({e.strerror or e})") from None
        if entries and not force and not _is_ours(existing, kind):
            raise OutputError(
                f"--out {out}: the folder exists and holds other files ({len(entries)} "
                f"{'entry' if len(entries) == 1 else 'entries'}); "
                "choose a new or empty folder, or --force to write into it"
            )
    elif not existing.is_dir():
        raise OutputError(f"--out {out}: {existing} is a file, so no folder can be made under it")
    _probe_writable(existing, "--out", out)
    return out


def _make_output_dir(out: Path, kind: str) -> None:
    try:
        out.mkdir(parents=True, exist_ok=True)
        (out / OUTPUT_MARKER).write_text(kind + "\n")
    except OSError as e:
        raise OutputError(f"--out {out}: cannot create the folder ({e.strerror or e})") from None


def check_animation_path(path: Union[str, Path]) -> Path:
    """Check an animation's file name before a run: ``.gif`` or ``.mp4`` (with imageio-ffmpeg
    installed), not a folder, in a folder that exists or can be made and is writable.

    Raises
    ------
    OutputError
        Saying what is wrong.
    """
    if not str(path).strip():
        raise OutputError("--animate: an empty path names no file")
    path = Path(path)
    _check_name_lengths(path, "--animate")
    suffix = path.suffix.lower()
    if suffix not in (".gif", ".mp4"):
        raise OutputError(f"--animate {path}: expected a .gif or .mp4 file name")
    if suffix == ".mp4":
        try:
            import imageio_ffmpeg  # noqa: F401
        except ModuleNotFoundError:
            raise OutputError(
                f"--animate {path}: writing .mp4 needs imageio-ffmpeg (pip install "
                "imageio-ffmpeg), or write a .gif"
            ) from None
    if path.is_dir():
        raise OutputError(f"--animate {path}: is a folder, not a file name")
    existing = _nearest_existing(path.absolute().parent)
    if not existing.is_dir():
        raise OutputError(f"--animate {path}: {existing} is a file, so no folder can be made under it")
    _probe_writable(existing, "--animate", path)
    return path


def run_one(
    scenario,
    planner: str = "pso",
    goal=None,
    seed: int = 0,
    use_global_planner: bool = True,
    out: Optional[Path] = None,
    animate: Optional[Path] = None,
    force: bool = False,
):
    """One navigation: prints the metrics, writes trajectory.csv, path.png and omega.png.

    Parameters
    ----------
    scenario
        A :class:`Scenario`, a shipped scenario's name or a YAML file's path.
    planner, goal, seed, use_global_planner
        As :func:`chairnav.simulate`.
    out
        The output folder (default ``out/<scenario>-<planner>``, made a safe file name); checked
        by :func:`check_output_dir` before the run.
    animate
        Also write an animation of the run to this ``.gif`` / ``.mp4`` file (checked before the
        run by :func:`check_animation_path`).
    force
        Write into an existing folder that holds other files.

    Returns
    -------
    Run
        The run.
    """
    scn = _scenario(scenario, goal)
    label = planner if use_global_planner else f"{planner} (no D*)"
    out = Path(out) if out is not None else Path("out") / safe_filename(f"{scn.name}-{planner}")
    check_output_dir(out, "run", force)
    if animate is not None:
        animate = check_animation_path(animate)
    run = _timed(scn, Variant(label, planner, use_global_planner), seed, "[1/1]")
    _make_output_dir(out, "run")
    write_trajectory_csv(run, out / "trajectory.csv")
    plot.save(plot.figure_paths(scn, [run], [label]), out / "path.png")
    plot.save(plot.figure_omega([run], [label]), out / "omega.png")
    print(metrics_table([(label, run)], markdown=False))
    written = [out / "trajectory.csv", out / "path.png", out / "omega.png"]
    if animate is not None:
        from .animate import render_animation

        animate.parent.mkdir(parents=True, exist_ok=True)
        written.append(render_animation(run, scn, animate))
    print(f"wrote {', '.join(map(str, written))}")
    return run


def compare(
    scenario,
    goal=None,
    seed: int = 0,
    out: Optional[Path] = None,
    variants=None,
    force: bool = False,
):
    """Every planner on the same scenario: prints a table, writes paths.png and omega.png (and a
    trajectory CSV per planner) to `out` (default ``out/<scenario>-compare``; checked before the
    runs, as :func:`run_one`)."""
    scn = _scenario(scenario, goal)
    variants = list(variants) if variants is not None else [Variant(p, p) for p in PLANNERS]
    out = Path(out) if out is not None else Path("out") / safe_filename(f"{scn.name}-compare")
    check_output_dir(out, "compare", force)
    runs = [_timed(scn, v, seed, f"[{i + 1}/{len(variants)}]") for i, v in enumerate(variants)]
    labels = [v.label for v in variants]
    _make_output_dir(out, "compare")
    plot.save(plot.figure_paths(scn, runs, labels), out / "paths.png")
    plot.save(plot.figure_omega(runs, labels), out / "omega.png")
    for v, run in zip(variants, runs):
        write_trajectory_csv(run, out / f"trajectory-{safe_filename(v.label, 'planner')}.csv")
    print(metrics_table(list(zip(labels, runs)), markdown=False))
    print(f"wrote {out / 'paths.png'}, {out / 'omega.png'}")
    return dict(zip(labels, runs))


# ----------------------------------------------------------------------------------------------
# The demo: the paper's experiments, and a report that sets our numbers beside the paper's.


def _paper_pso_variant() -> Optional[Variant]:
    import chairnav as cn

    preset = getattr(getattr(cn, "PsoParams", None), "paper", None)
    if preset is None:
        return None
    # The paper's planner exactly never reverses: no reverse recovery for it.
    return Variant("pso (paper preset)", "pso", params=params_dict(preset()),
                   navigator={"allow_reverse_recovery": False})


def demo_plan(quick: bool = False) -> List[Tuple[str, List[Variant]]]:
    """Which scenario runs which planner variants in the demo."""
    base = [Variant(p, p) for p in PLANNERS]
    paper = _paper_pso_variant()
    with_paper = base + ([paper] if paper else [])
    plan = [
        ("paper-fig1", with_paper),
        ("paper-case1", with_paper),
        ("paper-case2", with_paper + [Variant("potential-field (no D*)", "potential-field", False)]),
    ]
    if not quick:
        # The depot is a real ROS map (Nav2's): the four planners take ~6 s there together.
        plan += [("apartment", base), ("depot", base)]
    return plan


def _claims(results: Dict[str, Dict[str, object]]) -> List[Tuple[str, str, str, bool]]:
    """(claim, paper's figure, ours, holds) for each checkable claim of the paper."""
    out = []

    def m(scn, label, key):
        run = results.get(scn, {}).get(label)
        return None if run is None else run.metrics.get(key)

    span = lambda run: run.metrics["w_max"] - run.metrics["w_min"]  # noqa: E731
    for scn in ("paper-case1", "paper-case2", "paper-fig1"):
        r = results.get(scn, {})
        if "pso" not in r or "potential-field" not in r:
            continue
        pf, ps = r["potential-field"], r["pso"]
        ratio = span(ps) / span(pf) if span(pf) > 0 else float("inf")
        ours = (
            f"potential field ({m(scn, 'potential-field', 'w_min'):+.2f}, "
            f"{m(scn, 'potential-field', 'w_max'):+.2f}) rad/s, PSO "
            f"({m(scn, 'pso', 'w_min'):+.2f}, {m(scn, 'pso', 'w_max'):+.2f}) rad/s: "
            f"{ratio:.2f} of its band"
        )
        # The paper's case-1 bands are 0.6 against 2.7 rad/s (0.22); "much less" is held to at
        # most a third (issue 12), on every paper scenario.
        out.append(
            (
                f"{scn}: w fluctuates much less with PSO than with the potential field "
                "(its band at most 1/3 of the potential field's)",
                "potential field (-1.4, 1.3) rad/s, PSO (-0.2, 0.4) rad/s: 0.22"
                if scn == "paper-case1"
                else "less (figures only)",
                ours,
                ratio <= 1.0 / 3.0,
            )
        )
        out.append(
            (
                f"{scn}: PSO's path is no longer than the potential field's",
                "shorter (figures only)",
                f"PSO {ps.metrics['path_length']:.3f} m vs potential field "
                f"{pf.metrics['path_length']:.3f} m",
                ps.metrics["path_length"] <= pf.metrics["path_length"],
            )
        )
    for scn in ("paper-case1", "paper-case2", "paper-fig1"):
        r = results.get(scn, {})
        if "pso" in r and "potential-field" in r:
            ps, pf = r["pso"].metrics, r["potential-field"].metrics
            out.append(
                (
                    f"{scn}: PSO is smoother than the potential field (w std and Σ|Δw|)",
                    "smoother (Figs. 5, 6, 9)",
                    f"w std {ps['w_std']:.3f} vs {pf['w_std']:.3f}; Σ|Δw| {ps['sum_abs_dw']:.2f} vs {pf['sum_abs_dw']:.2f} rad/s",
                    ps["w_std"] < pf["w_std"] and ps["sum_abs_dw"] < pf["sum_abs_dw"],
                )
            )
    for scn in ("paper-case1", "paper-case2", "paper-fig1"):
        r = results.get(scn, {})
        if "pso" in r and "potential-field" in r:
            ps, pf = r["pso"].metrics, r["potential-field"].metrics
            if "discomfort" in ps and "discomfort" in pf:
                out.append(
                    (
                        f"{scn}: PSO's ride is more comfortable than the potential field's "
                        "(Gulati & Kuipers' discomfort: time + weighted squared jerk)",
                        "smooth so that the user is comfortable (Sec. III)",
                        f"lateral acc. peak {ps['lateral_acc_max']:.2f} vs {pf['lateral_acc_max']:.2f} m/s², "
                        f"RMS {ps['lateral_acc_rms']:.2f} vs {pf['lateral_acc_rms']:.2f} m/s²; "
                        f"jerk RMS t {ps['linear_jerk_rms']:.1f} vs {pf['linear_jerk_rms']:.1f}, "
                        f"n {ps['lateral_jerk_rms']:.1f} vs {pf['lateral_jerk_rms']:.1f} m/s³; "
                        f"discomfort {ps['discomfort']:.0f} vs {pf['discomfort']:.0f} s",
                        ps["discomfort"] < pf["discomfort"],
                    )
                )
    c2 = results.get("paper-case2", {})
    if "potential-field (no D*)" in c2:
        st = c2["potential-field (no D*)"].status
        out.append(
            (
                "Case 2: a pure potential field cannot reach the goal past the U-shape",
                "cannot (citing [13])",
                f"status {st}",
                st != "reached",
            )
        )
    if "potential-field" in c2:
        st = c2["potential-field"].status
        out.append(
            (
                "Case 2: the potential field reaches the goal when it follows D* way-points",
                "reaches (Fig. 7)",
                f"status {st}",
                st == "reached",
            )
        )
    f1 = results.get("paper-fig1", {})
    if "pso" in f1:
        run = f1["pso"]
        out.append(
            (
                "Fig. 1: D* finds a path and re-plans around the unknown obstacles; the chair arrives",
                "path shown",
                f"status {run.status}, {run.metrics.get('replans', 0)} re-plans",
                run.status == "reached" and run.metrics.get("replans", 0) >= 1,
            )
        )
    return out


def _notes(results) -> List[str]:
    """Observations computed from the runs, for the report."""
    notes = []
    paper = [(name, r["pso (paper preset)"]) for name, r in results.items() if "pso (paper preset)" in r]
    if paper:
        reached = [n for n, run in paper if run.status == "reached"]
        notes.append(
            f"- **The paper's PSO exactly as written** (`pso (paper preset)`) reached the goal in "
            f"{len(reached)} of {len(paper)} paper scenarios "
            f"({', '.join(f'{n}: {run.status}' for n, run in paper)}). With the one-period Euler "
            "prediction of eq. (8), the predicted position does not depend on w, so d_f of eq. (9) "
            "cannot turn the chair toward a way-point and |Δθ_f| always prefers w = 0: the swarm only "
            "turns to keep clear of obstacles. Our default PSO keeps eq. (10) and adds, each as its own "
            "parameter, a prediction horizon with the exact arc, a bearing term, a saturated clearance "
            "term, a continuous arc check, a warm start and comfort limits (see `cn.PsoParams`)."
        )
    stuck = [
        (name, label, run.status)
        for name, r in results.items()
        for label, run in r.items()
        if run.status != "reached" and label not in ("pso (paper preset)", "potential-field (no D*)")
    ]
    if stuck:
        notes.append(
            "- Runs that did not arrive: "
            + "; ".join(
                f"{n} / {lab}: {st} ({int(results[n][lab].metrics.get('safety_stops', 0))} steps "
                "held by the navigator's safety stop)"
                for n, lab, st in stuck
            )
            + ". A stop held by the safety stop is a planner that kept commanding a move into a "
            "perceived obstacle (a 0.9 m door leaves a 0.7 m chair 0.1 m a side). These baseline "
            "failures are reported as they are, not tuned away."
        )
    clear = [
        (name, label, run.metrics.get("min_clearance", float("nan")))
        for name, r in results.items()
        for label, run in r.items()
        if run.status == "reached"
    ]
    collided = [
        f"{name} / {label}" for name, r in results.items() for label, run in r.items()
        if run.status == "collision"
    ]
    notes.append(
        f"- Runs that touched an obstacle: {', '.join(collided)}." if collided
        else "- No run touched an obstacle (no `collision` status)."
    )
    if clear:
        lo = min(clear, key=lambda c: c[2])
        pp = _core.PsoParams()
        v_max = pp.limits.max_linear_velocity
        at_speed = pp.safety_margin + pp.speed_margin * v_max
        notes.append(
            f"- The closest approach of an arriving run was "
            f"{lo[2]:.2f} m ({lo[0]} / {lo[1]}). PSO's hard safety margin grows with speed "
            f"(`speed_margin`: {100 * pp.safety_margin:.0f} cm at rest, {100 * at_speed:.0f} cm "
            f"at {v_max:g} m/s), one default for the open rooms and the 0.9 m doors; no "
            "scenario file sets its own."
        )
    pso = {n: r["pso"] for n, r in results.items() if "pso" in r}
    pso_reached = [n for n, run in pso.items() if run.status == "reached"]
    v_min = min(float(np.min(run.v)) for run in pso.values()) if pso else float("nan")
    w_abs = max(float(np.max(np.abs(run.w))) for run in pso.values()) if pso else float("nan")
    notes.append(
        f"- PSO reached the goal in {len(pso_reached)} of {len(pso)} scenarios "
        f"({', '.join(pso_reached)}); over all its steps v >= {v_min:.3f} m/s (never backwards) "
        f"and |w| <= {w_abs:.2f} rad/s."
    )
    return notes


def _publish(stage: Path, out: Path) -> None:
    """Put the finished folder `stage` in place of `out`.

    An absent, empty or earlier-output `out` is replaced by renames (the old one is moved aside
    first and removed last, so a reader sees the old report or the new one); into a folder with
    other files (``force``) the new files are moved one by one, leaving the others.
    """
    if not os.path.lexists(out):
        os.rename(stage, out)
        return
    if not any(os.scandir(out)) or _is_ours(out, "demo"):
        aside = Path(tempfile.mkdtemp(dir=out.parent, prefix=f".{out.name}.old-"))
        aside.rmdir()  # a free name beside out: rename needs the target absent
        os.rename(out, aside)
        try:
            os.rename(stage, out)
        except OSError:
            os.rename(aside, out)
            raise
        shutil.rmtree(aside, ignore_errors=True)
        return
    for entry in os.scandir(stage):
        os.replace(entry.path, out / entry.name)
    os.rmdir(stage)


def demo(
    out: Path = Path("out/demo"), seed: int = 0, quick: bool = False, force: bool = False
) -> Path:
    """Run the paper's experiments on the shipped scenarios and write ``out/report.md``.

    The report and its figures are written into a temporary folder beside `out` and moved into
    place when all of them are done: an interrupted or failed demo leaves the earlier report as
    it was (and no temporary folder). `out` is checked first, as :func:`check_output_dir` says.

    Returns
    -------
    Path
        ``out / "report.md"``.
    """
    out = Path(out)
    check_output_dir(out, "demo", force)
    try:
        out.absolute().parent.mkdir(parents=True, exist_ok=True)
        stage = Path(tempfile.mkdtemp(dir=out.absolute().parent, prefix=f".{out.name}.", suffix=".tmp"))
        # mkdtemp makes the folder private (0700); the report is an ordinary folder (umask).
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(stage, 0o777 & ~umask)
    except OSError as e:
        raise OutputError(f"--out {out}: cannot create a folder beside it ({e.strerror or e})") from None
    try:
        plan = demo_plan(quick)
        total = sum(len(v) for _, v in plan)
        results: Dict[str, Dict[str, object]] = {}
        scenarios: Dict[str, Scenario] = {}
        k = 0
        t_start = time.perf_counter()
        for name, variants in plan:
            scn = load_scenario(name)
            scenarios[name] = scn
            results[name] = {}
            for v in variants:
                k += 1
                results[name][v.label] = _timed(scn, v, seed, f"[{k}/{total}]")
            runs = list(results[name].values())
            labels = list(results[name].keys())
            stem = safe_filename(name)
            plot.save(plot.figure_paths(scn, runs, labels), stage / f"{stem}-paths.png")
            plot.save(plot.figure_omega(runs, labels), stage / f"{stem}-omega.png")
            plot.save(plot.figure_speeds(runs, labels), stage / f"{stem}-speed.png")
        wall = time.perf_counter() - t_start
        report = _report(results, scenarios, seed, wall)
        (stage / "report.md").write_text(report)
        (stage / OUTPUT_MARKER).write_text("demo\n")
        _publish(stage, out)
    finally:
        if stage.exists():
            shutil.rmtree(stage, ignore_errors=True)
    path = out / "report.md"
    print(report)
    _log(f"wrote {path} and {3 * len(plan)} figures in {out}")
    return path


def _report(results, scenarios, seed: int, wall: float) -> str:
    import chairnav as cn

    lines = [
        "# chairnav demo: the paper's experiments",
        "",
        f"chairnav {cn.__version__}, seed {seed}, all runs in {wall:.1f} s wall-clock. "
        "Rerun with `chairnav demo` (or the README's first command).",
        "",
        "Obstacle coordinates are ours: the paper gives none (each scenario file says what we chose). "
        "Planner parameters are the library defaults unless a scenario file sets them; "
        "`pso (paper preset)` is eq. (10) and eqs. (4)-(7) exactly as written in the paper.",
        "",
        "## The paper's claims against our runs",
        "",
        "| claim | paper | ours | holds |",
        "|---|---|---|---|",
    ]
    claims = _claims(results)
    for claim, paper, ours, holds in claims:
        lines.append(f"| {claim} | {paper} | {ours} | {'yes' if holds else '**no**'} |")
    failed = [c for c in claims if not c[3]]
    lines.append("")
    if failed:
        lines.append(
            "Where a claim does not hold, the table says so; we have not tuned the planners toward the "
            "paper's figures. The notes below say what we see."
        )
    else:
        lines.append("Every checkable claim holds in our runs.")
    lines += ["", "## Notes on these runs", ""] + _notes(results) + [""]
    for name, runs in results.items():
        scn = scenarios[name]
        lines += [
            f"## {name}",
            "",
            scn.description or "",
            "",
            metrics_table(list(runs.items())),
            "",
            f"![paths]({safe_filename(name)}-paths.png)",
            "",
            f"![w(t)]({safe_filename(name)}-omega.png)",
            "",
            f"![v(t)]({safe_filename(name)}-speed.png)",
            "",
        ]
    lines += [
        "## Reading the numbers",
        "",
        "- *path*: length of the axle centre's trajectory; *w min / w max / w std*: the angular "
        "velocity's range and spread (the paper's Figs. 5, 6, 9); *Σ|Δw|*: total change of w between "
        "control steps (lower is smoother); *ang. jerk RMS*: second derivative of w [rad/s³]; "
        "*lat. acc peak / RMS*: the lateral (normal) acceleration v·w felt in turns [m/s²]; "
        "*jerk RMS t / n*: tangential jerk d²v/dt² and normal jerk d(v·w)/dt [m/s³]; "
        "*discomfort*: Gulati & Kuipers' score, travel time + ∫j_t² dt + ∫j_n² dt with weights "
        "of 1 s per (m/s³)²·s (lower is more comfortable; see `cn.compute_metrics`); "
        "*min clear.*: smallest distance from the chair's footprint to a true obstacle; "
        "*step*: mean compute time of one control step (local + global planner).",
        "- A run ends `reached`, `collision`, `no_path`, `stuck` (no progress for 30 s after the recoveries) or `timeout`; every status but `reached` carries a reason.",
        "",
    ]
    return "\n".join(lines)
