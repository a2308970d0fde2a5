"""Plugins of one entry-point group, discovered lazily (the registries of algorithm families).

A :class:`PluginTable` loads every entry point of its group the first time it is asked,
turns each loaded object into the registry's info type, and keeps a message for each plugin
that could not be loaded or reuses a built-in's name (a broken plugin never breaks the
built-ins: it warns and is left out).
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Mapping
from importlib.metadata import entry_points
from typing import Any, Generic, TypeVar

T = TypeVar("T")


class PluginTable(Generic[T]):
    """The plugins of entry-point group ``group``.

    Parameters
    ----------
    group
        Entry-point group (``gaitscope.orientation``, ``gaitscope.gait``).
    kind
        What the messages call a plugin ("orientation plugin").
    builtins
        Returns the built-in infos by name (their names may not be reused).
    convert
        ``convert(loaded, entry_point_name, source) -> info``; raises for an unusable object.
    name_of
        The info's name.
    on_discover
        Called after every discovery (the first and each reload): a registry's generation
        counter is bumped there, so caches keyed by it forget what the old plugins gave.
    """

    def __init__(
        self,
        group: str,
        kind: str,
        builtins: Callable[[], Mapping[str, T]],
        convert: Callable[[Any, str, str], T],
        name_of: Callable[[T], str],
        on_discover: Callable[[], None] | None = None,
    ) -> None:
        self.group, self.kind = group, kind
        self._builtins, self._convert, self._name_of = builtins, convert, name_of
        self._on_discover = on_discover
        self._found: dict[str, T] | None = None
        self._errors: list[str] = []

    def get(self) -> dict[str, T]:
        """The plugins by name (discovered on the first call)."""
        found = self._found
        if found is None:
            self._errors.clear()
            found = self._discover(entry_points(group=self.group))
            if self._on_discover is not None:
                self._on_discover()
            self._found = found
        return found

    def reload(self) -> list[T]:
        """Forget the discovered plugins and look for them again; return the ones found."""
        self._found = None
        return list(self.get().values())

    def errors(self) -> list[str]:
        """Messages about plugins that could not be loaded (empty when all loaded)."""
        self.get()
        return list(self._errors)

    def _discover(self, eps: Any) -> dict[str, T]:
        found: dict[str, T] = {}
        builtins = self._builtins()
        for ep in eps:
            source = getattr(getattr(ep, "dist", None), "name", None) or ep.value
            try:
                info = self._convert(ep.load(), ep.name, str(source))
            except Exception as exc:  # a broken plugin must not break the built-ins
                message = f"{self.kind} {ep.name!r} ({ep.value}) could not be loaded: {exc}"
            else:
                name = self._name_of(info)
                if name not in builtins and name not in found:
                    found[name] = info
                    continue
                message = f"{self.kind} {ep.name!r} ({ep.value}) reuses the name {name!r}; ignored"
            self._errors.append(message)
            warnings.warn(message, RuntimeWarning, stacklevel=4)
        return found
