// The two layouts of the DFG table, as the bake writes it (ibl/bake/dfg.comp) and the lookups read
// it (ibl/ibl.glsl). Twin of ref::DfgForm (reference/ibl.h). A file of its own so that the bake's
// kernels include nothing of the lookups.

#ifndef PBRCHECK_DFG_FORM_GLSL
#define PBRCHECK_DFG_FORM_GLSL

const int DFG_FORM_SINGLE = 0;       // table (A, B): specular f0 A + B
const int DFG_FORM_MULTISCATTER = 1; // table (B, A + B) (Filament): specular mix(x, y, f0)

#endif  // PBRCHECK_DFG_FORM_GLSL
