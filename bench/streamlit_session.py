"""One browser tab's worth of Streamlit, spoken over its own websocket protocol.

A :class:`StreamlitSession` does what the Streamlit frontend does, without a browser:

1. ``GET /`` with a cookie jar (so a proxy's routing cookie is kept, as a browser keeps it);
2. opens ``/_stcore/stream`` with the subprotocol list ``["streamlit", <xsrf token>, <session id>]``
   (the third entry only when resuming, as the frontend does after a dropped connection);
3. sends ``BackMsg.rerun_script`` (a ``ClientState``: query string, page hash, widget states) and
   reads ``ForwardMsg`` messages until ``script_finished``.

The frontend sends the state of *every* widget on the page with each rerun (a widget missing from
the list is treated as gone and its value dropped), so this client learns each widget's id and
current value from the delta elements, keeps them as the frontend would, and sends them all back.
A widget drawn inside a fragment (its delta names the fragment) reruns that fragment: the
frontend's rerun request carries the fragment's id, and the run ends with
``FINISHED_FRAGMENT_RUN_SUCCESSFULLY``; this client does the same. (The frontend also lists the
hashes of large messages it still holds, so that the server sends a reference instead of an
unchanged chart; this client holds none, so every chart is sent in full.)

Used by ``bench/classroom.py`` (load) and ``tests/test_deploy.py`` (faults). Only the standard
library, ``websockets`` and ``streamlit.proto`` (both ship with Streamlit) are needed.
"""

from __future__ import annotations

import asyncio
import email.message
import http.cookiejar
import time
import urllib.request
from dataclasses import dataclass, field
from urllib.parse import urlsplit

import websockets
from streamlit.proto.BackMsg_pb2 import BackMsg
from streamlit.proto.ForwardMsg_pb2 import ForwardMsg
from streamlit.proto.WidgetStates_pb2 import WidgetState

SUCCESS = ForwardMsg.ScriptFinishedStatus.FINISHED_SUCCESSFULLY
#: A run of fragments alone (a sidebar slider's callback reruns only what shows it).
FRAGMENT_SUCCESS = ForwardMsg.ScriptFinishedStatus.FINISHED_FRAGMENT_RUN_SUCCESSFULLY
FINISHED_EARLY_FOR_RERUN = ForwardMsg.ScriptFinishedStatus.FINISHED_EARLY_FOR_RERUN
_SLIDER, _SELECT_SLIDER = 1, 2  # Slider.Type values
_CAPTION = 2  # Markdown.Type.CAPTION


@dataclass
class _Answer:
    """An HTTP answer's headers as ``http.cookiejar`` reads them (``info()``)."""

    headers: email.message.Message

    def info(self) -> email.message.Message:
        return self.headers


class SessionError(RuntimeError):
    """The server closed the connection, or a rerun did not end as a browser needs it to."""


@dataclass
class RunResult:
    """What one rerun sent back.

    Attributes
    ----------
    latency_s : float
        Seconds from sending ``rerun_script`` to receiving ``script_finished``.
    status : int
        The ``ScriptFinishedStatus`` value.
    exceptions : list of str
        Messages of ``st.exception`` elements (uncaught errors shown to the visitor).
    exception_traces : list of str
        Their stack traces as sent to the visitor, one string each (empty when hidden).
    element_kinds : list of str
        Kinds of the elements drawn, in order (``"plotly_chart"``, ``"slider"``, ...).
    fragment_ids : list of str
        The fragments that ran, for a run of fragments only (empty for a run of the whole app).
    """

    latency_s: float
    status: int
    exceptions: list[str] = field(default_factory=list)
    exception_traces: list[str] = field(default_factory=list)
    element_kinds: list[str] = field(default_factory=list)
    fragment_ids: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        """True when the script (or the fragments it reran) ran to its end and showed no
        exception."""
        return self.status in (SUCCESS, FRAGMENT_SUCCESS) and not self.exceptions


