// three's own GPU bake of a probe grid (LightProbeGridWebGL.bake: a cube map rendered at every
// probe, projected to 3-band SH) for the scene cgaprt baked, so that web/probe_scene.mjs can
// compare three's bake with cgaprt's on the same geometry and light.
//
// The distant light is what three can show of it: a sky dome (a large back-faced sphere about the
// grid, far inside the cube cameras' far plane) whose shader emits the light's SH radiance
// sum_i c_i Y_i(s) in the view direction s, three's basis and y-up frame. Probes see it wherever
// their cube maps look out of the scene; surfaces (MeshLambertMaterial, one albedo) are lit only
// by the grid itself: black in pass 0, then each bounce pass reads the previous pass's atlas.
// So three's `bounces: B + 1` is the counterpart of cgaprt's surface bake with B bounces (the
// surfaces' direct sky light comes through the grid, which is where three leaks).
import {
	BackSide,
	BufferGeometry,
	Color,
	Float32BufferAttribute,
	LinearSRGBColorSpace,
	Mesh,
	MeshLambertMaterial,
	Scene,
	ShaderMaterial,
	SphereGeometry,
	Vector3,
} from 'three';
import { LightProbeGridWebGL } from 'three/addons/lighting/LightProbeGridWebGL.js';

const DOME_RADIUS = 50;

function skyDome(light, center) {
	const coefficients = [];
	for (let i = 0; i < 9; i++) coefficients.push(new Vector3(light[3 * i], light[3 * i + 1], light[3 * i + 2]));
	const material = new ShaderMaterial({
		side: BackSide,
		uniforms: { sh: { value: coefficients } },
		vertexShader: /* glsl */ `
			varying vec3 vWorld;
			void main() {
				vWorld = ( modelMatrix * vec4( position, 1.0 ) ).xyz;
				gl_Position = projectionMatrix * modelViewMatrix * vec4( position, 1.0 );
			}`,
		fragmentShader: /* glsl */ `
			uniform vec3 sh[ 9 ];
			varying vec3 vWorld;
			void main() {
				vec3 s = normalize( vWorld - cameraPosition );
				float x = s.x, y = s.y, z = s.z;
				vec3 L = sh[ 0 ] * 0.282095
					+ sh[ 1 ] * 0.488603 * y + sh[ 2 ] * 0.488603 * z + sh[ 3 ] * 0.488603 * x
					+ sh[ 4 ] * 1.092548 * x * y + sh[ 5 ] * 1.092548 * y * z
					+ sh[ 6 ] * 0.315392 * ( 3.0 * z * z - 1.0 ) + sh[ 7 ] * 1.092548 * x * z
					+ sh[ 8 ] * 0.546274 * ( x * x - y * y );
				gl_FragColor = vec4( max( L, vec3( 0.0 ) ), 1.0 );
			}`,
	});
	const dome = new Mesh(new SphereGeometry(DOME_RADIUS, 64, 32), material);
	dome.position.copy(center);
	return dome;
}

/** A LightProbeGridWebGL over the frame of `probes` (a parsed cgaprt file: the same cells),
 * baked by three from triangles (flat arrays of vertices and normals, three's frame), one albedo
 * and the light (27 floats, SphericalHarmonics3.toArray()); options go to grid.bake. */
export function bakeThreeGrid(renderer, probes, { vertices, normals, albedo, light, options }) {
	const [nx, ny, nz] = probes.resolution;
	const [w, h, d] = probes.size;
	const grid = new LightProbeGridWebGL(w, h, d, nx, ny, nz);
	grid.position.set(...probes.center);
	grid.updateBoundingBox();
	const geometry = new BufferGeometry();
	geometry.setAttribute('position', new Float32BufferAttribute(vertices, 3));
	geometry.setAttribute('normal', new Float32BufferAttribute(normals, 3));
	const material = new MeshLambertMaterial({ color: new Color().setRGB(albedo, albedo, albedo, LinearSRGBColorSpace) });
	const scene = new Scene();
	scene.add(new Mesh(geometry, material));
	scene.add(skyDome(light, grid.position));
	scene.add(grid);
	grid.bake(renderer, scene, options);
	scene.remove(grid);
	return grid;
}
