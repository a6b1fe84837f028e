// The page script of a run's view: reads the run the page carries (a JSON script element),
// draws the crane in 3D from its visual positions, plays it back, and links the plots and
// the animation time. Bundled with three.js and uPlot into one script by build.mjs; the
// Rust side (crane_sim::view) inlines it into each page, so the page needs no network.
//
// window.craneView is the page's state for scripts and tests: the time shown, the drawn
// positions of the points (read back from the scene's own objects), play and pause.

import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import uPlot from "uplot";

const run = JSON.parse(document.getElementById("crane-run").textContent);
const frames = run.frames;
const pointCount = run.scene.points.length;
const frameCount = frames.t.length;
const t0 = frames.t[0];
const t1 = frames.t[frameCount - 1];

// ---- time ------------------------------------------------------------------------------

const state = { time: t0, playing: false, speed: 1, listeners: [] };

/** The index of the last frame at or before `time`. */
function frameAt(time) {
  let lo = 0;
  let hi = frameCount - 1;
  if (time >= frames.t[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (frames.t[mid] <= time) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** The positions of every point at `time`, linear between the two frames around it. */
function positionsAt(time) {
  const i = frameAt(time);
  const j = Math.min(i + 1, frameCount - 1);
  const span = frames.t[j] - frames.t[i];
  const w = span > 0 ? Math.min(Math.max((time - frames.t[i]) / span, 0), 1) : 0;
  const out = [];
  for (let k = 0; k < pointCount; k++) {
    const a = (i * pointCount + k) * 3;
    const b = (j * pointCount + k) * 3;
    out.push(
      new THREE.Vector3(
        frames.xyz[a] + w * (frames.xyz[b] - frames.xyz[a]),
        frames.xyz[a + 1] + w * (frames.xyz[b + 1] - frames.xyz[a + 1]),
        frames.xyz[a + 2] + w * (frames.xyz[b + 2] - frames.xyz[a + 2]),
      ),
    );
  }
  return out;
}

function setTime(time) {
  state.time = Math.min(Math.max(Number(time), t0), t1);
  for (const listener of state.listeners) listener(state.time);
}

// ---- the scene -------------------------------------------------------------------------

const canvasHolder = document.getElementById("scene");
const status = document.getElementById("scene-status");
let renderer = null;
try {
  renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
} catch (error) {
  status.textContent = `3D view unavailable: this browser gives no WebGL context (${error.message}). The plots and claims below still work.`;
}

const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f6f8);
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 1e5);
camera.up.set(0, 0, 1);
scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.5);
sun.position.set(1, -2, 3);
scene.add(sun);

// bounds of everything drawn over the whole run, to frame the camera and size the floor
const lower = new THREE.Vector3(Infinity, Infinity, Infinity);
const upper = new THREE.Vector3(-Infinity, -Infinity, -Infinity);
for (let a = 0; a < frames.xyz.length; a += 3) {
  const v = new THREE.Vector3(frames.xyz[a], frames.xyz[a + 1], frames.xyz[a + 2]);
  lower.min(v);
  upper.max(v);
}
const centre = lower.clone().add(upper).multiplyScalar(0.5);
const size = Math.max(upper.clone().sub(lower).length(), 1e-3);

const palette = { beam: 0xe0a000, rope: 0x303030, cable: 0x505050, body: 0x3060c0 };
const material = (kind) =>
  new THREE.MeshStandardMaterial({ color: palette[kind] ?? palette.beam, metalness: 0.1, roughness: 0.6 });

