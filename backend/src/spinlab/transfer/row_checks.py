"""What a row of an export must hold before it is imported.

An export is as trusted as the place it came from, and the database accepts more than Spinlab
can read back (SQLite stores a string in an INTEGER column; a 7-byte point series is a valid
BLOB), so every row is checked on three levels before any row is written:

1. the column types the database schema declares, read from the migrated target database:
   JSON type per column, NULL only where the column allows it, string lengths, integer ranges,
   finite floats, valid base64 and ISO 8601 date-times;
2. the keys: no primary key or unique value twice, and every foreign key naming a row that an
   earlier line of the file holds (the export writes tables parents first);
3. the storage formats Spinlab relies on when it reads rows back: point series of
   ``8 · n_points`` little-endian float64 bytes, finite and with strictly increasing times, a
   dataset's ``n_points`` the sum of its intervals', an original that matches its sha256, known
   token roles, job kinds and states, and fit results that the API's fit model reads.

A rejected row raises :class:`InvalidRow`; the archive reader adds the line number.
"""

from __future__ import annotations

import base64
import binascii
import hashlib
import math
import re
from collections.abc import Mapping
from datetime import UTC, datetime
from typing import Any, get_args

import numpy as np
from pydantic import ValidationError
from sqlalchemy import Column, Table, UniqueConstraint
from sqlalchemy import types as sqltypes

from spinlab.auth.tokens import Role
from spinlab.schemas.fits import FitResultOut
from spinlab.schemas.jobs import JobKindName, JobStatus

_INTEGER_BITS = {sqltypes.BigInteger: 64, sqltypes.SmallInteger: 16}
_SHA256_HEX = re.compile(r"[0-9a-f]{64}")
_DATASET_FORMATS = frozenset({"csv", "json"})


class InvalidRow(ValueError):
    """A row that does not fit its table; the message names the column and the rule."""


def utc(value: datetime) -> datetime:
    """A date-time in UTC; a naive one (SQLite hands those back) is taken as UTC."""
    return value.replace(tzinfo=UTC) if value.tzinfo is None else value.astimezone(UTC)


def _kind(value: Any) -> str:
    return "null" if value is None else type(value).__name__.replace("dict", "object")


def _integer_bits(column_type: sqltypes.TypeEngine[Any]) -> int:
    for kind, bits in _INTEGER_BITS.items():
        if isinstance(column_type, kind):
            return bits
    return 32


def decode_value(column: Column[Any], value: Any) -> Any:
    """The value to insert for ``value`` (as the export wrote it) in ``column``."""
    name, column_type = column.name, column.type
    if value is None:
        if not column.nullable:
            raise InvalidRow(f"column {name} is null, which the schema does not allow")
        return None
    if isinstance(column_type, sqltypes.LargeBinary):
        if not isinstance(value, str):
            raise InvalidRow(f"column {name} holds {_kind(value)}, not base64 text")
        try:
            return base64.b64decode(value, validate=True)
        except (binascii.Error, ValueError) as exc:
            raise InvalidRow(f"column {name} is not valid base64 ({exc})") from exc
    if isinstance(column_type, sqltypes.DateTime):
        if not isinstance(value, str):
            raise InvalidRow(f"column {name} holds {_kind(value)}, not an ISO 8601 date-time")
        try:
            return utc(datetime.fromisoformat(value))
        except ValueError as exc:
            raise InvalidRow(f"column {name}: {value[:40]!r} is not an ISO 8601 date-time") from exc
    if isinstance(column_type, sqltypes.Boolean):
        if not isinstance(value, bool):
            raise InvalidRow(f"column {name} holds {_kind(value)}, not true or false")
        return value
    if isinstance(column_type, sqltypes.Integer):
        if not isinstance(value, int) or isinstance(value, bool):
            raise InvalidRow(f"column {name} holds {_kind(value)}, not an integer")
        bits = _integer_bits(column_type)
        if not -(2 ** (bits - 1)) <= value < 2 ** (bits - 1):
            raise InvalidRow(f"column {name}: {value} is outside the {bits}-bit integer range")
        return value
    if isinstance(column_type, sqltypes.Float | sqltypes.Numeric):
        if not isinstance(value, int | float) or isinstance(value, bool):
            raise InvalidRow(f"column {name} holds {_kind(value)}, not a number")
        if not math.isfinite(value):
            raise InvalidRow(f"column {name} is {value}, not a finite number")
        return value
    if isinstance(column_type, sqltypes.String):
        if not isinstance(value, str):
            raise InvalidRow(f"column {name} holds {_kind(value)}, not text")
        length = column_type.length
        if length is not None and len(value) > length:
            raise InvalidRow(f"column {name} has {len(value)} characters, at most {length}")
        if "\x00" in value:
            raise InvalidRow(f"column {name} holds a NUL character")
        return value
    if isinstance(column_type, sqltypes.JSON):
        return value
    raise InvalidRow(f"column {name} has a type import does not know ({column_type!r})")


