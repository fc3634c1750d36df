"""`spinlab export` / `spinlab import`: every row round-trips exactly, across both databases."""

from __future__ import annotations

import gzip
import io
import json
from collections.abc import Iterator
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
import pytest
from fastapi.testclient import TestClient
from sqlalchemy import Engine, MetaData, select

from live_servers import reset_postgres
from spinlab import cli
from spinlab.api.app import create_app
from spinlab.settings import Settings, get_settings
from spinlab.storage.database import make_engine, make_session_factory, transaction
from spinlab.storage.models import Job
from spinlab.transfer.archive import ArchiveError, export_database, import_database

DATED_CSV = b"""date;omega1_deg_s
01.10.1986 06:30;0,420
02.10.1986;0,350
04.10.1986 23:59:59;0,242
07.10.1986;0,148
07.10.1986;0,440
09.10.1986;0,340
"""
OFFSET_JSON = json.dumps(
    {
        "name": "offsets",
        "intervals": [
            {
                "label": "a",
                "t0": "1986-10-01T06:30:00+03:00",
                "t_days": [0.5, 1.25, 2.0],
                "omega1_deg_s": [0.1 + 1e-15, 1 / 3, 2 / 7],
            },
        ],
    }
).encode()


def _populate(settings: Settings, admin: dict[str, str]) -> None:
    with TestClient(create_app(settings), headers=admin) as c:
        a = c.post("/api/v1/datasets", files={"file": ("dated.csv", DATED_CSV, "text/csv")})
        b = c.post("/api/v1/datasets", files={"file": ("o.json", OFFSET_JSON, "application/json")})
        example = c.post("/api/v1/datasets/examples/salyut7")
        for r in (a, b, example):
            assert r.status_code == 201, r.text
        assert c.post(f"/api/v1/datasets/{example.json()['id']}/fits").status_code == 201
        assert (
            c.post(
                f"/api/v1/datasets/{a.json()['id']}/fits", json={"sigma_deg_s": 0.005}
            ).status_code
            == 201
        )
        analyst = c.post("/api/v1/tokens", json={"name": "analyst", "role": "analyst"}).json()
        c.delete(f"/api/v1/tokens/{analyst['id']}")
        c.get("/api/v1/datasets")
    engine = make_engine(settings.database_url)
    with transaction(make_session_factory(engine)) as session:
        session.add(Job(kind="design-map", params={"n_a": 3, "n_c": [0.1, 1 / 3]}, created_by="x"))
    engine.dispose()


def _export(engine: Engine) -> bytes:
    out = io.BytesIO()
    export_database(engine, out)
    return out.getvalue()


def _normal(value: object) -> object:
    """Date-times as aware UTC (SQLite hands back naive ones), everything else as it is."""
    if isinstance(value, datetime):
        return value.replace(tzinfo=UTC) if value.tzinfo is None else value.astimezone(UTC)
    return value


def _table_rows(engine: Engine) -> dict[str, list[dict[str, object]]]:
    metadata = MetaData()
    metadata.reflect(bind=engine)
    with engine.connect() as conn:
        return {
            t.name: [
                {k: _normal(v) for k, v in r.items()}
                for r in conn.execute(select(t).order_by(*t.primary_key.columns)).mappings()
            ]
            for t in metadata.sorted_tables
            if t.name != "alembic_version"
        }


@pytest.fixture
def source(
    database_url: str, settings: Settings, admin_headers: dict[str, str]
) -> Iterator[Engine]:
    configured = settings.model_copy(update={"database_url": database_url, "job_runner": False})
    _populate(configured, admin_headers)
    engine = make_engine(database_url)
    yield engine
    engine.dispose()


def test_export_then_import_gives_the_same_rows_and_the_same_file(
    source: Engine, tmp_path: Path, settings: Settings, admin_headers: dict[str, str]
) -> None:
    first = _export(source)
    target = make_engine(f"sqlite:///{tmp_path / 'restored.sqlite3'}")
    summary = import_database(target, io.BytesIO(first))
    assert summary.counts["datasets"] == 3 and summary.counts["fits"] == 2
    assert summary.counts["api_tokens"] == 2 and summary.counts["jobs"] == 1
    assert _export(target) == first

    before, after = _table_rows(source), _table_rows(target)
    assert before == after
    assert before["intervals"] and before["fits"] and before["api_tokens"]

    restored = settings.model_copy(update={"database_url": str(target.url), "job_runner": False})
    with TestClient(create_app(restored), headers=admin_headers) as c:
        listed = c.get("/api/v1/datasets").json()
        assert listed["total"] == 3
        example = next(d for d in listed["items"] if d["name"].startswith("Salyut"))
        assert len(c.get(f"/api/v1/datasets/{example['id']}/fits").json()["items"]) == 1
    target.dispose()


