"""The experiment run: stepping (:mod:`~virtualrig.rig.simulate`), the virtual instruments
(:mod:`~.instruments`), one phase's recorder (:mod:`~.recorder`), the survey (:mod:`~.survey`), the dwells and
decays (:mod:`~.dwell`), the whole sequence (:mod:`~.experiment`) and its records (:mod:`~.records`)."""