def _widget_value(kind: str, element) -> WidgetState | None:
    """The state the frontend reports for a freshly drawn widget, or None if it has no value."""
    state = WidgetState(id=element.id)
    if kind == "slider":
        if element.type == _SELECT_SLIDER:
            labels = (
                list(element.raw_value)
                if element.set_value
                else [element.options[i] for i in map(int, element.default)]
            )
            state.string_array_value.data[:] = labels
        else:
            values = element.value if element.set_value else element.default
            state.double_array_value.data[:] = list(values)
    elif kind == "number_input":
        if element.set_value and not element.HasField("value"):
            return None  # emptied by the script: the frontend reports no value
        state.double_value = element.value if element.set_value else element.default
    elif kind == "checkbox":
        state.bool_value = element.value if element.set_value else element.default
    elif kind == "text_input":
        if element.set_value:
            if not element.HasField("value"):
                return None
            state.string_value = element.value
        elif element.HasField("default"):
            state.string_value = element.default
        else:
            return None
    elif kind in ("selectbox", "radio"):
        if element.set_value and element.HasField("raw_value"):
            state.string_value = element.raw_value
        elif not element.set_value and element.HasField("default"):
            state.string_value = element.options[element.default]
        else:
            return None  # nothing selected
    else:  # buttons, charts and other elements without a value of their own
        return None
    return state


def _user_key(widget_id: str) -> str:
    """The ``key=`` given in the script, which Streamlit appends to the widget id."""
    return widget_id.split("-", 2)[-1]  # "$$ID-<hash>-<key>"; the key may hold "-"


