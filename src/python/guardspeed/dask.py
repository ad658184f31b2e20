"""Many floor plans on a Dask cluster, gathered as ``guardspeed batch`` gathers them.

    >>> import distributed, guardspeed.dask
    >>> client = distributed.Client()                       # or a LocalCluster, or a real cluster
    >>> rows = guardspeed.dask.solve_many("plans/", client, out="reports", max_speed_ratio=0.5)
    >>> [r["exit_code"] for r in rows]                      # 0 proved, 1 bad input, 2 not proved, 4 time limit

One task per file, one solver thread per task (the cluster's workers fill the cores). A plan that
fails is a row with its exit code and one-line error, not a stop. A file of many plans (a
FeatureCollection, a GIS layer of buildings, a MULTIPOLYGON's parts) gives a row per plan,
``FILE#NAME`` as batch names them, each with its own verdict and report, the file's time shared.
With ``out`` each report is written to ``out/<name>.json`` (a plan of many to ``out/<name>#<plan>.json``)
and the rows to ``out/summary.csv`` in batch's columns, each file written whole (a temporary file
renamed into place).
"""
from __future__ import annotations

import csv
import functools
import json
import os
import tempfile
import time
from typing import Any, Dict, Iterable, List, Optional, Sequence, Union

from . import solve, solve_plans

__all__ = ["plans_in", "solve_row", "solve_rows", "solve_many", "write_summary"]

#: The extensions ``batch`` and :func:`plans_in` take as floor plans.
PLAN_EXTENSIONS = (".pol", ".poly", ".wkt", ".geojson", ".json", ".csv", ".graphml", ".xz")

#: ``guardspeed batch``'s summary.csv columns, in order.
SUMMARY_COLUMNS = ["file", "report", "exit_code", "error", "n", "guards", "partition_guards", "speed_ratio",
                   "guard_speed", "pieces", "cells", "proved", "failed", "unproved", "handover", "ms"]

PathLike = Union[str, "os.PathLike[str]"]


def plans_in(plans: Union[PathLike, Iterable[PathLike]]) -> List[str]:
    """The floor plans of a folder (its files with a plan's extension, sorted), or the given list."""
    if isinstance(plans, (str, os.PathLike)) and os.path.isdir(plans):
        folder = os.fspath(plans)
        return sorted(os.path.join(folder, f) for f in os.listdir(folder)
                      if f.endswith(PLAN_EXTENSIONS) and os.path.isfile(os.path.join(folder, f)))
    if isinstance(plans, (str, os.PathLike)):
        return [os.fspath(plans)]
    return [os.fspath(p) for p in plans]


def _proved(report: Dict[str, Any]) -> bool:
    v = report["verification"]
    return v["failed"] == 0 and v["unproved"] == 0 and v["skipped"] == 0 and v["handover"] == "proved"


def _line(e: BaseException, otherwise: str) -> str:
    return (str(e).splitlines() or [otherwise])[0]


def _failure(e: BaseException) -> Dict[str, Any]:
    """The exit code and error line of a failed solve, as the command line gives them."""
    if isinstance(e, ValueError):  # the error line as the command line prints it, so the rows match batch's
        return {"exit_code": 1, "error": "guardspeed: error: " + _line(e, "bad input")}
    if isinstance(e, TimeoutError):
        return {"exit_code": 4, "error": "guardspeed: error: " + _line(e, "time limit")}
    if isinstance(e, MemoryError):
        return {"exit_code": 3, "error": "guardspeed: error: out of memory"}
    # an internal error is a row too, as in batch
    return {"exit_code": 3, "error": "guardspeed: internal error: " + _line(e, type(e).__name__)}


def _one_thread(options: Optional[Dict[str, Any]]) -> Dict[str, Any]:
    """A task's options: one solver thread unless said (the cluster's workers fill the cores)."""
    options = dict(options or {})
    options.setdefault("threads", 1)
    return options


def _solved(file: str, report: Dict[str, Any]) -> Dict[str, Any]:
    """The row of a plan that was solved: exit code 0 proved, 2 not."""
    return {"file": file, "exit_code": 0 if _proved(report) else 2, "error": "", "report": report}


def _finish(row: Dict[str, Any], report_path: Optional[str], ms: float) -> Dict[str, Any]:
    if report_path is not None and row["report"] is not None:
        # compact: the C encoder (an indent would run the pure-Python one, several times slower)
        _write_whole(report_path, json.dumps(row["report"], separators=(",", ":")) + "\n")
        row["path"] = report_path
    row["ms"] = ms
    return row


def solve_row(path: PathLike, options: Optional[Dict[str, Any]] = None,
              report_path: Optional[str] = None) -> Dict[str, Any]:
    """Solves one plan with one thread and returns its row: ``file``, ``exit_code`` (0 proved, 1 bad
    input or options, 2 not proved, 3 internal error, 4 time limit), ``error`` (one line or ""),
    ``report`` (the report dict, or None) and ``ms``; with ``report_path`` the report is also
    written there, whole (row ``path``). Runs on a worker; never raises for a bad plan."""
    start, path, options = time.monotonic(), os.fspath(path), _one_thread(options)
    try:
        row = _solved(path, solve(path, **options))
    except Exception as e:  # noqa: BLE001 -- every failure is a row
        row = dict(_failure(e), file=path, report=None)
    return _finish(row, report_path, (time.monotonic() - start) * 1000)


