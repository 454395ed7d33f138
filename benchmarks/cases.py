"""The drivetrains of the main table: the paper's example, the symbolic and numeric chains, the 8-speed."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from tests.cases import chain, eight_speed_all_slipping, example

import gearspace

SYMBOLIC_CHAIN = (5, 11, 21, 51, 101)
NUMERIC_CHAIN = (10, 100, 1000, 10000)
QUICK_SYMBOLIC_CHAIN = (5, 11, 101)
QUICK_NUMERIC_CHAIN = (10, 100, 1000, 10000)
QUICK_REFERENCE_MAX_N = {"symbolic chain": 11, "numeric chain": 1000}


@dataclass(frozen=True)
class Case:
    family: str  # "paper", "symbolic chain", "numeric chain", "8-speed"
    n: int | None = None

    @property
    def label(self) -> str:
        return {
            "paper": "paper example (Fig. 3), symbolic + numeric",
            "8-speed": "8-speed automatic, all 5 shift elements slipping, symbolic",
        }.get(self.family, f"{self.family} N={self.n:,}" if self.n is not None else self.family)

    @property
    def exact(self) -> bool:
        """Whether the reference runs on the exact rational Step I matrices (else symbolic)."""
        return self.family == "numeric chain"

    def document(self) -> dict[str, Any]:
        if self.family == "paper":
            return example("paper_fig3")
        if self.family == "8-speed":
            return eight_speed_all_slipping()
        assert self.n is not None
        return chain(self.n, symbolic=self.family == "symbolic chain")

    def build(self, doc: dict[str, Any]) -> gearspace.Model:
        if self.family == "paper":
            return gearspace.build_model(doc)
        if self.family == "numeric chain":
            return gearspace.build_model(doc, symbolic=False)
        return gearspace.build_model(doc, numeric=False)


def cases(quick: bool) -> list[Case]:
    symbolic = QUICK_SYMBOLIC_CHAIN if quick else SYMBOLIC_CHAIN
    numeric = QUICK_NUMERIC_CHAIN if quick else NUMERIC_CHAIN
    out = [Case("paper")]
    out += [Case("symbolic chain", n) for n in symbolic]
    out += [Case("numeric chain", n) for n in numeric]
    if not quick:
        out.append(Case("8-speed"))
    return out
