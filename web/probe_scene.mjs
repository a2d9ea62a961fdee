// A three.js scene lit only by cgaprt probes (web/probe_scene.html; driven by
// tests/python/test_probes_chromium.py through playwright). Everything is in three's y-up frame.
//
// What is configured, so that a pixel is exactly albedo / pi * (three's probe-grid irradiance):
// MeshLambertMaterial (diffuse only, no emissive, no maps), no lights but the LightProbeGridWebGL
// (no ambient, no LightProbe, no environment, no background), NoToneMapping, linear output
// (LinearSRGBColorSpace) on an 8-bit canvas without antialiasing or dithering. The geometry pass
// writes each pixel's world position and normal (interpolated, normalised: what three's shader
// reads) into a float target, with the same vertex transform.
//
// window.cgaprtScene:
//   setup({ probes, light, size, camera, albedo, floor, spheres })
//                                           probes: URL of a cgaprt three.js probe file; light: 27
//                                           floats (SphericalHarmonics3.toArray()); camera:
//                                           { position, target, fov }; floor: [x0, z0, x1, z1] at
//                                           y = 0; spheres: [{ center, radius }]
//   render()                                { width, height, color (RGBA8), position, normal
//                                           (RGBA float32) }, each base64, rows bottom first
//   setLight(light)                         relights the grid from M for a new light (27 floats)
//   setRotor(w, x, y, z)                    relights the grid from M for the light of setup or
//                                           setLight turned by a cgaprt rotor (z-up,
//                                           web/sh_rotate.mjs), on the CPU or, after useGPU, the GPU
//   useGPU(glsl)                            setLight and setRotor relight by ProbeRelightGPU from
//                                           now on (until setup or bake); glsl: the URL of the
//                                           generated probe_relight.glsl
//   atlas()                                 the grid's atlas (RGBA float32, base64) as three
//                                           samples it: the CPU texture's data, or read back
//   floorIrradiance({ rect, size })         three's shader on a white floor seen from above:
//                                           { irradiance (RGBA float32, pi * pixel), position }
//   bake({ vertices, normals, albedo, light, options })
//                                           replaces the grid by three's own GPU bake
//                                           (web/probe_bake.mjs) of the given triangles
import {
	Color,
	FloatType,
	LinearSRGBColorSpace,
	Mesh,
	MeshLambertMaterial,
	NoToneMapping,
	OrthographicCamera,
	PerspectiveCamera,
	PlaneGeometry,
	Scene,
	ShaderMaterial,
	SphereGeometry,
	SphericalHarmonics3,
	WebGLRenderer,
	WebGLRenderTarget,
} from 'three';
import {
	createLightProbeGrid,
	loadCgaprtProbes,
	loadProbeRelightGLSL,
	ProbeRelightGPU,
	relightProbeGrid,
} from './cgaprt_probes.mjs';
import { bakeThreeGrid } from './probe_bake.mjs';
import { rotateSH } from './sh_rotate.mjs';

const canvas = document.getElementById('view');
const renderer = new WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
renderer.outputColorSpace = LinearSRGBColorSpace;
renderer.toneMapping = NoToneMapping;
renderer.setPixelRatio(1);
renderer.setClearColor(0x000000, 0);

const geometryMaterial = new ShaderMaterial({
	uniforms: { mode: { value: 0 } },
	vertexShader: /* glsl */ `
		varying vec3 vWorld;
		varying vec3 vWorldNormal;
		void main() {
			vWorld = ( modelMatrix * vec4( position, 1.0 ) ).xyz;
			vWorldNormal = mat3( modelMatrix ) * normal;
			vec4 mvPosition = modelViewMatrix * vec4( position, 1.0 );
			gl_Position = projectionMatrix * mvPosition;
		}`,
	fragmentShader: /* glsl */ `
		uniform int mode;
		varying vec3 vWorld;
		varying vec3 vWorldNormal;
		void main() {
			gl_FragColor = vec4( mode == 0 ? vWorld : normalize( vWorldNormal ), 1.0 );
		}`,
});

const state = { scene: null, camera: null, grid: null, probes: null, light: null, size: null, gpu: null };

function base64(typed) {
	const bytes = new Uint8Array(typed.buffer, typed.byteOffset, typed.byteLength);
	let s = '';
	for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
	return btoa(s);
}

function lambert(albedo) {
	return new MeshLambertMaterial({ color: new Color().setRGB(albedo, albedo, albedo, LinearSRGBColorSpace) });
}

function floorMesh([x0, z0, x1, z1], material) {
	const mesh = new Mesh(new PlaneGeometry(x1 - x0, z1 - z0), material);
	mesh.rotation.x = -Math.PI / 2; // the plane's +z normal becomes +y
	mesh.position.set((x0 + x1) / 2, 0, (z0 + z1) / 2);
	return mesh;
}

