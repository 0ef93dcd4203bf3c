"""`foldnet ui` in a real headless Chromium: the whole asset graph, an asset's latest metadata, and a partition
materialized by clicking through the launch dialog, with screenshots of each step.

Debian's ``chromium`` and ``chromium-driver`` (the test command's setup installs them) are driven by Selenium
through their paths, so nothing is downloaded. Screenshots go to the test's tmp dir and to ``$FOLDNET_SCREENSHOTS``
when set. Without chromium the test is skipped, unless ``$FOLDNET_REQUIRE_BROWSER`` is set: then it fails."""

import base64
import os
import re
import shutil
import signal
import time
from pathlib import Path

import dagster as dg
import pytest
import yaml

from pipeline.definitions import build_definitions
from pipeline.defs.garments import garment_meshes, garment_templates
from pipeline.defs.templates_sync import sync_templates
from pipeline.instance import prepare_dagster_home
from stages.garments import DEFAULT_TEMPLATES_DIR
from tests.ui_process import answers, free_port, kill_session, session_members, start_ui, wait

CHROMIUM, CHROMEDRIVER = Path("/usr/bin/chromium"), Path("/usr/bin/chromedriver")
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                  "--disable-component-update", "--disable-dev-shm-usage", "--window-size=1600,1000"]  # fmt: skip
ASSETS = {"garment_templates", "garment_meshes", "texture_candidates", "garments", "demonstrations", "policies",
          "policy_evaluations", "dagger_rounds", "dagger_evaluations", "keypoint_images", "keypoint_models",
          "keypoint_evaluations"}  # fmt: skip
SEEDED, LAUNCHED = "tshirt_short", "vest"  # materialized in-process before the UI starts; launched from the UI
SEEDED_COUNT, LAUNCHED_COUNT = 2, 3
# Wide enough that the fitted graph draws full asset nodes (a zoomed-out graph draws minimal ones, names cut).
LINEAGE_VIEWPORT = {"width": 3000, "height": 1500, "deviceScaleFactor": 1, "mobile": False}
# No automation in this instance: the automation sensor would otherwise start runs of its own (the other
# template's meshes, the seeded one's textures) on two shared cores, racing the run the test launches.
NO_AUTOMATION = "auto_materialize:\n  enabled: false\n  use_sensors: false\n"


def _require_browser() -> None:
    missing = [str(p) for p in (CHROMIUM, CHROMEDRIVER) if not p.is_file()]
    if missing and os.environ.get("FOLDNET_REQUIRE_BROWSER"):
        pytest.fail(f"$FOLDNET_REQUIRE_BROWSER is set but {', '.join(missing)} is missing "
                    "(sh scripts/install-system-packages.sh --test installs chromium and chromium-driver)")  # fmt: skip
    if missing:
        pytest.skip(f"no {', '.join(missing)}: sh scripts/install-system-packages.sh --test installs them")


@pytest.fixture
def data_root(tmp_path, monkeypatch):
    """A data root with its project instance (automation off), two template partitions, the seeded one's meshes
    materialized, and settings giving the launched partition a few garments."""
    templates, root = tmp_path / "templates", tmp_path / "data"
    templates.mkdir()
    for name in (SEEDED, LAUNCHED):
        shutil.copy(DEFAULT_TEMPLATES_DIR / f"{name}.yaml", templates)
    monkeypatch.setenv("DAGSTER_HOME", str(root / "dagster"))  # what prepare_dagster_home exports, undone after
    monkeypatch.delenv("FOLDNET_SETTINGS", raising=False)
    home = prepare_dagster_home(str(root))
    with (home / "dagster.yaml").open("a") as config:
        config.write(NO_AUTOMATION)
    # read by the settings resource where the project has one (pipeline/settings.py); an unread file otherwise
    (root / "settings.yaml").write_text(yaml.safe_dump({"templates": {LAUNCHED: {"garments": LAUNCHED_COUNT}}}))
    defs = build_definitions(str(root), str(templates))
    with dg.DagsterInstance.from_config(str(home)) as instance:
        sync_templates(instance, defs.resources["templates"].files())
        yield root, templates, instance, defs


def _seed(instance, defs) -> None:
    result = dg.materialize(
        [garment_templates, garment_meshes], selection=[garment_meshes], partition_key=SEEDED, instance=instance,
        resources=defs.resources, run_config={"ops": {"garment_meshes": {"config": {"count": SEEDED_COUNT}}}},
    )  # fmt: skip
    meta = result.asset_materializations_for_node("garment_meshes")[0].metadata
    assert result.success and meta["valid"].value == SEEDED_COUNT


