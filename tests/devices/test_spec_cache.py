"""The built-in device descriptions are validated once and then read from the user's cache:
the same models, no validator built, and any change to a file or the schema validated anew."""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from gaitscope._numba_cache import cache_dir
from gaitscope.devices import _registry, _spec_cache
from gaitscope.simulate import simulate


@pytest.fixture
def cache_home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    """An empty cache folder for the descriptions (the built-in ones re-read around it)."""
    home = tmp_path / "cache"
    monkeypatch.setenv("XDG_CACHE_HOME", str(home))
    _registry._builtin_specs.cache_clear()
    yield home / "gaitscope" / _spec_cache.FOLDER
    _registry._builtin_specs.cache_clear()


def test_the_cached_descriptions_are_the_validated_ones(cache_home: Path) -> None:
    validated = _registry.validate_builtin(_registry.builtin_files())
    first = _registry.builtin_devices()  # validates and stores
    assert [p.suffix for p in cache_home.iterdir()] == [".pickle"]
    _registry._builtin_specs.cache_clear()
    cached = _registry.builtin_devices()  # read from the cache
    assert cached == first == validated and "gaitwatch" in cached
    for name, spec in cached.items():
        assert spec.model_dump() == validated[name].model_dump()
        assert spec.model_fields_set == validated[name].model_fields_set


def test_a_changed_description_or_schema_has_another_entry(cache_home: Path) -> None:
    files = _registry.builtin_files()
    key = _spec_cache.cache_key(files)
    changed = [(files[0][0], files[0][1] + "\n# a comment\n"), *files[1:]]
    renamed = [("other.yaml", files[0][1]), *files[1:]]
    assert key is not None
    assert len({key, _spec_cache.cache_key(changed), _spec_cache.cache_key(renamed)}) == 3
    assert _spec_cache.cache_key(list(files)) == key


def test_the_key_follows_the_parsing_and_validation_code(
    cache_home: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A changed YAML parser, validation helper or registry (an editable install keeps its
    version) is another entry, as a changed schema is."""
    files = _registry.builtin_files()
    key = _spec_cache.cache_key(files)
    sources = _spec_cache._code_sources()
    assert key is not None and sources is not None
    assert b"def load_yaml" in sources  # gaitscope/_yaml.py
    assert b"def parse_yaml_model" in sources  # gaitscope/_validation.py
    monkeypatch.setattr(_spec_cache, "_code_sources", lambda: sources + b"# edited")
    assert _spec_cache.cache_key(files) not in (None, key)


def test_no_home_folder_is_no_error(cache_home: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """No ``$XDG_CACHE_HOME`` and no home folder (``Path.home()`` raises): validated as
    without the cache."""

    def no_home() -> Path:
        raise RuntimeError("Could not determine home directory.")

    monkeypatch.delenv("XDG_CACHE_HOME")
    monkeypatch.setattr(Path, "home", staticmethod(no_home))
    assert "gaitwatch" in _registry.builtin_devices()


def test_a_corrupt_entry_is_validated_again_and_replaced(cache_home: Path) -> None:
    key = _spec_cache.cache_key(_registry.builtin_files())
    cache_home.mkdir(parents=True)
    entry = cache_home / f"{key}.pickle"
    entry.write_bytes(b"not a pickle")
    specs = _registry.builtin_devices()
    assert specs == _registry.validate_builtin(_registry.builtin_files())
    assert _spec_cache.load_cached(str(key)) == specs


def test_a_new_entry_removes_the_entries_written_over_30_days_ago(cache_home: Path) -> None:
    """Each upgrade leaves its entry behind: the next writer removes the stale ones and keeps
    the recent ones (another installation's)."""
    cache_home.mkdir(parents=True)
    stale, recent = cache_home / "old-version.pickle", cache_home / "other-install.pickle"
    killed = cache_home / ".old-version.x1y2.tmp"  # a killed writer's temporary file
    days = 24 * 3600
    for entry, age in ((stale, 31), (recent, 29), (killed, 31)):
        entry.write_bytes(b"an entry")
        os.utime(entry, (os.path.getatime(entry), os.path.getmtime(entry) - age * days))
    _registry.builtin_devices()  # validates and stores its own entry
    key = _spec_cache.cache_key(_registry.builtin_files())
    assert sorted(p.name for p in cache_home.iterdir()) == sorted(
        [f"{key}.pickle", "other-install.pickle"]
    )


def test_an_unwritable_cache_is_no_error(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("a file where the cache folder would be")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocker))
    _registry._builtin_specs.cache_clear()
    try:
        assert "gaitwatch" in _registry.builtin_devices()
    finally:
        _registry._builtin_specs.cache_clear()


def test_a_second_process_builds_no_device_validator(tmp_path: Path) -> None:
    """The first ``gaitscope process`` validates the descriptions and keeps them; the next
    one reads them and pydantic builds no validator for the device models."""
    path = tmp_path / "walk.mat"
    simulate("gaitwatch", 12.0, seed=2).write(path, truth=False)
    env = {
        **os.environ,
        "XDG_CACHE_HOME": str(tmp_path / "cache"),
        "NUMBA_CACHE_DIR": str(cache_dir()),  # the kernels as compiled at install
    }
    code = (
        "from gaitscope.cli import run\n"
        f"assert run(['process', {str(path)!r}, '--out', {str(tmp_path / 'w.parquet')!r}, "
        "'--force']) == 0\n"
        "from gaitscope.devices import _spec\n"
        "print(sorted(n for n, m in vars(_spec).items() if isinstance(m, type) and "
        "issubclass(m, _spec._Model) and m.__pydantic_complete__))"
    )
    runs = [
        subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env
        )
        for _ in range(2)
    ]
    assert all(r.returncode == 0 for r in runs), runs[-1].stderr
    assert runs[0].stdout.strip().splitlines()[-1] == "['DeviceSpec']"  # validated once
    assert runs[1].stdout.strip().splitlines()[-1] == "[]"
