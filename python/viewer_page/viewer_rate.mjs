// Measures what the viewer reaches on a scene, and can take the README's picture:
//   node <build>/python/viewer_npm/viewer_rate.mjs SCENE [SECONDS] [SCREENSHOT.png]
// starts `fascia view SCENE` (FASCIA_CLI, default build/release/apps/fascia/fascia), opens the
// page in headless chromium (FASCIA_CHROMIUM, default /usr/bin/chromium), plays for SECONDS
// (default 30) and prints the frames the page drew a second and the simulation's steps a second.
import { launchBrowser, startViewer, stopViewer, waitForFrames } from './browser_support.mjs';

const [scene, seconds = '30', screenshot] = process.argv.slice(2);
if (!scene) { console.error('usage: viewer_rate.mjs SCENE [SECONDS] [SCREENSHOT.png]'); process.exit(2); }
const cli = process.env.FASCIA_CLI || 'build/release/apps/fascia/fascia';
const viewer = await startViewer(cli, scene);
const browser = await launchBrowser(process.env.FASCIA_CHROMIUM || '/usr/bin/chromium', 1200, 800);
try {
  const page = await browser.newPage();
  await page.goto(viewer.url);
  await page.waitForFunction(() => window.fasciaViewer && window.fasciaViewer.ready, { timeout: 120000 });
  await page.click('#play');
  await waitForFrames(page, 1, 120000);  // the first step is done: time from here
  const start = await page.evaluate(() => ({ frames: window.fasciaViewer.frames, steps: window.fasciaViewer.steps, time: window.fasciaViewer.time, wall: performance.now() }));
  await new Promise((r) => setTimeout(r, 1000 * Number(seconds)));
  const end = await page.evaluate(() => ({ frames: window.fasciaViewer.frames, steps: window.fasciaViewer.steps, time: window.fasciaViewer.time, wall: performance.now() }));
  const wall = (end.wall - start.wall) / 1000;
  console.log(`${scene}: ${((end.frames - start.frames) / wall).toFixed(2)} frames/s, ${((end.steps - start.steps) / wall).toFixed(2)} steps/s, `
    + `${(end.time - start.time).toFixed(3)} s simulated in ${wall.toFixed(1)} s of wall time`);
  if (screenshot) {
    await page.click('#play');  // pause, so the picture is one state
    await waitForFrames(page, 1, 120000);
    await page.screenshot({ path: screenshot });
    console.log(`picture: ${screenshot}`);
  }
} finally {
  await browser.close();
  await stopViewer(viewer);
}
