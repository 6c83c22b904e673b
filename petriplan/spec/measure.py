"""Height and size of the trees the specification parsers build, for their bounds."""

from __future__ import annotations

from collections.abc import Iterable

__all__ = ["TreeMeasure"]


class TreeMeasure:
    """``(height, nodes)`` of every node a parser makes, kept by the node's id; a node never
    measured (a leaf) counts as ``(1, 1)``.  Sizes add up through shared sub-trees, so a node
    reused by aliases counts each time it is used."""

    def __init__(self) -> None:
        self._by_id: dict[int, tuple[int, int]] = {}

    def add(self, node: object, children: Iterable[object]) -> tuple[int, int]:
        """Measure ``node`` from its ``children`` (already measured or leaves) and keep it."""
        height, size = 1, 1
        for c in children:
            h, n = self.of(c)
            height = max(height, h + 1)
            size += n
        self._by_id[id(node)] = (height, size)
        return height, size

    def of(self, node: object) -> tuple[int, int]:
        return self._by_id.get(id(node), (1, 1))
