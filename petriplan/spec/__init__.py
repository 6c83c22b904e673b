"""Mission specifications: Boolean formulas over regions (temporal logic comes later)."""

from petriplan.spec.boolean import (
    And,
    Const,
    Final,
    Formula,
    Iff,
    Implies,
    Not,
    Or,
    Visit,
    atoms,
    evaluate,
    format_formula,
    parse,
    regions_used,
)
from petriplan.spec.clauses import ClauseForm, to_clauses

__all__ = [
    "And",
    "ClauseForm",
    "Const",
    "Final",
    "Formula",
    "Iff",
    "Implies",
    "Not",
    "Or",
    "Visit",
    "atoms",
    "evaluate",
    "format_formula",
    "parse",
    "regions_used",
    "to_clauses",
]
