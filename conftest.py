# SPDX-License-Identifier: MIT OR Apache-2.0
"""Settings for every test run (tests/ and conformance/tests/).

Hypothesis checks what the code does with each example, not how fast: its per-example deadline
(200 ms by default) would turn a loaded build machine into failures, so there is none, and a slow
example generator is not an error. Speed is measured by `make bench`, never by a test.
"""

from hypothesis import HealthCheck, settings

settings.register_profile("xfgcu", deadline=None, suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("xfgcu")
