"""The recipes' compile switch (ilrl.fast.toolchain): auto compiles where the toolchain check
passes and falls back to eager with one line where it fails; the check runs once and is read from
the cache file afterwards; true stops naming the compiler; ILRL_COMPILE=0 makes auto eager; the
inductor cache goes to ilrl's cache folder unless the user chose one. The toolchain check is faked
here (no compilation); the slow test compiles for real."""

from __future__ import annotations

import json

import pytest
import torch
from torch._inductor.runtime.cache_dir_utils import default_cache_dir
from torchrl.data import Bounded

from ilrl.config import ConfigError
from ilrl.fast import toolchain
from ilrl.fast.compiled import CompiledPPOStep, CompiledStep
from ilrl.fast.toolchain import resolve_compile
from ilrl.modules import make_actor, make_value
from ilrl.rl import PPOUpdater


@pytest.fixture
def fake_toolchain(tmp_path, monkeypatch):
    """A toolchain check that only counts its calls and answers ``answer["problem"]``."""
    monkeypatch.setenv("ILRL_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("ILRL_COMPILE", raising=False)
    monkeypatch.setenv("TORCHINDUCTOR_CACHE_DIR", default_cache_dir())  # what importing torch leaves there
    answer = {"problem": None, "calls": 0}

    def probe():
        answer["calls"] += 1
        return answer["problem"]

    monkeypatch.setattr(toolchain, "_probe", probe)
    return answer


def test_auto_compiles_where_the_toolchain_works_and_checks_it_once(fake_toolchain, tmp_path, capsys):
    import os

    assert resolve_compile("auto") is True
    assert resolve_compile("auto", "ppo.compile") is True and resolve_compile(True) is True
    assert fake_toolchain["calls"] == 1  # then read from the cache file
    (record,) = json.loads((tmp_path / "cache" / "toolchain.json").read_text()).values()
    assert record["problem"] is None and record["compiler"] == os.path.realpath(record["compiler"])
    assert os.environ["TORCHINDUCTOR_CACHE_DIR"] == str(tmp_path / "cache" / "torchinductor")
    assert capsys.readouterr().err == ""


def test_auto_runs_a_short_run_eager_without_checking_and_true_still_compiles(fake_toolchain, capsys):
    """repays=False (a BC run under BC_AUTO_MIN_UPDATES updates): auto is eager, quietly, with no
    toolchain check; true compiles regardless."""
    assert resolve_compile("auto", repays=False) is False and fake_toolchain["calls"] == 0
    assert resolve_compile(True, repays=False) is True and fake_toolchain["calls"] == 1
    assert capsys.readouterr().err == ""


def test_bc_auto_compiles_from_its_break_even_on():
    from ilrl.fast.toolchain import BC_AUTO_MIN_UPDATES
    from ilrl.recipes import compose_config

    assert compose_config("bc")["updates"] < BC_AUTO_MIN_UPDATES  # the default Doors run stays eager


def test_auto_falls_back_to_eager_with_one_line_and_true_names_the_compiler(fake_toolchain, capsys):
    fake_toolchain["problem"] = "compiling a test function failed: fatal error: omp.h: No such file"
    assert resolve_compile("auto", "ppo.compile") is False
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("ilrl: ppo.compile=auto runs eager steps: the C++ compiler /")
    assert "omp.h" in err
    with pytest.raises(ConfigError, match=r"^compile=true needs a working C\+\+ compiler .*the C\+\+ compiler /") as error:
        resolve_compile(True)
    assert error.value.keys == ["compile"]
    assert fake_toolchain["calls"] == 1


def test_no_compiler_at_all(fake_toolchain, monkeypatch, capsys):
    monkeypatch.setattr(toolchain, "cpp_compiler", lambda: None)
    assert resolve_compile("auto") is False
    assert "no C++ compiler that runs (looked for" in capsys.readouterr().err
    with pytest.raises(ConfigError, match="set CXX to name another"):
        resolve_compile(True, "ppo.compile")
    assert fake_toolchain["calls"] == 0


def test_false_the_environment_switch_and_bad_values(fake_toolchain, monkeypatch, capsys):
    assert resolve_compile(False) is False
    monkeypatch.setenv("ILRL_COMPILE", "0")
    assert resolve_compile("auto") is False and fake_toolchain["calls"] == 0
    assert resolve_compile(True) is True and fake_toolchain["calls"] == 1  # true still compiles
    assert capsys.readouterr().err == ""
    for bad in ("yes", 1, None, "true"):
        with pytest.raises(ConfigError, match=r"^ppo.compile: must be auto, true or false") as error:
            resolve_compile(bad, "ppo.compile")
        assert error.value.keys == ["ppo.compile"]


def test_a_users_own_inductor_cache_is_kept(fake_toolchain, tmp_path, monkeypatch):
    import os

    monkeypatch.setenv("TORCHINDUCTOR_CACHE_DIR", str(tmp_path / "mine"))
    assert resolve_compile("auto") is True
    assert os.environ["TORCHINDUCTOR_CACHE_DIR"] == str(tmp_path / "mine")


def test_a_step_without_a_compiled_form(fake_toolchain, tmp_path):
    """auto runs such a step eager without asking; true says why it cannot compile it."""
    actor = make_actor(3, Bounded(-1, 1, shape=(2,)), hidden_sizes=(8,))
    critic = make_value(3, hidden_sizes=(8,))
    assert isinstance(PPOUpdater(actor, critic, compile="auto").compiled, CompiledPPOStep)
    assert PPOUpdater(actor, critic, compile="auto", direct=False).compiled is None
    with pytest.raises(ValueError, match="compile=true: it compiles the direct path"):
        PPOUpdater(actor, critic, compile=True, direct=False)
    fake_toolchain["problem"] = "compiling a test function failed"
    (tmp_path / "cache" / "toolchain.json").unlink()  # the first answer was recorded
    assert PPOUpdater(actor, critic, compile="auto").compiled is None
    sgd = torch.optim.SGD(actor.parameters(), lr=0.1)
    assert "plain torch.optim.Adam" in CompiledStep.unsupported(actor, sgd)
    assert CompiledStep.unsupported(actor, torch.optim.Adam(actor.parameters())) is None


@pytest.mark.slow
def test_the_bc_recipe_compiles_with_auto_and_keeps_the_cache(tmp_path, monkeypatch):
    """The real check and compilation: BC's default compile=auto fills ilrl's inductor cache (on a
    run counted as long enough to repay it)."""
    from ilrl.recipes import run_recipe

    monkeypatch.setattr(toolchain, "BC_AUTO_MIN_UPDATES", 50)  # the recipe reads it when it is loaded
    monkeypatch.setenv("ILRL_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("ILRL_COMPILE", raising=False)
    monkeypatch.setenv("TORCHINDUCTOR_CACHE_DIR", default_cache_dir())
    torch._dynamo.reset()  # a step of the same sizes compiled earlier in this process would be reused
    metrics = run_recipe("bc", ["updates=50", "eval_every=50", f"run_dir={tmp_path / 'run'}", "progress=false"])
    assert metrics["updates"] == 50
    (record,) = json.loads((tmp_path / "cache" / "toolchain.json").read_text()).values()
    assert record["problem"] is None
    assert any((tmp_path / "cache" / "torchinductor").rglob("*.so"))
