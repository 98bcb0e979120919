"""Bounded caches: least recently used entries dropped past a count and a bytes budget.

A small OrderedDict class rather than a dependency: cachetools' LRUCache bounds one
measure (a count or a sum of sizes) with a fixed maxsize, and these caches need both,
re-limited when the service configures a process. Dropping an entry only forgets it: a caller that
holds the value keeps using it.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Callable, Hashable
from dataclasses import dataclass
from typing import Generic, TypeVar

MIB = 1024 * 1024

V = TypeVar("V")


@dataclass(frozen=True)
class CacheLimits:
    """Bounds of the built models of a process and of each model's IDAS integrators
    (model/build.py): counts, and bytes as the entries' estimates."""

    models: int = 8
    model_bytes: int = 512 * MIB
    integrators: int = 16  # per built model
    integrator_bytes: int = 128 * MIB  # per built model


class LruCache(Generic[V]):
    """At most `max_entries` entries and `max_bytes` (None: no bound) of their sizes, the
    least recently used (put or got) dropped first; an entry larger than `max_bytes` alone
    is returned but not kept."""

    def __init__(self, max_entries: int, max_bytes: int | None = None) -> None:
        self._entries: OrderedDict[Hashable, tuple[V, int]] = OrderedDict()
        self._lock = threading.Lock()
        self.nbytes = 0  # the sum of the kept entries' sizes
        self.limit(max_entries, max_bytes)

    def limit(self, max_entries: int, max_bytes: int | None = None) -> None:
        """New bounds, dropping the least recently used entries past them."""
        if max_entries < 0 or (max_bytes is not None and max_bytes < 0):
            raise ValueError(f"cache bounds must not be negative: {max_entries}, {max_bytes}")
        with self._lock:
            self.max_entries, self.max_bytes = max_entries, max_bytes
            self._evict()

    def get(self, key: Hashable) -> V | None:
        """The entry of key, now the most recently used; None if not kept."""
        with self._lock:
            if key not in self._entries:
                return None
            self._entries.move_to_end(key)
            return self._entries[key][0]

    def put(self, key: Hashable, value: V, nbytes: int = 0) -> None:
        """Keep value (estimated at nbytes) as the most recently used entry."""
        with self._lock:
            if key in self._entries:
                self.nbytes -= self._entries.pop(key)[1]
            if self.max_bytes is not None and nbytes > self.max_bytes:
                return  # kept, it would drop every other entry and still pass the bound
            self._entries[key] = (value, nbytes)
            self.nbytes += nbytes
            self._evict()

    def get_or_put(self, key: Hashable, make: Callable[[], V], size: Callable[[V], int]) -> V:
        """The entry of key, else make() kept at size(value) bytes."""
        value = self.get(key)
        if value is None:
            value = make()
            self.put(key, value, size(value))
        return value

    def values(self) -> list[V]:
        with self._lock:
            return [value for value, _ in self._entries.values()]

    def clear(self) -> None:
        with self._lock:
            self._entries.clear()
            self.nbytes = 0

    def __len__(self) -> int:
        return len(self._entries)

    def __contains__(self, key: Hashable) -> bool:
        return key in self._entries

    def _evict(self) -> None:
        over_bytes = self.max_bytes is not None and self.nbytes > self.max_bytes
        while self._entries and (len(self._entries) > self.max_entries or over_bytes):
            self.nbytes -= self._entries.popitem(last=False)[1][1]
            over_bytes = self.max_bytes is not None and self.nbytes > self.max_bytes
