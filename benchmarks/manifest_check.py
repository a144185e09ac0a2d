"""What the integrity checks cost when a demonstration set is loaded: the largest zoo set with and
without the check of its files against the manifest (size and SHA-256), and the same data saved
as a user's set (format 3, :mod:`ilrl.data.storage`) read with and without its SHA-256 comparison.

Rows (the largest zoo set: the ``demos/<quality>`` folder with the most bytes over every zoo entry):

- zoo, checked: what :func:`ilrl.experts.expert_demonstrations` does, ``zoo.verify_files`` (every
  file of the set hashed and compared with the entry's ``manifest.json``; the in-process cache of
  checked files cleared before each repeat, so every repeat hashes) then ``load_demonstrations``.
- zoo, unchecked: ``load_demonstrations`` alone (sizes, dtypes, shapes, metadata and the schema
  are still checked; no hashing).
- user set, checked / unchecked: the same transitions saved with ``save_demonstrations`` and read
  with ``read_demonstration_set(check_digest=True / False)`` then ``load_demonstrations``'s buffer:
  the SHA-256 of each array is compared with the set's manifest, or only its size.

Each row is loaded once to warm the page cache, then ``--repeats`` times, the rows interleaved so
that they share the machine's conditions; the table reports each row's median and the ratio of
checked to unchecked. On a shared machine read the ratios, not the times.

    python benchmarks/manifest_check.py            # 9 repeats
    python benchmarks/manifest_check.py --quick    # 3 repeats, a smoke test
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

import torch


def largest_zoo_set() -> tuple[Path, Path, str]:
    """(entry folder, set folder, its path inside the entry) of the zoo set with the most bytes."""
    from ilrl.experts import zoo

    sets = [path for entry in sorted(zoo.ZOO_DIR.iterdir()) if entry.is_dir()
            for path in sorted((entry / "demos").iterdir()) if path.is_dir()]
    if not sets:
        sys.exit(f"no demonstration sets under {zoo.ZOO_DIR}")
    size = {path: sum(p.stat().st_size for p in path.rglob("*") if p.is_file()) for path in sets}
    path = max(sets, key=size.__getitem__)
    entry = path.parent.parent
    return entry, path, path.relative_to(entry).as_posix() + "/"


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=9)
    parser.add_argument("--quick", action="store_true", help="3 repeats: checks that it runs and reports")
    parser.add_argument("--json", default=None, help="also write the figures to this JSON file")
    args = parser.parse_args(argv)
    repeats = 3 if args.quick else args.repeats
    torch.set_num_threads(1)

    from ilrl.data import demonstration_buffer, load_demonstrations, save_demonstrations
    from ilrl.data.demos import read_demonstration_set
    from ilrl.experts import zoo

    entry, path, prefix = largest_zoo_set()
    n_bytes = sum(p.stat().st_size for p in path.rglob("*") if p.is_file())

    def zoo_checked():
        zoo._verified.clear()
        zoo.verify_files(entry, prefix)
        return load_demonstrations(path)

    def zoo_unchecked():
        return load_demonstrations(path)

    scratch = Path(tempfile.mkdtemp(prefix="ilrl-manifest-check-"))
    user_set = save_demonstrations(load_demonstrations(path), scratch / "set")

    def user_checked():
        td, metadata = read_demonstration_set(user_set, check_digest=True)
        return demonstration_buffer(td, metadata)

    def user_unchecked():
        td, metadata = read_demonstration_set(user_set, check_digest=False)
        return demonstration_buffer(td, metadata)

    rows = {"zoo, checked": zoo_checked, "zoo, unchecked": zoo_unchecked,
            "user set, checked": user_checked, "user set, unchecked": user_unchecked}
    times: dict[str, list[float]] = {name: [] for name in rows}
    for load in rows.values():  # warm the page cache and the imports
        load()
    names = list(rows)
    for repeat in range(repeats):
        for name in names[repeat % len(names):] + names[: repeat % len(names)]:
            start = time.perf_counter()
            rows[name]()
            times[name].append(time.perf_counter() - start)
    median = {name: statistics.median(values) for name, values in times.items()}
    result = {
        "set": str(path.relative_to(zoo.ZOO_DIR)),
        "bytes": n_bytes,
        "repeats": repeats,
        "median_s": median,
        "zoo_ratio": median["zoo, checked"] / median["zoo, unchecked"],
        "user_set_ratio": median["user set, checked"] / median["user set, unchecked"],
    }
    print(f"largest zoo set: {result['set']} ({n_bytes / 1e6:.2f} MB), {repeats} repeats, median load time")
    print("| load | median (s) |\n|---|---:|")
    for name in rows:
        print(f"| {name} | {median[name]:.3f} |")
    print(f"checked / unchecked: zoo {result['zoo_ratio']:.2f}x, user set {result['user_set_ratio']:.2f}x")
    if args.json:
        Path(args.json).write_text(json.dumps(result, indent=1))
    return result


if __name__ == "__main__":
    main()
