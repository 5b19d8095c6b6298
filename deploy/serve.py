"""Serve sdofweb to a class: K Streamlit processes on loopback ports and Debian's nginx in front,
all kept running by supervisord.

    python deploy/serve.py --processes 2 --listen 0.0.0.0 --port 8080

This script only writes a private run folder and starts supervisord (``supervisord -n``) in the
foreground; supervisord starts every app process and nginx and starts again any that exits.
Each app process runs ``streamlit run app.py`` on its own loopback port with every option of
``deploy/config.toml`` as a command-line flag and one cookie secret shared by all (inherited from
supervisord's environment as ``STREAMLIT_SERVER_COOKIE_SECRET``, so that it shows in no command
line and no file). Session affinity: the routing cookie ``sdofweb_route`` names a process
(``app-0``, ...): a visitor without it gets a random one, and nginx sends every request of that
browser to it, so the page, its websocket ``/_stcore/stream``, its uploads
``/_stcore/upload_file/...`` and its media files (all kept in the memory of the process that owns
the session) reach the same process. When that process is down, nginx passes the request to
another one, and the websocket's answer sets the cookie to the process that took it, where the
session now lives.

supervisord also runs ``deploy/watch.py``, which probes every app process's health on its own
port and has supervisord restart one that hangs (see there); nginx gives up on a process that
does not answer within :data:`UPSTREAM_READ_TIMEOUT_S` and passes the request to another.

The run folder holds ``nginx.conf``, ``supervisord.conf``, the logs (``app-<i>.log``,
``nginx.log``, ``watch.log``, ``supervisord.log``, each rotated by supervisord at
:data:`LOG_MAX_BYTES`) and ``serve.json`` (URL, ports and process ids) for tools such as
``bench/classroom.py``. Uploads and answers pass through nginx in memory, so a full disk does not
fail them. ``--configure-only`` writes the folder and
prints the supervisord command, for an operator who runs supervisord from an init system. Stop
with Ctrl-C or SIGTERM: supervisord stops everything it started.
"""

from __future__ import annotations

import argparse
import base64
import contextlib
import gzip
import hashlib
import importlib.metadata
import importlib.util
import json
import os
import re
import secrets
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import tomllib
import urllib.request
import xmlrpc.client
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DEFAULT_CONFIG = REPO / "deploy" / "config.toml"
ROUTE_COOKIE = "sdofweb_route"
NGINX = "nginx"
HEALTH_TIMEOUT_S = 60.0
#: Size at which supervisord starts a new log file (the old one kept as ``<name>.1``, ...).
LOG_MAX_BYTES = 10 * 1024 * 1024
#: How many old log files supervisord keeps of each log.
LOG_BACKUPS = 3
#: Seconds nginx waits for an app's answer to a request, or between two of its writes: a
#: rerun on a busy process answers within 3 s at p99 (deploy/README.md, Load), an upload's
#: answer comes once its body is read; a hung process is killed by deploy/watch.py first.
UPSTREAM_READ_TIMEOUT_S = 10
#: Seconds nginx sends no request to a process after one failed (then it tries it again).
UPSTREAM_FAIL_TIMEOUT_S = 5
#: Seconds an open websocket may be silent before nginx closes it: the apps ping every 30 s
#: (Streamlit's ``server.websocketPingInterval``).
WEBSOCKET_READ_TIMEOUT_S = 75
#: nginx's own answer, asking no app: the pod's liveness (a hung app is deploy/watch.py's job, so
#: a busy or hung process never restarts the whole pod).
ALIVE_PATH = "/_sdofweb/alive"
#: The state of every app process (``status.json``, written by ``deploy/watch.py``), served by
#: nginx to this machine only (a FATAL process is listed under ``"fatal"``).
PROCESSES_PATH = "/_sdofweb/processes"
STATUS_FILE = "status.json"
#: Health of the first app process that answers within :data:`READY_TIMEOUT_S`, trying each in
#: turn: the pod's readiness (ready while one process serves).
READY_PATH = "/_sdofweb/ready"
READY_TIMEOUT_S = 2
# glibc malloc for the app processes (an operator's own setting in the environment wins). Every
# rerun runs on its own thread, and by default each thread may get a malloc arena of its own and
# freed arrays stay in the heap, so the memory of a class that has left is not given back.
# Two arenas, blocks of 64 kB and more (a chart's arrays) mapped on their own and returned when
# freed, and free memory at the top of the heap returned above 128 kB.
MALLOC_ENVIRONMENT = {
    "MALLOC_ARENA_MAX": "2",
    "MALLOC_MMAP_THRESHOLD_": "65536",
    "MALLOC_TRIM_THRESHOLD_": "131072",
}


def load_config(path: Path = DEFAULT_CONFIG) -> dict[str, dict[str, object]]:
    """Read a Streamlit configuration file (TOML sections of options).

    Parameters
    ----------
    path : Path
        The ``config.toml`` to read.

    Returns
    -------
    dict
        ``{section: {option: value}}`` as written in the file.
    """
    with path.open("rb") as file:
        return tomllib.load(file)


def _flag_value(value: object) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


