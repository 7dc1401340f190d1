"""What every stage script shares: params loading and one-line errors."""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable

from edpa.config import ParamsError, load_params  # noqa: F401  (re-exported for stages)


def one_line_errors(main: Callable) -> Callable:
    """Bad input ends the stage with one line naming the problem and a non-zero exit, not a traceback."""
    from edpa.data.demos import DemoFileError
    from edpa.envs.suites import MissingAssetsError, UnknownSuiteError, UnknownTaskError

    expected = (ParamsError, DemoFileError, MissingAssetsError, UnknownSuiteError, UnknownTaskError)

    @functools.wraps(main)
    def wrapper(*args, **kwargs):
        try:
            return main(*args, **kwargs)
        except expected as error:
            print(f"error: {error}", file=sys.stderr)
            sys.exit(2)

    return wrapper
