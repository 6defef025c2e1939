"""Ctrl-C (SIGINT) stops a long call through its termination condition and raises
KeyboardInterrupt; Python's own SIGINT handling is back afterwards."""
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest

import duet


def sigint_after(seconds):
    timer = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def python_handles_sigint_again():
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(2)  # the handler runs at the next bytecode


def test_ctrl_c_stops_a_long_solve():
    problem = duet.generate_picker(objects=12, seed=3)  # the eager MILP takes far longer than 1 s here
    start = time.monotonic()  # before the timer starts: the signal comes >= 0.5 s after it
    sigint_after(0.5)
    with pytest.raises(KeyboardInterrupt) as err:
        duet.solve(problem, method="milp", time_limit=120)
    elapsed = time.monotonic() - start
    assert 0.5 <= elapsed < 10
    result = err.value.result
    assert result.status == "interrupted" and result.method == "milp"
    python_handles_sigint_again()


def test_ctrl_c_stops_a_long_milp(data_dir):
    path = data_dir / "miplib" / "markshare1.mps"  # hard for every solver (hours)
    if not path.exists():
        pytest.skip(f"{path} absent")
    start = time.monotonic()
    sigint_after(0.5)
    with pytest.raises(KeyboardInterrupt) as err:
        duet.milp(path)
    assert time.monotonic() - start < 10
    assert err.value.result.status == "interrupted"
    assert err.value.result.bound <= err.value.result.objective  # the incumbent and bound so far
    python_handles_sigint_again()


def test_a_short_call_is_not_affected():
    before = signal.getsignal(signal.SIGINT)
    assert duet.tsp([[0, 1], [1, 0]]).status == "optimal"
    assert signal.getsignal(signal.SIGINT) is before


def test_ctrl_c_in_a_script_ends_it_with_keyboard_interrupt(tmp_path):
    script = tmp_path / "long.py"
    script.write_text(textwrap.dedent("""
        import sys, duet
        problem = duet.generate_picker(objects=12, seed=3)
        print("solving", flush=True)
        duet.solve(problem, method="milp", time_limit=120)
        print("finished")
    """))
    proc = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=os.environ.copy())
    assert proc.stdout.readline().strip() == "solving"
    time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=30)
    assert proc.returncode != 0 and "finished" not in out
    assert "KeyboardInterrupt" in err
