"""Command-line entry point: argument parsing and exit codes only.

Exit codes: 0 every requirement passes (or the command succeeded), 1 some requirement
fails or is not verified, 2 bad input or internal error, 130 interrupted (Ctrl-C), 143
terminated (SIGTERM). Every error is one line; an internal error's line names ``--debug``.
An interrupt or a SIGTERM unwinds like an error, so no report is left half-written.

Only the command being run is imported (:data:`mrdamper.commands.REGISTRY` lists the
others by name and help), so ``mrdamper --help`` starts without the solver stack.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import signal
import sys
import traceback
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import NoReturn


def limit_blas_threads() -> None:
    """One BLAS thread unless the user set it: the solvers work on small matrices and run their
    batches in parallel themselves (numba ``prange``), so a threaded BLAS only spins. On the
    busy 2-core machine one 6x6 ``expm`` took 0.3-3.7 ms with OpenBLAS's threads and 11 us
    without (the same bits), and a cold verification's solver time fell from 10.2 s to 3.3 s.
    Must run before numpy is imported; the CLI imports no numpy before a command runs."""
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")


limit_blas_threads()

from mrdamper import __version__  # noqa: E402 - after the thread limit, before any command
from mrdamper.commands import REGISTRY, Command, Entry, entry  # noqa: E402
from mrdamper.errors import MrdamperError  # noqa: E402

INTERRUPTED, TERMINATED, PIPE_CLOSED = 130, 143, 141  # 128 + SIGINT, SIGTERM, SIGPIPE: what a shell reports
STOP_CODES = f"""  {INTERRUPTED}  interrupted (Ctrl-C), {TERMINATED} terminated (SIGTERM): nothing is left half-written
  {PIPE_CLOSED}  the output's reader stopped reading (as `| head` does): the rest is not printed
"""
EXIT_CODES = """exit codes:
  0  success: every requirement passes
  1  some requirement fails, errors or is not verified
  2  bad input (malformed file, unknown unit or name, impossible parameter) or internal error
""" + STOP_CODES


class Terminated(BaseException):  # noqa: N818 - a signal, like KeyboardInterrupt
    """SIGTERM, raised in the main thread so that what is being written is cleaned up."""


class _Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors are one ``error:`` line, as every other error is."""

    def error(self, message: str) -> NoReturn:
        """Print ``error: <prog>: <message>`` and a pointer to ``--help`` on stderr; exit 2."""
        self.exit(2, f"error: {self.prog}: {message} (see {self.prog} --help)\n")


def build_parser(entries: Sequence[Entry], command: Command | None = None) -> argparse.ArgumentParser:
    """The parser of every registered command; only ``command`` (the one asked for, loaded)
    gets its arguments, the others are listed by name and help. A usage error is one line."""
    parser = _Parser(
        prog="mrdamper",
        description="Requirements-traced engineering model of an MR damper suspension.",
        epilog=EXIT_CODES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--version", action="version", version=f"mrdamper {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for registered in entries:
        if command is None or registered.name != command.name:
            sub.add_parser(registered.name, help=registered.help)
            continue
        p = sub.add_parser(
            command.name,
            help=registered.help,
            description=command.description or command.help,
            epilog="exit codes:\n" + command.exit_codes + STOP_CODES,
            formatter_class=argparse.RawDescriptionHelpFormatter,
        )
        p.add_argument("--debug", action="store_true", help="show the traceback of an error")
        command.add_arguments(p)
    return parser


def _subparser(parser: argparse.ArgumentParser, name: str) -> argparse.ArgumentParser:
    """The parser of the command ``name`` within ``parser``."""
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))  # noqa: SLF001
    return sub.choices[name]


