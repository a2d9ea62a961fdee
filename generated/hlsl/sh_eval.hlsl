// generated from specs/sh_eval.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:a29bf9f70b49e138
// regenerate: cgaprt-gen specs/sh_eval.cga --out generated
// Real spherical harmonics (specs/sh_eval.cga).
// HLSL (Shader Model 5 and 6: DXC, FXC, glslang -D; Unity and Unreal include it). Concatenate freely
// (guarded). Symbols are prefixed cgaprt_.
// cgaprt_prt_shadeN(t, light): per-vertex PRT colour from a transfer vector and RGB light coefficients.
// cgaprt_shN(dir, sh): real orthonormal SH of N bands at the unit direction dir, sh[l(l+1)+m], z-up,
// no Condon-Shortley phase. cgaprt_shN_cs: the same with the phase (odd m negated).
#ifndef CGAPRT_SH_EVAL_HLSL
#define CGAPRT_SH_EVAL_HLSL

void cgaprt_sh1(float3 dir, out float sh[1]) {
  float x = dir.x;
  float y = dir.y;
  float z = dir.z;
  sh[0] = 0.2820948f;
}

void cgaprt_sh1_cs(float3 dir, out float sh[1]) {
  cgaprt_sh1(dir, sh);
}

// PRT shading (runtime/include/cgaprt/prt/prt.hpp, cgaprt.shade): rgb = sum_i t[i] * light[i], with the
// albedo and 1/pi already inside the transfer vector t; t and light in the same SH convention.
float3 cgaprt_prt_shade1(float t[1], float3 light[1]) {
  return t[0] * light[0];
}

void cgaprt_sh2(float3 dir, out float sh[4]) {
  float x = dir.x;
  float y = dir.y;
  float z = dir.z;
  float p1_0 = 0.48860252f * z;
  sh[0] = 0.2820948f;
  sh[1] = 0.48860252f * y;
  sh[2] = p1_0;
  sh[3] = 0.48860252f * x;
}

void cgaprt_sh2_cs(float3 dir, out float sh[4]) {
  cgaprt_sh2(dir, sh);
  sh[1] = -sh[1];
  sh[3] = -sh[3];
}

// PRT shading (runtime/include/cgaprt/prt/prt.hpp, cgaprt.shade): rgb = sum_i t[i] * light[i], with the
// albedo and 1/pi already inside the transfer vector t; t and light in the same SH convention.
float3 cgaprt_prt_shade2(float t[4], float3 light[4]) {
  return t[0] * light[0]      + t[1] * light[1]      + t[2] * light[2]      + t[3] * light[3];
}

void cgaprt_sh3(float3 dir, out float sh[9]) {
  float x = dir.x;
  float y = dir.y;
  float z = dir.z;
  float c2 = x * x - y * y;
  float s2 = 2.0f * x * y;
  float p1_0 = 0.48860252f * z;
  float p2_0 = 1.9364917f * p1_0 * z - 0.31539157f;
  float p2_1 = 1.0925485f * z;
  sh[0] = 0.2820948f;
  sh[1] = 0.48860252f * y;
  sh[2] = p1_0;
  sh[3] = 0.48860252f * x;
  sh[4] = 0.54627424f * s2;
  sh[5] = p2_1 * y;
  sh[6] = p2_0;
  sh[7] = p2_1 * x;
  sh[8] = 0.54627424f * c2;
}

void cgaprt_sh3_cs(float3 dir, out float sh[9]) {
  cgaprt_sh3(dir, sh);
  sh[1] = -sh[1];
  sh[3] = -sh[3];
  sh[5] = -sh[5];
  sh[7] = -sh[7];
}

// PRT shading (runtime/include/cgaprt/prt/prt.hpp, cgaprt.shade): rgb = sum_i t[i] * light[i], with the
// albedo and 1/pi already inside the transfer vector t; t and light in the same SH convention.
float3 cgaprt_prt_shade3(float t[9], float3 light[9]) {
  return t[0] * light[0]      + t[1] * light[1]      + t[2] * light[2]      + t[3] * light[3]      + t[4] * light[4]      + t[5] * light[5]      + t[6] * light[6]      + t[7] * light[7]      + t[8] * light[8];
}

