"""The report of a ``chairnav bench`` sweep: Markdown tables and matplotlib figures (Agg).

- success / collision / stuck rates per planner (and parameter setting) and per world family,
  with 95 % confidence intervals from a seeded bootstrap over worlds (a world's runs — its seeds —
  stay together, because runs in one world are not independent);
- box plots of path length, time and the comfort metrics present in the rows (reached runs only:
  the path length of a run that stopped early says nothing about the planner's path);
- for a parameter sweep, the Pareto front of success rate against discomfort (``discomfort``
  when the rows have it, else ``sum_abs_dw``).
"""

from __future__ import annotations

import json
import math
from collections import OrderedDict
from pathlib import Path
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

from .bench_store import BenchError, load_results, read_manifest

__all__ = ["bootstrap_rate", "group_label", "pareto_front", "rate_table", "write_report"]

#: Rates reported, as (column title, the statuses that count).
RATES = (("success", ("reached",)), ("collision", ("collision",)), ("stuck", ("stuck",)))
#: Box-plotted metrics, in this order, when the rows have them.
BOX_METRICS = (
    ("path_length", "path length [m]"),
    ("duration", "time [s]"),
    ("discomfort", "discomfort"),
    ("sum_abs_dw", "sum |dw| [rad/s]"),
    ("w_std", "w std [rad/s]"),
    ("lateral_jerk_rms", "lateral jerk rms [m/s^3]"),
    ("normal_jerk_rms", "normal jerk rms [m/s^3]"),
    ("angular_jerk_rms", "angular jerk rms [rad/s^3]"),
    ("linear_jerk_rms", "linear jerk rms [m/s^3]"),
)


def group_label(row: Mapping[str, Any]) -> str:
    """A row's planner, with its parameter setting when it has one: ``pso alpha3=0.1``."""
    setting = json.loads(row.get("params") or "{}")
    if not setting:
        return str(row["planner"])
    parts = [f"{k.rsplit('.', 1)[1] if k.startswith(row['planner'] + '.') else k}={v}"
             for k, v in setting.items()]
    return f"{row['planner']} " + ",".join(parts)


def bootstrap_rate(
    rows: Sequence[Mapping[str, Any]], statuses: Sequence[str], resamples: int = 1000, seed: int = 0
) -> Tuple[float, float, float]:
    """Rate of `statuses` among `rows`, with a 95 % percentile CI from a bootstrap over worlds.

    Parameters
    ----------
    rows
        Result rows (errors excluded by the caller).
    statuses
        The statuses that count.
    resamples
        Bootstrap resamples; 0 gives the rate with no interval (NaN bounds).
    seed
        Seeds the resampling: the same rows give the same interval.

    Returns
    -------
    (rate, low, high)
        Fractions in [0, 1]; NaN for no rows.
    """
    if not rows:
        return (math.nan, math.nan, math.nan)
    by_world: Dict[str, List[int]] = OrderedDict()
    for r in rows:
        hit = by_world.setdefault(str(r["world"]), [0, 0])
        hit[0] += r["status"] in statuses
        hit[1] += 1
    counts = np.array(list(by_world.values()), dtype=float)  # (worlds, [hits, runs])
    rate = counts[:, 0].sum() / counts[:, 1].sum()
    if resamples <= 0:
        return (float(rate), math.nan, math.nan)
    rng = np.random.default_rng(seed)
    picks = rng.integers(0, len(counts), size=(resamples, len(counts)))
    rates = counts[picks, 0].sum(axis=1) / counts[picks, 1].sum(axis=1)
    low, high = np.percentile(rates, [2.5, 97.5])
    return (float(rate), float(low), float(high))


def rate_table(
    rows: Sequence[Mapping[str, Any]], by: Sequence[str], resamples: int = 1000, seed: int = 0
) -> List[Dict[str, Any]]:
    """Rates per group: one dict per distinct value of the columns `by` (``"label"`` is
    :func:`group_label`), with ``runs``, ``worlds`` and (rate, low, high) per entry of RATES."""
    groups: Dict[Tuple, List[Mapping[str, Any]]] = OrderedDict()
    for r in rows:
        k = tuple(group_label(r) if c == "label" else r[c] for c in by)
        groups.setdefault(k, []).append(r)
    out = []
    for k in sorted(groups, key=lambda t: tuple(map(str, t))):
        g = groups[k]
        entry: Dict[str, Any] = dict(zip(by, k))
        entry["runs"] = len(g)
        entry["worlds"] = len({r["world"] for r in g})
        for name, statuses in RATES:
            entry[name] = bootstrap_rate(g, statuses, resamples, seed)
        out.append(entry)
    return out


