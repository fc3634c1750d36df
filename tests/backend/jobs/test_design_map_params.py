"""The design-map job takes the synchronous route's body: one model of the grid for both."""

from __future__ import annotations

from spinlab.schemas.coaxial import DesignMapGrid, DesignMapRequest
from spinlab.services.coaxial.design_map_job import DesignMapParams


def test_route_and_job_share_every_grid_field_with_its_bounds_and_description() -> None:
    grid = DesignMapGrid.model_json_schema()["properties"]
    route = DesignMapRequest.model_json_schema()["properties"]
    job = DesignMapParams.model_json_schema()["properties"]
    for name, schema in grid.items():
        assert route[name] == schema, name
        assert job[name] == schema, name
    assert set(route) - set(grid) == {"curve_labels", "curve_samples"}
    assert set(job) - set(grid) == {"cells_per_chunk"}


def test_a_route_body_without_curves_is_job_params() -> None:
    body = DesignMapRequest(n_a=128, n_c=96).model_dump(exclude={"curve_labels", "curve_samples"})
    params = DesignMapParams.model_validate(body)
    assert (params.n_a, params.n_c, params.metric) == (128, 96, "mean_theta2")