def test_ui_in_a_browser_shows_the_lineage_metadata_and_runs_a_partition(data_root, tmp_path):
    _require_browser()
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service

    root, templates, instance, defs = data_root
    shots = [tmp_path / "screenshots"] + ([Path(os.environ["FOLDNET_SCREENSHOTS"]).resolve()]
                                          if os.environ.get("FOLDNET_SCREENSHOTS") else [])  # fmt: skip
    port = free_port()
    ui = start_ui(port, "--data", str(root), env={"FOLDNET_TEMPLATES": str(templates)}, log=tmp_path / "ui.log")
    driver = None
    try:
        _seed(instance, defs)  # while Dagster starts: the UI reads the instance when a page asks
        assert wait(lambda: answers(port) or ui.poll() is not None, 150), "the UI did not open its port"
        assert ui.poll() is None, f"foldnet ui exited early ({ui.returncode}): {_tail(tmp_path / 'ui.log')}"
        options = Options()
        options.binary_location = str(CHROMIUM)
        for flag in CHROMIUM_FLAGS:
            options.add_argument(flag)
        driver = webdriver.Chrome(options=options, service=Service(str(CHROMEDRIVER)))  # a path: no Selenium Manager
        browser = _Browser(driver, f"http://127.0.0.1:{port}", shots)
        browser.skip_community_dialog()

        names = browser.lineage()
        assert ASSETS <= names, (f"missing from the asset graph: {sorted(ASSETS - names)} (named: {sorted(names)}; "
                                 "a graph zoomed out to minimal nodes names none: widen LINEAGE_VIEWPORT)")  # fmt: skip

        seeded = browser.asset_page()
        assert seeded == {"partition": SEEDED, "row_count": str(SEEDED_COUNT), "valid": str(SEEDED_COUNT)}

        run_id = browser.launch_partition(LAUNCHED)
        assert wait(lambda: instance.get_run_by_id(run_id).is_finished, 300), "the launched run did not finish"
        run = instance.get_run_by_id(run_id)
        assert run.status == dg.DagsterRunStatus.SUCCESS, _failure(instance, run_id)
        assert run.tags["dagster/partition"] == LAUNCHED
        browser.run_page_shows_success(run_id)

        recorded = instance.fetch_materializations(
            dg.AssetRecordsFilter(asset_key=dg.AssetKey("garment_meshes"), asset_partitions=[LAUNCHED]), limit=1
        ).records[0].asset_materialization.metadata  # fmt: skip
        assert browser.asset_page("after-run") == {
            "partition": LAUNCHED,
            "row_count": str(recorded["dagster/row_count"].value),
            "valid": str(recorded["valid"].value),
        }
        assert recorded["valid"].value == recorded["dagster/row_count"].value
    finally:
        if driver is not None:
            driver.quit()
        ui.send_signal(signal.SIGTERM)  # as a supervisor stops it; what is left after a minute is killed
        try:
            ui.wait(timeout=60)
            wait(lambda: not session_members(ui.pid), 30)
        finally:
            kill_session(ui.pid)