def streamlit_flags(config: dict[str, dict[str, object]]) -> list[str]:
    """Turn a configuration into ``streamlit run`` flags (``--server.maxUploadSize 20``, ...).

    Parameters
    ----------
    config : dict
        ``{section: {option: value}}``, as returned by :func:`load_config`.

    Returns
    -------
    list of str
        Flag and value pairs, flattened, in the file's order.
    """
    flags: list[str] = []
    for section, options in config.items():
        for option, value in options.items():
            flags += [f"--{section}.{option}", _flag_value(value)]
    return flags


def route_name(index: int) -> str:
    """The routing cookie's value for app process ``index`` (``"app-0"``, ...; its supervisord
    program has the same name)."""
    return f"app-{index}"


def free_port(host: str = "127.0.0.1") -> int:
    """A TCP port that was free on ``host`` a moment ago."""
    with socket.socket() as probe:
        probe.bind((host, 0))
        return probe.getsockname()[1]


def wait_healthy(url: str, process: subprocess.Popen | None, timeout_s: float) -> None:
    """Poll ``url/_stcore/health`` until it answers ``ok``.

    Raises
    ------
    RuntimeError
        If ``process`` exits first or no answer comes within ``timeout_s`` seconds.
    """
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if process is not None and process.poll() is not None:
            raise RuntimeError(f"{process.args[0]} exited with code {process.returncode}")
        try:
            with urllib.request.urlopen(f"{url}/_stcore/health", timeout=2) as reply:
                if reply.read().decode() == "ok":
                    return
        except OSError:
            time.sleep(0.1)
    raise RuntimeError(f"{url}/_stcore/health did not answer ok within {timeout_s} s")


def stop_processes(*processes: subprocess.Popen | None, grace_s: float = 10.0) -> None:
    """SIGTERM to every process still running, then SIGKILL to any not gone after ``grace_s`` s."""
    running = [p for p in processes if p is not None and p.poll() is None]
    for process in running:
        process.terminate()
    for process in running:
        try:
            process.wait(timeout=grace_s)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


def app_command(port: int, *, flags: list[str], extra_flags: tuple[str, ...] = ()) -> list[str]:
    """The command of one app process: ``streamlit run app.py`` on ``127.0.0.1:port``.

    Parameters
    ----------
    port : int
        Loopback TCP port for this process.
    flags : list of str
        Configuration flags (:func:`streamlit_flags`).
    extra_flags : tuple of str
        More flags, after ``flags`` so that they take precedence.
    """
    command = [sys.executable, "-m", "streamlit", "run", "app.py", *flags, *extra_flags]
    return [*command, "--server.address", "127.0.0.1", "--server.port", str(port)]


def app_settings() -> dict[str, str]:
    """The variables every app process gets on top of its parent's environment: the malloc
    settings (an operator's own setting of the same name wins)."""
    return {name: os.environ.get(name, value) for name, value in MALLOC_ENVIRONMENT.items()}


def app_environment(cookie_secret: str) -> dict[str, str]:
    """The whole environment of an app process: this one's, :func:`app_settings`, and the
    deployment's cookie secret (in the environment, so never on a command line or in a file)."""
    return {**os.environ, **app_settings(), "STREAMLIT_SERVER_COOKIE_SECRET": cookie_secret}


def start_app(
    port: int,
    *,
    flags: list[str],
    cookie_secret: str,
    log_path: Path | None = None,
    extra_flags: tuple[str, ...] = (),
) -> subprocess.Popen:
    """Start one :func:`app_command` with :func:`app_environment` (not waiting for it).

    Parameters
    ----------
    port, flags, extra_flags
        As for :func:`app_command`.
    cookie_secret : str
        The secret shared by all processes of one deployment.
    log_path : Path, optional
        File for the process's output (default: discarded).
    """
    command = app_command(port, flags=flags, extra_flags=extra_flags)
    output = log_path.open("ab") if log_path else subprocess.DEVNULL
    try:
        return subprocess.Popen(
            command,
            cwd=REPO,
            env=app_environment(cookie_secret),
            stdout=output,
            stderr=subprocess.STDOUT,
        )
    finally:
        if log_path:
            output.close()


#: Suffixes of Streamlit's frontend files worth compressing (fonts and images already are).
COMPRESSIBLE_SUFFIXES = (".js", ".css", ".html", ".json", ".svg", ".txt", ".map")
#: Cache lifetime of the frontend's content-hashed files (their names change with every build).
HASHED_ASSET_MAX_AGE_S = 365 * 24 * 3600


def streamlit_static_dir() -> Path:
    """The folder of the installed Streamlit's frontend (``index.html``, ``static/js``, ...)."""
    spec = importlib.util.find_spec("streamlit")
    return Path(spec.submodule_search_locations[0]) / "static"


