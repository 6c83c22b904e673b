"""Reading a whole text file with one clear error for each way it can fail."""

from __future__ import annotations

import os
from pathlib import Path

from petriplan.errors import InputError

__all__ = ["read_text"]


def read_text(
    path: str | os.PathLike[str],
    error: type[InputError] = InputError,
    *,
    encoding: str = "utf-8",
    field: str | None = None,
) -> str:
    """The whole text of ``path``.

    Parameters
    ----------
    path : str or path-like
        The file.
    error : type of InputError
        The class raised when the file cannot be read.
    encoding : str
        Its encoding.
    field : str, optional
        The field of the error (the option that named the file).

    Raises
    ------
    InputError
        (``error``) naming the file: "file not found", "is a folder, not a file", "not a text
        file in <encoding> (byte N is not <encoding>: reason)" or "cannot read the file: why".
    """
    source = str(path)
    try:
        return Path(path).read_text(encoding=encoding)
    except FileNotFoundError:
        raise error("file not found", source=source, field=field) from None
    except IsADirectoryError:
        raise error("is a folder, not a file", source=source, field=field) from None
    except UnicodeDecodeError as exc:
        name = encoding.upper()
        raise error(
            f"not a text file in {name} (byte {exc.start} is not {name}: {exc.reason})",
            source=source,
            field=field,
        ) from None
    except OSError as exc:
        raise error(
            f"cannot read the file: {exc.strerror or exc}", source=source, field=field
        ) from None
