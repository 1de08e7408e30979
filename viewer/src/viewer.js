// The 3D view of a taut report: the tube around the curve (coloured by curvature), its struts,
// the surface of a Walker run, and a player over the run's frames. The report embeds its data as
// JSON in <script id="taut-data" type="application/json"> (see src/report/report.cpp); this file
// is bundled with three.js into one script at build time, so the page makes no network request.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { initAtlas } from './atlas.js';

let data = JSON.parse(document.getElementById('taut-data').textContent);
const view = document.getElementById('taut-view');

// Viridis-like colour map on [0, 1].
const STOPS = [
  [0.267, 0.005, 0.329], [0.229, 0.322, 0.546], [0.128, 0.567, 0.551],
  [0.369, 0.789, 0.383], [0.993, 0.906, 0.144],
];
function colourMap(t) {
  const x = Math.min(1, Math.max(0, t)) * (STOPS.length - 1);
  const i = Math.min(STOPS.length - 2, Math.floor(x));
  const f = x - i;
  return STOPS[i].map((a, k) => a + f * (STOPS[i + 1][k] - a));
}

function pointsOf(component) {
  const p = component.points;
  const out = [];
  for (let i = 0; i + 2 < p.length; i += 3) out.push(new THREE.Vector3(p[i], p[i + 1], p[i + 2]));
  return out;
}

// Fraction of arc length at each vertex of a polyline (closing edge included when closed).
function arcFractions(points, closed) {
  const s = [0];
  for (let i = 1; i < points.length; ++i) s.push(s[i - 1] + points[i].distanceTo(points[i - 1]));
  const total = s[s.length - 1] + (closed ? points[points.length - 1].distanceTo(points[0]) : 0);
  return s.map((v) => v / (total || 1));
}

// A tube of the given radius along one component; vertex colours from per-vertex values in [0, 1].
function tubeOf(component, radius, values) {
  const points = pointsOf(component);
  if (points.length < 2) return null;
  const path = new THREE.CatmullRomCurve3(points, component.closed, 'centripetal');
  const segments = Math.min(4000, Math.max(64, points.length * 3));
  const radial = 16;
  const geometry = new THREE.TubeGeometry(path, segments, radius, radial, component.closed);
  const colours = new Float32Array(geometry.attributes.position.count * 3);
  const fractions = arcFractions(points, component.closed);
  let k = 0;
  for (let i = 0; i <= segments; ++i) {
    const u = i / segments;
    let v = 0;
    while (v + 1 < fractions.length && fractions[v + 1] <= u) ++v;
    // Linear between this vertex and the next (the first again at the end of a closed loop).
    const next = v + 1 < fractions.length ? v + 1 : component.closed ? 0 : v;
    const span = (next > v ? fractions[next] : 1) - fractions[v];
    const f = span > 0 ? Math.min(1, (u - fractions[v]) / span) : 0;
    const c = colourMap(values ? (1 - f) * values[v] + f * values[next] : 0.35);
    for (let j = 0; j <= radial; ++j, ++k) colours.set(c, 3 * k);
  }
  geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
  return geometry;
}

const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf7f7f4);
const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
view.appendChild(renderer.domElement);
const controls = new OrbitControls(camera, renderer.domElement);
scene.add(new THREE.HemisphereLight(0xffffff, 0x555566, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
scene.add(sun);

const tubeMaterial = new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.45, metalness: 0.05 });
const plainMaterial = new THREE.MeshStandardMaterial({ color: 0x3b6ea5, roughness: 0.45, metalness: 0.05 });
for (const m of [tubeMaterial, plainMaterial]) m.transparent = true;
const curveGroup = new THREE.Group();
scene.add(curveGroup);

// Curvature of the final curve mapped onto [0, 1] from its minimum to its 95th percentile, so that
// a few sharp vertices do not flatten the rest (frames have none: plain colour).
function curvatureRangeOf(d) {
  const all = [];
  for (const c of d.curve.curvature || []) for (const v of c) if (Number.isFinite(v)) all.push(v);
  if (all.length === 0) return [0, 1];
  all.sort((a, b) => a - b);
  const lo = all[0];
  const hi = all[Math.floor(0.95 * (all.length - 1))];
  return hi > lo ? [lo, hi] : [lo, lo + 1];
}
let curvatureRange = curvatureRangeOf(data);

// The colour legend of the tube: the colour map from the smallest curvature to the 95th
// percentile (brighter is more curved), as thickness / MinRad; hidden when the tube is plain.
const legend = document.createElement('div');
legend.id = 'taut-legend';
legend.style.cssText = 'display:flex;align-items:center;gap:6px;font-size:0.85em;margin:4px 0';
view.insertAdjacentElement('afterend', legend);
function updateLegend(visible) {
  const gradient = STOPS.map((c, i) => `rgb(${c.map((v) => Math.round(255 * v)).join(',')}) ${(100 * i) / (STOPS.length - 1)}%`);
  legend.innerHTML = `<span>tube colour: thickness / MinRad</span><span class="lo">${curvatureRange[0].toFixed(2)}</span>` +
    `<span style="display:inline-block;width:160px;height:12px;border:1px solid #999;background:linear-gradient(to right, ${gradient.join(', ')})"></span>` +
    `<span class="hi">${curvatureRange[1].toFixed(2)}+</span><span>(1 = a kink: curvature radius = tube radius)</span>`;
  legend.style.visibility = visible ? 'visible' : 'hidden';
}
const scaled = (v) => (v - curvatureRange[0]) / (curvatureRange[1] - curvatureRange[0]);