def build_static_files(target: Path) -> Path:
    """Streamlit's frontend files as nginx serves them, with a gzip of each compressible file.

    The files are copied (nginx's workers may not read the Python installation), and beside each
    one with a suffix in :data:`COMPRESSIBLE_SUFFIXES` goes ``<name>.gz`` (level 9), which
    nginx's ``gzip_static`` sends to a browser that accepts gzip, at no CPU cost per request.
    Nothing is done when ``target`` already holds the files of the installed Streamlit (a stamp
    file names its version and folder). About 1.7 s for Streamlit 1.68's 23 MB of text.

    Parameters
    ----------
    target : Path
        Folder to fill (created; replaced when it holds another Streamlit's files).

    Returns
    -------
    Path
        ``target``.
    """
    source = streamlit_static_dir()
    stamp = f"streamlit {importlib.metadata.version('streamlit')} {source}\n"
    stamp_file = target / ".built-from"
    if stamp_file.is_file() and stamp_file.read_text() == stamp:
        return target
    if target.exists():
        shutil.rmtree(target)
    shutil.copytree(source, target)
    for path in list(target.rglob("*")):
        if path.suffix in COMPRESSIBLE_SUFFIXES and path.is_file():
            data = path.read_bytes()
            packed = gzip.compress(data, compresslevel=9, mtime=0)
            if len(packed) < len(data):
                path.with_name(path.name + ".gz").write_bytes(packed)
    for folder in [target, *(p for p in target.rglob("*") if p.is_dir())]:
        folder.chmod(0o755)
    stamp_file.write_text(stamp)
    return target


#: The page of an address that is no page (the apps answer it too: sdofweb.app.ui.server).
NOT_FOUND_PAGE = REPO / "sdofweb" / "app" / "ui" / "not-found.html"
_INLINE_SCRIPT = re.compile(r"<script>(.*?)</script>", re.DOTALL)


def content_security_policy(index_html: str) -> str:
    """The Content-Security-Policy of every answer: the app's own origin only.

    Scripts from this origin, plus the inline scripts of Streamlit's ``index.html`` by their
    SHA-256 (one, ``window.prerenderReady = false``, in 1.68), and the ``blob:`` URLs through
    which the frontend runs the app's own components' scripts (the charts' keyboard and the
    apparatus: a page can only make them from a script it already runs); WebAssembly may be
    compiled (the frontend does on every page) but no script may ``eval``. Styles may be inline
    (the frontend's CSS-in-JS and Plotly set them); images, fonts and workers also from ``data:``
    or ``blob:`` URLs the page makes itself. No other site may frame the app, and it loads no
    plugin.

    Parameters
    ----------
    index_html : str
        The frontend's ``index.html``, whose inline scripts are allowed by hash.
    """
    hashes = " ".join(
        "'sha256-" + base64.b64encode(hashlib.sha256(script.encode()).digest()).decode() + "'"
        for script in _INLINE_SCRIPT.findall(index_html)
    )
    return "; ".join(
        [
            "default-src 'self'",
            f"script-src 'self' 'wasm-unsafe-eval' blob: {hashes}".rstrip(),
            "style-src 'self' 'unsafe-inline'",
            "img-src 'self' data: blob:",
            "font-src 'self' data:",
            "connect-src 'self'",
            "worker-src 'self' blob:",
            "frame-src 'self'",
            "object-src 'none'",
            "base-uri 'self'",
            "form-action 'self'",
            "frame-ancestors 'self'",
        ]
    )


