// The viewer in a real browser (ctest viewer_in_browser): `fascia view` of the test organ
// (organ.yaml: a soft block fixed at its base), Debian's chromium driven by puppeteer-core.
//  - the server: serves the page, refuses every path outside its folder (`..` in all its
//    spellings included), listens on 127.0.0.1 alone, and will not take another address
//    without --allow-remote;
//  - the page: loads with no console error, the canvas shows the organ in its colour where it
//    is and the background around it (read from a screenshot), play advances the simulated
//    time, a drag on the organ moves it the way it is dragged, and it springs back once released.
// Environment: FASCIA_CLI, FASCIA_CHROMIUM, FASCIA_TEST_SCENE (set by python/CMakeLists.txt).
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import { decodePng, launchBrowser, startViewer, stopViewer, waitForFrames } from './browser_support.mjs';

const { FASCIA_CLI: cli, FASCIA_CHROMIUM: chromium, FASCIA_TEST_SCENE: scene } = process.env;
const ORGAN_RGB = [200, 85, 61];  // BODY_COLOURS[0] in main.js
const BACKGROUND_RGB = [29, 35, 48];
let failures = 0;
let checks = 0;

function check(condition, what) {
  checks += 1;
  if (!condition) failures += 1;
  console.log(`${condition ? 'ok  ' : 'FAIL'} ${what}`);
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/// One raw HTTP/1.1 GET (no URL normalisation: the path goes as written); { status, body }.
function rawGet(port, path) {
  return new Promise((resolve, reject) => {
    const socket = net.connect(port, '127.0.0.1', () => socket.write(`GET ${path} HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nConnection: close\r\n\r\n`));
    let data = '';
    socket.setTimeout(10000, () => { socket.destroy(); reject(new Error(`GET ${path}: no answer`)); });
    socket.on('data', (d) => { data += d.toString('latin1'); });
    socket.on('end', () => resolve({ status: Number(data.split(' ')[1]), head: data.split('\r\n\r\n')[0], body: data.split('\r\n\r\n').slice(1).join('\r\n\r\n') }));
    socket.on('error', reject);
  });
}

/// Resolves 'refused' or 'connected' for a TCP connection to host:port.
function tryConnect(host, port) {
  return new Promise((resolve) => {
    const socket = net.connect({ host, port, timeout: 5000 });
    socket.on('connect', () => { socket.destroy(); resolve('connected'); });
    socket.on('timeout', () => { socket.destroy(); resolve('timeout'); });
    socket.on('error', (e) => resolve(e.code === 'ECONNREFUSED' ? 'refused' : e.code));
  });
}

/// The local addresses of the sockets listening on `port`, from /proc/net/tcp and tcp6.
function listeningAddresses(port) {
  const hexPort = port.toString(16).toUpperCase().padStart(4, '0');
  const found = [];
  for (const file of ['/proc/net/tcp', '/proc/net/tcp6']) {
    if (!fs.existsSync(file)) continue;
    for (const line of fs.readFileSync(file, 'utf8').split('\n').slice(1)) {
      const f = line.trim().split(/\s+/);
      if (f.length > 3 && f[3] === '0A' && f[1].endsWith(`:${hexPort}`)) found.push(f[1].split(':')[0]);
    }
  }
  return found;
}

function near(rgb, expected, tolerance) {
  return rgb.every((v, i) => Math.abs(v - expected[i]) <= tolerance);
}
// The organ's colour under the lights: its hue (red well above green and blue), any brightness.
function organColoured([r, g, b]) {
  const [er, eg, eb] = ORGAN_RGB;
  return r > 40 && Math.abs(g / r - eg / er) < 0.12 && Math.abs(b / r - eb / er) < 0.12;
}

async function testServer(port) {
  const index = await rawGet(port, '/');
  check(index.status === 200 && /text\/html/.test(index.head) && index.body.includes('Fascia viewer'), 'GET / serves the page');
  const script = await rawGet(port, '/main.js');
  check(script.status === 200 && /javascript/.test(script.head), 'GET /main.js serves the bundled script');
  for (const path of ['/../CMakeLists.txt', '/../../../../etc/passwd', '/%2e%2e/%2e%2e/etc/passwd', '/..%2f..%2fetc%2fpasswd',
    '/viewer.py', '/../viewer.py', '/..\\viewer.py', '/nothing.js', '//etc/passwd', '/index.html/..']) {
    const r = await rawGet(port, path);
    check(r.status === 404 && !r.body.includes('root:') && !r.body.includes('import'), `GET ${path} is refused (${r.status})`);
  }
  const addresses = listeningAddresses(port);
  check(addresses.length > 0 && addresses.every((a) => a === '0100007F'), `listens on 127.0.0.1 only (${addresses.join(', ') || 'none found'})`);
  // 127.0.0.2 is loopback too, but not the address bound: a server on all interfaces would take it.
  check(await tryConnect('127.0.0.2', port) === 'refused', 'refuses a connection on another address (127.0.0.2)');
}

function testRemoteNeedsAFlag() {
  const r = spawnSync(cli, ['view', scene, '--port', '0', '--host', '0.0.0.0'], { encoding: 'utf8', timeout: 60000 });
  check(r.status === 2 && /--allow-remote/.test(r.stderr), `--host 0.0.0.0 without --allow-remote is refused (exit ${r.status})`);
}

async function testPage(url) {
  const browser = await launchBrowser(chromium);
  const errors = [];
  const page = await browser.newPage();
  try {
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(url, { waitUntil: 'load' });
    await page.waitForFunction(() => window.fasciaViewer && window.fasciaViewer.ready, { timeout: 60000 });
    check(true, 'the page connects and draws the first frame');

    // Colour by body, then read the screenshot at the organ's centre and in a corner.
    await page.select('#field', 'body');
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const shot = decodePng(Buffer.from(await page.screenshot({ type: 'png' })));
    const c = await page.evaluate(() => window.fasciaViewer.centroidOnScreen('organ'));
    let coloured = 0;
    for (let dx = -2; dx <= 2; ++dx) for (let dy = -2; dy <= 2; ++dy) coloured += organColoured(shot.pixel(c.x + 8 * dx, c.y + 8 * dy));
    check(coloured === 25, `the organ's colour around its centre on screen (${coloured}/25 pixels; ${shot.pixel(c.x, c.y)})`);
    check(near(shot.pixel(shot.width - 30, shot.height / 2), BACKGROUND_RGB, 6), `the background beside it (${shot.pixel(shot.width - 30, shot.height / 2)})`);
    await page.select('#field', 'von_mises');
    check(await page.$eval('#legend', (e) => !e.hidden), 'a von Mises colour map shows its legend');

    // Play advances the simulated time.
    const t0 = await page.evaluate(() => window.fasciaViewer.time);
    await page.click('#play');
    await page.waitForFunction((t) => window.fasciaViewer.time > t + 0.1, { timeout: 60000 }, t0);
    const clock = await page.$eval('#clock', (e) => e.textContent);
    check(true, `play advances the simulated time (${clock.split('\n')[0].trim()})`);
    check(/steps\/s/.test(clock) && /wall/.test(clock), 'the clock shows wall time and steps a second');

    // Grab: press on the organ above its centre, drag 120 px to the right, hold.
    const rest = await page.evaluate(() => window.fasciaViewer.centroidOnScreen('organ'));
    const press = { x: rest.x, y: rest.y - 40 };
    await page.mouse.move(press.x, press.y);
    await page.mouse.down();
    for (let k = 1; k <= 12; ++k) { await page.mouse.move(press.x + 10 * k, press.y); await sleep(50); }
    await sleep(3000);
    await waitForFrames(page, 2);
    const pulled = await page.evaluate(() => window.fasciaViewer.centroidOnScreen('organ'));
    const dx = pulled.x - rest.x; const dy = pulled.y - rest.y;
    check(dx > 15 && Math.abs(dy) < 0.5 * dx, `a drag to the right moves the organ right (centroid ${dx.toFixed(1)} px right, ${dy.toFixed(1)} px down)`);
    await page.mouse.up();
    await sleep(4000);
    await waitForFrames(page, 2);
    const back = await page.evaluate(() => window.fasciaViewer.centroidOnScreen('organ'));
    const left = Math.hypot(back.x - rest.x, back.y - rest.y);
    check(left < 0.15 * dx, `released, it springs back (${left.toFixed(1)} px from rest)`);

    // Reset goes back to t = 0.
    await page.click('#reset');
    await page.waitForFunction(() => window.fasciaViewer.time === 0, { timeout: 30000 });
    check(true, 'reset returns to t = 0');
  } catch (e) {
    const state = await Promise.all([page.$eval('#clock', (x) => x.textContent), page.$eval('#message', (x) => x.textContent)]).catch(() => []);
    console.log(`the page when it failed: ${state.join(' | ')}`);
    throw e;
  } finally {
    await browser.close();
  }
  check(errors.length === 0, `no console error${errors.length ? ': ' + errors.join(' | ') : ''}`);
}

async function main() {
  for (const [name, value] of Object.entries({ FASCIA_CLI: cli, FASCIA_CHROMIUM: chromium, FASCIA_TEST_SCENE: scene })) {
    if (!value) throw new Error(`${name} is not set`);
  }
  testRemoteNeedsAFlag();
  const viewer = await startViewer(cli, scene);
  let error = null;
  try {
    const port = Number(new URL(viewer.url).port);
    await testServer(port);
    await testPage(viewer.url);
  } catch (e) {
    error = e;
  } finally {
    const code = await stopViewer(viewer);
    check(code === 0, `Ctrl-C stops the viewer cleanly (exit ${code})`);
  }
  if (error || failures) console.log(`fascia view's output:\n${viewer.output()}`);
  if (error) throw error;
  console.log(`${checks - failures} of ${checks} checks passed`);
  process.exit(failures ? 1 : 0);
}

main().catch((e) => { console.error(e); process.exit(1); });
