"""``ilrl --version`` / ``-V``: the console script, ``ilrl.cli.main`` and ``python -m ilrl`` print
``ilrl.__version__`` and exit 0."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import ilrl
import ilrl.__main__
from ilrl.cli import main


@pytest.mark.parametrize("flag", ["--version", "-V"])
def test_cli_main_prints_the_version(flag, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main([flag])
    assert exit_info.value.code == 0
    assert capsys.readouterr().out.strip() == ilrl.__version__


@pytest.mark.parametrize("flag", ["--version", "-V"])
def test_python_m_ilrl_prints_the_version(flag, capsys):
    assert ilrl.__main__.main([flag]) == 0
    assert capsys.readouterr().out.strip() == ilrl.__version__


def test_console_script_prints_the_version():
    script = shutil.which("ilrl", path=str(Path(sys.executable).parent)) or shutil.which("ilrl")
    if script is None:
        pytest.skip("the ilrl console script is not installed (pip install -e .)")
    done = subprocess.run([script, "--version"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == ilrl.__version__