void cgaprt_sh4(float3 dir, out float sh[16]) {
  float x = dir.x;
  float y = dir.y;
  float z = dir.z;
  float c2 = x * x - y * y;
  float s2 = 2.0f * x * y;
  float c3 = c2 * x - s2 * y;
  float s3 = c2 * y + s2 * x;
  float p1_0 = 0.48860252f * z;
  float p2_0 = 1.9364917f * p1_0 * z - 0.31539157f;
  float p3_0 = -(1.0183501f * p1_0) + 1.9720266f * p2_0 * z;
  float p2_1 = 1.0925485f * z;
  float p3_1 = 2.09165f * p2_1 * z - 0.4570458f;
  float p3_2 = 1.4453057f * z;
  sh[0] = 0.2820948f;
  sh[1] = 0.48860252f * y;
  sh[2] = p1_0;
  sh[3] = 0.48860252f * x;
  sh[4] = 0.54627424f * s2;
  sh[5] = p2_1 * y;
  sh[6] = p2_0;
  sh[7] = p2_1 * x;
  sh[8] = 0.54627424f * c2;
  sh[9] = 0.5900436f * s3;
  sh[10] = p3_2 * s2;
  sh[11] = p3_1 * y;
  sh[12] = p3_0;
  sh[13] = p3_1 * x;
  sh[14] = c2 * p3_2;
  sh[15] = 0.5900436f * c3;
}

void cgaprt_sh4_cs(float3 dir, out float sh[16]) {
  cgaprt_sh4(dir, sh);
  sh[1] = -sh[1];
  sh[3] = -sh[3];
  sh[5] = -sh[5];
  sh[7] = -sh[7];
  sh[9] = -sh[9];
  sh[11] = -sh[11];
  sh[13] = -sh[13];
  sh[15] = -sh[15];
}

// PRT shading (runtime/include/cgaprt/prt/prt.hpp, cgaprt.shade): rgb = sum_i t[i] * light[i], with the
// albedo and 1/pi already inside the transfer vector t; t and light in the same SH convention.
float3 cgaprt_prt_shade4(float t[16], float3 light[16]) {
  return t[0] * light[0]      + t[1] * light[1]      + t[2] * light[2]      + t[3] * light[3]      + t[4] * light[4]      + t[5] * light[5]      + t[6] * light[6]      + t[7] * light[7]      + t[8] * light[8]      + t[9] * light[9]      + t[10] * light[10]      + t[11] * light[11]      + t[12] * light[12]      + t[13] * light[13]      + t[14] * light[14]      + t[15] * light[15];
}

void cgaprt_sh5(float3 dir, out float sh[25]) {
  float x = dir.x;
  float y = dir.y;
  float z = dir.z;
  float c2 = x * x - y * y;
  float s2 = 2.0f * x * y;
  float c3 = c2 * x - s2 * y;
  float s3 = c2 * y + s2 * x;
  float c4 = c3 * x - s3 * y;
  float s4 = c3 * y + s3 * x;
  float p1_0 = 0.48860252f * z;
  float p2_0 = 1.9364917f * p1_0 * z - 0.31539157f;
  float p3_0 = -(1.0183501f * p1_0) + 1.9720266f * p2_0 * z;
  float p4_0 = -(1.0062306f * p2_0) + 1.9843135f * p3_0 * z;
  float p2_1 = 1.0925485f * z;
  float p3_1 = 2.09165f * p2_1 * z - 0.4570458f;
  float p4_1 = -(0.9797959f * p2_1) + 2.04939f * p3_1 * z;
  float p3_2 = 1.4453057f * z;
  float p4_2 = 2.291288f * p3_2 * z - 0.47308734f;
  float p4_3 = 1.7701308f * z;
  sh[0] = 0.2820948f;
  sh[1] = 0.48860252f * y;
  sh[2] = p1_0;
  sh[3] = 0.48860252f * x;
  sh[4] = 0.54627424f * s2;
  sh[5] = p2_1 * y;
  sh[6] = p2_0;
  sh[7] = p2_1 * x;
  sh[8] = 0.54627424f * c2;
  sh[9] = 0.5900436f * s3;
  sh[10] = p3_2 * s2;
  sh[11] = p3_1 * y;
  sh[12] = p3_0;
  sh[13] = p3_1 * x;
  sh[14] = c2 * p3_2;
  sh[15] = 0.5900436f * c3;
  sh[16] = 0.6258357f * s4;
  sh[17] = p4_3 * s3;
  sh[18] = p4_2 * s2;
  sh[19] = p4_1 * y;
  sh[20] = p4_0;
  sh[21] = p4_1 * x;
  sh[22] = c2 * p4_2;
  sh[23] = c3 * p4_3;
  sh[24] = 0.6258357f * c4;
}

