"""The lab page in Chromium: a CSV uploaded through the file picker is identified; every lab format
is read in turn on one page; 21 MB is refused; Markdown in a file is shown as text; an upload
lost when the server restarts is said.

The shared server runs app.py with the repository's ``.streamlit/config.toml``, so the upload cap
tested is the app's own.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import lab_files
import numpy as np
import serve  # deploy/serve.py, put on the path by conftest.py
from playwright.sync_api import expect

import sdofweb
from sdofweb import examples
from sdofweb.app.content import lab as content_lab

REPO = Path(__file__).resolve().parents[2]
T = np.arange(600) * 0.005  # s
X = 0.003 * np.exp(-0.6 * T) * np.cos(2 * np.pi * 4.0 * T)  # m
CSV = "time_s,displacement_mm\n" + "".join(
    f"{a:.4f},{b * 1e3:.6f}\n" for a, b in zip(T, X, strict=True)
)


def _upload_page(page, app_url):
    page.goto(f"{app_url}/identify")
    expect(page.get_by_text("Lab: identify from a free decay").first).to_be_visible(timeout=20_000)
    # The first run draws the default example's figures: over 30 s on a loaded machine.
    page.get_by_text("Upload a file", exact=True).click(timeout=90_000)
    return page.locator("[data-testid=stFileUploaderDropzoneInput]")


def test_uploaded_csv_is_identified(page, app_url, console_errors, artifacts_dir):
    picker = _upload_page(page, app_url)
    picker.set_input_files({"name": "rig.csv", "mimeType": "text/csv", "buffer": CSV.encode()})
    result = sdofweb.identify_file(CSV.encode()).result.identification  # the page's path
    fit = result.fit
    expected = content_lab.value_with_error(fit.zeta, fit.zeta_se)
    expect(page.get_by_text(expected)).to_be_visible(timeout=20_000)
    expect(page.locator("[data-testid=stPlotlyChart]").first).to_be_visible()
    page.wait_for_function(
        "document.querySelector('[data-testid=stPlotlyChart] .js-plotly-plot')?._fullData?.length"
        " === 5",
        polling=50,
        timeout=20_000,
    )
    drawn = page.evaluate(
        "Array.from(document.querySelector('[data-testid=stPlotlyChart] .js-plotly-plot')"
        "._fullData[1].y)"
    )
    np.testing.assert_allclose(drawn, result.y, rtol=1e-12)  # the window proposed
    page.screenshot(path=artifacts_dir / "lab-upload.png")
    page.get_by_text("Trust the least-squares fit").scroll_into_view_if_needed()
    page.screenshot(path=artifacts_dir / "lab-upload-results.png")
    assert console_errors == []


DATA = REPO / "tests" / "data"
T_TRACKER, X_TRACKER, Y_TRACKER = lab_files.tracker_columns()
#: Files as students bring them, every format the lab reads, in an order where each differs from
#: the one before in its format's name (so that each check waits for the new file's result):
#: (file name, bytes, MIME type, the column the page proposes). The real ones come from public
#: repositories (tests/data/README.md), the others are written in their exporters' documented
#: layouts from the real Tracker record (tests/lab_files.py).
LAB_FILES = {
    "phyphox zip": (
        "Raw Data.zip",
        examples.load_example("phone-pendulum-zip").data,
        "application/zip",
        "Acceleration x (m/s^2)",
    ),
    "PASCO two runs": ("runs.csv", examples.load_example("pasco-two-runs").data, "text/csv", None),
    "Vernier cmbl": ("pendulum.cmbl", lab_files.cmbl(T_TRACKER, X_TRACKER), "text/xml", None),
    "Tracker pendulum (real)": (
        "8047.txt",
        (DATA / "tracker_pendulum_8047.txt").read_bytes(),
        "text/plain",
        "x",
    ),
    "CASSY": ("cassy.txt", lab_files.cassy(T_TRACKER, X_TRACKER), "text/plain", None),
    "Graphical Analysis": (
        "ga.csv",
        lab_files.graphical_analysis(T_TRACKER, X_TRACKER),
        "text/csv",
        None,
    ),
    "Arduino millis": ("log.csv", lab_files.arduino_millis(T_TRACKER, X_TRACKER), "text/csv", None),
    "MATLAB mat": (
        "run.mat",
        lab_files.mat_struct(T_TRACKER, X_TRACKER),
        "application/octet-stream",
        None,
    ),
    "WAV": (
        "sound.wav",
        lab_files.wav(np.interp(np.arange(0, 140, 1 / 30), T_TRACKER, X_TRACKER), 30),
        "audio/wav",
        None,
    ),
    "Excel xlsx": (
        "book.xlsx",
        lab_files.xlsx(T_TRACKER, X_TRACKER),
        "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet",
        None,
    ),
    "LabVIEW lvm (real)": (
        "short.lvm",
        (DATA / "labview_short.lvm").read_bytes(),
        "text/plain",
        None,
    ),
}


def test_every_lab_format_is_read_in_the_browser(page, app_url, artifacts_dir):
    """Each file uploaded in turn on one Identify page, as a student trying one after another:
    the page says which format it read and shows the ζ the library's own path gives (or, for
    the LabVIEW file of 10 samples, the library's message)."""
    picker = _upload_page(page, app_url)
    seen = []
    for case, (name, data, mime, column) in LAB_FILES.items():
        # As a student would, the next file once the page has drawn this one's results.
        expect(page.get_by_test_id("stApp")).to_have_attribute(
            "data-test-script-state", "notRunning", timeout=90_000
        )
        picker.set_input_files({"name": name, "mimeType": mime, "buffer": data})
        expect(page.get_by_test_id("stFileUploaderDropzone")).to_contain_text(name, timeout=30_000)
        try:
            found = sdofweb.identify_file(data)
        except ValueError as error:  # the LabVIEW file holds 10 samples: read, then refused
            expect(page.get_by_text("Read as LabVIEW .lvm: 2 measured columns.")).to_be_visible(
                timeout=90_000
            )
            warnings = page.locator(
                "[data-testid=stAlertContentWarning] [data-testid=stMarkdownContainer]"
            )
            shown = [text.replace("\u2060", "") for text in warnings.all_inner_texts()]
            assert str(error) in shown, shown  # the page breaks lines after a colon (U+2060)
            seen.append(case)
            continue
        expect(page.get_by_text(f"Read as {found.dataset.format}", exact=False)).to_be_visible(
            timeout=90_000
        )
        fit = found.result.identification.fit
        zeta = content_lab.value_with_error(fit.zeta, fit.zeta_se)
        expect(page.get_by_text(zeta)).to_be_visible(timeout=90_000)
        if column is not None:
            assert found.channel.name == column
        expect(page.get_by_text("Proposed window: From", exact=False)).to_be_visible()
        page.screenshot(path=artifacts_dir / f"lab-file-{case.replace(' ', '-')}.png")
        seen.append(case)
    assert seen == list(LAB_FILES)


