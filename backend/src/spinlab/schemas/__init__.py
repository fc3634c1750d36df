"""The request and response models of the service (Pydantic), one module per domain.

They are the contract between the entry points and the use cases: the routes of
:mod:`spinlab.api` validate requests with them and answer with them, the use cases of
:mod:`spinlab.services` take and return them, and the OpenAPI document is generated from them.
They import only the numerics' constants (bounds, presets) and the base modules, never the API.
"""
