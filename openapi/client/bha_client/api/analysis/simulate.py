from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.case import Case
from ...models.error_body import ErrorBody
from ...models.field_units_result import FieldUnitsResult
from ...models.simulate_units import SimulateUnits
from ...models.simulation_result import SimulationResult
from ...types import UNSET, Response, Unset


def _get_kwargs(
    *,
    body: Case,
    units: SimulateUnits | Unset = "si",
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    params: dict[str, Any] = {}

    json_units: str | Unset = UNSET
    if not isinstance(units, Unset):
        json_units = units

    params["units"] = json_units

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/simulate",
        "params": params,
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ErrorBody | FieldUnitsResult | SimulationResult | None:
    if response.status_code == 200:

        def _parse_response_200(data: object) -> FieldUnitsResult | SimulationResult:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                response_200_type_0 = SimulationResult.from_dict(data)

                return response_200_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            response_200_type_1 = FieldUnitsResult.from_dict(data)

            return response_200_type_1

        response_200 = _parse_response_200(response.json())

        return response_200

    if response.status_code == 401:
        response_401 = ErrorBody.from_dict(response.json())

        return response_401

    if response.status_code == 403:
        response_403 = ErrorBody.from_dict(response.json())

        return response_403

    if response.status_code == 413:
        response_413 = ErrorBody.from_dict(response.json())

        return response_413

    if response.status_code == 415:
        response_415 = ErrorBody.from_dict(response.json())

        return response_415

    if response.status_code == 421:
        response_421 = ErrorBody.from_dict(response.json())

        return response_421

    if response.status_code == 422:
        response_422 = ErrorBody.from_dict(response.json())

        return response_422

    if response.status_code == 500:
        response_500 = ErrorBody.from_dict(response.json())

        return response_500

    if response.status_code == 503:
        response_503 = ErrorBody.from_dict(response.json())

        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[ErrorBody | FieldUnitsResult | SimulationResult]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: Case,
    units: SimulateUnits | Unset = "si",
) -> Response[ErrorBody | FieldUnitsResult | SimulationResult]:
    """Simulate

     Simulate a case document: the result document of MODEL.md (contact, bit force, ...).

    The result is kept as a job of kind simulate: its id is in Content-Location
    (/v1/jobs/{id}) and its report's address in Link (rel="report").

    Args:
        units (SimulateUnits | Unset): The result's units: si (default): figures in the SI unit
            their field names; field: every figure field units change as a {value, unit} quantity in
            its field unit (lengths ft, diameters and displacements in, forces lbf, torque ft*lbf,
            density ppg, stiffness lbf/in; Hz, rpm, s and degrees stay numbers) (text). Default: 'si'.
        body (Case): A drillstring case: wellbore, string from the bit upward, operation and
            settings.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorBody | FieldUnitsResult | SimulationResult]
    """

    kwargs = _get_kwargs(
        body=body,
        units=units,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient,
    body: Case,
    units: SimulateUnits | Unset = "si",
) -> ErrorBody | FieldUnitsResult | SimulationResult | None:
    """Simulate

     Simulate a case document: the result document of MODEL.md (contact, bit force, ...).

    The result is kept as a job of kind simulate: its id is in Content-Location
    (/v1/jobs/{id}) and its report's address in Link (rel="report").

    Args:
        units (SimulateUnits | Unset): The result's units: si (default): figures in the SI unit
            their field names; field: every figure field units change as a {value, unit} quantity in
            its field unit (lengths ft, diameters and displacements in, forces lbf, torque ft*lbf,
            density ppg, stiffness lbf/in; Hz, rpm, s and degrees stay numbers) (text). Default: 'si'.
        body (Case): A drillstring case: wellbore, string from the bit upward, operation and
            settings.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorBody | FieldUnitsResult | SimulationResult
    """

    return sync_detailed(
        client=client,
        body=body,
        units=units,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: Case,
    units: SimulateUnits | Unset = "si",
) -> Response[ErrorBody | FieldUnitsResult | SimulationResult]:
    """Simulate

     Simulate a case document: the result document of MODEL.md (contact, bit force, ...).

    The result is kept as a job of kind simulate: its id is in Content-Location
    (/v1/jobs/{id}) and its report's address in Link (rel="report").

    Args:
        units (SimulateUnits | Unset): The result's units: si (default): figures in the SI unit
            their field names; field: every figure field units change as a {value, unit} quantity in
            its field unit (lengths ft, diameters and displacements in, forces lbf, torque ft*lbf,
            density ppg, stiffness lbf/in; Hz, rpm, s and degrees stay numbers) (text). Default: 'si'.
        body (Case): A drillstring case: wellbore, string from the bit upward, operation and
            settings.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorBody | FieldUnitsResult | SimulationResult]
    """

    kwargs = _get_kwargs(
        body=body,
        units=units,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: Case,
    units: SimulateUnits | Unset = "si",
) -> ErrorBody | FieldUnitsResult | SimulationResult | None:
    """Simulate

     Simulate a case document: the result document of MODEL.md (contact, bit force, ...).

    The result is kept as a job of kind simulate: its id is in Content-Location
    (/v1/jobs/{id}) and its report's address in Link (rel="report").

    Args:
        units (SimulateUnits | Unset): The result's units: si (default): figures in the SI unit
            their field names; field: every figure field units change as a {value, unit} quantity in
            its field unit (lengths ft, diameters and displacements in, forces lbf, torque ft*lbf,
            density ppg, stiffness lbf/in; Hz, rpm, s and degrees stay numbers) (text). Default: 'si'.
        body (Case): A drillstring case: wellbore, string from the bit upward, operation and
            settings.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorBody | FieldUnitsResult | SimulationResult
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
            units=units,
        )
    ).parsed
