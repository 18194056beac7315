"""The ``windtunnel`` command line: thin, lazy, and kind to mistakes.

Each command lives in ``windtunnel.commands.<name>`` and is imported only when it runs, so
``windtunnel --help`` stays instant. A user's bad input becomes one line and exit code 2.
"""
from __future__ import annotations

import importlib
import importlib.util
import re
import sys
import warnings

import click

from .errors import INTERNAL_ERROR, INTERRUPTED, InputError, printable
from .sentences import capitalised

# name → one-line help (shown by --help without importing the command's module)
COMMANDS = {
    "analyze": "Stability analysis: CG, CP, centre of lateral area, margins and verdict.",
    "pivot": "The emulated wind-tunnel pivot experiment and CP against angle of attack.",
    "demo": "Animate the pivot test (GIF or MP4) for a classroom.",
    "report": "Write a multi-page stability report PDF.",
    "fly": "Fly the rocket: trajectory, drag, ejection and parachute descent.",
    "worksheet": "Write a printable classroom worksheet: the cutout at 1:1, exercises and answers.",
    "export": "Write a design as a watertight STL mesh or a design file.",
    "motors": "List the bundled motors, or the motors of a thrust-curve file.",
    "sweep": "Vary design fields over a grid (--vary): a table and a margin map, on Dask.",
    "batch": "Analyse many designs, meshes and .ork files: one table row each, on Dask.",
    "dispersion": "Monte Carlo flights in an uncertain wind and build: landing scatter, P(check fails), on Dask.",
}


SPELLINGS = {"analyse": "analyze"}   # another spelling of a command's name, run as that command
# Words typed as commands that are options here (git's "help", "version"): said so, not the nearest command
# ("version" is nearer "dispersion" than anything)
AS_OPTIONS = {"version": "the version is 'windtunnel --version'",
              "help": "'windtunnel COMMAND --help' gives a command's options"}   # (the error adds '--help')


class LazyGroup(click.Group):
    def resolve_command(self, ctx, args):
        """The command named first in ``args`` (or spelled as ``SPELLINGS`` knows it); an unknown name with the
        nearest command named."""
        if args and args[0] in SPELLINGS:
            args = [SPELLINGS[args[0]], *args[1:]]
        if args and args[0].lower() in AS_OPTIONS:
            ctx.fail(f"No such command {args[0]!r}: {AS_OPTIONS[args[0].lower()]}")
        if args and args[0] not in COMMANDS and not args[0].startswith("-"):
            import difflib
            near = difflib.get_close_matches(args[0].lower(), self.list_commands(ctx), n=1)   # installed ones
            if near:
                ctx.fail(f"No such command {args[0]!r}: did you mean {near[0]!r}?")
        name, command, rest = super().resolve_command(ctx, args)
        if command is not None and not ctx.resilient_parsing:   # (shell completion parses what is half typed)
            _one_value_each(command, ctx, rest)
        return name, command, rest

    def list_commands(self, ctx):
        return [name for name in COMMANDS if self._available(name)]

    @staticmethod
    def _available(name: str) -> bool:
        return importlib.util.find_spec(f"windtunnel.commands.{name}") is not None

    def get_command(self, ctx, name):
        if name not in COMMANDS or not self._available(name):
            return None
        return importlib.import_module(f"windtunnel.commands.{name}").command

    def format_commands(self, ctx, formatter):
        rows = [(name, COMMANDS[name]) for name in self.list_commands(ctx)]
        with formatter.section("Commands"):
            formatter.write_dl(rows)


def _one_value_each(command: click.Command, ctx: click.Context, args: list[str]) -> None:
    """An option that takes one value given twice with different values is refused, naming both: click keeps the
    last in silence (``--cg 180 --cg 200`` read 200). The same value twice is one value; ``multiple`` options
    (--motor, --vary, --pivot) and flags are not of one value. Parsed once more with each such option made
    repeatable, to see every value given; a parse that fails is left to the command's own to say."""
    import copy
    ctx = click.Context(command, info_name=command.name, parent=ctx)   # (the command's own: options after arguments)
    single = {p.name for p in command.get_params(ctx) if isinstance(p, click.Option) and not p.multiple
              and not p.is_flag and not p.count and p.nargs == 1}
    if not single:
        return
    params = [copy.copy(p) for p in command.get_params(ctx)]
    for p in params:
        p.multiple = p.multiple or p.name in single
    try:
        given = click.Command(command.name, params=params, add_help_option=False).make_parser(ctx).parse_args(
            args=list(args))[0]
    except click.UsageError:
        return
    for p in params:
        values = given.get(p.name) or () if p.name in single else ()
        other = next((v for v in values[1:] if _as_read(p, ctx, v) != _as_read(p, ctx, values[0])), None)
        if other is not None:   # each as typed (a repr would double a path's backslashes), however many
            shown = [f"'{v}'" for v in values]
            times, dropped = ("twice", "one of them") if len(values) == 2 else (f"{len(values)} times", "all but one")
            raise InputError("", _typed_as(p, args), f"given {times}, {', '.join(shown[:-1])} and {shown[-1]}: "
                                                     f"give it once ({dropped} would be dropped in silence)")


