"""What a sidebar slider move sends, over Streamlit's own websocket to a real server: the keyed
fragments a move reruns carry everything it changes (here the damping in the other form, which
moves with m and k as well as with c)."""

from __future__ import annotations

import asyncio
import math
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path[:0] = [str(REPO / "bench"), str(REPO / "deploy")]

import slider_move  # noqa: E402  (bench/slider_move.py: a server with the production flags)


class _Session(slider_move.Session):
    """A session that keeps the text of every caption and markdown element it is sent."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.texts: list[str] = []

    def _handle(self, message) -> None:
        if message.WhichOneof("type") == "delta" and message.delta.HasField("new_element"):
            element = message.delta.new_element
            if element.WhichOneof("type") == "markdown":
                self.texts.append(element.markdown.body)
        super()._handle(message)


@pytest.fixture(scope="module")
def server():
    running = slider_move.Server(REPO)
    yield running
    running.stop()


def _zeta_shown(texts: list[str]) -> str:
    return next(text for text in texts if text.startswith("ζ = ")).split(",")[0]


@pytest.mark.parametrize("name", ["k", "m", "c"])
def test_a_move_of_m_k_or_c_sends_the_new_damping_ratio(server, name):
    async def move() -> tuple[str, str, str]:
        session = _Session(server.url, timeout_s=60.0)
        session.page_name = ""
        await session.open()
        await session.rerun()
        before = _zeta_shown(session.texts)
        session.texts.clear()
        result = await session.move(name, 1)
        assert result.ok, result.exceptions
        label = session.widgets[name].string_array_value.data[0]
        await session.close()
        return before, label, _zeta_shown(session.texts)

    before, label, after = asyncio.run(move())
    # the default system m = 2 kg, c = 1 N·s/m, k = 8 N/m: ζ = c / (2 √(k m)) = 1/8
    assert before == "ζ = 0.125"
    values = {"m": 2.0, "c": 1.0, "k": 8.0, name: float(label)}
    zeta = values["c"] / (2.0 * math.sqrt(values["k"] * values["m"]))
    assert after == f"ζ = {zeta:.4g}", (name, label)