class StreamlitSession:
    """A Streamlit session driven over the websocket, as one browser tab would drive it.

    Parameters
    ----------
    base_url : str
        The app's address, e.g. ``http://127.0.0.1:8501`` (a proxy in front is fine).
    timeout_s : float
        Longest wait for the connection and for one rerun, in seconds.
    """

    def __init__(self, base_url: str, *, timeout_s: float = 30.0) -> None:
        self.base_url = base_url.rstrip("/")
        self.timeout_s = timeout_s
        self.session_id: str | None = None
        self.page_script_hash = ""
        self.page_name = ""  # the page's url path, as a deep link gives it ("" for the default)
        self.query_string = ""
        self.widgets: dict[str, WidgetState] = {}  # by user key, as last drawn or set
        self.widget_fragments: dict[str, str] = {}  # user key: the fragment it was drawn in
        self.http_headers: dict[str, str] = {}  # of the page, lower-case names
        self.health_headers: dict[str, str] = {}  # of the health check the page then asks for
        self.upgrade_headers: dict[str, str] = {}  # of the websocket handshake's response
        self.buttons: dict[str, tuple[str, str]] = {}  # label: (widget id, its fragment)
        self.metrics: dict[str, str] = {}  # st.metric label: its value, as last drawn
        self.captions: list[str] = []  # the text of st.caption elements of the last run
        self.auto_reruns: dict[str, float] = {}  # fragment id: seconds between its reruns
        self._cookies = http.cookiejar.CookieJar()
        self._ws = None
        self._reader: asyncio.Task | None = None
        self._pending: asyncio.Future | None = None
        self._run: RunResult | None = None
        self._run_started = 0.0
        self._drawn: set[str] = set()
        self._ids: dict[str, str] = {}  # user key: the widget id last drawn

    # -- connection -------------------------------------------------------------------------

    def _load_page(self) -> None:
        """GET the page, then the health check that hands out the XSRF cookie, as the page does."""
        opener = urllib.request.build_opener(urllib.request.HTTPCookieProcessor(self._cookies))
        with opener.open(f"{self.base_url}/", timeout=self.timeout_s) as reply:
            reply.read()
            self.http_headers = {name.lower(): value for name, value in reply.headers.items()}
        with opener.open(f"{self.base_url}/_stcore/health", timeout=self.timeout_s) as reply:
            reply.read()
            self.health_headers = {name.lower(): value for name, value in reply.headers.items()}

    def cookie(self, name: str) -> str:
        """The value of the cookie ``name`` (empty when there is none)."""
        return next((cookie.value for cookie in self._cookies if cookie.name == name), "")

    @property
    def cookie_header(self) -> str:
        """The cookies a browser would send with the websocket request."""
        return "; ".join(f"{cookie.name}={cookie.value}" for cookie in self._cookies)

    async def open(self, *, load_page: bool = True) -> None:
        """Load the page (keeping its cookies) and open the websocket.

        With ``load_page=False`` the page is not fetched again: a reconnect, as the frontend
        does after a dropped connection, reusing the cookies and the session id it had.
        """
        if load_page:
            await asyncio.to_thread(self._load_page)
        parts = urlsplit(self.base_url)
        scheme = "wss" if parts.scheme == "https" else "ws"
        # The frontend's list: subprotocol, XSRF token (the cookie's value), session to resume.
        subprotocols = ["streamlit", self.cookie("_streamlit_xsrf") or "-"]
        if self.session_id:
            subprotocols.append(self.session_id)
        headers = {"Origin": f"{parts.scheme}://{parts.netloc}"}
        if self.cookie_header:
            headers["Cookie"] = self.cookie_header
        self._ws = await websockets.connect(
            f"{scheme}://{parts.netloc}{parts.path}/_stcore/stream",
            subprotocols=[websockets.Subprotocol(p) for p in subprotocols],
            additional_headers=headers,
            max_size=None,
            open_timeout=self.timeout_s,
            ping_interval=None,
        )
        raw = list(self._ws.response.headers.raw_items())
        self.upgrade_headers = {k.lower(): v for k, v in raw}
        self._keep_cookies(raw, f"{parts.scheme}://{parts.netloc}{parts.path}/_stcore/stream")
        self._reader = asyncio.create_task(self._read_forever())

    def _keep_cookies(self, headers, url: str) -> None:
        """Keep the cookies a websocket handshake's answer sets, as a browser does."""
        answer = email.message.Message()
        for name, value in headers:
            answer[name] = value
        self._cookies.extract_cookies(_Answer(answer), urllib.request.Request(url))

    async def reload(self) -> None:
        """Reload the tab: same cookies, a new page and session, widgets back to their start."""
        await self.close()
        self.session_id, self.page_script_hash, self.query_string = None, "", ""
        self.widgets, self.widget_fragments = {}, {}
        await self.open()

    async def close(self) -> None:
        """Close the websocket as a closing tab does (the server keeps the session for a TTL)."""
        if self._ws is not None:
            await self._ws.close()
        if self._reader is not None:
            await asyncio.gather(self._reader, return_exceptions=True)
        self._ws = self._reader = None

    @property
    def connected(self) -> bool:
        """True while the websocket is open."""
        return self._reader is not None and not self._reader.done()

    async def wait_closed(self, timeout_s: float) -> bool:
        """Wait until the server side closes the websocket; True if it did within the time."""
        if self._reader is None:
            return True
        try:
            await asyncio.wait_for(asyncio.shield(self._reader), timeout_s)
        except TimeoutError:
            return False
        except Exception:  # the reader ends with the connection's error
            return True
        return True

    # -- messages ---------------------------------------------------------------------------

    async def _read_forever(self) -> None:
        try:
            async for data in self._ws:
                message = ForwardMsg()
                message.ParseFromString(data)
                self._handle(message)
        finally:
            if self._pending is not None and not self._pending.done():
                self._pending.set_exception(SessionError("websocket closed during a rerun"))

    def _handle(self, message: ForwardMsg) -> None:
        kind = message.WhichOneof("type")
        if kind == "new_session":
            self.page_script_hash = message.new_session.page_script_hash
            if message.new_session.initialize.session_id:
                self.session_id = message.new_session.initialize.session_id
        elif kind == "page_info_changed":
            self.query_string = message.page_info_changed.query_string
        elif kind == "navigation":  # the page the run showed (new_session names app.py's)
            self.page_script_hash = message.navigation.page_script_hash
        elif kind == "auto_rerun":
            self.auto_reruns[message.auto_rerun.fragment_id] = message.auto_rerun.interval
        elif kind == "stop_auto_rerun":
            self.auto_reruns.clear()
        elif kind == "delta" and message.delta.WhichOneof("type") == "new_element":
            element_kind = message.delta.new_element.WhichOneof("type")
            element = getattr(message.delta.new_element, element_kind)
            if self._run is not None:
                self._run.element_kinds.append(element_kind)
                if element_kind == "exception":
                    self._run.exceptions.append(f"{element.type}: {element.message}")
                    self._run.exception_traces.append("\n".join(element.stack_trace))
            if element_kind == "button":
                self.buttons[element.label] = (element.id, message.delta.fragment_id)
            elif element_kind == "metric":
                self.metrics[element.label] = element.body
            elif element_kind == "markdown" and element.element_type == _CAPTION:
                self.captions.append(element.body)
            if getattr(element, "id", ""):
                self._remember(element_kind, element, message.delta.fragment_id)
        elif kind == "script_finished" and self._pending is not None and self._run is not None:
            self._run.status = message.script_finished
            self._run.latency_s = time.perf_counter() - self._run_started
            ran = set(message.metadata.run.fragment_ids)
            if message.script_finished == SUCCESS:  # widgets not drawn this run are gone
                self._forget(lambda key: key not in self._drawn)
            elif message.script_finished == FRAGMENT_SUCCESS:  # ... of the fragments that ran
                self._run.fragment_ids = sorted(ran)
                self._forget(
                    lambda key: key not in self._drawn and self.widget_fragments.get(key) in ran
                )
            if message.script_finished != FINISHED_EARLY_FOR_RERUN and not self._pending.done():
                self._pending.set_result(self._run)

    def _forget(self, gone) -> None:
        """Drop the widgets whose key ``gone(key)`` is true, as the frontend drops stale ones."""
        self.widgets = {key: value for key, value in self.widgets.items() if not gone(key)}

    def _remember(self, kind: str, element, fragment_id: str) -> None:
        """Keep a drawn widget's value as the frontend does: the server's if it set one."""
        key = _user_key(element.id)
        self._ids[key] = element.id
        self._drawn.add(key)
        self.widget_fragments[key] = fragment_id
        known = self.widgets.get(key)
        if known is not None and known.id == element.id and not getattr(element, "set_value", 0):
            return  # unchanged widget: the page keeps the value it has
        state = _widget_value(kind, element)
        if state is None:
            self.widgets.pop(key, None)
        else:
            self.widgets[key] = state

    async def rerun(
        self, *, fragment_id: str = "", trigger: str = "", auto: bool = False
    ) -> RunResult:
        """Send ``rerun_script`` with every widget's state and wait for ``script_finished``.

        Parameters
        ----------
        fragment_id : str, optional
            Rerun this fragment only, as the frontend asks when a widget inside it changed
            (default: the whole app, as a page load or a widget outside every fragment does).
        trigger : str, optional
            Widget id of a button pressed for this run only (a form's submit button sends the
            form's values with it).
        auto : bool
            A rerun the page asks for by itself (a fragment's ``run_every``).
        """
        if not self.connected:
            raise SessionError("not connected")
        message = BackMsg()
        state = message.rerun_script
        state.fragment_id = fragment_id
        state.query_string = self.query_string
        state.page_script_hash = self.page_script_hash
        state.page_name = self.page_name
        state.context_info.timezone = "UTC"
        state.context_info.locale = "en-US"
        state.context_info.url = f"{self.base_url}/{self.page_name}"
        state.is_auto_rerun = auto
        state.widget_states.widgets.extend(self.widgets.values())
        if trigger:
            state.widget_states.widgets.append(WidgetState(id=trigger, trigger_value=True))
        self.captions = []
        if not fragment_id:  # the whole page is drawn again: only what it draws stays
            self.buttons = {}
        self._pending = asyncio.get_running_loop().create_future()
        self._run = RunResult(latency_s=float("nan"), status=-1)
        self._drawn: set[str] = set()
        self._run_started = time.perf_counter()
        await self._ws.send(message.SerializeToString())
        try:
            return await asyncio.wait_for(self._pending, self.timeout_s)
        except TimeoutError as error:
            raise SessionError(f"no script_finished within {self.timeout_s} s") from error

    async def set_slider(self, key: str, value: float) -> RunResult:
        """Move the plain slider ``key`` to ``value`` and rerun, as dragging it does: the whole
        app, or the fragment the slider was drawn in."""
        widget = self.widgets.get(key)
        if widget is None or not widget.HasField("double_array_value"):
            raise SessionError(f"no plain slider with key {key!r} on the page")
        widget.double_array_value.data[:] = [value]
        return await self.rerun(fragment_id=self.widget_fragments.get(key, ""))

    def set_text(self, key: str, value: str) -> None:
        """Type ``value`` into the text input ``key`` (sent with the next rerun, as a form's
        boxes are sent with its submit button)."""
        widget = self.widgets.get(key)
        if widget is None:
            widget = self.widgets[key] = WidgetState(id=self._ids[key])
        widget.string_value = value

    async def press(self, label: str) -> RunResult:
        """Press the button labelled ``label`` (a form's submit button included) and rerun
        what it belongs to: its fragment, or the whole app."""
        if label not in self.buttons:
            raise SessionError(f"no button {label!r} on the page: {sorted(self.buttons)}")
        widget_id, fragment_id = self.buttons[label]
        return await self.rerun(fragment_id=fragment_id, trigger=widget_id)

    def slider_value(self, key: str) -> float:
        """The value the page holds for the plain slider ``key``."""
        return float(self.widgets[key].double_array_value.data[0])
