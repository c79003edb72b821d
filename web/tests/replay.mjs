// The replay page in Debian's Chromium (software WebGL), driven by playwright-core:
//   node web/tests/replay.mjs URL RUN_DIR   (from web/, so that playwright-core resolves)
// It loads frame 0 with the particle count of frames.csv; the timeline moves to a chosen frame
// whose time and particle count match frames.csv; the water is drawn where the particles are
// (their pixels blue) and nowhere away from them; the step buttons and play move forward in time; a
// second page watches at the same time.
import { chromium } from 'playwright-core';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

const [url, dir] = process.argv.slice(2);
const rows = readFileSync(join(dir, 'frames.csv'), 'utf8').trim().split('\n').slice(1)
  .map((line) => line.split(','))
  .map((c) => ({ frame: Number(c[0]), time: Number(c[1]), particles: Number(c[5]) }));
const fail = (message) => { console.error(`FAIL: ${message}`); process.exit(1); };

const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--no-first-run', '--disable-quic'],
});
try {
  // HYDROLINK_VIEWPORT (WIDTHxHEIGHT) and HYDROLINK_SCREENSHOT (a PNG of the chosen frame) make
  // the picture in docs/viewer.md.
  const [width, height] = (process.env.HYDROLINK_VIEWPORT || '640x480').split('x').map(Number);
  const page = await browser.newPage({ viewport: { width, height } });
  page.on('pageerror', (e) => fail(`page error: ${e.message}`));
  const status = async () => page.$eval('#status', (s) => ({ ...s.dataset, text: s.textContent }));
  const waitFrame = (frame) => page.waitForFunction(
    (f) => document.getElementById('status').dataset.frame === String(f), frame, { timeout: 30000 });

  await page.goto(url);
  await waitFrame(rows[0].frame);
  let s = await status();
  console.log(`frame 0: ${s.text}`);
  if (Number(s.particles) !== rows[0].particles) fail(`${s.particles} particles, frames.csv ${rows[0].particles}`);

  const k = Math.floor(rows.length / 2);
  await page.$eval('#timeline', (el, v) => { el.value = String(v); el.dispatchEvent(new Event('input')); }, k);
  await waitFrame(rows[k].frame);
  s = await status();
  console.log(`timeline to ${k}: ${s.text}`);
  if (Math.abs(Number(s.time) - rows[k].time) > 1e-9) fail(`time ${s.time}, frames.csv ${rows[k].time}`);
  if (Number(s.particles) !== rows[k].particles) fail(`${s.particles} particles, frames.csv ${rows[k].particles}`);

  // The frame's particles, from the server, projected by the page's camera.
  const buffer = await (await fetch(new URL(`/api/frame/${rows[k].frame}`, url))).arrayBuffer();
  const n = new DataView(buffer).getUint32(4, true);
  const x = new Float32Array(buffer, 32, 3 * n);
  const all = [];
  for (let i = 0; i < n; ++i) all.push([x[3 * i], x[3 * i + 1], x[3 * i + 2]]);
  const samples = all.filter((_, i) => i % Math.max(1, Math.floor(n / 300)) === 0);
  await page.waitForFunction((f) => document.getElementById('status').dataset.drawn === String(f), rows[k].frame);
  if (process.env.HYDROLINK_SCREENSHOT) await page.screenshot({ path: process.env.HYDROLINK_SCREENSHOT });
  const shares = await page.evaluate(([inside, every]) => {
    const gl = document.querySelector('canvas');
    const copy = document.createElement('canvas');
    copy.width = gl.width; copy.height = gl.height;
    const c = copy.getContext('2d');
    c.drawImage(gl, 0, 0);
    const scale = gl.width / window.innerWidth;
    const isBlue = (u, v) => {
      const d = c.getImageData(Math.floor(u * scale), Math.floor(v * scale), 1, 1).data;
      return d[2] - d[0] > 25;
    };
    // The box on screen that holds every particle, and the sampled particles' pixels.
    let box = [Infinity, Infinity, -Infinity, -Infinity];
    for (const p of every) {
      const [u, v] = window.hydrolinkView.project(...p);
      box = [Math.min(box[0], u), Math.min(box[1], v), Math.max(box[2], u), Math.max(box[3], v)];
    }
    let blue = 0, seen = 0;
    for (const p of inside) {
      const [u, v] = window.hydrolinkView.project(...p);
      if (u < 0 || v < 0 || u >= window.innerWidth || v >= window.innerHeight - 50) continue;
      ++seen;
      blue += isBlue(u, v);
    }
    // A grid over the canvas (but the bars) outside that box, a margin of 20 px around it.
    let outsideBlue = 0, outside = 0;
    for (let v = 40; v < window.innerHeight - 50; v += 10)
      for (let u = 0; u < window.innerWidth - 120; u += 10)
        if (u < box[0] - 20 || u > box[2] + 20 || v < box[1] - 20 || v > box[3] + 20) {
          ++outside;
          outsideBlue += isBlue(u, v);
        }
    return [[blue, seen], [outsideBlue, outside]];
  }, [samples, all]);
  console.log(`blue at ${shares[0][0]} of ${shares[0][1]} particle pixels, ${shares[1][0]} of ${shares[1][1]} pixels away from the water`);
  if (shares[0][1] < 0.5 * samples.length || shares[0][0] < 0.9 * shares[0][1]) fail('the water is not drawn where the particles are');
  if (shares[1][1] < 100 || shares[1][0] > 0.01 * shares[1][1]) fail('water drawn away from the water');

  await page.click('#forward');
  await waitFrame(rows[k + 1].frame);
  await page.click('#back');
  await waitFrame(rows[k].frame);
  console.log('step forward and back: ok');

  const other = await browser.newPage({ viewport: { width: 320, height: 240 } });
  await other.goto(url);
  await other.waitForFunction(() => document.getElementById('status').dataset.frame === '0', null, { timeout: 30000 });
  console.log('a second page watches at the same time');

  await page.click('#play');
  await page.waitForFunction((t) => Number(document.getElementById('status').dataset.time) > t,
    rows[k].time, { timeout: 30000 });
  s = await status();
  console.log(`play: ${s.text}`);
  console.log('PASS');
} finally {
  await browser.close();
}
