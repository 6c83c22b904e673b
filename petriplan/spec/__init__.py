"""Mission specifications over regions: Boolean formulas (:mod:`~petriplan.spec.boolean`, in
clause form by :mod:`~petriplan.spec.clauses`), LTL (:mod:`~petriplan.spec.ltl`, with Spot),
regular expressions (:mod:`~petriplan.spec.regex`) and Büchi automata
(:mod:`~petriplan.spec.automata`, read and written in the HOA format by
:mod:`~petriplan.spec.hoa`)."""

from petriplan.spec.boolean import (
    And,
    Const,
    Count,
    Final,
    Formula,
    Iff,
    Implies,
    Not,
    Or,
    Visit,
    atoms,
    canonical_counts,
    evaluate,
    evaluate_team,
    format_formula,
    parse,
    regions_used,
    selectors_used,
)
from petriplan.spec.clauses import ClauseForm, to_clauses

__all__ = [
    "And",
    "ClauseForm",
    "Const",
    "Count",
    "Final",
    "Formula",
    "Iff",
    "Implies",
    "Not",
    "Or",
    "Visit",
    "atoms",
    "canonical_counts",
    "evaluate",
    "evaluate_team",
    "format_formula",
    "parse",
    "regions_used",
    "selectors_used",
    "to_clauses",
]
