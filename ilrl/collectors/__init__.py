"""Collection pieces TorchRL lacks for imitation: DAgger's β-mixture, expert relabelling, schedules."""

from ilrl.collectors.dagger import (
    BetaMixturePolicy,
    ExpertRelabel,
    RawObservationExpert,
    beta_schedule,
    dagger_round,
)

__all__ = ["BetaMixturePolicy", "ExpertRelabel", "RawObservationExpert", "beta_schedule", "dagger_round"]
