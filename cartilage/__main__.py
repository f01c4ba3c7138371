"""``python -m cartilage COMMAND``: the compendium's one command line.

Commands:

* ``data NAME [NAME ...] | --all | --list [--out DIR]``: regenerate stored data sets (:mod:`cartilage.store`)
  into the book's ``book/data`` or ``DIR``, with a progress line per step; ``--list`` shows every data set with
  its files, its cost and what it needs;
* ``figures [--out DIR] [--only LABEL ...] [--formats png,pdf] [--list]``: write every figure of the book
  (:mod:`cartilage.site.gallery`);
* ``gallery``: rewrite the gallery page ``book/gallery.md`` from :data:`cartilage.site.gallery.ENTRIES`.

A destination is checked before anything is computed: an empty, unwritable or existing-file ``--out`` is an
error, said at once. Every file is written whole or not at all (:func:`cartilage.store.replacing`). An expected
failure (a stored file missing or corrupt, a write that fails, Ctrl-C) is said in one line, without a traceback.
Exit status: 0 done, 1 a data set or a figure could not be made or written here, 2 a usage error, 130 interrupted
(Ctrl-C; the files written before it are whole, the one being written is left as it was).
"""

from __future__ import annotations

import argparse
import sys
import time

COMMANDS = ("data", "figures", "gallery")


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.print_usage(sys.stderr)
        self.exit(2, f"{self.prog}: error: {message}\n")


def _data(argv) -> int:
    from . import store

    parser = _Parser(prog="python -m cartilage data", description="Regenerate stored data sets of the book.")
    parser.add_argument("names", nargs="*", metavar="NAME", help="data sets to regenerate (see --list)")
    parser.add_argument("--all", action="store_true", help="every data set that can be made on this machine")
    parser.add_argument("--list", action="store_true", help="list the data sets and exit")
    parser.add_argument("--out", help="folder to write into (default: the book's book/data)")
    args = parser.parse_args(argv)
    known = store.datasets()
    if args.list:
        for d in known.values():
            needs = f"; needs {d.requires}" if d.requires else ""
            print(f"{d.name:22s} {d.description} ({', '.join(d.files)}; {d.cost}{needs})")
        return 0
    if bool(args.names) == args.all:
        parser.error("give data set names or --all (python -m cartilage data --list shows them)")
    unknown = [n for n in args.names if n not in known]
    if unknown:
        parser.error(f"unknown data set {', '.join(map(repr, unknown))}; the data sets are {', '.join(known)}")
    try:
        folder = store.writable(args.out)
    except ValueError as error:
        parser.error(str(error))
    chosen = list(known.values()) if args.all else [known[n] for n in args.names]
    status = 0
    for d in chosen:
        reason = d.available()
        if reason:
            print(f"{d.name}: skipped, {reason}", file=sys.stderr)
            status = 1
            continue
        start = time.perf_counter()
        print(f"{d.name}: computing ({d.cost})", flush=True)
        data = d.compute(progress=lambda text, d=d, start=start: print(
            f"  {d.name} {time.perf_counter() - start:7.1f} s  {text}", flush=True))
        d.save(data, folder)
        print(f"{d.name}: wrote {', '.join(str(p) for p in d.paths(folder))} "
              f"in {time.perf_counter() - start:.1f} s", flush=True)
    return status


def _figures(argv) -> int:
    from . import store
    from .site import gallery

    parser = _Parser(prog="python -m cartilage figures", description="Write every figure of the book as PNG and PDF.")
    parser.add_argument("--out", default="figures", help="output folder (default: figures)")
    parser.add_argument("--only", nargs="+", metavar="LABEL", help="figure labels, e.g. fig-beta0 (default: all)")
    parser.add_argument("--formats", default="png,pdf", help="comma-separated formats, png and pdf (default both)")
    parser.add_argument("--list", action="store_true", help="list the figures and exit")
    args = parser.parse_args(argv)
    if args.list:
        for e in gallery.ENTRIES:
            print(f"{e.label:30s} {e.chapter:12s} {e.call}")
        return 0
    formats = tuple(f.strip().lower() for f in args.formats.split(",") if f.strip())
    try:
        gallery.check_request(args.only, formats)
        folder = store.writable(args.out)
    except (KeyError, ValueError) as error:
        parser.error(str(error.args[0]) if error.args else str(error))
    paths = gallery.make_all(folder, args.only, formats)
    print(f"{len(paths)} files in {folder}")
    return 0


def _gallery(argv) -> int:
    from .site import gallery

    _Parser(prog="python -m cartilage gallery", description="Rewrite book/gallery.md.").parse_args(argv)
    print(f"wrote {gallery.write_page()}")
    return 0


def main(argv=None) -> int:
    from .store import StoredDataError

    argv = sys.argv[1:] if argv is None else list(argv)
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if argv else 2
    if argv[0] not in COMMANDS:
        print(f"python -m cartilage: unknown command {argv[0]!r}; the commands are {', '.join(COMMANDS)} "
              f"(python -m cartilage --help)", file=sys.stderr)
        return 2
    prog = f"python -m cartilage {argv[0]}"
    try:
        return {"data": _data, "figures": _figures, "gallery": _gallery}[argv[0]](argv[1:])
    except KeyboardInterrupt:
        print(f"\n{prog}: interrupted; every file written is whole, the one being written was left as it was",
              file=sys.stderr)
        return 130
    except StoredDataError as error:
        print(f"{prog}: {error}", file=sys.stderr)
        return 1
    except OSError as error:  # a write that failed: a full disk, a file-size limit, a folder that went away
        where = f": {error.filename}" if error.filename else ""
        print(f"{prog}: {error.strerror or error}{where}; no file was left half-written (the previous one, if any, "
              f"is unchanged)", file=sys.stderr)
        return 1


if __name__ == "__main__":
    raise SystemExit(main())