def nginx_config(
    app_ports: list[int],
    *,
    listen: str,
    port: int,
    run_dir: Path,
    static_dir: Path,
    max_upload_mb: int,
    expose_upstream: bool = False,
    page_names: frozenset[str] | None = None,
) -> str:
    """The nginx configuration: the frontend's files served compressed and cached, the rest
    proxied with affinity by routing cookie, websocket upgrade and an upload cap.

    Parameters
    ----------
    app_ports : list of int
        Loopback ports of the app processes.
    listen : str
        Address nginx listens on (``0.0.0.0`` for a classroom network).
    port : int
        Port nginx listens on.
    run_dir : Path
        Folder for the pid file, logs and temporary files.
    static_dir : Path
        Streamlit's frontend files with their gzips (:func:`build_static_files`).
    max_upload_mb : int
        ``server.maxUploadSize`` of the apps, in MB; the request body limit adds 1 MB for the
        multipart envelope.
    expose_upstream : bool
        Add a response header ``X-Sdofweb-Upstream`` naming the process that answered (for
        tests and diagnosis; leave off in class).
    page_names : frozenset of str, optional
        The pages' URL paths (default: the app's, ``sdofweb.app.ui.server.page_url_paths``);
        the page is served at these only, any other address gets the not-found page.
    """
    if page_names is None:
        from sdofweb.app.ui.server import page_url_paths

        page_names = page_url_paths()
    named = sorted(name for name in page_names if name)
    if not all(re.fullmatch(r"[A-Za-z0-9_-]+", name) for name in named):
        raise ValueError(f"page_names must be letters, digits, _ and -: {named}")
    pages = "|".join(named)
    failing = f"max_fails=1 fail_timeout={UPSTREAM_FAIL_TIMEOUT_S}s"
    servers = "\n".join(f"        server 127.0.0.1:{app_port} {failing};" for app_port in app_ports)
    routes = [route_name(index) for index in range(len(app_ports))]
    # one upstream per process: the process itself, the others as backups when it is down
    process_upstreams = "\n".join(
        f"    upstream sdofweb_{route.replace('-', '_')} {{\n"
        f"        server 127.0.0.1:{app_port} {failing};\n"
        + "".join(
            f"        server 127.0.0.1:{other} {failing} backup;\n"
            for other in app_ports
            if other != app_port
        )
        + "        keepalive 16;\n        keepalive_timeout 60s;\n    }"
        for route, app_port in zip(routes, app_ports, strict=True)
    )
    shares = [f"{100 / len(routes):.2f}%" for _ in routes[:-1]] + ["*"]
    new_route = "\n".join(
        f"        {share:<7} {route};" for share, route in zip(shares, routes, strict=True)
    )
    known_routes = "\n".join(f"        {route:<7} {route};" for route in routes)
    known_route_cookies = "\n".join(f'        {route:<7} "";' for route in routes)
    route_upstreams = "\n".join(
        f"        {route:<7} sdofweb_{route.replace('-', '_')};" for route in routes
    )
    served_routes = "\n".join(
        f'        "~(^|, )127\\.0\\.0\\.1:{app_port}$" '
        f'"{ROUTE_COOKIE}={route}; Path=/; HttpOnly; SameSite=Lax";'
        for route, app_port in zip(routes, app_ports, strict=True)
    )
    upstream_header = (
        "            add_header X-Sdofweb-Upstream $upstream_addr always;\n"
        if expose_upstream
        else ""
    )
    temp = "\n".join(
        f"    {kind}_temp_path {run_dir / kind};"
        for kind in ("client_body", "proxy", "fastcgi", "uwsgi", "scgi")
    )
    policy = content_security_policy((static_dir / "index.html").read_text())
    # add_header in a location replaces the server's, so every location repeats these
    headers = "".join(
        f'            add_header {name} "{value}" always;\n'
        for name, value in (
            ("Content-Security-Policy", policy),
            ("X-Frame-Options", "SAMEORIGIN"),
            ("X-Content-Type-Options", "nosniff"),
            ("Referrer-Policy", "same-origin"),
        )
    )
    route_cookie = "            add_header Set-Cookie $sdofweb_route_cookie always;\n"
    served_cookie = "            add_header Set-Cookie $sdofweb_served_route_cookie always;\n"

    def proxy(read_timeout_s: int, cookie: str = route_cookie) -> str:
        return f"""            proxy_pass http://$sdofweb_upstream;
            proxy_http_version 1.1;
            proxy_set_header Upgrade $http_upgrade;
            proxy_set_header Connection $connection_upgrade;
            proxy_set_header Host $http_host;
            proxy_set_header X-Forwarded-For $proxy_add_x_forwarded_for;
            proxy_set_header X-Forwarded-Proto $scheme;
            proxy_connect_timeout 1s;
            proxy_read_timeout {read_timeout_s}s;
            proxy_send_timeout {read_timeout_s}s;
            proxy_next_upstream error timeout http_502 http_503;
            proxy_next_upstream_tries 2;
{cookie}{upstream_header}{headers}"""

    return f"""# Generated by deploy/serve.py; edits are lost on the next start.
daemon off;
worker_processes 1;
pid {run_dir / "nginx.pid"};
# Both logs go to supervisord, which writes them to nginx.log and rotates it.
error_log stderr warn;

events {{
    worker_connections 4096;
}}

http {{
    access_log /dev/stdout combined buffer=64k flush=5s;
{temp}
    # Request bodies (uploads) and answers stay in memory, never in the run folder: a full disk
    # would otherwise fail every upload with an error 500 that the page shows as "AxiosError".
    client_body_buffer_size {max_upload_mb + 1}m;
    proxy_max_temp_file_size 0;
    server_tokens off;
    include /etc/nginx/mime.types;
    default_type application/octet-stream;
    sendfile on;

    # Compression: the frontend's files are stored gzipped (gzip_static); the apps' own text
    # answers (host-config, CSV downloads) are compressed on the fly.
    gzip on;
    gzip_vary on;
    gzip_proxied any;
    gzip_comp_level 5;
    gzip_min_length 1024;
    gzip_types text/css text/plain text/csv application/javascript application/json
               image/svg+xml;

    # Websocket upgrade for /_stcore/stream; plain keep-alive to the apps otherwise.
    map $http_upgrade $connection_upgrade {{
        default upgrade;
        ""      "";
    }}

    # Session affinity. The routing cookie names the process of the browser's session
    # (app-0, ...): every request of that browser (page, websocket, uploads, media) goes to it,
    # or to another process while it is down. A visitor without the cookie (or with one naming
    # no process) gets a random process and a cookie naming it.
    split_clients "$request_id" $sdofweb_new_route {{
{new_route}
    }}
    map $cookie_{ROUTE_COOKIE} $sdofweb_route {{
{known_routes}
        default $sdofweb_new_route;
    }}
    map $cookie_{ROUTE_COOKIE} $sdofweb_route_cookie {{
{known_route_cookies}
        default "{ROUTE_COOKIE}=$sdofweb_new_route; Path=/; HttpOnly; SameSite=Lax";
    }}
    map $sdofweb_route $sdofweb_upstream {{
{route_upstreams}
    }}
    # The websocket's answer names the process that took it, where the session now lives: after
    # its own process was down, a browser is pinned to the one that took it over, so that its
    # uploads and media follow its session there once its first process is back.
    map $upstream_addr $sdofweb_served_route_cookie {{
{served_routes}
        default "";
    }}

    # A request from another site's page (its Origin names another host) is refused here: the
    # apps would refuse it too, but Streamlit's own check looks the machine's address up first.
    map "$http_origin $http_host" $sdofweb_foreign_origin {{
        "~^ "                                0;
        "~*^https?://(?<origin_host>[^/ ]+) \\k<origin_host>$"  0;
        default                              1;
    }}

{process_upstreams}
    # Any process (the readiness probe).
    upstream sdofweb_apps {{
{servers}
        keepalive 4;
        keepalive_timeout 60s;
    }}

    server {{
        listen {listen}:{port};
        client_max_body_size {max_upload_mb + 1}m;
        root {static_dir};
        # The headers of what no location answers: a refused Origin (403), an address too long
        # (414) or malformed (400), read before any location is chosen.
{headers}        if ($sdofweb_foreign_origin) {{
            return 403;
        }}
        # Any address that is not the app's gets a page saying so (Streamlit itself answers every
        # unknown path with its page, whose scripts then resolve under the wrong folder: blank).
        error_page 400 404 414 /_sdofweb/not-found.html;
        location = /_sdofweb/not-found.html {{
            internal;
            alias {run_dir / "not-found.html"};
            add_header Cache-Control "no-cache" always;
{headers}        }}

        # The frontend's content-hashed files: from disk, gzipped, cached for a year.
        location /static/ {{
            gzip_static on;
            add_header Cache-Control "public, max-age={HASHED_ASSET_MAX_AGE_S}, immutable";
{headers}        }}
        location = /favicon.png {{
            add_header Cache-Control "public, max-age=86400";
{headers}        }}
        location = /manifest.json {{
            gzip_static on;
            add_header Cache-Control "no-cache";
{headers}        }}
        # The page itself, at the root and at each page's path (exact case: Streamlit would show
        # its "Page not found" pop-up for another): checked again on every visit.
        location ~ "^/({pages})?$" {{
            gzip_static on;
            try_files /index.html =404;
            add_header Cache-Control "no-cache";
{route_cookie}{headers}        }}
        location ~ "^/({pages})/$" {{
            return 301 /$1$is_args$args;
{headers}        }}

        # What the apps serve: the websocket, health, host config, uploads; media; components.
        location = /_stcore/stream {{
{proxy(WEBSOCKET_READ_TIMEOUT_S, served_cookie)}        }}
        location ^~ /_stcore/ {{
{proxy(UPSTREAM_READ_TIMEOUT_S)}        }}
        location ^~ /media/ {{
{proxy(UPSTREAM_READ_TIMEOUT_S)}        }}
        location ^~ /component/ {{
{proxy(UPSTREAM_READ_TIMEOUT_S)}        }}
        # Probes of the machine (Kubernetes, Docker): nginx itself, and any app answering.
        location = {ALIVE_PATH} {{
            default_type text/plain;
            return 200 "ok";
        }}
        location = {READY_PATH} {{
            proxy_pass http://sdofweb_apps/_stcore/health;
            proxy_http_version 1.1;
            proxy_set_header Connection "";
            proxy_connect_timeout 1s;
            proxy_read_timeout {READY_TIMEOUT_S}s;
            proxy_next_upstream error timeout http_502 http_503;
            proxy_next_upstream_tries 0;
{upstream_header}        }}
        # The state of every app process (deploy/watch.py writes it), for this machine only.
        location = {PROCESSES_PATH} {{
            allow 127.0.0.1;
            allow ::1;
            deny all;
            default_type application/json;
            alias {run_dir / STATUS_FILE};
            add_header Cache-Control "no-store" always;
{headers}        }}
        # Not for the public: the process's metrics, the agent API (off), Cloud's script check.
        # The apps refuse them too (sdofweb.app.ui.server.NOT_PUBLIC); nginx asks none of them.
        location = /_stcore/metrics {{
            return 404;
        }}
        location ^~ /_stcore/agent/ {{
            return 404;
        }}
        location = /_stcore/script-health-check {{
            return 404;
        }}

        location / {{
            return 404;
        }}
    }}
}}
"""


