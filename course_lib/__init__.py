"""course_lib: the algorithms, plots, explorers and grading helpers of the course on Bézier curves,
B-splines and NURBS.

Modules: :mod:`~course_lib.bernstein`, :mod:`~course_lib.bezier`, :mod:`~course_lib.rational`,
:mod:`~course_lib.bspline`, :mod:`~course_lib.nurbs`, :mod:`~course_lib.differencing`,
:mod:`~course_lib.symbolic`, :mod:`~course_lib.plotting`, :mod:`~course_lib.widgets`,
:mod:`~course_lib.worked_examples`, :mod:`~course_lib.display`.

Exact input (ints, Fractions, sympy numbers) gives exact output; float input gives float output.
"""

from ._validate import Q
from .display import fmt

__all__ = ["Q", "fmt"]
__version__ = "0.1.0"
