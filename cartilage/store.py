"""The one owner of ``book/data``: where the stored data sets live, and a registry of how each is made.

Results too expensive for every build of the book are computed once and stored with their inputs: the runs of
the verification chapter, the first-order explorer's views, the presets' runs, the thin-layer comparison, the
printed equation numbers. Each is a :class:`Dataset`, registered here by the module that computes it (a study,
or the book's machinery) when that module is imported; :data:`DATA_DIR` is the only place that knows the folder.
One command regenerates any of them (``python -m cartilage data NAME``; ``--list`` shows them all, with their
cost), and :func:`writable` checks a destination before anything is computed.

Every file is written whole or not at all: :func:`write_text`, :func:`write_json`, :func:`write_csv` and
:func:`write_npz` write into a temporary file in the same folder and rename it over the old one, so a reader never
sees half a file, concurrent writers leave one of their files, and a write that fails (a full disk, Ctrl-C) leaves
the previous file as it was. Every file is read through :func:`read_json`, :func:`read_csv` or :func:`read_npz`,
which raise :class:`StoredDataError` naming the file, what is wrong with it (missing, truncated or corrupt, another
data set or an older format) and the command that regenerates it.

This module imports nothing of the package: it sits at the ground floor, and the studies above it register
themselves when :func:`datasets` imports them (:data:`PROVIDERS`: every module of ``cartilage.studies``, so a new
study is found without an edit here, and the two of the book's machinery).
"""

from __future__ import annotations

import contextlib
import csv
import json
import os
import platform
import tempfile
import zipfile
import zlib
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = ["ROOT", "BOOK", "DATA_DIR", "Dataset", "register", "datasets", "get", "path", "command", "writable",
           "provenance", "PROVIDERS", "StoredDataError", "replacing", "write_text", "write_json", "write_csv",
           "write_npz", "read_json", "read_csv", "read_npz"]

#: the repository (the package is installed in place, from it)
ROOT = Path(__file__).resolve().parent.parent
#: the book's chapters
BOOK = ROOT / "book"
#: the book's stored data
DATA_DIR = BOOK / "data"
#: what registers data sets, imported by :func:`datasets`: every module of a package named here
PROVIDERS = ("cartilage.studies", "cartilage.site.explorers", "cartilage.site.paper")

_REGISTRY: dict = {}


@dataclass(frozen=True)
class Dataset:
    """A stored data set: its ``files`` in the data folder and the functions that make and read it.

    ``compute(progress)`` returns the data (``progress`` takes a line of text), ``save(data, folder)`` writes the
    files, ``load(folder)`` reads them back. ``cost`` is what a regeneration takes here; ``requires`` what it needs
    beyond ``requirements.txt`` (checked by ``available()``, which returns "" or the reason it cannot run).
    """

    name: str
    files: tuple
    compute: Callable
    save: Callable
    load: Callable
    description: str
    cost: str
    requires: str = ""
    available: Callable = field(default=lambda: "")

    def paths(self, folder=None) -> list:
        return [path(name, folder) for name in self.files]


def register(dataset: Dataset) -> Dataset:
    """Add a data set to the registry (a module does it once, at import)."""
    if dataset.name in _REGISTRY and _REGISTRY[dataset.name].files != dataset.files:
        raise ValueError(f"a data set named {dataset.name!r} is registered twice with other files")
    _REGISTRY[dataset.name] = dataset
    return dataset


def datasets() -> dict:
    """Every registered data set, by name (the providers are imported first)."""
    import importlib
    import pkgutil

    for name in PROVIDERS:
        module = importlib.import_module(name)
        if name == "cartilage.studies":
            for info in pkgutil.iter_modules(module.__path__, name + "."):
                importlib.import_module(info.name)
    return dict(_REGISTRY)


def get(name: str) -> Dataset:
    """The data set ``name``; ValueError listing the names otherwise."""
    known = datasets()
    if name not in known:
        raise ValueError(f"no data set is named {name!r}; the data sets are {', '.join(sorted(known))}")
    return known[name]


def path(filename: str, folder=None) -> Path:
    """A stored file: ``folder/filename``, by default in :data:`DATA_DIR`."""
    return (DATA_DIR if folder is None else Path(folder)) / filename


def command(name: str) -> str:
    """The command that regenerates a data set into the book."""
    return f"python -m cartilage data {name}"


def writable(folder) -> Path:
    """``folder`` as a Path once it is known that the data can be written there (created if missing, and a file
    tried in it); a ValueError that says why not otherwise. Called before a data set is computed, so that minutes
    of work are not lost."""
    if folder is None:
        return DATA_DIR
    text = os.fspath(folder)
    if not str(text).strip():
        raise ValueError("--out is empty: give the folder to write into (the book's is book/data)")
    folder = Path(text)
    if folder.is_symlink() and not folder.exists():
        raise ValueError(f"--out {folder} is a symbolic link to {os.readlink(folder)}, which does not exist")
    if folder.exists() and not folder.is_dir():
        raise ValueError(f"--out {folder} is a file, not a folder")
    existing = folder
    while not existing.exists() and not existing.is_symlink():
        existing = existing.parent
    if existing.exists() and not existing.is_dir():
        raise ValueError(f"--out {folder}: {existing} is a file, so no folder can be made under it")
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as error:
        raise ValueError(f"--out {folder}: cannot write there ({error.strerror or error})") from None
    return folder


