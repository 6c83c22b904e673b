"""One exception hierarchy for the whole package.

Library code raises these; only :mod:`petriplan.cli` turns them into messages and exit codes.
Bad input (a :class:`InputError`) is told apart from an internal fault so that a user never sees
a traceback for a mistake in a file or an argument.  Infeasible missions and solver limits are
*statuses* of a result object, not exceptions.
"""

from __future__ import annotations

__all__ = [
    "PetriplanError",
    "InputError",
    "ScenarioError",
    "SpecError",
    "PlanFileError",
    "OptionalDependencyError",
    "EnvironmentFault",
    "InternalError",
]


class PetriplanError(Exception):
    """Base class of every error raised on purpose by petriplan."""


class InputError(PetriplanError, ValueError):
    """Bad input: a file, a field or an argument that is wrong.

    ``source`` names the file (or the option that held the text: ``"spec"``, ``"ltl"``...),
    ``field`` the dotted path of the offending entry inside it (``"regions.Y1[2]"``), and the
    message says what is wrong.
    """

    def __init__(
        self,
        message: str,
        *,
        source: str | None = None,
        field: str | None = None,
        line: int | None = None,
    ):
        self.message = message
        self.source = source
        self.field = field
        self.line = line
        super().__init__(self.__str__())

    def __str__(self) -> str:
        where = []
        if self.source:
            where.append(f"{self.source}:{self.line}" if self.line else str(self.source))
        if self.field:
            where.append(f"field '{self.field}'")
        prefix = ": ".join(where)
        return f"{prefix}: {self.message}" if prefix else self.message


class ScenarioError(InputError):
    """A scenario file that cannot be loaded or does not describe a valid environment."""


class SpecError(InputError):
    """A specification with a syntax error or an unknown name.

    ``column`` is 1-based and points at the offending character of ``text``.
    """

    def __init__(
        self,
        message: str,
        *,
        text: str | None = None,
        column: int | None = None,
        source: str | None = None,
        field: str | None = None,
        line: int | None = None,
    ):
        self.text = text
        self.column = column
        super().__init__(message, source=source, field=field, line=line)

    def __str__(self) -> str:
        base = super().__str__()
        if self.column is not None:
            base = f"{base} (column {self.column})"
            if self.text is not None:
                base += f"\n    {self.text}\n    {' ' * (self.column - 1)}^"
        return base


class PlanFileError(InputError):
    """A plan (or flight) file that cannot be read or does not have the documented format."""


class OptionalDependencyError(PetriplanError, ImportError):
    """A feature needs an optional package that is not installed."""

    def __init__(self, package: str, feature: str, extra: str | None = None):
        self.package = package
        self.feature = feature
        hint = f"pip install 'petriplan[{extra}]'" if extra else f"pip install {package}"
        super().__init__(f"{feature} needs the optional package '{package}' ({hint})")


class EnvironmentFault(PetriplanError, OSError):
    """The environment failed, not the input and not petriplan: a port already in use, a link
    that nobody answers, a device that went away.  The command line exits with code 5."""


class InternalError(PetriplanError, RuntimeError):
    """Something that should never happen: a bug in petriplan, reported as such."""
