// The replay page in Debian's Chromium (software WebGL), driven by playwright-core:
//   node web/tests/replay.mjs URL RUN_DIR   (from web/, so that playwright-core resolves)
// It loads frame 0 with the particle count of frames.csv; the timeline moves to a chosen frame
// whose time and particle count match frames.csv; the water is drawn where the particles are
// (their pixels blue, at the frame's particle radius) and nowhere away from them, and a world's
// first solid likewise (green), which coloured by stress has a range and is green no more; the
// step buttons and play move forward in time; a second page watches at the same time.
import { checkDrawn, colourShares, launch, particlesOf } from './page_checks.mjs';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

const [url, dir] = process.argv.slice(2);
const rows = readFileSync(join(dir, 'frames.csv'), 'utf8').trim().split('\n').slice(1)
  .map((line) => line.split(','))
  .map((c) => ({ frame: Number(c[0]), time: Number(c[1]), particles: Number(c[5]) }));
const fail = (message) => { console.error(`FAIL: ${message}`); process.exit(1); };

const browser = await launch();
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
  const fluid = particlesOf(buffer), solids = particlesOf(buffer, true);
  await page.waitForFunction((f) => document.getElementById('status').dataset.drawn === String(f), rows[k].frame);
  if (process.env.HYDROLINK_SCREENSHOT) await page.screenshot({ path: process.env.HYDROLINK_SCREENSHOT });
  if (Number(s.solidParticles) !== solids.all.length) fail(`${s.solidParticles} solid particles, the frame ${solids.all.length}`);
  if (!fluid.all.length && !solids.all.length) fail('a frame with neither fluid nor solid particles');
  // The particles are drawn at their radius: a world with only solids has one too.
  const radius = new DataView(buffer).getFloat32(16, true);
  if (!(radius > 0)) fail(`particle radius ${radius} in the frame`);
  // Each drawn where its particles are, in a world that has it.
  if (fluid.all.length) checkDrawn(await colourShares(page, fluid.samples, fluid.all), fluid.samples.length, fail);
  if (solids.all.length) {
    checkDrawn(await colourShares(page, solids.samples, solids.all, 'green'), solids.samples.length, fail, 'solid');
    // Coloured by stress instead: the legend gives the range, and the solid is no longer green.
    await page.selectOption('#solid-color-by', 'stress');
    await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
    const legend = await page.$eval('#solids', (el) => el.textContent);
    const top = Number(legend.match(/0 to ([0-9.e+-]+)/)?.[1]);
    console.log(`solids by stress: ${legend}`);
    if (!(top > 0)) fail(`no stress range in the legend: ${legend}`);
    const [[green, seen]] = await colourShares(page, solids.samples, solids.all, 'green');
    console.log(`solids by stress: green at ${green} of ${seen} solid pixels`);
    if (green > 0.1 * seen) fail(`${green} of ${seen} solid pixels still green when coloured by stress`);
    await page.selectOption('#solid-color-by', 'solid');
  }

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
