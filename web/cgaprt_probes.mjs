// cgaprt probe volumes in three.js: builds a LightProbeGridWebGL (three 0.187's addon) from a file
// written by cgaprt (cgaprt.render.probe_web.save_three_probes, or `cgaprt bake-probes --three`)
// and relights it for any distant light given as a three SphericalHarmonics3 (y-up, radiance).
//
// Each probe holds a 9 x 9 matrix M' (in three's frame): the probe's radiance SH is M' @ light.
// Three's atlas is seven packed RGBA sub-volumes (nx x ny x 7 * (nz + 2) texels, one padding slice
// at each end of every sub-volume); the reference of the packing is
// cgaprt.render.probe_web.three_atlas. Two ways to relight it:
// - relightProbeGrid, on the CPU (packAtlas, then a texture upload): the reference, and it needs
//   no float render targets;
// - ProbeRelightGPU, on the GPU: M' uploaded once as an R32F texture, then per light one WebGL2
//   fragment pass per atlas slice, built on the generated GLSL (generated/glsl/probe_relight.glsl,
//   from specs/probe_relight.cga, loaded as text at run time), into a float 3-D render target
//   whose texture the grid samples. Same packing as packAtlas.
//
//   import { loadCgaprtProbes, createLightProbeGrid, relightProbeGrid, loadProbeRelightGLSL,
//            ProbeRelightGPU } from './cgaprt_probes.mjs';
//   const probes = await loadCgaprtProbes('probes.three.bin');
//   const grid = createLightProbeGrid(probes, skyProbe.sh);   // a LightProbeGridWebGL
//   scene.add(grid);
//   relightProbeGrid(grid, probes, rotatedSky.sh);            // whenever the light changes, or:
//   const glsl = await loadProbeRelightGLSL('glsl/probe_relight.glsl');
//   const gpu = new ProbeRelightGPU(renderer, grid, probes, glsl);
//   gpu.relight(rotatedSky.sh);                               // whenever the light changes
//
// The file parsing and packing are written by hand; the GPU pass's arithmetic is generated.
import {
	Data3DTexture,
	DataTexture,
	FloatType,
	GLSL3,
	LinearFilter,
	Mesh,
	NearestFilter,
	OrthographicCamera,
	PlaneGeometry,
	RawShaderMaterial,
	RedFormat,
	RGBAFormat,
	Scene,
	WebGL3DRenderTarget,
} from 'three';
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

/** light (see packAtlas) as 27 numbers r0 g0 b0 r1 ... in a new array of the given type. */
function lightArray(light, Type) {
	const coeffs = light.coefficients ?? light;
	const l = new Type(COEFFS * 3);
	for (let j = 0; j < COEFFS; j++) {
		const c = coeffs[j];
		l[3 * j] = c.x ?? c[0];
		l[3 * j + 1] = c.y ?? c[1];
		l[3 * j + 2] = c.z ?? c[2];
	}
	return l;
}

/** The atlas data (Float32Array, RGBA) of the probes relit by light, a SphericalHarmonics3 or an
 * array of 9 [r, g, b] (or {x, y, z}) coefficients. */
