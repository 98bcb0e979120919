from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.case import Case
from ...models.error_body import ErrorBody
from ...models.simulation_result import SimulationResult
from ...types import Response


def _get_kwargs(
    *,
    body: Case,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/simulate",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ErrorBody | SimulationResult | None:
    if response.status_code == 200:
        response_200 = SimulationResult.from_dict(response.json())

        return response_200

    if response.status_code == 401:
        response_401 = ErrorBody.from_dict(response.json())

        return response_401

    if response.status_code == 413:
        response_413 = ErrorBody.from_dict(response.json())

        return response_413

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
) -> Response[ErrorBody | SimulationResult]:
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
) -> Response[ErrorBody | SimulationResult]:
    """Simulate

     Simulate a case document: the result document of MODEL.md (contact, bit force, ...).

    The result is kept as a job of kind simulate: its id is in Content-Location
    (/v1/jobs/{id}) and its report's address in Link (rel="report").

    Args:
        body (Case): A drillstring case: wellbore, string from the bit upward, operation and
            settings.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorBody | SimulationResult]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient,
    body: Case,
) -> ErrorBody | SimulationResult | None:
    """Simulate

     Simulate a case document: the result document of MODEL.md (contact, bit force, ...).

    The result is kept as a job of kind simulate: its id is in Content-Location
    (/v1/jobs/{id}) and its report's address in Link (rel="report").

    Args:
        body (Case): A drillstring case: wellbore, string from the bit upward, operation and
            settings.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorBody | SimulationResult
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: Case,
) -> Response[ErrorBody | SimulationResult]:
    """Simulate

     Simulate a case document: the result document of MODEL.md (contact, bit force, ...).

    The result is kept as a job of kind simulate: its id is in Content-Location
    (/v1/jobs/{id}) and its report's address in Link (rel="report").

    Args:
        body (Case): A drillstring case: wellbore, string from the bit upward, operation and
            settings.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorBody | SimulationResult]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: Case,
) -> ErrorBody | SimulationResult | None:
    """Simulate

     Simulate a case document: the result document of MODEL.md (contact, bit force, ...).

    The result is kept as a job of kind simulate: its id is in Content-Location
    (/v1/jobs/{id}) and its report's address in Link (rel="report").

    Args:
        body (Case): A drillstring case: wellbore, string from the bit upward, operation and
            settings.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorBody | SimulationResult
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
