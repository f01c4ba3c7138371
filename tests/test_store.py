"""Stored data that cannot be half-written, and loads that say what is wrong (cartilage.store, issue 25)."""

import json
import multiprocessing as mp
import os
import resource
import signal
import time

import numpy as np
import pytest

from cartilage import __main__ as cli
from cartilage import store
from cartilage.site import paper
from cartilage.site.explorers import tables
from cartilage.studies import presets, verification


def _payload(writer: int, k: int) -> dict:
    # sizes from 1 kB to 300 kB: a large file takes many write calls, so a reader of a file written in place sees it
    # half-written (the audit: 358 of 50,419 reads)
    return {"writer": writer, "k": k, "numbers": list(range(100 * (1 + (7 * k + writer) % 300)))}


def _write_loop(folder, writer, seconds):
    end = time.monotonic() + seconds
    k = 0
    while time.monotonic() < end:
        store.write_json(store.path("shared.json", folder), _payload(writer, k))
        store.write_npz(store.path("shared.npz", folder), a=np.arange(1000 * (1 + k % 50)), writer=np.array(writer))
        k += 1


def _read_loop(folder, seconds, queue):
    end, reads, bad = time.monotonic() + seconds, 0, []
    while time.monotonic() < end:
        for read in (lambda: store.read_json("test", "shared.json", folder, keys=("numbers",)),
                     lambda: store.read_npz("test", "shared.npz", folder, keys=("a", "writer"))):
            try:
                data = read()
                n = len(data["numbers"]) if "numbers" in data else data["a"].size
                assert n % 100 == 0 and n > 0
            except Exception as error:  # every failure is counted, whatever it is
                bad.append(repr(error)[:200])
            reads += 1
    queue.put((reads, bad))


def test_concurrent_writers_never_expose_a_partial_file(tmp_path):
    """4 processes rewrite a JSON and an npz file for 3 s while 2 read them: every read is whole (JSON and npz that
    parse, arrays of the length their writer gave)."""
    store.write_json(store.path("shared.json", tmp_path), _payload(0, 0))
    store.write_npz(store.path("shared.npz", tmp_path), a=np.arange(1000), writer=np.array(0))
    ctx = mp.get_context("spawn")
    queue = ctx.Queue()
    writers = [ctx.Process(target=_write_loop, args=(tmp_path, w, 3.0)) for w in range(4)]
    readers = [ctx.Process(target=_read_loop, args=(tmp_path, 3.0, queue)) for _ in range(2)]
    for p in writers + readers:
        p.start()
    results = [queue.get(timeout=120) for _ in readers]
    for p in writers + readers:
        p.join(timeout=60)
        assert p.exitcode == 0
    reads = sum(r for r, _ in results)
    bad = [b for _, failures in results for b in failures]
    assert reads > 100 and bad == [], (reads, bad[:3])
    assert sorted(os.listdir(tmp_path)) == ["shared.json", "shared.npz"]  # no temporary file left behind


def _write_beyond_a_size_limit(target):
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # the write then fails with EFBIG instead of killing the process
    resource.setrlimit(resource.RLIMIT_FSIZE, (1024, 1024))
    try:
        store.write_json(target, {"numbers": list(range(10_000))})
    except OSError as error:
        os._exit(7 if error.errno == 27 else 8)  # EFBIG: File too large
    os._exit(0)


def test_a_write_that_fails_leaves_the_previous_file(tmp_path):
    """A file-size limit of 1024 bytes makes the write of a 59 kB JSON fail: the old file is unchanged and no
    temporary file is left (the audit: writing in place left 1024 bytes of truncated JSON)."""
    target = tmp_path / "data.json"
    store.write_json(target, {"numbers": [1, 2, 3]})
    before = target.read_bytes()
    process = mp.get_context("fork").Process(target=_write_beyond_a_size_limit, args=(target,))
    process.start()
    process.join(timeout=60)
    assert process.exitcode == 7
    assert target.read_bytes() == before
    assert os.listdir(tmp_path) == ["data.json"]


def test_an_exception_while_writing_leaves_the_previous_file(tmp_path):
    target = tmp_path / "table.csv"
    store.write_csv(target, [{"a": 1, "b": 2}])
    before = target.read_bytes()
    with pytest.raises(KeyboardInterrupt), store.replacing(target) as f:
        f.write("a,b\n9,")
        raise KeyboardInterrupt
    assert target.read_bytes() == before
    assert os.listdir(tmp_path) == ["table.csv"]


