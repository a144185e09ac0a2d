#!/usr/bin/env bash
# Builds benchmarks/.venv-imitation: HumanCompatibleAI/imitation 1.0.1 next to (not inside) ilrl's
# venv, for the BC and GAIL comparisons in benchmarks/bc_throughput.py and gail_throughput.py
# (mujoco for its HalfCheetah-v4, imageio for gymnasium's MuJoCo envs). torch is pinned to 2.13.0 first so
# pip takes this machine's local CPU build instead of resolving another one.
set -euo pipefail
cd "$(dirname "$0")"
VENV=.venv-imitation
python3.11 -m venv "$VENV" 2>/dev/null || python -m venv "$VENV"
. "$VENV/bin/activate"
python -m pip install --upgrade pip
python -m pip install torch==2.13.0
if ! python -m pip install imitation==1.0.1 "torch==2.13.0"; then
  echo "imitation==1.0.1 did not resolve with torch 2.13.0; installing it with --no-deps" >&2
  python -m pip install imitation==1.0.1 --no-deps
  python -m pip install "torch==2.13.0" "stable-baselines3>=2.0,<3" "gymnasium>=0.29,<1.2" \
    "numpy<2.3" tqdm "sacred>=0.8.4" "huggingface_sb3" "datasets" "rich" "tensorboard" \
    "seals" "scikit-learn" "matplotlib" "optuna" "wandb" "pandas" "cloudpickle"
fi
python -m pip install mujoco==4.0.1 imageio
python - <<'PY'
import imitation, torch, stable_baselines3, gymnasium
from imitation.algorithms import bc  # noqa: F401
from imitation.algorithms.adversarial import gail  # noqa: F401
gymnasium.make("HalfCheetah-v4")
print("imitation", imitation.__version__, "torch", torch.__version__,
      "sb3", stable_baselines3.__version__, "gymnasium", gymnasium.__version__)
PY
