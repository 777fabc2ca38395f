"""What the tests need from outside Python: a program that CI installs."""

from __future__ import annotations

import os
import shutil

import pytest


def installed(program: str, how: str) -> str:
    """The path of `program`; skip the test without it, or fail it in CI (CI=true), saying `how` to get it."""
    path = shutil.which(program)
    if path is None:
        message = f"{program} is not installed ({how})"
        if os.environ.get("CI") == "true":
            pytest.fail(message)
        pytest.skip(message)
    return path
