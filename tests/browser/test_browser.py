"""The built book as a reader's browser shows it: headless Chromium on ``_build/html``, offline (``make test-browser``,
part of ``make test``).

Needs Debian's ``chromium`` and ``chromium-driver`` (``.ci/run`` installs them; the paths are given to selenium, so
nothing is downloaded). Without them the tests skip with a message, unless ``REQUIRE_BROWSER=1`` (set by ``.ci/run``),
which makes a missing browser a failure. The book must be built first (``make book`` or ``make test-book``).

The browser resolves no host but 127.0.0.1 (``--host-resolver-rules``), so a page that needed the network would show
it. On every page: no raw TeX in the rendered text, every image loaded, no console error, no request to another host,
nothing wider than the page at 1280 px, and at a phone's 412 px no horizontal scrolling of the page (equations
may scroll inside their own box there); across the book, no broken internal link, and every cited label of the
paper followed by its printed number. On every explorer: the first
drawing equals the library's numbers, and moving each slider changes what is drawn.
"""

from __future__ import annotations

import functools
import http.server
import json
import os
import re
import shutil
import threading
import time
from pathlib import Path
from urllib.parse import unquote, urljoin, urlparse

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
import sys  # noqa: E402

sys.path.insert(0, str(ROOT / "tests"))
import slider_units  # noqa: E402 (tests/slider_units.py: the sliders' units as their labels state them)

from cartilage.site.figures import MIN_PHONE_TEXT_PX, MIN_TEXT_PX  # noqa: E402 (the least text in the column, on a phone)

# BOOK_HTML: another built book (a copy with freshly rendered explorers, say); by default the one of make book
BUILD = Path(os.environ.get("BOOK_HTML", ROOT / "_build" / "html"))
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
CHROMEDRIVER = os.environ.get("CHROMEDRIVER", "/usr/bin/chromedriver")
WIDTH = 1280
PHONE = 412

pytestmark = pytest.mark.browser


def _missing() -> str | None:
    try:
        import selenium  # noqa: F401
    except ImportError:
        return "selenium is not installed (it is in requirements.txt: make the .venv)"
    for path, package in ((CHROMIUM, "chromium"), (CHROMEDRIVER, "chromium-driver")):
        if not shutil.which(path):
            return f"{path} not found: install Debian's {package} (apt-get install chromium chromium-driver)"
    return None


def _pages() -> list[str]:
    if not BUILD.is_dir():
        return []
    skip = {"_static", "_sources", "_images"}
    return sorted(p.relative_to(BUILD).as_posix() for p in BUILD.rglob("*.html") if not skip & set(p.parts))


@pytest.fixture(scope="session")
def site():
    reason = _missing()
    if reason:
        if os.environ.get("REQUIRE_BROWSER") == "1":
            pytest.fail(f"REQUIRE_BROWSER=1 but {reason}")
        pytest.skip(f"browser tests skipped: {reason}")
    if not (BUILD / "index.html").is_file():
        pytest.fail(f"no built book in {BUILD}: run `make book` (or `make test-book`) first")

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(BUILD)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{server.server_address[1]}/"
    server.shutdown()


@pytest.fixture(scope="session")
def browser(site, tmp_path_factory):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                     f"--window-size={WIDTH},1000", "--hide-scrollbars", "--no-first-run",
                     "--disable-background-networking", "--disable-component-update", "--disable-sync",
                     "--disable-default-apps", "--disable-features=Translate,OptimizationHints,MediaRouter",
                     # offline: no host resolves except the book's server
                     "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1",
                     f"--user-data-dir={tmp_path_factory.mktemp('chromium')}"):
        options.add_argument(argument)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    driver.set_script_timeout(30)
    yield driver
    driver.quit()


def _frames(driver, n: int = 2) -> None:
    """Wait until the browser has drawn n more frames (a new layout, Bokeh's redraw on the next frame)."""
    driver.execute_async_script(
        "const done = arguments[arguments.length - 1]; let n = arguments[0];"
        "const step = () => (--n > 0 ? requestAnimationFrame(step) : done(1)); requestAnimationFrame(step);", n)


def _open(driver, url):
    """Load a page, wait for it and for MathJax; return its console messages and requested URLs."""
    driver.get_log("browser")
    driver.get_log("performance")
    driver.get(url)
    for _ in range(200):
        if driver.execute_script("return document.readyState") == "complete":
            break
        time.sleep(0.05)
    state = driver.execute_async_script(
        "const done = arguments[arguments.length - 1];"
        "if (window.MathJax && MathJax.startup && MathJax.startup.promise) {"
        "  MathJax.startup.promise.then(() => done('typeset'), e => done('MathJax failed: ' + e)); }"
        "else { done('no MathJax'); }")
    assert state in ("typeset", "no MathJax"), state
    _typeset_all(driver)
    _frames(driver, 3)
    console = driver.get_log("browser")
    requests = []
    for entry in driver.get_log("performance"):
        message = json.loads(entry["message"])["message"]
        if message["method"] == "Network.requestWillBeSent":
            requests.append(message["params"]["request"]["url"])
    return console, requests


