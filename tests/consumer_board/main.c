/* On the Cortex-M4F, through an installed magmpc: one RodBot MPC solve and one tick of a coil mapping, each
   checked; the outcome printed through semihosting, the exit status 0 only when both are right. */
#include "dipole8.h"
#include "rodbot_mpc.h"
#include "semihosting.h"

static rodbot_mpc_workspace mpc;
static dipole8_workspace coils;

int main(void) {
    float x[RODBOT_MPC_N + 1], y[RODBOT_MPC_N + 1], th[RODBOT_MPC_N + 1], u[2];
    const float state[3] = {0.0f, 0.05f, 0.0f}, position[3] = {0.0f, 0.0f, 0.0f};
    float currents[DIPOLE8_NUM_COILS];
    rodbot_mpc_info info;
    dipole8_roll_info roll;
    int k, e, status;
    for (k = 0; k <= RODBOT_MPC_N; ++k) {
        x[k] = 0.5f * (float)k;
        y[k] = 0.0f;
        th[k] = 0.0f;
    }
    if (rodbot_mpc_init(&mpc, 0) != RODBOT_MPC_OK || rodbot_mpc_set_reference(&mpc, x, y, th) != RODBOT_MPC_OK ||
        rodbot_mpc_solve(&mpc, state, &info) != RODBOT_MPC_OK || info.status != RODBOT_MPC_SOLVED) {
        semihosting_write0("board consumer: the MPC solve failed\n");
        return 1;
    }
    rodbot_mpc_get_command(&mpc, u);
    /* 0.05 mm to the left of the line, heading along it: forward, turning right */
    if (!(u[0] > 0.0f && u[1] < 0.0f)) {
        semihosting_write0("board consumer: the command does not steer back to the line\n");
        return 1;
    }
    dipole8_init(&coils);
    status = dipole8_roll(&coils, position, 1e-3f * u[0], 0.0f, currents, &roll);
    if (status != DIPOLE8_OK && status != DIPOLE8_SATURATED) {
        semihosting_write0("board consumer: the coil mapping refused the roll\n");
        return 1;
    }
    for (e = 0; e < DIPOLE8_NUM_COILS; ++e)
        if (!(currents[e] == currents[e]) || currents[e] > dipole8_current_max(e) || currents[e] < -dipole8_current_max(e)) {
            semihosting_write0("board consumer: a current is not finite or over its limit\n");
            return 1;
        }
    semihosting_write0("board consumer: solved, steering back to the line; coil currents within their limits\n");
    return 0;
}
