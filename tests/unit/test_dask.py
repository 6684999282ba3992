"""The dask backend (issue 6): a search run on a two-worker LocalCluster gives the same answer
and counters as the local backends for the same seed."""

from __future__ import annotations

import gc
import json
import subprocess
import sys
from dataclasses import replace

import pytest

from smtbt.errors import SmtbtError
from smtbt.mission_loader import load_mission
from smtbt.search import mcts
from smtbt.search import deepen as synth_module
from smtbt.search.mcts import SearchOptions
from smtbt.search.parallel import Evaluator
from smtbt.search.evaluation import Settings
from smtbt.search.synthesis import synthesize
from smtbt.tree import to_text

distributed = pytest.importorskip("distributed")

# Every child of an expansion in one batch, so batches are large enough to be sent out.
OPTIONS = SearchOptions(seed=1, width=None, time_limit=60)


def outcome(r) -> tuple:
    st = r.stats.as_dict()
    st.pop("verifier_seconds")
    return (to_text(r.tree) if r.tree else None, r.found, r.reason, st)


@pytest.fixture(scope="module")
def cluster():
    c = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                 dashboard_address=":0", silence_logs=40)
    try:
        yield c
    finally:
        c.close()


@pytest.fixture()
def counting(monkeypatch):
    """Evaluators made by the search, to see that batches did go to the workers."""
    made: list[Evaluator] = []

    class Counting(Evaluator):
        def __init__(self, *a, **k) -> None:
            super().__init__(*a, **k)
            made.append(self)

    monkeypatch.setattr(mcts, "Evaluator", Counting)
    monkeypatch.setattr(synth_module, "Evaluator", Counting)   # the deepening levels share one
    return made


@pytest.mark.slow
def test_dask_gives_the_local_result(cluster, counting) -> None:
    m = load_mission("pickup")
    serial = synthesize(m, OPTIONS, check_answer=False)
    local = synthesize(m, replace(OPTIONS, jobs=2), check_answer=False)
    dask = synthesize(m, replace(OPTIONS, jobs=2, backend="dask",
                                 scheduler=cluster.scheduler_address), check_answer=False)
    assert serial.found
    assert outcome(dask) == outcome(local) == outcome(serial)
    # one evaluator per search (the deepening levels share it)
    assert [e.backend for e in counting] == ["local", "local", "dask"]
    assert counting[1].tasks > 0 and counting[2].tasks > 0


def test_dask_default_profile_and_worker_count(cluster) -> None:
    """The default profile (one child per visit) and jobs=1 (the workers' thread count) on
    dask: the serial answer."""
    # charge: ten expansions, so ten batches, each a round trip to the cluster. alarm needs
    # 1800 of them (60 s over the cluster against 5 s serially), which is not the point here.
    m = load_mission("charge")
    o = SearchOptions(seed=2, width=4, deepen=False, max_leaves=5)
    serial = synthesize(m, o, check_answer=False)
    dask = synthesize(m, replace(o, backend="dask", scheduler=cluster.scheduler_address),
                      check_answer=False)
    assert outcome(dask) == outcome(serial) and serial.found and serial.stats.expansions > 1


@pytest.mark.slow
def test_dask_cli(cluster) -> None:
    args = ["charge", "--seed", "1", "--width", "all", "--json"]
    run = lambda *extra: subprocess.run(  # noqa: E731
        [sys.executable, "-m", "smtbt.cli", "synth", *args, *extra], capture_output=True,
        text=True, timeout=120)
    a = run("--backend", "dask", "--scheduler", cluster.scheduler_address, "--workers", "2")
    b = run("--workers", "2")
    assert a.returncode == b.returncode == 0, (a.stderr, b.stderr)
    ja, jb = json.loads(a.stdout), json.loads(b.stdout)
    for j in (ja, jb):
        j["stats"].pop("verifier_seconds")
    assert (ja["tree"], ja["stats"]) == (jb["tree"], jb["stats"])


@pytest.mark.slow
def test_bad_scheduler_is_a_one_line_error(monkeypatch) -> None:
    p = subprocess.run([sys.executable, "-m", "smtbt.cli", "synth", "pickup", "--backend",
                        "dask"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 2 and "--scheduler" in p.stderr and p.stderr.count("\n") == 1
    monkeypatch.setattr(Evaluator, "connect_timeout", "1s")
    m = load_mission("pickup")
    with pytest.raises(SmtbtError, match="cannot connect"):
        with Evaluator(Settings(m, m.spec), 2, backend="dask",
                       scheduler="tcp://127.0.0.1:9"):
            pass
    # distributed leaves the failed attempt's socket to the garbage collector: collect it
    # here, so its ResourceWarning is not charged to a later test.
    monkeypatch.setattr(sys, "unraisablehook", lambda u: None)
    gc.collect()


@pytest.mark.parametrize("address", ["\x00", "tcp://no port", "tcp://:8786", "a b:12"])
def test_malformed_scheduler_address_fails_before_connecting(address) -> None:
    """A malformed address is refused by its form; no Client is built, so no thread leaks."""
    m = load_mission("pickup")
    with pytest.raises(SmtbtError, match="cannot connect to the dask scheduler"):
        with Evaluator(Settings(m, m.spec), 2, backend="dask", scheduler=address):
            pass


def test_missing_extra_is_a_one_line_error(monkeypatch) -> None:
    monkeypatch.setitem(sys.modules, "distributed", None)     # import fails
    m = load_mission("pickup")
    with pytest.raises(SmtbtError, match=r"smtbt\[dask\]"):
        with Evaluator(Settings(m, m.spec), 2, backend="dask", scheduler="tcp://x:1"):
            pass


def test_tls_scheduler_with_dask_security_config() -> None:
    """A tls:// scheduler: the client's certificates come from Dask's own configuration
    (``distributed.comm.tls.*``, the same keys as the ``DASK_DISTRIBUTED__COMM__TLS__*``
    variables); without them the connection is refused with a one-line error."""
    import dask
    sec = distributed.Security.temporary()
    o = SearchOptions(seed=2, width=4, deepen=False, max_leaves=5)   # as above
    m = load_mission("charge")
    serial = synthesize(m, o, check_answer=False)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  protocol="tls", security=sec, dashboard_address=":0",
                                  silence_logs=40) as c:
        assert c.scheduler_address.startswith("tls://")
        remote = replace(o, backend="dask", scheduler=c.scheduler_address)
        cfg = {"distributed.comm.tls.ca-file": sec.tls_ca_file,
               "distributed.comm.tls.client.cert": sec.tls_client_cert,
               "distributed.comm.tls.client.key": sec.tls_client_key,
               "distributed.comm.require-encryption": True}
        with dask.config.set(cfg):
            r = synthesize(m, remote, check_answer=False)
        assert outcome(r) == outcome(serial)
        with pytest.raises(SmtbtError, match="needs Dask's TLS settings") as e:
            synthesize(m, remote, check_answer=False)
        assert "\n" not in str(e.value)
