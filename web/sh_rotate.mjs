// Rotating a distant light (three's SphericalHarmonics3: 3-band radiance SH, y-up) by a cgaprt
// rotor, so that a page can relight cgaprt probes (web/cgaprt_probes.mjs) for a turned light
// without a round trip to Python. The result represents g(s) = f(R^-1 s), what cgaprt.rotate
// returns for the same rotor.
//
// The rotor is cgaprt's (w, x, y, z) in cgaprt's z-up frame (cgaprt.Rotor.as_array()); three's
// frame has the axes (x, z, -y) of it (cgaprt.core.conventions.Y_UP_MATRIX).
//
// Method: the coefficients of g are g_j = sum_i f_i * integral Y_i(R^-1 s) Y_j(s) ds. Every
// integrand is a polynomial of degree <= 4 on the sphere, and the 12 vertices of an icosahedron
// integrate such polynomials exactly (a spherical 5-design) with equal weights 4 pi / 12, so the
// 9 x 9 rotation is exact up to float rounding.
import { SphericalHarmonics3, Vector3 } from 'three';

const PHI = (1 + Math.sqrt(5)) / 2;
const ICOSAHEDRON = [
	[0, 1, PHI], [0, 1, -PHI], [0, -1, PHI], [0, -1, -PHI],
	[1, PHI, 0], [1, -PHI, 0], [-1, PHI, 0], [-1, -PHI, 0],
	[PHI, 0, 1], [PHI, 0, -1], [-PHI, 0, 1], [-PHI, 0, -1],
].map(([x, y, z]) => new Vector3(x, y, z).normalize());

/** The 3 x 3 rotation matrix (row-major, three's y-up frame) of a cgaprt rotor (w, x, y, z) given
 * in cgaprt's z-up frame. A zero or non-finite rotor throws. */
export function rotorMatrixYUp(w, x, y, z) {
	const norm = Math.hypot(w, x, y, z);
	if (!(norm > 0) || !Number.isFinite(norm)) throw new Error(`sh_rotate: bad rotor ${[w, x, y, z]}`);
	[w, x, y, z] = [w / norm, x / norm, y / norm, z / norm];
	const r = [
		[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
		[2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
		[2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
	];
	// y-up = P z-up with P = [[1,0,0],[0,0,1],[0,-1,0]]: R' = P R P^T
	const p = [[1, 0, 0], [0, 0, 1], [0, -1, 0]];
	const pr = p.map((row) => [0, 1, 2].map((j) => row.reduce((a, v, k) => a + v * r[k][j], 0)));
	return pr.map((row) => [0, 1, 2].map((j) => row.reduce((a, v, k) => a + v * p[j][k], 0)));
}

/** A new SphericalHarmonics3: sh rotated by the cgaprt rotor (w, x, y, z) (module comment). */
export function rotateSH(sh, w, x, y, z) {
	const r = rotorMatrixYUp(w, x, y, z);
	const out = new SphericalHarmonics3();
	const yi = new Array(9);
	const yj = new Array(9);
	const back = new Vector3();
	for (const s of ICOSAHEDRON) {
		// R^-1 s = R^T s
		back.set(
			r[0][0] * s.x + r[1][0] * s.y + r[2][0] * s.z,
			r[0][1] * s.x + r[1][1] * s.y + r[2][1] * s.z,
			r[0][2] * s.x + r[1][2] * s.y + r[2][2] * s.z,
		);
		SphericalHarmonics3.getBasisAt(back, yi);
		SphericalHarmonics3.getBasisAt(s, yj);
		for (let j = 0; j < 9; j++) {
			for (let i = 0; i < 9; i++) {
				out.coefficients[j].addScaledVector(sh.coefficients[i], ((4 * Math.PI) / 12) * yi[i] * yj[j]);
			}
		}
	}
	return out;
}
