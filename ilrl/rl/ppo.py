"""PPO's update on a collected batch: TorchRL's ``ClipPPOLoss`` and ``GAE``, epochs of shuffled
minibatches. The GAIL/AIRL/InfoGAIL recipes reuse it with a learned reward in ``("next", "reward")``.

``PPOUpdater`` computes ClipPPOLoss's terms on the networks' tensors directly where the actor and
critic have the layouts ilrl's factories build (``direct=True``, the default): the same formulas,
ops and random draws as ``ClipPPOLoss.forward``, without its per-call TensorDict and distribution
machinery (:class:`~ilrl.fast.ppo.DirectPPOLoss`). ``direct=False`` runs ClipPPOLoss itself.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping

import torch
from tensordict import TensorDictBase
from torchrl.objectives import ClipPPOLoss
from torchrl.objectives.value import GAE

from ilrl.data.rows import gather_rows
from ilrl.fast.compiled import CompiledPPOStep
from ilrl.fast.ppo import DirectPPOLoss
from ilrl.fast.toolchain import resolve_compile
from ilrl.objectives.training import adam, optimizer_step


class PPOUpdater:
    """Clipped-surrogate PPO (Schulman et al. 2017) on [B, T] batches from a TorchRL collector.

    GAE bootstraps through truncation and stops at termination (TorchRL's ``terminated`` key), so
    a time limit is never mistaken for a terminal state. ``direct`` (default): minibatch losses go
    through :class:`~ilrl.fast.ppo.DirectPPOLoss` wherever it reproduces ClipPPOLoss; ``False``
    always runs ClipPPOLoss. Both train the same parameters, held by ``self.loss``.

    ``compile``: each minibatch step (the direct loss, its gradient, clipping and Adam's update on
    the optimizer's own state) runs as one ``torch.compile``'d function
    (:class:`~ilrl.fast.compiled.CompiledPPOStep`): the same update up to floating-point rounding,
    faster on a CPU at small networks and minibatches (BENCHMARKS.md, GAIL-PPO throughput), after a
    compilation on the first update. ``False`` (the default): eager steps by ``optimizer_step``.
    ``"auto"`` (the recipes' ``ppo.compile`` default): compiled where the C++ toolchain works and
    the direct path applies, else eager (:func:`~ilrl.fast.toolchain.resolve_compile`).

    ``diagnostics``: on which minibatches the direct path computes ClipPPOLoss's diagnostics
    (``clip_fraction``, ``kl_approx``, ``entropy``, ``explained_variance``, ``ESS``, ``max_ratio``,
    ``mean_ratio``): ``"epoch"`` (default) the last of each epoch, ``"minibatch"`` every one, as
    ClipPPOLoss does. They are detached, so training is the same either way; every minibatch's were
    about 6% of an update's time here (BENCHMARKS.md, PPO). ``update`` averages each statistic
    over the minibatches that computed it, and reports how many ``epochs`` it ran.

    ``target_kl``: stop an update early, after the first epoch whose last minibatch's
    ``kl_approx`` (measured before its step) is above it; ``None`` (default) always runs ``epochs``.
    It bounds how far one batch can move the policy, the usual early stop of PPO implementations
    (recipes/rilco/README.md measures it against the fall after a BC warm start).

    Example:
        >>> import torch
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.modules import make_actor, make_value
        >>> env = DoorsEnv(batch_size=4)
        >>> ppo = PPOUpdater(make_actor(225, env.action_spec_unbatched), make_value(225), minibatch_size=32)
        >>> with torch.no_grad():
        ...     batch = env.rollout(16, ppo.actor)
        >>> stats = ppo.update(batch)
        >>> sorted(k for k in stats if k.startswith("loss"))
        ['loss_critic', 'loss_entropy', 'loss_objective']
    """

    def __init__(
        self,
        actor,
        critic,
        *,
        gamma: float = 0.99,
        lmbda: float = 0.95,
        clip_epsilon: float = 0.2,
        entropy_coeff: float = 0.01,
        critic_coeff: float = 0.5,
        normalize_advantage: bool = True,
        epochs: int = 4,
        minibatch_size: int = 256,
        lr: float = 3e-4,
        max_grad_norm: float | None = 0.5,
        anneal_lr: bool = False,
        total_updates: int | None = None,
        direct: bool = True,
        diagnostics: str = "epoch",
        compile: bool | str = False,
        target_kl: float | None = None,
    ):
        if diagnostics not in ("epoch", "minibatch"):
            raise ValueError(f"diagnostics must be 'epoch' or 'minibatch', got {diagnostics!r}")
        if target_kl is not None and not target_kl > 0:
            raise ValueError(f"target_kl must be a positive number or None, got {target_kl!r}")
        self.target_kl = target_kl
        self.diagnostics = diagnostics
        self.actor = actor
        self.critic = critic
        self.loss = ClipPPOLoss(
            actor,
            critic,
            clip_epsilon=clip_epsilon,
            entropy_coeff=entropy_coeff,
            critic_coeff=critic_coeff,
            loss_critic_type="smooth_l1",
            normalize_advantage=normalize_advantage,
        )
        # ClipPPOLoss's forward on the networks directly (ilrl.fast.ppo); None: ClipPPOLoss itself runs.
        self.direct = DirectPPOLoss.build(self.loss) if direct else None
        unsupported = None if self.direct is not None else (
            "it compiles the direct path, which this actor/critic/setting does not take (direct=False, or a "
            "layout DirectPPOLoss does not reproduce)")
        use_compiled = resolve_compile(compile, "compile", unsupported)
        self.advantage = GAE(gamma=gamma, lmbda=lmbda, value_network=critic, average_gae=False)
        self.optimizer = adam(self.loss.parameters(), lr=lr)
        # anneal_lr: lr falls linearly to 0 over the run's total_updates update() calls (PPO's usual
        # schedule), so that the last policy is not one of the oscillations of adversarial training.
        self.scheduler = None
        if anneal_lr:
            if not total_updates:
                raise ValueError("anneal_lr needs total_updates (the number of update() calls of the run)")
            self.scheduler = torch.optim.lr_scheduler.LambdaLR(
                self.optimizer, lambda done: max(0.0, 1.0 - done / total_updates))
        self.epochs = epochs
        self.minibatch_size = minibatch_size
        self.max_grad_norm = max_grad_norm
        self.compiled = CompiledPPOStep(self.direct, self.optimizer, max_grad_norm) if use_compiled else None

    @classmethod
    def from_config(cls, actor, critic, config: Mapping, *, total_updates: int | None = None) -> PPOUpdater:
        return cls(actor, critic, total_updates=total_updates, **dict(config))

    def state_dict(self) -> dict:
        state = {"loss": self.loss.state_dict(), "optimizer": self.optimizer.state_dict()}
        if self.scheduler is not None:
            state["scheduler"] = self.scheduler.state_dict()
        return state

    def load_state_dict(self, state: Mapping) -> None:
        self.loss.load_state_dict(state["loss"])
        self.optimizer.load_state_dict(state["optimizer"])
        if self.scheduler is not None:
            self.scheduler.load_state_dict(state["scheduler"])

    def losses(self, batch: TensorDictBase, diagnostics: bool = True) -> TensorDictBase:
        """ClipPPOLoss's output on a minibatch (``loss_objective``, ``loss_entropy``,
        ``loss_critic`` and, unless ``diagnostics`` is false on the direct path, its diagnostics),
        through the direct path when it applies to the batch."""
        if self.direct is not None and self.direct.applies_to(batch):
            return self.direct(batch, diagnostics=diagnostics)
        return self.loss(batch)

    def update(self, batch: TensorDictBase, critic_only: bool = False) -> dict[str, float]:
        """GAE on the [B, T] batch, then ``epochs`` passes of shuffled minibatches; mean stats.
        ``critic_only``: step on ``loss_critic`` alone, the policy untouched (a critic warm-up: after a
        BC warm start the value net is still random, and its first advantages would push the cloned
        policy off the demonstrations before the critic has fitted the imitation reward)."""
        with torch.no_grad():
            self.advantage(batch)
        flat = batch.reshape(-1)
        tensors = None  # the compiled step's inputs
        if self.direct is not None and self.direct.applies_to(flat):
            # The direct path reads a few entries: each minibatch then indexes those alone.
            flat = flat.select(*self.direct.in_keys, strict=False)
            if self.compiled is not None and self.direct.takes_shapes(flat):
                tensors = {key: flat.get(key) for key in self.direct.in_keys}
        totals: dict[str, float] = {}
        counts: dict[str, int] = {}
        starts = range(0, flat.shape[0], self.minibatch_size)
        epochs_run, kl_approx = 0, 0.0
        for _ in range(self.epochs):
            if self.target_kl is not None and epochs_run and kl_approx > self.target_kl:
                break
            epochs_run += 1
            order = torch.randperm(flat.shape[0])
            for start in starts:
                diagnostics = self.diagnostics == "minibatch" or start == starts[-1]
                rows = order[start : start + self.minibatch_size]
                if tensors is not None:
                    minibatch = {key: value.index_select(0, rows) for key, value in tensors.items()}
                    stats = self.compiled(minibatch, diagnostics, critic_only)
                else:
                    losses = self.losses(gather_rows(flat, rows), diagnostics)
                    if critic_only:
                        losses = losses.exclude("loss_objective", "loss_entropy")
                    stats = optimizer_step(losses, self.optimizer, max_grad_norm=self.max_grad_norm)
                for name, value in stats.items():
                    totals[name] = totals.get(name, 0.0) + value
                    counts[name] = counts.get(name, 0) + 1
            kl_approx = stats.get("kl_approx", 0.0)  # the epoch's last minibatch always has diagnostics
        if self.scheduler is not None:
            with warnings.catch_warnings():
                # the compiled step updates Adam's state without calling optimizer.step(), which the
                # scheduler checks for; the schedule itself is the same
                warnings.filterwarnings("ignore", message=r"Detected call of `lr_scheduler\.step\(\)` before")
                self.scheduler.step()
        return {**{name: value / counts[name] for name, value in totals.items()}, "epochs": epochs_run}


def update_metrics(stats: Mapping[str, float], batch: TensorDictBase | None = None) -> dict[str, float]:
    """What a recipe logs of one :meth:`PPOUpdater.update`: its loss terms under ``loss/``, the rest
    of its statistics (``kl_approx``, ``clip_fraction``, ``explained_variance``, ``entropy``...)
    under ``train/ppo_``, and with ``batch`` (the collected batch) holding the policy's ``scale``,
    its mean as ``train/policy_scale_mean``: how widely the collected actions spread, which after a
    BC warm start is the spread cloned from the demonstrations.

    Example:
        >>> update_metrics({"loss_objective": 0.5, "kl_approx": 0.01})
        {'loss/loss_objective': 0.5, 'train/ppo_kl_approx': 0.01}
    """
    metrics = {f"loss/{k}" if k.startswith("loss") else f"train/ppo_{k}": v for k, v in stats.items()}
    if batch is not None and "scale" in batch.keys():
        metrics["train/policy_scale_mean"] = batch["scale"].mean().item()
    return metrics
