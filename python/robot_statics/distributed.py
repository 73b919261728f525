"""robot_statics on Dask: batched calls over dask arrays, and design studies fanned over a
cluster.

Everything here is lazy or distributed glue around the same engine: each block of a dask
array is answered by the robot's own batched method, in whichever worker process holds it.
A robot travels to the workers by pickling (what it was made from, not a file), so the same
script runs on a laptop's ``LocalCluster`` and on a cluster's scheduler.

Install with the extra: ``pip install "robot-statics[dask]"``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

import numpy as np

try:
    import dask
    import dask.array as da
except ImportError as e:  # pragma: no cover - the message is the point
    raise ImportError(
        "robot_statics.distributed needs Dask: pip install \"robot-statics[dask]\" (dask[distributed])"
    ) from e

from ._robot_statics import Robot, StaticsError

__all__ = [
    "MEASURES",
    "area",
    "capacity",
    "design_study",
    "fk",
    "gravity_torques",
    "inscribed_radius",
    "jacobian",
    "payload_capacity",
    "torques",
    "volume",
    "wrench",
]


def _configurations(arm: Robot, q: Any) -> da.Array:
    """q as an (N, dof) dask array whose chunks split rows only."""
    q = da.asarray(q, dtype=np.float64)
    if q.ndim != 2 or q.shape[1] != arm.dof:
        raise StaticsError(
            f"q: {arm.name} has {arm.dof} joints, so q is a dask array of shape (N, {arm.dof}); "
            f"its shape is {q.shape}"
        )
    if len(q.chunks[1]) != 1:
        q = q.rechunk({1: -1})
    return q


def _per_row(q: da.Array, value: Any, what: str, width: int) -> da.Array | np.ndarray:
    """A second input: one row for all (kept as numpy), or one per configuration, chunked
    as q's rows are."""
    if not isinstance(value, da.Array):
        value = np.asarray(value, dtype=np.float64)
        if value.ndim == 1:
            return value
        value = da.from_array(value, chunks=(q.chunks[0], -1))
    if value.ndim != 2 or value.shape[0] != q.shape[0] or value.shape[1] != width:
        raise StaticsError(
            f"{what}: ({width},) for every row or ({q.shape[0]}, {width}), one per configuration; "
            f"its shape is {value.shape}"
        )
    return value.astype(np.float64).rechunk((q.chunks[0], -1))


def _rows(
    arm: Robot,
    method: str,
    q: Any,
    trailing: tuple[int, ...],
    second: tuple[Any, str, int] | None = None,
    **kwargs: Any,
) -> da.Array:
    """``arm.<method>`` on each block of rows: a dask array (N, *trailing), not computed."""
    q = _configurations(arm, q)
    chunks = (q.chunks[0], *((t,) for t in trailing))
    drop = [] if trailing else [1]
    new_axis = list(range(2, 1 + len(trailing))) if len(trailing) > 1 else None
    args = [q]
    if second is not None:
        other = _per_row(q, *second)
        if isinstance(other, da.Array):
            args.append(other)
        else:
            kwargs = {**kwargs, "_fixed": other}
    out = da.map_blocks(
        _call,
        *args,
        arm=arm,
        method=method,
        kwargs=kwargs,
        dtype=np.float64,
        chunks=chunks,
        drop_axis=drop,
        new_axis=new_axis,
        meta=np.empty((0,) * (1 + len(trailing)), dtype=np.float64),
    )
    return out


def _call(q: np.ndarray, *rest: np.ndarray, arm: Robot, method: str, kwargs: dict) -> np.ndarray:
    kwargs = dict(kwargs)
    fixed = kwargs.pop("_fixed", None)
    extra = rest[0] if rest else fixed
    q = np.ascontiguousarray(q)
    if q.shape[0] == 0:
        return np.empty((0, *_TRAILING[method](arm)), dtype=np.float64)
    f = getattr(arm, method)
    return np.asarray(f(q, extra, **kwargs) if extra is not None else f(q, **kwargs))