def pareto_front(points: Sequence[Tuple[float, float]]) -> List[int]:
    """Indices of the points (success rate, discomfort) that no other point dominates (higher or
    equal success with lower or equal discomfort, one of them strictly), by discomfort."""
    idx = []
    for i, (s, d) in enumerate(points):
        if math.isnan(s) or math.isnan(d):
            continue
        dominated = any(
            (s2 >= s and d2 <= d) and (s2 > s or d2 < d)
            for j, (s2, d2) in enumerate(points)
            if j != i and not (math.isnan(s2) or math.isnan(d2))
        )
        if not dominated:
            idx.append(i)
    return sorted(idx, key=lambda i: points[i][1])


def _pct(t: Tuple[float, float, float]) -> str:
    rate, low, high = t
    if math.isnan(rate):
        return "–"
    if math.isnan(low):
        return f"{100 * rate:.0f} %"
    return f"{100 * rate:.0f} % [{100 * low:.0f}, {100 * high:.0f}]"


def _table(header: Sequence[str], lines: Sequence[Sequence[str]]) -> List[str]:
    out = ["| " + " | ".join(header) + " |", "|" + "|".join(" --- " for _ in header) + "|"]
    out += ["| " + " | ".join(str(c) for c in line) + " |" for line in lines]
    return out