/** Position and normal passes of scene through camera, into float targets of the given size. */
function geometryPasses(scene, camera, [w, h]) {
	const target = new WebGLRenderTarget(w, h, { type: FloatType });
	const out = {};
	scene.overrideMaterial = geometryMaterial;
	for (const [mode, name] of [[0, 'position'], [1, 'normal']]) {
		geometryMaterial.uniforms.mode.value = mode;
		renderer.setRenderTarget(target);
		renderer.clear();
		renderer.render(scene, camera);
		const data = new Float32Array(w * h * 4);
		renderer.readRenderTargetPixels(target, 0, 0, w, h, data);
		out[name] = base64(data);
	}
	scene.overrideMaterial = null;
	renderer.setRenderTarget(null);
	target.dispose();
	return out;
}

function dropGPU() {
	state.gpu?.dispose();
	state.gpu = null;
}

async function setup({ probes, light, size, camera, albedo, floor, spheres }) {
	dropGPU();
	state.probes = await loadCgaprtProbes(probes);
	state.light = new SphericalHarmonics3().fromArray(light);
	state.grid = createLightProbeGrid(state.probes, state.light);
	state.size = size;
	renderer.setSize(size[0], size[1], false);
	const scene = new Scene();
	scene.add(state.grid);
	const material = lambert(albedo);
	scene.add(floorMesh(floor, material));
	for (const { center, radius } of spheres) {
		const mesh = new Mesh(new SphereGeometry(radius, 48, 32), material);
		mesh.position.set(...center);
		scene.add(mesh);
	}
	const cam = new PerspectiveCamera(camera.fov, size[0] / size[1], 0.01, 100);
	cam.position.set(...camera.position);
	cam.lookAt(...camera.target);
	state.scene = scene;
	state.camera = cam;
}

function render() {
	const [w, h] = state.size;
	renderer.setRenderTarget(null);
	renderer.render(state.scene, state.camera);
	const gl = renderer.getContext();
	const color = new Uint8Array(w * h * 4);
	gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, color);
	return { width: w, height: h, color: base64(color), ...geometryPasses(state.scene, state.camera, state.size) };
}

function relightGrid(light) {
	if (state.gpu) state.gpu.relight(light);
	else relightProbeGrid(state.grid, state.probes, light);
}

function setLight(light) {
	state.light = new SphericalHarmonics3().fromArray(light);
	relightGrid(state.light);
}

function setRotor(w, x, y, z) {
	relightGrid(rotateSH(state.light, w, x, y, z));
}

async function useGPU(glsl) {
	dropGPU();
	state.gpu = new ProbeRelightGPU(renderer, state.grid, state.probes, await loadProbeRelightGLSL(glsl));
}

function atlas() {
	return base64(state.gpu ? state.gpu.readAtlas() : state.grid.texture.image.data);
}

/** three's shader (the current grid) on a white floor over rect [x0, z0, x1, z1] (y = 0), seen
 * straight down by an orthographic camera: pi * pixel is the irradiance three computes. */
function floorIrradiance({ rect, size }) {
	const [x0, z0, x1, z1] = rect;
	const [w, h] = size;
	const home = state.grid.parent;
	const scene = new Scene();
	scene.add(state.grid);
	scene.add(floorMesh(rect, lambert(1)));
	const camera = new OrthographicCamera(x0 - (x0 + x1) / 2, x1 - (x0 + x1) / 2, (z1 - z0) / 2, (z0 - z1) / 2, 0.1, 10);
	camera.position.set((x0 + x1) / 2, 5, (z0 + z1) / 2);
	camera.up.set(0, 0, -1);
	camera.lookAt((x0 + x1) / 2, 0, (z0 + z1) / 2);
	const target = new WebGLRenderTarget(w, h, { type: FloatType });
	renderer.setRenderTarget(target);
	renderer.clear();
	renderer.render(scene, camera);
	const data = new Float32Array(w * h * 4);
	renderer.readRenderTargetPixels(target, 0, 0, w, h, data);
	renderer.setRenderTarget(null);
	target.dispose();
	for (let i = 0; i < data.length; i += 4) for (let c = 0; c < 3; c++) data[i + c] *= Math.PI;
	const { position } = geometryPasses(scene, camera, size);
	if (home) home.add(state.grid);
	return { width: w, height: h, irradiance: base64(data), position };
}

function bake({ vertices, normals, albedo, light, options }) {
	dropGPU();
	const home = state.grid.parent;
	state.grid = bakeThreeGrid(renderer, state.probes, { vertices, normals, albedo, light, options });
	if (home) {
		home.children.filter((c) => c.isLightProbeGrid).forEach((c) => home.remove(c));
		home.add(state.grid);
	}
}

window.cgaprtScene = { setup, render, setLight, setRotor, useGPU, atlas, floorIrradiance, bake };