def nginx_command(run_dir: Path) -> list[str]:
    """nginx in the foreground with the run folder's configuration, its error log on standard
    error (``-e``: its own first messages too, so nothing is written outside the folder, even as
    a non-root user)."""
    conf = run_dir / "nginx.conf"
    return [NGINX, "-p", str(run_dir), "-c", str(conf), "-e", "stderr"]


WATCH_SCRIPT = REPO / "deploy" / "watch.py"


def watch_command(app_ports: list[int], run_dir: Path) -> list[str]:
    """The command of ``deploy/watch.py`` for the app processes on ``app_ports`` (programs
    ``app-0``, ...), which restarts one that stops answering."""
    programs = [f"app-{index}={app_port}" for index, app_port in enumerate(app_ports)]
    return [sys.executable, str(WATCH_SCRIPT), "--run-dir", str(run_dir), *programs]


def _supervisor_value(text: str) -> str:
    return text.replace("%", "%%")  # supervisord expands %(name)s in its values


def supervisord_config(
    app_commands: list[list[str]],
    *,
    run_dir: Path,
    environment: dict[str, str],
    watch: list[str] | None = None,
    user: str | None = None,
) -> str:
    """The supervisord configuration: every app process, nginx and the watch, each restarted
    when it exits; every log in the run folder, rotated at :data:`LOG_MAX_BYTES` keeping
    :data:`LOG_BACKUPS` old files.

    Parameters
    ----------
    app_commands : list of list of str
        One :func:`app_command` per app process, in port order (programs ``app-0``, ...).
    run_dir : Path
        Folder of ``nginx.conf``, the logs and supervisord's socket and pid file.
    environment : dict
        Variables for the app processes on top of supervisord's own environment
        (:func:`app_settings`). The cookie secret is not written here: the app processes inherit
        it from supervisord's environment.
    watch : list of str, optional
        The :func:`watch_command` (program ``watch``); none without it.
    user : str, optional
        The account supervisord switches to before it starts anything (its ``user`` option;
        it must be started as root for that). Default: it stays who started it.
    """
    rotation = f"stdout_logfile_maxbytes={LOG_MAX_BYTES}\nstdout_logfile_backups={LOG_BACKUPS}\n"
    app_environment_line = ",".join(
        f'{name}="{_supervisor_value(value)}"' for name, value in environment.items()
    )
    programs = [
        f"""[program:app-{index}]
command={_supervisor_value(shlex.join(command))}
directory={REPO}
environment={app_environment_line}
stdout_logfile={run_dir / f"app-{index}.log"}
{rotation}redirect_stderr=true
autorestart=true
startsecs=1
startretries=10
stopwaitsecs=10
stopasgroup=true
killasgroup=true
"""
        for index, command in enumerate(app_commands)
    ]
    programs.append(
        f"""[program:nginx]
command={shlex.join(nginx_command(run_dir))}
stdout_logfile={run_dir / "nginx.log"}
{rotation}redirect_stderr=true
autorestart=true
startsecs=1
stopwaitsecs=10
"""
    )
    if watch:
        programs.append(
            f"""[program:watch]
command={_supervisor_value(shlex.join(watch))}
directory={REPO}
stdout_logfile={run_dir / "watch.log"}
{rotation}redirect_stderr=true
autorestart=true
startsecs=1
stopwaitsecs=5
"""
        )
    return f"""; Generated by deploy/serve.py; edits are lost on the next start.
; Run with: supervisord -n -c {run_dir / "supervisord.conf"}  (STREAMLIT_SERVER_COOKIE_SECRET set)
[supervisord]
nodaemon=true
{f"user={user}" + chr(10) if user else ""}logfile={run_dir / "supervisord.log"}
logfile_maxbytes={LOG_MAX_BYTES}
logfile_backups={LOG_BACKUPS}
pidfile={run_dir / "supervisord.pid"}
childlogdir={run_dir}

[unix_http_server]
file={run_dir / "supervisor.sock"}
chmod=0700

[rpcinterface:supervisor]
supervisor.rpcinterface_factory = supervisor.rpcinterface:make_main_rpcinterface

[supervisorctl]
serverurl=unix://{run_dir / "supervisor.sock"}

""" + "\n".join(programs)