def test_files_uploaded_in_quick_succession_never_break_the_connection(page, app_url):
    """Three files in turn, a new one every 0.4 s, four rounds, as an impatient student: with
    Streamlit's default (the browser forgets a chart 2 runs after drawing it) a chart sent as a
    reference after that showed "Connection error: Cached ForwardMsg MISS" about once in 12
    uploads; the app's configuration keeps charts for 20 runs."""
    files = [
        ("a.cmbl", lab_files.cmbl(T_TRACKER, X_TRACKER)),
        ("8047.txt", (DATA / "tracker_pendulum_8047.txt").read_bytes()),
        ("c.txt", lab_files.cassy(T_TRACKER, X_TRACKER)),
    ]
    picker = _upload_page(page, app_url)
    for round_ in range(4):
        for name, data in files:
            picker.set_input_files({"name": name, "mimeType": "text/plain", "buffer": data})
            page.wait_for_timeout(400)
            assert page.get_by_text("Connection error").count() == 0, (round_, name)
    expect(page.get_by_test_id("stApp")).to_have_attribute(
        "data-test-script-state", "notRunning", timeout=90_000
    )
    expect(page.get_by_text("Read as CASSY Lab text", exact=False)).to_be_visible()
    assert page.get_by_text("Connection error").count() == 0


#: Markdown a hostile file can hold: an image fetched from a host of its choice, a link.
IMAGE = "![x](http://127.0.0.1:8699/hdr.png)"
LINK = "[click me](http://127.0.0.1:8699/link)"


