"""The store of a ``chairnav bench`` sweep: ``DIR/manifest.json`` and
``DIR/results/part-*.parquet``, and the error every bad input of a sweep raises.

Its own module so that the sweep (bench.py) and the report (bench_report.py) both read it
without importing each other.
"""

from __future__ import annotations

import contextlib
import json
import os
import time
import uuid
from pathlib import Path
from typing import Any, Dict, List, Mapping, Optional, Sequence

__all__ = [
    "FORMAT",
    "KEY_COLUMNS",
    "RESULT_COLUMNS",
    "TIMING_COLUMNS",
    "BenchError",
    "load_results",
    "read_manifest",
    "stored_keys",
    "write_part",
]

#: Version of the manifest and row layout; a directory written by another layout is refused.
FORMAT = "chairnav-bench/1"
#: Row columns besides the metrics. Metrics are stored as float64 columns under their own names.
KEY_COLUMNS = ("key", "world", "family", "planner", "seed", "params")
RESULT_COLUMNS = ("status", "reason", "error", "wall_time")
#: Columns that measure the machine, not the run: they differ between engines and repeats.
TIMING_COLUMNS = ("wall_time", "compute_time_mean", "compute_time_max")


class BenchError(ValueError):
    """Bad input to a sweep (unknown suite, planner, parameter, value; a foreign output dir).

    The message is one line, printed as ``chairnav: <message>`` with exit code 2.
    """


def _pa():
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ModuleNotFoundError:
        raise BenchError("chairnav bench needs pyarrow (pip install pyarrow)") from None
    return pa, pq


def _results_dir(out: Path) -> Path:
    return out / "results"


def _write_atomic(path: Path, data: bytes) -> None:
    tmp = path.with_name(f".{path.name}.{uuid.uuid4().hex}.tmp")
    with open(tmp, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def write_part(out: Path, rows: Sequence[Mapping[str, Any]]) -> Path:
    """Append rows to the store as one new Parquet part file (temporary name, then rename, so a
    reader never sees half a file). Returns its path."""
    pa, pq = _pa()
    res = _results_dir(out)
    res.mkdir(parents=True, exist_ok=True)
    columns: List[str] = []
    for r in rows:
        for c in r:
            if c not in columns:
                columns.append(c)
    arrays = {}
    for c in columns:
        values = [r.get(c) for r in rows]
        if c == "seed":
            arrays[c] = pa.array(values, type=pa.uint64())
        elif c in KEY_COLUMNS or c in ("status", "reason", "error"):
            arrays[c] = pa.array(values, type=pa.string())
        else:
            arrays[c] = pa.array(values, type=pa.float64())
    table = pa.table(arrays)
    final = res / f"part-{time.time_ns():020d}-{uuid.uuid4().hex[:8]}.parquet"
    tmp = res / f".{final.name}.tmp"
    pq.write_table(table, tmp)
    with open(tmp, "rb+") as f:
        os.fsync(f.fileno())
    os.replace(tmp, final)
    return final


def _part_files(out: Path) -> List[Path]:
    # Dot-files are temporaries of a writer that was killed: never results.
    return sorted(p for p in _results_dir(out).glob("part-*.parquet"))


def load_results(out: Path) -> List[Dict[str, Any]]:
    """Every stored row of a sweep directory, in part-file order (a missing column is None)."""
    _, pq = _pa()
    rows: List[Dict[str, Any]] = []
    for p in _part_files(Path(out)):
        rows.extend(pq.read_table(p, use_threads=False).to_pylist())
    columns: List[str] = []
    for r in rows:
        for c in r:
            if c not in columns:
                columns.append(c)
    return [{c: r.get(c) for c in columns} for r in rows]


def stored_keys(out: Path) -> set:
    """Keys already in the store (only the key column is read)."""
    _, pq = _pa()
    keys: set = set()
    for p in _part_files(Path(out)):
        keys.update(pq.read_table(p, columns=["key"], use_threads=False).column("key").to_pylist())
    return keys


def _clean_temporaries(out: Path) -> None:
    for p in _results_dir(out).glob(".part-*.tmp"):
        with contextlib.suppress(OSError):
            p.unlink()


def read_manifest(out: Path) -> Optional[Dict[str, Any]]:
    """The manifest of a sweep directory, or None when it has none."""
    path = Path(out) / "manifest.json"
    if not path.is_file():
        return None
    try:
        return json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as e:
        raise BenchError(f"{path}: not a chairnav bench manifest ({e})") from None