export function packAtlas(probes, light, out) {
	const [nx, ny, nz] = probes.resolution;
	const l = lightArray(light, Float64Array);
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

/** Fetches the generated GLSL of the relight (generated/glsl/probe_relight.glsl, or the copy the
 * cgaprt package ships as cgaprt/glsl/probe_relight.glsl) as text. */
export async function loadProbeRelightGLSL(url) {
	const response = await fetch(url);
	if (!response.ok) throw new Error(`cgaprt probes: ${url}: HTTP ${response.status}`);
	return response.text();
}

// One fragment per probe (x, y) of atlas slice (sub, z): sub-volume `sub` holds the floats
// 4 sub .. 4 sub + 3 of the probe's radiance r0 g0 b0 r1 ... b8 0, at most two coefficients.
const RELIGHT_VERT = /* glsl */ `
precision highp float;
in vec3 position;
void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }`;

const RELIGHT_FRAG = (snippet) => /* glsl */ `
precision highp float;
precision highp int;
uniform highp sampler2D u_m;
uniform int u_width;
uniform int u_nx;
uniform int u_ny;
uniform int u_z;
uniform int u_sub;
uniform vec3 u_light[9];
out vec4 f_atlas;
${snippet}
void main() {
	int p = (u_z * u_ny + int(gl_FragCoord.y)) * u_nx + int(gl_FragCoord.x);
	int k = 4 * u_sub / 3;
	vec3 a = cgaprt_probe_relight3(u_m, u_width, (p * 9 + k) * 9, u_light);
	vec3 b = k < 8 ? cgaprt_probe_relight3(u_m, u_width, (p * 9 + k + 1) * 9, u_light) : vec3(0.0);
	float v[6] = float[6](a.x, a.y, a.z, b.x, b.y, b.z);
	int o = 4 * u_sub - 3 * k;
	f_atlas = vec4(v[o], v[o + 1], v[o + 2], v[o + 3]);
}`;

/** The GPU relight of a grid made by createLightProbeGrid: M' goes to the GPU once (an R32F
 * texture `width` texels wide, entry e at (e % width, e / width), as the generated GLSL reads it);
 * relight(light) renders three's atlas into a float WebGL3DRenderTarget and makes it the grid's
 * texture; readAtlas() reads it back in packAtlas's layout; dispose() frees the GPU objects and
 * gives the grid back its CPU texture. glsl: the text of the generated probe_relight.glsl. */
export class ProbeRelightGPU {
	constructor(renderer, grid, probes, glsl, width = 4096) {
		if (!renderer.extensions.has('EXT_color_buffer_float')) {
			throw new Error('cgaprt probes: the GPU relight needs EXT_color_buffer_float');
		}
		if (!glsl.includes('cgaprt_probe_relight3(')) {
			throw new Error('cgaprt probes: glsl is not the generated probe_relight.glsl');
		}
		const [nx, ny, nz] = probes.resolution;
		const max = renderer.capabilities.maxTextureSize;
		const w = Math.min(width, max);
		const m = probes.transfer;
		const rows = Math.ceil(m.length / w);
		if (rows > max) throw new Error(`cgaprt probes: M' needs ${rows} rows of ${w} texels, over ${max}`);
		const flat = new Float32Array(w * rows);
		flat.set(m);
		this.mTexture = new DataTexture(flat, w, rows, RedFormat, FloatType);
		this.mTexture.minFilter = NearestFilter;
		this.mTexture.magFilter = NearestFilter;
		this.mTexture.generateMipmaps = false;
		this.mTexture.needsUpdate = true;
		this.target = new WebGL3DRenderTarget(nx, ny, 7 * (nz + 2), {
			format: RGBAFormat,
			type: FloatType,
			minFilter: LinearFilter,
			magFilter: LinearFilter,
			generateMipmaps: false,
			depthBuffer: false,
		});
		this.material = new RawShaderMaterial({
			glslVersion: GLSL3,
			vertexShader: RELIGHT_VERT,
			fragmentShader: RELIGHT_FRAG(glsl),
			uniforms: {
				u_m: { value: this.mTexture },
				u_width: { value: w },
				u_nx: { value: nx },
				u_ny: { value: ny },
				u_z: { value: 0 },
				u_sub: { value: 0 },
				u_light: { value: new Float32Array(COEFFS * 3) },
			},
			depthTest: false,
			depthWrite: false,
		});
		this.quad = new Mesh(new PlaneGeometry(2, 2), this.material);
		this.quad.frustumCulled = false;
		this.scene = new Scene();
		this.scene.add(this.quad);
		this.camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
		this.renderer = renderer;
		this.grid = grid;
		this.resolution = [nx, ny, nz];
		this.cpuTexture = grid.texture;
	}

	/** Renders the atlas for light (a SphericalHarmonics3 or 9 [r, g, b]) into the grid's texture. */
	relight(light) {
		const { renderer, material } = this;
		const [, , nz] = this.resolution;
		const padded = nz + 2;
		material.uniforms.u_light.value = lightArray(light, Float32Array);
		const previous = renderer.getRenderTarget();
		const layer = renderer.getActiveCubeFace();
		const level = renderer.getActiveMipmapLevel();
		for (let sub = 0; sub < 7; sub++) {
			for (let s = 0; s < padded; s++) {
				material.uniforms.u_sub.value = sub;
				material.uniforms.u_z.value = Math.min(Math.max(s - 1, 0), nz - 1); // padding repeats
				renderer.setRenderTarget(this.target, sub * padded + s);
				renderer.render(this.scene, this.camera);
			}
		}
		renderer.setRenderTarget(previous, layer, level);
		this.grid.texture = this.target.texture;
		return this.grid;
	}

	/** The atlas as rendered, read back: a Float32Array in packAtlas's layout. */
	readAtlas() {
		const [nx, ny, nz] = this.resolution;
		const slice = nx * ny * 4;
		const depth = 7 * (nz + 2);
		const data = new Float32Array(slice * depth);
		const previous = this.renderer.getRenderTarget();
		for (let s = 0; s < depth; s++) {
			this.renderer.setRenderTarget(this.target, s);
			this.renderer.readRenderTargetPixels(this.target, 0, 0, nx, ny, data.subarray(s * slice, (s + 1) * slice));
		}
		this.renderer.setRenderTarget(previous);
		return data;
	}

	dispose() {
		if (this.grid.texture === this.target.texture) this.grid.texture = this.cpuTexture;
		this.target.dispose();
		this.mTexture.dispose();
		this.material.dispose();
		this.quad.geometry.dispose();
	}
}