def _boxplots(rows: Sequence[Mapping[str, Any]], labels: Sequence[str], metrics, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(metrics), figsize=(3.2 * len(metrics) + 0.8, 4.2), squeeze=False)
    for ax, (key, title) in zip(axes[0], metrics):
        data = [
            [r[key] for r in rows if group_label(r) == lab and r.get(key) is not None
             and math.isfinite(r[key])]
            for lab in labels
        ]
        keep = [i for i, d in enumerate(data) if d]
        ax.boxplot([data[i] for i in keep], showfliers=True)
        ax.set_xticks(range(1, len(keep) + 1), [labels[i] for i in keep], rotation=30, ha="right",
                      fontsize=7)
        ax.set_title(title, fontsize=9)
    fig.suptitle("reached runs", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _pareto_figure(points, labels, front, xlabel: str, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4.5))
    xs = [p[1] for p in points]
    ys = [100 * p[0] for p in points]
    ax.scatter(xs, ys, color="0.5", zorder=2)
    for x, y, lab in zip(xs, ys, labels):
        ax.annotate(lab, (x, y), textcoords="offset points", xytext=(4, 3), fontsize=7)
    if front:
        ax.plot([xs[i] for i in front], [ys[i] for i in front], "o-", color="tab:red",
                label="Pareto front", zorder=3)
        ax.legend(fontsize=8)
    ax.set_xlabel(f"mean {xlabel} (reached runs)")
    ax.set_ylabel("success rate [%]")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_report(directory: Path, out: Optional[Path] = None, bootstrap: int = 1000, seed: int = 0) -> Path:
    """Write ``report.md`` and its figures for a sweep directory.

    Parameters
    ----------
    directory
        A directory written by ``chairnav bench``.
    out
        The report folder (default ``directory/report``).
    bootstrap
        Bootstrap resamples for the 95 % CIs (over worlds).
    seed
        Seeds the bootstrap.

    Returns
    -------
    Path
        The Markdown file.

    Raises
    ------
    BenchError
        When `directory` holds no sweep.
    """
    directory = Path(directory)
    manifest = read_manifest(directory)
    if manifest is None:
        raise BenchError(f"{directory}: not a chairnav bench directory (no manifest.json)")
    out = Path(out) if out is not None else directory / "report"
    out.mkdir(parents=True, exist_ok=True)
    rows = load_results(directory)
    errors = [r for r in rows if r["status"] == "error"]
    ok = [r for r in rows if r["status"] != "error"]
    sweep = manifest["sweep"]
    expected = 0
    n_worlds, n_seeds = len(sweep["worlds"]), len(sweep["seeds"])
    for planner in sweep["planners"]:
        sizes = [len(v) for k, v in sweep["params"].items()
                 if k.rsplit(".", 1)[0] in (planner, "navigator", "sensor")]
        expected += n_worlds * n_seeds * int(np.prod(sizes) if sizes else 1)

    md: List[str] = [f"# Bench report: {', '.join(sweep['suites'])}", ""]
    md.append(
        f"Sweep `{manifest['sweep_id']}`: {n_worlds} worlds x {n_seeds} seeds x planners "
        f"{', '.join(sweep['planners'])}"
        + (f" x parameters {', '.join(f'{k} in {v}' for k, v in sweep['params'].items())}"
           if sweep["params"] else "")
        + f". {len(rows)} of {expected} runs stored"
        + (f", {len(errors)} raised" if errors else "")
        + (" (the sweep is not finished)" if len(rows) < expected else "")
        + "."
    )
    md += ["", f"Rates with 95 % confidence intervals: bootstrap over worlds, {bootstrap} resamples, "
           f"seed {seed}. Runs that raised are left out of the rates.", ""]

    labels = sorted({group_label(r) for r in ok})
    header = ["planner", "runs", "worlds"] + [name for name, _ in RATES]
    table = rate_table(ok, ["label"], bootstrap, seed)
    md += ["## Per planner", ""]
    md += _table(header, [[e["label"], e["runs"], e["worlds"]] + [_pct(e[n]) for n, _ in RATES]
                          for e in table])
    families = sorted({r["family"] for r in ok})
    if len(families) > 1:
        md += ["", "## Per world family", ""]
        fam = rate_table(ok, ["family", "label"], bootstrap, seed)
        md += _table(["family"] + header,
                     [[e["family"], e["label"], e["runs"], e["worlds"]] + [_pct(e[n]) for n, _ in RATES]
                      for e in fam])

    reached = [r for r in ok if r["status"] == "reached"]
    present = [(k, t) for k, t in BOX_METRICS if any(r.get(k) is not None for r in reached)]
    if reached and present:
        _boxplots(reached, labels, present, out / "metrics.png")
        md += ["", "## Metrics of the reached runs", "", "![metrics](metrics.png)", ""]
        lines = []
        for lab in labels:
            g = [r for r in reached if group_label(r) == lab]
            cells = []
            for k, _ in present:
                vals = np.array([r[k] for r in g if r.get(k) is not None], dtype=float)
                cells.append(f"{np.median(vals):.3g}" if len(vals) else "–")
            lines.append([lab, len(g)] + cells)
        md += ["Medians:", ""] + _table(["planner", "reached"] + [k for k, _ in present], lines)

    swept = [p for p in sweep["planners"]
             if len({group_label(r) for r in ok if r["planner"] == p}) > 1]
    if swept:
        key = "discomfort" if any(r.get("discomfort") is not None for r in ok) else "sum_abs_dw"
        md += ["", f"## Parameter sweep: success against {key}", ""]
        for p in swept:
            labs = sorted({group_label(r) for r in ok if r["planner"] == p})
            points = []
            for lab in labs:
                g = [r for r in ok if group_label(r) == lab]
                rate = bootstrap_rate(g, ("reached",), 0)[0]
                vals = [r[key] for r in g if r["status"] == "reached" and r.get(key) is not None]
                points.append((rate, float(np.mean(vals)) if vals else math.nan))
            front = pareto_front(points)
            fig_name = f"pareto-{p}.png"
            _pareto_figure(points, labs, front, key, out / fig_name)
            md += [f"### {p}", "", f"![Pareto front]({fig_name})", ""]
            md += _table(["setting", "success", f"mean {key}", "on the front"],
                         [[labs[i], f"{100 * points[i][0]:.0f} %", f"{points[i][1]:.3g}",
                           "yes" if i in front else ""] for i in range(len(labs))])
            md.append("")

    if errors:
        md += ["", "## Runs that raised", ""]
        md += _table(["key", "error"], [[f"`{r['key']}`", r["error"]] for r in errors[:50]])
        if len(errors) > 50:
            md.append(f"... and {len(errors) - 50} more")
    path = out / "report.md"
    path.write_text("\n".join(md) + "\n")
    return path
