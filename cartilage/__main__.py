"""``python -m cartilage COMMAND``: the compendium's command line.

Commands:

* ``figures [--out DIR] [--only LABEL ...] [--formats png,pdf] [--list]``: regenerate every figure of the book
  (:mod:`cartilage.gallery`);
* ``gallery``: rewrite the gallery page ``book/gallery.ipynb`` from :data:`cartilage.gallery.ENTRIES`.

The stored data have their own commands (``python -m cartilage.verification book/data`` and so on; see the
README).
"""

import sys


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    commands = {"figures", "gallery"}
    if not argv or argv[0] not in commands:
        print(__doc__.strip())
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    from . import gallery

    if argv[0] == "figures":
        return gallery.main(argv[1:])
    print(f"wrote {gallery.write_notebook()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
