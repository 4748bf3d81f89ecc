"""`eha diagnose --report R.html` on SPEC's demo measurement: a self-contained HTML file with the
five sections and one inline SVG per figure, which headless Chromium renders.

The report's content is checked against the JSON of the same run (`--json`) and of `eha compare`
(the failing windows and the regimes the report takes from it)."""

from __future__ import annotations

import html
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import helpers
from helpers import SENSOR_SIGMA, SPEED_FMU, run_eha_json

DEMO = helpers.MEASURED_DIR / "demo_hidden_effect.csv.gz"
HIDDEN = "cylinder_coulomb"  # SPEC.md: the demo's hidden effect
CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
]
SECTIONS = [  # the headings, in order: what the brief asks for
    "Measured and model",  # measured vs model per channel, and the residuals
    "Where it fails: the windows with the largest residual",
    "Error by operating regime",
    "Candidate causes, best first",
    "Error before and after",
]
# The shading of the failing windows: RGB(255, 200, 120) at opacity 0.45 (src/tools/report.rs),
# over white it renders as (255, 230.25, 194.25).
SHADE_FILL = "#FFC878"
SHADE_ON_WHITE = (255, 230, 194)


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("report")
    path = tmp / "R.html"
    diagnosis = run_eha_json("diagnose", "--fmu", SPEED_FMU, "--data", DEMO, "--report", path)
    comparison = run_eha_json("compare", "--fmu", SPEED_FMU, "--data", DEMO)
    assert path.is_file(), "no report written"
    assert not list(tmp.glob("*.partial")), "a temporary file was left behind"
    return path, path.read_text(encoding="utf-8"), diagnosis, comparison


def svgs(text: str) -> list[str]:
    return re.findall(r"<svg\b.*?</svg>", text, re.S)


def svg_title(svg: str) -> str:
    m = re.search(r"<text[^>]*>\s*([^<]*?)\s*</text>", svg)
    return html.unescape(m.group(1)) if m else ""


def section(text: str, heading: str) -> str:
    m = re.search(r"<section><h2>" + re.escape(html.escape(heading, quote=False)) + r"</h2>(.*?)</section>", text, re.S)
    assert m, f"no section {heading!r}"
    return m.group(1)


def table_rows(fragment: str) -> list[list[str]]:
    """The cells of each <tr> with <td> cells (the header row, <th>, is left out)."""
    rows = []
    for tr in re.findall(r"<tr>(.*?)</tr>", fragment, re.S):
        cells = re.findall(r"<td>(.*?)</td>", tr, re.S)
        if cells:
            rows.append([html.unescape(re.sub(r"<[^>]+>", "", c)) for c in cells])
    return rows


def channels_of(diagnosis) -> list[str]:
    return sorted(diagnosis["baseline"]["channels"])


def n_figures(diagnosis) -> int:
    # two per channel (measured vs model; residual), regimes, candidates, error before/after
    return 2 * len(channels_of(diagnosis)) + 3


# ----------------------------------------------------------------------------------------------
# The file
# ----------------------------------------------------------------------------------------------

def test_report_is_self_contained(report):
    _, text, _, _ = report
    # The only URLs allowed are the XML namespace names of the inline SVGs, which name a
    # namespace and are never fetched.
    namespaces = {"http://www.w3.org/2000/svg", "http://www.w3.org/1999/xlink"}
    urls = re.findall(r"""(?i)(\w[\w:-]*)\s*=\s*["']?(https?://[^"'\s>]*)""", text)
    bare = re.findall(r"(?i)https?://", text)
    assert all(attr.startswith("xmlns") and url in namespaces for attr, url in urls), urls
    assert len(bare) == len(urls), "an http(s):// reference outside an attribute"
    lower = text.lower()
    for banned in ["<script src", "<link", "@import"]:
        assert banned not in lower, banned
    # anything else an element or a style could load must be inline (a data: URI)
    loaded = re.findall(r"""(?i)(?:\ssrc\s*=\s*|url\(\s*)["']?([^"')\s>]*)""", text)
    assert all(u.startswith("data:") for u in loaded), loaded


