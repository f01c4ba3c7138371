"""The kernels that execute the chapters (nbval in ``make test``, ``make notebooks``): no port to race for, no lost
message.

Where they run. The book is built from the chapters' stored outputs (``_config.yml``: ``execute_notebooks: "off"``);
the chapters are executed only by nbval (``make test-notebooks``, twice), which compares every cell with its stored
output, and by ``make notebooks``, which stores them. So the book's build starts no kernel at all, and what it shows
is what nbval has just reproduced.

What went wrong on a busy machine (issue 25). A Jupyter client chooses a kernel's five TCP ports by binding to port
0 and closing the sockets, writes them to the connection file, and starts the kernel, which binds them again: in
between, any other process may take a port. Measured here (``tools/busy_machine.py``, 4 CPU-bound processes and 2
loops of other kernels, 537 s): 1 of 981 kernel starts lost that race (``ZMQError: Address already in use``, then
"Kernel died before replying to kernel_info"). The book's build retried such a start (the old
``book/_ext/kernel_polling.py``), starting a second kernel while the first could still be alive. The kernel that
died mid-chapter on a fresh, busy machine (``ZMQError: Socket operation on non-socket`` while it sent an execute
reply, then ``DeadKernelError`` and nbclient's ``AssertionError`` on a second clean-up) ran in that build; two runs
of the old build under the same load here passed (251 s, 286 s), so which of these started it is not shown. What
is removed instead of retried around:

* the book's build executes nothing (above): it starts no kernel, so no kernel can die in it, and ``make test``
  executes each chapter twice instead of three times;
* :class:`IPCKernelManager` and :class:`AsyncIPCKernelManager` connect over ZeroMQ's IPC transport: five Unix
  sockets in a folder of their own, made by ``mkdtemp`` and named after no port, so no other process can take
  them (ipykernel itself recommends IPC). nbval gets them through this module as a pytest plugin
  (``-p tools.kernels``; nbval has no setting for it, so the plugin sets ``nbval.kernel.KernelManager``), ``make
  notebooks`` through nbclient's own ``kernel_manager_class``;
* no retry: a kernel that does not start within :data:`STARTUP_TIMEOUT` fails the run, naming it.

A lost wake-up (pyzmq issue 1558): nbclient waits for the kernel's messages through pyzmq's asyncio sockets, whose
poll learns of a message from the edge-triggered file descriptor of a ZeroMQ socket; an edge that comes while no
waiter is registered is lost, and the poll sleeps until its timeout (measured here: the first-order chapter took
625 s instead of 21 s, its live-explorer cell 600.004 s, the per-cell timeout). :func:`install` makes
``AsyncZMQSocketChannel.get_msg`` poll in slices of at most :data:`SLICE` seconds, each ending with pyzmq's own
final check of the socket, so a lost wake-up costs at most one slice; the overall timeout is kept exactly.
``make notebooks`` (nbclient) needs it; nbval's blocking client polls synchronously and does not.
``tests/test_kernels.py`` checks both on real sockets and kernels.
"""

from __future__ import annotations

import os
import shutil
import tempfile
import time
from queue import Empty

from jupyter_client.manager import AsyncKernelManager, KernelManager
from traitlets import default

#: the longest a lost wake-up can delay a message (s)
SLICE = 0.5
#: seconds a kernel may take to answer its first request: a kernel imports numpy, scipy and matplotlib, which took
#: 2 s on a quiet machine and can take a hundred times longer with the cores loaded (load average 18 on 2 cores)
STARTUP_TIMEOUT = 300


class _IPC:
    """A kernel manager whose kernel listens on Unix sockets in a private folder (ZeroMQ's ``ipc://``)."""

    @default("transport")
    def _transport_default(self):
        return "ipc"

    @default("ip")
    def _ip_default(self):
        # the kernel binds ipc://<ip>-<n>, n = 1..5; a Unix socket's path has at most 107 bytes, so the folder is
        # in the system's temporary directory, not in the (possibly long) runtime directory
        self._ipc_folder = tempfile.mkdtemp(prefix="kernel-")
        return os.path.join(self._ipc_folder, "k")

    def cleanup_ipc_files(self) -> None:
        super().cleanup_ipc_files()
        folder = getattr(self, "_ipc_folder", None)
        if folder:
            shutil.rmtree(folder, ignore_errors=True)


class IPCKernelManager(_IPC, KernelManager):
    """jupyter_client's KernelManager over IPC (for nbval's blocking client)."""


class AsyncIPCKernelManager(_IPC, AsyncKernelManager):
    """jupyter_client's AsyncKernelManager over IPC (for nbclient, ``make notebooks``)."""


async def _get_msg(self, timeout: float | None = None):
    """``AsyncZMQSocketChannel.get_msg`` with the wait cut into polls of at most SLICE seconds."""
    deadline = None if timeout is None else time.monotonic() + timeout
    while True:
        remaining = SLICE if deadline is None else min(SLICE, deadline - time.monotonic())
        if await self.socket.poll(max(0, int(remaining * 1000))):
            return await self._recv()
        if deadline is not None and time.monotonic() >= deadline:
            raise Empty


def install() -> None:
    """Poll nbclient's asyncio channels in slices (idempotent)."""
    from jupyter_client.channels import AsyncZMQSocketChannel

    if AsyncZMQSocketChannel.get_msg is not _get_msg:
        AsyncZMQSocketChannel.get_msg = _get_msg


def pytest_configure(config):
    """As a pytest plugin (``-p tools.kernels``): nbval starts its kernels over IPC."""
    import nbval.kernel

    nbval.kernel.KernelManager = IPCKernelManager
