"""Atomic file writes: write to a temporary file beside the target, then rename.

A reader never sees a half-written file, and a failed write leaves the old file (if any) intact.
"""

from __future__ import annotations

import contextlib
import errno
import os
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import IO

from petriplan.errors import EnvironmentFault, InputError, PetriplanError


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _write_error(target: Path, exc: OSError) -> PetriplanError:
    """The error a user sees for an OSError while writing ``target``: the environment's fault
    for a full disk or an I/O error (exit 5), bad input (the path, exit 2) otherwise."""
    reason = exc.strerror or str(exc) or type(exc).__name__
    message = f"cannot write {target}: {reason}"
    if exc.errno in _ENVIRONMENT_ERRNOS:
        return EnvironmentFault(message)
    return InputError(message)


#: errno values that say the machine failed, not the path the user gave.
_ENVIRONMENT_ERRNOS = frozenset(
    getattr(errno, name) for name in ("ENOSPC", "EDQUOT", "EIO") if hasattr(errno, name)
)


@contextlib.contextmanager
def atomic_path(target: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path in the target's folder; rename it onto ``target`` on success.

    The temporary name keeps the target's suffix, so writers that pick a format from the
    extension (matplotlib's ``savefig``) still do the right thing; the temporary file is
    removed whatever happens.

    Parameters
    ----------
    target : str or path-like
        The file to write.

    Yields
    ------
    Path
        The temporary file to write instead.

    Raises
    ------
    InputError
        For an :class:`OSError` while creating, writing or renaming (a read-only folder), or a
        target that is a folder or not a regular file; names ``target``.
    EnvironmentFault
        For a full disk or an I/O error.
    """
    target = Path(target)
    folder = target.parent if str(target.parent) else Path(".")
    if target.exists() and not target.is_file():
        # renaming onto a device (/dev/null), a pipe or a folder would replace it, as root
        what = "a folder" if target.is_dir() else "not a regular file"
        raise InputError(f"cannot write {target}: it is {what}")
    try:
        fd, tmp = tempfile.mkstemp(
            prefix=f".{target.name}.", suffix=f".tmp{target.suffix}", dir=folder
        )
    except OSError as exc:
        raise _write_error(target, exc) from None
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        os.chmod(tmp_path, 0o666 & ~_umask())  # mkstemp makes 0600; give the usual file mode
        yield tmp_path
        os.replace(tmp_path, target)
    except BaseException as exc:
        with contextlib.suppress(OSError):
            tmp_path.unlink()
        if isinstance(exc, OSError) and not isinstance(exc, PetriplanError):
            raise _write_error(target, exc) from exc
        raise


def write_text(target: str | os.PathLike[str], text: str, encoding: str = "utf-8") -> None:
    """Write ``text`` to ``target`` atomically (see :func:`atomic_path`).

    Raises
    ------
    InputError, EnvironmentFault
        As :func:`atomic_path`.
    """
    with atomic_path(target) as tmp, open(tmp, "w", encoding=encoding, newline="\n") as fh:
        fh.write(text)
        fh.flush()
        os.fsync(fh.fileno())


def write_with(target: str | os.PathLike[str], writer: Callable[[IO[str]], None]) -> None:
    """Call ``writer(fh)`` on a temporary text file, then move it onto ``target``."""
    with atomic_path(target) as tmp, open(tmp, "w", encoding="utf-8", newline="\n") as fh:
        writer(fh)
        fh.flush()
        os.fsync(fh.fileno())