@dataclass
class Deployment:
    """K app processes and nginx under supervisord, started and stopped together.

    Parameters
    ----------
    processes : int
        Number of app processes (K).
    listen, port : str, int
        Where nginx listens.
    config_path : Path
        Streamlit configuration passed to every app process as flags.
    cookie_secret : str, optional
        Shared cookie secret (default: a fresh random one).
    extra_flags : tuple of str
        More Streamlit flags for every process (e.g. a shorter ``disconnectedSessionTTL``).
    expose_upstream : bool
        See :func:`nginx_config`.
    run_dir : Path, optional
        Folder for configuration, logs and ``serve.json`` (default: a new temporary folder).
    static_dir : Path, optional
        Folder of the frontend's files and their gzips (:func:`build_static_files`; default:
        ``static`` in the run folder, filled at start).
    user : str, optional
        Account that supervisord, nginx and the app processes run as, when started as root
        (the run folder is given to it); see :func:`account_to_run_as`.
    """

    processes: int = 2
    listen: str = "127.0.0.1"
    port: int = 8080
    config_path: Path = DEFAULT_CONFIG
    cookie_secret: str = field(default_factory=lambda: secrets.token_urlsafe(32))
    extra_flags: tuple[str, ...] = ()
    expose_upstream: bool = False
    run_dir: Path | None = None
    static_dir: Path | None = None
    user: str | None = None
    app_ports: list[int] = field(default_factory=list)
    supervisor: subprocess.Popen | None = None

    @property
    def url(self) -> str:
        """The address students open (loopback when nginx listens on all addresses)."""
        host = "127.0.0.1" if self.listen in ("0.0.0.0", "*") else self.listen
        return f"http://{host}:{self.port}"

    def configure(self) -> Path:
        """Write ``nginx.conf`` and ``supervisord.conf`` into the run folder; the latter's path."""
        if self.run_dir is None:
            self.run_dir = Path(tempfile.mkdtemp(prefix="sdofweb-serve-"))
        self.run_dir.mkdir(parents=True, exist_ok=True)
        self.run_dir.chmod(0o755)  # nginx workers (user nobody when started as root) read it
        config = load_config(self.config_path)
        if not self.app_ports:
            self.app_ports = [free_port() for _ in range(self.processes)]
        shutil.copyfile(NOT_FOUND_PAGE, self.run_dir / "not-found.html")
        (self.run_dir / "nginx.conf").write_text(
            nginx_config(
                self.app_ports,
                listen=self.listen,
                port=self.port,
                run_dir=self.run_dir,
                static_dir=build_static_files(self.static_dir or self.run_dir / "static"),
                max_upload_mb=int(config.get("server", {}).get("maxUploadSize", 200)),
                expose_upstream=self.expose_upstream,
            )
        )
        flags = streamlit_flags(config)
        commands = [
            app_command(app_port, flags=flags, extra_flags=self.extra_flags)
            for app_port in self.app_ports
        ]
        supervisor_conf = self.run_dir / "supervisord.conf"
        supervisor_conf.write_text(
            supervisord_config(
                commands,
                run_dir=self.run_dir,
                environment=app_settings(),
                watch=watch_command(self.app_ports, self.run_dir),
                user=self.user,
            )
        )
        if self.user:
            for path in [self.run_dir, *self.run_dir.rglob("*")]:
                shutil.chown(path, self.user, None)
        return supervisor_conf

    def start(self) -> None:
        """Configure, start supervisord, and wait until every app and nginx answer."""
        if shutil.which(NGINX) is None:
            raise RuntimeError("nginx not found: apt-get install -y nginx")
        supervisor_conf = self.configure()
        self.supervisor = subprocess.Popen(
            [sys.executable, "-m", "supervisor.supervisord", "-n", "-c", str(supervisor_conf)],
            env={**os.environ, "STREAMLIT_SERVER_COOKIE_SECRET": self.cookie_secret},
            stdout=subprocess.DEVNULL,
            stderr=(self.run_dir / "supervisord-stderr.log").open("ab"),
        )
        for app_port in self.app_ports:
            wait_healthy(f"http://127.0.0.1:{app_port}", self.supervisor, HEALTH_TIMEOUT_S)
        wait_healthy(self.url, self.supervisor, HEALTH_TIMEOUT_S)
        self.write_state()

    def _rpc(self):
        from supervisor.xmlrpc import SupervisorTransport

        socket_url = f"unix://{self.run_dir / 'supervisor.sock'}"
        transport = SupervisorTransport(None, None, socket_url)
        return xmlrpc.client.ServerProxy("http://127.0.0.1", transport=transport).supervisor

    def pids(self) -> dict[str, int]:
        """Process id of each program supervisord runs (``app-0``, ..., ``nginx``); 0 if down."""
        return {info["name"]: info["pid"] for info in self._rpc().getAllProcessInfo()}

    def app_pids(self) -> list[int]:
        """Process ids of the app processes, in port order."""
        pids = self.pids()
        return [pids[f"app-{index}"] for index in range(len(self.app_ports))]

    def write_state(self) -> None:
        """Write ``serve.json``: URL, app ports and the process ids of apps and nginx."""
        state = {
            "url": self.url,
            "app_ports": self.app_ports,
            "app_pids": self.app_pids(),
            "nginx_pid": self.pids()["nginx"],
            "supervisord_pid": self.supervisor.pid if self.supervisor else None,
        }
        (self.run_dir / "serve.json").write_text(json.dumps(state, indent=2))

    def stop(self) -> None:
        """Stop supervisord, which stops nginx and every app process first."""
        stop_processes(self.supervisor, grace_s=30.0)