def _series(row: Mapping[str, Any], column: str, n_points: int) -> np.ndarray[Any, Any]:
    blob: bytes = row[column]
    if len(blob) != 8 * n_points:
        raise InvalidRow(
            f"column {column} holds {len(blob)} bytes; {n_points} points of float64 are "
            f"{8 * n_points} bytes"
        )
    values = np.frombuffer(blob, dtype="<f8")
    if not np.isfinite(values).all():
        raise InvalidRow(f"column {column} holds a value that is not finite")
    return values


def _require(condition: bool, message: str) -> None:
    if not condition:
        raise InvalidRow(message)


def _check_dataset(row: Mapping[str, Any]) -> None:
    _require(row["format"] in _DATASET_FORMATS, f"format {row['format']!r} is not csv or json")
    _require(row["n_points"] >= 0, "n_points is negative")
    _require(isinstance(row["ingest_options"], dict), "ingest_options is not an object")
    _require(
        hashlib.sha256(row["original"]).hexdigest() == row["sha256"],
        "the original upload does not match its sha256",
    )


def _check_interval(row: Mapping[str, Any]) -> None:
    n_points = row["n_points"]
    _require(n_points >= 1, "an interval needs at least one point")
    _require(row["position"] >= 0, "position is negative")
    t_s = _series(row, "t_s", n_points)
    _series(row, "omega_rad_s", n_points)
    _require(bool(np.all(np.diff(t_s) > 0)), "the times t_s are not strictly increasing")


def _check_fit(row: Mapping[str, Any]) -> None:
    _require(isinstance(row["options"], dict), "options is not an object")
    try:
        FitResultOut.model_validate(row["result"])
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(part) for part in first.get("loc", ()))
        raise InvalidRow(f"result.{where}: {first.get('msg', 'invalid')}") from exc


def _check_token(row: Mapping[str, Any]) -> None:
    roles = {role.value for role in Role}
    _require(row["role"] in roles, f"role {row['role']!r} is not one of {sorted(roles)}")
    _require(
        bool(_SHA256_HEX.fullmatch(row["token_sha256"])), "token_sha256 is not a sha256 hex digest"
    )
    name = row["name"]
    _require(bool(name) and name == name.strip() and name.isprintable(), "name is not printable")


def _check_job(row: Mapping[str, Any]) -> None:
    kinds, states = get_args(JobKindName), get_args(JobStatus)
    _require(row["kind"] in kinds, f"kind {row['kind']!r} is not one of {list(kinds)}")
    _require(row["status"] in states, f"status {row['status']!r} is not one of {list(states)}")
    _require(isinstance(row["params"], dict), "params is not an object")
    _require(row["result"] is None or isinstance(row["result"], dict), "result is not an object")
    for column in ("progress_done", "progress_total", "attempts"):
        _require(row[column] >= 0, f"{column} is negative")