function showCurve(components, curvature, colourByCurvature) {
  for (const mesh of curveGroup.children) mesh.geometry.dispose();
  curveGroup.clear();
  components.forEach((component, index) => {
    const values = curvature && curvature[index] ? curvature[index].map(scaled) : null;
    const geometry = tubeOf(component, data.radius, values);
    if (geometry) curveGroup.add(new THREE.Mesh(geometry, colourByCurvature && values ? tubeMaterial : plainMaterial));
  });
}

function strutGeometry(d) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(d.struts || [], 3));
  return geometry;
}
// Struts lie inside the tube (each joins two points of the core curve): drawn over it, so that
// ticking "struts" shows them without the see-through tube (transparent, as the tube is, so that
// renderOrder puts them after it).
const struts = new THREE.LineSegments(strutGeometry(data), new THREE.LineBasicMaterial({ color: 0xc0392b, depthTest: false, transparent: true }));
struts.renderOrder = 1;
scene.add(struts);

const surface = (() => {
  if (!data.surface) return null;
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(data.surface.vertices, 3));
  geometry.setIndex(data.surface.triangles);
  geometry.computeVertexNormals();
  const material = new THREE.MeshStandardMaterial({
    color: 0xd9c9a3, roughness: 0.8, transparent: true, opacity: 0.55, side: THREE.DoubleSide, depthWrite: false,
  });
  const mesh = new THREE.Mesh(geometry, material);
  scene.add(mesh);
  return mesh;
})();

// Camera framing the final curve (and surface).
function frameCamera() {
  const box = new THREE.Box3();
  for (const c of data.curve.components) for (const p of pointsOf(c)) box.expandByPoint(p);
  if (surface) box.expandByObject(surface);
  const centre = box.getCenter(new THREE.Vector3());
  const size = box.getSize(new THREE.Vector3()).length() + 2 * data.radius;
  camera.position.copy(centre).add(new THREE.Vector3(0.35, -0.55, 0.75).normalize().multiplyScalar(1.2 * size));
  camera.near = size / 100;
  camera.far = size * 20;
  camera.updateProjectionMatrix();
  controls.target.copy(centre);
  sun.position.copy(camera.position);
}
frameCamera();

const ui = {
  struts: document.getElementById('taut-struts'),
  colour: document.getElementById('taut-colour'),
  surface: document.getElementById('taut-surface'),
  slider: document.getElementById('taut-frame'),
  play: document.getElementById('taut-play'),
  label: document.getElementById('taut-frame-label'),
  seeThrough: document.getElementById('taut-see-through'),
};
function setOpacity() {
  for (const m of [tubeMaterial, plainMaterial]) {
    m.opacity = ui.seeThrough.checked ? 0.35 : 1;
    m.depthWrite = !ui.seeThrough.checked;
  }
}
ui.seeThrough.addEventListener('change', setOpacity);
setOpacity();
let frames = data.frames || [];
let lastFrame = frames.length; // slider value frames.length is the final curve

function showFrame(index) {
  const final = index >= lastFrame;
  if (final) showCurve(data.curve.components, data.curve.curvature, ui.colour.checked);
  else showCurve(frames[index].components, null, false);
  updateLegend(final && ui.colour.checked && Boolean(data.curve.curvature));
  struts.visible = final && ui.struts.checked;
  const step = final ? 0 : frames[index].step;
  // Negative steps lead in: the start, then a relaxation before the run's step 0.
  const before = step < 0 ? (index === 0 ? 'start' : `relaxing (${step})`) : null;
  ui.label.textContent = final ? 'final curve' : before || `${data.frame_unit || 'step'} ${step}`;
}

ui.slider.max = String(lastFrame);
ui.slider.value = String(lastFrame);
ui.slider.disabled = frames.length === 0;
ui.play.disabled = frames.length === 0;
ui.slider.addEventListener('input', () => showFrame(Number(ui.slider.value)));
ui.struts.disabled = !(data.struts && data.struts.length);
ui.struts.addEventListener('change', () => showFrame(Number(ui.slider.value)));
ui.colour.disabled = !data.curve.curvature;
ui.colour.addEventListener('change', () => showFrame(Number(ui.slider.value)));
if (surface) ui.surface.addEventListener('change', () => { surface.visible = ui.surface.checked; });
else {  // no surface (a tighten run): no control for it
  ui.surface.disabled = true;
  const label = ui.surface.closest('label');
  if (label) label.style.display = 'none';
}

let timer = null;
ui.play.addEventListener('click', () => {
  if (timer) {
    clearInterval(timer);
    timer = null;
    ui.play.textContent = 'play';
    return;
  }
  if (Number(ui.slider.value) >= lastFrame) ui.slider.value = '0';
  ui.play.textContent = 'pause';
  timer = setInterval(() => {
    const next = Number(ui.slider.value) + 1;
    ui.slider.value = String(next);
    showFrame(next);
    if (next >= lastFrame) ui.play.click();
  }, 80);
});

function resize() {
  const width = view.clientWidth || 640;
  const height = view.clientHeight || 480;
  renderer.setSize(width, height, false);
  camera.aspect = width / height;
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
resize();
showFrame(lastFrame);
controls.addEventListener('change', () => sun.position.copy(camera.position));
renderer.setAnimationLoop(() => {
  controls.update();
  renderer.render(scene, camera);
});
// Another curve in the same view (the atlas page's panels): its data in the report's format.
function show(newData) {
  data = newData;
  curvatureRange = curvatureRangeOf(data);
  struts.geometry.dispose();
  struts.geometry = strutGeometry(data);
  frames = data.frames || [];
  lastFrame = frames.length;
  ui.slider.max = String(lastFrame);
  ui.slider.value = String(lastFrame);
  ui.struts.disabled = !(data.struts && data.struts.length);
  ui.colour.disabled = !data.curve.curvature;
  frameCamera();
  showFrame(lastFrame);
}
initAtlas(show);
document.body.dataset.viewer = 'ready';
