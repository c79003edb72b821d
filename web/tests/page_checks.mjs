// What the browser tests of the viewer share: Debian's Chromium with software WebGL, and the
// pixel check that the water is drawn where its particles are and nowhere else.
import { chromium } from 'playwright-core';

export function launch() {
  return chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--no-first-run', '--disable-quic'],
  });
}

// The particle positions of a frame message (src/hydrolink/view/frame_message.hpp): all of
// them, and about 300 samples.
export function particlesOf(buffer) {
  const n = new DataView(buffer).getUint32(4, true);
  const x = new Float32Array(buffer, 40, 3 * n);
  const all = [];
  for (let i = 0; i < n; ++i) all.push([x[3 * i], x[3 * i + 1], x[3 * i + 2]]);
  const samples = all.filter((_, i) => i % Math.max(1, Math.floor(n / 300)) === 0);
  return { all, samples };
}

// [[blue, seen], [blue, looked at]]: the sampled particles' pixels on the page's canvas, and a
// grid of pixels 20 px or more outside the screen box that holds every particle (the status
// and control bars left out).
export function waterShares(page, samples, all) {
  return page.evaluate(([inside, every]) => {
    const gl = document.querySelector('canvas');
    const copy = document.createElement('canvas');
    copy.width = gl.width; copy.height = gl.height;
    const c = copy.getContext('2d');
    c.drawImage(gl, 0, 0);
    const scale = gl.width / window.innerWidth;
    // Blue over red by more than 15 of 255: the darkest water seen through a see-through wall
    // (two faces) is about 20, the background and the walls themselves 6 to 8.
    const isBlue = (u, v) => {
      const d = c.getImageData(Math.floor(u * scale), Math.floor(v * scale), 1, 1).data;
      return d[2] - d[0] > 15;
    };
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
    let outsideBlue = 0, outside = 0;
    for (let v = 40; v < window.innerHeight - 50; v += 10)
      for (let u = 0; u < window.innerWidth - 120; u += 10)
        if (u < box[0] - 20 || u > box[2] + 20 || v < box[1] - 20 || v > box[3] + 20) {
          ++outside;
          outsideBlue += isBlue(u, v);
        }
    return [[blue, seen], [outsideBlue, outside]];
  }, [samples, all]);
}

// At least half the samples on screen, 90 % of those blue; at most 1 % blue away from them.
export function checkWater(shares, samples, fail) {
  console.log(`blue at ${shares[0][0]} of ${shares[0][1]} particle pixels, ${shares[1][0]} of ${shares[1][1]} pixels away from the water`);
  if (shares[0][1] < 0.5 * samples || shares[0][0] < 0.9 * shares[0][1]) fail('the water is not drawn where the particles are');
  if (shares[1][1] < 100 || shares[1][0] > 0.01 * shares[1][1]) fail('water drawn away from the water');
}
