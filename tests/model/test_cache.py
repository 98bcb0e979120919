"""The bounded LRU cache (model/cache.py): count and bytes bounds, recency on a hit."""

from __future__ import annotations

import pytest

from model.cache import LruCache


def _filled(cache: LruCache, keys: str, nbytes: int = 0) -> LruCache:
    for key in keys:
        cache.put(key, key.upper(), nbytes)
    return cache


def test_the_count_bound_drops_the_least_recently_used():
    cache = _filled(LruCache(2), "abc")
    assert "a" not in cache and cache.get("b") == "B" and cache.get("c") == "C"
    assert cache.get("a") is None and len(cache) == 2


def test_a_hit_makes_an_entry_the_most_recent():
    cache = _filled(LruCache(2), "ab")
    assert cache.get("a") == "A"
    cache.put("c", "C")
    assert "a" in cache and "b" not in cache


def test_the_bytes_bound_drops_until_the_sizes_fit():
    cache = _filled(LruCache(10, max_bytes=100), "abc", nbytes=40)
    assert "a" not in cache and "b" in cache and "c" in cache and cache.nbytes == 80
    cache.put("b", "B", 90)  # a bigger estimate of the same key drops the others
    assert list(cache.values()) == ["B"] and cache.nbytes == 90


def test_an_entry_over_the_bytes_bound_is_not_kept_and_drops_nothing():
    cache = _filled(LruCache(10, max_bytes=100), "ab", nbytes=40)
    made = cache.get_or_put("z", lambda: "Z", size=lambda value: 101)
    assert made == "Z" and "z" not in cache and len(cache) == 2 and cache.nbytes == 80


def test_get_or_put_makes_once_and_a_new_limit_evicts_at_once():
    cache, calls = LruCache(3), []

    def make() -> str:
        calls.append(1)
        return "V"

    for _ in range(3):
        assert cache.get_or_put("k", make, size=len) == "V"
    assert len(calls) == 1 and cache.nbytes == 1
    _filled(cache, "ab")
    cache.limit(1)
    assert list(cache.values()) == ["B"]
    cache.limit(0)
    assert len(cache) == 0 and cache.nbytes == 0
    with pytest.raises(ValueError, match="must not be negative"):
        cache.limit(-1)
