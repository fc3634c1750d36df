"""Export every table of a Spinlab database to one file, and import it again exactly.

Format (``spinlab-export`` version 1): gzip-compressed JSON Lines, written deterministically
(fixed gzip header, tables in foreign-key order, rows in primary-key order), so exporting an
imported database gives the same bytes again.

- line 1, the header: ``{"format": "spinlab-export", "version": 1, "schema_revision": ...,
  "spinlab_version": ...}``;
- one line per row: ``{"table": NAME, "row": {column: value}}`` with bytes as base64 text
  (uploaded originals, point series), date-times as ISO 8601 in UTC with microseconds, JSON
  columns as JSON, numbers as JSON numbers (a float's shortest repr, which reads back to the
  same double);
- the footer: ``{"end": true, "counts": {table: rows}, "sha256": ...}``, the sha256 of every
  line before it, so a truncated or altered file is refused.

Every table in the database is exported (not only those the models know), except Alembic's
``alembic_version``, whose revision goes into the header. Import requires an empty database
(a new SQLite file or PostgreSQL database): it migrates the schema to the export's revision,
inserts every row in one transaction that commits only after the footer checked out, resets
PostgreSQL's id sequences, then migrates to the latest revision. The file holds the API
tokens' hashes (never the tokens), so restored tokens keep working; guard it like the
database.
"""

from __future__ import annotations

import base64
import gzip
import hashlib
import json
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import IO, Any

from alembic.script import ScriptDirectory
from sqlalchemy import Connection, Engine, MetaData, Table, func, insert, select, text
from sqlalchemy import types as sqltypes

from spinlab import __version__
from spinlab.storage.database import alembic_config, migrate

FORMAT = "spinlab-export"
VERSION = 1
VERSION_TABLE = "alembic_version"
_BATCH_ROWS = 200
_BATCH_BYTES = 32 * 1024 * 1024


class ArchiveError(Exception):
    """An export file that cannot be imported, or a database it cannot be imported into."""


@dataclass(frozen=True)
class ExportSummary:
    schema_revision: str | None
    counts: dict[str, int] = field(default_factory=dict)

    @property
    def rows(self) -> int:
        return sum(self.counts.values())


def _reflect(conn: Connection) -> list[Table]:
    metadata = MetaData()
    metadata.reflect(bind=conn)
    return [t for t in metadata.sorted_tables if t.name != VERSION_TABLE]


def _revision(conn: Connection) -> str | None:
    if not conn.dialect.has_table(conn, VERSION_TABLE):
        return None
    value = conn.execute(text(f"SELECT version_num FROM {VERSION_TABLE}")).scalar()
    return None if value is None else str(value)


def _utc(value: datetime) -> datetime:
    # SQLite hands back naive date-times; everything Spinlab stores is UTC.
    return value.replace(tzinfo=UTC) if value.tzinfo is None else value.astimezone(UTC)


def _encode(column_type: sqltypes.TypeEngine[Any], value: Any) -> Any:
    if value is None:
        return None
    if isinstance(column_type, sqltypes.LargeBinary):
        return base64.b64encode(bytes(value)).decode("ascii")
    if isinstance(column_type, sqltypes.DateTime):
        return _utc(value).isoformat(timespec="microseconds")
    return value


def _decode(column_type: sqltypes.TypeEngine[Any], value: Any) -> Any:
    if value is None:
        return None
    if isinstance(column_type, sqltypes.LargeBinary):
        return base64.b64decode(value, validate=True)
    if isinstance(column_type, sqltypes.DateTime):
        return _utc(datetime.fromisoformat(value))
    return value


def _line(obj: Mapping[str, Any]) -> bytes:
    return (json.dumps(obj, ensure_ascii=False, separators=(",", ":")) + "\n").encode("utf-8")


def _rows(conn: Connection, table: Table) -> Iterator[dict[str, Any]]:
    order = list(table.primary_key.columns) or list(table.columns)
    result = conn.execution_options(yield_per=_BATCH_ROWS).execute(select(table).order_by(*order))
    for row in result.mappings():
        yield {c.name: _encode(c.type, row[c.name]) for c in table.columns}


def export_database(engine: Engine, out: IO[bytes]) -> ExportSummary:
    """Write every row of ``engine``'s database to ``out`` (a binary stream)."""
    digest = hashlib.sha256()
    counts: dict[str, int] = {}
    with (
        engine.connect() as conn,
        gzip.GzipFile(fileobj=out, mode="wb", mtime=0, filename="") as gz,
    ):
        # Read every table from one snapshot, so rows written meanwhile (a server may be
        # running) are either all in the file or none are.
        if conn.dialect.name == "postgresql":
            conn.execute(text("SET TRANSACTION ISOLATION LEVEL REPEATABLE READ, READ ONLY"))
        elif conn.dialect.name == "sqlite":
            # The driver runs SELECTs outside a transaction; BEGIN holds one WAL snapshot.
            conn.exec_driver_sql("BEGIN")
        revision = _revision(conn)
        header = {
            "format": FORMAT,
            "version": VERSION,
            "schema_revision": revision,
            "spinlab_version": __version__,
        }
        for obj in _stream(conn, header, counts):
            data = _line(obj)
            digest.update(data)
            gz.write(data)
        gz.write(_line({"end": True, "counts": counts, "sha256": digest.hexdigest()}))
    return ExportSummary(schema_revision=revision, counts=counts)


def _stream(
    conn: Connection, header: dict[str, Any], counts: dict[str, int]
) -> Iterator[Mapping[str, Any]]:
    yield header
    for table in _reflect(conn):
        counts[table.name] = 0
        for row in _rows(conn, table):
            counts[table.name] += 1
            yield {"table": table.name, "row": row}