def _typeset_all(driver, timeout: float = 120.0) -> None:
    """Open every dropdown (a reader who opens an answer sees its equations), then scroll until MathJax has typeset
    every equation of the page, then back to the top. MathJax typesets lazily (``ui/lazy`` in _config.yml): an
    equation that has not been in view is an empty ``mjx-container`` holding an ``mjx-lazy`` marker, and measuring it
    measures nothing. Each visible marker is scrolled into view in turn until none is left; markers that no scrolling
    shows (inside content hidden otherwise) are typeset by MathJax's ``lazyTypesetAll``; a page that keeps one for
    ``timeout`` seconds fails."""
    driver.execute_script("document.querySelectorAll('details').forEach(d => { d.open = true; });")
    end = time.monotonic() + timeout
    while True:
        left = driver.execute_script(
            "const all = [...document.querySelectorAll('mjx-lazy')];"
            "const shown = all.find(m => m.closest('mjx-container').getClientRects().length > 0);"
            "if (shown) shown.scrollIntoView({block: 'center'});"
            "else if (all.length) MathJax.startup.document.lazyTypesetAll();"
            "return all.length;")
        if not left:
            break
        assert time.monotonic() < end, f"{left} equations still not typeset after {timeout:g} s"
        _frames(driver, 2)
    driver.execute_script("window.scrollTo(0, 0);")


_TEXT = """
const skip = new Set(["PRE", "CODE", "SCRIPT", "STYLE", "TEXTAREA", "MJX-CONTAINER", "NOSCRIPT"]);
const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT, {acceptNode(node) {
  for (let e = node.parentElement; e; e = e.parentElement) { if (skip.has(e.tagName)) return NodeFilter.FILTER_REJECT; }
  return NodeFilter.FILTER_ACCEPT; }});
const parts = []; while (walker.nextNode()) parts.push(walker.currentNode.textContent);
return parts.join(" ");
"""

_OVERFLOW = """
const width = window.innerWidth, out = [];
if (document.documentElement.scrollWidth > width) out.push("page scrollWidth " + document.documentElement.scrollWidth);
const article = document.querySelector("article.bd-article") || document.querySelector("main");
if (article) {
  const right = article.getBoundingClientRect().right + 1;
  const boxed = "div.table-box, .pst-scrollable-table-container";  // a table scrolls inside its box: measure the box
  for (const el of article.querySelectorAll(`img, mjx-container, table, .static-explorer, div.math, ${boxed}`)) {
    if (el.tagName === "TABLE" && el.parentElement.closest(boxed)) continue;
    const box = el.getBoundingClientRect();
    if (box.width > 0 && box.right > right) out.push(el.tagName + " ends at " + Math.round(box.right) + " > " + right);
  }
  for (const el of article.querySelectorAll("div.math, mjx-container[display='true'], .cell_output img, "
                                            + "div.cell_input pre, div.cell_output pre")) {
    if (el.scrollWidth > el.clientWidth + 1) {
      out.push(el.tagName + " scrolls: " + el.scrollWidth + " > " + el.clientWidth); }
  }
}
return out;
"""


#: every chapter figure (cartilage.site.figures.BookFigure: a <picture> whose images carry the height of their
#: smallest text in their own pixels) as shown: its label, whether the narrow variant is shown, the text in CSS px
_FIGURE_TEXT = """
return [...document.querySelectorAll("article .cell_output img")].filter(i => i.getClientRects().length).map(img => {
  const picture = img.closest("picture.book-figure"), source = picture && picture.querySelector("source");
  const narrow = Boolean(source) && img.currentSrc === source.srcset;
  const own = picture ? parseFloat(narrow ? img.dataset.textPxNarrow : img.dataset.textPx) : NaN;
  const label = (img.closest("figure") || {}).id || img.closest(".cell").id || "?";
  return [label, narrow, own * img.getBoundingClientRect().width / img.naturalWidth];
});
"""


def _assert_readable(shown, least: float, page: str, width: int) -> None:
    """Every figure's smallest text, as shown, at least ``least`` CSS px (a figure without its text height, not a
    BookFigure, fails: nobody measured it)."""
    small = [(label, narrow, round(px, 1)) for label, narrow, px in shown if not px >= least]
    assert not small, f"{page} at {width} px: figure text below {least:g} px (label, narrow variant, px): {small}"


