"""numba's cache folder is keyed by the kernel modules' sources (gaitscope._numba_cache): a
changed kernel module, caller or callee, means a fresh folder; the installation's entries
under older keys are pruned; clear() finds them under every key."""

from __future__ import annotations

import hashlib
import sys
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


@pytest.mark.parametrize(
    "source",
    [
        "@njit(cache=True)\ndef f(x): ...\n",
        "import numba\n@numba.njit\ndef f(x): ...\n",
        "class A:\n    @njit\n    def f(x): ...\n",
        "@jit(nopython=True)\ndef f(x): ...\n",
        "@vectorize(['f8(f8)'])\ndef f(x): ...\n",
        "def f(x): ...\ng = njit(cache=True)(f)\n",
    ],
)
def test_every_way_of_making_a_kernel_marks_a_kernel_module(package: Path, source: str) -> None:
    before = _key()
    (package / "plain.py").write_text(source)
    assert _key() != before


@pytest.fixture
def numba_config_untouched(monkeypatch: pytest.MonkeyPatch) -> None:
    """apply() would make this process's numba read the test's folder again (and keep it
    after the test): hide numba's config module from it for the test."""
    monkeypatch.setitem(sys.modules, "numba.core.config", None)  # type: ignore[arg-type]


@pytest.mark.usefixtures("numba_config_untouched")
def test_a_root_the_user_chose_keeps_other_folders(
    package: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """$NUMBA_CACHE_DIR set by the user: their own kernels' folders (keyed-looking or not)
    stay; only this installation's entries under older keys go."""
    root = cache.root_dir()
    mine = cache.entry_name(package / "sub")
    old, foreign = root / "kernels-000000000000000a", root / "kernels-000000000000000c"
    (old / mine).mkdir(parents=True)
    (foreign / "mine_0123").mkdir(parents=True)  # no owner mark: not GaitScope's
    cache.apply()
    assert (foreign / "mine_0123").is_dir() and not (old / mine).exists()
    assert Path(cache.os.environ["NUMBA_CACHE_DIR"]) == cache.cache_dir()


@pytest.mark.usefixtures("numba_config_untouched")
def test_an_unusable_root_falls_back_to_a_keyed_temporary_folder(
    package: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The root is a file: numba is never left to its own unkeyed folders (where a changed
    callee would go unnoticed), but pointed at a keyed folder in the temporary directory."""
    blocked = tmp_path / "blocked"
    blocked.write_text("")
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(blocked))
    monkeypatch.setattr(cache, "_fallback_root", lambda: tmp_path / "fallback")
    cache.apply()
    chosen = Path(cache.os.environ["NUMBA_CACHE_DIR"])
    assert chosen == tmp_path / "fallback" / cache.cache_dir().name and chosen.is_dir()


def test_pruning_marks_the_new_folder_before_removing_orphans(package: Path) -> None:
    """Another installation pruning at the same moment must not take a folder just made for
    an orphan: the owner mark is written before this prune removes anything."""
    current = cache.cache_dir()
    current.mkdir(parents=True)
    seen: list[bool] = []
    real = cache._remove

    def watching(*args: object, **kwargs: object) -> None:
        seen.append(any(current.glob("owner-*")))
        real(*args, **kwargs)  # type: ignore[arg-type]

    cache._remove = watching  # type: ignore[assignment]
    try:
        cache.prune(current)
    finally:
        cache._remove = real  # type: ignore[assignment]
    assert seen == [True]
