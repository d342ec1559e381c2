// The page of `fascia view` (python/fascia/viewer.py): draws each body's skinned surface as the
// server streams it, colours it by von Mises stress, displacement or body, and turns a drag on a
// body into a grab spring. Bundled with three.js by esbuild at build time (package.json).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const BODY_COLOURS = [0xc8553d, 0x4f9dde, 0x8bc34a, 0xe0b040, 0xb07cd8, 0x4dd0c4];
// Viridis, sampled at nine points; colours between them are interpolated.
const VIRIDIS = [[0.267, 0.005, 0.329], [0.283, 0.141, 0.458], [0.254, 0.265, 0.530], [0.207, 0.372, 0.553],
  [0.164, 0.471, 0.558], [0.128, 0.567, 0.551], [0.135, 0.659, 0.518], [0.267, 0.749, 0.441],
  [0.478, 0.821, 0.318], [0.741, 0.873, 0.150], [0.993, 0.906, 0.144]];
const FIELD_UNITS = { von_mises: 'Pa', displacement: 'm' };
const FIELD_TITLES = { von_mises: 'von Mises', displacement: '|u|' };

const canvas = document.getElementById('view');
const ui = {
  play: document.getElementById('play'), step: document.getElementById('step'),
  reset: document.getElementById('reset'), field: document.getElementById('field'),
  fieldBody: document.getElementById('field-body'),
  clock: document.getElementById('clock'), message: document.getElementById('message'),
  legend: document.getElementById('legend'), ramp: document.getElementById('ramp'),
  legendMin: document.getElementById('legend-min'), legendMax: document.getElementById('legend-max'),
  legendTitle: document.getElementById('legend-title'),
};

const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x1d2330);
const camera = new THREE.PerspectiveCamera(35, 1, 1e-4, 1e4);
const controls = new OrbitControls(camera, canvas);
controls.enableDamping = false;
controls.addEventListener('change', () => requestRender());
scene.add(new THREE.HemisphereLight(0xffffff, 0x404858, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
scene.add(sun);

// What the test (python/viewer_page/test_viewer.mjs) and a curious user can read.
const viewer = {
  ready: false, frames: 0, time: 0, steps: 0, playing: false, grabbing: false, status: '',
  bodies: [], errors: [],
  // A body's current centroid on screen, in CSS pixels from the canvas's top left.
  centroidOnScreen(name) {
    const b = viewer.bodies.find((x) => x.name === name);
    if (!b) return null;
    const c = b.centroid().project(camera);
    return { x: (c.x + 1) / 2 * canvas.clientWidth, y: (1 - c.y) / 2 * canvas.clientHeight };
  },
};
window.fasciaViewer = viewer;

let socket = null;
let needsRender = true;  // render() draws only then
let field = ui.field.value;
let framed = false;

function send(command) {
  if (socket && socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify(command));
}

// ---- Messages -----------------------------------------------------------------------------------
// kind (4 ASCII bytes), uint32 JSON length, JSON (padded to 4 bytes), then the listed arrays.
function unpack(buffer) {
  const kind = new TextDecoder().decode(new Uint8Array(buffer, 0, 4));
  const length = new DataView(buffer).getUint32(4, true);
  const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 8, length)));
  const arrays = {};
  let offset = 8 + length;
  for (const [name, type, count] of header.arrays) {
    arrays[name] = type === 'f32' ? new Float32Array(buffer, offset, count) : new Int32Array(buffer, offset, count);
    offset += 4 * count;
  }
  return { kind, header, arrays };
}

