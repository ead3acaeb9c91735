"""Descriptions: what the user writes down, read and checked, frozen (pure; no mujoco, no physics).

Hull files and their station tables (:mod:`~virtualrig.description.hull_file`, :mod:`~.hull`,
:mod:`~.lines`), model similitude (:mod:`~.scaling`), exciters and their sizing (:mod:`~.exciters`), cargo
(:mod:`~.cargo`), the water (:mod:`~.water_setup`) and scenario files (:mod:`~.scenario`).
"""
