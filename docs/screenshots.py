"""Screenshots of the built site in headless Chromium (Debian's ``chromium`` package: ``apt-get install chromium``).

Serves ``docs/_build/html`` on a loopback port (as a reader's browser would load it from a web server) and takes one
PNG per page into ``docs/_build/screenshots/``: the front page, an API page and a notebook page by default.

Run:  python docs/screenshots.py [PAGE.html ...]   (after ``python -m sphinx -W -b html docs docs/_build/html``)
"""

import functools
import http.server
import shutil
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

SITE = Path(__file__).resolve().parent / "_build" / "html"
OUT = Path(__file__).resolve().parent / "_build" / "screenshots"
PAGES = ("index.html", "api/derivation.stages.coefficients.html", "notebooks/03_restitution.html")
#: Chromium without its background connections, which this machine's closed network refuses.
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync", "--hide-scrollbars")


def shoot(pages=PAGES, width=1280, height=1800):
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if browser is None:
        _refuse("chromium is not installed (apt-get install chromium)")
    if not (SITE / "index.html").exists():
        _refuse(f"no built site in {SITE}: python -m sphinx -W -b html docs docs/_build/html")
    missing = [page for page in pages if not (SITE / page).is_file()]
    if missing:
        _refuse(f"not in the built site {SITE}: {', '.join(missing)}")
    OUT.mkdir(parents=True, exist_ok=True)
    handler = functools.partial(_Quiet, directory=str(SITE))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    written = []
    try:
        for page in pages:
            target = OUT / (page.replace("/", "_").removesuffix(".html") + ".png")
            with tempfile.TemporaryDirectory() as profile:
                subprocess.run([browser, *FLAGS, f"--user-data-dir={profile}", f"--window-size={width},{height}",
                                f"--screenshot={target}", f"http://127.0.0.1:{server.server_port}/{page}"],
                               check=True, capture_output=True, timeout=120)
            written.append(target)
            print(target)
    finally:
        server.shutdown()
    return written


def _refuse(message):  # one line and exit status 2, as the project's commands do for bad input
    print(f"screenshots.py: {message}", file=sys.stderr)
    raise SystemExit(2)


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


if __name__ == "__main__":
    shoot(sys.argv[1:] or PAGES)
