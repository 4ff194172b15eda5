"""How many examples the property tests draw.

``make test`` draws the number each test names; ``make quick`` (``COURSE_QUICK=1``, set by
``tools/run_tests.py --quick``) draws a fifth of it (at least three, never more than it asks),
so that the quick run stays under a minute while every property is still exercised.
"""

from __future__ import annotations

import os

QUICK = os.environ.get("COURSE_QUICK") == "1"


def examples(n: int) -> int:
    """The number of examples for a property test that asks for ``n``.

    >>> examples(25) == (5 if QUICK else 25)
    True
    """
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ValueError(f"the number of examples must be a positive whole number; got {n!r}.")
    return max(min(n, 3), n // 5) if QUICK else n
