import os

import pytest

from edpa.executors import run_jobs


def square_and_pid(x):
    return x * x, os.getpid(), os.environ.get("LP_NUM_THREADS"), os.nice(0)


def test_local_workers_return_results_in_job_order():
    results = run_jobs(square_and_pid, list(range(6)), workers=2, progress=False)
    assert [r[0] for r in results] == [x * x for x in range(6)]
    assert all(r[2] == "1" for r in results)  # one llvmpipe thread per worker
    assert os.getpid() not in {r[1] for r in results}


def test_unknown_executor():
    with pytest.raises(ValueError, match="unknown executor 'dask'; allowed: local, ray"):
        run_jobs(square_and_pid, [1], executor="dask")


@pytest.mark.slow
def test_ray_gives_the_same_results_as_local():
    import sys

    import ray.cloudpickle

    # Ray workers cannot import this test module: ship its functions by value.
    ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])
    jobs = list(range(5))
    local = run_jobs(square_and_pid, jobs, workers=2, progress=False)
    on_ray = run_jobs(square_and_pid, jobs, workers=2, progress=False, executor="ray")
    assert [r[0] for r in on_ray] == [r[0] for r in local]
    assert all(r[2] == "1" for r in on_ray)
    assert all(r[3] == os.nice(0) for r in on_ray)  # not deprioritised below the caller (Ray's default is 15)