@pytest.mark.parametrize("page", _pages() or ["index.html"])
def test_page(browser, site, page):
    console, requests = _open(browser, urljoin(site, page))
    text = browser.execute_script(_TEXT)
    for marker in ("$$", "\\(", "\\[", "\\begin{"):
        assert marker not in text, f"raw TeX {marker!r} on {page}: ...{text[max(0, text.find(marker) - 80):][:200]}..."
    # a lone $ or a TeX control word (\\cos, \\frac) in the rendered text outside code and equations: math that MyST
    # did not read as math (a source line beginning with "+ " becomes a list item and splits $...$ in two)
    for match in re.finditer(r"\$|\\[A-Za-z]{2,}", text):
        raise AssertionError(f"raw TeX {match.group()!r} on {page}: ...{text[max(0, match.start() - 80):][:200]}...")
    # text inside typeset equations (MathJax's assistive MathML) with a backslash: TeX that MathJax did not read,
    # such as \_ inside \texttt
    leaked = browser.execute_script(
        "return [...document.querySelectorAll('mjx-assistive-mml mtext, mjx-assistive-mml mi')]"
        ".map(e => e.textContent).filter(t => t.includes('\\\\'));")
    assert not leaked, f"raw TeX inside equations on {page}: {leaked[:5]}"
    broken = browser.execute_script(
        "return [...document.images].filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src);")
    assert not broken, f"images not loaded on {page}: {broken}"
    errors = [e["message"] for e in console if e["level"] == "SEVERE"]
    assert not errors, f"console errors on {page}: {errors}"
    foreign = [u for u in requests if urlparse(u).scheme in ("http", "https", "ws", "wss")
               and urlparse(u).hostname != "127.0.0.1"]
    assert not foreign, f"{page} requests other hosts: {foreign}"
    figures_shown = browser.execute_script(_FIGURE_TEXT)
    overflow = browser.execute_script(_OVERFLOW)
    assert not overflow, f"{page} is wider than its column at {WIDTH} px: {overflow[:5]}"
    # the same page at a phone's width (emulated: a desktop window cannot be narrower than 500 px): the page does
    # not scroll sideways and no table or figure is wider than the screen; code and displayed equations may scroll
    # inside their own box there
    browser.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                            {"width": PHONE, "height": 900, "deviceScaleFactor": 1, "mobile": True})
    try:
        _frames(browser)  # the new layout
        width, wide = browser.execute_script(
            "const W = window.innerWidth, boxed = 'div.table-box, .pst-scrollable-table-container';"
            "return [[document.documentElement.scrollWidth, W], "
            "[...document.querySelectorAll(`article table, article img, article ${boxed}`)]"
            ".filter(e => !(e.tagName === 'TABLE' && e.parentElement.closest(boxed)))"
            ".filter(e => e.getBoundingClientRect().right > W + 1)"
            ".map(e => e.tagName + ' ' + Math.round(e.getBoundingClientRect().right))];")
        # tables keep their rows (a row is a row, not a stack of cards) and a caption is as wide as the column
        tables = browser.execute_script(
            "return [[...document.querySelectorAll('article table tr')]"
            "  .filter(r => getComputedStyle(r).display !== 'table-row').length,"
            " [...document.querySelectorAll('article p.table-caption')]"
            "  .filter(c => c.getBoundingClientRect().width < 0.9 * c.parentElement.getBoundingClientRect().width)"
            "  .map(c => c.textContent.slice(0, 40))];")
        phone_figures = browser.execute_script(_FIGURE_TEXT)
        # equations wider than a phone scroll inside their box, with a visible cue (book.css: a shadow at the edge
        # they continue past); one without the cue is cut off without a sign
        scrolling, uncued = browser.execute_script(
            "const all = [...document.querySelectorAll('article mjx-container[display=\"true\"]')]"
            ".filter(e => e.scrollWidth > e.clientWidth + 1);"
            "return [all.length, all.filter(e => { const c = getComputedStyle(e);"
            "  return !(c.backgroundImage.includes('gradient') && ['auto', 'scroll'].includes(c.overflowX)); })"
            "  .map(e => e.textContent.slice(0, 60))];")
    finally:
        browser.execute_cdp_cmd("Emulation.clearDeviceMetricsOverride", {})
    assert width[1] == PHONE, width
    assert width[0] <= width[1], f"{page} scrolls sideways at {PHONE} px: scrollWidth {width[0]} > {width[1]}"
    assert not wide, f"{page}: wider than the phone's screen at {PHONE} px: {wide}"
    assert not uncued, f"{page}: equations cut off at {PHONE} px without a cue: {uncued}"
    assert tables == [0, []], f"{page}: at {PHONE} px table rows not shown as rows, or narrow captions: {tables}"
    _assert_readable(figures_shown, MIN_TEXT_PX, page, WIDTH)
    _assert_readable(phone_figures, MIN_PHONE_TEXT_PX, page, PHONE)
    print(f"{page}: {scrolling} displayed equations scroll inside their box at {PHONE} px")


def test_cited_labels_show_printed_numbers():
    """The paper's labels in the text carry the number the printed paper shows (cartilage.site.paper, tested against
    pdflatex's own labels in tests/test_paper.py): ``EqFP_new`` (2.14) on the formulation page, and no cited label
    without its number anywhere."""
    from bs4 import BeautifulSoup

    from cartilage.site import paper

    if not _pages():
        pytest.skip("no built book: run `make book` first")
    numbers = paper.equation_numbers()
    missing = []
    for page in _pages():
        # the list of all numbers (each label has its number in the next column), and the generated search page
        if page in ("book/equations.html", "search.html", "genindex.html"):
            continue
        soup = BeautifulSoup((BUILD / page).read_text(encoding="utf-8"), "html.parser")
        article = soup.find("article") or soup
        for code in article.find_all("code"):
            label = code.get_text()
            if label not in numbers or code.find_parent("pre") or code.find_parent(class_="highlight"):
                continue
            following = code.find_next_sibling()
            after = code.next_sibling
            shown = (following is not None and "paper-number" in (following.get("class") or [])
                     and following.get_text().strip() == f"({numbers[label]})")
            if not shown and not (isinstance(after, str) and after.strip().startswith(f"({numbers[label]})")):
                missing.append(f"{page}: {label}")
    assert not missing, f"labels without their printed number: {missing[:10]} ({len(missing)} in all)"
    text = (BUILD / "book" / "formulation.html").read_text(encoding="utf-8")
    assert "EqFP_new</span></code><span class=\"paper-number\">\u00a0(2.14)</span>" in text or \
        "EqFP_new</span></code><span class=\"paper-number\">&nbsp;(2.14)</span>" in text


