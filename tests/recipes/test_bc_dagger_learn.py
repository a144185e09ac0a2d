"""Small "it learns" checks of the recipes on Doors (seconds): BC fits its 240 pairs, and DAgger
beats BC on the start columns that the 240 pairs never show (source 002: DAgger gains most from a
few relabelled trajectories)."""

import statistics

from ilrl.recipes import run_recipe

HELD_OUT = range(8, 15)  # columns 0-6 and half of 7 are in the 240 pairs


def held_out_mean(metrics):
    return statistics.fmean(metrics["returns"][c] for c in HELD_OUT)


def test_bc_fits_seen_starts_and_dagger_beats_it_on_held_out(tmp_path):
    bc = run_recipe("bc", ["updates=1500", "eval_every=100000", f"run_dir={tmp_path / 'bc'}", "progress=false",
                           "logger=none"])
    expert = [19.8, 18.44, 17.2, 16.12, 15.23, 14.56, 14.14]
    assert all(abs(bc["returns"][c] - expert[c]) < 0.05 for c in range(7)), bc["returns"]
    dagger = run_recipe("dagger", ["dagger.rounds=3", "dagger.updates_per_round=600", f"run_dir={tmp_path / 'dg'}",
                                   "progress=false", "logger=none"])
    assert held_out_mean(dagger) > held_out_mean(bc) + 3.0, (dagger["returns"], bc["returns"])
    assert dagger["env_steps"] == 3 * 480
