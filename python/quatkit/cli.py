"""The ``quatkit`` command line (also ``python -m quatkit``).

Commands:

- ``quatkit demo``: lerp, nlerp and slerp between two built-in keyframes, the angular-speed
  table, the conversion of the samples to matrices, then the spline family compared on
  built-in keys (knot jumps, acceleration) with a PNG of angular speed.

User mistakes end with a one-line message and exit status 2, never a traceback.
"""

from __future__ import annotations

import argparse
import sys

EXAMPLES = """examples:
  quatkit demo                 interpolate the built-in keyframes (101 samples)
  quatkit demo --samples 11    the same with 11 samples
  quatkit demo --plot speed.png   write the angular-speed plot to speed.png
"""


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="quatkit",
        description="Quaternion and rotation-interpolation tools.",
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    demo = sub.add_parser(
        "demo",
        help="lerp vs nlerp vs slerp on two built-in keyframes",
        description="Interpolate two built-in keyframe orientations with lerp, nlerp and "
        "slerp; print the angular speed along each and convert the samples to matrices.",
        epilog="example:\n  quatkit demo --samples 21",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    demo.add_argument(
        "--samples", type=int, default=101, help="samples along t in [0, 1] (default 101)"
    )
    demo.add_argument(
        "--plot",
        default="quatkit-demo-angular-speed.png",
        help="PNG of angular speed per spline method (default %(default)s; '' for none)",
    )
    demo.add_argument(
        "--shear-plot",
        default="quatkit-demo-shear.png",
        help="PNG of the shear example's interpolated squares (default %(default)s; '' for none)",
    )
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point; returns the exit status."""
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 0
    try:
        if args.command == "demo":
            if args.samples < 3:
                raise ValueError("--samples must be at least 3")
            from .demo import run, run_shear, run_splines

            run(samples=args.samples)
            run_splines(png=args.plot or None)
            run_shear(png=args.shear_plot or None)
    except (ValueError, TypeError, OSError) as exc:
        print(f"quatkit {args.command}: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
