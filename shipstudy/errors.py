"""The one error type for bad input (files, scenarios, names): the CLI prints it and exits 2."""


class InputError(ValueError):
    """Bad input from a user: the message says which file, row or field, what is wrong, what to do."""


def whole_seconds(value, name: str) -> int:
    """``value`` as an int number of seconds >= 1 (a decision interval); an :class:`InputError`
    naming ``name`` otherwise (a bool, a fraction, zero or less, or not a number)."""
    try:
        whole = not isinstance(value, bool) and float(value).is_integer() and int(value) >= 1
    except (TypeError, ValueError):
        whole = False
    if not whole:
        raise InputError(f"{name} must be a whole number of seconds >= 1, got {value!r}")
    return int(value)
