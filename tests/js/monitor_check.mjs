// Loads the monitor page in headless Chromium (Debian's /usr/bin/chromium,
// driven by playwright-core), waits until the views of pane 0 arrive and
// change, saves a screenshot and prints one JSON line.
//
//   node monitor_check.mjs URL SCREENSHOT.png [SECONDS]
import { chromium } from "playwright-core";

const [url, shot, seconds = "60"] = process.argv.slice(2);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync"],
});
const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
const consoleErrors = [];
page.on("console", (m) => { if (m.type() === "error") consoleErrors.push(m.text()); });
page.on("pageerror", (e) => consoleErrors.push(String(e)));
await page.goto(url);
const frames = (id) => page.$eval(id, (img) => ({ frames: Number(img.dataset.frames), src: img.src,
                                                    w: img.naturalWidth, h: img.naturalHeight }));
let result = { ok: false };
const deadline = Date.now() + Number(seconds) * 1000;
let first = null;
while (Date.now() < deadline) {
  await page.waitForTimeout(250);
  if (!(await page.$("#pane-0-observation"))) continue;
  const obs = await frames("#pane-0-observation");
  const top = await frames("#pane-0-topdown");
  if (!first && obs.frames > 0) first = obs;
  // Frames arrived, changed (a new image since the first), and the top-down map came too.
  if (first && obs.frames >= first.frames + 3 && obs.src !== first.src && top.frames > 0 && obs.w > 0) {
    result = { ok: true, observation: obs.frames, topdown: top.frames, size: `${obs.w}x${obs.h}`,
               goal: (await frames("#pane-0-goal")).frames, map: (await frames("#pane-0-map")).frames };
    break;
  }
}
result.state = await page.textContent("#state");
result.finished = await page.textContent("#finished");
result.title = await page.textContent("#pane-0 h2").catch(() => null);
result.consoleErrors = consoleErrors;
await page.waitForTimeout(500);
await page.screenshot({ path: shot, fullPage: true });
await browser.close();
console.log(JSON.stringify(result));
process.exit(result.ok ? 0 : 1);
