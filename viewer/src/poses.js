// The poses shown: every body's world pose as eldyn computed it. With a run, the poses of
// each sample (float32) and the exact q of the CSV (float64); without, the joint transforms
// eldyn tabulated on a grid of each coordinate, chained down the tree (the page multiplies
// eldyn's transforms; it evaluates no joint motion of its own).
import * as THREE from 'three';
import { float32, float64, poseMatrix } from './decode.js';

// the sample shown at time t: the last one at or before t (binary search; t clamped)
export function sampleAt(times, t) {
  let lo = 0, hi = times.length - 1;
  if (t >= times[hi]) return hi;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (times[mid] <= t + 1e-12) lo = mid; else hi = mid - 1;
  }
  return lo;
}

// a run: poses (samples x bodies x 7), q (samples x n), t (samples)
export function runPoses(data) {
  const nb = data.bodies.length, n = data.joints.length;
  const t = float64(data.run.t), q = float64(data.run.q), poses = float32(data.run.poses);
  return {
    times: t,
    // world matrix of body i at sample k
    matrix: (k, i, out) => poseMatrix(poses, (k * nb + i) * 7, out),
    q: (k) => Array.from(q.subarray(k * n, (k + 1) * n)),
  };
}

// the grid of coordinate i: its value at step s
export function gridValue(sl, i, s) {
  return sl.lower[i] + (sl.upper[i] - sl.lower[i]) * s / (sl.steps - 1);
}

// sliders: body i's world matrix = parent's world matrix x eldyn's joint transform at the step
// of body i's coordinate (steps: one per coordinate)
export function sliderPoses(data) {
  const sl = data.sliders, nb = data.bodies.length;
  const local = float32(sl.local);
  const world = data.bodies.map(() => new THREE.Matrix4());
  const m = new THREE.Matrix4();
  return {
    update(steps) {
      data.bodies.forEach((b, i) => {
        poseMatrix(local, ((i * sl.steps) + steps[sl.body_coordinate[i]]) * 7, m);
        if (b.parent < 0) world[i].copy(m); else world[i].multiplyMatrices(world[b.parent], m);
      });
      return world;
    },
    nb,
  };
}
