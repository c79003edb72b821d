// `hydrolink view`: plays a run's frames. /api/frames lists them (frame, time, particles);
// /api/frame/K sends one in the binary layout of src/hydrolink/view/frame_message.hpp. The
// particles are shaded sphere sprites coloured by speed; moving links opaque, static models
// see-through, as `hydrolink render` draws them.
import * as THREE from 'three';
import { OrbitControls } from '/OrbitControls.js';

const status = document.getElementById('status');
const timeline = document.getElementById('timeline');
const playButton = document.getElementById('play');

const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
renderer.setClearColor(0xd0d2d6);
document.body.prepend(renderer.domElement);

const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(40, window.innerWidth / window.innerHeight, 1e-3, 1e4);
camera.up.set(0, 0, 1);  // z up, as in Gazebo
const controls = new OrbitControls(camera, renderer.domElement);
scene.add(new THREE.AmbientLight(0xffffff, 0.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.2);
sun.position.set(-1, -2, 3);
scene.add(sun);

// Sphere sprites: the point's size is the particle's diameter in pixels at its depth.
const particleMaterial = new THREE.ShaderMaterial({
  uniforms: { radius: { value: 0.01 }, pixels: { value: 1 }, top: { value: 1 } },
  vertexShader: `
    attribute float speed;
    uniform float radius, pixels, top;
    varying float s;
    void main() {
      vec4 view = modelViewMatrix * vec4(position, 1.0);
      gl_Position = projectionMatrix * view;
      gl_PointSize = max(1.0, 2.0 * radius * pixels / -view.z);
      s = clamp(speed / top, 0.0, 1.0);
    }`,
  fragmentShader: `
    varying float s;
    vec3 ocean(float t) {  // render/colors.cpp's speed ramp
      vec3 a = vec3(0.03, 0.15, 0.45), b = vec3(0.08, 0.42, 0.80);
      vec3 c = vec3(0.35, 0.75, 0.95), d = vec3(0.70, 0.93, 1.00);
      t *= 3.0;
      return t < 1.0 ? mix(a, b, t) : t < 2.0 ? mix(b, c, t - 1.0) : mix(c, d, t - 2.0);
    }
    void main() {
      vec2 p = 2.0 * gl_PointCoord - 1.0;
      float r2 = dot(p, p);
      if (r2 > 1.0) discard;
      vec3 n = vec3(p.x, -p.y, sqrt(1.0 - r2));
      float light = 0.4 + 0.6 * max(0.0, dot(n, normalize(vec3(-0.35, 0.6, 0.72))));
      gl_FragColor = vec4(ocean(s) * light, 1.0);
    }`,
});
const particleGeometry = new THREE.BufferGeometry();
scene.add(new THREE.Points(particleGeometry, particleMaterial));

const bodyGeometry = { moving: new THREE.BufferGeometry(), fixed: new THREE.BufferGeometry() };
scene.add(new THREE.Mesh(bodyGeometry.moving,
  new THREE.MeshLambertMaterial({ color: 0xe69e4d, side: THREE.DoubleSide })));
scene.add(new THREE.Mesh(bodyGeometry.fixed, new THREE.MeshLambertMaterial({
  color: 0x94949a, transparent: true, opacity: 0.3, depthWrite: false, side: THREE.DoubleSide })));

function decode(buffer) {
  const head = new DataView(buffer);
  const magic = String.fromCharCode(...new Uint8Array(buffer, 0, 4));
  if (magic !== 'HLF1') throw new Error('not a hydrolink frame');
  const n = head.getUint32(4, true), nv = head.getUint32(20, true), nt = head.getUint32(24, true);
  let at = 32;
  const take = (Type, count) => { const a = new Type(buffer, at, count); at += 4 * count; return a; };
  return {
    time: head.getFloat64(8, true), radius: head.getFloat32(16, true),
    positions: take(Float32Array, 3 * n), speed: take(Float32Array, n), phase: take(Uint32Array, n),
    vertices: take(Float32Array, 3 * nv), triangles: take(Uint32Array, 3 * nt), body: take(Int32Array, nt),
  };
}

function showBodies(f) {
  const moving = [], fixed = [];
  for (let t = 0; t < f.body.length; ++t)
    (f.body[t] > 0 ? moving : fixed).push(f.triangles[3 * t], f.triangles[3 * t + 1], f.triangles[3 * t + 2]);
  for (const [geometry, index] of [[bodyGeometry.moving, moving], [bodyGeometry.fixed, fixed]]) {
    geometry.setAttribute('position', new THREE.BufferAttribute(f.vertices, 3));
    geometry.setIndex(index);
    geometry.computeVertexNormals();
    geometry.computeBoundingSphere();  // else three.js culls it with the first, empty one
  }
}

let framed = false, top = 0;
// The first frame sets the camera: the fluid's box from the front left, above.
function frameCamera(f) {
  const box = new THREE.Box3().setFromBufferAttribute(particleGeometry.getAttribute('position'));
  if (box.isEmpty() && f.vertices.length) box.setFromArray(f.vertices);
  const centre = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3()).length();
  camera.position.copy(centre).add(new THREE.Vector3(0.45, -1, 0.55).normalize().multiplyScalar(1.1 * size + 1e-3));
  controls.target.copy(centre);
  controls.update();
  framed = true;
}

