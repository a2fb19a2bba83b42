"""The one error type a user sees.

Every mistake in the input (a file, a parameter, a scenario the vehicles cannot
serve) raises :class:`InputError` with a one-line message that says what is
wrong and how to fix it. The command line prints that line and exits non-zero
instead of showing a traceback.
"""


class InputError(ValueError):
    """Bad input: a one-line, user-facing message."""


class InfeasibleError(InputError):
    """The scenario cannot be served with these vehicles and options."""