class _Browser:
    """The steps, each waiting explicitly for what it needs and saving a screenshot."""

    def __init__(self, driver, url: str, folders: list[Path]):
        from selenium.common.exceptions import StaleElementReferenceException
        from selenium.webdriver.support.ui import WebDriverWait

        self.driver, self.url, self.folders, self.step = driver, url, folders, 0
        self.wait = WebDriverWait(driver, 90, ignored_exceptions=[StaleElementReferenceException])

    def skip_community_dialog(self) -> None:
        """The UI greets a new browser profile with a newsletter dialog over the page; this is its answer."""
        self.driver.execute_cdp_cmd("Page.addScriptToEvaluateOnNewDocument",
                                    {"source": "localStorage.setItem('communityNux', '\"1\"')"})  # fmt: skip

    def lineage(self) -> set[str]:
        """Open the global asset lineage with every group expanded; the asset names its nodes show."""
        from selenium.common.exceptions import TimeoutException
        from selenium.webdriver.common.action_chains import ActionChains
        from selenium.webdriver.common.keys import Keys

        self.driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride", LINEAGE_VIEWPORT)
        self.driver.get(f"{self.url}/asset-groups")
        self.wait.until(lambda d: d.find_elements("xpath", "//*[normalize-space()='Global asset lineage']")
                        and d.find_elements("css selector", "svg foreignObject"))  # fmt: skip
        ActionChains(self.driver).key_down(Keys.ALT).send_keys("e").key_up(Keys.ALT).perform()  # expand all groups
        try:
            self.wait.until(lambda d: ASSETS <= self._node_names())
        except TimeoutException:
            pass  # the test's assertion names what is missing
        time.sleep(1)  # edges finish their transition
        self.shoot("lineage", clip=self.driver.execute_script(_NODES_BOX))
        names = self._node_names()
        self.driver.execute_cdp_cmd("Emulation.clearDeviceMetricsOverride", {})
        return names

    def _node_names(self) -> set[str]:
        return {e.get_attribute("data-tooltip") for e in self.driver.find_elements("css selector", "[data-tooltip]")}

    def asset_page(self, label: str = "asset") -> dict[str, str]:
        """garment_meshes' page: the partition of its latest materialization, its row count and `valid`."""
        from selenium.common.exceptions import TimeoutException

        self.driver.get(f"{self.url}/assets/garment_meshes")
        fields = {"partition": _LATEST_PARTITION, "row_count": _ROW_COUNT, "valid": _VALID}
        read = lambda: {key: self._text(xpath) for key, xpath in fields.items()}
        try:
            self.wait.until(lambda _: all(read().values()))
        except TimeoutException:
            pass  # what was found, None where nothing: the test's assertion shows it
        self.shoot(label)
        return read()

    def _text(self, xpath: str) -> str | None:
        found = self.driver.find_elements("xpath", xpath)
        return found[-1].text.strip() if found and found[-1].text.strip() else None

    def launch_partition(self, partition: str) -> str:
        """Materialize…, pick ``partition`` in the dialog, launch; the run id from the toast's View link."""
        self.driver.get(f"{self.url}/assets/garment_meshes")
        self._click("//button[normalize-space()='Materialize…']")
        self._click("//div[normalize-space()='Select a partition or create one']")
        self._click(f"//li[.//div[@title='{partition}']]")  # the partition's row in the picker
        self._click("//*[text()[starts-with(normalize-space(), 'Launch runs to materialize')]]")  # closes the picker
        launch = self._clickable("//button[normalize-space()='Launch 1 run']")  # one partition picked
        self.shoot("launch-dialog")
        launch.click()
        self._click(_TOAST_VIEW)
        self.wait.until(lambda d: re.search(r"/runs/([0-9a-f-]{36})", d.current_url))
        return re.search(r"/runs/([0-9a-f-]{36})", self.driver.current_url).group(1)

    def run_page_shows_success(self, run_id: str) -> None:
        self.driver.get(f"{self.url}/runs/{run_id}")
        self.wait.until(lambda d: d.find_elements("xpath", "//*[normalize-space()='Success']"))
        self.shoot("run")

    def _clickable(self, xpath: str):
        from selenium.webdriver.support import expected_conditions as ec

        return self.wait.until(ec.element_to_be_clickable(("xpath", xpath)))

    def _click(self, xpath: str) -> None:
        self.wait.until(lambda _: self._clickable(xpath).click() or True)  # again if React re-rendered it

    def shoot(self, name: str, clip: dict | None = None) -> None:
        self.step += 1
        params = {"format": "png"} | ({"clip": clip | {"scale": 1}} if clip else {})
        png = base64.b64decode(self.driver.execute_cdp_cmd("Page.captureScreenshot", params)["data"])
        for folder in self.folders:
            folder.mkdir(parents=True, exist_ok=True)
            (folder / f"{self.step}-{name}.png").write_bytes(png)


# The View link of the toast that says "Launched run <id>".
_TOAST_VIEW = ("//*[text()[starts-with(normalize-space(), 'Launched run')]]"
               "/ancestor::*[.//a[contains(@href, '/runs/')]][1]//a[contains(@href, '/runs/')]")  # fmt: skip
_ROW_COUNT = "//span[normalize-space()='Row count']/following-sibling::*[1]"
_VALID = "//tr[td[1][normalize-space()='valid']]/td[last()]"  # the metadata table's row
_LATEST_PARTITION = (
    "//span[normalize-space()='Latest materialization']/following-sibling::*[1]//a[contains(@href, 'partition=')]"
)

# The box around the graph's nodes and groups, with a margin, within the viewport (CSS pixels).
_NODES_BOX = """
const boxes = [...document.querySelectorAll('svg foreignObject')].map(e => e.getBoundingClientRect())
  .filter(b => b.width > 0 && b.height > 0);
const pad = 24, x = Math.max(0, Math.min(...boxes.map(b => b.left)) - pad);
const y = Math.max(0, Math.min(...boxes.map(b => b.top)) - pad);
return {x: x, y: y, width: Math.min(window.innerWidth, Math.max(...boxes.map(b => b.right)) + pad) - x,
        height: Math.min(window.innerHeight, Math.max(...boxes.map(b => b.bottom)) + pad) - y};
"""


def _tail(log: Path, lines: int = 30) -> str:
    return "\n".join(log.read_text(errors="replace").splitlines()[-lines:]) if log.exists() else ""


def _failure(instance, run_id: str) -> str:
    failures = [e.dagster_event.event_specific_data for e in instance.all_logs(run_id)
                if e.is_dagster_event and e.dagster_event.event_type_value == "STEP_FAILURE"]  # fmt: skip
    return f"run {run_id} did not succeed: {failures[:1]}"