function makeBody(info, index, triangles) {
  const geometry = new THREE.BufferGeometry();
  geometry.setIndex(new THREE.BufferAttribute(new Uint32Array(triangles), 1));
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * info.points), 3));
  geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(3 * info.points), 3));
  const material = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide });
  const mesh = new THREE.Mesh(geometry, material);
  mesh.userData.body = info.name;
  scene.add(mesh);
  const body = {
    name: info.name, mesh, colour: new THREE.Color(BODY_COLOURS[index % BODY_COLOURS.length]),
    fields: {}, ranges: {},
    centroid() {
      const p = geometry.attributes.position.array;
      const c = new THREE.Vector3();
      for (let i = 0; i < p.length; i += 3) c.add(new THREE.Vector3(p[i], p[i + 1], p[i + 2]));
      return c.divideScalar(Math.max(1, p.length / 3));
    },
  };
  return body;
}

function onMesh({ header, arrays }) {
  for (const b of viewer.bodies) scene.remove(b.mesh);
  viewer.bodies = header.bodies.map((info, i) => makeBody(info, i, arrays[info.name + '.triangles']));
  // The colour map is for one body, the first by default (stresses of bodies of different
  // stiffness differ by orders of magnitude: one scale would wash the softest out).
  // Bodies with no surface (a tissue inside its organs) are not offered.
  const shown = header.bodies.filter((b) => b.points > 0);
  ui.fieldBody.replaceChildren(new Option('all bodies', '*'), ...shown.map((b) => new Option(b.name, b.name)));
  const stressed = shown.find((b) => b.von_mises);  // shells have no von Mises
  if (!stressed && field === 'von_mises') {
    field = 'displacement';
    ui.field.value = field;
  }
  ui.fieldBody.value = shown.length > 1 ? (stressed ?? shown[0]).name : '*';
  framed = false;
}

function mapped(body) {
  return field !== 'body' && (ui.fieldBody.value === '*' || ui.fieldBody.value === body.name);
}

function onFrame({ header, arrays }) {
  for (const [i, info] of header.bodies.entries()) {
    const body = viewer.bodies[i];
    if (!body || body.name !== info.name) continue;
    const position = body.mesh.geometry.attributes.position;
    position.array.set(arrays[info.name + '.points']);
    position.needsUpdate = true;
    body.mesh.geometry.computeVertexNormals();
    body.mesh.geometry.computeBoundingSphere();
    body.mesh.geometry.computeBoundingBox();
    body.fields.von_mises = arrays[info.name + '.von_mises'];  // undefined for shells
    body.fields.displacement = arrays[info.name + '.displacement'];
    body.ranges.von_mises = info.von_mises;
    body.ranges.displacement = info.displacement;
  }
  Object.assign(viewer, { time: header.time, steps: header.steps, playing: header.playing, status: header.status });
  ui.play.textContent = header.playing ? 'Pause' : 'Play';
  const realTime = header.dt > 0 ? header.steps_per_s * header.dt : 0;  // over the server's rate window
  ui.clock.textContent = `simulated ${header.time.toFixed(3)} s   wall ${header.wall.toFixed(1)} s\n`
    + `${header.steps_per_s.toFixed(1)} steps/s   ${realTime.toFixed(3)} x real time\n`
    + `step ${header.steps}   ${header.status}${header.grab ? '   grabbing' : ''}`;
  if (header.error) showMessage(header.status === 'diverged' ? `${header.error} (the last good state is shown; Reset to go on)` : header.error);
  if (!framed) frameCamera();
  colour();
  viewer.frames += 1;
  viewer.ready = true;
}

function showMessage(text) {
  ui.message.textContent = text;
}

// ---- Colours ------------------------------------------------------------------------------------
function viridis(t) {
  const x = Math.min(1, Math.max(0, t)) * (VIRIDIS.length - 1);
  const i = Math.min(VIRIDIS.length - 2, Math.floor(x));
  const f = x - i;
  return VIRIDIS[i].map((a, k) => a + f * (VIRIDIS[i + 1][k] - a));
}

