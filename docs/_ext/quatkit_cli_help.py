"""The command line's help, taken from its argparse parser at build time (never copied by
hand):

- ``.. quatkit-cli-help::`` gives ``quatkit --help`` as a literal block;
- ``.. quatkit-cli-help:: COMMAND`` gives ``quatkit COMMAND --help``;
- ``.. quatkit-cli-commands::`` gives one section per command of ``quatkit.cli.COMMANDS``
  (so a new command gets its section without an edit here).
"""

from __future__ import annotations

import contextlib
import io
import os

from docutils import nodes
from docutils.parsers.rst import Directive

HELP_COLUMNS = "80"


def help_text(command: str | None) -> str:
    """What ``quatkit [COMMAND] --help`` prints, at a fixed width."""
    from quatkit.cli import main

    argv = [command, "--help"] if command else ["--help"]
    out = io.StringIO()
    old = os.environ.get("COLUMNS")
    os.environ["COLUMNS"] = HELP_COLUMNS
    try:
        with contextlib.redirect_stdout(out):
            try:
                main(argv)
            except (
                SystemExit
            ) as stop:  # argparse exits after printing the help
                if stop.code not in (0, None):
                    raise RuntimeError(
                        f"quatkit {' '.join(argv)} exited {stop.code}"
                    ) from None
    finally:
        if old is None:
            del os.environ["COLUMNS"]
        else:
            os.environ["COLUMNS"] = old
    return out.getvalue().rstrip() + "\n"


def _literal(text: str) -> nodes.literal_block:
    block = nodes.literal_block(text, text)
    block["language"] = "text"
    return block


class CliHelp(Directive):
    optional_arguments = 1
    has_content = False

    def run(self):
        return [
            _literal(help_text(self.arguments[0] if self.arguments else None))
        ]


class CliCommands(Directive):
    has_content = False

    def run(self):
        from quatkit.cli import COMMANDS

        out = []
        for name in COMMANDS:
            section = nodes.section(
                ids=[nodes.make_id(f"quatkit-{name}")], names=[]
            )
            section += nodes.title(text=f"quatkit {name}")
            section += _literal(help_text(name))
            self.state.document.note_implicit_target(section)
            out.append(section)
        return out


def setup(app):
    app.add_directive("quatkit-cli-help", CliHelp)
    app.add_directive("quatkit-cli-commands", CliCommands)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
