"""Which pod models support which commands (the document's Appendix 8).

Generated from spec/gcu-v2.0.2.yaml (document V2.0.2, protocol V0.1) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

This revision has no supported-command list (Appendix 8 came with V2.0.6): every command is taken as supported by every model.

The OCR'd table was read by the rule in spec/gcu-v2.0.2.yaml (support.reading_rule);
INFERRED lists the cells that were inferred rather than read.
"""

from __future__ import annotations

from .commands import COMMANDS

MODELS: tuple[int, ...] = (
    0,
    2,
    25,
    26,
    31,
    40,
    41,
    44,
    45,
    49,
    50,
    52,
    53,
    55,
    57,
    58,
    59,
    60,
    61,
    62,
)
"""Pod codes of the table's columns."""

# order -> the pod codes that support it; orders not listed are supported by all models
SUPPORTED_BY: dict[int, frozenset[int]] = {}

# order -> {pod code: why the cell was inferred rather than read}
INFERRED: dict[int, dict[int, str]] = {}


def supports(pod_code: int, order: int) -> bool:
    """True if the model with `pod_code` supports `order`.

    An order that is not a command of this spec is supported by no model. A
    command the table does not list is supported by every model, known or not;
    a listed command is supported only by the models the table marks.
    """
    if order not in COMMANDS:
        return False
    models = SUPPORTED_BY.get(order)
    return models is None or pod_code in models
