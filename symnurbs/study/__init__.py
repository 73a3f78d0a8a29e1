"""Chapter 4 at scale: the nine methods of Table 2 compared over corpora of data sets.

* :mod:`~symnurbs.study.corpora` -- corpora: a font's glyph outlines, smooth random
  curves, a folder of CSV/JSON files; :func:`corpus_info`;
* :mod:`~symnurbs.study.tasks` -- one data set × the methods, measured as
  ``symnurbs compare`` measures them (:mod:`symnurbs.quality`);
* :mod:`~symnurbs.study.results` -- the SQLite results file, one row per
  (dataset, method, degree, weights), written as tasks finish;
* :mod:`~symnurbs.study.runner` -- the missing tasks on Dask (a LocalCluster or an
  existing scheduler) or in this process, resumable;
* :mod:`~symnurbs.study.statistics` -- mean ranks with bootstrap intervals, win
  rates, Friedman and Nemenyi tests, the thesis's grouping tested (SciPy,
  scikit-posthocs);
* :mod:`~symnurbs.study.report` -- the report as Markdown, JSON and figures.
"""

from .corpora import Corpus, DataSet, corpus_info, open_corpus
from .report import render_markdown, study_report, write_report
from .results import COLUMNS, Results
from .runner import StudyOptions, run_study
from .statistics import analyse, competition_ranks, rank_table
from .tasks import ALL_METHODS, METRIC_KEYS, run_task

__all__ = ["Corpus", "DataSet", "open_corpus", "corpus_info", "Results", "COLUMNS", "StudyOptions",
           "run_study", "run_task", "METRIC_KEYS", "ALL_METHODS", "analyse", "competition_ranks",
           "rank_table", "study_report", "render_markdown", "write_report"]
