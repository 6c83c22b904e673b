"""The bottom layer next to :mod:`petriplan.errors`: files read safely, files written atomically.

* :func:`read_text` (:mod:`~petriplan.files.text`): a text file, with an error that names it;
* :func:`load_document` / :func:`read_document` (:mod:`~petriplan.files.documents`): YAML or
  JSON through one bounded reader (size, depth, aliases, repeated keys);
* :func:`write_text` / :func:`atomic_path` / :func:`write_with` (:mod:`~petriplan.files.atomic`):
  a temporary file in the target's directory, then a rename, so nothing is left half-written.
"""

from petriplan.files.atomic import atomic_path, write_text, write_with
from petriplan.files.documents import Lines, load_document, read_document
from petriplan.files.text import read_text

__all__ = [
    "Lines",
    "atomic_path",
    "load_document",
    "read_document",
    "read_text",
    "write_text",
    "write_with",
]
