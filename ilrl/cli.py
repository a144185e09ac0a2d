"""The ``ilrl`` command.

    ilrl main [--seeds 5] [--out runs/main] [--keep-checkpoints]   # the Doors table (README's first command)
    ilrl list                                    # recipes
    ilrl run bc env=doors seed=3 ...             # a recipe with hydra overrides
    ilrl gather runs/multirun/bc/<time> --by demos.noise_rate [--x demos.noise_rate] [--out DIR]
    ilrl curves out.png --group GAIL runs/gail/... --group DAC runs/dac/...   # one env-steps axis
    ilrl --version                               # prints ilrl.__version__ (also -V)

``ilrl run`` checks the composed config against the recipe's ``config.yaml``
(:func:`ilrl.config.validate_config`: types, ranges, unknown keys, the env id) before the recipe
and its heavy imports are loaded, and before anything is written. An input error (a bad config,
an unknown env id, a broken demonstration set, a damaged zoo file, a run folder in use) prints
one ``error: ...`` line on stderr and exits with status 2; ``ILRL_TRACEBACK=1`` shows the
traceback instead.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

import ilrl
from ilrl.config import ConfigError, check_env_id, closest_key, recipe_schema, user_errors, validate_config


def compose_checked(name: str, overrides: list[str]):
    """Recipe ``name``'s config with ``overrides``, validated; a ConfigError names a bad override.

    Hydra's own hint for a key the recipe does not define (append it with ``+key=value``) is not
    repeated: a key the recipe does not read would be ignored, so the closest known key is named.
    """
    from hydra.errors import HydraException
    from omegaconf.errors import OmegaConfBaseException

    from ilrl.recipes import available_recipes, compose_config, recipe_config

    recipes = available_recipes()
    if name not in recipes:
        hint = closest_key(name, recipes)
        raise ConfigError(f"unknown recipe {name!r}{f' (did you mean {hint}?)' if hint else ''}; "
                          f"available: {', '.join(sorted(recipes))}")
    schema_path = recipe_config(recipes[name])
    try:
        cfg = compose_config(name, overrides)
    except (HydraException, OmegaConfBaseException) as error:
        message = str(error)
        missing = re.match(r"Could not override '([^']+)'", message)
        if missing:
            key = missing.group(1)
            hint = closest_key(key, recipe_schema(schema_path))
            raise ConfigError(f"invalid config for recipe {name}:\n  {key}: unknown key"
                              f"{f' (did you mean {hint}?)' if hint else ''}", [key]) from None
        raise ConfigError(f"invalid override for recipe {name}: {message.splitlines()[0]}") from None
    validate_config(cfg, schema_path, recipe=name)
    path = (cfg.get("demos") or {}).get("path") if hasattr(cfg.get("demos"), "get") else None
    if path and not (Path(path) / "metadata.json").is_file():
        raise ConfigError(f"invalid config for recipe {name}:\n  demos.path: {path} is not a demonstration set "
                          "(a folder written by ilrl.data.save_demonstrations, with its metadata.json)",
                          ["demos.path"])
    return cfg


@user_errors
def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="ilrl", description="ilrl: imitation learning on TorchRL")
    parser.add_argument("-V", "--version", action="version", version=ilrl.__version__,
                        help="print the version (ilrl.__version__) and exit")
    sub = parser.add_subparsers(dest="command", required=True)
    table = sub.add_parser("main", help="run the Doors table of the Hands-On Imitation Learning blog "
                                        "(no download)")
    table.add_argument("--seeds", type=int, default=5)
    table.add_argument("--out", default="runs/main")
    table.add_argument("--row", action="append", help="only this row (repeatable)")
    table.add_argument("--all", action="store_true", help="also the forward-RL and adversarial rows (slow)")
    table.add_argument("--keep-checkpoints", action="store_true",
                       help="keep each run's checkpoints (by default only what the table needs is kept)")
    table.add_argument("overrides", nargs="*", help="key=value overrides for every recipe run")
    sub.add_parser("list", help="list the recipes")
    zoo = sub.add_parser("zoo", help="the expert zoo: `ilrl zoo list`, `ilrl zoo train <env_id>`")
    zoo.add_argument("action", choices=["list", "train"])
    zoo.add_argument("env_id", nargs="?")
    zoo.add_argument("--seed", type=int, default=0)
    zoo.add_argument("--n-demos", type=int, default=25, help="expert trajectories recorded")
    zoo.add_argument("--n-snapshot-demos", type=int, default=10, help="trajectories recorded from each weaker snapshot")
    zoo.add_argument("--out", default=None, help="zoo root (default: the package's ilrl/experts/zoo)")
    zoo.add_argument("overrides", nargs="*", help="key=value overrides for the RL recipe")
    run = sub.add_parser("run", help="run a recipe: ilrl run <name> key=value ...")
    run.add_argument("name")
    run.add_argument("overrides", nargs="*")
    gather = sub.add_parser("gather", help="a sweep's final metrics (every metrics.json under a folder) "
                            "as a table (CSV, Markdown) and a plot")
    gather.add_argument("root", help="the sweep folder, e.g. runs/multirun/bc/<time>")
    gather.add_argument("--by", nargs="*", default=None,
                        help="config keys to group by (dotted: demos.noise_rate method env); "
                             "default: every key that varies between the runs, except the seed")
    gather.add_argument("--x", default=None, help="the plot's x key (one of --by; default the first)")
    gather.add_argument("--metric", default="return_mean", help="metrics.json key (default return_mean)")
    gather.add_argument("--out", default=None, help="where sweep.csv, sweep.md, sweep.png go (default: root)")
    gather.add_argument("--resamples", type=int, default=2000, help="bootstrap resamples (default 2000)")
    gather.add_argument("--seed", type=int, default=0, help="bootstrap seed (default 0)")
    gather.add_argument("--stratify", nargs="*", default=None,
                        help="config keys to resample within (e.g. env, when a group spans envs)")
    repro = sub.add_parser("reproduce", help="re-run the results registry's rows (experiments/registry/*.yaml): "
                           "--check compares them with the published figures, --update rewrites them")
    repro.add_argument("--study", action="append", help="only this study (repeatable)")
    repro.add_argument("--row", action="append", help="only this row, <study>:<id> or <id> (repeatable)")
    repro.add_argument("--tag", action="append", help="only rows with this tag, e.g. cheap (repeatable: all of them)")
    repro.add_argument("--jobs", type=int, default=1, help="runs at a time (default 1)")
    repro.add_argument("--seeds", type=int, nargs="+", default=None,
                       help="a spot check: re-run only these of each row's seeds, held against the row's "
                            "spread; with --update it is added to the row's spot_checks")
    repro.add_argument("--check", action="store_true", help="exit with status 1 when a row drifted or failed")
    repro.add_argument("--update", action="store_true", help="write the re-runs into their rows, with the commit, "
                       "and regenerate the pages' tables")
    repro.add_argument("--list", action="store_true", help="list the selected rows and the time estimate; run nothing")
    repro.add_argument("--tables", action="store_true", help="regenerate the pages' tables from the registry; run nothing")
    repro.add_argument("--out", default="runs/reproduce", help="where the runs go (default runs/reproduce)")
    repro.add_argument("--resume", action="store_true",
                       help="keep the runs an earlier call into the same --out finished with the same command, "
                            "and continue interrupted ones from their last checkpoint")
    repro.add_argument("--root", default=".", help="the repository root (default: the current folder)")
    repro.add_argument("--no-progress", action="store_true", help="no progress bar")
    curves = sub.add_parser("curves", help="learning curves of runs, grouped, against the env steps their logs "
                            "carry (BC: demonstration samples seen): ilrl curves OUT.png --group LABEL RUN_DIR "
                            "[RUN_DIR ...] [--group ...]")
    curves.add_argument("out", help="the picture to write (PNG)")
    curves.add_argument("--group", nargs="+", action="append", required=True, metavar="ARG",
                        help="a label, then the run folders")
    curves.add_argument("--metric", default="eval/return_mean")
    curves.add_argument("--hline", nargs=2, action="append", default=[], metavar=("NAME", "LEVEL"),
                        help="a labelled reference level, e.g. --hline expert 3314.3")
    curves.add_argument("--title", default="")
    # argparse gives up on positionals that follow an option (`zoo train --seed 1 ENV k=v`), so
    # what it leaves over is read here: a missing env id first, then key=value overrides.
    args, leftover = parser.parse_known_args(argv)
    if leftover and hasattr(args, "overrides"):
        if getattr(args, "env_id", "") is None:
            args.env_id = leftover.pop(0)
        if bad := [arg for arg in leftover if "=" not in arg or arg.startswith("-")]:
            parser.error(f"unrecognized arguments: {' '.join(bad)}")
        args.overrides = [*args.overrides, *leftover]
    elif leftover:
        parser.error(f"unrecognized arguments: {' '.join(leftover)}")

    if args.command == "main":
        from ilrl.doors_table import main as doors_table

        if args.seeds < 1:
            parser.error("--seeds must be at least 1")
        doors_table(seeds=args.seeds, out_dir=args.out, rows=args.row, extra=args.overrides, everything=args.all,
                    keep_checkpoints=args.keep_checkpoints)
    elif args.command == "reproduce":
        from ilrl.reproduce import RegistryError
        from ilrl.reproduce import main as reproduce_main

        if args.jobs < 1:
            parser.error("--jobs must be at least 1")
        try:
            return reproduce_main(args)
        except RegistryError as error:
            parser.error(str(error))
    elif args.command == "zoo":
        from ilrl.experts import shipped_envs
        from ilrl.experts.train import train_expert

        if args.action == "list":
            print("\n".join(shipped_envs()))
        elif args.env_id is None:
            parser.error("ilrl zoo train needs an env id, e.g. gym:Pendulum-v1")
        else:
            check_env_id(args.env_id)
            meta = train_expert(args.env_id, out_root=args.out, seed=args.seed, n_demos=args.n_demos,
                                n_snapshot_demos=args.n_snapshot_demos, overrides=args.overrides)
            print(f"expert {meta['expert']['demo_return_mean']:.1f}; snapshots "
                  f"{[round(s['demo_return_mean'], 1) for s in meta['snapshots']]}")
    elif args.command == "gather":
        from ilrl.sweep import SweepError, report

        try:
            result = report(args.root, args.by, x=args.x, metric=args.metric, out=args.out,
                            n_resamples=args.resamples, seed=args.seed, stratify=args.stratify)
        except SweepError as error:
            parser.error(str(error))
        print(result["table"], end="")
        print(f"-> {result['csv']}, {result['markdown']}, {result['plot']}")
    elif args.command == "curves":
        from ilrl.sweep import SweepError, plot_curves

        groups = {}
        for group in args.group:
            if len(group) < 2:
                parser.error(f"--group needs a label and run folders, got {group}")
            groups[group[0]] = group[1:]
        try:
            path = plot_curves(groups, args.out, metric=args.metric, title=args.title,
                               hlines={name: float(level) for name, level in args.hline})
        except SweepError as error:
            parser.error(str(error))
        print(f"-> {path}")
    elif args.command == "list":
        from ilrl.recipes import available_recipes

        for name, path in available_recipes().items():
            print(f"{name:20s} {path}")
    else:
        cfg = compose_checked(args.name, args.overrides)
        from ilrl.recipes import load_recipe

        metrics = load_recipe(args.name).train(cfg)
        print(f"return {metrics['return_mean']:.2f} ± {metrics['return_std']:.2f}  ->  {metrics['run_dir']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