def test_a_new_file_has_the_usual_permissions(tmp_path):
    target = store.write_text(tmp_path / "new.txt", "text\n")
    mask = os.umask(0o022)
    os.umask(mask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~mask
    os.chmod(target, 0o640)
    store.write_text(target, "other\n")
    assert target.stat().st_mode & 0o777 == 0o640


def test_the_stored_files_are_what_the_writers_write(tmp_path):
    """The book's stored files, read and written again by the atomic writers, are byte for byte what is stored: the
    change to atomic writes changed no format."""
    for name, load, save in [("presets.json", presets.load, presets.save),
                             ("paper-equations.json", paper.DATASET.load, paper.save)]:
        data = load()
        if name == "presets.json":
            data = data["presets"]
        save(data, tmp_path)
        if name == "presets.json":  # the provenance records this machine's versions: compare the runs
            assert json.loads((tmp_path / name).read_text())["presets"] == json.loads(store.path(name).read_text())[
                "presets"]
        else:
            assert (tmp_path / name).read_bytes() == store.path(name).read_bytes()


# --------------------------------------------------------------------------- loads that fail say what to do

def _says(error, path, problem):
    text = str(error.value)
    assert str(path) in text and problem in text, text
    assert f"python -m cartilage data {error.value.dataset}" in text, text


@pytest.mark.parametrize("load, name, files", [
    (presets.load, "presets", ["presets.json"]),
    (verification.load, "verification", ["verification.json", "verification.npz"]),
    (tables.load_first_order, "explorer-first-order", ["explorer-first-order.npz", "explorer-first-order.json"]),
    (paper.DATASET.load, "paper-equations", ["paper-equations.json"]),
])
def test_a_missing_truncated_or_foreign_file_is_named_with_its_command(tmp_path, load, name, files):
    for f in files:
        (tmp_path / f).write_bytes(store.path(f).read_bytes())
    load(tmp_path)  # the copies load
    for f in files:
        original = (tmp_path / f).read_bytes()
        (tmp_path / f).unlink()
        with pytest.raises(store.StoredDataError) as error:
            load(tmp_path)
        _says(error, tmp_path / f, "missing")
        assert error.value.dataset == name
        (tmp_path / f).write_bytes(original[: len(original) // 2])
        with pytest.raises(store.StoredDataError) as error:
            load(tmp_path)
        _says(error, tmp_path / f, "truncated or corrupt")
        (tmp_path / f).write_bytes(original)
    # another data set's file under this one's name
    other = "explorer-first-order.json" if name != "explorer-first-order" else "presets.json"
    target = next(f for f in files if f.endswith(".json"))
    (tmp_path / target).write_bytes(store.path(other).read_bytes())
    with pytest.raises(store.StoredDataError) as error:
        load(tmp_path)
    _says(error, tmp_path / target, "another data set's file or of an older format")


def test_a_csv_with_a_short_line_is_corrupt(tmp_path):
    (tmp_path / "t.csv").write_text("a,b\n1,2\n3\n")
    with pytest.raises(store.StoredDataError, match="line 3 has another number of fields"):
        store.read_csv("thin-layer", "t.csv", tmp_path)
    (tmp_path / "t.csv").write_text("a,b\n1,2\n")
    assert store.read_csv("thin-layer", "t.csv", tmp_path, columns=("a",)) == [{"a": 1.0, "b": 2.0}]
    with pytest.raises(store.StoredDataError, match="no column 'c'"):
        store.read_csv("thin-layer", "t.csv", tmp_path, columns=("c",))


# --------------------------------------------------------------------------- the command line's expected failures

def test_figures_without_the_stored_data_fail_in_one_line(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(store, "DATA_DIR", tmp_path / "no-data")
    assert cli.main(["figures", "--only", "fig-errors-delta", "--formats", "png", "--out", str(tmp_path)]) == 1
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "verification.json: the file is missing" in err, err
    assert "python -m cartilage data verification" in err and "Traceback" not in err


def test_ctrl_c_is_said_in_one_line_with_status_130(monkeypatch, capsys):
    def interrupted(argv):
        raise KeyboardInterrupt

    monkeypatch.setattr(cli, "_gallery", interrupted)
    assert cli.main(["gallery"]) == 130
    err = capsys.readouterr().err.strip()
    assert err.startswith("python -m cartilage gallery: interrupted") and "\n" not in err


def test_a_failed_write_is_said_in_one_line(monkeypatch, capsys):
    def disk_full(argv):
        raise OSError(28, "No space left on device", "book/data/presets.json")

    monkeypatch.setattr(cli, "_data", disk_full)
    assert cli.main(["data", "presets"]) == 1
    err = capsys.readouterr().err.strip()
    assert err == ("python -m cartilage data: No space left on device: book/data/presets.json; no file was left "
                   "half-written (the previous one, if any, is unchanged)")


def _under_a_file(p):
    (p / "file").write_text("x")
    return p / "file" / "sub"


def _dangling_link(p):
    os.symlink(p / "nowhere", p / "link")
    return p / "link"


@pytest.mark.parametrize("make, words", [
    (_under_a_file, "is a file, so no folder can be made under it"),
    (_dangling_link, "is a symbolic link to"),
    (lambda p: "/proc/no-such/folder", "cannot write there"),
])
def test_a_bad_out_folder_is_one_line(tmp_path, capsys, make, words):
    with pytest.raises(SystemExit) as exit_:
        cli.main(["data", "paper-equations", "--out", str(make(tmp_path))])
    assert exit_.value.code == 2
    assert words in capsys.readouterr().err
