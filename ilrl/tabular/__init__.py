"""Exact tabular imitation learning: the solvers behind the sample-complexity theory of
the lecture "Imitation Learning: An Introduction".

Every solver takes a :class:`ilrl.envs.tabular.FiniteMDP` (or just its sizes, for BC) and expert
:class:`ilrl.envs.tabular.Trajectories`, and returns a policy tensor ``pi[h, s, a]`` whose value
and imitation gap the MDP computes exactly.

* :func:`behavioral_cloning`: eq. (1), counts per step, uniform on unvisited states.
* :func:`vail`: L1 occupancy matching with known transitions, an LP (solver / best / worst optimum).
* :func:`feature_expectation_matching`: FEM, Abbeel and Ng's projection method (L2 matching).
* :func:`gtal`: Syed and Schapire's game, by multiplicative weights or as an LP (L_inf matching).
* :func:`mimic_md`: the split estimator of eq. (5) matched over BC-consistent policies, an LP.
* :func:`tail`: the same problem as a game solved by no-regret dynamics (low memory).
* :func:`valuedice`: offline ValueDICE, its Donsker-Varadhan saddle point solved exactly; it equals BC on
  visited states (:func:`compare_valuedice_bc`).
* :func:`maxent_irl`: Ziebart's maximum-entropy IRL, returning a reward and its soft-optimal policy.
* :func:`maxent_doors`: MaxEnt IRL on the Doors grid of the "Hands-On Imitation Learning" blog as a
  3375-state tabular MDP (:func:`doors_mdp`), on the 240-pair protocol, evaluated exactly on the 15 start columns.
"""

from ilrl.tabular.bc import behavioral_cloning
from ilrl.tabular.counts import empirical_occupancy, visit_counts, visited_states
from ilrl.tabular.doors import doors_mdp, maxent_doors
from ilrl.tabular.features import one_hot_features
from ilrl.tabular.fem import FEMResult, feature_expectation_matching
from ilrl.tabular.gtal import GTALResult, gtal, signed_one_hot_features
from ilrl.tabular.maxent import MaxEntResult, maxent_irl, soft_value_iteration
from ilrl.tabular.mimic_md import MimicTarget, mimic_md, mimic_md_estimator, split_dataset
from ilrl.tabular.occupancy_lp import OptimalSet, flow_constraints, l1_matching
from ilrl.tabular.tail import TAILResult, tail
from ilrl.tabular.vail import vail
from ilrl.tabular.valuedice import (
    ValueDICEComparison,
    ValueDICEResult,
    compare_valuedice_bc,
    valuedice,
    valuedice_objective,
)

__all__ = [
    "FEMResult",
    "GTALResult",
    "MaxEntResult",
    "MimicTarget",
    "OptimalSet",
    "TAILResult",
    "ValueDICEComparison",
    "ValueDICEResult",
    "behavioral_cloning",
    "compare_valuedice_bc",
    "doors_mdp",
    "empirical_occupancy",
    "feature_expectation_matching",
    "flow_constraints",
    "gtal",
    "l1_matching",
    "maxent_doors",
    "maxent_irl",
    "mimic_md",
    "mimic_md_estimator",
    "one_hot_features",
    "signed_one_hot_features",
    "soft_value_iteration",
    "split_dataset",
    "tail",
    "vail",
    "valuedice",
    "valuedice_objective",
    "visit_counts",
    "visited_states",
]