// [low, high, min, max] of the mapped bodies: the map spans their 2nd to 98th percentiles.
function fieldRange() {
  let lo = Infinity; let hi = -Infinity; let min = Infinity; let max = -Infinity;
  for (const b of viewer.bodies) {
    const r = b.ranges[field];
    if (!r || !mapped(b)) continue;
    min = Math.min(min, r[0]);
    max = Math.max(max, r[1]);
    lo = Math.min(lo, r[2]);
    hi = Math.max(hi, r[3]);
  }
  return Number.isFinite(lo) ? [lo, hi, min, max] : [0, 0, 0, 0];
}

function colour() {
  const [lo, hi, min, max] = field === 'body' ? [0, 0, 0, 0] : fieldRange();
  const span = hi > lo ? hi - lo : 1;
  for (const b of viewer.bodies) {
    const c = b.mesh.geometry.attributes.color;
    const values = b.fields[field];
    for (let i = 0; i < c.count; ++i) {
      const rgb = !mapped(b) || !values ? [b.colour.r, b.colour.g, b.colour.b] : viridis((values[i] - lo) / span);
      c.setXYZ(i, rgb[0], rgb[1], rgb[2]);
    }
    c.needsUpdate = true;
    // With the map on one body, the others are drawn faintly, so that it shows through them.
    const faint = field !== 'body' && !mapped(b);
    b.mesh.material.transparent = faint;
    b.mesh.material.opacity = faint ? 0.3 : 1;
    b.mesh.material.depthWrite = !faint;
  }
  requestRender();
  ui.legend.hidden = field === 'body';
  if (field !== 'body') {
    const unit = FIELD_UNITS[field];
    ui.legendMin.textContent = formatValue(lo, unit) + (min < lo ? ` (min ${formatValue(min, unit)})` : '');
    ui.legendMax.textContent = formatValue(hi, unit) + (max > hi ? ` (max ${formatValue(max, unit)})` : '');
    ui.legendTitle.textContent = FIELD_TITLES[field] + (ui.fieldBody.value === '*' ? '' : `\n${ui.fieldBody.value}`);
  }
}

function formatValue(v, unit) {
  return `${Number(v).toPrecision(3)} ${unit}`;
}

function drawRamp() {
  const ctx = ui.ramp.getContext('2d');
  for (let y = 0; y < ui.ramp.height; ++y) {
    const [r, g, b] = viridis(1 - y / (ui.ramp.height - 1));
    ctx.fillStyle = `rgb(${255 * r},${255 * g},${255 * b})`;
    ctx.fillRect(0, y, 1, 1);
  }
}

// ---- Camera -------------------------------------------------------------------------------------
function frameCamera() {
  const box = new THREE.Box3();
  for (const b of viewer.bodies) box.expandByObject(b.mesh);
  if (box.isEmpty()) return;
  const centre = box.getCenter(new THREE.Vector3());
  const size = Math.max(box.getSize(new THREE.Vector3()).length(), 1e-6);
  const distance = 1.3 * size / (2 * Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2));
  camera.position.copy(centre).add(new THREE.Vector3(0.4, -1, 0.3).normalize().multiplyScalar(distance));
  camera.up.set(0, 0, 1);
  camera.near = size / 1000;
  camera.far = size * 100;
  camera.updateProjectionMatrix();
  controls.target.copy(centre);
  controls.update();
  framed = true;
}

/// Fits the drawing buffer to the canvas; true when it changed.
function resize() {
  const w = canvas.clientWidth; const h = canvas.clientHeight;
  if (canvas.width === Math.floor(w * renderer.getPixelRatio()) && canvas.height === Math.floor(h * renderer.getPixelRatio())) return false;
  renderer.setSize(w, h, false);
  camera.aspect = w / Math.max(1, h);
  camera.updateProjectionMatrix();
  return true;
}

// Drawn on demand (a frame, a camera move, a colour change, a resize): without a GPU the page's
// software WebGL would otherwise take a core from the simulation at 60 frames a second.
function requestRender() { needsRender = true; }

function render() {
  if (resize()) needsRender = true;
  if (needsRender) {
    needsRender = false;
    sun.position.copy(camera.position);
    renderer.render(scene, camera);
  }
  requestAnimationFrame(render);
}

