from __future__ import annotations

from collections.abc import Iterator

import pytest

from conformance.harness import Driver, languages

LANGS = languages()


def pytest_generate_tests(metafunc: pytest.Metafunc) -> None:
    if "lang" in metafunc.fixturenames:
        metafunc.parametrize("lang", LANGS, scope="session")


@pytest.fixture(scope="session")
def driver(lang: str) -> Iterator[Driver]:
    d = Driver(lang)
    yield d
    d.close()
