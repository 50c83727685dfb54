"""The STEP / IGES reader's fork server: it imports the installed Knotwork whatever the working
directory holds, a server killed by PID (idle, during a read, or its caller killed) heals on the
next read, a read ends within its time limit whatever dies, and Cancel stops a read at once."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from core.design.io import design_to_dict, load_design
from core.exchange import ExchangeError, occt_worker
from core.exchange.common import CancelToken, ImportCancelled, cancellable
from core.exchange.occt_reader import import_occt, read_in_worker
from core.exchange.occt_server import ForkServer

pytestmark = pytest.mark.slow          # over ~10 s each: left out of `make check`

pytest.importorskip("OCP")
DATA = Path(__file__).resolve().parents[1] / "data" / "occt"
REPRO = Path(__file__).resolve().parents[1] / "data" / "hostile"          # ../shared/repro, kept here
#: OCCT's reader never returns on it (import_occt refuses it first: its real 1.0D400 overflows;
#: read_in_worker hands it to OCCT as it is)
HANG = REPRO / "iges-line-real-1D400-over60s.igs"
KNOTWORK = Path(sys.executable).with_name("knotwork")
#: a read's limit in these tests; what the tests bound is the limit's own order, not this machine's speed
LIMIT = 6.0


def children(pid: int) -> list[int]:
    """The live child processes of ``pid`` (Linux /proc)."""
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid and fields[0] != "Z":
                found.append(int(entry.name))
    return found


def gone(pid: int, within: float = 60.0) -> bool:
    end = time.monotonic() + within
    while time.monotonic() < end:
        try:
            state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:
            return True
        if state == "Z":
            return True
        time.sleep(0.05)
    return False


def reference() -> dict:
    design, skipped = import_occt(DATA / "line.igs", "iges")
    assert skipped == ()
    return design_to_dict(design)


@pytest.mark.skipif(not KNOTWORK.exists(), reason="the knotwork console script is not installed beside python")
@pytest.mark.parametrize("stray", ["empty folder", "package that fails"])
def test_a_core_folder_in_the_working_directory_does_not_break_imports(tmp_path: Path, stray: str) -> None:
    (tmp_path / "core").mkdir()
    if stray != "empty folder":
        (tmp_path / "core" / "__init__.py").write_text("raise SystemExit('the stray core package was imported')\n")
        (tmp_path / "core" / "exchange").mkdir()
    out = tmp_path / "o.json"
    proc = subprocess.run([str(KNOTWORK), "import", str(DATA / "circle.igs"), "o.json"],
                          cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == "" and "wrote o.json" in proc.stdout
    assert len(load_design(out).objects) >= 1


def test_an_idle_server_killed_by_pid_is_replaced_by_the_next_read() -> None:
    expected = reference()
    server = occt_worker.SERVER.pid
    assert server is not None
    os.kill(server, signal.SIGKILL)
    assert gone(server)
    design, _ = import_occt(DATA / "line.igs", "iges")
    assert design_to_dict(design) == expected
    assert occt_worker.SERVER.pid not in (None, server)


def test_a_server_killed_during_a_read_ends_within_the_limit_and_takes_its_child() -> None:
    reference()                                              # the server runs, OCP imported
    server = occt_worker.SERVER.pid
    assert server is not None
    seen: list[int] = []

    def kill_during_the_read() -> None:
        end = time.monotonic() + 30
        while not seen and time.monotonic() < end:
            seen.extend(children(server))
            time.sleep(0.02)
        os.kill(server, signal.SIGKILL)

    killer = threading.Thread(target=kill_during_the_read)
    killer.start()
    start = time.monotonic()
    with pytest.raises(ExchangeError) as exc:
        read_in_worker(HANG, "iges", time_limit=LIMIT)
    elapsed = time.monotonic() - start
    killer.join()
    assert seen, "the read's child was never seen"
    assert all(gone(child, 10) for child in seen)           # PR_SET_PDEATHSIG: it died with its server
    # the read was tried again on a fresh server and stopped at the same deadline: one line, the limit
    assert str(exc.value) == f"{HANG}: reading the IGES file took longer than {LIMIT:g} s; stopped"
    assert elapsed < 3 * LIMIT                               # the bug: 93.6 s past a 60 s limit
    assert design_to_dict(import_occt(DATA / "line.igs", "iges")[0]) == reference()


@pytest.mark.parametrize("name", ["iges-truncated-segv.igs", "step-wrong-param-count-segv.step"])
def test_a_reader_that_crashes_is_one_line_and_the_next_import_works(name: str) -> None:
    path = REPRO / name
    with pytest.raises(ExchangeError) as exc:
        import_occt(path, "iges" if name.endswith(".igs") else "step")
    text = str(exc.value)
    assert "\n" not in text and text.startswith(f"{path}: ") and "signal 11" in text
    assert design_to_dict(import_occt(DATA / "line.igs", "iges")[0]) == reference()


def test_cancel_stops_a_read_at_once_and_kills_its_child() -> None:
    reference()
    server = occt_worker.SERVER.pid
    assert server is not None
    token = CancelToken()
    seen: list[int] = []

    def cancel_when_reading() -> None:
        end = time.monotonic() + 30
        while not seen and time.monotonic() < end:
            seen.extend(children(server))
            time.sleep(0.02)
        token.cancel()

    canceller = threading.Thread(target=cancel_when_reading)
    canceller.start()
    with cancellable(token), pytest.raises(ImportCancelled) as exc:
        read_in_worker(HANG, "iges", time_limit=120)
    canceller.join()
    assert str(exc.value) == f"{HANG}: reading the IGES file was cancelled"
    assert seen and all(gone(child, 10) for child in seen)
    assert occt_worker.SERVER.pid == server                  # the server itself stays for the next read
    assert design_to_dict(import_occt(DATA / "line.igs", "iges")[0]) == reference()


def test_a_server_that_never_answers_is_stopped_at_the_deadline(tmp_path: Path, monkeypatch: pytest.MonkeyPatch
                                                                 ) -> None:
    (tmp_path / "knotwork_test_sleepy.py").write_text("import time\ntime.sleep(600)\n")
    monkeypatch.setenv("PYTHONPATH", str(tmp_path))
    server = ForkServer(("knotwork_test_sleepy",))
    try:
        outcome = server.run((int, ("1",), "/dev/null", "/dev/null", 2**30, 1.0), time.monotonic() + 2.0,
                             lambda: False)
        assert outcome == "deadline" and not server.running()
    finally:
        server.stop()


def test_a_killed_caller_leaves_no_server_and_no_reader_behind(tmp_path: Path) -> None:
    script = tmp_path / "caller.py"
    script.write_text("import sys\nfrom pathlib import Path\nfrom core.exchange.occt_reader import read_in_worker\n"
                      "read_in_worker(Path(sys.argv[1]), 'iges', time_limit=float(sys.argv[2]))\n")
    root = Path(__file__).resolve().parents[2]
    limit = 20.0                                            # its own fresh server's OCP import counts in it
    caller = subprocess.Popen([sys.executable, str(script), str(HANG), str(limit)], cwd=tmp_path,
                              env=dict(os.environ, PYTHONPATH=str(root)), stderr=subprocess.DEVNULL)
    try:
        end = time.monotonic() + 120
        reader: list[int] = []
        servers: list[int] = []
        while not reader and time.monotonic() < end and caller.poll() is None:
            servers = children(caller.pid)
            reader = [c for s in servers for c in children(s)]
            time.sleep(0.05)
        assert reader, "the caller's read never started"
    finally:
        caller.kill()
        caller.wait()
    # the child ends itself at its own limit (SIGALRM), and the server at the end of its input
    assert all(gone(pid, 2 * limit + 30) for pid in reader + servers)
