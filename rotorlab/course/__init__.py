"""The course's exercises and the self-check a student runs on an answer.

Every course notebook (``notebooks/NN_*.ipynb``) ends with at least six exercises, graded in
difficulty and mixed in kind: concept questions (:class:`Choice`, every option explained),
computations, inverse or design problems (:class:`Numeric`) and an open question
(:class:`Open`). A student answers in the cell under the exercise and runs::

    from rotorlab.course import check
    check("04.1", 0.035)      # -> "04.1 right: within 2 % of the answer."

``check`` says right, close or wrong with the tolerance and a hint (and the probable slip
when an answer is off by a unit factor such as 1000 or 2π), never the answer. The reference
answers are computed by rotorlab from the exercise's data (``rotorlab/course/nbNN.py``), so the
key cannot drift from the physics; the instructor edition's solution cells compute the same
answers their own way and show ``check`` calling them right.
"""

from ._check import NOTEBOOKS, check, exercise, exercises, explain, reference
from ._exercise import Choice, Exercise, Numeric, Open, Verdict

__all__ = ["NOTEBOOKS", "Choice", "Exercise", "Numeric", "Open", "Verdict", "check",
           "exercise", "exercises", "explain", "reference"]
