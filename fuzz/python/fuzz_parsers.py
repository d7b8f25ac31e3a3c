"""atheris fuzzing of the file readers (JSON, CSV, BVH, glTF/GLB): every input gives tracks
with finite numbers or a FormatError; any other exception, a crash or a hang is a bug.

Run through ``make fuzz`` (bounded time), or by hand:
``.venv/bin/python fuzz/python/fuzz_parsers.py fuzz/python/seeds -max_total_time=600``.
"""

from __future__ import annotations

import os
import sys

import atheris

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

with atheris.instrument_imports():
    from parser_contract import check_input


def main() -> None:
    atheris.Setup(sys.argv, check_input)
    atheris.Fuzz()


if __name__ == "__main__":
    main()