_TRAILING: dict[str, Callable[[Robot], tuple[int, ...]]] = {
    "torques": lambda arm: (arm.dof,),
    "gravity_torques": lambda arm: (arm.dof,),
    "jacobian": lambda arm: (len(arm.components), arm.dof),
    "fk": lambda arm: (4, 4),
    "wrench": lambda arm: (len(arm.components),),
}


def torques(arm: Robot, q: Any, wrench: Any = None, **kwargs: Any) -> da.Array:
    """``arm.torques`` over a dask array of configurations (N, dof): a dask array (N, dof).
    ``wrench`` is one wrench for every row, or an (N, m) array (numpy or dask)."""
    m = len(arm.components)
    second = None if wrench is None else (wrench, "wrench", m)
    return _rows(arm, "torques", q, (arm.dof,), second, **kwargs)


def gravity_torques(arm: Robot, q: Any, **kwargs: Any) -> da.Array:
    """``arm.gravity_torques`` over a dask array (N, dof): a dask array (N, dof)."""
    return _rows(arm, "gravity_torques", q, (arm.dof,), **kwargs)


def jacobian(arm: Robot, q: Any, **kwargs: Any) -> da.Array:
    """``arm.jacobian`` over a dask array (N, dof): a dask array (N, m, dof)."""
    return _rows(arm, "jacobian", q, (len(arm.components), arm.dof), **kwargs)


def fk(arm: Robot, q: Any, **kwargs: Any) -> da.Array:
    """``arm.fk`` over a dask array (N, dof): a dask array (N, 4, 4)."""
    return _rows(arm, "fk", q, (4, 4), **kwargs)


def wrench(arm: Robot, q: Any, tau: Any, **kwargs: Any) -> da.Array:
    """``arm.wrench`` over a dask array (N, dof) and efforts (dof,) or (N, dof): (N, m)."""
    return _rows(arm, "wrench", q, (len(arm.components),), (tau, "tau", arm.dof), **kwargs)


def capacity(arm: Robot, q: Any, direction: Any, **kwargs: Any) -> tuple[da.Array, da.Array]:
    """``arm.capacity`` over a dask array (N, dof): the capacities (N,) and the limiting
    joints (N,) (1-based, 0 in a NaN row), two dask arrays from one computation."""
    q = _configurations(arm, q)
    m = len(arm.components)
    other = _per_row(q, direction, "direction", m)
    args = [q] + ([other] if isinstance(other, da.Array) else [])
    fixed = None if isinstance(other, da.Array) else other
    both = da.map_blocks(
        _capacity_block,
        *args,
        arm=arm,
        fixed=fixed,
        kwargs=kwargs,
        dtype=np.float64,
        chunks=(q.chunks[0], (2,)),
        meta=np.empty((0, 0), dtype=np.float64),
    )
    return both[:, 0], both[:, 1].astype(np.int64)


def _capacity_block(q: np.ndarray, *rest: np.ndarray, arm: Robot, fixed: Any, kwargs: dict) -> np.ndarray:
    d = rest[0] if rest else fixed
    if q.shape[0] == 0:
        return np.empty((0, 2))
    c, j = arm.capacity(np.ascontiguousarray(q), d, **kwargs)
    return np.column_stack([c, j.astype(np.float64)])


def _polytope_measure(name: str) -> Callable[..., da.Array]:
    def measure(arm: Robot, q: Any, components: Sequence[str] | None = None, **kwargs: Any) -> da.Array:
        q = _configurations(arm, q)
        return da.map_blocks(
            _polytope_block,
            q,
            arm=arm,
            measure=name,
            components=components,
            kwargs=kwargs,
            dtype=np.float64,
            chunks=(q.chunks[0],),
            drop_axis=[1],
            meta=np.empty((0,), dtype=np.float64),
        )

    measure.__name__ = name
    measure.__qualname__ = name
    measure.__doc__ = (
        f"The force polytope's {name.replace('_', ' ')} at each row of a dask array (N, dof): "
        f"a dask array (N,), NaN where the polytope has none (see ``Robot.force_polytope``)."
    )
    return measure