def test_internal_links():
    """Every relative link of every page reaches a file of the build, and its #fragment an id on that page."""
    from bs4 import BeautifulSoup

    pages = _pages()
    if not pages:
        pytest.skip("no built book: run `make book` first")
    ids, broken = {}, []

    def anchors(path):
        if path not in ids:
            soup = BeautifulSoup(path.read_text(encoding="utf-8"), "html.parser")
            ids[path] = ({e.get("id") for e in soup.find_all(id=True)}
                         | {e.get("name") for e in soup.find_all(attrs={"name": True})})
        return ids[path]

    for page in pages:
        source = BUILD / page
        soup = BeautifulSoup(source.read_text(encoding="utf-8"), "html.parser")
        for tag, attribute in (("a", "href"), ("link", "href"), ("script", "src"), ("img", "src")):
            for element in soup.find_all(tag):
                link = element.get(attribute)
                if not link or urlparse(link).scheme or link.startswith(("//", "mailto:", "javascript:")):
                    continue
                target, _, fragment = link.partition("#")
                path = (source.parent / unquote(target.split("?")[0])).resolve() if target else source
                if path.is_dir():
                    path = path / "index.html"
                if not path.is_file():
                    broken.append(f"{page}: {link} (no file)")
                elif fragment and path.suffix == ".html" and unquote(fragment) not in anchors(path):
                    broken.append(f"{page}: {link} (no id {fragment!r})")
    assert not broken, f"{len(broken)} broken internal links: {broken[:10]}"


# --------------------------------------------------------------------------- the explorers

_FIND = """
const [root, selector] = arguments, out = [];
const walk = node => { node.querySelectorAll(selector).forEach(e => out.push(e));
  node.querySelectorAll("*").forEach(e => { if (e.shadowRoot) walk(e.shadowRoot); }); };
walk(root); return out;
"""

_MODEL = """
const [explorer, name, field] = arguments;
for (const doc of Bokeh.documents) {
  if (doc.get_model_by_name(explorer + "-ready") === null) continue;
  const model = doc.get_model_by_name(name);
  if (model === null) return null;
  const v = model[field];
  if (!(v && v.constructor === Object)) return v;
  return Object.fromEntries(Object.entries(v).map(([k, a]) => [k, Array.from(a)]));
}
return null;
"""


def _model(driver, explorer, name, field):
    return driver.execute_script(_MODEL, explorer, name, field)


def _ready(driver, explorer):
    for _ in range(200):
        drawn = _model(driver, explorer, f"{explorer}-ready", "text") == "ready"
        if drawn and _model(driver, explorer, "text", "text"):
            return
        time.sleep(0.05)
    raise AssertionError(f"the {explorer} explorer did not draw")


_CANVASES = """
const [root] = arguments, out = [];
const walk = node => { node.querySelectorAll("canvas").forEach(c => out.push(c.toDataURL()));
  node.querySelectorAll("*").forEach(e => { if (e.shadowRoot) walk(e.shadowRoot); }); };
walk(root); return out.join("|");
"""


def _drawing(driver, host, timeout: float = 5.0) -> str:
    """What the explorer's plots show: the pixels of every canvas under ``host`` (not the sliders or texts), once
    stable (two reads a few frames apart equal: Bokeh redraws on the next animation frame, later on a busy machine)."""
    _frames(driver, 3)
    shot, end = driver.execute_script(_CANVASES, host), time.monotonic() + timeout
    while time.monotonic() < end:
        _frames(driver, 3)
        again = driver.execute_script(_CANVASES, host)
        if again == shot:
            return shot
        shot = again
    return shot


def _changed(driver, host, picture, timeout: float = 5.0) -> bool:
    """Whether the plots under ``host`` differ from ``picture`` (from :func:`_drawing`) within ``timeout`` seconds."""
    end = time.monotonic() + timeout
    while True:
        _frames(driver, 3)
        if driver.execute_script(_CANVASES, host) != picture:
            return True
        if time.monotonic() > end:
            return False


def _move_every_control(driver, explorer, names):
    """Move each slider by one step with the keyboard (and click the other load button): each must change its model's
    value, the text and the plots' pixels. Each slider goes back before the next moves, so every move starts from the
    default view (two moves together can leave the model: R2 of both bones at 21 and -21 mm close the gap)."""
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.keys import Keys

    host = driver.find_element("id", f"explorer-{explorer}")
    driver.execute_script("arguments[0].scrollIntoView({block: 'start'});", host)
    handles = driver.execute_script(_FIND, host, ".noUi-handle")
    sliders = [n for n in names if n not in ("load", "kinematics")]
    assert len(handles) == len(sliders), f"{explorer}: {len(handles)} slider handles for {sliders}"
    picture = _drawing(driver, host)  # the default view, which every slider starts from and returns to
    assert picture, f"{explorer}: no canvas drawn"
    for name, handle in zip(sliders, handles, strict=True):
        before_value, before_text = _model(driver, explorer, name, "value"), _model(driver, explorer, "text", "text")
        at_end = before_value >= _model(driver, explorer, name, "end")
        ActionChains(driver).click(handle).send_keys(Keys.ARROW_LEFT if at_end else Keys.ARROW_RIGHT).perform()
        after_value = _model(driver, explorer, name, "value")
        assert after_value != before_value, f"{explorer}: the {name} slider did not move"
        assert _model(driver, explorer, "text", "text") != before_text, f"{explorer}: {name} did not change the text"
        assert _changed(driver, host, picture), f"{explorer}: moving {name} changed nothing drawn"
        ActionChains(driver).send_keys(Keys.ARROW_RIGHT if at_end else Keys.ARROW_LEFT).perform()
        step = _model(driver, explorer, name, "step")
        back = _model(driver, explorer, name, "value")  # noUiSlider rounds in binary: equal to a millionth of a step
        assert abs(back - before_value) < 1e-6 * step, f"{explorer}: {name} came back to {back}, not {before_value}"
    if "load" in names:
        buttons = driver.execute_script(_FIND, host, ".bk-btn")
        picture = _drawing(driver, host)
        inactive = [b for b in buttons if "bk-active" not in (b.get_attribute("class") or "")]
        inactive[0].click()
        assert _changed(driver, host, picture), f"{explorer}: the load buttons changed nothing drawn"
    if "kinematics" in names:  # each reading of the tangential term draws its own first-order zone (or none)
        for label in _model(driver, explorer, "kinematics", "labels")[1:] + ["none"]:
            picture = _drawing(driver, host)
            button = [b for b in driver.execute_script(_FIND, host, ".bk-btn") if b.text == label][0]
            driver.execute_script("arguments[0].scrollIntoView({block: 'center'});", button)
            button.click()
            assert _changed(driver, host, picture), f"{explorer}: the reading {label!r} changed nothing drawn"


