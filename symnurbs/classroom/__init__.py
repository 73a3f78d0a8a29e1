"""The classroom loop: exercise sets with hand-friendly numbers, worked solutions
checked line by line, a class graded at once, a Moodle question bank.

* :mod:`~symnurbs.classroom.datasets` -- integer points with whole chords, square-root
  chords or centroid weights;
* :mod:`~symnurbs.classroom.exercise` -- variants, the quantities asked (``check``'s ids),
  the exact key and its JSON;
* :mod:`~symnurbs.classroom.sheets` -- problem sheets and solution keys (LaTeX, Markdown);
* :mod:`~symnurbs.classroom.moodle` -- the Moodle XML question bank;
* :mod:`~symnurbs.classroom.reading` -- the claims of a worked solution;
* :mod:`~symnurbs.classroom.solution` -- each claim judged by the checking layer;
* :mod:`~symnurbs.classroom.mistakes` -- slips with numbers, short names of diagnoses;
* :mod:`~symnurbs.classroom.annotate` -- a checked solution written back;
* :mod:`~symnurbs.classroom.grading` and :mod:`~symnurbs.classroom.reports` -- a class's
  answers graded, per student and per question, with the mistakes the class shares.

It builds on :mod:`symnurbs.checking`, :mod:`symnurbs.io` and the layers beneath.
"""

from .annotate import render_solution
from .exercise import TASKS, Exercise, Variant, exercise_json, load_key, make_exercise
from .grading import ClassResult, grade
from .moodle import moodle_xml
from .reports import render_class
from .sheets import sheet_latex, sheet_markdown
from .solution import SolutionReport, check_solution

__all__ = ["TASKS", "Exercise", "Variant", "make_exercise", "exercise_json", "load_key", "sheet_latex",
           "sheet_markdown", "moodle_xml", "check_solution", "SolutionReport", "render_solution", "grade",
           "ClassResult", "render_class"]