def _polytope_block(q: np.ndarray, arm: Robot, measure: str, components: Any, kwargs: dict) -> np.ndarray:
    return polytope_values(arm, np.ascontiguousarray(q), measure, components, **kwargs)


def polytope_values(arm: Robot, q: np.ndarray, name: str, components: Any = None, **kwargs: Any) -> np.ndarray:
    """One of the force polytope's scalars for each row of q (numpy), NaN where it has none."""
    if q.shape[0] == 0:
        return np.empty((0,))
    polytopes = arm.force_polytope(q, components, **kwargs)
    if not isinstance(polytopes, list):
        polytopes = [polytopes]
    values = (getattr(p, name) for p in polytopes)
    return np.array([math.nan if v is None else v for v in values], dtype=np.float64)


inscribed_radius = _polytope_measure("inscribed_radius")
volume = _polytope_measure("volume")
area = _polytope_measure("area")


def _upward(arm: Robot) -> np.ndarray:
    """The unit wrench that holds a weight up: a force against gravity, in task components."""
    g = np.asarray(arm.gravity, dtype=np.float64)
    norm = float(np.linalg.norm(g))
    if norm == 0.0:
        raise StaticsError(f"{arm.name} has no gravity: a payload capacity needs its direction")
    up = -g / norm
    axes = {"fx": 0, "fy": 1, "fz": 2}
    d = np.array([up[axes[c]] if c in axes else 0.0 for c in arm.components])
    if np.linalg.norm(d) < 1e-12:
        raise StaticsError(
            f"{arm.name}'s task space ({', '.join(arm.components)}) has no force along gravity: "
            "it cannot hold a weight up"
        )
    return d


def payload_values(arm: Robot, q: np.ndarray, **kwargs: Any) -> np.ndarray:
    """The heaviest object (kg) the tool can hold at each row of q with every joint within its
    effort limits: the capacity against gravity divided by |g|. NaN where gravity alone takes
    a joint past its limit."""
    if q.shape[0] == 0:
        return np.empty((0,))
    d = _upward(arm)
    # The direction is normalised by capacity only where it is forces alone; it is.
    c, _ = arm.capacity(q, d / np.linalg.norm(d), **kwargs)
    return np.atleast_1d(np.asarray(c, dtype=np.float64)) / float(np.linalg.norm(arm.gravity))


def payload_capacity(arm: Robot, q: Any, **kwargs: Any) -> da.Array:
    """:func:`payload_values` over a dask array (N, dof): a dask array (N,) in kg."""
    q = _configurations(arm, q)
    return da.map_blocks(
        lambda block: payload_values(arm, np.ascontiguousarray(block), **kwargs),
        q,
        dtype=np.float64,
        chunks=(q.chunks[0],),
        drop_axis=[1],
        meta=np.empty((0,), dtype=np.float64),
    )


#: The measures ``design_study`` knows by name: each a function (robot, q (n, dof) numpy) ->
#: (n,) values.
MEASURES: dict[str, Callable[[Robot, np.ndarray], np.ndarray]] = {
    "inscribed_radius": lambda arm, q: polytope_values(arm, q, "inscribed_radius"),
    "volume": lambda arm, q: polytope_values(arm, q, "volume"),
    "area": lambda arm, q: polytope_values(arm, q, "area"),
    "payload_capacity": payload_values,
}


def _measures(measures: Iterable[str] | Mapping[str, Callable[..., Any]]) -> dict[str, Any]:
    if isinstance(measures, str):
        measures = [measures]
    if isinstance(measures, Mapping):
        chosen = dict(measures)
    else:
        chosen = {}
        for name in measures:
            if name not in MEASURES:
                raise StaticsError(
                    f"measures: '{name}' is not a measure this module knows ({', '.join(MEASURES)}); "
                    "pass a mapping of names to functions (robot, q) -> values for others"
                )
            chosen[name] = name
    if not chosen:
        raise StaticsError("measures: none given")
    return chosen