void cgaprt_sh5_cs(float3 dir, out float sh[25]) {
  cgaprt_sh5(dir, sh);
  sh[1] = -sh[1];
  sh[3] = -sh[3];
  sh[5] = -sh[5];
  sh[7] = -sh[7];
  sh[9] = -sh[9];
  sh[11] = -sh[11];
  sh[13] = -sh[13];
  sh[15] = -sh[15];
  sh[17] = -sh[17];
  sh[19] = -sh[19];
  sh[21] = -sh[21];
  sh[23] = -sh[23];
}

// PRT shading (runtime/include/cgaprt/prt/prt.hpp, cgaprt.shade): rgb = sum_i t[i] * light[i], with the
// albedo and 1/pi already inside the transfer vector t; t and light in the same SH convention.
float3 cgaprt_prt_shade5(float t[25], float3 light[25]) {
  return t[0] * light[0]      + t[1] * light[1]      + t[2] * light[2]      + t[3] * light[3]      + t[4] * light[4]      + t[5] * light[5]      + t[6] * light[6]      + t[7] * light[7]      + t[8] * light[8]      + t[9] * light[9]      + t[10] * light[10]      + t[11] * light[11]      + t[12] * light[12]      + t[13] * light[13]      + t[14] * light[14]      + t[15] * light[15]      + t[16] * light[16]      + t[17] * light[17]      + t[18] * light[18]      + t[19] * light[19]      + t[20] * light[20]      + t[21] * light[21]      + t[22] * light[22]      + t[23] * light[23]      + t[24] * light[24];
}

