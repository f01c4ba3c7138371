"""The kernels that execute the chapters (tools/kernels.py): over IPC, with no TCP port another process can take; and
the fix for the silent stall of a chapter's execution, on a socket whose every wake-up is lost: pyzmq's poll then
sees a waiting message only when its timeout ends (pyzmq issue 1558), which is how the first-order chapter took 625 s
instead of 21 s."""

import asyncio
import sys
import time
from pathlib import Path
from queue import Empty

import pytest
import zmq
import zmq.asyncio
from jupyter_client.channels import AsyncZMQSocketChannel
from jupyter_client.session import Session

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tools"))
import kernels as kernel_polling  # noqa: E402


class LosesWakeUps:
    """An asyncio socket whose poll misses every message until its timeout, then checks once (as pyzmq does)."""

    def __init__(self, socket):
        self.socket = socket

    async def poll(self, timeout=None):
        if timeout is None:
            await asyncio.Event().wait()  # a lost wake-up with no timeout is never recovered
        await asyncio.sleep(timeout / 1000)
        return await self.socket.poll(0)

    async def recv_multipart(self, **kwargs):
        return await self.socket.recv_multipart(**kwargs)


@pytest.fixture
def channel_and_sender():
    context = zmq.asyncio.Context()
    receiver = context.socket(zmq.PAIR)
    port = receiver.bind_to_random_port("tcp://127.0.0.1")
    sender = zmq.Context.instance().socket(zmq.PAIR)
    sender.connect(f"tcp://127.0.0.1:{port}")
    session = Session(key=b"test")
    channel = AsyncZMQSocketChannel(receiver, session)
    channel.socket = LosesWakeUps(receiver)
    yield channel, lambda: session.send(sender, "execute_reply", {"status": "ok"})
    sender.close(0)
    receiver.close(0)
    context.term()


def _time(coroutine):
    start = time.monotonic()
    result = asyncio.run(coroutine)
    return result, time.monotonic() - start


def test_a_lost_wake_up_costs_at_most_one_slice(channel_and_sender):
    """With the patch a waiting message is returned within SLICE = 0.5 s (bound 2 s: a loaded machine), whatever
    the timeout the caller gave (600 s, the old per-cell timeout, or None)."""
    channel, send = channel_and_sender
    kernel_polling.install()
    for timeout in (600.0, None):
        send()
        time.sleep(0.05)  # the message is in the socket before the poll starts
        msg, elapsed = _time(channel.get_msg(timeout=timeout))
        assert msg["msg_type"] == "execute_reply"
        assert elapsed < 2.0, (timeout, elapsed)


def test_without_the_patch_the_message_waits_for_the_timeout(channel_and_sender):
    """The socket reproduces the stall: jupyter_client's own get_msg (one poll for the whole timeout, as in
    jupyter_client 8.10) returns a waiting message only when a 3 s timeout ends."""
    channel, send = channel_and_sender
    send()
    time.sleep(0.05)

    async def unpatched(timeout):
        ready = await channel.socket.poll(int(timeout * 1000))
        if ready:
            return await channel._recv()
        raise Empty

    msg, elapsed = _time(unpatched(3.0))
    assert msg["msg_type"] == "execute_reply"
    assert 2.9 < elapsed < 5.0


def test_the_timeout_is_kept(channel_and_sender):
    """No message: Empty after the caller's timeout (1.2 s), not before it and not a slice late beyond 1 s."""
    channel, _ = channel_and_sender
    kernel_polling.install()

    async def wait():
        with pytest.raises(Empty):
            await channel.get_msg(timeout=1.2)

    _, elapsed = _time(wait())
    assert 1.19 < elapsed < 2.2


def test_install_is_idempotent():
    kernel_polling.install()
    kernel_polling.install()
    assert AsyncZMQSocketChannel.get_msg is kernel_polling._get_msg


@pytest.mark.parametrize("manager", ["IPCKernelManager", "AsyncIPCKernelManager"])
def test_a_kernel_over_ipc_binds_no_tcp_port_and_leaves_no_file(manager):
    """The kernel's connection file names Unix sockets in a private folder; the folder is gone after shutdown."""
    import os

    km = getattr(kernel_polling, manager)(kernel_name="python3")
    km.write_connection_file()
    folder = os.path.dirname(km.ip)
    try:
        assert km.transport == "ipc"
        assert os.path.basename(folder).startswith("kernel-") and len(km.ip.encode()) + 2 < 107
        assert sorted(km.ports) == [1, 2, 3, 4, 5]
    finally:
        done = km.cleanup_resources()
        if asyncio.iscoroutine(done):
            asyncio.run(done)
    assert not os.path.exists(folder)


def test_nbval_starts_its_kernels_over_ipc_and_they_answer():
    """The pytest plugin hands nbval the IPC manager; a kernel started as nbval starts it runs a cell."""
    import nbval.kernel

    before = nbval.kernel.KernelManager
    try:
        kernel_polling.pytest_configure(None)
        kernel = nbval.kernel.RunningKernel("python3", startup_timeout=kernel_polling.STARTUP_TIMEOUT)
        try:
            assert kernel.km.transport == "ipc"
            msg_id = kernel.execute_cell_input("6 * 7", allow_stdin=False)
            kernel.await_reply(msg_id, timeout=60)  # raises unless the reply comes, with status ok
            result = next(m for m in iter(lambda: kernel.get_message("iopub", timeout=60), None)
                          if m["msg_type"] == "execute_result")
            assert result["content"]["data"]["text/plain"] == "42"
        finally:
            kernel.stop()
    finally:
        nbval.kernel.KernelManager = before
