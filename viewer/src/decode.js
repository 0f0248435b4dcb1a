// Decoding of the page's data: base64 blocks into typed arrays, poses into matrices.
import * as THREE from 'three';

// bytes of a base64 string (the browser's own decoder where it has one, else atob)
export function bytes(b64) {
  if (Uint8Array.fromBase64) return Uint8Array.fromBase64(b64);
  const s = atob(b64);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; ++i) out[i] = s.charCodeAt(i);
  return out;
}

// a little-endian float64 block (run times, exact joint positions)
export function float64(b64) {
  return new Float64Array(bytes(b64).buffer);
}

// a little-endian float32 block (poses, curves)
export function float32(b64) {
  return new Float32Array(bytes(b64).buffer);
}

// a little-endian int32 block (mesh faces)
export function int32(b64) {
  return new Int32Array(bytes(b64).buffer);
}

// the matrix of a pose [x, y, z, qx, qy, qz, qw] stored at a[o .. o+6]
export function poseMatrix(a, o = 0, out = new THREE.Matrix4()) {
  const p = new THREE.Vector3(a[o], a[o + 1], a[o + 2]);
  const q = new THREE.Quaternion(a[o + 3], a[o + 4], a[o + 5], a[o + 6]);
  return out.compose(p, q, new THREE.Vector3(1, 1, 1));
}