function show(f, k) {
  particleGeometry.setAttribute('position', new THREE.BufferAttribute(f.positions, 3));
  particleGeometry.setAttribute('speed', new THREE.BufferAttribute(f.speed, 1));
  particleGeometry.computeBoundingSphere();
  const sorted = Float32Array.from(f.speed).sort();
  top = Math.max(top, sorted.length ? sorted[Math.floor(0.99 * (sorted.length - 1))] : 0, 1e-6);
  particleMaterial.uniforms.top.value = top;
  particleMaterial.uniforms.radius.value = f.radius;
  document.getElementById('hi').textContent = top.toPrecision(3);
  showBodies(f);
  if (!framed) frameCamera(f);
  const n = f.speed.length;
  status.textContent = `t = ${f.time.toFixed(3)} s, ${n} particles, frame ${k + 1} of ${frames.length}`;
  Object.assign(status.dataset, { frame: String(frames[k].frame), time: String(f.time), particles: String(n) });
  dirty = true;
}

let frames = [], current = -1, wanted = 0, loading = false;
async function load() {  // one request at a time; the newest wish wins
  if (loading || wanted === current) return;
  loading = true;
  const k = wanted;
  try {
    const response = await fetch(`/api/frame/${frames[k].frame}`);
    show(decode(await response.arrayBuffer()), k);
    current = k;
  } finally {
    loading = false;
  }
  load();
}

function go(k) {
  wanted = Math.max(0, Math.min(frames.length - 1, k));
  timeline.value = String(wanted);
  load();
}

let playing = false, playhead = 0, last = 0, dirty = true;
controls.addEventListener('change', () => { dirty = true; });
function tick(now) {
  if (playing && frames.length) {
    playhead += (now - last) / 1000 * Number(document.getElementById('speed').value);
    let k = wanted;
    while (k + 1 < frames.length && frames[k + 1].time <= playhead) ++k;
    if (k !== wanted) go(k);
    if (k === frames.length - 1) setPlaying(false);
  }
  last = now;
  controls.update();
  if (dirty) {  // drawn only when something changed: software WebGL is slow, and a page idles
    particleMaterial.uniforms.pixels.value = renderer.domElement.height / (2 * Math.tan(camera.fov * Math.PI / 360));
    renderer.render(scene, camera);
    dirty = false;
    status.dataset.drawn = status.dataset.frame;
  }
  requestAnimationFrame(tick);
}

function setPlaying(on) {
  playing = on;
  if (on) playhead = frames[wanted].time;
  playButton.textContent = on ? 'pause' : 'play';
}

playButton.onclick = () => setPlaying(!playing);
document.getElementById('back').onclick = () => { setPlaying(false); go(wanted - 1); };
document.getElementById('forward').onclick = () => { setPlaying(false); go(wanted + 1); };
timeline.oninput = () => { setPlaying(false); go(Number(timeline.value)); };
window.onresize = () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
  dirty = true;
};

// For tests and scripts: where a world point lands on the canvas, in CSS pixels.
window.hydrolinkView = {
  scene,
  project(x, y, z) {
    const p = new THREE.Vector3(x, y, z).project(camera);
    return [(p.x + 1) / 2 * window.innerWidth, (1 - p.y) / 2 * window.innerHeight];
  },
};

frames = (await (await fetch('/api/frames')).json()).frames;
timeline.max = String(Math.max(0, frames.length - 1));
if (frames.length) go(0);
requestAnimationFrame(tick);