def solve_rows(path: PathLike, options: Optional[Dict[str, Any]] = None,
               report_path: Optional[str] = None) -> List[Dict[str, Any]]:
    """Solves every plan of one file with one thread: for a file of one plan ``[solve_row(...)]``'s
    row; for a file of many, a row per plan in the file's order, ``file`` ``FILE#NAME`` (its
    ``input.plan``), its own exit code and report (written to ``report_path`` with ``#NAME`` before
    its extension), the file's time shared. A file that cannot be read is one row with the error.
    Runs on a worker; never raises for a bad plan."""
    start, path, options = time.monotonic(), os.fspath(path), _one_thread(options)
    try:
        reports = solve_plans(path, **options)
    except Exception as e:  # noqa: BLE001 -- every failure is a row
        return [_finish(dict(_failure(e), file=path, report=None), report_path, (time.monotonic() - start) * 1000)]
    ms = (time.monotonic() - start) * 1000 / max(1, len(reports))
    if len(reports) == 1 and not reports[0]["input"].get("plan"):
        return [_finish(_solved(path, reports[0]), report_path, ms)]
    rows = []
    for r in reports:
        name = r["input"]["plan"]
        where = None
        if report_path is not None:
            stem, ext = os.path.splitext(report_path)
            where = stem + "#" + name + ext
        rows.append(_finish(_solved(path + "#" + name, r), where, ms))
    return rows


def solve_many(plans: Union[PathLike, Iterable[PathLike]], client: Any = None, out: Optional[PathLike] = None,
               **options: Any) -> List[Dict[str, Any]]:
    """Solves every plan (a folder or a list of paths) on the Dask ``client`` (default: the current
    one, ``distributed.get_client()``), one task per file, and returns the rows of
    :func:`solve_rows` in the order of the files (a file of many plans a row per plan).
    ``options`` are :func:`guardspeed.solve`'s (``threads`` defaults to 1). With ``out`` the
    reports and summary.csv are written there."""
    files = plans_in(plans)
    if client is None:
        from distributed import get_client
        client = get_client()
    if out is not None:
        os.makedirs(out, exist_ok=True)
    # Each report is written by the worker that made it (as batch's workers do); names as batch's.
    paths: List[Optional[str]] = [None] * len(files)
    if out is not None:
        names: Dict[str, int] = {}
        for i, f in enumerate(files):
            stem = os.path.basename(f)
            for ext in PLAN_EXTENSIONS:
                if stem.endswith(ext) and len(stem) > len(ext):
                    stem = stem[: -len(ext)]
            k = names.get(stem, 0)
            names[stem] = k + 1
            paths[i] = os.path.join(os.path.abspath(os.fspath(out)), (stem if k == 0 else "%s-%d" % (stem, k + 1)) + ".json")
    task = functools.partial(solve_rows, options=options)
    # Largest files first (a plan's cost grows with its size), so no big plan starts last and
    # leaves the other workers idle; the rows keep the plans' order.
    def size(f: str) -> int:
        try:
            return os.path.getsize(f)
        except OSError:
            return 0
    order = sorted(range(len(files)), key=lambda i: (-size(files[i]), i))
    futures: List[Any] = [None] * len(files)
    for rank, i in enumerate(order):
        futures[i] = client.submit(task, files[i], report_path=paths[i], pure=False, priority=len(files) - rank)
    rows = [row for rows_of_file in client.gather(futures) for row in rows_of_file]
    if out is not None:
        write_summary(rows, os.path.join(os.fspath(out), "summary.csv"))
    return rows


def _write_whole(path: str, text: str) -> None:
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".guardspeed-", dir=folder)
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_summary(rows: Sequence[Dict[str, Any]], path: PathLike) -> None:
    """Writes ``rows`` as ``guardspeed batch``'s summary.csv (same columns), whole."""
    import io
    text = io.StringIO()
    w = csv.writer(text, lineterminator="\n")
    w.writerow(SUMMARY_COLUMNS)
    for row in rows:
        r = row["report"]
        fields = [row["file"], row.get("path", "") if r is not None else "", row["exit_code"], row["error"]]
        if r is None:
            fields += [""] * 11
        else:
            v = r["verification"]
            fields += [r["input"]["n"], r["guards_total"], r["partition_guards_total"], repr(r["speed_ratio"]),
                       repr(r["guard_speed"]), len(r["pieces"]), len(r.get("cells", [])), v["proved"], v["failed"],
                       v["unproved"], v["handover"] if isinstance(v["handover"], str) else ""]
        fields.append("%.0f" % row["ms"])
        w.writerow(fields)
    _write_whole(os.fspath(path), text.getvalue())