void cgaprt_sh6(float3 dir, out float sh[36]) {
  float x = dir.x;
  float y = dir.y;
  float z = dir.z;
  float c2 = x * x - y * y;
  float s2 = 2.0f * x * y;
  float c3 = c2 * x - s2 * y;
  float s3 = c2 * y + s2 * x;
  float c4 = c3 * x - s3 * y;
  float s4 = c3 * y + s3 * x;
  float c5 = c4 * x - s4 * y;
  float s5 = c4 * y + s4 * x;
  float p1_0 = 0.48860252f * z;
  float p2_0 = 1.9364917f * p1_0 * z - 0.31539157f;
  float p3_0 = -(1.0183501f * p1_0) + 1.9720266f * p2_0 * z;
  float p4_0 = -(1.0062306f * p2_0) + 1.9843135f * p3_0 * z;
  float p5_0 = -(1.002853f * p3_0) + 1.9899749f * p4_0 * z;
  float p2_1 = 1.0925485f * z;
  float p3_1 = 2.09165f * p2_1 * z - 0.4570458f;
  float p4_1 = -(0.9797959f * p2_1) + 2.04939f * p3_1 * z;
  float p5_1 = -(0.9910312f * p3_1) + 2.0310097f * p4_1 * z;
  float p3_2 = 1.4453057f * z;
  float p4_2 = 2.291288f * p3_2 * z - 0.47308734f;
  float p5_2 = -(0.9476071f * p3_2) + 2.1712406f * p4_2 * z;
  float p4_3 = 1.7701308f * z;
  float p5_3 = 2.4874685f * p4_3 * z - 0.4892383f;
  float p5_4 = 2.0756624f * z;
  sh[0] = 0.2820948f;
  sh[1] = 0.48860252f * y;
  sh[2] = p1_0;
  sh[3] = 0.48860252f * x;
  sh[4] = 0.54627424f * s2;
  sh[5] = p2_1 * y;
  sh[6] = p2_0;
  sh[7] = p2_1 * x;
  sh[8] = 0.54627424f * c2;
  sh[9] = 0.5900436f * s3;
  sh[10] = p3_2 * s2;
  sh[11] = p3_1 * y;
  sh[12] = p3_0;
  sh[13] = p3_1 * x;
  sh[14] = c2 * p3_2;
  sh[15] = 0.5900436f * c3;
  sh[16] = 0.6258357f * s4;
  sh[17] = p4_3 * s3;
  sh[18] = p4_2 * s2;
  sh[19] = p4_1 * y;
  sh[20] = p4_0;
  sh[21] = p4_1 * x;
  sh[22] = c2 * p4_2;
  sh[23] = c3 * p4_3;
  sh[24] = 0.6258357f * c4;
  sh[25] = 0.6563821f * s5;
  sh[26] = p5_4 * s4;
  sh[27] = p5_3 * s3;
  sh[28] = p5_2 * s2;
  sh[29] = p5_1 * y;
  sh[30] = p5_0;
  sh[31] = p5_1 * x;
  sh[32] = c2 * p5_2;
  sh[33] = c3 * p5_3;
  sh[34] = c4 * p5_4;
  sh[35] = 0.6563821f * c5;
}

void cgaprt_sh6_cs(float3 dir, out float sh[36]) {
  cgaprt_sh6(dir, sh);
  sh[1] = -sh[1];
  sh[3] = -sh[3];
  sh[5] = -sh[5];
  sh[7] = -sh[7];
  sh[9] = -sh[9];
  sh[11] = -sh[11];
  sh[13] = -sh[13];
  sh[15] = -sh[15];
  sh[17] = -sh[17];
  sh[19] = -sh[19];
  sh[21] = -sh[21];
  sh[23] = -sh[23];
  sh[25] = -sh[25];
  sh[27] = -sh[27];
  sh[29] = -sh[29];
  sh[31] = -sh[31];
  sh[33] = -sh[33];
  sh[35] = -sh[35];
}

// PRT shading (runtime/include/cgaprt/prt/prt.hpp, cgaprt.shade): rgb = sum_i t[i] * light[i], with the
// albedo and 1/pi already inside the transfer vector t; t and light in the same SH convention.
float3 cgaprt_prt_shade6(float t[36], float3 light[36]) {
  return t[0] * light[0]      + t[1] * light[1]      + t[2] * light[2]      + t[3] * light[3]      + t[4] * light[4]      + t[5] * light[5]      + t[6] * light[6]      + t[7] * light[7]      + t[8] * light[8]      + t[9] * light[9]      + t[10] * light[10]      + t[11] * light[11]      + t[12] * light[12]      + t[13] * light[13]      + t[14] * light[14]      + t[15] * light[15]      + t[16] * light[16]      + t[17] * light[17]      + t[18] * light[18]      + t[19] * light[19]      + t[20] * light[20]      + t[21] * light[21]      + t[22] * light[22]      + t[23] * light[23]      + t[24] * light[24]      + t[25] * light[25]      + t[26] * light[26]      + t[27] * light[27]      + t[28] * light[28]      + t[29] * light[29]      + t[30] * light[30]      + t[31] * light[31]      + t[32] * light[32]      + t[33] * light[33]      + t[34] * light[34]      + t[35] * light[35];
}

