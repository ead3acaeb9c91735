"""One test condition: the hull as tested (water or air, cargo, supports) and the exciters and instruments as
the scenario places them (pure; no mujoco)."""
