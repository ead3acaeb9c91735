"""The excitation plan: mode-tuned exciter forces (SSC-306 eq. 3-6), their placement and limits
(:mod:`~virtualrig.excitation.plan`)."""
