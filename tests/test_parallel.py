"""Chunks on Dask (stabkit.parallel): an embedded cluster of two worker processes, and a
scheduler and a worker started as separate processes and reached by address, give the
same results as the chunks run in this process, bit for bit; a run resumes from the chunks
kept in its folder."""

import pickle

import numpy as np
import pytest

from dask_processes import scheduler_and_worker
from stabkit.errors import InputError
from stabkit.parallel import Chunk, Engine


def draws(seed: int, indices: np.ndarray) -> np.ndarray:
    """A pure function of its arguments: per index, a matrix's eigenvalues from its own
    random stream (results that rounding would change if anything else entered)."""
    out = []
    for i in indices:
        a = np.random.default_rng([seed, int(i)]).standard_normal((6, 6))
        out.append(np.sort_complex(np.linalg.eigvals(a)))
    return np.array(out)


CHUNKS = [Chunk(f"s7-{k}", (7, np.arange(5 * k, 5 * k + 5))) for k in range(6)]


@pytest.fixture(scope="module")
def serial():
    with Engine(workers=0) as engine:
        return engine.map(draws, CHUNKS)


def test_a_local_cluster_of_two_workers_gives_the_serial_results(serial):
    with Engine(workers=2) as engine:
        assert engine.describe() == "a local Dask cluster of 2 worker processes"
        results = engine.map(draws, CHUNKS)
    for a, b in zip(serial, results, strict=True):
        assert a.tobytes() == b.tobytes()


def test_a_scheduler_and_a_worker_reached_by_address_give_the_serial_results(serial,
                                                                              tmp_path):
    with scheduler_and_worker(tmp_path) as address:
        with Engine(scheduler=address) as engine:
            engine.wait_for_workers(1, timeout=30)
            assert engine.describe() == f"the Dask cluster at {address}"
            results = engine.map(draws, CHUNKS)
    for a, b in zip(serial, results, strict=True):
        assert a.tobytes() == b.tobytes()


def test_a_run_resumes_from_the_chunks_kept_in_its_folder(serial, tmp_path):
    with Engine(workers=0) as engine:
        engine.map(draws, CHUNKS[:3], folder=tmp_path)
        kept = sorted(p.name for p in tmp_path.iterdir())
        assert kept == [f"s7-{k}.pickle" for k in range(3)]
        # a kept chunk is taken as it is: change it and the resumed run returns the change
        (tmp_path / "s7-1.pickle").write_bytes(pickle.dumps("kept"))
        results = engine.map(draws, CHUNKS, folder=tmp_path)
    assert results[1] == "kept"
    for k in (0, 2, 3, 4, 5):
        assert results[k].tobytes() == serial[k].tobytes()


def test_no_scheduler_at_the_address_is_one_sentence():
    with pytest.raises(InputError, match="no Dask scheduler answers at tcp://127.0.0.1:9 "
                                         "within 1 s"):
        with Engine(scheduler="tcp://127.0.0.1:9", connect_timeout=1.0):
            pass


def test_chunk_keys_and_workers_are_checked():
    with pytest.raises(InputError, match="letters, digits"):
        Chunk("a/b", ())
    with pytest.raises(InputError, match="whole number"):
        Engine(workers=-1)
    with pytest.raises(InputError, match="own key"):
        with Engine(workers=0) as engine:
            engine.map(draws, [CHUNKS[0], CHUNKS[0]])


def test_the_scheduler_address_comes_from_the_environment(monkeypatch):
    monkeypatch.setenv("STABKIT_SCHEDULER", "tcp://10.0.0.5:8786")
    engine = Engine()
    assert engine.describe() == "the Dask cluster at tcp://10.0.0.5:8786"
    assert Engine(scheduler="tcp://h:1").describe() == "the Dask cluster at tcp://h:1"
    with pytest.raises(InputError, match="either a scheduler address or a number"):
        Engine(workers=2)
