"""A sweep's results: one part file a finished run, and the table made from the parts.

Every finished run is written at once as ``OUT.parts/KEY.json`` (one row, JSON; a temporary
file then a rename, so a part is whole or absent).  The table ``OUT`` (Parquet through
pyarrow, or CSV) is made from the parts when the sweep ends and when it is interrupted; a
restarted sweep reads the parts and skips their keys.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from petriplan.errors import InputError, OptionalDependencyError
from petriplan.files import atomic_path, read_text, write_text

__all__ = [
    "parts_dir",
    "read_parts",
    "read_table",
    "require_parquet",
    "table_columns",
    "write_part",
    "write_table",
]


def parts_dir(out: str | os.PathLike[str]) -> Path:
    """The folder of the part files of the table ``out``: ``OUT.parts``."""
    return Path(f"{os.fspath(out)}.parts")


def write_part(parts: Path, row: dict[str, Any]) -> None:
    """Write one finished run's row as ``parts/KEY.json`` (atomically)."""
    parts.mkdir(parents=True, exist_ok=True)
    write_text(parts / f"{row['key']}.json", json.dumps(row, sort_keys=True) + "\n")


def read_parts(parts: Path) -> dict[str, dict[str, Any]]:
    """The rows of every part file in ``parts`` (key -> row); none when it does not exist.

    A file that does not hold a row (not one of ours) is skipped: its run runs again."""
    rows: dict[str, dict[str, Any]] = {}
    if not parts.is_dir():
        return rows
    for path in sorted(parts.glob("*.json")):
        try:
            row = json.loads(read_text(path))
        except (InputError, ValueError):
            continue
        if isinstance(row, dict) and row.get("key") == path.stem:
            rows[path.stem] = row
    return rows


def table_columns(rows: Iterable[dict[str, Any]], first: Sequence[str] = ()) -> list[str]:
    """The columns of ``rows``: ``first``, then the others in the order they appear."""
    cols = list(first)
    seen = set(cols)
    for row in rows:
        for name in row:
            if name not in seen:
                seen.add(name)
                cols.append(name)
    return cols


def require_parquet() -> None:
    """Raise :class:`OptionalDependencyError` when pyarrow is missing."""
    try:
        import pyarrow  # noqa: F401 - only whether it imports
    except ImportError:
        raise OptionalDependencyError("pyarrow", "Parquet results", extra="cluster") from None


def _cell(v: Any) -> Any:
    """A value as a CSV cell: lists as JSON, None as empty."""
    if v is None:
        return ""
    if isinstance(v, list | tuple | dict):
        return json.dumps(v)
    return v


def write_table(
    out: str | os.PathLike[str],
    rows: Sequence[dict[str, Any]],
    columns: Sequence[str],
    *,
    as_csv: bool = False,
) -> None:
    """Write the results table atomically: Parquet (pyarrow), or CSV with ``as_csv``."""
    if as_csv:
        buf = io.StringIO()
        writer = csv.DictWriter(buf, fieldnames=list(columns), lineterminator="\n")
        writer.writeheader()
        for row in rows:
            writer.writerow({c: _cell(row.get(c)) for c in columns})
        write_text(out, buf.getvalue())
        return
    require_parquet()
    import pyarrow as pa
    import pyarrow.parquet as pq

    data = {c: [row.get(c) for row in rows] for c in columns}
    table = pa.table({c: _array(pa, c, v) for c, v in data.items()})
    with atomic_path(out) as tmp:
        pq.write_table(table, tmp)


def _array(pa: Any, name: str, values: list[Any]) -> Any:
    """One column as a pyarrow array (whole numbers and floats mixed become floats)."""
    nums = [v for v in values if v is not None]
    numeric = all(isinstance(v, int | float) and not isinstance(v, bool) for v in nums)
    if nums and numeric and any(isinstance(v, float) for v in nums):
        return pa.array([None if v is None else float(v) for v in values], pa.float64())
    try:
        return pa.array(values)
    except (pa.ArrowInvalid, pa.ArrowTypeError):
        return pa.array([None if v is None else json.dumps(v) for v in values], pa.string())


def _parse_cell(text: str) -> Any:
    if text == "":
        return None
    if text in ("True", "False"):
        return text == "True"
    for kind in (int, float):
        try:
            v = kind(text)
        except ValueError:
            continue
        return v if kind is int or math.isfinite(v) else None
    if text[:1] == "[":
        try:
            return json.loads(text)
        except ValueError:
            return text
    return text


def read_table(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """The rows of a results table (``.parquet``, or CSV for ``.csv``).

    Raises
    ------
    InputError
        For a file that cannot be read or is no results table (no ``status`` column).
    """
    source = os.fspath(path)
    if source.lower().endswith(".csv"):
        rows = [
            {k: _parse_cell(v) for k, v in r.items()}
            for r in csv.DictReader(io.StringIO(read_text(path)))
        ]
    else:
        require_parquet()
        import pyarrow as pa
        import pyarrow.parquet as pq

        try:
            rows = pq.read_table(source).to_pylist()
        except (OSError, pa.ArrowException) as exc:
            raise InputError(f"not a readable Parquet table: {exc}", source=source) from None
    if rows and "status" not in rows[0]:
        raise InputError(
            "no 'status' column: not a results table of petriplan sweep", source=source
        )
    return rows