def _designs(designs: Mapping[str, Robot] | Iterable[Robot]) -> dict[str, Robot]:
    if isinstance(designs, Mapping):
        named = dict(designs)
    else:
        named = {}
        for arm in designs:
            name = arm.name
            k = 2
            while name in named:
                name, k = f"{arm.name} ({k})", k + 1
            named[name] = arm
    for name, arm in named.items():
        if not isinstance(arm, Robot):
            raise StaticsError(f"designs: '{name}' is a {type(arm).__name__}, not a robot_statics.Robot")
    if not named:
        raise StaticsError("designs: none given")
    return named


def evaluate_chunk(
    design: str, arm: Robot, q: np.ndarray, offset: int, measures: dict[str, Any], errors: str
) -> dict[str, np.ndarray]:
    """The measures of one design on one chunk of configurations (rows offset.. of the
    study): each (n,). A failure names the design and the study's row; with errors="nan"
    the failing rows are NaN instead."""
    out = {}
    for key, f in measures.items():
        func = MEASURES[f] if isinstance(f, str) else f
        try:
            out[key] = _checked(func(arm, q), q.shape[0], key)
        except StaticsError as e:
            if errors != "nan":
                raise StaticsError(_located(design, offset, key, arm, q, func, e)) from None
            out[key] = _row_by_row(arm, q, func, key)
    return out


def _checked(values: Any, n: int, key: str) -> np.ndarray:
    values = np.asarray(values, dtype=np.float64).reshape(-1)
    if values.shape != (n,):
        raise StaticsError(f"measure '{key}' returned {values.shape[0]} values for {n} configurations")
    return values


def _row_by_row(arm: Robot, q: np.ndarray, func: Callable[..., Any], key: str) -> np.ndarray:
    values = np.full(q.shape[0], np.nan)
    for i in range(q.shape[0]):
        try:
            values[i] = _checked(func(arm, q[i : i + 1]), 1, key)[0]
        except StaticsError:
            pass
    return values


def _located(design: str, offset: int, key: str, arm: Robot, q: np.ndarray, func: Any, e: StaticsError) -> str:
    """The error's words with the design and the study's row of the first failing
    configuration (found again row by row: the error path only)."""
    for i in range(q.shape[0]):
        try:
            func(arm, q[i : i + 1])
        except StaticsError as inner:
            return f"design '{design}', row {offset + i}, measure '{key}': {inner}"
    return f"design '{design}', rows {offset}..{offset + q.shape[0] - 1}, measure '{key}': {e}"