def test_zero_order_explorer(browser, site):
    """The first drawing is zero_order.solve's pressure (float32 tables: relative 6e-8, checked to 1e-6); every
    control moves it."""
    from cartilage import StepLoad, cases, zero_order
    from cartilage.site.explorers import SLIDERS

    console, _ = _open(browser, urljoin(site, "book/zero-order.html"))
    _ready(browser, "zero-order")
    data = _model(browser, "zero-order", "zero-order-profile", "data")
    sol = zero_order.solve(cases.DEFAULT, StepLoad(1.0), [3.0])
    x1, x2, p = (np.array(data[k]) for k in ("x1", "x2", "p"))
    peak = sol.pressure(0.0, 0.0)[0]
    assert np.abs(p - sol.pressure(x1, 0.0)[0]).max() < 1e-6 * peak
    assert np.abs(p - sol.pressure(0.0, x2)[0]).max() < 1e-6 * peak
    assert abs(x1.max() - sol.b[0]) < 1e-6 * sol.b[0]
    _move_every_control(browser, "zero-order", list(SLIDERS["zero-order"]))
    errors = [e["message"] for e in browser.get_log("browser") + console if e["level"] == "SEVERE"]
    assert not errors, errors


def test_first_order_explorer(browser, site):
    """The first drawing is the stored run's contour (float32); a setting outside the model says so in words."""
    from cartilage.site import explorers

    _open(browser, urljoin(site, "book/first-order.html"))
    _ready(browser, "first-order")
    view = explorers.first_order_view(explorers.load_first_order(), eps=0.05, e1=0.6, e2=0.75, t=3.0)
    zone = _model(browser, "first-order", "first-order-zone", "data")
    scale = np.abs(view["x2"]).max()
    assert np.abs(np.array(zone["x"]) - view["x1"]).max() < 1e-6 * scale
    assert np.abs(np.array(zone["y"]) - view["x2"]).max() < 1e-6 * scale
    assert view["text"] in _model(browser, "first-order", "text", "text")
    _move_every_control(browser, "first-order", list(explorers.SLIDERS["first-order"]))
    # e1 = 0.2, e2 = 2, eps = 0.15: the live explorer's traceback of the issue; here a message
    host = browser.find_element("id", "explorer-first-order")
    for name, value in (("eps", 0.15), ("e1", 0.2), ("e2", 2.0)):
        browser.execute_script(
            "const [name, value] = arguments; for (const doc of Bokeh.documents) {"
            "  if (doc.get_model_by_name('first-order-ready')) doc.get_model_by_name(name).value = value; }",
            name, value)
    text = _model(browser, "first-order", "text", "text")
    t = explorers.SLIDERS["first-order"]["t"][0]  # the default, where the slider came back to
    expected = explorers.first_order_view(explorers.load_first_order(), eps=0.15, e1=0.2, e2=2.0, t=t)["text"]
    assert "outside the model" in text and expected in text, text
    assert host.is_displayed()


def _physical_solution(values):
    """physical.solve at slider values, in SI by the units the labels state (tests/slider_units.py)."""
    import warnings

    from cartilage import StepLoad, physical
    from cartilage.site import explorers

    units = slider_units.from_labels(explorers.SLIDERS["physical"])
    si = {k: v * units[k] for k, v in values.items()}
    layers = tuple(physical.Layer(thickness=si[f"h{n}"], shear_modulus=si[f"mu{n}"], permeability=si[f"k{n}"])
                   for n in (1, 2))
    joint = physical.Joint(layers=layers, radii=((si["R11"], si["R21"]), (si["R12"], si["R22"])))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", physical.ValidityWarning)  # compared as the text's findings
        return physical.solve(joint, StepLoad(si["F"]), [0.0, si["t"]], order=0)


def _shown(text):
    """The numbers the physical explorer's text shows: semi-axes at 0 and t (mm), peak (MPa), approach (um),
    strain at 0 and t, and whether it says the view is outside the model."""
    import re

    number = r"([-+]?\d+(?:\.\d+)?)"
    axes = re.search(rf"semi-axes {number} x {number} mm at t = 0, {number} x {number} mm at t", text)
    strain = re.search(rf"strain δ\*/\(h₁ \+ h₂\): {number} at t = 0, {number} at t", text)
    return {"axes": [float(v) for v in axes.groups()], "peak": float(re.search(rf"peak pressure {number} MPa",
                                                                                  text).group(1)),
            "approach": float(re.search(rf"approach δ\* = {number} μm", text).group(1)),
            "strain": [float(v) for v in strain.groups()], "outside": "Outside the model" in text}


