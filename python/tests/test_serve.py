"""`polygrasp serve`: its API answers as the command line does, refuses what it must, survives
what it should, and its page, driven in Debian's Chromium by Playwright, shows the answers where
the library puts them."""
import json
import math
import os
import shutil
import signal
import socket
import statistics
import subprocess
import threading
import time
import urllib.error
import urllib.request

import pytest

from conftest import GRASPS, ROOT, cli_binary, load

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


class Server:
    """A `polygrasp serve` process on a free port."""

    def __init__(self, *args):
        self.process = subprocess.Popen([cli_binary(), "serve", "--port", "0", *args],
                                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.process.stdout.readline()
        assert line.startswith("polygrasp: serving http://127.0.0.1:"), line + self.process.stderr.read()
        self.url = line.split()[2]
        self.port = int(self.url.rsplit(":", 1)[1].strip("/"))

    def post(self, verb, body, query="", headers=None):
        """(status, headers, parsed JSON or text) of POST /api/VERB?QUERY."""
        data = body if isinstance(body, bytes) else json.dumps(body).encode()
        req = urllib.request.Request(f"{self.url}api/{verb}{'?' + query if query else ''}", data=data,
                                     headers={"content-type": "application/json", **(headers or {})}, method="POST")
        try:
            with urllib.request.urlopen(req, timeout=60) as r:
                status, head, raw = r.status, dict(r.headers), r.read()
        except urllib.error.HTTPError as e:
            status, head, raw = e.code, dict(e.headers), e.read()
        kind = head.get("content-type", "")
        return status, head, json.loads(raw) if "json" in kind else raw

    def stop(self, sig=signal.SIGINT):
        self.process.send_signal(sig)
        code = self.process.wait(timeout=20)
        return code, self.process.stderr.read()


@pytest.fixture(scope="module")
def server():
    s = Server(os.path.join(GRASPS, "triangle-midpoints.json"))
    yield s
    s.stop()


def cli_json(cli, verb, path, *flags):
    code, out, err = cli(verb, path, "--json", *flags)
    return code, out


@pytest.mark.parametrize("verb,flags", [
    ("check", ["--critical-mu", "--explain"]),
    ("slide", ["--finger", "2", "--model", "frictional"]),
    ("forces", ["--wrench", "0,-1,0"]),
    ("map", ["--resolution", "30"]),
    ("regions", ["--top", "2"]),
    ("plan", ["--to", "0:0.5,4:0.5,3:0.3"]),
    ("sample", ["-n", "20", "--seed", "4"]),
    ("best", ["--gap", "0.01"]),
])
def test_the_api_answers_what_the_command_line_prints(server, cli, verb, flags):
    path = os.path.join(GRASPS, "hexagon-antipodal.json")
    code, want = cli_json(cli, verb, path, *flags)
    query = []
    i = 0
    while i < len(flags):
        key = flags[i].lstrip("-")
        if i + 1 < len(flags) and not flags[i + 1].startswith("--"):
            query.append(f"{key}={urllib.request.quote(flags[i + 1])}")
            i += 2
        else:
            query.append(key)
            i += 1
    status, head, got = server.post(verb, load(path), "&".join(query))
    assert status == 200, got
    assert int(head["x-polygrasp-exit"]) == code
    if verb in ("regions", "best"):
        # The server searches for at most 20 s: the same answer, as the search is complete.
        assert got["complete"] and want["complete"]
    # The file's name where the command line names the scene by its file: the request's.
    assert got == want


def test_errors_are_the_command_lines_line_with_400(server, cli):
    path = os.path.join(GRASPS, "hexagon-antipodal.json")
    p = subprocess.run([cli_binary(), "slide", path, "--finger", "9"], capture_output=True, text=True)
    status, _, got = server.post("slide", load(path), "finger=9")
    assert status == 400 and got["error"] == p.stderr.strip().removeprefix("polygrasp: ")
    # A malformed body is named as the request, as a file is on the command line.
    status, _, got = server.post("check", b'{"vertices": [[0, 0], [1, 0]')
    assert status == 400 and got["error"].startswith("request: ")
    assert server.post("batch", load(path))[0] == 404
    status, _, got = server.post("check", load(path), "task=/etc/passwd")
    assert status == 400 and "reads and writes no file" in got["error"]
    status, _, got = server.post("draw", load(path), "output=/tmp/x.svg")
    assert status == 400
    status, _, got = server.post("sample", load(path), "n=1000000")
    assert status == 422 and "at most 100000" in got["error"]


def test_the_figure_is_the_bytes_draw_writes(server, tmp_path):
    path = os.path.join(GRASPS, "hexagon-antipodal.json")
    svg = subprocess.run([cli_binary(), "draw", path], capture_output=True, check=True).stdout
    status, head, got = server.post("draw", load(path))
    assert status == 200 and head["content-type"] == "image/svg+xml" and got == svg
    png = tmp_path / "x.png"
    subprocess.run([cli_binary(), "draw", path, "-o", str(png)], capture_output=True, check=True)
    status, head, got = server.post("draw", load(path), "format=png")
    assert head["content-type"] == "image/png" and got == png.read_bytes()


def raw(server, request: bytes, timeout=10.0) -> bytes:
    """The bytes the server sends back for a hand-made request."""
    with socket.create_connection(("127.0.0.1", server.port), timeout=timeout) as s:
        s.sendall(request)
        out = b""
        while True:
            chunk = s.recv(65536)
            if not chunk:
                return out
            out += chunk


def test_other_hosts_and_origins_huge_and_slow_requests_are_refused_or_served(server):
    scene = json.dumps(load(os.path.join(GRASPS, "hexagon-antipodal.json"))).encode()
    host = f"127.0.0.1:{server.port}"

    def request(headers, body=scene):
        lines = [b"POST /api/check HTTP/1.1", b"Content-Type: application/json",
                 f"Content-Length: {len(body)}".encode(), *headers, b"Connection: close", b"", b""]
        return raw(server, b"\r\n".join(lines) + body)

    assert request([f"Host: {host}".encode()]).startswith(b"HTTP/1.1 200")
    # DNS rebinding: a name that resolves here is not this server's.
    assert request([b"Host: attacker.example:80"]).startswith(b"HTTP/1.1 403")
    assert request([f"Host: {host}".encode(), b"Origin: http://attacker.example"]).startswith(b"HTTP/1.1 403")
    assert request([f"Host: {host}".encode(), f"Origin: http://{host}".encode()]).startswith(b"HTTP/1.1 200")
    # Over 16 MiB: refused by its length, before the body is sent.
    head = (f"POST /api/check HTTP/1.1\r\nHost: {host}\r\nContent-Length: {17 * 2**20}\r\n"
            "Connection: close\r\n\r\n").encode()
    assert raw(server, head).startswith(b"HTTP/1.1 413")
    # Garbage, and a client that stops half-way: answered or dropped, the server lives on.
    assert raw(server, b"\x00\xff not http at all\r\n\r\n").startswith((b"", b"HTTP/1.1 400"))
    with socket.create_connection(("127.0.0.1", server.port)) as slow:
        slow.sendall(f"POST /api/check HTTP/1.1\r\nHost: {host}\r\nContent-Length: 100\r\n\r\n{{".encode())
        # Many clients at once while it waits: every one answered.
        answers = []

        def one():
            answers.append(server.post("check", load(os.path.join(GRASPS, "hexagon-antipodal.json")))[0])

        threads = [threading.Thread(target=one) for _ in range(64)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        assert answers == [200] * 64
    assert server.process.poll() is None


def test_sigterm_ends_it_cleanly():
    s = Server()
    assert s.post("check", load(os.path.join(GRASPS, "hexagon-three.json")))[0] == 200
    code, err = s.stop(signal.SIGTERM)
    assert code == 0 and "polygrasp: stopped" in err


def test_a_host_other_than_loopback_is_warned_of():
    p = subprocess.Popen([cli_binary(), "serve", "--port", "0", "--host", "0.0.0.0"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = p.stdout.readline()
        assert line.startswith("polygrasp: serving http://0.0.0.0:")
        port = int(line.split()[2].rsplit(":", 1)[1].strip("/"))
        scene = json.dumps(load(os.path.join(GRASPS, "hexagon-three.json"))).encode()
        # Open to the network: reached by an address, yes; by a DNS name of someone else's, no.
        for host, status in ((f"127.0.0.1:{port}", b"200"), (f"10.1.2.3:{port}", b"200"),
                             (f"attacker.example:{port}", b"403")):
            with socket.create_connection(("127.0.0.1", port), timeout=10) as c:
                c.sendall(f"POST /api/check HTTP/1.1\r\nHost: {host}\r\nContent-Length: {len(scene)}\r\n"
                          "Connection: close\r\n\r\n".encode() + scene)
                assert c.recv(12) == b"HTTP/1.1 " + status, host
    finally:
        p.send_signal(signal.SIGINT)
        p.wait(timeout=20)
    assert "warning: --host 0.0.0.0: the explorer and its API are open" in p.stderr.read()


# ---- the page, in a real browser -------------------------------------------------------------

try:
    import playwright.sync_api as playwright
except ImportError:  # pragma: no cover - test.sh installs it
    playwright = None
# CI sets POLYGRASP_REQUIRE_BROWSER: there a missing browser fails the tests instead of skipping
# them.
if os.environ.get("POLYGRASP_REQUIRE_BROWSER") and (CHROMIUM is None or playwright is None):
    raise RuntimeError("the browser tests need chromium (apt-get install -y chromium) and playwright")
needs_browser = pytest.mark.skipif(CHROMIUM is None or playwright is None,
                                   reason="Debian's chromium (apt-get install -y chromium) or playwright is missing")


@pytest.fixture(scope="module")
def browser():
    with playwright.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        yield b
        b.close()


def open_page(browser, url):
    page = browser.new_page(viewport={"width": 1400, "height": 900}, accept_downloads=True)
    page.goto(url)
    page.wait_for_function("window.polygrasp && window.polygrasp.ready && window.polygrasp.updates > 0")
    page.evaluate("window.polygrasp.idle()")
    return page


def pick(page, asset):
    """Chooses a shipped asset from the page's list, and waits for its answers."""
    page.select_option("[data-testid=asset]", asset)
    page.wait_for_function(f"window.polygrasp.state.asset === {json.dumps(asset)}")
    page.evaluate("window.polygrasp.idle()")


def screen(page, x, y):
    return page.evaluate(f"window.polygrasp.toScreen({x}, {y})")


@needs_browser
def test_dragging_finger_1_flips_the_verdict_at_the_ends_of_its_slide_interval(server, browser):
    scene = load(os.path.join(GRASPS, "triangle-midpoints.json"))
    # Where finger 1 (frictional) may be, the others held: the library's exact interval.
    status, _, slide = server.post("slide", scene, "finger=1&model=frictional")
    (lo, hi), = slide["intervals"]
    assert 0 < lo < hi < 1
    page = open_page(browser, server.url)
    a, b = (screen(page, *scene["vertices"][k]) for k in (0, 1))
    length = math.hypot(b[0] - a[0], b[1] - a[1])
    assert length > 300
    start = screen(page, 0.5, 0.0)
    page.mouse.move(*start)
    page.mouse.down()
    seen = []
    # From s 0.3 to 0.7, a pixel at a time along the edge.
    for k in range(int(0.3 * length), int(0.7 * length) + 1):
        t = k / length
        page.mouse.move(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
        page.evaluate("window.polygrasp.idle()")
        s = page.evaluate("window.polygrasp.state.contacts[0].s")
        seen.append((s, page.inner_text("[data-testid=verdict]")))
    page.mouse.up()
    flips = [(seen[i][0], seen[i + 1][0]) for i in range(len(seen) - 1) if seen[i][1] != seen[i + 1][1]]
    assert len(flips) == 2, flips
    for (before, after), end in zip(flips, (lo, hi)):
        # The verdict changes between two pixels that straddle the interval's end.
        assert before <= end <= after or after <= end <= before
        assert abs(after - before) * length <= 1.0 + 1e-6
    assert seen[0][1] == "no closure" and seen[len(seen) // 2][1] == "closure"
    page.close()


@needs_browser
def test_the_mu_slider_crosses_the_critical_friction(server, browser):
    scene = load(os.path.join(GRASPS, "wedge-20-fnn.json"))
    critical = server.post("check", scene, "critical-mu")[2]["critical_mu"]
    page = open_page(browser, server.url)
    pick(page, "grasps/wedge-20-fnn.json")
    below, above = math.floor(critical / 0.005) * 0.005, math.ceil(critical / 0.005) * 0.005
    for mu, verdict in ((below, "no closure"), (above, "closure")):
        page.evaluate("""(mu) => {
            const slider = document.querySelector("[data-testid=mu]");
            slider.value = mu;
            slider.dispatchEvent(new Event("input", {bubbles: true}));
        }""", f"{mu:.3f}")
        page.evaluate("window.polygrasp.idle()")
        assert page.inner_text("[data-testid=verdict]") == verdict, mu
    assert abs(float(page.inner_text("[data-testid=critical]")) - critical) < 1e-6
    page.close()


def thousand_gon():
    """A wavy 1,000-edge outline with three frictional fingers."""
    n = 1000
    vertices = [[(1 + 0.05 * math.sin(7 * 2 * math.pi * k / n)) * math.cos(2 * math.pi * k / n),
                 (1 + 0.05 * math.sin(7 * 2 * math.pi * k / n)) * math.sin(2 * math.pi * k / n)] for k in range(n)]
    return {"name": "wavy 1000-gon", "vertices": vertices, "mu": 0.5,
            "contacts": [{"edge": 0, "s": 0.5}, {"edge": 333, "s": 0.5}, {"edge": 666, "s": 0.5}]}


@needs_browser
def test_a_dropped_file_loads_the_url_restores_the_view_and_the_export_is_draws(server, browser, tmp_path):
    page = open_page(browser, server.url)
    part = thousand_gon()
    # Dropped on the page, as a user drags it from a file manager.
    page.evaluate("""(text) => {
        const data = new DataTransfer();
        data.items.add(new File([text], "wavy.json", {type: "application/json"}));
        document.dispatchEvent(new DragEvent("drop", {dataTransfer: data, bubbles: true, cancelable: true}));
    }""", json.dumps(part))
    page.wait_for_function("window.polygrasp.state.part.vertices.length === 1000")
    page.evaluate("window.polygrasp.idle()")
    assert page.inner_text("[data-testid=verdict]") == "closure"
    want = server.post("check", part)[2]
    assert page.inner_text("[data-testid=epsilon]") == f"{want['epsilon']:.6f}"
    # Dragging on the 1,000-edge part: each update (the requests, their answers, the redraw)
    # timed in the page; reported, not asserted (the machine is shared).
    before = len(page.evaluate("window.polygrasp.timings"))
    p0 = screen(page, *part["vertices"][0])
    page.mouse.move(*screen(page, *[(part["vertices"][0][k] + part["vertices"][1][k]) / 2 for k in (0, 1)]))
    page.mouse.down()
    for k in range(60):
        angle = 2 * math.pi * (k + 1) / 600
        page.mouse.move(*screen(page, math.cos(angle), math.sin(angle)))
        page.evaluate("window.polygrasp.idle()")
    page.mouse.up()
    timings = page.evaluate("window.polygrasp.timings")[before:]
    assert len(timings) >= 30 and p0
    report = {"part_edges": 1000, "updates": len(timings), "median_ms": statistics.median(timings),
              "p90_ms": sorted(timings)[int(0.9 * len(timings))]}
    out = os.path.join(ROOT, "target", "serve-drag.json")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w") as f:
        json.dump(report, f)
    print("drag updates on a 1,000-edge part:", report)
    # The view in the URL (written 0.3 s after the last change): a fresh page on it shows the
    # same fingers and verdict.
    page.wait_for_timeout(600)
    url = page.url
    assert "#v=" in url
    state = page.evaluate("JSON.stringify(window.polygrasp.state.contacts)")
    verdict = page.inner_text("[data-testid=verdict]")
    again = open_page(browser, url)
    assert again.evaluate("JSON.stringify(window.polygrasp.state.contacts)") == state
    assert again.inner_text("[data-testid=verdict]") == verdict
    # The exported figure is the bytes `polygrasp draw` writes for the exported scene.
    with again.expect_download() as d:
        again.click("[data-testid=export-json]")
    scene_file = tmp_path / "scene.json"
    d.value.save_as(scene_file)
    with again.expect_download() as d:
        again.click("[data-testid=export-svg]")
    svg_file = tmp_path / "grasp.svg"
    d.value.save_as(svg_file)
    drawn = subprocess.run([cli_binary(), "draw", str(scene_file)], capture_output=True, check=True).stdout
    assert svg_file.read_bytes() == drawn
    again.close()
    page.close()


@needs_browser
def test_the_buttons_place_the_best_grasp_draw_samples_regions_and_play_a_plan(server, browser, tmp_path):
    page = open_page(browser, server.url)
    pick(page, "grasps/hexagon-antipodal.json")
    scene = load(os.path.join(GRASPS, "hexagon-antipodal.json"))
    page.click("[data-testid=goal]")
    page.click("[data-testid=best]")
    page.wait_for_function("document.querySelector('[data-testid=found]').textContent.startsWith('best')")
    page.evaluate("window.polygrasp.idle()")
    best = server.post("best", {**scene, "contacts": []}, "models=FFF")[2]
    got = page.evaluate("window.polygrasp.state.contacts.map(c => [c.edge, c.s])")
    assert got == [[c["edge"], c["s"]] for c in best["contacts"]]
    page.click("[data-testid=sample]")
    page.wait_for_function("document.querySelectorAll('circle.sample').length === 1200")
    page.click("[data-testid=regions]")
    page.wait_for_function("document.querySelectorAll('line.region').length === 3")
    page.click("[data-testid=plan]")
    page.wait_for_function("document.querySelectorAll('[data-testid=steps] li').length > 0")
    page.click("[data-testid=map-go]")
    page.wait_for_function("document.querySelector('[data-testid=map-note]').textContent.includes('closure on')")
    page.click("[data-testid=export-python]")
    assert "polygrasp.check(scene, critical_mu=True)" in page.inner_text("[data-testid=snippet]")
    page.screenshot(path=str(tmp_path / "explorer.png"))
    page.close()


def test_import_reads_the_body_as_the_command_line_reads_the_file(server):
    png = os.path.join(ROOT, "assets", "parts", "spanner.png")
    want = subprocess.run([cli_binary(), "import", png, "--scale", "0.5", "--mu", "0.4"],
                          capture_output=True, check=True, text=True).stdout
    with open(png, "rb") as f:
        status, _, got = server.post("import", f.read(), "format=png&name=spanner&scale=0.5&mu=0.4")
    assert status == 200 and got == json.loads(want)
    status, _, got = server.post("import", b"POLYGON((0 0, 1 0, 0 1, 0 0))")
    assert status == 400 and got["error"].startswith("format: import needs")
    status, _, got = server.post("import", b"not a polygon", "format=wkt")
    assert status == 400 and got["error"].startswith("request.wkt: ")


@needs_browser
def test_an_image_chosen_on_the_page_is_imported(server, browser):
    page = open_page(browser, server.url)
    page.set_input_files("[data-testid=file]", os.path.join(ROOT, "assets", "parts", "spanner.png"))
    page.wait_for_function("window.polygrasp.state.part.name === 'spanner'")
    page.evaluate("window.polygrasp.idle()")
    with open(os.path.join(ROOT, "assets", "parts", "spanner.png"), "rb") as f:
        part = server.post("import", f.read(), "format=png&name=spanner")[2]
    assert page.evaluate("window.polygrasp.state.part.vertices") == part["vertices"]
    assert page.inner_text("[data-testid=verdict]") in ("closure", "no closure")
    page.close()
