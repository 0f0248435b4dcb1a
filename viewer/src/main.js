// The page of `eldyn view`: reads the data eldyn wrote into <script id="eldyn-data">, draws the
// robot at the poses eldyn computed, and offers the toggles, the joint sliders (no run) or the
// playback and the curves (a run). window.eldynView exposes the state to tests.
import * as THREE from 'three';
import uplotCss from 'uplot/dist/uPlot.min.css';
import css from './style.css';
import { createView } from './scene.js';
import { addVisuals } from './geometry.js';
import { addOverlays, groundGrid } from './overlays.js';
import { runPoses, sliderPoses, sampleAt, gridValue } from './poses.js';
import { addPlots } from './plots.js';

// an element with a class or id and optional text
function el(tag, props = {}, text) {
  const e = Object.assign(document.createElement(tag), props);
  if (text !== undefined) e.textContent = text;
  return e;
}

// the page's skeleton: 3-D view and controls on the left, curves on the right (with a run)
function layout(data) {
  document.head.appendChild(el('style', {}, uplotCss + css));
  const app = el('div', { id: 'eldyn-app' });
  const left = el('div', { id: 'eldyn-left' });
  const canvas = el('div', { id: 'eldyn-canvas' });
  canvas.appendChild(el('div', { id: 'eldyn-title' }, `${data.name} (${data.source})`));
  const controls = el('div', { id: 'eldyn-controls' });
  left.append(canvas, controls);
  app.appendChild(left);
  let plots = null;
  if (data.run) { plots = el('div', { id: 'eldyn-plots' }); app.appendChild(plots); }
  document.body.appendChild(app);
  return { canvas, controls, plots };
}

// a checkbox that shows or hides a list of objects
function toggle(controls, label, objects, on, request) {
  const box = el('input', { type: 'checkbox', checked: on });
  const apply = () => { objects.forEach((o) => { o.visible = box.checked; }); request(); };
  box.addEventListener('change', apply);
  const l = el('label');
  l.append(box, ` ${label}`);
  controls.appendChild(l);
  apply();
  return (v) => { box.checked = v; apply(); };
}

// one row: a name, a range input and the value shown
function sliderRow(controls, name, min, max, step, value) {
  const row = el('div', { className: 'eldyn-row' });
  const input = el('input', { type: 'range', min, max, step, value });
  const shown = el('span', { className: 'eldyn-value' });
  row.append(el('span', { className: 'eldyn-joint', title: name }, name), input, shown);
  controls.appendChild(row);
  return { input, shown };
}

// world matrices into the body groups
function place(groups, matrices) {
  matrices.forEach((m, i) => { groups[i + 1].matrix.copy(m); });
}

// no run: a slider per joint over eldyn's grid of its range
function jointSliders(data, ui, groups, view, api) {
  const sl = data.sliders, poses = sliderPoses(data);
  const steps = sl.home.slice();
  const show = () => { place(groups, poses.update(steps)); view.request(); };
  const rows = data.joints.map((name, i) => {
    const r = sliderRow(ui.controls, name, 0, sl.steps - 1, 1, steps[i]);
    const text = () => { r.shown.textContent = gridValue(sl, i, steps[i]).toFixed(4); };
    r.input.addEventListener('input', () => { steps[i] = Number(r.input.value); text(); show(); });
    text();
    return { r, text };
  });
  api.q = () => steps.map((s, i) => gridValue(sl, i, s));
  api.setStep = (i, s) => { steps[i] = s; rows[i].r.input.value = s; rows[i].text(); show(); };
  api.steps = sl.steps;
  show();
}

// a run: play, pause, time slider, speed, and the curves' cursor
function playback(data, ui, groups, view, api) {
  const run = runPoses(data), times = run.times, last = times.length - 1;
  const cursor = addPlots(ui.plots, data.run, times);
  const bar = el('div', { className: 'eldyn-row' });
  const play = el('button', {}, 'play');
  const speed = el('select');
  for (const s of [0.1, 0.25, 0.5, 1, 2, 4]) speed.appendChild(el('option', { value: s, selected: s === 1 }, `${s}×`));
  const slider = el('input', { type: 'range', min: times[0], max: times[last], step: 'any', value: times[0] });
  const shown = el('span', { className: 'eldyn-value' });
  bar.append(play, slider, shown, speed);
  ui.controls.appendChild(bar);
  const matrices = data.bodies.map(() => new THREE.Matrix4());
  let k = 0, t = times[0];
  // the state at time t: the sample at or before it
  const setTime = (value) => {
    t = Math.min(Math.max(value, times[0]), times[last]);
    k = sampleAt(times, t);
    data.bodies.forEach((b, i) => run.matrix(k, i, matrices[i]));
    place(groups, matrices);
    slider.value = t;
    shown.textContent = `${t.toFixed(3)} s`;
    cursor(t);
    view.request();
  };
  slider.addEventListener('input', () => setTime(Number(slider.value)));
  // play at the chosen speed from where the slider is (from the start at the end)
  let playing = false, wall = 0;
  const step = (now) => {
    if (!playing) return;
    setTime(t + (now - wall) / 1000 * Number(speed.value));
    wall = now;
    if (t >= times[last]) { playing = false; play.textContent = 'play'; return; }
    requestAnimationFrame(step);
  };
  play.addEventListener('click', () => {
    playing = !playing;
    play.textContent = playing ? 'pause' : 'play';
    if (t >= times[last]) setTime(times[0]);
    wall = performance.now();
    if (playing) requestAnimationFrame(step);
  });
  Object.assign(api, { setTime, time: () => t, sample: () => k, q: () => run.q(k),
                       samples: times.length, duration: times[last] - times[0] });
  setTime(times[0]);
}

// the whole page
function start() {
  const data = JSON.parse(document.getElementById('eldyn-data').textContent);
  const ui = layout(data);
  const view = createView(ui.canvas, data.length_scale);
  // one group per body (index 0: the root), placed by the world matrices eldyn computed
  const groups = [new THREE.Group(), ...data.bodies.map(() => new THREE.Group())];
  groups.forEach((g) => { g.matrixAutoUpdate = false; view.scene.add(g); });
  const visuals = addVisuals(data, groups);
  const kinds = addOverlays(data, groups);
  const grid = groundGrid(data.length_scale);
  view.scene.add(grid);
  const api = { data, joints: data.joints, visuals: visuals.length };
  const r = view.request;
  api.toggles = {
    visuals: toggle(ui.controls, 'geometry', visuals, true, r),
    frames: toggle(ui.controls, 'frames', kinds.frames, false, r),
    axes: toggle(ui.controls, 'joint axes', kinds.axes, false, r),
    com: toggle(ui.controls, 'centres of mass', kinds.com, false, r),
    boxes: toggle(ui.controls, 'inertia boxes', kinds.boxes, false, r),
    ellipsoids: toggle(ui.controls, 'inertia ellipsoids', kinds.ellipsoids, false, r),
    grid: toggle(ui.controls, 'grid', [grid], true, r),
  };
  if (data.run) playback(data, ui, groups, view, api); else jointSliders(data, ui, groups, view, api);
  // a pose of body i as the page shows it (column-major 4 x 4)
  api.bodyMatrix = (i) => groups[i + 1].matrix.toArray();
  api.render = () => view.renderNow();
  // milliseconds from the start of the navigation to a drawn page
  api.readyMs = performance.now();
  api.ready = true;
  window.eldynView = api;
}

start();
