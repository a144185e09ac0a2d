"""Experiment trackers (``logger=wandb|tensorboard|mlflow``) and ``record_video``: the config, the
names, the final metrics and one run across resume; ``WANDB_MODE=disabled`` writes nothing."""

import json
import os
import struct
import subprocess
import sys
from functools import partial
from pathlib import Path

import pytest
from PIL import Image

from ilrl.run import Run

ROOT = Path(__file__).resolve().parents[1]


def toy_run(run_dir, **options) -> Run:
    cfg = {"seed": 0, "run_dir": str(run_dir), "progress": False, "optim": {"lr": 0.001}, "updates": 4, **options}
    return Run(cfg, algo="toy", schema={"optim.lr": 0.001, "updates": 4})


def train(run: Run, steps: int = 4) -> dict:
    for step in run.steps(steps):
        run.counters["env_steps"] = 10 * (step + 1)
        run.log({"loss/toy": 1.0 / (step + 1), "eval/return_mean": float(step)}, step + 1)
    return run.finish({"return_mean": 3.0, "return_std": 0.5})


# --- wandb ---------------------------------------------------------------------------------------
def wandb_records(path: Path) -> list:
    """The records of an offline wandb run file (``run-<id>.wandb``: a LevelDB-style log of
    32 KiB blocks after a 7-byte header, each record a wandb ``Record`` protobuf)."""
    from wandb.proto import wandb_internal_pb2

    data, pos, part, records = path.read_bytes(), 7, b"", []
    while pos + 7 <= len(data):
        if 32768 - pos % 32768 < 7:  # a block's tail too short for a header is padding
            pos += 32768 - pos % 32768
            continue
        length, kind = struct.unpack("<HB", data[pos + 4: pos + 7])
        part += data[pos + 7: pos + 7 + length]
        pos += 7 + length
        if kind in (1, 4):  # a full record, or the last piece of one
            record = wandb_internal_pb2.Record()
            record.ParseFromString(part)
            records.append(record)
            part = b""
    return records


# Runs recipes/bc/bc.py, sending itself SIGINT (Ctrl-C) right after the checkpoint at step 100:
# the run stops after the next step, checkpoints and exits with status 130.
INTERRUPT_AFTER_FIRST_CHECKPOINT = """
import os, signal, sys
import ilrl.run
save = ilrl.run.Run.save_checkpoint
def interrupting(self, step):
    path = save(self, step)
    if step == 100 and not self.options["resume"]:
        os.kill(os.getpid(), signal.SIGINT)
    return path
ilrl.run.Run.save_checkpoint = interrupting
sys.argv = ["bc.py", *sys.argv[1:]]
exec(compile(open("recipes/bc/bc.py").read(), "recipes/bc/bc.py", "exec"), {"__name__": "__main__"})
"""


@pytest.mark.slow
def test_wandb_offline_run_interrupted_and_resumed_is_one_run_with_config_and_final_metrics(tmp_path):
    run_dir = tmp_path / "run"
    env = {**os.environ, "WANDB_MODE": "offline", "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    args = ["updates=200", "eval_every=100", "checkpoint_every=100", "logger=wandb", "project=ilrl-test",
            "group=doors-bc", "tags=[smoke,bc]", f"run_dir={run_dir}", "progress=false"]
    first = subprocess.run([sys.executable, "-c", INTERRUPT_AFTER_FIRST_CHECKPOINT, *args], cwd=ROOT, env=env,
                           capture_output=True, text=True, timeout=600)
    assert first.returncode == 130, first.stderr[-2000:]
    assert not (run_dir / "metrics.json").exists()
    second = subprocess.run([sys.executable, "-c", INTERRUPT_AFTER_FIRST_CHECKPOINT, *args, "resume=true"], cwd=ROOT,
                            env=env, capture_output=True, text=True, timeout=600)
    assert second.returncode == 0, second.stderr[-2000:]
    metrics = json.loads((run_dir / "metrics.json").read_text())

    run_id = json.loads((run_dir / "tracker.json").read_text())["wandb"]
    files = sorted((run_dir / "wandb").glob("offline-run-*/run-*.wandb"))
    assert len(files) == 2 and {path.name for path in files} == {f"run-{run_id}.wandb"}  # one run, resumed
    records = [wandb_records(path) for path in files]
    for part in records:
        (run,) = [r.run for r in part if r.WhichOneof("record_type") == "run"]
        assert run.run_id == run_id and run.project == "ilrl-test" and run.run_group == "doors-bc"
        assert list(run.tags) == ["smoke", "bc"] and run.display_name == "bc-doors-seed0"
        config = {item.key: json.loads(item.value_json) for item in run.config.update}
        assert config["env"] == "doors" and config["optim"]["lr"] == 0.001 and config["updates"] == 200
    # the history goes on where the interrupted part stopped, on the samples-seen axis
    logged = [json.loads(item.value_json) for part in records for r in part if r.WhichOneof("record_type") == "history"
              for item in r.history.item if list(item.nested_key) == ["train/samples_seen"]]
    assert logged == sorted(logged) and logged[-1] == metrics["samples_seen"] == 200 * 64
    summary = {item.key: json.loads(item.value_json) for r in records[1] if r.WhichOneof("record_type") == "summary"
               for item in r.summary.update if item.key}
    for key in ("return_mean", "return_std", "normalized_return", "updates", "samples_seen", "seed", "run_dir"):
        assert summary[key] == metrics[key], key


