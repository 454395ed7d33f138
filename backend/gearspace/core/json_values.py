"""Data made ready for JSON, which has no NaN and no infinity.

Here in the engine so that both the service (every answer) and the ``json`` export (:mod:`gearspace.export`) write
the same JSON without either importing the other.
"""

from __future__ import annotations

import math
from typing import Any


def json_finite(data: Any) -> Any:
    """``data`` with every float that is not finite (an overflowing numeric entry) as None, JSON's null.

    Parameters
    ----------
    data : Any
        JSON-ready data: dicts, lists, floats and other scalars.

    Returns
    -------
    Any
        The same structure (new dicts and lists), each NaN or infinity replaced by None.

    Examples
    --------
    >>> json_finite({"a": [1.5, float("inf")], "b": float("nan"), "c": "x"})
    {'a': [1.5, None], 'b': None, 'c': 'x'}
    """
    if isinstance(data, float):
        return data if math.isfinite(data) else None
    if isinstance(data, dict):
        return {k: json_finite(v) for k, v in data.items()}
    if isinstance(data, list):
        return [json_finite(v) for v in data]
    return data
