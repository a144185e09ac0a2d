"""The expert zoo: experts and demonstrations that need no training and no network.

Doors' expert is scripted (the blog "Hands-On Imitation Learning: From Behaviour Cloning to
Multi-Modal Imitation Learning"), and so are the lane-keeping drivers ("Comparison of Control
Methods Based on Imitation Learning for Autonomous Driving") and the goal-chain expert. Trained
experts for gym and dm-control ids ship under ``ilrl/experts/zoo/<env>/`` (written by
``ilrl zoo train <env>``, :mod:`ilrl.experts.train`): the policy's weights, weaker snapshots,
their demonstration sets, ``metadata.json`` and a ``manifest.json`` of every file's size and
SHA-256, checked before a file is used. For an env without one, :func:`load_expert` says how to
train it or how to pass your own demonstrations (``demos.path=...``)."""

from __future__ import annotations

import hashlib
import io
import json
from pathlib import Path
from typing import TYPE_CHECKING

import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModuleBase

from ilrl.data import keys
from ilrl.envs.doors import SIZE, DoorsEnv, DoorsExpert
from ilrl.envs.goal_chain import GoalChainExpert
from ilrl.envs.highway import PurePursuitExpert
from ilrl.envs.lane import LaneExpert
from ilrl.modules.from_config import actor_from_config, deterministic_actor_from_config

if TYPE_CHECKING:
    from torchrl.data import TensorDictReplayBuffer

ZOO_DIR = Path(__file__).parent / "zoo"
SCRIPTED = {
    "doors": DoorsExpert,
    "doors-multimodal": lambda: DoorsExpert(door="from_env"),
    "lane": LaneExpert,  # the right-lane driver (the driving paper's lane keeping)
    "lane-multimodal": lambda: LaneExpert(lane=None),  # follows the episode's "lane"
    "goal-chain": GoalChainExpert,  # full speed to the goal (terminates early, on purpose)
    # the left- and the right-lane driver by sub-env, so by episode (the highway extra)
    "highway:racetrack-multimodal": lambda: PurePursuitExpert(keep_lane=("left", "right")),
}
LANE_DEMOS = 50  # trajectories in the scripted lane-keeping demonstration sets
RACETRACK_DEMOS = 30  # the two-style racetrack set: the driving paper's 30 InfoGAIL trajectories
LANE_DEMO_SEED = 1000  # the env seed of those sets, apart from the seeds that runs use (0, 1, ...)


MANIFEST = "manifest.json"  # every file of a zoo entry: its size and SHA-256, checked when it is read
# Files already checked in this process, by (path, size, mtime, ctime, inode): a file written
# since (its ctime changes even when its mtime is set back) is hashed again.
_verified: set = set()
_SHA256_HEX = frozenset("0123456789abcdef")


class ZooIntegrityError(RuntimeError):
    """A zoo file is missing, truncated or corrupted (its size or SHA-256 is not the manifest's),
    or the entry's manifest itself is malformed."""