def test_wandb_mode_disabled_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.setenv("WANDB_MODE", "disabled")
    run = toy_run(tmp_path / "run", logger="wandb", wandb_mode="offline")
    assert run.logger is None
    train(run)
    assert not (tmp_path / "run" / "wandb").exists() and not (tmp_path / "run" / "tracker.json").exists()


def test_the_tracker_id_is_kept_only_by_a_resumed_run(tmp_path):
    run = toy_run(tmp_path / "run", logger="none")
    first = run._tracker_id("wandb")
    train(run)
    resumed = toy_run(tmp_path / "run", logger="none", resume=True)
    assert resumed._tracker_id("wandb") == first
    resumed.close()
    fresh = toy_run(tmp_path / "run", logger="none")
    assert fresh._tracker_id("wandb") != first
    fresh.close()


# --- TensorBoard, MLflow ----------------------------------------------------------------------
def test_tensorboard_logs_against_env_steps_with_config_and_final_metrics(tmp_path):
    pytest.importorskip("tensorboard")
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    train(toy_run(tmp_path / "run", logger="tensorboard"))
    events = EventAccumulator(str(tmp_path / "run" / "tensorboard")).Reload()
    assert [event.step for event in events.Scalars("eval/return_mean")] == [10, 20, 30, 40]
    assert [event.value for event in events.Scalars("train/env_steps")] == [10, 20, 30, 40]
    hparams = events.PluginTagToContent("hparams")
    assert hparams and events.Scalars("final/return_mean")[0].value == 3.0


def test_mlflow_gets_the_config_names_and_final_metrics(tmp_path):
    pytest.importorskip("mlflow")
    from mlflow.tracking import MlflowClient

    train(toy_run(tmp_path / "run", logger="mlflow", project="ilrl-test", run_name="toy-0", tags=["a"]))
    client = MlflowClient(tracking_uri=f"sqlite:///{tmp_path / 'run' / 'mlflow.db'}")
    (run,) = client.search_runs([client.get_experiment_by_name("ilrl-test").experiment_id])
    assert run.data.params["optim.lr"] == "0.001" and run.data.tags["mlflow.runName"] == "toy-0"
    assert run.data.metrics["final/return_mean"] == 3.0 and run.info.status == "FINISHED"
    assert [m.step for m in client.get_metric_history(run.info.run_id, "eval/return_mean")] == [10, 20, 30, 40]


def test_a_tracker_whose_package_is_missing_is_named(tmp_path, monkeypatch):
    import importlib.util

    from ilrl.config import ConfigError

    find_spec = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "mlflow" else find_spec(name, *a))
    with pytest.raises(ConfigError, match=r"logger=mlflow needs the mlflow package: pip install 'ilrl\[trackers\]'"):
        toy_run(tmp_path / "run", logger="mlflow")


# --- record_video -------------------------------------------------------------------------------
def test_record_video_writes_a_gif_of_an_evaluation_episode(tmp_path):
    import imageio.v3 as iio
    import torch

    from ilrl.envs import make_env

    make = partial(make_env, "gym:InvertedPendulum-v5", seed=1, max_episode_steps=6)

    def policy(td):  # no push: the pole stays up for the 6 steps
        return td.set("action", torch.zeros(1, 1))

    assert toy_run(tmp_path / "off", logger="none").record_video(policy, make) is None  # off by default
    run = toy_run(tmp_path / "run", logger="csv", record_video=True)
    before = torch.get_rng_state()
    path = run.record_video(policy, make)
    assert torch.equal(torch.get_rng_state(), before)  # the run's generators are untouched
    assert path == tmp_path / "run" / "videos" / "eval_video.gif"
    frames = iio.imread(path)
    assert frames.ndim == 4 and frames.shape[-1] == 3
    # 6 steps and the first observation, 1/30 s each; the GIF writer merges identical consecutive
    # frames (a still pole), adding their durations, so the total duration is what is fixed
    with Image.open(path) as gif:
        durations = [gif.seek(i) or gif.info["duration"] for i in range(gif.n_frames)]
    assert gif.n_frames <= 7 and sum(durations) == pytest.approx(7 * 1000 / 30, abs=10 * gif.n_frames)  # GIF: 10 ms units
    assert run.record_video(policy, partial(make_env, "doors")) is None  # no pixels: a notice, no video
    run.close()


@pytest.mark.slow
def test_a_recipe_with_record_video_writes_a_gif_and_the_same_numbers(tmp_path):
    from ilrl.recipes import run_recipe

    common = ["env=gym:InvertedPendulum-v5", "total_frames=96", "init_random_frames=48", "eval_every=48",
              "eval_episodes=1", "eval_num_envs=1", "max_episode_steps=20", "batch_size=16", "progress=false"]
    recorded = run_recipe("sac", [*common, "record_video=true", f"run_dir={tmp_path / 'video'}"])
    plain = run_recipe("sac", [*common, f"run_dir={tmp_path / 'plain'}"])
    assert (tmp_path / "video" / "videos" / "eval_video.gif").stat().st_size > 0
    assert recorded["return_mean"] == plain["return_mean"]
