"""Reports of stored fits and jobs, their figures, and the replay of a report's inputs."""

from __future__ import annotations

from typing import Any

from spinlab.reports.html_report import render
from spinlab.schemas.fits import FigureSet
from spinlab.schemas.reports import ReplayResult
from spinlab.services import replay
from spinlab.services.jobs import reports as job_reports
from spinlab.services.jobs.report_sources import JobSource
from spinlab.services.spin_decay import fit_reports
from spinlab.services.spin_decay.report_sources import FitSource
from spinlab.settings import Settings
from spinlab.tasks.answers import json_bytes


def fit_report(source: FitSource) -> bytes:
    return render(fit_reports.build_report(source)).encode()


def job_report(source: JobSource, settings: Settings) -> bytes:
    return render(job_reports.build_report(source, settings)).encode()


def job_figures(source: JobSource) -> bytes:
    return json_bytes(FigureSet(figures=job_reports.figures_of(source)))


def replay_result(kind: str, payload: dict[str, Any]) -> bytes:
    return json_bytes(ReplayResult(kind=kind, result=replay.replay(payload)))
