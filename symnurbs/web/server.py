"""Running the explorer: :func:`serve` binds the socket itself (so a port in use is
a clear error before anything starts), prints the URL and runs uvicorn until
Ctrl-C."""

from __future__ import annotations

import errno
import ipaddress
import socket
import sys
import webbrowser

from ..errors import InputError, MissingDependencyError
from .sources import Source

__all__ = ["serve", "bind", "is_loopback", "DEFAULT_PORT", "DEFAULT_HOST"]

DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = 8765


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def bind(host: str, port: int) -> socket.socket:
    """A listening socket on ``host:port`` (port 0: any free port)."""
    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)
    except socket.gaierror as error:
        raise InputError(f"--host {host!r} is not an address of this machine: {error.strerror}") from None
    family, _, _, _, address = infos[0]
    sock = socket.socket(family, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind(address)
    except OSError as error:
        sock.close()
        if error.errno == errno.EADDRINUSE:
            raise InputError(f"port {port} on {host} is in use (another symnurbs serve?); "
                             f"choose another one with --port N, e.g. --port {port + 1}") from None
        if error.errno == errno.EACCES:
            raise InputError(f"port {port} on {host} needs privileges; choose one above 1023 with --port N") from None
        raise InputError(f"cannot listen on {host}:{port}: {error.strerror}") from None
    sock.listen(128)
    sock.set_inheritable(True)
    return sock


def serve(source: Source | None = None, *, host: str = DEFAULT_HOST, port: int = DEFAULT_PORT, open_browser: bool = False,
          workers: int = 2, budget: float = 30.0, out=None) -> int:
    """Serve the explorer until interrupted; returns the exit status 0."""
    out = out or sys.stdout
    try:
        import uvicorn

        from .app import create_app
    except ImportError as error:
        raise MissingDependencyError(f"symnurbs serve needs Starlette and uvicorn ({error.name} is missing): "
                                     "pip install 'symnurbs[web]'") from None
    sock = bind(host, port)
    actual = sock.getsockname()[1]
    shown = f"[{host}]" if ":" in host else host
    url = f"http://{shown}:{actual}/"
    loopback = is_loopback(host)
    if not loopback:
        print(f"symnurbs: warning: listening on {host}: the explorer is reachable by others on the network "
              "(it reads no files and runs no code, but anyone can make it compute)", file=sys.stderr)

    def ready() -> None:  # the workers are up: the page answers from now on
        print(f"symnurbs explorer at {url} (starting data: {(source or Source.thesis()).title}); Ctrl-C stops it",
              file=out, flush=True)
        if open_browser:
            webbrowser.open(url)

    try:
        app = create_app(source, workers=workers, budget=budget, on_ready=ready,
                         allowed_hosts=("127.0.0.1", "localhost", "[::1]") if loopback else None)
        config = uvicorn.Config(app, log_level="warning", lifespan="on", timeout_graceful_shutdown=3)
        uvicorn.Server(config).run(sockets=[sock])
    except KeyboardInterrupt:
        pass
    finally:
        sock.close()
    print("symnurbs explorer stopped", file=out, flush=True)
    return 0