// sizes the model file leaves to the view, as fractions of the scene's extent
const defaultRadius = { beam: 0.012 * size, rope: 0.003 * size, cable: 0.003 * size };
const unitCylinder = new THREE.CylinderGeometry(1, 1, 1, 16);
const links = run.scene.links.map((link) => {
  const mesh = new THREE.Mesh(unitCylinder, material(link.kind));
  mesh.userData = { ...link, radius: link.radius ?? defaultRadius[link.kind] ?? defaultRadius.beam };
  scene.add(mesh);
  return mesh;
});
const bodies = run.scene.bodies.map((body) => {
  const s = body.size ?? { sphere: [0.03 * size], box: [0.06 * size, 0.06 * size, 0.04 * size], cylinder: [0.03 * size, 0.05 * size] }[body.shape];
  let geometry;
  if (body.shape === "sphere") geometry = new THREE.SphereGeometry(s[0], 24, 16);
  else if (body.shape === "cylinder") {
    geometry = new THREE.CylinderGeometry(s[0], s[0], s[1], 24);
    geometry.rotateX(Math.PI / 2); // its axis along z, the vertical of the models
  } else geometry = new THREE.BoxGeometry(s[0], s[1], s[2]);
  const mesh = new THREE.Mesh(geometry, material("body"));
  mesh.userData = body;
  scene.add(mesh);
  return mesh;
});

// the floor: a grid in the x-y plane under the lowest point
const floor = new THREE.GridHelper(size * 1.5, 15, 0x99a3ad, 0xc8d0d8);
floor.rotateX(Math.PI / 2);
floor.position.set(centre.x, centre.y, lower.z - 0.02 * size);
scene.add(floor);
scene.add(new THREE.AxesHelper(0.15 * size));

// the payload's trace, drawn up to the time shown
let trace = null;
if (run.scene.trace !== null) {
  const k = run.scene.trace;
  const path = new Float32Array(frameCount * 3);
  for (let i = 0; i < frameCount; i++) {
    for (let c = 0; c < 3; c++) path[i * 3 + c] = frames.xyz[(i * pointCount + k) * 3 + c];
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.BufferAttribute(path, 3));
  trace = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: 0xc03030 }));
  scene.add(trace);
}

const up = new THREE.Vector3(0, 1, 0);
function placeScene(time) {
  const points = positionsAt(time);
  for (const mesh of links) {
    const a = points[mesh.userData.from];
    const b = points[mesh.userData.to];
    const along = b.clone().sub(a);
    const length = along.length();
    mesh.position.copy(a).add(b).multiplyScalar(0.5);
    mesh.quaternion.setFromUnitVectors(up, length > 0 ? along.divideScalar(length) : up);
    mesh.scale.set(mesh.userData.radius, Math.max(length, 1e-9), mesh.userData.radius);
  }
  for (const mesh of bodies) mesh.position.copy(points[mesh.userData.at]);
  if (trace) trace.geometry.setDrawRange(0, frameAt(time) + 1);
}

let controls = null;
if (renderer) {
  renderer.setPixelRatio(window.devicePixelRatio);
  canvasHolder.appendChild(renderer.domElement);
  const direction = new THREE.Vector3(1.1, -1.6, 0.8).normalize();
    // far enough that the sphere around everything drawn fits the field of view
  const fit = (0.5 * size) / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2));
  camera.position.copy(centre).addScaledVector(direction, 1.05 * fit);
  camera.near = size / 1000;
  camera.far = size * 100;
  controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  controls.update();
  const resize = () => {
    const width = canvasHolder.clientWidth;
    const height = canvasHolder.clientHeight;
    renderer.setSize(width, height);
    camera.aspect = width / Math.max(height, 1);
    camera.updateProjectionMatrix();
  };
  window.addEventListener("resize", resize);
  resize();
}

// ---- playback --------------------------------------------------------------------------

const playButton = document.getElementById("play");
const speedSelect = document.getElementById("speed");
const scrubber = document.getElementById("scrubber");
const clock = document.getElementById("clock");
scrubber.min = String(t0);
scrubber.max = String(t1);
scrubber.step = String((t1 - t0) / Math.max(frameCount - 1, 1));

