from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.error_body import ErrorBody
from ...models.get_job_units_type_0 import GetJobUnitsType0
from ...models.job_detail import JobDetail
from ...types import UNSET, Response, Unset


def _get_kwargs(
    job_id: str,
    *,
    units: GetJobUnitsType0 | None | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_units: None | str | Unset
    if isinstance(units, Unset):
        json_units = UNSET
    elif isinstance(units, str):
        json_units = units
    else:
        json_units = units
    params["units"] = json_units

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/jobs/{job_id}".format(
            job_id=quote(str(job_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ErrorBody | JobDetail | None:
    if response.status_code == 200:
        response_200 = JobDetail.from_dict(response.json())

        return response_200

    if response.status_code == 401:
        response_401 = ErrorBody.from_dict(response.json())

        return response_401

    if response.status_code == 403:
        response_403 = ErrorBody.from_dict(response.json())

        return response_403

    if response.status_code == 404:
        response_404 = ErrorBody.from_dict(response.json())

        return response_404

    if response.status_code == 421:
        response_421 = ErrorBody.from_dict(response.json())

        return response_421

    if response.status_code == 422:
        response_422 = ErrorBody.from_dict(response.json())

        return response_422

    if response.status_code == 503:
        response_503 = ErrorBody.from_dict(response.json())

        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[ErrorBody | JobDetail]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    job_id: str,
    *,
    client: AuthenticatedClient,
    units: GetJobUnitsType0 | None | Unset = UNSET,
) -> Response[ErrorBody | JobDetail]:
    """Get Job

     Status, progress, timestamps and, once finished, the result of a job of the client.

    Args:
        job_id (str): Job id (32 hex digits).
        units (GetJobUnitsType0 | None | Unset): The result's units; default: the request's (si
            for a simulate). si (default): figures in the SI unit their field names; field: every
            figure field units change as a {value, unit} quantity in its field unit (lengths ft,
            diameters and displacements in, forces lbf, torque ft*lbf, density ppg, stiffness lbf/in;
            Hz, rpm, s and degrees stay numbers) (text).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorBody | JobDetail]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
        units=units,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    job_id: str,
    *,
    client: AuthenticatedClient,
    units: GetJobUnitsType0 | None | Unset = UNSET,
) -> ErrorBody | JobDetail | None:
    """Get Job

     Status, progress, timestamps and, once finished, the result of a job of the client.

    Args:
        job_id (str): Job id (32 hex digits).
        units (GetJobUnitsType0 | None | Unset): The result's units; default: the request's (si
            for a simulate). si (default): figures in the SI unit their field names; field: every
            figure field units change as a {value, unit} quantity in its field unit (lengths ft,
            diameters and displacements in, forces lbf, torque ft*lbf, density ppg, stiffness lbf/in;
            Hz, rpm, s and degrees stay numbers) (text).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorBody | JobDetail
    """

    return sync_detailed(
        job_id=job_id,
        client=client,
        units=units,
    ).parsed


async def asyncio_detailed(
    job_id: str,
    *,
    client: AuthenticatedClient,
    units: GetJobUnitsType0 | None | Unset = UNSET,
) -> Response[ErrorBody | JobDetail]:
    """Get Job

     Status, progress, timestamps and, once finished, the result of a job of the client.

    Args:
        job_id (str): Job id (32 hex digits).
        units (GetJobUnitsType0 | None | Unset): The result's units; default: the request's (si
            for a simulate). si (default): figures in the SI unit their field names; field: every
            figure field units change as a {value, unit} quantity in its field unit (lengths ft,
            diameters and displacements in, forces lbf, torque ft*lbf, density ppg, stiffness lbf/in;
            Hz, rpm, s and degrees stay numbers) (text).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorBody | JobDetail]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
        units=units,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    job_id: str,
    *,
    client: AuthenticatedClient,
    units: GetJobUnitsType0 | None | Unset = UNSET,
) -> ErrorBody | JobDetail | None:
    """Get Job

     Status, progress, timestamps and, once finished, the result of a job of the client.

    Args:
        job_id (str): Job id (32 hex digits).
        units (GetJobUnitsType0 | None | Unset): The result's units; default: the request's (si
            for a simulate). si (default): figures in the SI unit their field names; field: every
            figure field units change as a {value, unit} quantity in its field unit (lengths ft,
            diameters and displacements in, forces lbf, torque ft*lbf, density ppg, stiffness lbf/in;
            Hz, rpm, s and degrees stay numbers) (text).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorBody | JobDetail
    """

    return (
        await asyncio_detailed(
            job_id=job_id,
            client=client,
            units=units,
        )
    ).parsed
