"""numba's cache folder is keyed by the kernel modules' sources (gaitscope._numba_cache): a
changed kernel module, caller or callee, means a fresh folder; the installation's entries
under older keys are pruned; clear() finds them under every key."""

from __future__ import annotations

import hashlib
from collections.abc import Iterator
from pathlib import Path

import pytest
from numba.core.caching import _CacheLocator

from gaitscope import _numba_cache as cache


@pytest.fixture
def package(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    """A package of two kernel modules (one calling the other's kernel) and a plain one,
    in place of GaitScope's, with the cache's root under tmp_path."""
    root = tmp_path / "pkg"
    (root / "sub").mkdir(parents=True)
    (root / "__pycache__").mkdir()
    (root / "callee.py").write_text("from numba import njit\n@njit(cache=True)\ndef f(x): ...\n")
    (root / "sub" / "caller.py").write_text("from ..callee import f\n\n@njit\ndef g(x): ...\n")
    (root / "plain.py").write_text('"""Mentions @njit in its text only."""\n')
    (root / "__pycache__" / "stale.py").write_text("\n@njit\n")
    monkeypatch.setattr(cache, "PACKAGE", root)
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "cache"))
    cache._package_modules.cache_clear()
    yield root
    cache._package_modules.cache_clear()


def _key() -> str:
    cache._package_modules.cache_clear()
    return cache.sources_key()


def test_the_key_is_the_digest_of_the_kernel_modules_paths_and_contents(package: Path) -> None:
    digest = hashlib.sha256()
    for rel in ("callee.py", "sub/caller.py"):  # path order; plain.py and __pycache__ left out
        digest.update(rel.encode() + b"\0" + hashlib.sha256((package / rel).read_bytes()).digest())
    assert _key() == digest.hexdigest()[:16]
    assert cache.cache_dir() == package.parent / "cache" / f"kernels-{_key()}"


def test_any_kernel_modules_change_and_only_that_changes_the_key(package: Path) -> None:
    first = _key()
    (package / "plain.py").write_text("x = 1\n")  # not a kernel module
    (package / "__pycache__" / "stale.py").write_text("\n@njit\ndef h(): ...\n")
    assert _key() == first
    callee = package / "callee.py"
    callee.write_text(callee.read_text() + "# changed\n")  # the callee alone changed
    second = _key()
    assert second != first
    (package / "other.py").write_text("@njit\ndef k(): ...\n")  # a new kernel module
    assert _key() not in (first, second)


def test_the_entry_names_are_numbas(package: Path) -> None:
    for folder in (package, package / "sub"):
        assert cache.entry_name(folder) == _CacheLocator.get_suitable_cache_subpath(
            str(folder / "x.py")
        )


def test_a_keyed_folder_is_recognised_by_its_name() -> None:
    assert cache.is_keyed("kernels-0123456789abcdef")
    for name in ("kernels-0123456789abcde", "kernels-0123456789abcdeF", "kernels_0123456789abcdef"):
        assert not cache.is_keyed(name)


def test_a_keyed_numba_cache_dir_names_its_root(
    package: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "cache" / "kernels-0123456789abcdef"))
    assert cache.root_dir() == tmp_path / "cache"
    monkeypatch.delenv("NUMBA_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache.root_dir() == tmp_path / "xdg" / "gaitscope" / "numba"


def test_a_new_key_prunes_the_installations_older_entries_only(package: Path) -> None:
    root = cache.root_dir()
    mine, other = cache.entry_name(package / "sub"), "sub_" + "0" * 40
    old, shared = root / "kernels-000000000000000a", root / "kernels-000000000000000b"
    orphan = root / "kernels-000000000000000c"  # only another package's kernels, no owner
    for folder in (old / mine, shared / mine, shared / other, root / mine, root / other):
        folder.mkdir(parents=True)
    (orphan / "numba_pkg_0123").mkdir(parents=True)
    (shared / "owner-0000000000000000").touch()  # another installation uses this key
    current = cache.cache_dir()
    current.mkdir()
    assert cache.installation_entries() == sorted([root / mine, old / mine, shared / mine])
    assert cache.prune(current) == sorted([root / mine, old / mine, shared / mine])
    # Unmarked keyed folders go; another installation's entries stay, in the root too.
    assert sorted(p.name for p in root.iterdir()) == sorted([other, shared.name, current.name])
    assert sorted(p.name for p in shared.iterdir()) == sorted([other, "owner-0000000000000000"])
    (old / mine).mkdir(parents=True)  # written since by an older process of these sources
    assert cache.prune(current) == []  # once per key: the mark says this one is pruned
    assert cache.clear() == [old / mine]
    # clear(): the installation's entries and marks; the keyed folders left empty go.
    assert not old.exists() and not current.exists() and (root / other).is_dir()
    assert shared.is_dir()
