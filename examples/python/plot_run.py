#!/usr/bin/env python3
"""Reads a finished run folder with horde.read_run and plots its learning curves to a PNG:
every demon's chosen metric over steps, and the episode lengths when the run had episodes.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plot_run.py RUN_DIR [--metric td_error] [--out FILE.png]

No notebook needed: it uses matplotlib's file backend (python3-matplotlib).
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import horde  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", help="a run folder (runs/<config>/<time>)")
    parser.add_argument("--metric", default="prediction", help="prediction, td_error, ude or rupee")
    parser.add_argument("--out", help="the PNG to write (default RUN/curves.png)")
    args = parser.parse_args(argv)
    try:
        run = horde.read_run(args.run)
        curves = run.wide(args.metric)
    except (ValueError, KeyError) as e:
        print(f"plot_run: {e}", file=sys.stderr)
        return 2
    out = args.out or os.path.join(args.run, "curves.png")
    panels = 2 if len(run.episodes) else 1
    figure, axes = plt.subplots(panels, 1, figsize=(8, 3.5 * panels), squeeze=False)
    for demon in curves.columns:
        axes[0][0].plot(curves.index, curves[demon], label=demon)
    axes[0][0].set_xlabel("step")
    axes[0][0].set_ylabel(args.metric)
    axes[0][0].set_title(f"{run.config.get('environment', {}).get('type', '?')}: {args.metric} per demon "
                         f"({run.status.get('status', '?') if run.status else 'no status'})")
    if len(curves.columns) <= 12:
        axes[0][0].legend(fontsize="small")
    if panels == 2:
        axes[1][0].plot(run.episodes["episode"], run.episodes["length"])
        axes[1][0].set_xlabel("episode")
        axes[1][0].set_ylabel("steps")
    figure.tight_layout()
    figure.savefig(out, dpi=80)
    print(f"plot: {out} ({len(curves.columns)} demons, {len(curves)} rows of {args.metric})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
