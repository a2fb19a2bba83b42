"""The written 3D page, opened in a real headless browser, shows routes."""

import os
import shutil

import numpy as np
import pytest

from uavugv import plan
from uavugv.experiments.generate import free_scenario
from uavugv.views.scene3d import UAV_RGB, UGV_RGB, export_html

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


def pixels_near(image: np.ndarray, rgb, tol: float = 45.0) -> int:
    diff = image[..., :3].astype(float) - np.asarray(rgb, dtype=float)
    return int((np.linalg.norm(diff, axis=-1) < tol).sum())


@pytest.mark.skipif(
    CHROMIUM is None and not os.environ.get("CI"),
    reason="no chromium here (.ci/run installs it)",
)
def test_routes_are_drawn_in_the_browser(tmp_path):
    """The UGV route (orange) and UAV flights (blue) appear on screen."""
    assert CHROMIUM, "chromium is missing: .ci/run should have installed it"
    playwright = pytest.importorskip("playwright.sync_api")
    import matplotlib.image as mpimg

    p = plan(free_scenario("small", 15, seed=1), "paper-greedy")
    page_path = export_html(p, tmp_path / "mission.html", frames=20)
    shot = tmp_path / "shot.png"
    with playwright.sync_playwright() as pw:
        browser = pw.chromium.launch(
            executable_path=CHROMIUM,
            args=[
                "--no-sandbox",
                "--enable-unsafe-swiftshader",
                "--disable-background-networking",
                "--disable-sync",
                "--disable-component-update",
                "--no-first-run",
            ],
        )
        try:
            page = browser.new_page(viewport={"width": 1000, "height": 700})
            page.goto(page_path.as_uri())
            page.wait_for_selector("canvas", timeout=60_000)
            page.wait_for_timeout(5000)
            page.screenshot(path=str(shot))
        finally:
            browser.close()
    image = (mpimg.imread(shot) * 255).astype(np.uint8)
    scene = image[170:650]  # below the browser's notices, above the player
    assert pixels_near(scene, UGV_RGB) > 300, "no UGV route on screen"
    assert pixels_near(scene, UAV_RGB) > 300, "no UAV flights on screen"
    white = (scene[..., :3] > 245).all(axis=-1).mean()
    assert white < 0.97, "the page is blank"
