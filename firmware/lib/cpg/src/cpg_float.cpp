// Explicit float32 instantiations of the CPG templates: the firmware's code, compiled and
// warning-checked once per target (host, tm4c123, rm48).
#include "bluefoot/cpg/cpg.h"

namespace bluefoot {
namespace cpg {

template float cpg_frequency_hz<float>(const CpgModel&, float, float);
template void cpg_pattern<float>(const CpgModel&, float, float*, float&);
template float cpg_phase<float>(float, float);
template void cpg_phase_offsets<float>(const CpgState&, float*);
template void cpg_reset<float>(const CpgModel&, CpgState&, Gait, float);
template float cpg_support_weight<float>(const CpgModel&, const CpgState&, int, float);
template void cpg_reflex<float>(const CpgModel&, const CpgInput&, float*, float*);
template void cpg_update<float>(const CpgModel&, CpgState&, const CpgInput&, float, CpgOutput&);
template void cpg_output<float>(const CpgModel&, const CpgState&, const CpgInput&, CpgOutput&);

}  // namespace cpg
}  // namespace bluefoot
