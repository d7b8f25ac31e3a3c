"""The user guides' examples (docs/guide/*.rst, and the site's index) run as doctests: the
guides show real output, and a change that makes one wrong fails here, in ``make test``,
without building the site. (Docstring examples run through ``--doctest-modules``.)"""

from __future__ import annotations

import doctest
from pathlib import Path

import pytest

DOCS = Path(__file__).resolve().parent.parent / "docs"
PAGES = [p for p in sorted(DOCS.glob("guide/*.rst")) if p.name != "index.rst"] + [
    DOCS / "index.rst"
]


def test_the_guides_have_examples():
    counted = {p.name: doctest.DocTestParser().get_examples(p.read_text("utf-8")) for p in PAGES}
    assert all(counted.values()), [name for name, ex in counted.items() if not ex]


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.relative_to(DOCS).as_posix())
def test_guide_examples_run(page):
    if "dask" in page.name:
        pytest.importorskip("dask.array", reason="the dask extra is not installed")
    text = page.read_text("utf-8")
    test = doctest.DocTestParser().get_doctest(text, {}, page.name, str(page), 0)
    runner = doctest.DocTestRunner(
        optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE, verbose=False
    )
    failures = []
    runner.run(test, out=failures.append)
    assert runner.failures == 0, "".join(failures)
    assert runner.tries == len(test.examples) > 0
