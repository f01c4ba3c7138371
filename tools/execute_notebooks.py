"""Execute the book's notebooks in place and store their outputs (``make notebooks``).

Each notebook runs in its own folder with the python3 kernel of the current environment; no per-cell
timing metadata is recorded, so re-running an unchanged chapter changes only what its code prints. The kernel listens
on Unix sockets and its messages are polled in slices (``tools/kernels.py``); the per-cell timeout is nbval's
(``_config.yml``). The widget
state of the live explorers (a snapshot of their sliders and images, useless without a kernel) is not stored, and
the id of each explorer's view is named after its chapter and cell, so that re-running a chapter leaves it unchanged.
"""

import hashlib
import sys
from pathlib import Path

import nbformat
import yaml
from nbclient import NotebookClient

sys.path.insert(0, str(Path(__file__).resolve().parent))
import kernels  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
#: seconds per cell: the book build's (_config.yml)
TIMEOUT = yaml.safe_load((ROOT / "_config.yml").read_text())["execute"]["timeout"]

WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"


def execute(path: Path, timeout: int = TIMEOUT) -> None:
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        cell.metadata.pop("execution", None)
    # coalesce_streams: one stdout block per cell, however the kernel happened to flush it
    NotebookClient(nb, timeout=timeout, kernel_name="python3", record_timing=False, coalesce_streams=True,
                   kernel_manager_class=kernels.AsyncIPCKernelManager, startup_timeout=kernels.STARTUP_TIMEOUT,
                   resources={"metadata": {"path": str(path.parent)}}).execute()
    nb.metadata.pop("widgets", None)
    for index, cell in enumerate(nb.cells):
        for output in cell.get("outputs", []):
            view = output.get("data", {}).get(WIDGET_VIEW)
            if view is not None:
                view["model_id"] = hashlib.sha1(f"{path.name}:{index}".encode()).hexdigest()[:32]
    nbformat.write(nb, path)
    print("executed", path)


if __name__ == "__main__":
    kernels.install()  # no lost kernel message stalls a chapter (tools/kernels.py)
    for name in sys.argv[1:]:
        execute(Path(name))