def test_physical_explorer(browser, site):
    """The first drawing is physical.solve's zero-order ellipse at t (double precision: 1e-9 relative); at random
    slider settings the numbers the text shows are physical.solve's, to the digits shown, and the text says
    "outside the model" exactly when physical.solve finds a limit exceeded; every slider moves the view."""
    from cartilage.site import explorers

    _open(browser, urljoin(site, "book/formulation.html"))
    _ready(browser, "physical")
    spec = explorers.SLIDERS["physical"]
    defaults = {k: v[0] for k, v in spec.items()}
    res = _physical_solution(defaults)
    zone = _model(browser, "physical", "physical-zone", "data")
    a1, a2 = res.semi_axes[1] * 1e3
    assert abs(max(zone["x"]) - a1) < 1e-9 * a1 and abs(max(zone["y"]) - a2) < 1e-9 * a2
    rng = np.random.default_rng(20261217)
    checked = 0
    for _ in range(12):
        values = {k: float(low + step * rng.integers(0, round((high - low) / step) + 1))
                  for k, (_, low, high, step, _) in spec.items()}
        browser.execute_script(
            "const values = arguments[0]; for (const doc of Bokeh.documents) {"
            "  if (!doc.get_model_by_name('physical-ready')) continue;"
            "  for (const [k, v] of Object.entries(values)) doc.get_model_by_name(k).value = v; }", values)
        text = _model(browser, "physical", "text", "text")
        try:
            res = _physical_solution(values)
        except ValueError:
            assert "outside the model" in text, (values, text)  # a radius 0 or a gap that does not open
            continue
        shown = _shown(text)
        (a10, a20), (a1t, a2t) = res.semi_axes * 1e3
        assert np.allclose(shown["axes"], [a10, a20, a1t, a2t], rtol=0, atol=0.0051), (values, text)
        assert abs(shown["peak"] - res.peak_pressure[0] / 1e6) <= 0.0051, (values, text)
        assert abs(shown["approach"] - res.approach[0] * 1e6) <= 0.51, (values, text)
        assert np.allclose(shown["strain"], res.strain, rtol=0, atol=0.00051), (values, text)
        assert shown["outside"] == bool(res.validity), (values, text)
        checked += 1
    assert checked >= 8
    browser.execute_script(
        "const values = arguments[0]; for (const doc of Bokeh.documents) {"
        "  if (!doc.get_model_by_name('physical-ready')) continue;"
        "  for (const [k, v] of Object.entries(values)) doc.get_model_by_name(k).value = v; }", defaults)
    _move_every_control(browser, "physical", list(spec))


_SET = """
const [explorer, name, value] = arguments;
for (const doc of Bokeh.documents) {
  if (doc.get_model_by_name(explorer + "-ready") === null) continue;
  const model = doc.get_model_by_name(name);
  if ("active" in model) model.active = value; else model.value = value;
}
"""


def _severe(driver):
    return [e["message"] for e in driver.get_log("browser") if e["level"] == "SEVERE"]


@pytest.mark.parametrize("explorer, page", [("zero-order", "book/zero-order.html"),
                                            ("first-order", "book/first-order.html"),
                                            ("physical", "book/formulation.html")])
def test_every_control_to_both_ends(browser, site, explorer, page):
    """Every slider to its start and its end (each from the default view), and every radio button: no console
    error, and the explorer still says something."""
    console, _ = _open(browser, urljoin(site, page))
    _ready(browser, explorer)
    assert not [e["message"] for e in console if e["level"] == "SEVERE"]
    from cartilage.site.explorers import SLIDERS

    defaults = {k: v[0] for k, v in SLIDERS[explorer].items()}
    names = [n for n in defaults if n != "load"]
    for name in names:
        for end in ("start", "end"):
            browser.execute_script(_SET, explorer, name, _model(browser, explorer, name, end))
            _frames(browser, 2)
            assert _model(browser, explorer, "text", "text"), (name, end)
            assert not _severe(browser), (explorer, name, end)
        browser.execute_script(_SET, explorer, name, defaults[name])
    for name in ("load", "kinematics"):
        labels = _model(browser, explorer, name, "labels")
        for n in range(len(labels or [])):
            browser.execute_script(_SET, explorer, name, n)
            _frames(browser, 2)
            assert not _severe(browser), (explorer, name, labels[n])
            if name == "kinematics":
                assert f"reading \u201c{labels[n]}\u201d" in _model(browser, explorer, "text", "text")


def test_zero_order_ramp_to_no_contact_and_back(browser, site):
    """Issue 19: the ramp, t to 0 (no contact yet), then up again: no console error ("Out of bounds: 0 <= 0 < 0",
    from a patches source that became empty), the readout shows the contact again and the plots keep their axes."""
    _open(browser, urljoin(site, "book/zero-order.html"))
    _ready(browser, "zero-order")
    host = browser.find_element("id", "explorer-zero-order")
    browser.execute_script(_SET, "zero-order", "load", 1)
    browser.execute_script(_SET, "zero-order", "t", 0.0)
    _frames(browser, 3)
    assert "no contact" in _model(browser, "zero-order", "text", "text")
    at_zero = _drawing(browser, host)
    browser.execute_script(_SET, "zero-order", "t", 3.0)
    assert _changed(browser, host, at_zero)
    text = _model(browser, "zero-order", "text", "text")
    assert "Contact ellipse" in text and "no contact" not in text, text
    assert not _severe(browser)
    axes = browser.execute_script(_FIND, host, ".bk-Canvas")
    assert axes, "the plots lost their canvases"
    frame = _model(browser, "zero-order", "zero-order-frame", "data")
    assert max(frame["x"]) > 0 and max(frame["y"]) > 0


