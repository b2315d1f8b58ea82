// The cell's motion, compiled once for both stepping paths (serial_shared.hpp), without fused
// multiply-adds (kernels/CMakeLists.txt): the rounding the host layers, built for the baseline
// instruction set, have always given it.
#include "cell_motion.hpp"

#if !defined(COHDEM_SERIAL_INLINE)
#include "cell_motion_body.hpp"
#endif
