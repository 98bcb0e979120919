from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.error_body import ErrorBody
from ...models.job_summary import JobSummary
from ...models.sweep_request import SweepRequest
from ...types import UNSET, Response, Unset


def _get_kwargs(
    *,
    body: SweepRequest,
    cache: bool | Unset = True,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    params: dict[str, Any] = {}

    params["cache"] = cache

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/sweeps",
        "params": params,
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ErrorBody | JobSummary | None:
    if response.status_code == 202:
        response_202 = JobSummary.from_dict(response.json())

        return response_202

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

    if response.status_code == 429:
        response_429 = ErrorBody.from_dict(response.json())

        return response_429

    if response.status_code == 503:
        response_503 = ErrorBody.from_dict(response.json())

        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[ErrorBody | JobSummary]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: SweepRequest,
    cache: bool | Unset = True,
) -> Response[ErrorBody | JobSummary]:
    """Submit Sweep

     Queue a sweep (a vibration map over a grid and/or a Monte Carlo sample); 202 with
    the job's summary and its Location, where its result is read. Progress counts points;
    an identical sweep of the same client is answered from its result, as for /optimize.

    Args:
        cache (bool | Unset): false: run the request afresh, not answered from an identical
            succeeded one (the cache), by this service or its workers. Default: True.
        body (SweepRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorBody | JobSummary]
    """

    kwargs = _get_kwargs(
        body=body,
        cache=cache,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient,
    body: SweepRequest,
    cache: bool | Unset = True,
) -> ErrorBody | JobSummary | None:
    """Submit Sweep

     Queue a sweep (a vibration map over a grid and/or a Monte Carlo sample); 202 with
    the job's summary and its Location, where its result is read. Progress counts points;
    an identical sweep of the same client is answered from its result, as for /optimize.

    Args:
        cache (bool | Unset): false: run the request afresh, not answered from an identical
            succeeded one (the cache), by this service or its workers. Default: True.
        body (SweepRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorBody | JobSummary
    """

    return sync_detailed(
        client=client,
        body=body,
        cache=cache,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: SweepRequest,
    cache: bool | Unset = True,
) -> Response[ErrorBody | JobSummary]:
    """Submit Sweep

     Queue a sweep (a vibration map over a grid and/or a Monte Carlo sample); 202 with
    the job's summary and its Location, where its result is read. Progress counts points;
    an identical sweep of the same client is answered from its result, as for /optimize.

    Args:
        cache (bool | Unset): false: run the request afresh, not answered from an identical
            succeeded one (the cache), by this service or its workers. Default: True.
        body (SweepRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorBody | JobSummary]
    """

    kwargs = _get_kwargs(
        body=body,
        cache=cache,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: SweepRequest,
    cache: bool | Unset = True,
) -> ErrorBody | JobSummary | None:
    """Submit Sweep

     Queue a sweep (a vibration map over a grid and/or a Monte Carlo sample); 202 with
    the job's summary and its Location, where its result is read. Progress counts points;
    an identical sweep of the same client is answered from its result, as for /optimize.

    Args:
        cache (bool | Unset): false: run the request afresh, not answered from an identical
            succeeded one (the cache), by this service or its workers. Default: True.
        body (SweepRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorBody | JobSummary
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
            cache=cache,
        )
    ).parsed