def _sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as file:
        for block in iter(lambda: file.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def write_manifest(folder: str | Path) -> dict:
    """Record every file under a zoo entry's ``folder`` (size and SHA-256) in its ``manifest.json``."""
    from ilrl.io import atomic_write_json

    folder = Path(folder)
    files = {p.relative_to(folder).as_posix(): {"bytes": p.stat().st_size, "sha256": _sha256(p)}
             for p in sorted(folder.rglob("*")) if p.is_file() and p.name != MANIFEST}
    manifest = {"files": files}
    atomic_write_json(folder / MANIFEST, manifest)
    return manifest


def _how_to_fix(folder: Path) -> str:
    return f"reinstall ilrl, or retrain the entry with `ilrl zoo train {folder.name.replace('_', ':', 1)}`"


def read_manifest(folder: str | Path) -> dict[str, dict]:
    """The ``files`` of the zoo entry's ``manifest.json``, each entry checked: a JSON object with a
    non-negative integer ``bytes`` and a 64-digit lowercase hex ``sha256``.

    Raises:
        ZooIntegrityError: the manifest is missing, not JSON, not an object with a ``files``
            object, or has an entry of another form; the message names the file and the entry.
    """
    folder = Path(folder)
    path = folder / MANIFEST
    fix = _how_to_fix(folder)
    if not path.is_file():
        raise ZooIntegrityError(f"{folder} has no {MANIFEST}, so its files cannot be checked; {fix}")
    try:
        manifest = json.loads(path.read_bytes())
    except (ValueError, UnicodeDecodeError) as error:
        raise ZooIntegrityError(f"{path} is not valid JSON ({error}); {fix}") from None
    if not isinstance(manifest, dict) or not isinstance(manifest.get("files"), dict):
        got = type(manifest.get("files") if isinstance(manifest, dict) else manifest).__name__
        raise ZooIntegrityError(f"{path} must be a JSON object with a 'files' object of file entries, "
                                f"got {got}; {fix}")
    files = manifest["files"]
    for name, entry in files.items():
        where = f"{path} entry {name!r}"
        if not isinstance(entry, dict):
            raise ZooIntegrityError(f"{where} must be an object with 'bytes' and 'sha256', got {entry!r}; {fix}")
        size, digest = entry.get("bytes"), entry.get("sha256")
        if not isinstance(size, int) or isinstance(size, bool) or size < 0:
            raise ZooIntegrityError(f"{where} field 'bytes' must be a non-negative integer, got {size!r}; {fix}")
        if not isinstance(digest, str) or len(digest) != 64 or not set(digest) <= _SHA256_HEX:
            raise ZooIntegrityError(f"{where} field 'sha256' must be 64 lowercase hex digits, got {digest!r}; {fix}")
        if name.startswith("/") or ".." in name.split("/"):
            raise ZooIntegrityError(f"{where}: not a relative path inside the entry; {fix}")
    return files


def _check_entry(folder: Path, name: str, files: dict) -> dict:
    if name not in files:
        raise ZooIntegrityError(f"{folder / MANIFEST} has no entry for {name}; {_how_to_fix(folder)}")
    return files[name]


def read_file(folder: str | Path, name: str) -> bytes:
    """The bytes of the zoo entry's file ``name``, read once and checked against the manifest
    (size and SHA-256) before they are returned: what the caller uses is exactly what was checked.

    Raises:
        ZooIntegrityError: naming the file and what is wrong with it.
    """
    folder = Path(folder)
    expected = _check_entry(folder, name, read_manifest(folder))
    path, fix = folder / name, _how_to_fix(folder)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise ZooIntegrityError(f"{path} is missing; {fix}") from None
    if len(data) != expected["bytes"]:
        raise ZooIntegrityError(f"{path} is truncated or damaged: {len(data)} bytes, the manifest says "
                                f"{expected['bytes']}; {fix}")
    if hashlib.sha256(data).hexdigest() != expected["sha256"]:
        raise ZooIntegrityError(f"{path} is corrupted: its SHA-256 is not the manifest's; {fix}")
    return data


def verify_files(folder: str | Path, *prefixes: str) -> None:
    """Check the files of the zoo entry ``folder`` whose path starts with one of ``prefixes`` (every
    file when none is given) against its manifest: each must exist with the recorded size and
    SHA-256. A file checked before in this process is hashed again unless its size, mtime, ctime
    and inode are unchanged (a write in place changes its ctime).

    Raises:
        ZooIntegrityError: naming the file and what is wrong with it (or with the manifest).
    """
    folder = Path(folder)
    fix = _how_to_fix(folder)
    files = read_manifest(folder)
    if prefixes and not any(name.startswith(prefixes) for name in files):
        raise ZooIntegrityError(f"{folder / MANIFEST} lists no file under {', '.join(prefixes)}; {fix}")
    for name, expected in files.items():
        if prefixes and not name.startswith(prefixes):
            continue
        path = folder / name
        if not path.is_file():
            raise ZooIntegrityError(f"{path} is missing; {fix}")
        stat = path.stat()
        if stat.st_size != expected["bytes"]:
            raise ZooIntegrityError(f"{path} is truncated or damaged: {stat.st_size} bytes, the manifest says "
                                    f"{expected['bytes']}; {fix}")
        key = (str(path), stat.st_size, stat.st_mtime_ns, stat.st_ctime_ns, stat.st_ino, expected["sha256"])
        if key not in _verified:
            if _sha256(path) != expected["sha256"]:
                raise ZooIntegrityError(f"{path} is corrupted: its SHA-256 is not the manifest's; {fix}")
            _verified.add(key)


def _json_file(folder: Path, name: str):
    data = read_file(folder, name)
    try:
        return json.loads(data)
    except (ValueError, UnicodeDecodeError) as error:
        raise ZooIntegrityError(f"{folder / name} is not valid JSON ({error}); {_how_to_fix(folder)}") from None


def shipped_envs() -> list[str]:
    """Env ids with an expert: the scripted ones and those with a folder in the zoo."""
    shipped = sorted(p.name.replace("_", ":", 1) for p in ZOO_DIR.glob("*") if p.is_dir()) if ZOO_DIR.exists() else []
    return sorted(SCRIPTED) + shipped


def zoo_folder(env_id: str) -> Path:
    folder = ZOO_DIR / env_id.replace(":", "_", 1)
    if not (folder / "metadata.json").exists():
        raise KeyError(f"no expert for {env_id!r} in the zoo (available: {shipped_envs()}); train one with "
                       f"`ilrl zoo train {env_id}` or pass recorded demonstrations with demos.path=...")
    return folder


def zoo_metadata(env_id: str) -> dict:
    """The zoo entry's metadata: expert and snapshot returns, env steps, normalizer statistics."""
    return _json_file(zoo_folder(env_id), "metadata.json")


def reference_returns(env_id: str) -> dict:
    """``{"expert_return", "random_return"}`` of a shipped (non-Doors) zoo env: its expert
    demonstrations' mean return and a uniform random policy's, the two ends of
    ``normalized_return``; ``{}`` for any other env, scripted ones included (Doors' ``evaluate``
    knows its own)."""
    if env_id in SCRIPTED or env_id not in shipped_envs():
        return {}
    meta = zoo_metadata(env_id)
    return {"expert_return": meta["expert"]["demo_return_mean"], "random_return": meta["random_return"]}


def build_zoo_actor(policy: dict, env):
    """Rebuild a zoo actor from its ``policy.json`` (recipe name and policy sub-config), as the
    recipe built it (:func:`ilrl.modules.actor_from_config`, or the deterministic one for TD3)."""
    build = deterministic_actor_from_config if policy["recipe"] == "td3" else actor_from_config
    return build(policy["policy"], env)


def load_expert(env_id: str, quality: str = "expert") -> TensorDictModuleBase:
    """The expert policy for ``env_id`` as a TensorDictModule writing ``action`` (a trained one is
    read from the zoo; ``quality="snapshot1"``... gives a weaker snapshot). No training, no network.

    Example:
        >>> type(load_expert("doors")).__name__
        'DoorsExpert'
    """
    if env_id in SCRIPTED:
        if quality != "expert":
            raise KeyError(f"{env_id} has a scripted expert only, no {quality!r}")
        return SCRIPTED[env_id]()
    from ilrl.envs import make_env

    folder = zoo_folder(env_id)
    weights = folder / "expert.pt" if quality == "expert" else folder / "snapshots" / f"{quality}.pt"
    if not weights.exists():
        names = ["expert"] + sorted(p.stem for p in (folder / "snapshots").glob("*.pt"))
        raise KeyError(f"{env_id} has no {quality!r} in the zoo; available: {names}")
    policy = _json_file(folder, "policy.json")
    data = read_file(folder, weights.relative_to(folder).as_posix())  # torch.load reads the checked bytes
    actor = build_zoo_actor(policy, make_env(env_id))
    try:
        state = torch.load(io.BytesIO(data), weights_only=True)  # weights only: no code runs
        actor.load_state_dict(state)
    except Exception as error:  # noqa: BLE001 - any failure here is the file's
        raise ZooIntegrityError(f"{weights} is not the policy's weights ({type(error).__name__}: "
                                f"{str(error).splitlines()[0] if str(error) else ''}); {_how_to_fix(folder)}") from None
    return actor


def expert_demonstrations(env_id: str, n_trajectories: int | None = None, *, quality: str = "expert",
                          multimodal_doors_per_start: int = 1) -> TensorDictReplayBuffer:
    """Demonstrations of the zoo expert for ``env_id`` as a TED replay buffer.

    Args:
        env_id: an id of :func:`shipped_envs` (scripted: ``doors``, ``doors-multimodal``, ``lane``,
            ``lane-multimodal``, ``goal-chain``, ``highway:racetrack-multimodal``; shipped:
            ``gym:...`` and ``dmc:...`` ids).
        n_trajectories: keep only the first that many episodes (by episode id); ``None``: all.
        quality: ``"expert"``, or a snapshot (``"snapshot1"``, ...: weaker policies saved during
            the expert's training) of a shipped env; scripted envs have ``"expert"`` only.
        multimodal_doors_per_start: on ``doors-multimodal``, trajectories per (door, start) pair.

    Returns:
        A ``TensorDictReplayBuffer`` over a ``LazyMemmapStorage`` sized to its transitions (a
        memmap-backed copy: the shipped files are never written), one TED row per transition,
        episodes contiguous and in episode-id order, with ``buffer.metadata`` (``env_name``,
        ``n_episodes``, ``n_transitions``, ``episode_returns``, ``return_mean``, ``return_std``,
        observation and action shapes and dtypes, ``quality``, ...).

    Every row holds ``observation``, ``action``, ``episode`` (int64 id), ``step_count`` and under
    ``"next"`` ``observation``, ``reward`` [1], ``done``, ``terminated`` and ``truncated`` [1]
    (bool) and ``step_count``; the buffer adds its ``index``. The done flags are set on an
    episode's last row only, ``terminated`` where the env ended it, ``truncated`` where the time
    limit did. Env extras ride along (root and ``"next"``): ``position`` and ``start_column`` on
    Doors (plus ``door`` on ``doors-multimodal``; Doors actions are int64 move indices []), ``pose``
    on Lane (plus ``lane`` on ``lane-multimodal``).

    On Doors: one trajectory per start column, ordered by column (the Hands-On Imitation Learning
    blog's set, 15 x 32 transitions); on ``doors-multimodal``, each start is demonstrated through
    each of the three doors (``3 * 15`` trajectories, door-major), unlabelled for the learner but
    with ``door`` kept. On ``lane``: 50 (or ``n_trajectories``) episodes of the right-lane driver,
    150 steps each (env seed 1000); on ``lane-multimodal`` the target lane alternates left, right,
    ... by episode, so any prefix holds both styles (``lane`` kept for metrics, hidden from the
    learner). On ``highway:racetrack-multimodal`` (the ``highway`` extra): 30 (or
    ``n_trajectories``) episodes of 150 steps from anywhere on the lap (env seed 1000), the
    left-lane pure-pursuit driver on even episodes and the right-lane one on odd ones (``road_lane``
    kept for metrics). On ``goal-chain``: 50 (or ``n_trajectories``) episodes of the full-speed expert, each
    ending at the goal (terminated) after 17 or 18 steps (env seed 1000).

    The gym and dm-control sets are read from ``ilrl/experts/zoo/<env>/demos/<quality>/`` and
    checked against the entry's manifest first (:class:`ZooIntegrityError` if a file differs).
    Their rows hold float32 observations and actions at the env's shapes (no ``door``/``lane``
    extras), recorded with the deterministic policy (SAC's mean action). Every ``expert`` set has
    25 trajectories:

    ==========================  ============  ==========================================
    env                         transitions   episode ends (expert set)
    ==========================  ============  ==========================================
    ``gym:Hopper-v5``           25,000        25 truncated at 1,000 steps
    ``gym:Walker2d-v5``         24,689        24 truncated at 1,000, 1 terminated (689)
    ``gym:HalfCheetah-v5``      25,000        25 truncated at 1,000 steps
    ``gym:InvertedPendulum-v5`` 25,000        25 truncated at 1,000 steps
    ``gym:Pendulum-v1``         5,000         25 truncated at 200 steps
    ``dmc:cheetah-run``         25,000        25 truncated at 1,000 steps
    ``dmc:walker-walk``         25,000        25 truncated at 1,000 steps
    ==========================  ============  ==========================================

    dm-control tasks never terminate (every episode ends at the time limit). The snapshot sets
    (``snapshot1``..``snapshot4``; ``dmc:walker-walk`` has three) hold 5 (dm-control), 10
    (HalfCheetah, Walker2d) or 25 (Hopper, InvertedPendulum, Pendulum) trajectories each; on
    Hopper and InvertedPendulum every snapshot episode terminates (the policy falls), on Walker2d
    29 of the 40 do, on HalfCheetah, Pendulum and dm-control every one is truncated. The returns of each set
    are in :func:`zoo_metadata`.

    Example:
        >>> demos = expert_demonstrations("doors")
        >>> len(demos), demos.metadata["n_episodes"]
        (480, 15)
    """
    from ilrl.data import collect_demonstrations, subset_trajectories

    if env_id == "doors":
        env = DoorsEnv(batch_size=SIZE)
        start = TensorDict({keys.START_COLUMN: torch.arange(SIZE)}, [SIZE])
        buffer = collect_demonstrations(env, DoorsExpert(), SIZE, reset_tensordict=start, env_name=env_id)
    elif env_id == "doors-multimodal":
        width = 3 * SIZE * multimodal_doors_per_start
        env = DoorsEnv(batch_size=width, multimodal=True)
        door = torch.arange(width) // (SIZE * multimodal_doors_per_start)
        start = TensorDict({keys.START_COLUMN: torch.arange(width) % SIZE, keys.DOOR: door}, [width])
        buffer = collect_demonstrations(env, DoorsExpert(door="from_env"), width, reset_tensordict=start, env_name=env_id)
    elif env_id in ("lane", "lane-multimodal", "goal-chain", "highway:racetrack-multimodal"):
        from ilrl.envs import make_env

        if env_id.startswith("highway:"):  # sub-env i is seeded seed + i: a smaller set is the larger one's prefix
            width = n_trajectories or RACETRACK_DEMOS
        else:  # one generator for the batch: always the whole set, then its prefix
            width = max(n_trajectories or 0, LANE_DEMOS)
        env = make_env(env_id, num_envs=width, seed=LANE_DEMO_SEED)
        reset = None
        if env_id == "lane-multimodal":
            reset = TensorDict({keys.LANE: torch.arange(width) % 2}, [width])
        buffer = collect_demonstrations(env, SCRIPTED[env_id](), width, reset_tensordict=reset, env_name=env_id)
        env.close()
    else:
        from ilrl.data import load_demonstrations

        folder = zoo_folder(env_id)
        path = folder / "demos" / quality
        if not path.exists():
            raise KeyError(f"{env_id} has no {quality!r} demonstrations; available: "
                           f"{sorted(p.name for p in path.parent.iterdir())}")
        verify_files(folder, f"demos/{quality}/")
        buffer = load_demonstrations(path)
    return subset_trajectories(buffer, n_trajectories=n_trajectories)
