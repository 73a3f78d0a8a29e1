"""``symnurbs serve`` on the command line: a port in use and a bad starting file are
one line on stderr and exit status 2; another host than 127.0.0.1 warns; Ctrl-C
stops the server cleanly (also asserted by the browser tests' fixture)."""

from __future__ import annotations

import io
import socket
from contextlib import redirect_stderr

from web_browser import start_server, stop_server

from symnurbs.cli import main
from symnurbs.web.server import bind, is_loopback


def run(argv):
    err = io.StringIO()
    with redirect_stderr(err):
        status = main(argv)
    return status, err.getvalue()


def test_a_port_in_use_suggests_another():
    taken = socket.socket()
    taken.bind(("127.0.0.1", 0))
    taken.listen(1)
    port = taken.getsockname()[1]
    try:
        status, err = run(["serve", "--port", str(port)])
    finally:
        taken.close()
    assert status == 2
    assert err == (f"symnurbs: error: port {port} on 127.0.0.1 is in use (another symnurbs serve?); choose another "
                   f"one with --port N, e.g. --port {port + 1}\n")


def test_a_bad_starting_file(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("1,2\n3,x\n")
    status, err = run(["serve", str(bad)])
    assert status == 2 and err.startswith("symnurbs: error: line 2 of ") and "got 'x'" in err
    status, err = run(["serve", str(tmp_path / "missing.csv")])
    assert status == 2 and "no such file" in err


def test_bind_and_loopback():
    sock = bind("127.0.0.1", 0)
    assert sock.getsockname()[0] == "127.0.0.1"
    sock.close()
    assert is_loopback("127.0.0.1") and is_loopback("localhost") and is_loopback("::1")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.168.1.5")


def test_another_host_warns_and_ctrl_c_stops_it(tmp_path):
    data = tmp_path / "four.csv"
    data.write_text("0 0\n1 2\n3 2\n4 0\n")
    process, url = start_server(str(data), "--host", "0.0.0.0")
    status, out, warning = stop_server(process)
    assert url.startswith("http://0.0.0.0:")
    assert "warning: listening on 0.0.0.0: the explorer is reachable by others on the network" in warning
    assert "Traceback" not in warning
    assert status == 0 and "symnurbs explorer stopped" in out
