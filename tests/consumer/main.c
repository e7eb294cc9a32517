/* Solves one RodBot MPC problem through a solver generated in another CMake project. */
#include <stdio.h>

#include "rodbot_mpc.h"

static rodbot_mpc_workspace workspace;

int main(void) {
    float x[RODBOT_MPC_N + 1], y[RODBOT_MPC_N + 1], th[RODBOT_MPC_N + 1];
    const float state[3] = {0.0f, 0.05f, 0.0f};
    float u[2];
    rodbot_mpc_info info;
    int k;
    for (k = 0; k <= RODBOT_MPC_N; ++k) {
        x[k] = 0.5f * (float)k;
        y[k] = 0.0f;
        th[k] = 0.0f;
    }
    if (rodbot_mpc_init(&workspace, NULL) != RODBOT_MPC_OK) return 1;
    if (rodbot_mpc_set_reference(&workspace, x, y, th) != RODBOT_MPC_OK) return 1;
    if (rodbot_mpc_solve(&workspace, state, &info) != RODBOT_MPC_OK || info.status != RODBOT_MPC_SOLVED) return 1;
    rodbot_mpc_get_command(&workspace, u);
    printf("v = %.4f mm/s, omega = %.4f rad/s after %d iterations\n", (double)u[0], (double)u[1], info.iterations);
    return u[0] > 0.0f && u[1] < 0.0f ? 0 : 1;
}
