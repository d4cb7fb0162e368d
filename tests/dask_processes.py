"""A Dask scheduler and a worker started as separate processes on 127.0.0.1, for the tests
that reach a cluster by its address (as a user's ``dask scheduler`` and ``dask worker``)."""

import contextlib
import json
import os
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent

# the scheduler and the workers import the chunks' functions, as they import stabkit's own:
# a cluster needs the software of the client (here this folder too, on their path)
CLUSTER_ENV = {**os.environ, "PYTHONPATH": os.pathsep.join(
    [str(HERE), *filter(None, [os.environ.get("PYTHONPATH")])])}


@contextlib.contextmanager
def scheduler_and_worker(folder: Path):
    """Start ``dask scheduler`` and one ``dask worker`` (one thread); yield the address."""
    file = Path(folder) / "scheduler.json"
    quiet = {"env": CLUSTER_ENV, "stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    scheduler = subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler",
                                  "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                  "--scheduler-file", str(file)], **quiet)
    worker = None
    try:
        for _ in range(400):
            if file.exists() and file.stat().st_size:
                break
            time.sleep(0.05)
        address = json.loads(file.read_text())["address"]
        worker = subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker",
                                   address, "--nworkers", "1", "--nthreads", "1",
                                   "--no-dashboard"], **quiet)
        yield address
    finally:
        for p in (worker, scheduler):
            if p is not None:
                p.terminate()
                p.wait(timeout=30)
