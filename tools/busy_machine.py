"""A busy machine, for trying ``make book`` and ``make test`` as a laptop or a shared CI runner runs them (issue 25).

``python tools/busy_machine.py [--burners 4] [--kernels 1] [--seconds N]`` runs ``--burners`` CPU-bound processes
and ``--kernels`` loops that start a Jupyter kernel over TCP (as other programs' kernels are started), wait for it to
answer, and shut it down, again and again, until it is stopped (Ctrl-C, SIGTERM) or ``--seconds`` have passed. It
prints how many kernels it started. The Python is the one that runs it (the project's ``.venv``, for jupyter_client).

    .venv/bin/python tools/busy_machine.py & busy=$!
    git clone -q . /tmp/fresh && (cd /tmp/fresh && make book && make test)
    kill $busy
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import signal
import sys
import time


def _burn() -> None:
    while True:
        pass


def _kernels(counter) -> None:
    from jupyter_client import KernelManager

    while True:
        km = KernelManager(kernel_name="python3")
        try:
            km.start_kernel()
            kc = km.client()
            kc.start_channels()
            kc.wait_for_ready(timeout=120)
            kc.stop_channels()
        except Exception as error:  # a port taken by another process, a kernel that died: the load goes on
            print(f"busy_machine: a kernel failed: {error}", file=sys.stderr, flush=True)
        finally:
            km.shutdown_kernel(now=True)
        with counter.get_lock():
            counter.value += 1


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--burners", type=int, default=4, help="CPU-bound processes (default 4)")
    parser.add_argument("--kernels", type=int, default=1, help="loops that start and stop kernels (default 1)")
    parser.add_argument("--seconds", type=float, default=None, help="stop after this long (default: never)")
    args = parser.parse_args(argv)
    counter = mp.Value("i", 0)
    workers = [mp.Process(target=_burn, daemon=True) for _ in range(args.burners)]
    workers += [mp.Process(target=_kernels, args=(counter,), daemon=True) for _ in range(args.kernels)]
    for w in workers:
        w.start()
    start = time.monotonic()
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    try:
        while args.seconds is None or time.monotonic() - start < args.seconds:
            time.sleep(1)
    except KeyboardInterrupt:
        pass
    finally:
        for w in workers:
            w.terminate()
        print(f"busy_machine: {args.burners} burners and {args.kernels} kernel loops for "
              f"{time.monotonic() - start:.0f} s; {counter.value} kernels started and stopped", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
