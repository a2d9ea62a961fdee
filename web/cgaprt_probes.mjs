// cgaprt probe volumes in three.js: builds a LightProbeGridWebGL (three 0.187's addon) from a file
// written by cgaprt (cgaprt.render.probe_web.save_three_probes, or `cgaprt bake-probes --three`)
// and relights it for any distant light given as a three SphericalHarmonics3 (y-up, radiance).
//
// Each probe holds a 9 x 9 matrix M' (in three's frame): the probe's radiance SH is M' @ light.
// relightProbeGrid recomputes the seven packed RGBA sub-volumes of three's atlas texture
// (nx x ny x 7 * (nz + 2) texels, one padding slice at each end of every sub-volume) on the CPU
// and flags the texture for upload; the reference of the packing is cgaprt.render.probe_web.three_atlas.
//
//   import { loadCgaprtProbes, createLightProbeGrid, relightProbeGrid } from './cgaprt_probes.mjs';
//   const probes = await loadCgaprtProbes('probes.three.bin');
//   const grid = createLightProbeGrid(probes, skyProbe.sh);   // a LightProbeGridWebGL
//   scene.add(grid);
//   relightProbeGrid(grid, probes, rotatedSky.sh);            // whenever the light changes
//
// Written by hand; like the GLSL sampler it should become generated code of cgaprt-gen later.
import { Data3DTexture, FloatType, LinearFilter, RGBAFormat } from 'three';
import { LightProbeGridWebGL } from 'three/addons/lighting/LightProbeGridWebGL.js';

const MAGIC = 'CGAPRTPB';
const COEFFS = 9;

/** Parses a cgaprt three.js probe file (an ArrayBuffer): { header, resolution, center, size, transfer }. */
export function parseCgaprtProbes(buffer) {
	const bytes = new Uint8Array(buffer);
	const magic = new TextDecoder().decode(bytes.subarray(0, 8));
	if (magic !== MAGIC) throw new Error('cgaprt probes: not a cgaprt three.js probe file (bad magic)');
	const length = new DataView(buffer).getUint32(8, true);
	const header = JSON.parse(new TextDecoder().decode(bytes.subarray(12, 12 + length)));
	if (header.format !== 'cgaprt-probes-three' || header.version !== 1) {
		throw new Error(`cgaprt probes: unsupported format ${header.format} ${header.version}`);
	}
	const [nx, ny, nz] = header.resolution;
	const count = nx * ny * nz * COEFFS * COEFFS;
	const start = 12 + length;
	if (buffer.byteLength - start < count * 4) throw new Error('cgaprt probes: file is truncated');
	const transfer = new Float32Array(buffer.slice(start, start + count * 4));
	return { header, resolution: [nx, ny, nz], center: header.center, size: header.size, transfer };
}

/** Fetches and parses a probe file. */
export async function loadCgaprtProbes(url) {
	const response = await fetch(url);
	if (!response.ok) throw new Error(`cgaprt probes: ${url}: HTTP ${response.status}`);
	return parseCgaprtProbes(await response.arrayBuffer());
}

/** The atlas data (Float32Array, RGBA) of the probes relit by light, a SphericalHarmonics3 or an
 * array of 9 [r, g, b] (or {x, y, z}) coefficients. */
export function packAtlas(probes, light, out) {
	const [nx, ny, nz] = probes.resolution;
	const coeffs = light.coefficients ?? light;
	const l = new Float64Array(COEFFS * 3);
	for (let j = 0; j < COEFFS; j++) {
		const c = coeffs[j];
		l[3 * j] = c.x ?? c[0];
		l[3 * j + 1] = c.y ?? c[1];
		l[3 * j + 2] = c.z ?? c[2];
	}
	const padded = nz + 2;
	const slice = nx * ny * 4;
	const data = out ?? new Float32Array(slice * 7 * padded);
	const rad = new Float64Array(28);
	const m = probes.transfer;
	for (let jz = 0; jz < nz; jz++) {
		for (let jy = 0; jy < ny; jy++) {
			for (let jx = 0; jx < nx; jx++) {
				const p = (jz * ny + jy) * nx + jx;
				const base = p * COEFFS * COEFFS;
				for (let i = 0; i < COEFFS; i++) {
					let r = 0, g = 0, b = 0;
					for (let j = 0; j < COEFFS; j++) {
						const w = m[base + i * COEFFS + j];
						r += w * l[3 * j];
						g += w * l[3 * j + 1];
						b += w * l[3 * j + 2];
					}
					rad[3 * i] = r;
					rad[3 * i + 1] = g;
					rad[3 * i + 2] = b;
				}
				rad[27] = 0;
				const texel = (jy * nx + jx) * 4;
				for (let t = 0; t < 7; t++) {
					const slices = [t * padded + 1 + jz];
					if (jz === 0) slices.push(t * padded);
					if (jz === nz - 1) slices.push(t * padded + nz + 1);
					for (const s of slices) {
						const o = s * slice + texel;
						for (let k = 0; k < 4; k++) data[o + k] = rad[4 * t + k];
					}
				}
			}
		}
	}
	return data;
}

/** A LightProbeGridWebGL holding the probes relit by light (see packAtlas), placed and sized as
 * cgaprt baked it (three's y-up frame). */
export function createLightProbeGrid(probes, light) {
	const [nx, ny, nz] = probes.resolution;
	const [w, h, d] = probes.size;
	const grid = new LightProbeGridWebGL(w, h, d, nx, ny, nz);
	grid.position.set(probes.center[0], probes.center[1], probes.center[2]);
	grid.updateBoundingBox();
	const texture = new Data3DTexture(packAtlas(probes, light), nx, ny, 7 * (nz + 2));
	texture.format = RGBAFormat;
	texture.type = FloatType;
	texture.minFilter = LinearFilter;
	texture.magFilter = LinearFilter;
	texture.generateMipmaps = false;
	texture.needsUpdate = true;
	grid.texture = texture;
	return grid;
}

/** Relights a grid made by createLightProbeGrid in place (the texture is re-uploaded). */
export function relightProbeGrid(grid, probes, light) {
	packAtlas(probes, light, grid.texture.image.data);
	grid.texture.needsUpdate = true;
	return grid;
}
