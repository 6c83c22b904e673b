"""The studio's browser code is shipped built (petriplan/studio/static/, committed): it must be
the build of web/ as it is, so a change to web/ without a rebuild fails here (no browser, no
npm needed: the hash is the one web/build.mjs writes)."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def sources_sha256(web: Path) -> str:
    """web/build.mjs's hash: each of web/src/**, web/public/** and package-lock.json, in sorted
    path order, as its path, NUL, its bytes, NUL."""
    files = [p for d in ("src", "public") for p in (web / d).rglob("*") if p.is_file()]
    files.append(web / "package-lock.json")
    digest = hashlib.sha256()
    for name in sorted(p.relative_to(web).as_posix() for p in files):
        digest.update(name.encode() + b"\0" + (web / name).read_bytes() + b"\0")
    return digest.hexdigest()


def test_the_shipped_bundle_is_built_from_the_sources() -> None:
    """Rebuild with `make web` (npm ci, tsc, esbuild) when this fails."""
    web = ROOT / "web"
    if not (web / "src").is_dir():
        pytest.skip("no web/ sources (an installed package)")
    built = json.loads((ROOT / "petriplan" / "studio" / "static" / "build.json").read_text())
    assert built["sources_sha256"] == sources_sha256(web), "stale bundle: run npm run build in web/"


def test_the_page_loads_only_what_the_package_ships() -> None:
    """No CDN, no request off the machine: the page names only its own static files."""
    static = ROOT / "petriplan" / "studio" / "static"
    page = (static / "index.html").read_text(encoding="utf-8")
    assert "http://" not in page and "https://" not in page and "//cdn" not in page
    for ref in ("app.js", "app.css"):
        assert f"/static/{ref}" in page and (static / ref).is_file()
    bundle = (static / "app.js").read_text(encoding="utf-8")
    assert "cdn.jsdelivr" not in bundle and "unpkg.com" not in bundle
