"""Results, report and recording: the results files and their schema (:mod:`~virtualrig.output.results`),
figures (:mod:`~.figures`, :mod:`~.program_figures`), the modes report (:mod:`~.report`) and the rerun
recording (:mod:`~.recording`, the package's only rerun import)."""