def account_to_run_as(requested: str | None, euid: int, sudo_user: str | None) -> str | None:
    """The account supervisord should switch to, or ``None`` to stay who started it.

    Parameters
    ----------
    requested : str or None
        ``--user`` as given.
    euid : int
        The effective user id of this process (``os.geteuid()``).
    sudo_user : str or None
        ``$SUDO_USER``: who ran ``sudo python deploy/serve.py``.

    Returns
    -------
    str or None
        Not root: ``None`` (nothing to switch; ``--user`` is refused). Root: ``--user``, else the
        account behind sudo; ``--user root`` keeps root (``None``).

    Raises
    ------
    ValueError
        Started as root with neither ``--user`` nor sudo's account, or ``--user`` given by
        another account than root.
    """
    if euid != 0:
        if requested:
            raise ValueError(f"--user {requested} needs serve.py started as root (euid {euid})")
        return None
    account = requested or sudo_user
    if not account:
        raise ValueError(
            "serve.py was started as root: every app process would run as root on this machine. "
            "Start it as your own account, or pass --user NAME (the account to run as; "
            "--user root to keep root)"
        )
    return None if account == "root" else account


def fatal_changes(status: dict, fatal_before: set[str]) -> tuple[set[str], list[str]]:
    """What to tell the operator about the app processes since the last look.

    Parameters
    ----------
    status : dict
        ``status.json`` as deploy/watch.py writes it (``{"processes": ..., "fatal": [...]}``).
    fatal_before : set of str
        The programs that were FATAL at the last look.

    Returns
    -------
    fatal : set of str
        The programs FATAL now.
    lines : list of str
        One line per program that became FATAL (with supervisord's reason) or runs again.
    """
    fatal = set(status.get("fatal", []))
    processes = status.get("processes", {})
    lines = [
        f"sdofweb: {name} is FATAL: supervisord gave up starting it "
        f"({processes.get(name, {}).get('description', '')}); see {name}.log in the run folder. "
        f"deploy/watch.py starts it again every 30 s"
        for name in sorted(fatal - fatal_before)
    ]
    lines += [
        f"sdofweb: {name} is {processes.get(name, {}).get('state', 'UNKNOWN')} again"
        for name in sorted(fatal_before - fatal)
    ]
    return fatal, lines