#: time to interactive of each explorer page, ms from navigation start to the explorer's first drawn frame
#: (window.__explorerDrawn, set by StaticExplorer's loader). The test prints it beside the issue's target and asserts
#: only that the explorer drew within STALL_MS: a time is a measurement of a noisy machine, not a pass/fail criterion
#: of the default run (DEVELOPERS.md). Measured on the development machine (headless Chromium, 2 cores, otherwise
#: idle but for a finite-element run): medians 0.91-1.11 s, slowest load 1.39 s (2.2-3.8 s before MathJax typeset
#: lazily and embedding stopped waiting for the page); with four test processes beside it, 4-6 s
TARGET_MS, STALL_MS = 1000, 30000


@pytest.mark.parametrize("explorer, page", [("zero-order", "book/zero-order.html"),
                                            ("first-order", "book/first-order.html"),
                                            ("physical", "book/formulation.html")])
def test_time_to_interactive(browser, site, explorer, page, record_property):
    """From navigation start to the first frame drawn after the explorer's first callback, and the loader's stages
    (parse of the embedded JSON, embed_item, first callback), printed (``-s``) and in the test report."""
    times = []
    for _ in range(3):
        browser.get(urljoin(site, page))
        for _ in range(STALL_MS // 25):
            drawn = browser.execute_script("return window.__explorerDrawn || null")
            if drawn:
                break
            time.sleep(0.025)
        assert drawn, f"{page}: the explorer never drew (window.__explorerDrawn unset)"
        marks = browser.execute_script("return window.__explorerMarks")[f"explorer-{explorer}"]
        times.append((drawn, marks))
    drawn, marks = sorted(times, key=lambda m: m[0])[1]  # the median of three loads
    stages = (f"start {marks['start']:.0f}, JSON parsed {marks['parsed']:.0f}, embedded {marks['embedded']:.0f}, "
              f"first callback done {marks['ready']:.0f}, drawn {marks['drawn']:.0f} ms")
    line = (f"time to interactive of {page}: {drawn:.0f} ms (median of 3; target {TARGET_MS} ms; "
            f"all: {[round(t[0]) for t in times]}); {stages}")
    print(line)
    # make test-browser prints the file after the run (xdist keeps the workers' stdout)
    (ROOT / "_build").mkdir(exist_ok=True)
    with (ROOT / "_build" / "time-to-interactive.txt").open("a", encoding="utf-8") as out:
        out.write(line + "\n")
    record_property("time_to_interactive_ms", round(drawn))
    record_property("time_to_interactive", line)
    assert drawn < STALL_MS, line


_PLOTS = """
// every Bokeh plot of the page: its width, its title's width in its font, and the width the title may take
const ctx = document.createElement("canvas").getContext("2d"), out = [];
for (const view of Bokeh.index.query(v => v.model.title !== undefined && v.frame !== undefined)) {
  const title = view.model.title;
  ctx.font = `${title.text_font_style} ${title.text_font_size} ${title.text_font}`;
  out.push({title: title.text, width: view.bbox.width, text: ctx.measureText(title.text).width,
            room: view.frame.bbox.width});
}
return out;
"""


@pytest.mark.parametrize("explorer, page", [("zero-order", "book/zero-order.html"),
                                            ("first-order", "book/first-order.html"),
                                            ("physical", "book/formulation.html")])
def test_explorer_on_a_phone(browser, site, explorer, page):
    """At a phone's 412 px the plots of an explorer wrap one under the other rather than shrink: each keeps at least
    its minimum width (MIN_PLOT_PX, where the ticks of both axes have room), and each title fits above its plot,
    there and at 1280 px (where two plots share a row)."""
    from cartilage.site.explorers.static import MIN_PLOT_PX

    found = {}
    for width in (PHONE, WIDTH):
        if width == PHONE:
            browser.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                                    {"width": PHONE, "height": 900, "deviceScaleFactor": 1, "mobile": True})
        try:
            _open(browser, urljoin(site, page))
            _ready(browser, explorer)
            _frames(browser, 3)
            found[width] = browser.execute_script(_PLOTS)
        finally:
            browser.execute_cdp_cmd("Emulation.clearDeviceMetricsOverride", {})
    assert found[PHONE] and found[WIDTH], f"{page}: no plot found"
    narrow = [p for p in found[PHONE] if p["width"] < MIN_PLOT_PX - 1]
    assert not narrow, f"{page} at {PHONE} px: plots narrower than {MIN_PLOT_PX} px: {narrow}"
    clipped = [(width, p) for width, plots in found.items() for p in plots if p["text"] > p["room"]]
    assert not clipped, f"{page}: titles wider than their plots: {clipped}"


def _settled(driver, timeout: float = 10.0) -> None:
    """Wait until the page stops moving: two reads of the scroll position and of the layout, a frame apart, agree
    (a loaded machine may still be scrolling or laying out when the next frame comes)."""
    end, last = time.monotonic() + timeout, None
    while time.monotonic() < end:
        now = driver.execute_script("return [window.scrollY, document.documentElement.scrollHeight];")
        if now == last:
            return
        last = now
        _frames(driver, 2)