// ---- Grab ---------------------------------------------------------------------------------------
const raycaster = new THREE.Raycaster();
let dragPlane = null;

function pointerRay(event) {
  const r = canvas.getBoundingClientRect();
  const ndc = new THREE.Vector2((event.clientX - r.left) / r.width * 2 - 1, -((event.clientY - r.top) / r.height) * 2 + 1);
  raycaster.setFromCamera(ndc, camera);
  return raycaster.ray;
}

function onPointerDown(event) {
  if (event.button !== 0 || !viewer.ready) return;
  pointerRay(event);
  const hits = raycaster.intersectObjects(viewer.bodies.map((b) => b.mesh), false);
  if (!hits.length) return;  // not on a body: the orbit control has it
  const hit = hits[0];
  const position = hit.object.geometry.attributes.position;
  const corners = [hit.face.a, hit.face.b, hit.face.c].map((k) => new THREE.Vector3().fromBufferAttribute(position, k));
  const barycentric = THREE.Triangle.getBarycoord(hit.point, corners[0], corners[1], corners[2], new THREE.Vector3());
  dragPlane = new THREE.Plane().setFromNormalAndCoplanarPoint(camera.getWorldDirection(new THREE.Vector3()), hit.point);
  send({ cmd: 'grab', body: hit.object.userData.body, triangle: hit.faceIndex, barycentric: barycentric.toArray(), target: hit.point.toArray() });
  viewer.grabbing = true;
  controls.enabled = false;
  canvas.setPointerCapture(event.pointerId);
  event.stopImmediatePropagation();
}

function onPointerMove(event) {
  if (!viewer.grabbing) return;
  const target = pointerRay(event).intersectPlane(dragPlane, new THREE.Vector3());
  if (target) send({ cmd: 'drag', target: target.toArray() });
}

function onPointerUp(event) {
  if (!viewer.grabbing) return;
  viewer.grabbing = false;
  controls.enabled = true;
  send({ cmd: 'release' });
  if (canvas.hasPointerCapture(event.pointerId)) canvas.releasePointerCapture(event.pointerId);
}

// Capture phase: this decides before the orbit control whether a press grabs a body.
canvas.addEventListener('pointerdown', onPointerDown, { capture: true });
canvas.addEventListener('pointermove', onPointerMove);
canvas.addEventListener('pointerup', onPointerUp);
canvas.addEventListener('pointercancel', onPointerUp);

// ---- Controls -----------------------------------------------------------------------------------
ui.play.addEventListener('click', () => send({ cmd: viewer.playing ? 'pause' : 'play' }));
ui.step.addEventListener('click', () => send({ cmd: 'step' }));
ui.reset.addEventListener('click', () => { showMessage(''); send({ cmd: 'reset' }); });
ui.field.addEventListener('change', () => { field = ui.field.value; colour(); });
ui.fieldBody.addEventListener('change', () => colour());
window.addEventListener('keydown', (e) => {
  if (e.code === 'Space' && e.target === document.body) { e.preventDefault(); ui.play.click(); }
});

// ---- Connection ---------------------------------------------------------------------------------
function connect() {
  socket = new WebSocket(`ws://${location.host}/ws`);
  socket.binaryType = 'arraybuffer';
  socket.onopen = () => { ui.clock.textContent = 'connected'; };
  socket.onmessage = (event) => {
    if (typeof event.data === 'string') {
      const message = JSON.parse(event.data);
      if (message.type === 'error') showMessage(message.message);
      return;
    }
    const message = unpack(event.data);
    if (message.kind === 'MESH') onMesh(message);
    else if (message.kind === 'FRAM') onFrame(message);
  };
  socket.onclose = () => {
    ui.clock.textContent = 'disconnected: is `fascia view` still running? (reload to reconnect)';
    viewer.ready = false;
  };
}

drawRamp();
connect();
render();
