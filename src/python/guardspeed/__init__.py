"""guardspeed: how many guards a floor plan needs, and how fast they must move, to keep an intruder
in sight; every plan proved.

    >>> import guardspeed
    >>> report = guardspeed.solve("examples/office.wkt")
    >>> report["guards_total"], report["speed_ratio"]

Each call returns the JSON report (docs/report.schema.json) as plain dicts and lists. The
functions are plain Python functions, so they pickle: ``concurrent.futures.ProcessPoolExecutor``,
``multiprocessing`` and Dask (``client.submit(guardspeed.solve, path)``) can run them in worker
processes. The GIL is released while a plan is solved, and Ctrl-C stops a run within a tenth of a
second. Bad input and options raise ``ValueError``; ``time_limit`` raises ``TimeoutError``.
"""
from __future__ import annotations

import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

from . import _guardspeed

__version__: str = _guardspeed.__version__
__all__ = ["solve", "solve_plans", "solve_polygon", "__version__"]

Point = Tuple[float, float]


def solve(path: Union[str, "os.PathLike[str]"], evader_speed: float = 1.0, merge: str = "optimal",
          max_speed_ratio: Optional[float] = None, partition_rule: str = "hybrid", verify: bool = True,
          format: Optional[str] = None, plan: str = "auto", time_limit: Optional[float] = None,
          threads: Optional[int] = None, units: str = "", crs: str = "", layer: str = "", feature: str = "",
          name_field: str = "") -> Dict[str, Any]:
    """Plans and proves the floor plan in ``path`` and returns its report as a dict.

    path: a .pol, .poly, .wkt, .geojson/.json, .csv or .graphml[.xz] file, or through GDAL a .gpkg,
        .shp, .fgb, .kml, .gml or .dxf (``format`` overrides the extension: pol, poly, wkt, geojson,
        csv, graphml, gdal). A file of many plans needs ``feature`` (or :func:`solve_plans`).
    evader_speed: the intruder's top speed V_e (> 0).
    merge: optimal (default), greedy, exhaustive or none, as ``guardspeed solve --merge``.
    max_speed_ratio: a cap on every guard's proved V_g*/V_e; 0 gives an all-static plan.
    partition_rule: hybrid (default), fewest-arcs, leaf-rooted, orthogonal or best.
    verify: prove every plan (default); False gives the paper's unchecked speeds.
    plan: auto, cells, cover (the static cover, the art gallery problem) or fewest.
    time_limit: seconds; the run then raises TimeoutError (default: no limit).
    threads: worker threads (default: one per core, at most 8); give 1 in a pool of processes.
    units: the plan's length unit (m, cm, mm, km, ft, in), a label in the report (``input.units``).
    crs: the plan's coordinate reference system, "EPSG:<code>" (``input.crs``); nothing is reprojected.
    layer, feature, name_field: the GIS layer (a DXF drawing's layer), one plan of a file of many by
        name, the property naming plans; as ``guardspeed solve --layer/--feature/--name-field``.
    """
    return _guardspeed.solve(os.fspath(path), evader_speed, merge, max_speed_ratio, partition_rule, verify, format,
                             plan, time_limit, threads, units, crs, layer, feature, name_field, False)


def solve_plans(path: Union[str, "os.PathLike[str]"], evader_speed: float = 1.0, merge: str = "optimal",
                max_speed_ratio: Optional[float] = None, partition_rule: str = "hybrid", verify: bool = True,
                format: Optional[str] = None, plan: str = "auto", time_limit: Optional[float] = None,
                threads: Optional[int] = None, units: str = "", crs: str = "", layer: str = "", feature: str = "",
                name_field: str = "") -> List[Dict[str, Any]]:
    """Plans and proves every plan in ``path`` (a layer of buildings, a FeatureCollection, a
    MULTIPOLYGON's parts, a drawing's outlines; a file of one plan gives one) and returns their
    reports in the file's order, each with ``input.plan``, its name. Arguments as :func:`solve`.
    """
    return _guardspeed.solve(os.fspath(path), evader_speed, merge, max_speed_ratio, partition_rule, verify, format,
                             plan, time_limit, threads, units, crs, layer, feature, name_field, True)


def solve_polygon(points: Sequence[Point], evader_speed: float = 1.0, merge: str = "optimal",
                  max_speed_ratio: Optional[float] = None, partition_rule: str = "hybrid", verify: bool = True,
                  holes: Sequence[Sequence[Point]] = (), plan: str = "auto", time_limit: Optional[float] = None,
                  threads: Optional[int] = None, units: str = "", crs: str = "") -> Dict[str, Any]:
    """Plans and proves the polygon with vertices ``points`` ([(x, y), ...], either orientation, each
    double taken exactly) and holes ``holes`` ([[(x, y), ...], ...]); returns the report as a dict.
    The other arguments are those of :func:`solve`.
    """
    return _guardspeed.solve_polygon([tuple(p) for p in points], evader_speed, merge, max_speed_ratio,
                                     partition_rule, verify, [[tuple(p) for p in h] for h in holes], plan,
                                     time_limit, threads, units, crs)