def export_to_file(engine: Engine, path: Path) -> ExportSummary:
    """Export to ``path`` through a temporary file, so a failed export leaves no partial file."""
    partial = path.with_name(path.name + ".partial")
    try:
        with partial.open("wb") as out:
            summary = export_database(engine, out)
        partial.replace(path)
    finally:
        partial.unlink(missing_ok=True)
    return summary


def _lines(stream: IO[bytes]) -> Iterator[bytes]:
    try:
        with gzip.GzipFile(fileobj=stream, mode="rb") as gz:
            yield from gz
    except (OSError, EOFError) as exc:
        raise ArchiveError(f"not a complete spinlab export (gzip: {exc})") from exc


def _parse(data: bytes, number: int) -> dict[str, Any]:
    try:
        obj = json.loads(data)
    except ValueError as exc:
        raise ArchiveError(f"line {number} is not JSON: {exc}") from exc
    if not isinstance(obj, dict):
        raise ArchiveError(f"line {number} is not a JSON object")
    return obj


def _check_header(header: dict[str, Any], engine: Engine) -> str | None:
    if header.get("format") != FORMAT or header.get("version") != VERSION:
        raise ArchiveError(
            f"not a {FORMAT} version {VERSION} file (header: {json.dumps(header)[:200]})"
        )
    revision = header.get("schema_revision")
    if revision is not None:
        known = {
            rev.revision
            for rev in ScriptDirectory.from_config(alembic_config(engine)).walk_revisions()
        }
        if revision not in known:
            raise ArchiveError(
                f"the export is at schema revision {revision!r}, which this Spinlab "
                f"({__version__}) does not know: import it with the version that wrote it"
            )
    return None if revision is None else str(revision)


def _require_empty(conn: Connection, tables: list[Table]) -> None:
    filled = [t.name for t in tables if conn.execute(select(func.count()).select_from(t)).scalar()]
    if filled:
        raise ArchiveError(
            "the target database is not empty (rows in " + ", ".join(filled) + "): import "
            "into a new SQLite file or an empty PostgreSQL database"
        )


def _reset_sequences(conn: Connection, tables: list[Table]) -> None:
    if conn.dialect.name != "postgresql":
        return
    for table in tables:
        for column in table.primary_key.columns:
            if not isinstance(column.type, sqltypes.Integer):
                continue
            sequence = conn.execute(
                text("SELECT pg_get_serial_sequence(:t, :c)"),
                {"t": table.name, "c": column.name},
            ).scalar()
            if sequence is None:
                continue
            conn.execute(
                text(
                    f'SELECT setval(:s, COALESCE((SELECT MAX("{column.name}") '
                    f'FROM "{table.name}"), 0) + 1, false)'
                ),
                {"s": sequence},
            )


def import_database(engine: Engine, stream: IO[bytes]) -> ExportSummary:
    """Restore an export into ``engine``'s empty database.

    On any error no row is stored (the schema may have been created).
    """
    lines = _lines(stream)
    first = next(lines, None)
    if first is None:
        raise ArchiveError("the file is empty")
    header = _parse(first, 1)
    revision = _check_header(header, engine)
    with engine.connect() as conn:
        current = _revision(conn)
    if current is not None and current != revision:
        raise ArchiveError(
            f"the target database is at schema revision {current!r} and the export at "
            f"{revision!r}: import into a new SQLite file or an empty PostgreSQL database"
        )
    migrate(engine, revision or "head")

    digest = hashlib.sha256(first)
    counts: dict[str, int] = {}
    footer: dict[str, Any] | None = None
    with engine.begin() as conn:
        tables = {t.name: t for t in _reflect(conn)}
        _require_empty(conn, list(tables.values()))
        batch: list[dict[str, Any]] = []
        batch_table: Table | None = None
        batch_bytes = 0
        for number, data in enumerate(lines, start=2):
            obj = _parse(data, number)
            if obj.get("end") is True:
                footer = obj
                break
            digest.update(data)
            table = tables.get(str(obj.get("table")))
            if table is None:
                raise ArchiveError(f"line {number}: unknown table {obj.get('table')!r}")
            row = obj.get("row")
            if not isinstance(row, dict) or set(row) - set(table.columns.keys()):
                raise ArchiveError(f"line {number}: a row that does not fit table {table.name}")
            if batch and (
                batch_table is not table or len(batch) >= _BATCH_ROWS or batch_bytes >= _BATCH_BYTES
            ):
                assert batch_table is not None
                conn.execute(insert(batch_table), batch)
                batch, batch_bytes = [], 0
            batch_table = table
            batch.append({k: _decode(table.columns[k].type, v) for k, v in row.items()})
            batch_bytes += len(data)
            counts[table.name] = counts.get(table.name, 0) + 1
        if footer is None:
            raise ArchiveError("the file ends before its footer: it is truncated")
        if footer.get("sha256") != digest.hexdigest():
            raise ArchiveError("the file's checksum does not match its content")
        expected = {k: v for k, v in dict(footer.get("counts") or {}).items() if v}
        if expected != counts:
            raise ArchiveError(f"row counts {counts} differ from the footer's {expected}")
        if next(lines, None) is not None:
            raise ArchiveError("there is data after the footer")
        if batch:
            assert batch_table is not None
            conn.execute(insert(batch_table), batch)
        _reset_sequences(conn, list(tables.values()))
    migrate(engine, "head")
    return ExportSummary(schema_revision=revision, counts=counts)


def import_from_file(engine: Engine, path: Path) -> ExportSummary:
    with path.open("rb") as stream:
        return import_database(engine, stream)