def _typed_as(param: click.Option, args: list[str]) -> str:
    """The option's names as the user typed them ("-o", "-o/--output" for both), its long name where none is
    seen: "report -o a.pdf -o b.pdf" was told of "--output"."""
    def names(arg: str) -> list[str]:   # "--output=b.pdf" and "-ob.pdf" too
        return [o for o in param.opts if arg == o or arg.startswith(o + "=" if o.startswith("--") else o)]
    typed = [n for arg in args for n in names(arg)[:1]]
    return "/".join(dict.fromkeys(typed)) or max(param.opts, key=len)


def _as_read(param: click.Option, ctx: click.Context, text: str):
    """``text`` as the option reads it where its type converts it ("180" and "180.0" are one --mach), else as
    typed (a quantity's text, read later, by the command)."""
    try:
        value = param.type.convert(text, param, ctx)
        hash(value)
    except Exception:   # noqa: BLE001 — a value its type refuses: the command's own parse says why
        value = text.strip()
    if isinstance(value, str) and _QUANTITY.fullmatch(value.strip()):   # "20 mph" and "20mph" are one --wind-limit
        return "".join(value.split())
    return value


# a number and its unit, as a quantity option's text is read later ("20 mph", "8.9 m/s", "10 %"), not a path
_QUANTITY = re.compile(r"[-+]?\d+(?:\.\d*)?\s*[A-Za-z°%][A-Za-z°%/ ]*")


@click.group(cls=LazyGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="windtunnel")
def cli():
    """windtunnel: a virtual wind tunnel and stability analyser for model rockets."""


class _SafeText:
    """A text stream that shows control characters (escape sequences, BEL, NUL, …) escaped, never raw.

    Names in a design are written to the terminal; a name holding ``\x1b[2J`` must not clear it. The
    escape is ``\\uXXXX``, which inside a ``--json`` string decodes back to the same character.
    """
    _CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")

    def __init__(self, stream):
        self._stream = stream
        self.unescaped = stream   # for what writes its own control sequences (a progress bar's \r, cursor codes)

    def write(self, text):
        if isinstance(text, str):
            text = self._CONTROL.sub(lambda m: f"\\u{ord(m.group()):04x}", text)
        try:
            return self._stream.write(text)
        except BrokenPipeError:   # a reader that stopped early (| head): as before
            raise
        except OSError as exc:
            raise self._unwritable(exc) from None

    def flush(self):
        try:
            return self._stream.flush()
        except BrokenPipeError:
            raise
        except OSError as exc:
            raise self._unwritable(exc) from None

    def _unwritable(self, exc: OSError) -> InputError:
        """A full disk or a device refusing what is redirected to it (``> /dev/full``): one line, exit 2, as ``-o``
        says it, not "a bug in windtunnel"."""
        name = {1: "standard output", 2: "standard error"}.get(_fd(self._stream), "output")
        return Unwritable("", name, f"cannot be written: {exc.strerror or exc} (what was written is cut short)")

    def __getattr__(self, name):
        return getattr(self._stream, name)


class Unwritable(InputError):
    """Standard output (or error) refused a write: the output is cut short, through no fault of the input's."""


def _discard_unwritten() -> None:
    """What stays buffered for an unwritable standard output goes to the null device, so the interpreter's own
    flush at exit adds no traceback of its own after the one line."""
    import os
    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.__stdout__.fileno())
    except (OSError, ValueError, AttributeError):   # (no file descriptor: a test's captured stream)
        pass


def _fd(stream) -> int | None:
    try:
        return stream.fileno()
    except (OSError, ValueError, AttributeError):
        return None


def _unicode_safe(stream) -> None:
    """Make ``stream`` able to write what windtunnel prints (α, ≥, N·s, °). Windows gives a redirected
    stdout its ANSI code page (``windtunnel analyze x.toml > result.txt`` would end in a traceback at the
    first α): a file or pipe gets UTF-8, a console that cannot show a character a '?'."""
    try:
        "α≥·°²—×±".encode(stream.encoding or "ascii")
    except (UnicodeEncodeError, LookupError):
        if hasattr(stream, "reconfigure"):
            stream.reconfigure(**({"errors": "replace"} if stream.isatty() else {"encoding": "utf-8"}))


