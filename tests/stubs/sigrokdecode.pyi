# The part of libsigrokdecode's Python module (sigrokdecode, built into the C library) that
# generated/sigrok/xfgcu uses: enough for mypy --strict to check the decoder.
from typing import Any

OUTPUT_ANN: int
OUTPUT_PYTHON: int

class Decoder:
    samplenum: int
    def register(self, output_type: int, meta: Any = ...) -> int: ...
    def put(self, startsample: int, endsample: int, output_id: int, data: list[Any]) -> None: ...
