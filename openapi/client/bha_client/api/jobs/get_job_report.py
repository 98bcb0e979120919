from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.error_body import ErrorBody
from ...models.get_job_report_format_type_0 import GetJobReportFormatType0
from ...models.get_job_report_units_type_0 import GetJobReportUnitsType0
from ...types import UNSET, Response, Unset


def _get_kwargs(
    job_id: str,
    *,
    format_: GetJobReportFormatType0 | None | Unset = UNSET,
    units: GetJobReportUnitsType0 | None | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_format_: None | str | Unset
    if isinstance(format_, Unset):
        json_format_ = UNSET
    elif isinstance(format_, str):
        json_format_ = format_
    else:
        json_format_ = format_
    params["format"] = json_format_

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
        "url": "/v1/jobs/{job_id}/report".format(
            job_id=quote(str(job_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ErrorBody | str | None:
    if response.status_code == 200:
        response_200 = response.text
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

    if response.status_code == 409:
        response_409 = ErrorBody.from_dict(response.json())

        return response_409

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

    if response.status_code == 504:
        response_504 = ErrorBody.from_dict(response.json())

        return response_504

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[ErrorBody | str]:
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
    format_: GetJobReportFormatType0 | None | Unset = UNSET,
    units: GetJobReportUnitsType0 | None | Unset = UNSET,
) -> Response[ErrorBody | str]:
    """Get Job Report

     The design report of a finished simulation, optimization or sweep (figures and
    tables), rendered in a report process (BHA_REPORT_PROCESSES) within
    BHA_REPORT_TIME_LIMIT_S, once per job, format and units (then from a cache).

    Args:
        job_id (str): Job id (32 hex digits).
        format_ (GetJobReportFormatType0 | None | Unset): html or pdf; without it, the Accept
            header decides (html default).
        units (GetJobReportUnitsType0 | None | Unset): The tables' units: si, or field (the field
            unit first, SI after it: '8.000 in (203.2 mm)'); default: the request's (si for a
            simulate).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorBody | str]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
        format_=format_,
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
    format_: GetJobReportFormatType0 | None | Unset = UNSET,
    units: GetJobReportUnitsType0 | None | Unset = UNSET,
) -> ErrorBody | str | None:
    """Get Job Report

     The design report of a finished simulation, optimization or sweep (figures and
    tables), rendered in a report process (BHA_REPORT_PROCESSES) within
    BHA_REPORT_TIME_LIMIT_S, once per job, format and units (then from a cache).

    Args:
        job_id (str): Job id (32 hex digits).
        format_ (GetJobReportFormatType0 | None | Unset): html or pdf; without it, the Accept
            header decides (html default).
        units (GetJobReportUnitsType0 | None | Unset): The tables' units: si, or field (the field
            unit first, SI after it: '8.000 in (203.2 mm)'); default: the request's (si for a
            simulate).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorBody | str
    """

    return sync_detailed(
        job_id=job_id,
        client=client,
        format_=format_,
        units=units,
    ).parsed


async def asyncio_detailed(
    job_id: str,
    *,
    client: AuthenticatedClient,
    format_: GetJobReportFormatType0 | None | Unset = UNSET,
    units: GetJobReportUnitsType0 | None | Unset = UNSET,
) -> Response[ErrorBody | str]:
    """Get Job Report

     The design report of a finished simulation, optimization or sweep (figures and
    tables), rendered in a report process (BHA_REPORT_PROCESSES) within
    BHA_REPORT_TIME_LIMIT_S, once per job, format and units (then from a cache).

    Args:
        job_id (str): Job id (32 hex digits).
        format_ (GetJobReportFormatType0 | None | Unset): html or pdf; without it, the Accept
            header decides (html default).
        units (GetJobReportUnitsType0 | None | Unset): The tables' units: si, or field (the field
            unit first, SI after it: '8.000 in (203.2 mm)'); default: the request's (si for a
            simulate).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorBody | str]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
        format_=format_,
        units=units,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    job_id: str,
    *,
    client: AuthenticatedClient,
    format_: GetJobReportFormatType0 | None | Unset = UNSET,
    units: GetJobReportUnitsType0 | None | Unset = UNSET,
) -> ErrorBody | str | None:
    """Get Job Report

     The design report of a finished simulation, optimization or sweep (figures and
    tables), rendered in a report process (BHA_REPORT_PROCESSES) within
    BHA_REPORT_TIME_LIMIT_S, once per job, format and units (then from a cache).

    Args:
        job_id (str): Job id (32 hex digits).
        format_ (GetJobReportFormatType0 | None | Unset): html or pdf; without it, the Accept
            header decides (html default).
        units (GetJobReportUnitsType0 | None | Unset): The tables' units: si, or field (the field
            unit first, SI after it: '8.000 in (203.2 mm)'); default: the request's (si for a
            simulate).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorBody | str
    """

    return (
        await asyncio_detailed(
            job_id=job_id,
            client=client,
            format_=format_,
            units=units,
        )
    ).parsed
