// What the viewer's browser test and its measuring script share: start `fascia view`, open its
// page in Debian's chromium (headless, software WebGL), and read a screenshot's pixels.
import { spawn } from 'node:child_process';
import { inflateSync } from 'node:zlib';
import puppeteer from 'puppeteer-core';

/// Starts `fascia view SCENE --port 0 ...args` and resolves with { process, url } once it
/// prints the address it serves; rejects if it exits first or takes longer than `timeoutMs`.
export function startViewer(cli, scene, args = [], timeoutMs = 120000) {
  return new Promise((resolve, reject) => {
    const child = spawn(cli, ['view', scene, '--port', '0', ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
    let output = '';
    const timer = setTimeout(() => { child.kill('SIGKILL'); reject(new Error(`fascia view printed no address in ${timeoutMs} ms:\n${output}`)); }, timeoutMs);
    const onData = (chunk) => {
      output += chunk;
      const m = output.match(/on (http:\/\/[^ ]+\/) /);
      if (m) { clearTimeout(timer); resolve({ process: child, url: m[1], output: () => output }); }
    };
    child.stdout.on('data', onData);
    child.stderr.on('data', (chunk) => { output += chunk; });
    child.on('error', (e) => { clearTimeout(timer); reject(new Error(`cannot start ${cli}: ${e.message}`)); });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`fascia view exited (${code}) before serving:\n${output}`)); });
  });
}

/// Stops the viewer with Ctrl-C (SIGINT), as a user would; resolves with its exit code.
export function stopViewer(viewer, timeoutMs = 20000) {
  return new Promise((resolve) => {
    if (viewer.process.exitCode !== null) { resolve(viewer.process.exitCode); return; }
    const timer = setTimeout(() => { viewer.process.kill('SIGKILL'); resolve('killed'); }, timeoutMs);
    viewer.process.removeAllListeners('exit');
    viewer.process.on('exit', (code, signal) => { clearTimeout(timer); resolve(code ?? signal); });
    viewer.process.kill('SIGINT');
  });
}

export async function launchBrowser(chromium, width = 1000, height = 700) {
  return puppeteer.launch({
    executablePath: chromium,
    headless: true,
    // No GPU here: WebGL through SwiftShader. --no-sandbox: CI runs as root.
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
      `--window-size=${width},${height}`],
    defaultViewport: { width, height },
  });
}

/// Resolves after the page has drawn `count` more frames of the simulation (messages received).
export async function waitForFrames(page, count, timeoutMs = 60000) {
  const start = await page.evaluate(() => window.fasciaViewer.frames);
  await page.waitForFunction((n) => window.fasciaViewer.frames >= n, { timeout: timeoutMs, polling: 50 }, start + count);
  // Two animation frames: the last message is on the canvas.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

// ---- PNG (8-bit RGB or RGBA, not interlaced: what Chromium's screenshots are) -----------------
export function decodePng(buffer) {
  let offset = 8;
  let width = 0; let height = 0; let channels = 0;
  const idat = [];
  while (offset < buffer.length) {
    const length = buffer.readUInt32BE(offset);
    const type = buffer.toString('ascii', offset + 4, offset + 8);
    const data = buffer.subarray(offset + 8, offset + 8 + length);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      const [depth, colourType, interlace] = [data[8], data[9], data[12]];
      if (depth !== 8 || (colourType !== 2 && colourType !== 6) || interlace !== 0) throw new Error('unsupported PNG');
      channels = colourType === 6 ? 4 : 3;
    } else if (type === 'IDAT') idat.push(data);
    offset += 12 + length;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const pixels = Buffer.alloc(height * stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? pixels[y * stride + x - channels] : 0;
      const b = y > 0 ? pixels[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? pixels[(y - 1) * stride + x - channels] : 0;
      let predictor = 0;
      if (filter === 1) predictor = a;
      else if (filter === 2) predictor = b;
      else if (filter === 3) predictor = (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c; const pa = Math.abs(p - a); const pb = Math.abs(p - b); const pc = Math.abs(p - c);
        predictor = pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
      }
      pixels[y * stride + x] = (line[x] + predictor) & 0xff;
    }
  }
  return {
    width, height,
    pixel(x, y) { const i = (Math.round(y) * width + Math.round(x)) * channels; return [pixels[i], pixels[i + 1], pixels[i + 2]]; },
  };
}
