"""What every command line of the project shares: one-line errors, flag types, new run dirs."""

from __future__ import annotations

import argparse
import contextlib
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import NoReturn

from rlcore.config import ConfigError


def positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {value}")
    return value


class OneLineParser(argparse.ArgumentParser):
    """argparse that reports a bad flag as one ``error: ...`` line and exit status 2."""

    def error(self, message: str) -> NoReturn:
        message = message.replace("argument ", "", 1)
        self.exit(2, f"error: {message}\n")


def policy_parser(prog: str, description: str) -> OneLineParser:
    """The parser of a script that scores one trained policy: its optional SOURCE argument."""
    p = OneLineParser(prog=prog, description=description)
    p.add_argument("source", nargs="?", default="pretrained", help="checkpoint, run dir or 'pretrained'")
    return p


def fail(message: str) -> int:
    """Prints ``error: message`` on stderr; returns the exit status of bad input (2)."""
    print(f"error: {message}", file=sys.stderr)
    return 2


def check_new_run_dir(run_dir: Path, held: Sequence[str], what: str = "a run", hint: str = "") -> None:
    """Refuses a dir holding any file matching the glob patterns held, or one that cannot be written.

    Writability is probed by creating the dir and a file in it, then removing what the probe
    created: the disk is left as it was, and the caller creates the dir when it first writes
    (after Ray has started), so a run refused later (e.g. for an unreachable --address) leaves
    nothing behind.

    Args:
        run_dir: the --out directory.
        held: glob patterns of the files that mean "this dir is in use".
        what: what such files are, for the message.
        hint: what to do instead (default: resume or choose another --out).
    """
    found = sorted(p.name for pattern in held for p in run_dir.glob(pattern))
    if found:
        hint = hint or f"use --resume {run_dir} or another --out"
        raise ConfigError(f"--out: {run_dir} already holds {what} ({found[0]}); {hint}")
    missing = [p for p in (run_dir, *run_dir.parents) if not p.exists()]  # deepest first
    try:
        run_dir.mkdir(parents=True, exist_ok=True)
        probe = run_dir / ".write_test"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        raise ConfigError(f"--out: cannot write to {run_dir} ({exc.strerror or exc})") from None
    finally:
        for folder in missing:
            with contextlib.suppress(OSError):
                folder.rmdir()


def _cell(text: str) -> str:
    """text made safe inside a Markdown table cell."""
    return text.replace("|", "\\|")


def flag_table(parser: argparse.ArgumentParser) -> str:
    """The Markdown table of a parser's arguments (their flags and help), in the order --help lists them."""
    lines = ["| argument | meaning |", "|---|---|"]
    for action in parser._actions:
        if isinstance(action, argparse._HelpAction):
            continue
        if action.option_strings:
            name = ", ".join(action.option_strings)
            if action.nargs != 0:
                metavar = action.metavar or action.dest.upper()
                name += f" {metavar}" + (" ..." if action.nargs in ("+", "*") else "")
        else:
            name = str(action.metavar or action.dest)
        help_text = action.help or ""
        if action.choices is not None and "choose" not in help_text:
            help_text += f" (one of: {', '.join(map(str, action.choices))})"
        lines.append(f"| `{_cell(name)}` | {_cell(help_text)} |")
    return "\n".join(lines) + "\n"


def key_help(cls: type) -> str:
    """A config dataclass's keys and their help, one per line, for a CLI's --help epilog."""
    import dataclasses

    return "\n".join(f"  {f.name}: {f.metadata.get('help', '')}" for f in dataclasses.fields(cls))