def main(argv=None) -> None:
    for stream in (sys.stdout, sys.stderr):
        _unicode_safe(stream)
    out, err = sys.stdout, sys.stderr
    sys.stdout, sys.stderr = _SafeText(out), _SafeText(err)
    try:
        with warnings.catch_warnings():
            # numpy's "invalid value encountered in …" on a degenerate input is not for the user: the
            # checks at the edges and the results' own messages say what is wrong, in one line.
            warnings.filterwarnings("ignore", category=RuntimeWarning)
            _run(argv)
    finally:
        sys.stdout, sys.stderr = out, err


NO_ARGS = getattr(click.exceptions, "NoArgsIsHelpError", ())   # click 8.2's; 8.1 shows the help itself


def _run(argv) -> None:
    try:
        code = cli.main(args=argv, prog_name="windtunnel", standalone_mode=False)
        sys.stdout.flush()   # here, so a full disk is said as one (the interpreter's flush at exit would not)
        if isinstance(code, int) and code:   # click returns a command's Exit(code) in this mode
            sys.exit(code)
    except InputError as exc:
        if isinstance(exc, Unwritable):
            _discard_unwritten()
        click.echo(f"windtunnel: error: {exc.line()}", err=True)
        sys.exit(2)
    except click.exceptions.Abort:   # Ctrl-C
        click.echo("windtunnel: aborted", err=True)
        sys.exit(INTERRUPTED)
    except NO_ARGS as exc:   # "windtunnel" alone: its help, as --help shows it
        click.echo(exc.ctx.get_help())
        sys.exit(0)
    except click.UsageError as exc:     # one line, as for every other mistake (click prints four)
        where = exc.ctx.command_path if exc.ctx is not None else "windtunnel"
        typed, message = _click_path(_elsewhere(exc) or exc.format_message())
        click.echo(f"windtunnel: error: {printable(message, 500)}{_comma_hint(message, typed)} "
                   f"(see '{where} --help')", err=True)
        sys.exit(exc.exit_code)
    except click.ClickException as exc:
        exc.show()
        sys.exit(exc.exit_code)
    except click.exceptions.Exit as exc:
        sys.exit(exc.exit_code)
    except Exception:   # noqa: BLE001 — our own bug: its traceback to report, and a code no verdict or mistake has
        import traceback
        traceback.print_exc()
        click.echo(f"windtunnel: internal error (a bug in windtunnel, not a verdict on the rocket): please report it "
                   f"with the traceback above; exit code {INTERNAL_ERROR}", err=True)
        sys.exit(INTERNAL_ERROR)


def _elsewhere(exc) -> str | None:
    """click's "No such option" for an option other commands have, as that: "fly --compare" was met with "Did you
    mean '--temperature'?", where analyze has it. None for any other mistake, or an option no command has."""
    if not isinstance(exc, click.NoSuchOption) or exc.ctx is None:
        return None
    name, top = exc.option_name, exc.ctx.find_root()
    if not isinstance(top.command, click.Group):
        return None
    commands = [(n, top.command.get_command(top, n)) for n in top.command.list_commands(top)]   # (on this error only)
    owners = [n for n, c in commands if c is not None and n != exc.ctx.info_name
              and any(name in p.opts or name in p.secondary_opts for p in c.params)]
    if not owners:
        return None
    said = " and ".join(f"'windtunnel {n}'" for n in owners)
    return f"No such option '{name}' for '{exc.ctx.command_path}': it is an option of {said}"


def _click_path(message: str) -> tuple[str | None, str]:
    """(the path as typed, the message showing it so) of click's "File 'a\\\\b.toml' does not exist." and its
    like, which show a name as Python's repr does, each backslash doubled; (None, the message) for any other."""
    found = re.search(r"""(?:File|Directory|Path) ('(?:[^'\\]|\\.)*'|"(?:[^"\\]|\\.)*") (?:does not|is )""", message)
    if not found:
        return None, message
    import ast
    typed = ast.literal_eval(found.group(1))
    return typed, f"{message[:found.start(1)]}'{typed}'{message[found.end(1):]}"


def _comma_hint(message: str, path: str | None = None) -> str:
    """For click's "'0,3' is not a valid float.": what to write instead (a German or French decimal comma); for
    its "File 'a\\b.toml' does not exist." (``path`` the name as typed), what the readers say of it
    (inputs.files.missing: a Windows path's backslashes, "d.toml.txt" there, a name a letter off)."""
    from .units import comma_advice, typed_decimal

    if path is not None:
        from .inputs.files import missing
        said = missing(path) if "does not exist" in message else ""
        return f" {capitalised(said.removeprefix('no such file; '))}" if said.startswith("no such file; ") else ""
    typed = re.search(r"'([^']*)' is not a valid (?:float|number)", message)
    word = typed.group(1).strip() if typed else ""
    dotted = typed_decimal(word)
    if dotted:
        return f" Write {dotted}: a decimal point, not a comma."
    advice = comma_advice(word) if word else None   # "1,000": a thousand, or one? asked, not guessed
    return f" {capitalised(advice)}." if advice else ""
