// The 3-D view: renderer, camera looking at the robot with the root's z up, lights, orbit
// controls; rendering on demand (only when something changed).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

export function createView(container, L) {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xf4f5f7);
  container.appendChild(renderer.domElement);

  // the camera: z up, looking at the robot from the front right
  const camera = new THREE.PerspectiveCamera(40, 1, L * 0.01, L * 100);
  camera.up.set(0, 0, 1);
  camera.position.set(1.5 * L, -1.8 * L, 1.1 * L);
  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x777788, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(3 * L, -2 * L, 5 * L);
  scene.add(sun);

  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(0, 0, 0.35 * L);
  controls.update();

  // a render at the next frame when anything asks for one
  let pending = false;
  const render = () => { pending = false; renderer.render(scene, camera); };
  const request = () => { if (!pending) { pending = true; requestAnimationFrame(render); } };
  controls.addEventListener('change', request);

  // the canvas fills its container
  const resize = () => {
    const w = container.clientWidth, h = container.clientHeight;
    renderer.setSize(w, h);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
    request();
  };
  new ResizeObserver(resize).observe(container);
  resize();
  return { scene, camera, renderer, request, renderNow: render };
}
