/* The runtime instance of runtime_instance.c with the diagonal preconditioner on (rts_ wrappers). */
#define RT_SCALING 2
#include "runtime_instance.c"
