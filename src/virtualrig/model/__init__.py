"""The MuJoCo model: the MJCF builder (:mod:`~virtualrig.model.mjcf`, :mod:`~.names`), the modal analysis and
its truth (:mod:`~.modal`), the time-step rule (:mod:`~.timestep`), the compiled forward-speed forces
(:mod:`~.speed_forces`), the assembly of a runnable model (:mod:`~.assembly`) and the model of a condition,
per mode where the water asks for it (:mod:`~.condition_model`)."""