void cgaprt_sh7(float3 dir, out float sh[49]) {
  float x = dir.x;
  float y = dir.y;
  float z = dir.z;
  float c2 = x * x - y * y;
  float s2 = 2.0f * x * y;
  float c3 = c2 * x - s2 * y;
  float s3 = c2 * y + s2 * x;
  float c4 = c3 * x - s3 * y;
  float s4 = c3 * y + s3 * x;
  float c5 = c4 * x - s4 * y;
  float s5 = c4 * y + s4 * x;
  float c6 = c5 * x - s5 * y;
  float s6 = c5 * y + s5 * x;
  float p1_0 = 0.48860252f * z;
  float p2_0 = 1.9364917f * p1_0 * z - 0.31539157f;
  float p3_0 = -(1.0183501f * p1_0) + 1.9720266f * p2_0 * z;
  float p4_0 = -(1.0062306f * p2_0) + 1.9843135f * p3_0 * z;
  float p5_0 = -(1.002853f * p3_0) + 1.9899749f * p4_0 * z;
  float p6_0 = -(1.001542f * p4_0) + 1.9930434f * p5_0 * z;
  float p2_1 = 1.0925485f * z;
  float p3_1 = 2.09165f * p2_1 * z - 0.4570458f;
  float p4_1 = -(0.9797959f * p2_1) + 2.04939f * p3_1 * z;
  float p5_1 = -(0.9910312f * p3_1) + 2.0310097f * p4_1 * z;
  float p6_1 = -(0.9952267f * p4_1) + 2.021315f * p5_1 * z;
  float p3_2 = 1.4453057f * z;
  float p4_2 = 2.291288f * p3_2 * z - 0.47308734f;
  float p5_2 = -(0.9476071f * p3_2) + 2.1712406f * p4_2 * z;
  float p6_2 = -(0.9736101f * p4_2) + 2.113942f * p5_2 * z;
  float p4_3 = 1.7701308f * z;
  float p5_3 = 2.4874685f * p4_3 * z - 0.4892383f;
  float p6_3 = -(0.9251849f * p4_3) + 2.3013682f * p5_3 * z;
  float p5_4 = 2.0756624f * z;
  float p6_4 = 2.6739483f * p5_4 * z - 0.5045649f;
  float p6_5 = 2.366619f * z;
  sh[0] = 0.2820948f;
  sh[1] = 0.48860252f * y;
  sh[2] = p1_0;
  sh[3] = 0.48860252f * x;
  sh[4] = 0.54627424f * s2;
  sh[5] = p2_1 * y;
  sh[6] = p2_0;
  sh[7] = p2_1 * x;
  sh[8] = 0.54627424f * c2;
  sh[9] = 0.5900436f * s3;
  sh[10] = p3_2 * s2;
  sh[11] = p3_1 * y;
  sh[12] = p3_0;
  sh[13] = p3_1 * x;
  sh[14] = c2 * p3_2;
  sh[15] = 0.5900436f * c3;
  sh[16] = 0.6258357f * s4;
  sh[17] = p4_3 * s3;
  sh[18] = p4_2 * s2;
  sh[19] = p4_1 * y;
  sh[20] = p4_0;
  sh[21] = p4_1 * x;
  sh[22] = c2 * p4_2;
  sh[23] = c3 * p4_3;
  sh[24] = 0.6258357f * c4;
  sh[25] = 0.6563821f * s5;
  sh[26] = p5_4 * s4;
  sh[27] = p5_3 * s3;
  sh[28] = p5_2 * s2;
  sh[29] = p5_1 * y;
  sh[30] = p5_0;
  sh[31] = p5_1 * x;
  sh[32] = c2 * p5_2;
  sh[33] = c3 * p5_3;
  sh[34] = c4 * p5_4;
  sh[35] = 0.6563821f * c5;
  sh[36] = 0.6831841f * s6;
  sh[37] = p6_5 * s5;
  sh[38] = p6_4 * s4;
  sh[39] = p6_3 * s3;
  sh[40] = p6_2 * s2;
  sh[41] = p6_1 * y;
  sh[42] = p6_0;
  sh[43] = p6_1 * x;
  sh[44] = c2 * p6_2;
  sh[45] = c3 * p6_3;
  sh[46] = c4 * p6_4;
  sh[47] = c5 * p6_5;
  sh[48] = 0.6831841f * c6;
}