#: Seconds between two looks of serve.py at ``status.json``.
STATUS_POLL_S = 2.0


def _parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--processes", "-k", type=int, default=2, help="app processes (K)")
    parser.add_argument("--listen", default="127.0.0.1", help="nginx address (0.0.0.0: LAN)")
    parser.add_argument("--port", type=int, default=8080, help="nginx port")
    parser.add_argument("--config", type=Path, default=DEFAULT_CONFIG, help="Streamlit config")
    parser.add_argument(
        "--cookie-secret-file",
        type=Path,
        help="file holding the shared cookie secret (default: a fresh random secret)",
    )
    parser.add_argument("--run-dir", type=Path, help="folder for the configuration and logs")
    parser.add_argument(
        "--user",
        help="when started as root: the account to run everything as (default: the account "
        "behind sudo; root is refused unless named: --user root)",
    )
    parser.add_argument(
        "--static-dir",
        type=Path,
        help="folder for the frontend's files and their gzips, kept between starts "
        "(default: in the run folder)",
    )
    parser.add_argument(
        "--app-ports",
        type=int,
        nargs="+",
        metavar="PORT",
        help="loopback ports of the app processes (default: free ones)",
    )
    parser.add_argument(
        "--configure-only",
        action="store_true",
        help="write the run folder and print the supervisord command, without starting it",
    )
    parser.add_argument(
        "--expose-upstream",
        action="store_true",
        help="add an X-Sdofweb-Upstream response header (tests and diagnosis only)",
    )
    parser.add_argument(
        "--streamlit-flag",
        action="append",
        default=[],
        metavar="FLAG=VALUE",
        help="extra Streamlit option for every process, e.g. server.disconnectedSessionTTL=10",
    )
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    """Start the deployment and keep it running until SIGINT or SIGTERM."""
    args = _parse_args(argv)
    try:
        user = account_to_run_as(args.user, os.geteuid(), os.environ.get("SUDO_USER"))
    except ValueError as refused:
        # --configure-only as root (an image's build step, a service's set-up) only writes the
        # folder: the init system's own account option says whom supervisord runs as
        if not (args.configure_only and args.user is None):
            print(f"sdofweb: {refused}", file=sys.stderr)
            return 2
        user = None
    extra: list[str] = []
    for item in args.streamlit_flag:
        name, _, value = item.partition("=")
        extra += [f"--{name.removeprefix('--')}", value]
    deployment = Deployment(
        processes=len(args.app_ports) if args.app_ports else args.processes,
        listen=args.listen,
        port=args.port,
        config_path=args.config,
        extra_flags=tuple(extra),
        expose_upstream=args.expose_upstream,
        run_dir=args.run_dir,
        static_dir=args.static_dir,
        app_ports=list(args.app_ports or []),
        user=user,
    )
    if args.cookie_secret_file:
        deployment.cookie_secret = args.cookie_secret_file.read_text().strip()
    if args.configure_only:
        conf = deployment.configure()
        print(f"STREAMLIT_SERVER_COOKIE_SECRET=... supervisord -n -c {conf}")
        return 0

    def _stop(signum, frame):
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, _stop)
    try:
        deployment.start()
        print(
            f"sdofweb: {deployment.processes} app processes on ports {deployment.app_ports}, "
            f"nginx on {args.listen}:{args.port}, all under supervisord; open {deployment.url}\n"
            f"run folder: {deployment.run_dir}",
            flush=True,
        )
        fatal: set[str] = set()
        status_path = deployment.run_dir / STATUS_FILE
        while deployment.supervisor.poll() is None:
            with contextlib.suppress(OSError, ValueError):  # not yet written, or being replaced
                fatal, lines = fatal_changes(json.loads(status_path.read_text()), fatal)
                for line in lines:
                    print(line, file=sys.stderr, flush=True)
            time.sleep(STATUS_POLL_S)
        print("sdofweb: supervisord exited; stopping", file=sys.stderr, flush=True)
        return 1
    except KeyboardInterrupt:
        return 0
    finally:
        deployment.stop()


if __name__ == "__main__":
    sys.exit(main())
