"""The ``json`` export: the service's model answer, ``model.to_dict(format="dense")``, exactly.

So without a header: the source and version are named in the scripts' header comments only, not in the JSON,
whose shape is the API's. JSON has no NaN or infinity: an overflowing numeric entry is null, as the service answers
it (:func:`gearspace.core.json_values.json_finite`).
"""

from __future__ import annotations

import json
from typing import TYPE_CHECKING

from gearspace.core.json_values import json_finite

if TYPE_CHECKING:
    from gearspace.core.model import Model


def text(model: Model) -> str:
    """The model answer as JSON text (indented by one space, UTF-8 characters as they are)."""
    data = json_finite(model.to_dict(format="dense"))
    return json.dumps(data, indent=1, ensure_ascii=False, allow_nan=False) + "\n"
