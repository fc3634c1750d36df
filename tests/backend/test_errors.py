"""One way to re-path the field an error names (errors.rename_field, errors.fields_under)."""

from __future__ import annotations

import pytest

from spinlab.errors import LimitExceeded, ParameterError, SpinlabError, fields_under, rename_field


def test_rename_field_renames_the_detail_that_begins_with_the_field() -> None:
    exc = ParameterError("base.a1: must be positive", field="base.a1")
    assert rename_field(exc, "inputs.base.a1") is exc
    assert exc.extra["field"] == "inputs.base.a1"
    assert exc.detail == "inputs.base.a1: must be positive"


def test_rename_field_keeps_a_detail_that_does_not_name_the_field() -> None:
    exc = LimitExceeded("The run is too long", status=413, field="duration_days", limit="x")
    rename_field(exc, "params.duration_days")
    assert exc.detail == "The run is too long"
    assert exc.status == 413 and exc.extra == {"field": "params.duration_days", "limit": "x"}


def test_fields_under_prefixes_once_and_keeps_class_and_cause() -> None:
    cause = ValueError("numerics")
    with pytest.raises(ParameterError) as info, fields_under("inputs."):
        raise ParameterError("n_a: too many", field="n_a") from cause
    assert info.value.extra["field"] == "inputs.n_a"
    assert info.value.detail == "inputs.n_a: too many"
    assert info.value.__cause__ is cause
    with pytest.raises(ParameterError) as again, fields_under("inputs."):
        raise ParameterError("inputs.n_a: too many", field="inputs.n_a")
    assert again.value.extra["field"] == "inputs.n_a"


def test_fields_under_leaves_other_kinds_and_fieldless_errors() -> None:
    with pytest.raises(LimitExceeded) as info, fields_under("inputs.", (ParameterError,)):
        raise LimitExceeded("too large", field="n_samples")
    assert info.value.extra["field"] == "n_samples"
    with pytest.raises(SpinlabError) as bare, fields_under("inputs."):
        raise SpinlabError("no field here")
    assert "field" not in bare.value.extra and bare.value.detail == "no field here"