_TABLE_CHECKS = {
    "datasets": _check_dataset,
    "intervals": _check_interval,
    "fits": _check_fit,
    "api_tokens": _check_token,
    "jobs": _check_job,
}


class RowChecker:
    """Checks the rows of one import, in file order, against the tables of the target."""

    def __init__(self, tables: list[Table]) -> None:
        self._keys: dict[tuple[str, tuple[str, ...]], set[tuple[Any, ...]]] = {}
        self._unique: dict[str, list[tuple[str, ...]]] = {}
        self._references: dict[str, list[tuple[tuple[str, ...], str, tuple[str, ...]]]] = {}
        for table in tables:
            unique = [tuple(c.name for c in table.primary_key.columns)]
            unique += [
                tuple(c.name for c in constraint.columns)
                for constraint in table.constraints
                if isinstance(constraint, UniqueConstraint)
            ]
            unique += [
                tuple(c.name for c in index.columns) for index in table.indexes if index.unique
            ]
            self._unique[table.name] = [u for u in dict.fromkeys(unique) if u]
            self._references[table.name] = [
                (
                    tuple(element.parent.name for element in fk.elements),
                    fk.referred_table.name,
                    tuple(element.column.name for element in fk.elements),
                )
                for fk in table.foreign_key_constraints
            ]
        for refs in self._references.values():
            for _, referred, columns in refs:
                self._unique.setdefault(referred, [])
                if columns not in self._unique[referred]:
                    self._unique[referred].append(columns)
        self._dataset_points: dict[Any, int] = {}
        self._interval_points: dict[Any, int] = {}

    def check(self, table: Table, row: Any) -> dict[str, Any]:
        """The row decoded for insertion; InvalidRow if it does not fit ``table``."""
        if not isinstance(row, dict):
            raise InvalidRow(f"the row of table {table.name} is {_kind(row)}, not an object")
        names = set(table.columns.keys())
        missing, unknown = sorted(names - set(row)), sorted(set(row) - names)
        if missing or unknown:
            parts = [f"missing column(s) {', '.join(missing)}"] if missing else []
            parts += [f"unknown column(s) {', '.join(unknown)}"] if unknown else []
            raise InvalidRow(f"the row does not fit table {table.name}: " + "; ".join(parts))
        decoded = {name: decode_value(table.columns[name], row[name]) for name in row}
        check = _TABLE_CHECKS.get(table.name)
        if check is not None:
            check(decoded)
        for columns, referred, referred_columns in self._references[table.name]:
            value = tuple(decoded[c] for c in columns)
            if None not in value and value not in self._keys.get((referred, referred_columns), ()):
                raise InvalidRow(
                    f"{', '.join(columns)} {_shown(value)} names no {referred} row of an earlier "
                    "line"
                )
        for columns in self._unique[table.name]:
            value = tuple(decoded[c] for c in columns)
            if None in value:
                continue
            seen = self._keys.setdefault((table.name, columns), set())
            if value in seen:
                raise InvalidRow(f"{', '.join(columns)} {_shown(value)} appears twice")
            seen.add(value)
        if table.name == "datasets":
            self._dataset_points[decoded["id"]] = decoded["n_points"]
        elif table.name == "intervals":
            key = decoded["dataset_id"]
            self._interval_points[key] = self._interval_points.get(key, 0) + decoded["n_points"]
        return decoded

    def finish(self) -> None:
        """The checks across rows that need every row: a dataset's points are its intervals'."""
        for dataset_id, n_points in self._dataset_points.items():
            counted = self._interval_points.get(dataset_id, 0)
            if counted != n_points:
                raise InvalidRow(
                    f"dataset {dataset_id!r} has n_points {n_points}, its intervals {counted}"
                )


def _shown(value: tuple[Any, ...]) -> str:
    text = ", ".join(repr(v) for v in value)
    return text if len(text) <= 80 else text[:77] + "..."
