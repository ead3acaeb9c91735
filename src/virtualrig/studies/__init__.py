"""Studies on top of single runs: test programmes and component separation (:mod:`~virtualrig.studies.program`),
the spring-alone test (:mod:`~.supports`), the forward-speed sweep (:mod:`~.speed_sweep`) and the water study
(:mod:`~.water_study`)."""
