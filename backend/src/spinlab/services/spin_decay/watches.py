"""Watched datasets: what the API process does around a refit computed in a worker.

A watch names the options of the refits. After ``PUT …/watch`` and after every append the
current interval is read here (:func:`prepare_refit`), refitted and forecast by
:func:`spinlab.tasks.watches.refit_current_interval`, and the forecast stored here
(:func:`store_forecast`) as one more row of the watch's history. The refit runs before the
answer while the interval is small, and as a ``watch-refit`` job
(:mod:`spinlab.services.spin_decay.watch_refit_job`) from ``watch_refit_job_min_points`` points on.
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import UTC, datetime, timedelta
from typing import Any

from sqlalchemy import func, select
from sqlalchemy.orm import Session, sessionmaker

from spinlab import units
from spinlab.errors import NotFound
from spinlab.schemas.watches import (
    ForecastOut,
    TauTrendPoint,
    WatchList,
    WatchOut,
    WatchRequest,
    WatchStatus,
    WatchSummary,
)
from spinlab.services.spin_decay.datasets import require_dataset
from spinlab.services.spin_decay.fit_series import SeriesInput
from spinlab.storage import repository
from spinlab.storage.database import transaction
from spinlab.storage.events import add_event
from spinlab.storage.models import (
    Dataset,
    DatasetRevision,
    DatasetWatch,
    Interval,
    WatchForecast,
    utcnow,
)


@dataclass(frozen=True)
class PreparedRefit:
    dataset_id: str
    revision: int
    position: int
    series: SeriesInput
    options: WatchRequest
    # when the last sample was taken: its date, or for a log without dates its append
    last_measurement_at: datetime


def put_watch(
    session: Session, dataset_id: str, request: WatchRequest, created_by: str | None
) -> dict[str, Any] | None:
    """Watch with these options; the options it had before (``None``: it was not watched)."""
    require_dataset(session, dataset_id)
    watch = session.get(DatasetWatch, dataset_id)
    options = request.model_dump(by_alias=True)
    previous = None if watch is None else dict(watch.options)
    if watch is None:
        session.add(DatasetWatch(dataset_id=dataset_id, options=options, created_by=created_by))
    else:
        watch.options = options
    session.flush()
    return previous


def restore_watch(session: Session, dataset_id: str, previous: dict[str, Any] | None) -> None:
    watch = session.get(DatasetWatch, dataset_id)
    if watch is None:
        return
    if previous is None:
        session.delete(watch)
    else:
        watch.options = previous
    session.flush()


def delete_watch(session: Session, dataset_id: str) -> None:
    watch = session.get(DatasetWatch, dataset_id)
    if watch is None:
        require_dataset(session, dataset_id)
        raise NotFound(f"Dataset {dataset_id!r} is not watched.", field="dataset_id")
    session.delete(watch)
    session.flush()


def prepare_refit(session: Session, dataset_id: str) -> PreparedRefit | None:
    """The current interval of a watched dataset, or ``None`` if it is not watched."""
    watch = session.get(DatasetWatch, dataset_id)
    if watch is None:
        return None
    dataset = session.get(Dataset, dataset_id)
    if dataset is None:
        return None
    position = session.scalar(
        select(func.max(Interval.position)).where(Interval.dataset_id == dataset_id)
    )
    if position is None:
        return None
    return prepare_interval(
        session,
        dataset_id,
        revision=dataset.revision,
        position=int(position),
        n_points=None,
        options=WatchRequest.model_validate(watch.options),
    )


def prepare_interval(
    session: Session,
    dataset_id: str,
    *,
    revision: int,
    position: int,
    n_points: int | None,
    options: WatchRequest,
) -> PreparedRefit | None:
    """The first ``n_points`` points (``None``: all) of one stored interval, as they were at
    ``revision``: a prefix of the stored series, which appends only ever extend."""
    dataset = session.get(Dataset, dataset_id)
    interval = session.scalars(
        select(Interval).where(Interval.dataset_id == dataset_id, Interval.position == position)
    ).first()
    if dataset is None or interval is None:
        return None
    if n_points is not None and n_points > interval.n_points:
        return None
    t_s = repository.unpack_series(interval.t_s)
    omega = repository.unpack_series(interval.omega_rad_s)
    if n_points is not None:
        t_s, omega = t_s[:n_points], omega[:n_points]
    series = SeriesInput(label=interval.label, t0=interval.t0, t_s=t_s, omega_rad_s=omega)
    if interval.t0 is not None:
        measured = interval.t0 + timedelta(seconds=float(t_s[-1]))
    else:
        state = session.get(DatasetRevision, (dataset_id, revision))
        measured = state.created_at if state is not None else dataset.created_at
    return PreparedRefit(
        dataset_id=dataset_id,
        revision=revision,
        position=position,
        series=series,
        options=options,
        last_measurement_at=measured,
    )


#: A forecast that puts the re-spin this close is announced on the event stream (the horizon
#: of the shipped "spin-up due within 48 h" alert).
ALERT_HORIZON = timedelta(hours=48)


def store_forecast(session: Session, prepared: PreparedRefit, result: dict[str, Any]) -> None:
    due = result.get("respin_due_after_last_days")
    due_at = _after(prepared.last_measurement_at, due)
    previous = session.scalars(
        select(WatchForecast.respin_due_at)
        .where(WatchForecast.dataset_id == prepared.dataset_id)
        .order_by(WatchForecast.id.desc())
        .limit(1)
    ).first()
    now = utcnow()
    data = {
        "dataset_id": prepared.dataset_id,
        "revision": prepared.revision,
        "interval_label": prepared.series.label,
        "tau_days": result.get("tau_days"),
        "omega1_deg_s": result.get("omega1_deg_s"),
        "respin_due_at": due_at.isoformat() if due_at is not None else None,
    }
    add_event(session, "refit", data, prepared.dataset_id)
    soon = due_at is not None and due_at - now < ALERT_HORIZON
    was_soon = previous is not None and previous - now < ALERT_HORIZON
    if soon and not was_soon:
        add_event(session, "respin-due-soon", data, prepared.dataset_id)
    session.add(
        WatchForecast(
            dataset_id=prepared.dataset_id,
            revision=prepared.revision,
            interval_label=prepared.series.label,
            interval_position=prepared.position,
            last_measurement_at=prepared.last_measurement_at,
            tau_days=result.get("tau_days"),
            omega1_deg_s=result.get("omega1_deg_s"),
            respin_due_at=due_at,
            result=result,
        )
    )
    session.flush()


def _after(start: datetime, days: float | None) -> datetime | None:
    if days is None:
        return None
    try:
        return start + timedelta(seconds=days * units.DAY)
    except OverflowError:  # a crossing centuries away has no date
        return None


def forecast_out(row: WatchForecast) -> ForecastOut:
    r = row.result
    start = row.last_measurement_at
    low, high = r.get("respin_interval_after_last_days") or [None, None]
    return ForecastOut(
        revision=row.revision,
        interval_label=row.interval_label,
        computed_at=row.created_at,
        last_measurement_at=start,
        n_points=r["n_points"],
        tau_days=r.get("tau_days"),
        tau_ci95_days=r.get("tau_ci95_days") or [None, None],
        omega0_deg_s=r.get("omega0_deg_s"),
        omega1_deg_s=r.get("omega1_deg_s"),
        omega1_measured_deg_s=r["omega1_measured_deg_s"],
        sigma_deg_s=r.get("sigma_deg_s"),
        threshold_deg_s=r["threshold_deg_s"],
        confidence=r["confidence"],
        respin_due_at=row.respin_due_at,
        respin_median_at=_after(start, r.get("respin_median_after_last_days")),
        respin_interval=[_after(start, low), _after(start, high)],
        n_spinups_in_horizon=r.get("n_spinups_in_horizon"),
        warnings=list(r.get("warnings") or []),
    )


def get_watch(session: Session, dataset_id: str) -> WatchOut:
    dataset = require_dataset(session, dataset_id)
    watch = session.get(DatasetWatch, dataset_id)
    if watch is None:
        raise NotFound(f"Dataset {dataset_id!r} is not watched.", field="dataset_id")
    rows = list(
        session.scalars(
            select(WatchForecast)
            .where(WatchForecast.dataset_id == dataset_id)
            .order_by(WatchForecast.id)
        )
    )
    history = [forecast_out(r) for r in rows]
    return WatchOut(
        dataset_id=dataset_id,
        name=dataset.name,
        options=WatchRequest.model_validate(watch.options),
        created_at=watch.created_at,
        latest=history[-1] if history else None,
        history=history,
    )


def _days_from(now: datetime, when: datetime | None) -> float | None:
    if when is None:
        return None
    aware = when if when.tzinfo is not None else when.replace(tzinfo=UTC)
    return (aware - now).total_seconds() / units.DAY


def _status(due_in_days: float | None) -> WatchStatus:
    if due_in_days is None:
        return "no-forecast"
    if due_in_days < 0:
        return "overdue"
    if due_in_days * units.DAY < ALERT_HORIZON.total_seconds():
        return "due-soon"
    return "ok"


def tau_trend(history: list[ForecastOut]) -> list[TauTrendPoint]:
    """τ of each refitted interval by its latest refit, in the order the intervals came."""
    latest: dict[str, ForecastOut] = {}
    for row in history:
        latest.pop(row.interval_label, None)  # re-inserted: the dict keeps the order of last use
        latest[row.interval_label] = row
    points = list(latest.values())
    return [
        TauTrendPoint(
            interval_label=p.interval_label,
            last_measurement_at=p.last_measurement_at,
            tau_days=p.tau_days,
            tau_ci95_days=p.tau_ci95_days,
            n_points=p.n_points,
            current=i == len(points) - 1,
        )
        for i, p in enumerate(points)
    ]


def list_watches(session: Session) -> WatchList:
    """Every watched dataset with its latest forecast, its status now and its τ trend."""
    now = utcnow()
    watched = session.execute(
        select(DatasetWatch.dataset_id, Dataset.name)
        .join(Dataset, Dataset.id == DatasetWatch.dataset_id)
        .order_by(Dataset.name, DatasetWatch.dataset_id)
    ).all()
    histories: dict[str, list[ForecastOut]] = {w.dataset_id: [] for w in watched}
    if histories:
        rows = session.scalars(
            select(WatchForecast)
            .where(WatchForecast.dataset_id.in_(list(histories)))
            .order_by(WatchForecast.id)
        )
        for row in rows:
            histories[row.dataset_id].append(forecast_out(row))
    items = []
    for dataset_id, name in watched:
        history = histories[dataset_id]
        latest = history[-1] if history else None
        due = _days_from(now, latest.respin_due_at) if latest is not None else None
        band = latest.respin_interval if latest is not None else [None, None]
        items.append(
            WatchSummary(
                dataset_id=dataset_id,
                name=name,
                status=_status(due),
                respin_due_in_days=due,
                respin_interval_in_days=[_days_from(now, b) for b in band],
                latest=latest,
                n_refits=len(history),
                tau_trend=tau_trend(history),
            )
        )
    return WatchList(
        items=items,
        computed_at=now,
        alert_horizon_days=ALERT_HORIZON.total_seconds() / units.DAY,
    )


@dataclass(frozen=True)
class WatchGauge:
    """The latest state of one watched dataset, as ``/metrics`` reports it."""

    dataset_id: str
    name: str
    respin_due_at: datetime | None
    tau_days: float | None
    omega1_deg_s: float | None
    last_measurement_at: datetime | None


def watch_gauges(session: Session) -> list[WatchGauge]:
    """Every watched dataset with its latest forecast (one query each way)."""
    watched = session.execute(
        select(DatasetWatch.dataset_id, Dataset.name)
        .join(Dataset, Dataset.id == DatasetWatch.dataset_id)
        .order_by(DatasetWatch.dataset_id)
    ).all()
    if not watched:
        return []
    ids = [w.dataset_id for w in watched]
    latest = (
        select(func.max(WatchForecast.id))
        .where(WatchForecast.dataset_id.in_(ids))
        .group_by(WatchForecast.dataset_id)
    )
    rows = {
        r.dataset_id: r
        for r in session.execute(
            select(
                WatchForecast.dataset_id,
                WatchForecast.respin_due_at,
                WatchForecast.tau_days,
                WatchForecast.omega1_deg_s,
                WatchForecast.last_measurement_at,
            ).where(WatchForecast.id.in_(latest))
        )
    }
    out = []
    for dataset_id, name in watched:
        row = rows.get(dataset_id)
        out.append(
            WatchGauge(
                dataset_id=dataset_id,
                name=name,
                respin_due_at=row.respin_due_at if row is not None else None,
                tau_days=row.tau_days if row is not None else None,
                omega1_deg_s=row.omega1_deg_s if row is not None else None,
                last_measurement_at=row.last_measurement_at if row is not None else None,
            )
        )
    return out


def read_watch_gauges(
    factory: sessionmaker[Session],
) -> list[tuple[str, str, datetime | None, float | None, float | None, datetime | None]]:
    """:func:`watch_gauges` in a transaction of its own, as tuples for ``/metrics``."""
    with transaction(factory) as session:
        return [
            (g.dataset_id, g.name, g.respin_due_at, g.tau_days, g.omega1_deg_s,
             g.last_measurement_at)
            for g in watch_gauges(session)
        ]  # fmt: skip