void cgaprt_sh7_cs(float3 dir, out float sh[49]) {
  cgaprt_sh7(dir, sh);
  sh[1] = -sh[1];
  sh[3] = -sh[3];
  sh[5] = -sh[5];
  sh[7] = -sh[7];
  sh[9] = -sh[9];
  sh[11] = -sh[11];
  sh[13] = -sh[13];
  sh[15] = -sh[15];
  sh[17] = -sh[17];
  sh[19] = -sh[19];
  sh[21] = -sh[21];
  sh[23] = -sh[23];
  sh[25] = -sh[25];
  sh[27] = -sh[27];
  sh[29] = -sh[29];
  sh[31] = -sh[31];
  sh[33] = -sh[33];
  sh[35] = -sh[35];
  sh[37] = -sh[37];
  sh[39] = -sh[39];
  sh[41] = -sh[41];
  sh[43] = -sh[43];
  sh[45] = -sh[45];
  sh[47] = -sh[47];
}

// PRT shading (runtime/include/cgaprt/prt/prt.hpp, cgaprt.shade): rgb = sum_i t[i] * light[i], with the
// albedo and 1/pi already inside the transfer vector t; t and light in the same SH convention.
float3 cgaprt_prt_shade7(float t[49], float3 light[49]) {
  return t[0] * light[0]      + t[1] * light[1]      + t[2] * light[2]      + t[3] * light[3]      + t[4] * light[4]      + t[5] * light[5]      + t[6] * light[6]      + t[7] * light[7]      + t[8] * light[8]      + t[9] * light[9]      + t[10] * light[10]      + t[11] * light[11]      + t[12] * light[12]      + t[13] * light[13]      + t[14] * light[14]      + t[15] * light[15]      + t[16] * light[16]      + t[17] * light[17]      + t[18] * light[18]      + t[19] * light[19]      + t[20] * light[20]      + t[21] * light[21]      + t[22] * light[22]      + t[23] * light[23]      + t[24] * light[24]      + t[25] * light[25]      + t[26] * light[26]      + t[27] * light[27]      + t[28] * light[28]      + t[29] * light[29]      + t[30] * light[30]      + t[31] * light[31]      + t[32] * light[32]      + t[33] * light[33]      + t[34] * light[34]      + t[35] * light[35]      + t[36] * light[36]      + t[37] * light[37]      + t[38] * light[38]      + t[39] * light[39]      + t[40] * light[40]      + t[41] * light[41]      + t[42] * light[42]      + t[43] * light[43]      + t[44] * light[44]      + t[45] * light[45]      + t[46] * light[46]      + t[47] * light[47]      + t[48] * light[48];
}