_REDRAW = """
// ms from a slider's change to the next frame drawn after it (the callback runs on the change; the canvas is painted
// on the animation frame after), for n changes of the slider name by one step and back, one after another
const [name, n, done] = [arguments[0], arguments[1], arguments[arguments.length - 1]];
const doc = Bokeh.documents.find(d => d.get_model_by_name("physical-ready"));
const slider = doc.get_model_by_name(name), start = slider.value, times = [];
const next = k => {
  if (k === n) { slider.value = start; done(times); return; }
  const t0 = performance.now();
  slider.value = k % 2 ? start : start + slider.step;
  requestAnimationFrame(() => requestAnimationFrame(() => { times.push(performance.now() - t0); next(k + 1); }));
};
next(0);
"""


def test_the_physical_explorer_keeps_its_plot_in_view_on_a_phone(browser, site, record_property):
    """At 412 px the physical explorer's plot comes first and stays in view, under the page's header, while the
    reader scrolls down to its last slider (the time) and moves it: the plot's box lies inside the viewport, below
    the header, with the slider's handle in view too. Prints the slider-to-redraw time (median of 5; the issue's
    goal is 50 ms on a quiet machine), which the test does not assert (a time is a measurement, not a criterion)."""
    from cartilage.site.explorers import static

    browser.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                            {"width": PHONE, "height": 900, "deviceScaleFactor": 1, "mobile": True})
    try:
        _open(browser, urljoin(site, "book/formulation.html"))
        _ready(browser, "physical")
        host = browser.find_element("id", "explorer-physical")
        handles = browser.execute_script(_FIND, host, ".noUi-handle")
        browser.execute_script("arguments[0].scrollIntoView({block: 'end'});", handles[-1])
        _frames(browser, 3)
        _settled(browser)  # the scroll and the sticky layout done: two reads of the positions agree
        plot = browser.execute_script(
            "const found = []; const walk = root => { for (const el of root.querySelectorAll('*')) {"
            f"  if (el.classList && el.classList.contains('{static.PINNED}')) found.push(el);"
            "  if (el.shadowRoot) walk(el.shadowRoot); } }; walk(document);"
            "const box = found[0].getBoundingClientRect(), header = document.querySelector('.bd-header');"
            "return {top: box.top, bottom: box.bottom, height: window.innerHeight,"
            "        header: header ? header.getBoundingClientRect().bottom : 0};")
        handle = browser.execute_script("const b = arguments[0].getBoundingClientRect();"
                                        "return {top: b.top, bottom: b.bottom};", handles[-1])
        # the header, where it stays on screen, is above the plot; the handle below the plot, on screen (within a
        # pixel: the page scrolls by whole pixels and lays out in fractions, so an element scrolled to the end of the
        # viewport may end 0.2 px beyond it)
        assert max(plot["header"], 0) - 1 <= plot["top"] and plot["bottom"] <= plot["height"] + 1, plot
        assert plot["bottom"] <= handle["top"] + 1 and handle["bottom"] <= plot["height"] + 1, (plot, handle)
        times = sorted(browser.execute_async_script(_REDRAW, "t", 5))
        line = (f"physical explorer, slider to redraw at {PHONE} px: median {times[2]:.0f} ms of "
                f"{[round(t) for t in times]}")
        (ROOT / "_build").mkdir(exist_ok=True)
        with (ROOT / "_build" / "time-to-interactive.txt").open("a", encoding="utf-8") as out:
            out.write(line + "\n")
        print(line)
        record_property("redraw", line)
    finally:
        browser.execute_cdp_cmd("Emulation.clearDeviceMetricsOverride", {})


def test_phones_get_the_narrow_figures(browser, site):
    """At 412 px a figure with a narrow variant shows it (its panels stacked), and at 1280 px the figure itself, each
    at the column's width or its own: the widths for which cartilage.site.figures sizes the text (COLUMN_PX,
    PHONE_COLUMN_PX; tests/test_gallery.py), measured here."""
    from cartilage.site.figures import COLUMN_PX, PHONE_COLUMN_PX

    _open(browser, urljoin(site, "book/first-order.html"))
    wide = browser.execute_script(_FIGURE_TEXT)
    shown = browser.execute_script(
        "return [...document.querySelectorAll('article figure img')].map(i => [i.naturalWidth, i.clientWidth]);")
    assert shown and all(abs(width - min(natural, COLUMN_PX)) <= 1 for natural, width in shown), (COLUMN_PX, shown)
    browser.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                            {"width": PHONE, "height": 900, "deviceScaleFactor": 1, "mobile": True})
    try:
        _frames(browser, 3)
        narrow = browser.execute_script(_FIGURE_TEXT)
        phone = browser.execute_script(
            "return [...document.querySelectorAll('article figure img')].map(i => [i.naturalWidth, i.clientWidth]);")
    finally:
        browser.execute_cdp_cmd("Emulation.clearDeviceMetricsOverride", {})
    assert all(abs(width - min(natural, PHONE_COLUMN_PX)) <= 1 for natural, width in phone), (PHONE_COLUMN_PX, phone)
    assert [n for _, n, _ in wide] == [False] * len(wide)
    stacked = dict((label, n) for label, n, _ in narrow)
    assert stacked["fig-first-order-coefficients"] and stacked["fig-eps-sensitivity"], narrow
