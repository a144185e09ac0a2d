"""Networks as TensorDictModules: actor factories and Doors encoders (discriminators and posteriors
come with their issues)."""

from ilrl.modules.actors import actor_distribution, make_actor, make_mlp
from ilrl.modules.doors import DoorsEgocentricEncoder, make_doors_encoder

__all__ = ["DoorsEgocentricEncoder", "actor_distribution", "make_actor", "make_doors_encoder", "make_mlp"]
