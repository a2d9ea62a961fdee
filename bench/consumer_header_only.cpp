// File: bench/consumer_header_only.cpp
// Purpose: bench_consumer's header-only frame: the same frame as bench_consumer.cpp (consumer_frame.hpp),
// every kernel compiled here from the headers (no CGAPRT_EXTERN_KERNELS) with the compiler's
// defaults plus -O3 and -march (bench/CMakeLists.txt): -fmath-errno and -ftrapping-math on, as an
// engine that only includes the headers builds them. Not a benchmark binary by itself.
// The namespace renamed for this TU: its instances of the kernels are then its own symbols. Under
// one name the linker would keep one copy of each out-of-line kernel (sh_rotate_N_many, ...) for
// the whole binary, and the three columns would time the same code.
#define cgaprt cgaprt_header_only
#include "cgaprt/kernels/sh_eval.hpp"
#include "cgaprt/kernels/sh_rotate.hpp"
#include "consumer_frame.hpp"
#undef cgaprt

namespace consumer {

float frame_header_only(int bands, Data& d, double* best) { return consumer_frame::frame(bands, d, best); }

}  // namespace consumer