def test_report_has_the_sections_and_one_svg_per_figure(report):
    _, text, diagnosis, _ = report
    headings = [html.unescape(h) for h in re.findall(r"<h2>(.*?)</h2>", text)]
    assert headings == SECTIONS, headings
    assert text.count("<svg") == text.count("</svg>") == n_figures(diagnosis)

    titles = [svg_title(s) for s in svgs(text)]
    for ch in channels_of(diagnosis):
        assert sum(t.startswith(f"{ch}: measured and model") for t in titles) == 1, (ch, titles)
        assert sum(t.startswith(f"{ch}: residual") for t in titles) == 1, (ch, titles)
    figures = {
        "Error by operating regime": "error by regime",
        "Candidate causes, best first": "share of the residual",
        "Error before and after": "cost after each step",
    }
    for heading, title in figures.items():
        found = [svg_title(s) for s in svgs(section(text, heading))]
        assert len(found) == 1 and found[0].startswith(title), (heading, found)


def test_measured_vs_model_shows_measurement_model_and_fitted_model(report):
    _, text, diagnosis, _ = report
    for svg in svgs(section(text, "Measured and model")):
        title = svg_title(svg)
        if ": measured and model" not in title:
            continue
        labels = {l.strip() for l in re.findall(r"<text[^>]*>([^<]*)</text>", svg)}
        assert {"measured", "model before", "model after"} <= labels, (title, labels)
        # the three data lines: polylines with many points (the report keeps up to 3000)
        long_lines = [p for p in re.findall(r'points="([^"]*)"', svg) if p.count(",") > 1000]
        assert len(long_lines) == 3, (title, len(long_lines))


def test_plots_are_in_the_units_engineers_read(report):
    # SPEC's channels are in SI (Pa, m, N m); the plots show bar, mm and N m.
    _, text, _, _ = report
    titles = [svg_title(svg) for svg in svgs(section(text, "Measured and model"))]
    wanted = {"p_A": "bar", "p_B": "bar", "p_R": "bar", "x_rod": "mm", "motor_torque": "N m"}
    for ch, unit in wanted.items():
        assert f"{ch}: measured and model [{unit}]" in titles, (ch, titles)
        assert f"{ch}: residual (measured - model), failing windows shaded [{unit}]" in titles, (ch, titles)


def test_residuals_shade_the_failing_windows(report):
    """Each residual figure shades exactly compare's worst windows, at their place on the time
    axis: the shading's x is an affine function of the window's start, its width one of its
    length (the same scale)."""
    _, text, diagnosis, comparison = report
    windows = comparison["worst_windows"]
    assert windows, "compare found no failing window"
    rows = table_rows(section(text, "Where it fails: the windows with the largest residual"))
    assert [(float(r[1]), float(r[2]), r[4]) for r in rows] == [
        (round(w["start"], 3), round(w["end"], 3), w["channel"]) for w in windows
    ], rows
    starts = np.array([w["start"] for w in windows])
    lengths = np.array([w["end"] - w["start"] for w in windows])
    residuals = [s for s in svgs(text) if ": residual" in svg_title(s)]
    assert len(residuals) == len(channels_of(diagnosis))
    for svg in residuals:
        rects = [r for r in re.findall(r"<rect[^>]*>", svg) if f'fill="{SHADE_FILL}"' in r]
        assert len(rects) == len(windows), (svg_title(svg), len(rects))
        x = np.array([float(re.search(r'\bx="([-\d.]+)"', r).group(1)) for r in rects])
        width = np.array([float(re.search(r'\bwidth="([-\d.]+)"', r).group(1)) for r in rects])
        # sort both by start (the drawing order is the windows' order, but need not be)
        xs, ws = x[np.argsort(x)], width[np.argsort(x)]
        st, ln = starts[np.argsort(starts)], lengths[np.argsort(starts)]
        scale, offset = np.polyfit(st, xs, 1)
        assert scale > 0 and np.max(np.abs(offset + scale * st - xs)) <= 1.5, (xs, st)  # 1 px rounding
        assert np.max(np.abs(scale * ln - ws)) <= 1.5, (ws, ln, scale)
    for svg in svgs(text):
        if ": measured and model" in svg_title(svg):
            assert SHADE_FILL not in svg


def test_error_by_regime_matches_compare(report):
    _, text, _, comparison = report
    rows = table_rows(section(text, "Error by operating regime"))
    assert [r[0] for r in rows] == list(comparison["regimes"]), rows
    for r in rows:
        regime = comparison["regimes"][r[0]]
        assert float(r[1].rstrip(" %")) == pytest.approx(100 * regime["fraction"], abs=0.051)


