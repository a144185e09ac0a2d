"""Demonstration data: keys, collection, storage, validation and normalisation."""

from ilrl.data.demos import (
    collect_demonstrations,
    demonstration_buffer,
    load_demonstrations,
    save_demonstrations,
    subset_trajectories,
)
from ilrl.data.hdf5 import export_hdf5, import_hdf5
from ilrl.data.logs import quiet_storage_logs
from ilrl.data.minari import export_minari, import_minari
from ilrl.data.noisy import gaussian_action_noise, mix_demonstrations, noise_count, source_of_transitions
from ilrl.data.normalize import ObservationNormalizer
from ilrl.data.rows import gather_rows
from ilrl.data.validate import DemonstrationError, validate_demonstrations

__all__ = [
    "DemonstrationError",
    "ObservationNormalizer",
    "collect_demonstrations",
    "demonstration_buffer",
    "export_hdf5",
    "export_minari",
    "gather_rows",
    "gaussian_action_noise",
    "import_hdf5",
    "import_minari",
    "load_demonstrations",
    "mix_demonstrations",
    "noise_count",
    "quiet_storage_logs",
    "save_demonstrations",
    "source_of_transitions",
    "subset_trajectories",
    "validate_demonstrations",
]