def test_sqlite_export_imports_into_postgresql_and_keeps_working(
    tmp_path: Path, postgres_url: str, settings: Settings, admin_headers: dict[str, str]
) -> None:
    sqlite_settings = settings.model_copy(update={"job_runner": False})
    _populate(sqlite_settings, admin_headers)
    sqlite = make_engine(sqlite_settings.database_url)
    data = _export(sqlite)
    sqlite.dispose()
    reset_postgres(postgres_url)
    target = make_engine(postgres_url)
    import_database(target, io.BytesIO(data))
    assert _export(target) == data
    target.dispose()
    on_postgres = settings.model_copy(update={"database_url": postgres_url, "job_runner": False})
    with TestClient(create_app(on_postgres), headers=admin_headers) as c:
        # New rows after the import get fresh ids (the id sequences were moved past the data).
        r = c.post("/api/v1/datasets", files={"file": ("d.csv", DATED_CSV, "text/csv")})
        assert r.status_code == 201, r.text
        assert c.get("/api/v1/datasets").json()["total"] == 4


def _sqlite(tmp_path: Path, name: str) -> Engine:
    return make_engine(f"sqlite:///{tmp_path / name}")


def test_import_refuses_a_database_that_holds_data(source: Engine, tmp_path: Path) -> None:
    data = _export(source)
    target = _sqlite(tmp_path, "t.sqlite3")
    import_database(target, io.BytesIO(data))
    with pytest.raises(ArchiveError, match="not empty"):
        import_database(target, io.BytesIO(data))
    assert _export(target) == data
    target.dispose()


def _rewrite(data: bytes, change) -> bytes:  # type: ignore[no-untyped-def]
    lines = gzip.decompress(data).split(b"\n")
    out = io.BytesIO()
    with gzip.GzipFile(fileobj=out, mode="wb", mtime=0) as gz:
        gz.write(b"\n".join(change(lines)))
    return out.getvalue()


@pytest.mark.parametrize(
    ("damage", "message"),
    [
        (lambda d: d[: len(d) // 2], "not a complete"),
        (lambda d: _rewrite(d, lambda ls: [*ls[:-2], b""]), "truncated"),
        (lambda d: _rewrite(d, lambda ls: [ls[0], ls[2], ls[1], *ls[3:]]), "checksum"),
        (
            lambda d: _rewrite(d, lambda ls: [ls[0].replace(b"spinlab-export", b"other"), *ls[1:]]),
            "not a spinlab-export",
        ),
        (lambda d: b"", "empty"),
    ],
)
def test_a_damaged_file_is_refused_and_stores_nothing(
    source: Engine,
    tmp_path: Path,
    damage,
    message: str,  # type: ignore[no-untyped-def]
) -> None:
    data = damage(_export(source))
    target = _sqlite(tmp_path, "damaged.sqlite3")
    with pytest.raises(ArchiveError, match=message):
        import_database(target, io.BytesIO(data))
    rows = _table_rows(target)
    assert all(not r for r in rows.values())
    target.dispose()


def test_cli_export_and_import(
    tmp_path: Path,
    settings: Settings,
    admin_headers: dict[str, str],
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    _populate(settings.model_copy(update={"job_runner": False}), admin_headers)
    backup = tmp_path / "backup.jsonl.gz"
    monkeypatch.setenv("SPINLAB_DATABASE_URL", settings.database_url)
    get_settings.cache_clear()
    try:
        assert cli.main(["export", str(backup)]) == 0
        assert "exported" in capsys.readouterr().out
        restored = f"sqlite:///{tmp_path / 'from-cli.sqlite3'}"
        monkeypatch.setenv("SPINLAB_DATABASE_URL", restored)
        get_settings.cache_clear()
        assert cli.main(["import", str(backup)]) == 0
        assert "imported" in capsys.readouterr().out
        assert cli.main(["import", str(backup)]) == 1
        assert "nothing was stored" in capsys.readouterr().err
    finally:
        get_settings.cache_clear()
    engine = make_engine(restored)
    assert _export(engine) == backup.read_bytes()
    engine.dispose()


def test_export_reads_one_snapshot_while_the_server_writes(
    source: Engine, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from spinlab.storage.repository import pack_series
    from spinlab.transfer import archive

    rows = archive._rows
    writer = make_engine(str(source.url))

    def rows_then_write(conn, table):  # type: ignore[no-untyped-def]
        yield from rows(conn, table)
        if table.name == "datasets":
            # A dataset with its interval, committed after the datasets table was read.
            with transaction(make_session_factory(writer)) as session:
                from spinlab.storage.models import Dataset, Interval

                session.add(
                    Dataset(
                        id="late",
                        name="late",
                        filename=None,
                        format="csv",
                        sha256="0" * 64,
                        original=b"x",
                        n_points=1,
                        intervals=[
                            Interval(
                                position=0,
                                label="1",
                                n_points=1,
                                t_s=pack_series(np.zeros(1)),
                                omega_rad_s=pack_series(np.zeros(1)),
                            )
                        ],
                    )
                )

    monkeypatch.setattr(archive, "_rows", rows_then_write)
    data = _export(source)
    writer.dispose()
    target = _sqlite(tmp_path, "snapshot.sqlite3")
    summary = import_database(target, io.BytesIO(data))
    assert summary.counts["datasets"] == 3  # the late dataset is not in this export...
    assert summary.counts["intervals"] == len(_table_rows(target)["intervals"])
    with source.connect() as conn:  # ...but it was stored
        assert conn.exec_driver_sql("SELECT count(*) FROM datasets").scalar() == 4
    target.dispose()
