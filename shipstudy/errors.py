"""The one error type for bad input (files, scenarios, names): the CLI prints it and exits 2."""


class InputError(ValueError):
    """Bad input from a user: the message says which file, row or field, what is wrong, what to do."""
