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


DICTIONARY = os.path.join(os.path.dirname(os.path.abspath(__file__)), "parsers.dict")


def main() -> None:
    argv = list(sys.argv)
    # The format words (Frames:, CHANNELS, byteStride, uri, ../) let mutations reach the
    # size and path fields instead of breaking the syntax around them.
    if not any(a.startswith("-dict=") for a in argv):
        argv.append(f"-dict={DICTIONARY}")
    atheris.Setup(argv, check_input)
    atheris.Fuzz()


if __name__ == "__main__":
    main()