def test_candidate_ranking_matches_the_diagnosis(report):
    _, text, diagnosis, _ = report
    fragment = section(text, "Candidate causes, best first")
    m = re.search(r'<b class="verdict">(.*?)</b>', fragment)
    assert m and html.unescape(m.group(1)) == diagnosis["verdict"] == HIDDEN
    rows = table_rows(fragment)
    assert [r[1] for r in rows] == [c["name"] for c in diagnosis["candidates"]]
    assert [r[0] for r in rows] == [str(i + 1) for i in range(len(rows))]
    assert [r[6] for r in rows] == ["yes" if c["significant"] else "no" for c in diagnosis["candidates"]]


def test_error_before_and_after(report):
    """Before: the diagnosis' baseline RMSE; after (the verdict fitted): at the sensor noise
    (RMSE <= 1.2 sigma of SPEC.md, as in test_diagnosis.py)."""
    _, text, diagnosis, _ = report
    rows = table_rows(section(text, "Error before and after"))
    assert sorted(r[0] for r in rows) == channels_of(diagnosis) == sorted(SENSOR_SIGMA)
    for ch, before, after, _ratio in rows:
        assert float(before) == pytest.approx(diagnosis["baseline"]["channels"][ch]["rmse"], rel=1e-4)
        assert float(after) <= 1.2 * SENSOR_SIGMA[ch], (ch, after)


# ----------------------------------------------------------------------------------------------
# Rendered by headless Chromium
# ----------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def chromium():
    if not CHROMIUM.is_file():
        if os.environ.get("CI", "").lower() == "true":
            pytest.fail(f"{CHROMIUM} is missing (CI=true: the report must be rendered in CI)", pytrace=False)
        pytest.skip(f"{CHROMIUM} is missing: the rendering of the report is not checked")
    return CHROMIUM


def run_chromium(chromium, tmp_path, *args) -> subprocess.CompletedProcess:
    profile = tmp_path / f"profile-{len(list(tmp_path.glob('profile-*')))}"
    profile.mkdir()
    p = subprocess.run(
        [str(chromium), *CHROMIUM_FLAGS, f"--user-data-dir={profile}", *map(str, args)],
        capture_output=True, text=True, timeout=180,
    )
    shutil.rmtree(profile, ignore_errors=True)
    assert p.returncode == 0, f"chromium exited {p.returncode}:\n{p.stderr[-2000:]}"
    return p


def test_chromium_renders_the_svgs_and_the_verdict(report, chromium, tmp_path):
    path, _, diagnosis, _ = report
    dom = run_chromium(chromium, tmp_path, "--dump-dom", path.as_uri()).stdout
    assert dom.count("<svg") == n_figures(diagnosis), dom.count("<svg")
    assert len(re.findall(r"<polyline\b", dom)) > n_figures(diagnosis)
    m = re.search(r'<b class="verdict">(.*?)</b>', dom)
    assert m and m.group(1) == diagnosis["verdict"] == HIDDEN
    for heading in SECTIONS:
        assert f"<h2>{html.escape(heading, quote=False)}</h2>" in dom, heading


def test_chromium_screenshot_is_not_blank(report, chromium, tmp_path):
    import matplotlib.image

    path, _, _, _ = report
    png = tmp_path / "report.png"
    run_chromium(chromium, tmp_path, f"--screenshot={png}", "--window-size=1000,4000", path.as_uri())
    assert png.is_file() and png.stat().st_size > 0
    img = matplotlib.image.imread(str(png))
    assert img.shape[:2] == (4000, 1000), img.shape
    rgb = np.round(img[..., :3] * 255).astype(np.uint8).reshape(-1, 3)
    colours = np.unique(rgb, axis=0)
    non_white = np.mean(np.any(rgb != 255, axis=1))
    assert len(colours) > 50, f"{len(colours)} distinct colours"
    assert non_white > 0.05, f"only {100 * non_white:.2f} % of the pixels are not white"
    # the shaded windows are visible
    shade = np.all(np.abs(rgb.astype(int) - SHADE_ON_WHITE) <= 2, axis=1).sum()
    assert shade > 1000, f"{shade} pixels of the window shading"