void cgaprt_sh8(float3 dir, out float sh[64]) {
  float x = dir.x;
  float y = dir.y;
  float z = dir.z;
  float c2 = x * x - y * y;
  float s2 = 2.0f * x * y;
  float c3 = c2 * x - s2 * y;
  float s3 = c2 * y + s2 * x;
  float c4 = c3 * x - s3 * y;
  float s4 = c3 * y + s3 * x;
  float c5 = c4 * x - s4 * y;
  float s5 = c4 * y + s4 * x;
  float c6 = c5 * x - s5 * y;
  float s6 = c5 * y + s5 * x;
  float c7 = c6 * x - s6 * y;
  float s7 = c6 * y + s6 * x;
  float p1_0 = 0.48860252f * z;
  float p2_0 = 1.9364917f * p1_0 * z - 0.31539157f;
  float p3_0 = -(1.0183501f * p1_0) + 1.9720266f * p2_0 * z;
  float p4_0 = -(1.0062306f * p2_0) + 1.9843135f * p3_0 * z;
  float p5_0 = -(1.002853f * p3_0) + 1.9899749f * p4_0 * z;
  float p6_0 = -(1.001542f * p4_0) + 1.9930434f * p5_0 * z;
  float p7_0 = -(1.0009272f * p5_0) + 1.9948914f * p6_0 * z;
  float p2_1 = 1.0925485f * z;
  float p3_1 = 2.09165f * p2_1 * z - 0.4570458f;
  float p4_1 = -(0.9797959f * p2_1) + 2.04939f * p3_1 * z;
  float p5_1 = -(0.9910312f * p3_1) + 2.0310097f * p4_1 * z;
  float p6_1 = -(0.9952267f * p4_1) + 2.021315f * p5_1 * z;
  float p7_1 = -(0.9971551f * p5_1) + 2.0155644f * p6_1 * z;
  float p3_2 = 1.4453057f * z;
  float p4_2 = 2.291288f * p3_2 * z - 0.47308734f;
  float p5_2 = -(0.9476071f * p3_2) + 2.1712406f * p4_2 * z;
  float p6_2 = -(0.9736101f * p4_2) + 2.113942f * p5_2 * z;
  float p7_2 = -(0.9847319f * p5_2) + 2.081666f * p6_2 * z;
  float p4_3 = 1.7701308f * z;
  float p5_3 = 2.4874685f * p4_3 * z - 0.4892383f;
  float p6_3 = -(0.9251849f * p4_3) + 2.3013682f * p5_3 * z;
  float p7_3 = -(0.9594032f * p5_3) + 2.20794f * p6_3 * z;
  float p5_4 = 2.0756624f * z;
  float p6_4 = 2.6739483f * p5_4 * z - 0.5045649f;
  float p7_4 = -(0.90909094f * p5_4) + 2.4308622f * p6_4 * z;
  float p6_5 = 2.366619f * z;
  float p7_5 = 2.8504386f * p6_5 * z - 0.5189156f;
  float p7_6 = 2.6459606f * z;
  sh[0] = 0.2820948f;
  sh[1] = 0.48860252f * y;
  sh[2] = p1_0;
  sh[3] = 0.48860252f * x;
  sh[4] = 0.54627424f * s2;
  sh[5] = p2_1 * y;
  sh[6] = p2_0;
  sh[7] = p2_1 * x;
  sh[8] = 0.54627424f * c2;
  sh[9] = 0.5900436f * s3;
  sh[10] = p3_2 * s2;
  sh[11] = p3_1 * y;
  sh[12] = p3_0;
  sh[13] = p3_1 * x;
  sh[14] = c2 * p3_2;
  sh[15] = 0.5900436f * c3;
  sh[16] = 0.6258357f * s4;
  sh[17] = p4_3 * s3;
  sh[18] = p4_2 * s2;
  sh[19] = p4_1 * y;
  sh[20] = p4_0;
  sh[21] = p4_1 * x;
  sh[22] = c2 * p4_2;
  sh[23] = c3 * p4_3;
  sh[24] = 0.6258357f * c4;
  sh[25] = 0.6563821f * s5;
  sh[26] = p5_4 * s4;
  sh[27] = p5_3 * s3;
  sh[28] = p5_2 * s2;
  sh[29] = p5_1 * y;
  sh[30] = p5_0;
  sh[31] = p5_1 * x;
  sh[32] = c2 * p5_2;
  sh[33] = c3 * p5_3;
  sh[34] = c4 * p5_4;
  sh[35] = 0.6563821f * c5;
  sh[36] = 0.6831841f * s6;
  sh[37] = p6_5 * s5;
  sh[38] = p6_4 * s4;
  sh[39] = p6_3 * s3;
  sh[40] = p6_2 * s2;
  sh[41] = p6_1 * y;
  sh[42] = p6_0;
  sh[43] = p6_1 * x;
  sh[44] = c2 * p6_2;
  sh[45] = c3 * p6_3;
  sh[46] = c4 * p6_4;
  sh[47] = c5 * p6_5;
  sh[48] = 0.6831841f * c6;
  sh[49] = 0.70716274f * s7;
  sh[50] = p7_6 * s6;
  sh[51] = p7_5 * s5;
  sh[52] = p7_4 * s4;
  sh[53] = p7_3 * s3;
  sh[54] = p7_2 * s2;
  sh[55] = p7_1 * y;
  sh[56] = p7_0;
  sh[57] = p7_1 * x;
  sh[58] = c2 * p7_2;
  sh[59] = c3 * p7_3;
  sh[60] = c4 * p7_4;
  sh[61] = c5 * p7_5;
  sh[62] = c6 * p7_6;
  sh[63] = 0.70716274f * c7;
}

