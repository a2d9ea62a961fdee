// generated from the cgaprt-gen templates by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:cd52ed6646b0f46f
// regenerate: cgaprt-gen SPEC... --out generated
// Every generated kernel family (all band counts, run-time dispatch) and the GLSL snippets as C++
// strings (all but probe_relight.glsl and texel_transfer.glsl, which are read as files). For one
// family or one band count include its own header instead (README: "Which header").
#pragma once

#include "cgaprt/glsl/probe_irradiance_glsl.hpp"
#include "cgaprt/glsl/sh_band1_glsl.hpp"
#include "cgaprt/glsl/sh_eval_glsl.hpp"
#include "cgaprt/glsl/sh_rotate_glsl.hpp"
#include "cgaprt/glsl/sh_rotate_paper_glsl.hpp"
#include "cgaprt/kernels/probe_irradiance.hpp"
#include "cgaprt/kernels/probe_relight.hpp"
#include "cgaprt/kernels/sh_band1.hpp"
#include "cgaprt/kernels/sh_eval.hpp"
#include "cgaprt/kernels/sh_rotate.hpp"
#include "cgaprt/kernels/sh_rotate_paper.hpp"
