from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.error_body import ErrorBody
from ...models.imported_case import ImportedCase
from ...models.tubular_import import TubularImport
from ...types import UNSET, File, Response


def _get_kwargs(
    *,
    body: TubularImport | File | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/cases/import",
    }

    if isinstance(body, TubularImport):
        _kwargs["json"] = body.to_dict()

        headers["Content-Type"] = "application/json"
    if isinstance(body, File):
        _kwargs["content"] = body.payload
        headers["Content-Type"] = "application/xml"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ErrorBody | ImportedCase | None:
    if response.status_code == 200:
        response_200 = ImportedCase.from_dict(response.json())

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

    if response.status_code == 503:
        response_503 = ErrorBody.from_dict(response.json())

        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[ErrorBody | ImportedCase]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: TubularImport | File | Unset = UNSET,
) -> Response[ErrorBody | ImportedCase]:
    """Import Case

     A case from a WITSML Tubular (2.0 or 1.4.1.1): the XML itself, which must then carry
    the wellbore and operation (as this service's export does), or JSON {tubular, well}
    with the well data a planning system's tubular lacks. DTDs and entities are refused.

    Args:
        body (TubularImport): A tubular with the well data it does not carry (the JSON form of
            /v1/cases/import).
        body (File):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorBody | ImportedCase]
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
    body: TubularImport | File | Unset = UNSET,
) -> ErrorBody | ImportedCase | None:
    """Import Case

     A case from a WITSML Tubular (2.0 or 1.4.1.1): the XML itself, which must then carry
    the wellbore and operation (as this service's export does), or JSON {tubular, well}
    with the well data a planning system's tubular lacks. DTDs and entities are refused.

    Args:
        body (TubularImport): A tubular with the well data it does not carry (the JSON form of
            /v1/cases/import).
        body (File):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorBody | ImportedCase
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: TubularImport | File | Unset = UNSET,
) -> Response[ErrorBody | ImportedCase]:
    """Import Case

     A case from a WITSML Tubular (2.0 or 1.4.1.1): the XML itself, which must then carry
    the wellbore and operation (as this service's export does), or JSON {tubular, well}
    with the well data a planning system's tubular lacks. DTDs and entities are refused.

    Args:
        body (TubularImport): A tubular with the well data it does not carry (the JSON form of
            /v1/cases/import).
        body (File):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorBody | ImportedCase]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    body: TubularImport | File | Unset = UNSET,
) -> ErrorBody | ImportedCase | None:
    """Import Case

     A case from a WITSML Tubular (2.0 or 1.4.1.1): the XML itself, which must then carry
    the wellbore and operation (as this service's export does), or JSON {tubular, well}
    with the well data a planning system's tubular lacks. DTDs and entities are refused.

    Args:
        body (TubularImport): A tubular with the well data it does not carry (the JSON form of
            /v1/cases/import).
        body (File):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorBody | ImportedCase
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