def command_name(argv: Sequence[str]) -> str | None:
    """The command word of ``argv``: its first word that is not an option (the top-level
    options, --help and --version, take no value)."""
    return next((word for word in argv if not word.startswith("-")), None)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; returns the exit code."""
    words = list(sys.argv[1:] if argv is None else argv)
    name = command_name(words)
    registered = entry(name) if name is not None else None
    try:
        command = registered.load() if registered is not None else None
    except ImportError as err:
        return _report(f"command {name} cannot be loaded: {err}", debug="--debug" in words)
    parser = build_parser(REGISTRY, command)
    try:
        args, extra = parser.parse_known_args(words)
        if extra:  # said by the command's own parser, so that the error points at its --help
            owner = _subparser(parser, args.command) if args.command is not None else parser
            owner.error(f"unrecognized arguments: {' '.join(extra)}")
    except SystemExit as stop:  # argparse exits 2 on bad usage, 0 on --help
        return int(stop.code or 0)
    if args.command is None or command is None:
        parser.print_help()
        return 2
    try:
        with _sigterm_raises():
            code = command.run(args)
            if sys.stdout is not None:  # None: started with standard output closed
                sys.stdout.flush()  # here, not at exit: a reader that has gone is then this command's broken pipe
            return code
    except MrdamperError as err:
        return _report(*(p.render() for p in getattr(err, "problems", [err])), debug=args.debug)
    except KeyboardInterrupt:
        return _stopped("interrupted", INTERRUPTED, debug=args.debug)
    except Terminated:
        return _stopped("terminated", TERMINATED, debug=args.debug)
    except BrokenPipeError:
        return _pipe_closed()
    except OSError as err:
        if err.filename is None:  # no file's error (a connection reset, a timeout): an internal one
            return _internal(err, debug=args.debug)
        return _report(_os_message(err), debug=args.debug)  # a file or folder, named as the user gave it
    except Exception as err:  # noqa: BLE001 - the CLI promises one line and exit 2
        return _internal(err, debug=args.debug)


def _internal(err: Exception, *, debug: bool) -> int:
    """An error no input explains: its type and text, and how to see where it happened; exit code 2."""
    return _report(f"internal error: {type(err).__name__}: {err} (run again with --debug for the traceback)",
                   debug=debug)


@contextlib.contextmanager
def _sigterm_raises() -> Iterator[None]:
    """SIGTERM raises :class:`Terminated` in the main thread while a command runs (the previous
    handler is put back after it); elsewhere, or where signals cannot be set, nothing changes."""

    def stop(signum: int, frame: object) -> None:
        raise Terminated

    from mrdamper.atomic import handler_during  # noqa: PLC0415 - light (the standard library), but only here

    with handler_during(signal.SIGTERM, stop):
        yield


def run() -> None:
    """The console script: :func:`main`; after an interrupt or a SIGTERM the process then ends by
    that signal, as an uncaught one ends it, so that a shell loop or make around it stops too (a
    shell goes on after a child that merely exits 130)."""
    code = main()
    if code in (INTERRUPTED, TERMINATED) and os.name == "posix":  # elsewhere os.kill would just exit 2
        sent = signal.SIGINT if code == INTERRUPTED else signal.SIGTERM
        for stream in (sys.stdout, sys.stderr):
            if stream is not None:  # None: started with the stream closed
                with contextlib.suppress(Exception):  # a broken pipe or a closed stream: nothing to keep
                    stream.flush()
        signal.signal(sent, signal.SIG_DFL)
        os.kill(os.getpid(), sent)
    sys.exit(code)


def _stopped(what: str, code: int, *, debug: bool) -> int:
    if debug:
        traceback.print_exc()
    print(f"error: {what}; nothing was left half-written", file=sys.stderr)
    return code


def _pipe_closed() -> int:
    """Stop quietly when standard output's reader has gone: point standard output at the null
    device, so that Python's flush at exit raises nothing more."""
    with contextlib.suppress(OSError, ValueError):
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    return PIPE_CLOSED


def _os_message(err: OSError) -> str:
    """``<path>: <reason>`` of a file error, the path of what was being written rather than the
    temporary name beside it (:func:`mrdamper.atomic.target_of`)."""
    from mrdamper.atomic import target_of  # noqa: PLC0415 - only on this error path

    return f"{target_of(Path(os.fsdecode(err.filename)))}: cannot be written or read: {err.strerror or err}"


def _report(*messages: str, debug: bool) -> int:
    """Print ``error: <message>`` once per problem (and the traceback with --debug); exit code 2."""
    if debug:
        traceback.print_exc()
    for message in messages:
        print(f"error: {message}", file=sys.stderr)
    return 2