// real time, or the slowest faster speed that plays the whole run in at most 40 s
const speeds = [0.25, 0.5, 1, 2, 5, 10, 20, 50, 100];
for (const s of speeds) {
  const option = document.createElement("option");
  option.value = String(s);
  option.textContent = `${s}×`;
  speedSelect.appendChild(option);
}
state.speed = speeds.find((s) => s >= 1 && (t1 - t0) / s <= 40) ?? speeds[speeds.length - 1];
speedSelect.value = String(state.speed);
speedSelect.addEventListener("change", () => {
  state.speed = Number(speedSelect.value);
});

function play() {
  if (state.time >= t1) setTime(t0);
  state.playing = true;
  playButton.textContent = "Pause";
}
function pause() {
  state.playing = false;
  playButton.textContent = "Play";
}
playButton.addEventListener("click", () => (state.playing ? pause() : play()));
scrubber.addEventListener("input", () => {
  pause();
  setTime(scrubber.value);
});

state.listeners.push((time) => {
  scrubber.value = String(time);
  clock.textContent = `t = ${time.toFixed(2)} s of ${t1.toFixed(2)} s`;
  placeScene(time);
});

let last = null;
function frame(now) {
  if (state.playing && last !== null) {
    const next = state.time + ((now - last) / 1000) * state.speed;
    setTime(next);
    if (next >= t1) pause();
  }
  last = now;
  if (controls) controls.update();
  if (renderer) renderer.render(scene, camera);
  window.requestAnimationFrame(frame);
}

// ---- plots -----------------------------------------------------------------------------

const colours = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2"];
const plotHolder = document.getElementById("plots");
const plots = run.plots.map((plot) => {
  const box = document.createElement("div");
  box.className = "plot";
  plotHolder.appendChild(box);
  const options = {
    title: `${plot.title} (${plot.unit})`,
    width: 460,
    height: 220,
    scales: { x: { time: false } },
    axes: [{ label: "t (s)" }, { label: plot.unit }],
    series: [{ label: "t" }].concat(
      plot.series.map((s, i) => ({ label: s.label, stroke: colours[i % colours.length], width: 1.5 })),
    ),
    legend: { live: false },
  };
  const chart = new uPlot(options, [plot.t].concat(plot.series.map((s) => s.values)), box);
  const marker = document.createElement("div");
  marker.className = "time-marker";
  chart.over.appendChild(marker);
  chart.over.addEventListener("click", (event) => {
    pause();
    setTime(chart.posToVal(event.offsetX, "x"));
  });
  return { chart, marker };
});
state.listeners.push((time) => {
  for (const { chart, marker } of plots) {
    marker.style.left = `${chart.valToPos(time, "x")}px`;
  }
});

// ---- the page's state, for scripts and tests -------------------------------------------

window.craneView = {
  ready: true,
  webgl: renderer !== null,
  frameCount,
  start: t0,
  end: t1,
  points: run.scene.points.map((p) => p.name),
  get time() {
    return state.time;
  },
  get playing() {
    return state.playing;
  },
  setTime,
  play,
  pause,
  /** The time of drawn frame `i`, where the scene shows the samples as they are. */
  frameTime(i) {
    return frames.t[i];
  },
  /** Shows or hides the crane (links, bodies, trace), leaving the floor and axes. */
  setCraneVisible(visible) {
    for (const mesh of [...links, ...bodies]) mesh.visible = visible;
    if (trace) trace.visible = visible;
  },
  /** Where the scene draws point `name` now: the body at it, or the end of a link. */
  drawnPoint(name) {
    const k = run.scene.points.findIndex((p) => p.name === name);
    if (k < 0) return null;
    const body = bodies.find((mesh) => mesh.userData.at === k);
    if (body) return body.position.toArray();
    const link = links.find((mesh) => mesh.userData.from === k || mesh.userData.to === k);
    if (!link) return positionsAt(state.time)[k].toArray();
    const half = new THREE.Vector3(0, link.scale.y / 2, 0).applyQuaternion(link.quaternion);
    const end = link.userData.to === k ? link.position.clone().add(half) : link.position.clone().sub(half);
    return end.toArray();
  },
};

setTime(t0);
window.requestAnimationFrame(frame);
