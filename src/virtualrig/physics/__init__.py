"""Hydro- and structural physics formulas (pure; no mujoco): Lewis sections and their added mass
(:mod:`~virtualrig.physics.lewis`), the water's lines and J-factors (:mod:`~.water`), section radiation
(:mod:`~.radiation`), 3-D added mass by BEM (:mod:`~.bem`, optional capytaine), strip-theory forward-speed
terms (:mod:`~.speed`) and continuous beam theory (:mod:`~.beam`).
"""