def test_markdown_in_a_file_is_shown_as_text(page, app_url, artifacts_dir):
    # Issue 17: a header ![x](...) made the browser fetch that image; [click me](...) was a link.
    requested = []
    page.on("request", lambda request: requested.append(request.url))
    picker = _upload_page(page, app_url)
    name = f"{IMAGE} {LINK} *bold* $x^2$ :red[red] <b>html</b> :smile: www.example.org a@b.org"
    valid = CSV.replace("displacement_mm", name, 1)
    picker.set_input_files(
        {"name": "hostile.csv", "mimeType": "text/csv", "buffer": valid.encode()}
    )
    expect(page.locator("[data-testid=stPlotlyChart]").first).to_be_visible(timeout=20_000)
    page.get_by_text("Measured column").first.wait_for(state="attached")  # in a folded box
    lines = valid.splitlines()
    lines[5] = lines[5].split(",")[0] + f",{IMAGE}"
    bad = "\n".join(lines) + "\n"
    picker.set_input_files({"name": f"{IMAGE}.csv", "mimeType": "text/csv", "buffer": bad.encode()})
    try:
        sdofweb.identify_file(bad.encode())
    except ValueError as error:
        message = str(error)
    warning = page.locator("[data-testid=stAlertContentWarning] [data-testid=stMarkdownContainer]")
    expect(warning).to_contain_text("is not a number", timeout=20_000)
    # The page shows the message as it is, with invisible word joiners (U+2060) after ":" etc.
    assert warning.inner_text().replace("\u2060", "") == message
    assert IMAGE in message and LINK in message
    main = page.locator("[data-testid=stMain]")
    assert main.locator("img[src*='8699']").count() == 0
    assert main.locator("a[href*='8699'], a[href*='example'], a[href^='mailto']").count() == 0
    assert main.locator("b", has_text="html").count() == 0
    assert [url for url in requested if ":8699" in url] == []
    page.screenshot(path=artifacts_dir / "lab-hostile-markdown.png")


def test_over_the_upload_cap_is_refused_in_the_browser(page, app_url, tmp_path):
    picker = _upload_page(page, app_url)
    huge = tmp_path / "huge.csv"  # a file on the browser's side, 21 MB
    huge.write_bytes(b"0.001,0.5\n" * 2_100_000)
    picker.set_input_files(huge)
    expect(page.get_by_text("20", exact=False).filter(has_text="MB or smaller")).to_be_visible(
        timeout=20_000
    )
    expect(page.locator("[data-testid=stPlotlyChart]")).to_have_count(0)


def _server(port: int) -> subprocess.Popen:
    """app.py on ``port``, as the shared fixture starts it."""
    command = [sys.executable, "-m", "streamlit", "run", "app.py", "--server.port", str(port)]
    process = subprocess.Popen(
        [*command, "--server.address", "127.0.0.1", "--server.headless", "true"],
        cwd=REPO,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    serve.wait_healthy(f"http://127.0.0.1:{port}", process, timeout_s=30)
    return process


def test_an_upload_lost_in_a_restart_is_said(page, artifacts_dir):
    # Issue 17: after the process restarted, the page silently fell back to "choose a file"
    # while the picker still listed the file, which the new process never had.
    port = serve.free_port()
    server = _server(port)
    try:
        picker = _upload_page(page, f"http://127.0.0.1:{port}")
        picker.set_input_files({"name": "rig.csv", "mimeType": "text/csv", "buffer": CSV.encode()})
        expect(page.locator("[data-testid=stPlotlyChart]").first).to_be_visible(timeout=20_000)
        serve.stop_processes(server)
        server = _server(port)
        # The page reconnects by itself; the next rerun (here a click) asks for the file.
        page.get_by_text("zero", exact=True).click()
        lost = page.get_by_text("is no longer on the server")
        expect(lost).to_be_visible(timeout=30_000)
        page.screenshot(path=artifacts_dir / "lab-upload-lost.png")
        assert "Choose it again" in lost.inner_text()
        expect(page.locator("[data-testid=stPlotlyChart]")).to_have_count(0)
        picker.set_input_files({"name": "rig.csv", "mimeType": "text/csv", "buffer": CSV.encode()})
        expect(page.locator("[data-testid=stPlotlyChart]").first).to_be_visible(timeout=20_000)
        expect(lost).to_have_count(0)
    finally:
        serve.stop_processes(server)
