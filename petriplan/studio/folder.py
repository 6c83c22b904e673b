"""The studio's folder: the only place it reads scenarios from and writes them to.

A file is named by its bare name (``seed.yaml``), never by a path: a name with a separator, a
``..``, a leading dot or another suffix is refused before the file system is asked, and the
resolved path must still lie inside the folder (symbolic links out of it are refused too).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from petriplan.errors import InputError
from petriplan.files import write_text

__all__ = ["SCENARIO_SUFFIXES", "Folder", "NameRefused"]

#: the scenario files the studio lists, opens and writes
SCENARIO_SUFFIXES = (".yaml", ".yml", ".json")
#: the longest name accepted
MAX_NAME = 200


class NameRefused(InputError):
    """A file name that is not a plain scenario file name of the folder."""


@dataclass(frozen=True)
class Folder:
    """The folder ``root`` (absolute, resolved)."""

    root: Path

    @classmethod
    def at(cls, path: str | os.PathLike[str]) -> Folder:
        root = Path(path).resolve()
        if not root.is_dir():
            raise InputError(f"{path}: not a folder", field="folder")
        return cls(root)

    def path_of(self, name: object) -> Path:
        """The file ``name`` in the folder.

        Raises
        ------
        InputError
            For anything but a plain scenario file name inside the folder.
        """
        if not isinstance(name, str) or not name.strip():
            raise NameRefused("expected a file name", field="name")
        if len(name) > MAX_NAME:
            raise NameRefused(f"a file name has at most {MAX_NAME} characters", field="name")
        bad = ("/", "\\", "\0", ":")
        if any(c in name for c in bad) or name in (".", "..") or name.startswith("."):
            raise NameRefused(
                f"'{name}' is not a plain file name (the studio reads and writes only in its "
                "folder)",
                field="name",
            )
        if not name.lower().endswith(SCENARIO_SUFFIXES):
            raise NameRefused(
                f"'{name}': a scenario file ends in {', '.join(SCENARIO_SUFFIXES)}", field="name"
            )
        path = self.root / name
        resolved = path.resolve()
        if resolved.parent != self.root:
            raise NameRefused(f"'{name}' leads outside the studio's folder", field="name")
        return path

    def listing(self) -> list[dict[str, object]]:
        """The scenario files directly in the folder, by name."""
        out: list[dict[str, object]] = []
        for entry in sorted(self.root.iterdir(), key=lambda p: p.name):
            if entry.name.startswith(".") or not entry.name.lower().endswith(SCENARIO_SUFFIXES):
                continue
            try:
                if entry.resolve().parent != self.root or not entry.is_file():
                    continue
                size = entry.stat().st_size
            except OSError:
                continue
            out.append({"name": entry.name, "size": size})
        return out

    def write(self, name: str, text: str) -> Path:
        """Write ``text`` to ``name`` atomically (a temporary file, then a rename)."""
        path = self.path_of(name)
        write_text(path, text)
        return path