# --------------------------------------------------------------------------- writing: whole files or none

@contextlib.contextmanager
def replacing(target, binary: bool = False):
    """A file object to write ``target`` through: a temporary file in the same folder, renamed over ``target`` when
    the block ends without an exception and removed when it raises (the previous ``target`` is then untouched).
    The new file gets the old one's permissions, or the usual ones (0666 less the umask)."""
    target = Path(target)
    fd, temporary = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".partial")
    try:
        with os.fdopen(fd, "wb" if binary else "w", **({} if binary else {"encoding": "utf-8", "newline": ""})) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        os.chmod(temporary, target.stat().st_mode & 0o777 if target.exists() else 0o666 & ~_umask())
        os.replace(temporary, target)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(temporary)
        raise


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def write_text(target, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``target``, whole or not at all."""
    with replacing(target) as f:
        f.write(text)
    return Path(target)


def write_json(target, data, indent=1, **options) -> Path:
    """Write ``data`` as JSON (with a final newline), whole or not at all; ``options`` go to ``json.dumps``."""
    return write_text(target, json.dumps(data, indent=indent, **options) + "\n")


def write_csv(target, rows) -> Path:
    """Write ``rows`` (dicts) as a CSV table, the union of their keys as columns, whole or not at all."""
    fields = list(dict.fromkeys(k for row in rows for k in row))
    with replacing(target) as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        writer.writerows(rows)
    return Path(target)


def write_npz(target, **arrays) -> Path:
    """Write ``arrays`` as a compressed ``.npz``, whole or not at all."""
    with replacing(target, binary=True) as f:
        np.savez_compressed(f, **arrays)
    return Path(target)


# --------------------------------------------------------------------------- reading: a failure says what to do

class StoredDataError(RuntimeError):
    """A stored file that cannot be read. The message names the file, what is wrong with it, and the command that
    regenerates it; ``path`` and ``dataset`` hold the first and the last."""

    def __init__(self, path, dataset: str, problem: str):
        self.path, self.dataset, self.problem = Path(path), dataset, problem
        super().__init__(f"{self.path}: {problem}; regenerate it with {command(dataset)}")


def _open(dataset: str, filename: str, folder, read):
    target = path(filename, folder)
    try:
        return read(target)
    except FileNotFoundError:
        raise StoredDataError(target, dataset, "the file is missing") from None
    except IsADirectoryError:
        raise StoredDataError(target, dataset, "a folder stands where the file should be") from None
    except PermissionError:
        raise StoredDataError(target, dataset, "the file cannot be read (permission denied)") from None
    except (json.JSONDecodeError, UnicodeDecodeError, csv.Error, zipfile.BadZipFile, zlib.error, EOFError,
            ValueError, OSError) as error:
        raise StoredDataError(target, dataset, f"the file is truncated or corrupt ({type(error).__name__}: "
                                               f"{error})") from None


def _missing(target, dataset, kind, absent):
    raise StoredDataError(target, dataset, f"it holds no {kind} {', '.join(map(repr, absent))}: it is another data "
                                           f"set's file or of an older format")


def read_json(dataset: str, filename: str, folder=None, keys=()):
    """The JSON in ``folder/filename`` (default: the book's data), with the top-level ``keys`` checked present."""
    target = path(filename, folder)
    data = _open(dataset, filename, folder, lambda p: json.loads(p.read_text(encoding="utf-8")))
    absent = [k for k in keys if not isinstance(data, dict) or k not in data]
    if absent:
        _missing(target, dataset, "key", absent)
    return data


def _number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return text


def read_csv(dataset: str, filename: str, folder=None, columns=()) -> list:
    """The rows of the CSV table ``folder/filename`` as dicts, numbers as floats, with ``columns`` checked present."""
    target = path(filename, folder)

    def read(p):
        with open(p, newline="", encoding="utf-8") as f:
            reader = csv.DictReader(f)
            rows = [{k: _number(v) for k, v in row.items()} for row in reader]
            header = reader.fieldnames or []
        short = [i for i, row in enumerate(rows, start=2) if None in row.values() or None in row]
        if short:
            raise ValueError(f"line {short[0]} has another number of fields than the header")
        return rows, header

    rows, header = _open(dataset, filename, folder, read)
    absent = [c for c in columns if c not in header]
    if absent:
        _missing(target, dataset, "column", absent)
    return rows


def read_npz(dataset: str, filename: str, folder=None, keys=()) -> dict:
    """Every array of the ``.npz`` file ``folder/filename``, read now, with ``keys`` checked present."""
    target = path(filename, folder)

    def read(p):
        with np.load(p, allow_pickle=False) as data:
            return {k: data[k] for k in data.files}

    arrays = _open(dataset, filename, folder, read)
    absent = [k for k in keys if k not in arrays]
    if absent:
        _missing(target, dataset, "array", absent)
    return arrays


def provenance(name: str, settings=None) -> dict:
    """What a stored file records about how it was made: the command, the settings, the versions."""
    from importlib.metadata import version

    import numpy
    import scipy

    return {"command": command(name), "settings": settings, "cartilage": version("cartilage"),
            "python": platform.python_version(), "numpy": numpy.__version__, "scipy": scipy.__version__}