void cgaprt_sh8_cs(float3 dir, out float sh[64]) {
  cgaprt_sh8(dir, sh);
  sh[1] = -sh[1];
  sh[3] = -sh[3];
  sh[5] = -sh[5];
  sh[7] = -sh[7];
  sh[9] = -sh[9];
  sh[11] = -sh[11];
  sh[13] = -sh[13];
  sh[15] = -sh[15];
  sh[17] = -sh[17];
  sh[19] = -sh[19];
  sh[21] = -sh[21];
  sh[23] = -sh[23];
  sh[25] = -sh[25];
  sh[27] = -sh[27];
  sh[29] = -sh[29];
  sh[31] = -sh[31];
  sh[33] = -sh[33];
  sh[35] = -sh[35];
  sh[37] = -sh[37];
  sh[39] = -sh[39];
  sh[41] = -sh[41];
  sh[43] = -sh[43];
  sh[45] = -sh[45];
  sh[47] = -sh[47];
  sh[49] = -sh[49];
  sh[51] = -sh[51];
  sh[53] = -sh[53];
  sh[55] = -sh[55];
  sh[57] = -sh[57];
  sh[59] = -sh[59];
  sh[61] = -sh[61];
  sh[63] = -sh[63];
}

// PRT shading (runtime/include/cgaprt/prt/prt.hpp, cgaprt.shade): rgb = sum_i t[i] * light[i], with the
// albedo and 1/pi already inside the transfer vector t; t and light in the same SH convention.
float3 cgaprt_prt_shade8(float t[64], float3 light[64]) {
  return t[0] * light[0]      + t[1] * light[1]      + t[2] * light[2]      + t[3] * light[3]      + t[4] * light[4]      + t[5] * light[5]      + t[6] * light[6]      + t[7] * light[7]      + t[8] * light[8]      + t[9] * light[9]      + t[10] * light[10]      + t[11] * light[11]      + t[12] * light[12]      + t[13] * light[13]      + t[14] * light[14]      + t[15] * light[15]      + t[16] * light[16]      + t[17] * light[17]      + t[18] * light[18]      + t[19] * light[19]      + t[20] * light[20]      + t[21] * light[21]      + t[22] * light[22]      + t[23] * light[23]      + t[24] * light[24]      + t[25] * light[25]      + t[26] * light[26]      + t[27] * light[27]      + t[28] * light[28]      + t[29] * light[29]      + t[30] * light[30]      + t[31] * light[31]      + t[32] * light[32]      + t[33] * light[33]      + t[34] * light[34]      + t[35] * light[35]      + t[36] * light[36]      + t[37] * light[37]      + t[38] * light[38]      + t[39] * light[39]      + t[40] * light[40]      + t[41] * light[41]      + t[42] * light[42]      + t[43] * light[43]      + t[44] * light[44]      + t[45] * light[45]      + t[46] * light[46]      + t[47] * light[47]      + t[48] * light[48]      + t[49] * light[49]      + t[50] * light[50]      + t[51] * light[51]      + t[52] * light[52]      + t[53] * light[53]      + t[54] * light[54]      + t[55] * light[55]      + t[56] * light[56]      + t[57] * light[57]      + t[58] * light[58]      + t[59] * light[59]      + t[60] * light[60]      + t[61] * light[61]      + t[62] * light[62]      + t[63] * light[63];
}

#endif  // CGAPRT_SH_EVAL_HLSL
