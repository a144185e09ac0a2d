"""Settings of the comparison side by side, from compare.py's records: per env and method, each
setting's normalised final return at each noise rate asked for (mean ± sample std over seeds, [mean of
the last five evaluations], seeds), on how many shared sets (same env and seed) one method is above each
other method of its setting, and a figure with a point per seed (a row of panels per noise rate).

    python experiments/rilco/settings.py \\
        grid=experiments/rilco/results/gym_Hopper-v5.csv \\
        cap1.0=experiments/rilco/results/gym_Hopper-v5_maxscale1.0.csv cap1.0=experiments/rilco/results/gym_Hopper-v5.csv:bc \\
        --noise-rate 0 0.4 --plot docs/figures/rilco_settings_hopper.png

Each argument is ``name=record.csv`` or ``name=record.csv:method,method`` (only those methods of the
file: e.g. BC, which has no PPO policy, in a setting that changes only the PPO runs); a name given
twice merges its records, and a cell (env, method, seed) that two of them hold is an error.
"""

from __future__ import annotations

import argparse
import statistics
from pathlib import Path

from ilrl.recipes import load_script

compare = load_script(Path(__file__).with_name("compare.py"), "rilco_compare")


def parse_setting(text: str) -> tuple[str, Path, set[str] | None]:
    """``name=path[:method,method]`` -> (name, path, methods or None for all)."""
    name, sep, rest = text.partition("=")
    if not sep or not name or not rest:
        raise ValueError(f"a setting is name=record.csv[:method,...], got {text!r}")
    path, _, methods = rest.partition(":")
    chosen = set(methods.split(",")) if methods else None
    unknown = (chosen or set()) - set(compare.METHODS)
    if unknown:
        raise ValueError(f"{text!r}: unknown method(s) {sorted(unknown)}; known: {sorted(compare.METHODS)}")
    return name, Path(path), chosen


def load_settings(specs: list[str], noise_rate: float = 0.4) -> dict[str, list[dict]]:
    """Setting name -> its rows at ``noise_rate``, in the order the names first appear."""
    settings: dict[str, dict[tuple, dict]] = {}
    for spec in specs:
        name, path, methods = parse_setting(spec)
        cells = settings.setdefault(name, {})
        for row in compare.read_csv(path):
            if row["noise_rate"] != noise_rate or (methods is not None and row["method"] not in methods):
                continue
            key = (row["env"], row["method"], row["seed"])
            if key in cells:
                raise ValueError(f"setting {name!r}: {key} is in two of its records (the second: {path})")
            cells[key] = row
    return {name: list(cells.values()) for name, cells in settings.items()}


def by_seed(rows: list[dict], env: str, method: str, field: str = "normalized_return") -> dict[int, float]:
    return {r["seed"]: r[field] for r in rows if r["env"] == env and r["method"] == method and r.get(field) is not None}


def describe(values: dict[int, float], last5: dict[int, float]) -> str:
    if not values:
        return ""
    mean = statistics.mean(values.values())
    std = statistics.stdev(values.values()) if len(values) > 1 else 0.0
    tail = f" [{statistics.mean(last5.values()):.3f}]" if last5 and set(last5) == set(values) else ""
    return f"{mean:.3f} ± {std:.3f}{tail}; {len(values)}"


def wins(rows: list[dict], env: str, method: str, other: str) -> tuple[int, int]:
    """(sets where ``method``'s final return is above ``other``'s, sets both ran)."""
    mine, theirs = by_seed(rows, env, method), by_seed(rows, env, other)
    shared = sorted(set(mine) & set(theirs))
    return sum(mine[s] > theirs[s] for s in shared), len(shared)


def envs_of(settings: dict[str, list[dict]]) -> list[str]:
    return sorted({r["env"] for rows in settings.values() for r in rows})


def methods_of(settings: dict[str, list[dict]], env: str) -> list[str]:
    present = {r["method"] for rows in settings.values() for r in rows if r["env"] == env}
    return [m for m in compare.METHODS if m in present]


def table(settings: dict[str, list[dict]], reference: str = "rilco_ap") -> str:
    """Markdown, per env: a row per method and a column per setting, then the ``reference``
    method's wins against each other method of the same setting."""
    lines = []
    for env in envs_of(settings):
        methods = methods_of(settings, env)
        lines += [f"### {env}", "", "| method | " + " | ".join(settings) + " |", "|---|" + "---:|" * len(settings)]
        for method in methods:
            cells = [describe(by_seed(rows, env, method), by_seed(rows, env, method, "last5_normalized"))
                     for rows in settings.values()]
            lines.append(f"| {compare.METHODS[method][0]} | " + " | ".join(cells) + " |")
        label = compare.METHODS[reference][0]
        for name, rows in settings.items():
            counts = [(compare.METHODS[m][0], *wins(rows, env, reference, m)) for m in methods if m != reference]
            counts = [f"{other} {won}/{n}" for other, won, n in counts if n]
            if by_seed(rows, env, reference) and counts:
                lines.append(f"\n{name}: {label} above " + ", ".join(counts) + " (sets)")
        lines.append("")
    return "\n".join(lines)


def plot(by_rate: dict[float, dict[str, list[dict]]], path: Path) -> Path:
    """A panel per env and noise rate (a row per rate): a column of points per method, one colour per
    setting, each seed a point and the mean a bar."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    envs = sorted({env for settings in by_rate.values() for env in envs_of(settings)})
    fig, axes = plt.subplots(len(by_rate), len(envs), figsize=(6 * len(envs), 4 * len(by_rate)), squeeze=False)
    for panels, (rate, settings) in zip(axes, by_rate.items()):
        width = 0.8 / max(len(settings), 1)
        for ax, env in zip(panels, envs):
            methods = methods_of(settings, env)
            for index, (name, rows) in enumerate(settings.items()):
                color, label = f"C{index}", name  # one legend entry per setting and panel
                for x, method in enumerate(methods):
                    values = list(by_seed(rows, env, method).values())
                    if not values:
                        continue
                    centre = x - 0.4 + width * (index + 0.5)
                    ax.scatter([centre] * len(values), values, s=14, color=color, alpha=0.7, label=label)
                    label = None
                    ax.hlines(statistics.mean(values), centre - width / 2.5, centre + width / 2.5, color=color,
                              linewidth=2)
            ax.set_xticks(range(len(methods)), [compare.METHODS[m][0] for m in methods], rotation=30, ha="right",
                          fontsize=8)
            ax.axhline(1.0, color="grey", linestyle="--", linewidth=1)
            ax.set_title(f"{env}, noise {rate:g}", fontsize=9)
            ax.set_ylabel("normalised final return (a point per seed)")
            ax.grid(alpha=0.3, axis="y")
        entries = {label: handle for ax in panels for handle, label in zip(*ax.get_legend_handles_labels())}
        panels[-1].legend(entries.values(), entries.keys(), fontsize=7)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("settings", nargs="+", help="name=record.csv[:method,...]")
    parser.add_argument("--noise-rate", nargs="+", type=float, default=[0.4], help="one or more noise rates")
    parser.add_argument("--reference", default="rilco_ap", choices=sorted(compare.METHODS),
                        help="the method whose wins are counted")
    parser.add_argument("--plot", default=None, help="figure path (PNG)")
    args = parser.parse_args(argv)
    by_rate = {rate: load_settings(args.settings, rate) for rate in args.noise_rate}
    for rate, settings in by_rate.items():
        print(f"## noise rate {rate:g}\n\n{table(settings, args.reference)}")
    if args.plot:
        print(f"figure -> {plot(by_rate, Path(args.plot))}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
