# Copied from runtime/python/xfgcu/_accel.pyi by generator/ (make generate). Edit that file, not this copy.
# SPDX-License-Identifier: MIT OR Apache-2.0
"""Types of xfgcu._accel, the optional C decoder behind xfgcu.decode (see _accel.c and xfgcu.codec)."""

from collections.abc import Callable
from typing import Any

class Decoder:
    __wrapped__: Callable[[Any], Any]
    def __init__(self, fallback: Callable[[Any], Any], **layout: Any) -> None: ...
    def __call__(self, data: Any, /) -> Any: ...
