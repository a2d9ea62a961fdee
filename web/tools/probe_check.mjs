// Runs web/cgaprt_probes.mjs under node on a probe file cgaprt wrote (tests/python/test_probes_three.py
// compares the numbers). Reads a JSON job on stdin: { "file": PATH, "light": [27 floats, three's
// SphericalHarmonics3.toArray()], "probes": [[jx, jy, jz], ...], "normals": [[x, y, z], ...] }.
// Prints { "resolution", "image": [w, h, d], "box": [min, max], "atlas": [...floats],
// "positions": getProbePosition of each probe, "irradiance": three's shader formula
// (lightprobes_pars_fragment) on the probe's unpacked texels at each normal }.
import fs from 'node:fs';
import { SphericalHarmonics3, Vector3 } from 'three';
import { createLightProbeGrid, parseCgaprtProbes, relightProbeGrid } from '../cgaprt_probes.mjs';

const job = JSON.parse(fs.readFileSync(0, 'utf8'));
const bytes = fs.readFileSync(job.file);
const probes = parseCgaprtProbes(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength));
const sh = new SphericalHarmonics3().fromArray(job.light);
const dark = new SphericalHarmonics3();
const grid = createLightProbeGrid(probes, dark);
relightProbeGrid(grid, probes, sh);  // the relight path, over the first packing
const { width, height, depth, data } = grid.texture.image;
const [nx, ny, nz] = probes.resolution;
const texel = (x, y, s) => Array.from(data.subarray(((s * height + y) * width + x) * 4, ((s * height + y) * width + x) * 4 + 4));
const irradiance = job.probes.map(([jx, jy, jz], k) => {
	const s = [0, 1, 2, 3, 4, 5, 6].map((t) => texel(jx, jy, t * (nz + 2) + 1 + jz));
	const c = [s[0].slice(0, 3), [s[0][3], s[1][0], s[1][1]], [s[1][2], s[1][3], s[2][0]], s[2].slice(1, 4),
		s[3].slice(0, 3), [s[3][3], s[4][0], s[4][1]], [s[4][2], s[4][3], s[5][0]], s[5].slice(1, 4), s[6].slice(0, 3)];
	const [x, y, z] = job.normals[k];
	const f = [0.886227, 2 * 0.511664 * y, 2 * 0.511664 * z, 2 * 0.511664 * x, 2 * 0.429043 * x * y,
		2 * 0.429043 * y * z, 0.743125 * z * z - 0.247708, 2 * 0.429043 * x * z, 0.429043 * (x * x - y * y)];
	return [0, 1, 2].map((ch) => c.reduce((acc, ci, i) => acc + ci[ch] * f[i], 0));
});
const positions = job.probes.map(([jx, jy, jz]) => grid.getProbePosition(jx, jy, jz, new Vector3()).toArray());
process.stdout.write(JSON.stringify({
	resolution: grid.resolution.toArray(),
	image: [width, height, depth],
	box: [grid.boundingBox.min.toArray(), grid.boundingBox.max.toArray()],
	atlas: Array.from(data),
	positions,
	irradiance,
}));
