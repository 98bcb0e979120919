from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.error_body import ErrorBody
from ...models.job_page import JobPage
from ...models.list_jobs_kind_type_0 import ListJobsKindType0
from ...models.list_jobs_status_type_0 import ListJobsStatusType0
from ...types import UNSET, Response, Unset


def _get_kwargs(
    *,
    limit: int | Unset = 50,
    offset: int | Unset = 0,
    status: ListJobsStatusType0 | None | Unset = UNSET,
    kind: ListJobsKindType0 | None | Unset = UNSET,
    owner: None | str | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    params["limit"] = limit

    params["offset"] = offset

    json_status: None | str | Unset
    if isinstance(status, Unset):
        json_status = UNSET
    elif isinstance(status, str):
        json_status = status
    else:
        json_status = status
    params["status"] = json_status

    json_kind: None | str | Unset
    if isinstance(kind, Unset):
        json_kind = UNSET
    elif isinstance(kind, str):
        json_kind = kind
    else:
        json_kind = kind
    params["kind"] = json_kind

    json_owner: None | str | Unset
    if isinstance(owner, Unset):
        json_owner = UNSET
    else:
        json_owner = owner
    params["owner"] = json_owner

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/jobs",
        "params": params,
    }

    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ErrorBody | JobPage | None:
    if response.status_code == 200:
        response_200 = JobPage.from_dict(response.json())

        return response_200

    if response.status_code == 401:
        response_401 = ErrorBody.from_dict(response.json())

        return response_401

    if response.status_code == 403:
        response_403 = ErrorBody.from_dict(response.json())

        return response_403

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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[ErrorBody | JobPage]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    limit: int | Unset = 50,
    offset: int | Unset = 0,
    status: ListJobsStatusType0 | None | Unset = UNSET,
    kind: ListJobsKindType0 | None | Unset = UNSET,
    owner: None | str | Unset = UNSET,
) -> Response[ErrorBody | JobPage]:
    """List Jobs

     The client's jobs (an admin's: everyone's, or ``owner``'s) newest first, one page at
    a time, with the total count.

    Args:
        limit (int | Unset): Page size (count). Default: 50.
        offset (int | Unset): Jobs to skip (count). Default: 0.
        status (ListJobsStatusType0 | None | Unset): Only jobs of this status.
        kind (ListJobsKindType0 | None | Unset): Only jobs of this kind.
        owner (None | str | Unset): Only jobs of this client (text): an admin's filter; a client
            may name only itself (403 otherwise).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorBody | JobPage]
    """

    kwargs = _get_kwargs(
        limit=limit,
        offset=offset,
        status=status,
        kind=kind,
        owner=owner,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient,
    limit: int | Unset = 50,
    offset: int | Unset = 0,
    status: ListJobsStatusType0 | None | Unset = UNSET,
    kind: ListJobsKindType0 | None | Unset = UNSET,
    owner: None | str | Unset = UNSET,
) -> ErrorBody | JobPage | None:
    """List Jobs

     The client's jobs (an admin's: everyone's, or ``owner``'s) newest first, one page at
    a time, with the total count.

    Args:
        limit (int | Unset): Page size (count). Default: 50.
        offset (int | Unset): Jobs to skip (count). Default: 0.
        status (ListJobsStatusType0 | None | Unset): Only jobs of this status.
        kind (ListJobsKindType0 | None | Unset): Only jobs of this kind.
        owner (None | str | Unset): Only jobs of this client (text): an admin's filter; a client
            may name only itself (403 otherwise).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorBody | JobPage
    """

    return sync_detailed(
        client=client,
        limit=limit,
        offset=offset,
        status=status,
        kind=kind,
        owner=owner,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    limit: int | Unset = 50,
    offset: int | Unset = 0,
    status: ListJobsStatusType0 | None | Unset = UNSET,
    kind: ListJobsKindType0 | None | Unset = UNSET,
    owner: None | str | Unset = UNSET,
) -> Response[ErrorBody | JobPage]:
    """List Jobs

     The client's jobs (an admin's: everyone's, or ``owner``'s) newest first, one page at
    a time, with the total count.

    Args:
        limit (int | Unset): Page size (count). Default: 50.
        offset (int | Unset): Jobs to skip (count). Default: 0.
        status (ListJobsStatusType0 | None | Unset): Only jobs of this status.
        kind (ListJobsKindType0 | None | Unset): Only jobs of this kind.
        owner (None | str | Unset): Only jobs of this client (text): an admin's filter; a client
            may name only itself (403 otherwise).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorBody | JobPage]
    """

    kwargs = _get_kwargs(
        limit=limit,
        offset=offset,
        status=status,
        kind=kind,
        owner=owner,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    limit: int | Unset = 50,
    offset: int | Unset = 0,
    status: ListJobsStatusType0 | None | Unset = UNSET,
    kind: ListJobsKindType0 | None | Unset = UNSET,
    owner: None | str | Unset = UNSET,
) -> ErrorBody | JobPage | None:
    """List Jobs

     The client's jobs (an admin's: everyone's, or ``owner``'s) newest first, one page at
    a time, with the total count.

    Args:
        limit (int | Unset): Page size (count). Default: 50.
        offset (int | Unset): Jobs to skip (count). Default: 0.
        status (ListJobsStatusType0 | None | Unset): Only jobs of this status.
        kind (ListJobsKindType0 | None | Unset): Only jobs of this kind.
        owner (None | str | Unset): Only jobs of this client (text): an admin's filter; a client
            may name only itself (403 otherwise).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorBody | JobPage
    """

    return (
        await asyncio_detailed(
            client=client,
            limit=limit,
            offset=offset,
            status=status,
            kind=kind,
            owner=owner,
        )
    ).parsed
