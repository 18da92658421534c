//! The package's exceptions, defined in Python (`roadchaos/errors.py`: each a `RoadchaosError`
//! and the built-in exception a user catches) and raised from here by name.

pyo3::import_exception!(roadchaos.errors, InvalidArgument);
pyo3::import_exception!(roadchaos.errors, InvalidType);
pyo3::import_exception!(roadchaos.errors, TooMuchMemory);
pyo3::import_exception!(roadchaos.errors, ComputationFailed);
