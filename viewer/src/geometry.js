// The visual geometry: primitives and meshes (STL, Collada, OBJ, MuJoCo's compiled triangles),
// each placed at its fixed pose in its body's frame. The meshes come embedded in the page.
import * as THREE from 'three';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { bytes, float32, int32, poseMatrix } from './decode.js';

// a 1 x 1 transparent PNG: what a texture a mesh names becomes (the page reads no files)
const kBlankImage =
  'data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAQAAAC1HAwCAAAAC0lEQVR42mNkYAAAAAYAAjCB0C8AAAAASUVORK5CYII=';

// a loading manager that never reaches the network or the disk
function offlineManager() {
  const manager = new THREE.LoadingManager();
  manager.setURLModifier(() => kBlankImage);
  return manager;
}

// the material of a visual: its colour (rgba), or the mesh's own when it has none
function material(color) {
  const [r, g, b, a] = color || [0.7, 0.7, 0.72, 1];
  return new THREE.MeshStandardMaterial({
    color: new THREE.Color(r, g, b), opacity: a, transparent: a < 1, metalness: 0.1, roughness: 0.6,
  });
}

// a Collada document as an object in its file's own axes (Z-up kept: URDF meshes are in the
// link frame as written), its unit scale applied
function collada(text, manager) {
  const warn = console.warn;
  console.warn = () => {};  // the loader's note on Z-up files is not a problem here
  try {
    const dae = new ColladaLoader(manager).parse(text, '');
    dae.scene.rotation.set(0, 0, 0);
    return dae.scene;
  } finally {
    console.warn = warn;
  }
}

// MuJoCo's compiled mesh: vertices (float32 x 3) and triangles (int32 x 3)
function rawMesh(mesh) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(float32(mesh.vertices), 3));
  g.setIndex(new THREE.BufferAttribute(new Uint32Array(int32(mesh.faces).buffer), 1));
  g.computeVertexNormals();
  return g;
}

// one mesh of the page as a template object (cloned for each visual that uses it)
function meshTemplate(mesh, manager) {
  if (mesh.format === 'stl') {
    const g = new STLLoader(manager).parse(bytes(mesh.data).buffer);
    g.computeVertexNormals();
    return { geometry: g };
  }
  if (mesh.format === 'raw') return { geometry: rawMesh(mesh) };
  const text = new TextDecoder().decode(bytes(mesh.data));
  if (mesh.format === 'dae') return { object: collada(text, manager) };
  if (mesh.format === 'obj') return { object: new OBJLoader(manager).parse(text) };
  throw new Error(`mesh ${mesh.name}: unknown format ${mesh.format}`);
}

// a primitive's geometry, in its frame (cylinders and capsules along z, as URDF and MuJoCo)
function primitive(v) {
  const s = v.size;
  if (v.type === 'box') return new THREE.BoxGeometry(s[0], s[1], s[2]);
  if (v.type === 'sphere') return new THREE.SphereGeometry(s[0], 24, 16);
  if (v.type === 'ellipsoid') {
    const g = new THREE.SphereGeometry(1, 24, 16);
    return g.scale(s[0], s[1], s[2]);
  }
  const g = v.type === 'capsule' ? new THREE.CapsuleGeometry(s[0], s[1], 8, 16)
                                 : new THREE.CylinderGeometry(s[0], s[0], s[1], 24);
  return g.rotateX(Math.PI / 2);
}

// a mesh visual: the template's geometry with the visual's colour, or the Collada/OBJ object
// with its own materials (the visual's colour over them when the URDF gives one)
function meshObject(template, v) {
  if (template.geometry) return new THREE.Mesh(template.geometry, material(v.color));
  const o = template.object.clone(true);
  if (v.color) o.traverse((c) => { if (c.isMesh) c.material = material(v.color); });
  return o;
}

// every visual as an object under `groups[body + 1]` (index 0: the root), at its pose; the
// holders of the visuals (for the toggle)
export function addVisuals(data, groups) {
  const manager = offlineManager();
  const templates = (data.meshes || []).map((m) => meshTemplate(m, manager));
  const holders = [];
  for (const v of data.visuals || []) {
    const o = v.type === 'mesh' ? meshObject(templates[v.mesh], v)
                                : new THREE.Mesh(primitive(v), material(v.color));
    const holder = new THREE.Group();
    holder.matrixAutoUpdate = false;
    holder.matrix.copy(poseMatrix(v.pose));
    if (v.scale) o.scale.multiply(new THREE.Vector3(v.scale[0], v.scale[1], v.scale[2]));
    holder.add(o);
    groups[v.body + 1].add(holder);
    holders.push(holder);
  }
  return holders;
}