def design_study(
    designs: Mapping[str, Robot] | Iterable[Robot],
    configurations: Any,
    measures: Iterable[str] | Mapping[str, Callable[..., Any]],
    client: Any = None,
    *,
    chunk_size: int = 10_000,
    errors: str = "raise",
    summary: bool = False,
    quantiles: Sequence[float] = (0.05, 0.5, 0.95),
    output: str | None = None,
    progress: bool = False,
):
    """Every design's measures at every configuration, fanned over a Dask cluster.

    ``designs``: robots by name (a mapping), or robots (named by ``Robot.name``).
    ``configurations``: (N, dof) radians and metres for every design (a numpy array, sent
    with each task, or a dask array, whose blocks are made in the workers: the way for
    studies too large to send), or a function design -> such an array for designs of
    different joints. ``measures``: names from
    :data:`MEASURES`, or a mapping of names to functions (robot, q) -> (n,) values (they run
    in the workers: module-level functions pickle). ``client``: a ``dask.distributed.Client``;
    None uses the current client if there is one, else runs here, in this process.

    Each task is one design on ``chunk_size`` rows. Returns a pandas DataFrame with one row per
    design and configuration (``design``, ``row``, then the measures), or with ``summary`` one
    row per design (each measure's min, max and ``quantiles``, NaN rows left out); ``output``
    (a ``.parquet`` path) writes that frame there instead (pyarrow needed) and returns the
    path. ``errors="nan"`` makes a failing row NaN and carries on; otherwise the first failure
    raises a ``StaticsError`` naming its design and row. ``progress`` shows Dask's progress bar.
    """
    import pandas as pd

    if errors not in ("raise", "nan"):
        raise StaticsError(f"errors: '{errors}' is neither 'raise' nor 'nan'")
    if not (isinstance(chunk_size, int) and chunk_size > 0):
        raise StaticsError(f"chunk_size: {chunk_size!r} is not a positive whole number of rows")
    named = _designs(designs)
    chosen = _measures(measures)
    if client is None:
        client = _current_client()

    tasks = []  # (design, offset, rows, future or result)
    for name, arm in named.items():
        q = configurations(arm) if callable(configurations) else configurations
        if isinstance(q, da.Array):
            # Made where it is used: each block is computed in the worker that evaluates it
            # (and again, from its recipe, if that worker dies).
            q = _configurations(arm, q).rechunk({0: chunk_size})
            blocks = q.to_delayed().ravel()
            offsets = np.concatenate([[0], np.cumsum(q.chunks[0])[:-1]]).astype(int)
            for offset, rows, block in zip(offsets, q.chunks[0], blocks):
                task = dask.delayed(evaluate_chunk, pure=False)(name, arm, block, int(offset), chosen, errors)
                result = task.compute(scheduler="sync") if client is None else client.compute(task)
                tasks.append((name, int(offset), int(rows), result))
            continue
        q = np.ascontiguousarray(np.asarray(q, dtype=np.float64))
        if q.ndim != 2 or q.shape[1] != arm.dof:
            raise StaticsError(
                f"configurations: design '{name}' ({arm.name}) has {arm.dof} joints, so they are (N, {arm.dof}); "
                f"the array's shape is {q.shape}"
            )
        for offset in range(0, q.shape[0], chunk_size):
            chunk = q[offset : offset + chunk_size]
            if client is None:
                result = evaluate_chunk(name, arm, chunk, offset, chosen, errors)
            else:
                # The chunk goes inside the task, not scattered: a task whose worker dies is
                # run again elsewhere from what the scheduler holds.
                result = client.submit(evaluate_chunk, name, arm, chunk, offset, chosen, errors, pure=False)
            tasks.append((name, offset, chunk.shape[0], result))

    if client is not None:
        futures = [t[3] for t in tasks]
        if progress:
            from dask.distributed import progress as show

            show(futures)
        results = client.gather(futures)
    else:
        results = [t[3] for t in tasks]

    frames = []
    names = list(named)
    for (name, offset, rows, _), values in zip(tasks, results):
        # A categorical column: one small code a row, not a string object a row.
        design = pd.Categorical.from_codes(np.full(rows, names.index(name), dtype=np.int32), categories=names)
        frame = {"design": design, "row": np.arange(offset, offset + rows)}
        frame.update(values)
        frames.append(pd.DataFrame(frame))
    columns = ["design", "row", *chosen]
    table = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=columns)
    table = table[columns]
    if summary:
        table = _summary(table, list(chosen), quantiles, list(named))
    if output is not None:
        if summary:
            table.columns = [f"{m}_{s}" for m, s in table.columns]
        table.to_parquet(output)
        return output
    return table


def _summary(table: Any, measures: list[str], quantiles: Sequence[float], order: list[str]) -> Any:
    import pandas as pd

    stats = {}
    for m in measures:
        grouped = table.groupby("design", sort=False, observed=True)[m]
        stats[(m, "min")] = grouped.min()
        stats[(m, "max")] = grouped.max()
        for p in quantiles:
            stats[(m, f"q{round(100 * p):02d}")] = grouped.quantile(p)
        stats[(m, "nan")] = grouped.apply(lambda s: int(s.isna().sum()))
    out = pd.DataFrame(stats).reindex(order)
    out.columns = pd.MultiIndex.from_tuples(out.columns)
    return out


def _current_client() -> Any:
    try:
        from dask.distributed import default_client

        return default_client()
    except (ImportError, ValueError):
        return None

