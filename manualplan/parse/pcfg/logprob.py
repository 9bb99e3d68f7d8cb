"""Log-probabilities that come out bit-for-bit the same on every machine.

numpy's `log` picks its implementation by CPU (an AVX-512 kernel where the CPU has it, the C
library's elsewhere), and the two differ in the last bit for some inputs: a model trained on
one machine then differed from the same training on another in a few scores, which changed
its identity and so every parse-cache key. Here the logarithm is computed in decimal
arithmetic (pure software, the same everywhere) and rounded once to the nearest float64,
and totals are `math.fsum` (exactly rounded, so independent of the order of the terms).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from decimal import Context, Decimal

# 34 digits (IEEE decimal128): far beyond float64's 17, so the one rounding to float64 is
# the correctly rounded value of the true logarithm for all but astronomically rare inputs;
# whatever it gives, it gives on every machine.
_DECIMAL = Context(prec=34)


def total(values: Iterable[float]) -> float:
    """The exactly rounded sum of `values`, whatever their order."""
    return math.fsum(values)


def log_ratio(count: float, whole: float) -> float:
    """log(count / whole) for counts > 0, correctly rounded to float64 on every machine."""
    if count <= 0 or whole <= 0:
        raise ValueError(f"log_ratio needs positive counts, got {count} / {whole}")
    ratio = _DECIMAL.divide(Decimal(count), Decimal(whole))
    return float(_DECIMAL.ln(ratio))
