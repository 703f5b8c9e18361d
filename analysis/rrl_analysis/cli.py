"""What the plot scripts share on the command line: exit statuses, output paths, arguments."""

import argparse
import os
import sys

from . import REPO
from .files import InputError, write_csv, write_json


def run_main(program, body):
    """body() -> exit status; InputError -> status 2, anything else -> status 1, one line
    (no traceback)."""
    try:
        return body()
    except InputError as e:
        print(f"{program}: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"{program}: interrupted", file=sys.stderr)
        return 130
    except Exception as e:  # still one line, no traceback
        print(f"{program}: error: {type(e).__name__}: {e}", file=sys.stderr)
        return 1


def output_png(png, default):
    """--png or `default`; the folder it goes in must exist."""
    png = png or default
    if not os.path.isdir(os.path.dirname(os.path.abspath(png))):
        raise InputError(f"folder of the output {png} does not exist")
    return png


def above(folder, name):
    """`name` in the folder above `folder` (where a figure of several run folders goes)."""
    return os.path.join(os.path.dirname(os.path.abspath(folder)), name)


def stem(png):
    """The PNG's path without .png: the stem of the files written next to it."""
    return os.path.splitext(png)[0]


def add_pair_arguments(parser, program, evaluator="evaluate"):
    """ROBUST_DIR, STANDARD_DIR (output folders of `program`) and --evaluate (or, for another
    `evaluator`, e.g. evaluate_grid: --evaluate-grid)."""
    parser.add_argument("robust", metavar="ROBUST_DIR", help=f"{program} folder, vg-robust")
    parser.add_argument("standard", metavar="STANDARD_DIR", help=f"{program} folder, vg-standard")
    parser.add_argument("--" + evaluator.replace("_", "-"), metavar="PATH",
                        default=os.path.join(REPO, "build", "bin", evaluator),
                        help=f"the {evaluator} program that made the runs read here (default: "
                             f"build/bin/{evaluator} of this repository); it is named in the "
                             "commands recorded with the results")


def write_data(png, name, header, rows, record):
    """The numbers behind a figure: <stem>_<name>.csv (header, rows) and <stem>_<name>.json."""
    write_csv(stem(png) + f"_{name}.csv", header, rows)
    write_json(stem(png) + f"_{name}.json", record)


def add_png_argument(parser, default):
    parser.add_argument("--png", metavar="PATH", help=f"output PNG (default: {default})")


def script(file, doc, arguments, png=None):
    """Decorator: body(args), which returns the PNG it wrote, becomes the main(argv) of the
    plot script `file` (its name in messages; the first line of its docstring `doc` the
    description). `arguments`: function(parser) adding them, or a list of (name, add_argument
    options); `png`: the text of --png's default (None: `arguments` adds --png). The PNG is
    printed; exit statuses as run_main."""
    program = os.path.basename(file)

    def wrap(body):
        def main(argv=None):
            parser = argparse.ArgumentParser(description=doc.strip().splitlines()[0])
            if callable(arguments):
                arguments(parser)
            else:
                for name, options in arguments:
                    parser.add_argument(name, **options)
            if png:
                add_png_argument(parser, png)
            args = parser.parse_args(argv)

            def run():
                print(body(args))
                return 0

            return run_main(program, run)

        return main

    return wrap
