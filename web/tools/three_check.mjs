// Runs three.js's own SH and glTF code on what cgaprt writes (the tests compare the numbers).
// Reads a JSON job on stdin: { "light_probe": <LightProbe JSON>, "webxr": [27 floats],
// "dirs": [[x, y, z], ...] (three's frame), "glb": "FILE.glb" }; every key optional. Prints
// { "probe_at", "probe_irradiance_at", "webxr_at": [[r, g, b], ...], "glb_attributes": { name: [...] } }.
import fs from 'node:fs';
import { LightProbe, ObjectLoader, Vector3 } from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

const job = JSON.parse(fs.readFileSync(0, 'utf8'));
const out = {};
const dirs = (job.dirs ?? []).map(([x, y, z]) => new Vector3(x, y, z));
const evalAt = (sh, fn) => dirs.map((d) => { const c = sh[fn](d, new Vector3()); return [c.x, c.y, c.z]; });

if (job.light_probe) {
  const probe = new ObjectLoader().parse(job.light_probe);  // LightProbe.fromJSON: intensity and sh
  if (!(probe instanceof LightProbe)) throw new Error('ObjectLoader did not return a LightProbe');
  out.probe_intensity = probe.intensity;
  out.probe_at = evalAt(probe.sh, 'getAt');
  out.probe_irradiance_at = evalAt(probe.sh, 'getIrradianceAt');
}
if (job.webxr) {  // as XREstimatedLight does: lightProbe.sh.fromArray(estimate.sphericalHarmonicsCoefficients)
  const probe = new LightProbe();
  probe.sh.fromArray(Float32Array.from(job.webxr));
  out.webxr_at = evalAt(probe.sh, 'getAt');
}
if (job.glb) {
  const data = fs.readFileSync(job.glb);
  const buffer = data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength);
  const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
  const meshes = [];
  gltf.scene.traverse((o) => { if (o.isMesh) meshes.push(o); });
  if (meshes.length === 0) throw new Error('GLTFLoader found no mesh');
  const attrs = {};
  for (const [name, a] of Object.entries(meshes[0].geometry.attributes)) attrs[name] = { itemSize: a.itemSize, array: Array.from(a.array) };
  out.glb_attributes = attrs;
  out.glb_index = Array.from(meshes[0].geometry.index.array);
  out.glb_mesh_extras = meshes[0].userData;
  out.glb_scene_extras = gltf.scene.userData;
}
process.stdout.write(JSON.stringify(out));
