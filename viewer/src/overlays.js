// What the toggles show on every body, from eldyn's mass properties and joint data (in the
// body frame, written by the library): the body frames, the joint axes, the centres of mass,
// the equivalent-inertia boxes and ellipsoids; and the ground grid.
import * as THREE from 'three';
import { poseMatrix } from './decode.js';

// a translucent solid for the inertia shapes
function ghost(color) {
  return new THREE.MeshStandardMaterial({ color, opacity: 0.35, transparent: true,
                                          depthWrite: false });
}

// the axes of a frame, red x, green y, blue z
function frameAxes(length) {
  return new THREE.AxesHelper(length);
}

// an arrow along the joint axis through the body frame's origin
function jointAxis(b, length) {
  const dir = new THREE.Vector3(...b.axis).normalize();
  const color = b.type === 'prismatic' ? 0xff9900 : 0xff00ff;
  return new THREE.ArrowHelper(dir, new THREE.Vector3(-dir.x, -dir.y, -dir.z).multiplyScalar(length / 2),
                               length, color, length * 0.2, length * 0.1);
}

// a ball at the centre of mass, its volume proportional to the mass
function comBall(b, radius) {
  const r = radius * Math.cbrt(Math.max(b.mass, 1e-6) / b.mass_scale);
  const m = new THREE.Mesh(new THREE.SphereGeometry(r, 16, 12),
                           new THREE.MeshStandardMaterial({ color: 0x111111 }));
  m.position.set(...b.com);
  return m;
}

// a shape of the body's inertia at its centre of mass, along its principal axes
function inertiaShape(b, kind) {
  const holder = new THREE.Group();
  holder.matrixAutoUpdate = false;
  holder.matrix.copy(poseMatrix(b.principal));
  const s = kind === 'box' ? b.box : b.ellipsoid;
  const g = kind === 'box' ? new THREE.BoxGeometry(2 * s[0], 2 * s[1], 2 * s[2])
                           : new THREE.SphereGeometry(1, 24, 16).scale(s[0], s[1], s[2]);
  holder.add(new THREE.Mesh(g, ghost(kind === 'box' ? 0x3388ff : 0xffaa33)));
  return holder;
}

// the overlays of every body under groups[i + 1], each kind in its own list for the toggles
export function addOverlays(data, groups) {
  const L = data.length_scale;
  const kinds = { frames: [], axes: [], com: [], boxes: [], ellipsoids: [] };
  const root = frameAxes(L * 0.3);
  groups[0].add(root);
  kinds.frames.push(root);
  const massScale = Math.max(...data.bodies.map((b) => b.mass), 1e-6);
  data.bodies.forEach((b, i) => {
    const add = (kind, o) => { groups[i + 1].add(o); kinds[kind].push(o); };
    add('frames', frameAxes(L * 0.15));
    add('axes', jointAxis(b, L * 0.3));
    if (b.mass > 0) {
      add('com', comBall({ ...b, mass_scale: massScale }, L * 0.03));
      add('boxes', inertiaShape(b, 'box'));
      add('ellipsoids', inertiaShape(b, 'ellipsoid'));
    }
  });
  return kinds;
}

// the ground grid in the root's x-y plane, at the root's height
export function groundGrid(L) {
  const size = Math.max(1, Math.ceil(4 * L));
  const grid = new THREE.GridHelper(size, size * 10, 0x888888, 0xcccccc);
  grid.rotateX(Math.PI / 2);
  return grid;
}
