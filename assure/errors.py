"""Error types a person sees: each carries its exit code and a one-line message."""

from __future__ import annotations


class AssureError(Exception):
    """Base of every error the CLI reports as one line (never a traceback)."""

    exit_code: int = 2


class InputError(AssureError):
    """Bad input: a file, a field or an argument. Exit code 2.

    Messages name the file (or argument), the field and the fix.
    """

    exit_code = 2


class FieldError(InputError):
    """A bad value of one field of a library call. The library does not know how the user
    wrote the field (a CLI flag, a campaign-config key): the caller names it, with
    :meth:`named`, so a YAML user never reads about flags they did not type."""

    def __init__(self, field: str, value: object, message: str) -> None:
        super().__init__(f"{field}: {message}")
        self.field, self.value, self.message = field, value, message

    def named(self, name: str) -> InputError:
        """The same error with the field named as the user wrote it."""
        return InputError(f"{name}: {self.message}")


class LayoutError(InputError):
    """A layout or suite that breaks the layout contract (docs/architecture.md)."""


class IntegrityError(InputError):
    """A file whose content does not match its recorded hash, or is not what it claims."""


class CheckFailed(AssureError):
    """A check ran and said no (the gate refused a release). Exit code 1."""

    exit_code = 1


def printable(text: str) -> str:
    """``text`` with control characters escaped (``\\n``, ``\\x1b``) as repr does: a name
    holding a newline or an ANSI escape cannot break the one-line error or the terminal."""
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() or c == " " else repr(c)[1:-1] for c in text)
