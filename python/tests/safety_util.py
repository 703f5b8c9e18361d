"""What the safety tests share (test_concurrency.py, test_limits.py): a child interpreter for
whatever may crash or hang before a rule holds, so that a failure is a failed test, not a dead
test run, and the time bounds those tests use."""

import os
import signal
import subprocess
import sys
import textwrap
import time


# A child that must end by itself ends well within this; one stopped by SIGINT within STOP_S of
# the signal (the calls poll between trials and tests, each well under a second here).
CHILD_TIMEOUT_S = 60
STOP_S = 5.0
# The moment the child is given after saying it starts the call, so that the signal arrives
# while the call runs in C++ (not before it, when Python itself would raise).
INSIDE_CALL_S = 0.5

ENV = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))


def child(code, timeout=CHILD_TIMEOUT_S, address_space=None):
    """Runs `code` in a child Python (under RLIMIT_AS = address_space bytes if given); the
    CompletedProcess. A crash is a returncode < 0, a hang a TimeoutExpired."""
    def limit():
        if address_space is not None:
            import resource
            resource.setrlimit(resource.RLIMIT_AS, (address_space, address_space))

    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], env=ENV,
                          capture_output=True, text=True, timeout=timeout, preexec_fn=limit)


