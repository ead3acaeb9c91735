"""The excitation plan: mode-tuned exciter forces (SSC-306 eq. 3-6) and their limits
(:mod:`~virtualrig.excitation.plan`), where the exciters stand (:mod:`~virtualrig.excitation.placement`) and the
instrument stations (:mod:`~virtualrig.excitation.stations`)."""
